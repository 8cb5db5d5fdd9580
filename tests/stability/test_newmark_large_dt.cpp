// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [time] Hard cases stay stable: average acceleration with time steps far
// beyond every period of the plate (unconditional stability).
#include "../common/plate_helpers.h"
#include "plate/SplinePlate.h"
#include "plate/modes.h"
#include "time/Newmark.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace lcefsi;
using namespace lcefsi::plate;
using dolfinx::la::petsc::Vector;

namespace
{

void run(double damping, double dt_over_t1, bool expect_conserved)
{
  SplinePlate p({5e-3, 1e-3, 50e-6, 1000.0, 2e9, 0.33, damping}, {16, 8});
  const auto modes = natural_modes(p, 2);
  Vector u0(p.create_vector(), false), v0(p.create_vector(), false),
      zero(p.create_vector(), false);
  VecWAXPY(u0.vec(), 1.0, modes[1].shape.vec(), modes[0].shape.vec());
  time::Newmark nm(p.mass(), p.damping(), p.stiffness());
  nm.initialize(u0.vec(), v0.vec(), zero.vec());
  const double e0 = test::energy(p, u0.vec(), v0.vec());
  const double dt = dt_over_t1 * 2 * std::numbers::pi / modes[0].omega;
  double prev = e0;
  for (int n = 0; n < 500; ++n)
  {
    ASSERT_NO_THROW(nm.step(dt, zero.vec()));
    const double e = test::energy(p, nm.u(), nm.v());
    ASSERT_TRUE(std::isfinite(e));
    if (expect_conserved)
      // Round-off of a step ~ eps cond(S), cond(S) ~ cond(K) ~ 1e9 here
      ASSERT_NEAR(e / e0, 1.0, 1e-6) << "step " << n;
    else
      ASSERT_LE(e, prev * (1 + 1e-12)) << "energy grew at step " << n;
    prev = e;
  }
}
} // namespace

TEST(StabilityNewmark, UndampedHugeStepConservesEnergy)
{
  run(0.0, 10.0, true); // dt = 10 T_1, omega_max dt ~ 1e6
}

TEST(StabilityNewmark, DampedHugeStepNeverGainsEnergy)
{
  run(2.5e-4, 10.0, false);
}

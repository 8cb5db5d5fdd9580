// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [time] Hard cases stay stable: average acceleration with time steps far
// beyond every period of the plate (unconditional stability).
#include "../common/plate_helpers.h"
#include "plate/SplinePlate.h"
#include "plate/modes.h"
#include "time/Newmark.h"

#include <Eigen/Eigenvalues>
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
  Vector u0(p.create_vector().release(), false),
      v0(p.create_vector().release(), false),
      zero(p.create_vector().release(), false);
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

// Generalised-alpha with steps far beyond every period (dt = 10 T_1, so
// omega dt >= 63 for every mode): the energy falls a step by the square of
// the spectral radius of the method's amplification matrix at omega_1 dt
// (the slowest mode), which tends to rho_inf as omega dt grows; rho_inf = 1
// conserves it like the trapezoidal rule.
namespace
{
/// Spectral radius of generalised-alpha on u'' + omega^2 u = 0 at
/// Omega = omega dt: the step (u, dt v, dt^2 a) -> next, solved for a_{n+1}
/// from (1 - am) a1 + am a + omega^2 ((1 - af) u1 + af u) = 0.
double spectral_radius(const time::NewmarkParameters& p, double omega_dt)
{
  const double o2 = omega_dt * omega_dt, b = p.beta, g = p.gamma;
  const double am = p.alpha_m, af = p.alpha_f;
  Eigen::Matrix3d A;
  for (int c = 0; c < 3; ++c)
  {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    x[c] = 1.0; // (u, dt v, dt^2 a)
    const double a1
        = -(am * x[2] + o2 * (x[0] + (1 - af) * (x[1] + (0.5 - b) * x[2])))
          / (1 - am + o2 * (1 - af) * b);
    A(0, c) = x[0] + x[1] + (0.5 - b) * x[2] + b * a1;
    A(1, c) = x[1] + (1 - g) * x[2] + g * a1;
    A(2, c) = a1;
  }
  return Eigen::EigenSolver<Eigen::Matrix3d>(A)
      .eigenvalues()
      .cwiseAbs()
      .maxCoeff();
}
} // namespace

TEST(StabilityNewmark, GeneralizedAlphaDampsStepsBeyondEveryPeriod)
{
  SplinePlate p({5e-3, 1e-3, 50e-6, 1000.0, 2e9, 0.33, 0.0}, {16, 8});
  const auto modes = natural_modes(p, 2);
  const double dt = 10.0 * 2 * std::numbers::pi / modes[0].omega;
  // every rho_inf of the key's range, its ends included. Energies fall by
  // rho^2 a step; a window of 20 steps over which the energy stays far above
  // underflow: from step 180 for rho >= 0.5, from step 20 below (0.2^80 is
  // 1e-56)
  for (double rho : {1.0, 0.8, 0.5, 0.3, 0.2, 0.1, 0.0})
  {
    const auto params = time::NewmarkParameters::generalized_alpha(rho);
    Vector u0(p.create_vector().release(), false),
        v0(p.create_vector().release(), false),
        zero(p.create_vector().release(), false);
    VecWAXPY(u0.vec(), 1.0, modes[1].shape.vec(), modes[0].shape.vec());
    time::Newmark nm(p.mass(), nullptr, p.stiffness(), params);
    nm.initialize(u0.vec(), v0.vec(), zero.vec());
    const double e0 = test::energy(p, u0.vec(), v0.vec());
    const int n_steps = rho >= 0.5 ? 200 : 120;
    std::vector<double> e;
    for (int n = 0; n < n_steps; ++n)
    {
      ASSERT_NO_THROW(nm.step(dt, zero.vec()));
      e.push_back(test::energy(p, nm.u(), nm.v()));
      ASSERT_TRUE(std::isfinite(e.back()));
    }
    const double radius = spectral_radius(params, modes[0].omega * dt);
    std::printf("generalised-alpha rho_inf %.1f, dt = 10 T_1: E_%d / E_0 = "
                "%.2e, spectral radius at omega_1 dt %.5f (at 1e6: %.5f)\n",
                rho, n_steps, e[n_steps - 1] / e0, radius,
                spectral_radius(params, 1e6));
    EXPECT_NEAR(spectral_radius(params, 1e6), rho, 1e-3);
    if (rho == 1.0)
    {
      // round-off of a step ~ eps cond(S) ~ 1e-7, over 200 steps
      EXPECT_NEAR(e[199] / e0, 1.0, 2e-5);
      continue;
    }
    // the amplitude ratio a step over the last 20 steps
    const double ratio = std::pow(e[n_steps - 1] / e[n_steps - 21], 1.0 / 40.0);
    std::printf("  amplitude ratio a step %.5f, / radius %.5f\n", ratio,
                ratio / radius);
    if (rho == 0.0)
      // annihilating: the radius at omega_1 dt (0.066) is itself small;
      // measured 1.3 % below it, with the energy down to 1e-282 of its start
      EXPECT_NEAR(ratio / radius, 1.0, 2e-2);
    else
      // measured 0.2 % (0.8), 0.34 % (0.5), 0.02-0.17 % (0.3-0.1): near Omega =
      // infinity the three eigenvalues nearly coincide, so the ratio approaches
      // the radius slowly, like n^(2/n)
      EXPECT_NEAR(ratio / radius, 1.0, 1e-2);
  }
}

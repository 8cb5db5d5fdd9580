// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [coupling] The film in 3-D against Sader's theory: the narrow thin film
// (scenes/film_3d_narrow.toml, 5 mm x 0.5 mm x 10 um, L/b = 10) rung down
// by one light pulse in still air, its fluid-loaded resonance and quality
// factor from the ring-down fit against Sader's slender-beam theory.
#include "driver/coupled.h"
#include "scene/Scene.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace lcefsi;

// The scene on a grid of 18 x 20 x 20 cells (cells of 35 um at the film's
// edges and plane, 0.14 mm at its tip) and 23 steps a period: the cheapest
// setting of the study (docs/cases/film_3d.md) within the goal,
// f_R within 2 % and Q within 10 % of the theory, which is itself good to
// a few per cent at L/b = 10 (the 3-D correction raises Q by 1.6-3 %). The
// study's converged answer lies at +0.4 % and -0.1 %; this grid's error is
// in the table there.
TEST(Film3d, NarrowRingDownAgainstSader)
{
  const scene::Scene s = scene::load(
      std::string(LCEFSI_SOURCE_DIR) + "/scenes/film_3d_narrow.toml",
      {"fluid.grid.segments_x=[14, 4]", "fluid.grid.segments_y=[7, 6, 7]",
       "fluid.grid.segments_z=[10, 10]",
       "fluid.grid.break_spacing=[1.4e-4, 3.5e-5, 3.5e-5]", "time.dt=5e-4"});
  const driver::CoupledRunResult r = driver::run_coupled(s);
  ASSERT_TRUE(r.completed) << r.failure;
  ASSERT_TRUE(r.sader.has_value());
  ASSERT_TRUE(r.film.ring_down.has_value());
  ASSERT_TRUE(r.fluid_resonance_hz && r.quality_factor);
  const auto& t = *r.sader;
  const double ef = *r.fluid_resonance_hz / t.resonance_hz - 1.0;
  const double eq = *r.quality_factor / t.quality_factor - 1.0;
  std::printf("narrow film in air: f_R %.4f Hz (Sader %.4f, %+.2f %%), Q "
              "%.4f (Sader %.4f, %+.2f %%), Re %.3f, T %.4g; %.2f periods, "
              "residual %.1e\n",
              *r.fluid_resonance_hz, t.resonance_hz, 100 * ef,
              *r.quality_factor, t.quality_factor, 100 * eq, t.reynolds,
              t.mass_ratio, r.film.ring_down->periods,
              r.film.ring_down->residual);
  EXPECT_LT(std::abs(ef), 0.02);
  EXPECT_LT(std::abs(eq), 0.10);
  // the fit's window holds the ring-down, not the pulse
  EXPECT_GT(r.film.ring_down->periods, 3.0);
  EXPECT_LT(r.film.ring_down->residual, 0.02);
  // the interface: the work the gas receives, measured on both sides, and
  // the film's largest slope, far inside the linear plate's range (a swing
  // of 1 % of the width)
  std::printf("interface: energy error %s, velocity mismatch %s; largest "
              "slope %.3e rad\n",
              r.interface_energy_error
                  ? std::to_string(*r.interface_energy_error).c_str()
                  : "-",
              r.interface_velocity_mismatch
                  ? std::to_string(*r.interface_velocity_mismatch).c_str()
                  : "-",
              r.film.max_slope_rad);
  EXPECT_LT(r.film.max_slope_rad, 0.2);
}

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [plate] The lit film in vacuum, run as a scene: a sine light at the first
// natural frequency, against the steady-state harmonic solution of the same
// discrete system and against the one-mode estimate.
#include "../common/petsc_eigen.h"
#include "../common/plate_helpers.h"
#include "driver/run.h"
#include "driver/shared.h"
#include "photo/photostrain.h"
#include "plate/Plate.h"
#include "plate/SplinePlate.h"
#include "plate/modes.h"
#include "scene/Scene.h"

#include <complex>
#include <gtest/gtest.h>
#include <numbers>

using namespace lcefsi;

namespace
{
// The default scene: a 5 mm x 1 mm x 50 um film of the paper's material.
const std::string film = R"(
[film]
length = 5.0e-3
width = 1.0e-3
thickness = 50.0e-6
[plate]
elements = [8, 8]
[light]
schedule = "sine"
frequency = "resonance"
[time]
dt = 2.0e-5
end = 0.02
)";
} // namespace

TEST(FilmVacuum, ResonantDriveMatchesHarmonicSolution)
{
  const scene::Scene s = scene::load_from_string(film, "film.toml");
  const driver::RunResult r = driver::run(s);

  // The same discrete system in the frequency domain:
  // (K - omega^2 M + i omega Q) X = F_h, F_h = amplitude * F_ph.
  auto plate = driver::make_plate(s);
  const auto modes = plate::natural_modes(*plate, 1);
  const double omega = modes[0].omega;
  ASSERT_NEAR(r.light_frequency_hz, modes[0].frequency, 1e-9);
  const auto m = photo::resultants(
      {s.film.youngs_modulus, s.film.poisson_ratio},
      photo::profile_moments(s.film.thickness, s.light.absorption_depth,
                             s.light.surface_strain),
      0.0);
  const petsc::OwnedVec fv = plate->create_vector();
  plate->photo_moment_load(m.moment, fv);
  const Eigen::VectorXd F = s.light.amplitude * test::dense(fv);
  const Eigen::MatrixXd M = test::dense(plate->mass());
  const Eigen::MatrixXd K = test::dense(plate->stiffness());
  const Eigen::MatrixXd Q = test::dense(plate->damping());
  const Eigen::MatrixXcd A
      = (K - omega * omega * M).cast<std::complex<double>>()
        + std::complex<double>(0, omega) * Q;
  const Eigen::VectorXcd X
      = A.partialPivLu().solve(F.cast<std::complex<double>>());
  const plate::Point tip = {s.film.length, 0.5 * s.film.width};
  const std::vector<plate::Point> pts = {tip};
  const petsc::OwnedMat H = plate->evaluation_matrix(pts);
  const Eigen::RowVectorXd h = test::dense(H).row(0);
  const std::complex<double> x_tip = h.cast<std::complex<double>>() * X;
  const double harmonic = std::abs(x_tip);

  // One-mode estimate: (phi_1^T F / omega_1^2) / (2 zeta) phi_1(tip).
  const Eigen::VectorXd phi = test::dense(modes[0].shape.vec());
  const double zeta = 0.5 * s.film.damping * omega;
  const double one_mode
      = std::abs(phi.dot(F) / (omega * omega) / (2 * zeta) * h.dot(phi));

  std::printf("tip amplitude: run %.6e m, harmonic %.6e m (%+.3f %%), one mode "
              "%.6e m (%+.2f %%)\n",
              r.tip_amplitude_m, harmonic,
              100 * (r.tip_amplitude_m / harmonic - 1), one_mode,
              100 * (r.tip_amplitude_m / one_mode - 1));
  EXPECT_NEAR(r.tip_amplitude_m / harmonic, 1.0, 0.01);
  EXPECT_NEAR(r.tip_amplitude_m / one_mode, 1.0, 0.05);

  // Phase lag along the static bending direction: -arg(sign(w_static) X).
  const double sigma = r.tip_static_m < 0 ? -1.0 : 1.0;
  const double lag = -std::arg(sigma * x_tip);
  ASSERT_TRUE(r.phase_lag_rad.has_value());
  std::printf("phase lag: run %.5f rad, harmonic %.5f rad\n", *r.phase_lag_rad,
              lag);
  EXPECT_NEAR(*r.phase_lag_rad, lag, 0.01);

  // Period of the response = light period.
  ASSERT_TRUE(r.period_s.has_value());
  EXPECT_NEAR(*r.period_s * r.light_frequency_hz, 1.0, 5e-3);

  // Photo work per cycle = dissipated energy = -pi F_h^T Im X.
  const double work = -std::numbers::pi * F.dot(X.imag());
  ASSERT_TRUE(r.photo_work_per_cycle_j.has_value());
  std::printf("photo work per cycle: run %.6e J, harmonic %.6e J\n",
              *r.photo_work_per_cycle_j, work);
  EXPECT_NEAR(*r.photo_work_per_cycle_j / work, 1.0, 0.01);
}

// The film's free decay after one light pulse (light.pulses = 1, half a
// period at the first mode), Kelvin-Voigt damping set for Q_1 = 25 (its
// modal damping ratio is damping omega_1 / 2 exactly): the ring-down fit of
// the tip history against the first mode's pole as the time integrator
// has it. Newmark's average acceleration is the trapezoidal rule on a
// linear system, which maps the mode's pole s = -zeta omega_1 + i omega_1
// sqrt(1 - zeta^2) to s_h = (2 / dt) atanh(s dt / 2) (2.8e-4 lower in
// frequency at 107 steps a period). The second mode (Q 4) and the others
// decay within the first period of the window and take poles of their own.
TEST(FilmVacuum, RingDownGivesTheFirstModesPole)
{
  scene::Scene s = scene::load_from_string(film, "film.toml");
  auto plate = driver::make_plate(s);
  const auto modes = plate::natural_modes(*plate, 1);
  const double w1 = modes[0].omega, q1 = 25.0;
  s.film.damping = 1.0 / (q1 * w1);
  s.light.schedule = photo::ScheduleKind::Pulse;
  s.light.pulses = 1;
  s.time.end = 6.0 / modes[0].frequency;
  const driver::RunResult r = driver::run(s);
  ASSERT_TRUE(r.ring_down.has_value()) << r.not_computed.at("ring_down");

  const double zeta = 0.5 * s.film.damping * w1, dt = s.time.dt;
  const std::complex<double> pole(-zeta * w1, w1 * std::sqrt(1 - zeta * zeta));
  const std::complex<double> ph = 2.0 / dt * std::atanh(0.5 * dt * pole);
  const double f_h = std::abs(ph) / (2 * std::numbers::pi);
  const double q_h = std::abs(ph) / (-2 * ph.real());
  std::printf("ring-down: f %.6f Hz (mode %.6f, integrator's pole %.6f), Q "
              "%.5f (continuous %.5f, integrator's %.5f), %.2f periods from "
              "%.5f s, residual %.1e, %d poles\n",
              r.ring_down->frequency_hz, modes[0].frequency, f_h,
              r.ring_down->quality_factor, q1, q_h, r.ring_down->periods,
              r.ring_down_window_s[0], r.ring_down->residual,
              r.ring_down->poles);
  EXPECT_NEAR(r.ring_down_window_s[0], 0.5 / modes[0].frequency, 1e-12);
  EXPECT_NEAR(r.ring_down->frequency_hz / f_h, 1.0, 1e-5);
  EXPECT_NEAR(r.ring_down->quality_factor / q_h, 1.0, 1e-4);
  EXPECT_NEAR(r.ring_down->damping_ratio, 0.5 / r.ring_down->quality_factor,
              1e-12);
}

// The velocity scale a film in a still gas derives (fluid.velocity_scale =
// "auto"): the narrow-strip Euler-Bernoulli estimate 2 pi f_1 |w_static|
// against the same product from the plate's own first mode and static
// photo-bending. The 5:1 film is not quite a narrow strip (the clamp holds
// its transverse curvature): measured estimate / plate = 1.010 (f_1 457.1
// against 465.4 Hz, tip 1.829 against 1.777 mm); 5 % allowed.
TEST(FilmVacuum, VelocityScaleFromTheFilm)
{
  const scene::Scene s
      = scene::load_from_string(film, "film.toml", {"time.end=1e-4"});
  const driver::RunResult r = driver::run(s);
  const double plate
      = 2.0 * std::numbers::pi * r.modes_hz[0] * std::abs(r.tip_static_m);
  const double estimate = scene::film_tip_speed(s);
  std::printf("film tip speed: estimate %.6g m/s, plate %.6g m/s (f_1 %.6g "
              "Hz, static tip %.6g m), ratio %.4f\n",
              estimate, plate, r.modes_hz[0], r.tip_static_m, estimate / plate);
  EXPECT_NEAR(estimate / plate, 1.0, 0.05);
  // it is what the fluid takes with "auto" (and nothing else moves)
  scene::Scene in_gas = s;
  in_gas.effects.fluid = true;
  in_gas.fluid.boundary = {};
  EXPECT_DOUBLE_EQ(scene::fluid_velocity_scale(in_gas), estimate);
  EXPECT_NE(scene::velocity_scale_source(in_gas).find("film"),
            std::string::npos);
  // no light, no scale from the film
  scene::Scene dark = in_gas;
  dark.effects.light = false;
  EXPECT_EQ(scene::fluid_velocity_scale(dark), 0.0);
}

// The linear plate's range (results.json max_slope_rad, max_surface_strain)
// on a film bent by a uniform photo-moment M_xx alone with nu = 0: pure
// bending into w = kappa x^2 / 2, kappa = 12 M / (E h^3) (no anticlastic
// curvature, so the clamp does not disturb it), which cubic B-splines hold
// exactly. The tip slope kappa L and the surface strain kappa h / 2 come out
// to round-off (the differences are exact on a parabola), and
// photo::free_curvature_x, which lcefsi check uses, is that kappa.
TEST(FilmVacuum, LinearRangeOfAPureBend)
{
  const plate::PlateGeometry g{5e-3, 1e-3, 50e-6, 1000.0, 2e9, 0.0, 0.0};
  plate::SplinePlate p(g, {8, 2});
  const std::array<double, 3> moment = {1e-3, 0.0, 0.0}; // N
  dolfinx::la::petsc::Vector f(p.create_vector().release(), false);
  p.photo_moment_load(moment, f.vec());
  auto w = test::solve_static(p, f.vec());
  driver::LinearRange range(p, g.thickness);
  range.update(w.vec());
  const double kappa
      = 12.0 * moment[0] / (g.youngs_modulus * std::pow(g.thickness, 3));
  std::printf("pure bend: slope %.9e rad (kappa L %.9e), strain %.9e (%.9e)\n",
              range.max_slope_rad(), kappa * g.length,
              range.max_surface_strain(), 0.5 * kappa * g.thickness);
  EXPECT_NEAR(range.max_slope_rad() / (kappa * g.length), 1.0, 1e-9);
  EXPECT_NEAR(range.max_surface_strain() / (0.5 * kappa * g.thickness), 1.0,
              1e-9);
  EXPECT_NEAR(std::abs(photo::free_curvature_x({g.youngs_modulus, 0.0},
                                               g.thickness, moment))
                  / kappa,
              1.0, 1e-15);
  // the exact arc against the linear plate at the main job's slope: 4.7 %
  // lower at 0.76 rad, 0.33 % at 0.2 rad (2 (1 - cos t) / t^2)
  EXPECT_NEAR(photo::arc_over_linear_tip(0.76), 0.952784, 1e-6);
  EXPECT_NEAR(photo::arc_over_linear_tip(0.2), 0.996671, 1e-6);
}

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [strip] The geometrically exact strip (an extensible elastica on the
// cubic B-spline basis) against exact and published large-deflection
// answers, and against the linear plate at small amplitude.
#include "../common/ConvergenceTable.h"
#include "../common/csv.h"
#include "../common/plate_helpers.h"
#include "common/error.h"
#include "common/petsc.h"
#include "plate/ExactStrip.h"
#include "plate/SplinePlate.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace lcefsi;
using namespace lcefsi::plate;

namespace
{
/// A slender strip: L = 5 mm, D = 1e-4 N m; A L^2 / D = 12 (L/h)^2 at
/// L/h = slenderness (plane strain cancels).
StripSection section(double slenderness)
{
  const double L = 5e-3, D = 1e-4;
  return {L, D, 12.0 * slenderness * slenderness * D / (L * L), 0.1};
}

/// The exact arc of a strip with uniform stretch e and curvature k over
/// reference length L: the tip at (1 + e) / k (sin kL, 1 - cos kL).
std::array<double, 2> arc_tip(double L, double e, double k)
{
  const double r = (1.0 + e) / k;
  return {r * std::sin(k * L), r * (1.0 - std::cos(k * L))};
}

double distance(std::array<double, 2> a, std::array<double, 2> b)
{
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}
} // namespace

// The internal force is the energy's gradient and the tangent the force's
// Jacobian, on a strongly bent, stretched, curled state: central
// differences agree to their truncation error (h^2 ~ 1e-10 relative).
TEST(StripExact, TangentIsTheEnergysHessian)
{
  ExactStrip strip(section(50.0), 6);
  strip.set_spontaneous({-0.01, 200.0});
  ExactStrip::Vector q(strip.size());
  for (int i = 0; i < q.size(); ++i)
    q[i] = 1e-3 * std::sin(1.7 * i + 0.3) * (i < strip.u_size() ? 0.5 : 1.5);
  ExactStrip::Vector f;
  ExactStrip::Matrix k;
  strip.internal_force(q, f, &k);
  EXPECT_NEAR((k - k.transpose()).norm(), 0.0, 1e-12 * k.norm());
  const double h = 1e-7;
  double force_error = 0.0, tangent_error = 0.0;
  for (int j = 0; j < q.size(); ++j)
  {
    ExactStrip::Vector qp = q, qm = q, fp, fm;
    qp[j] += h;
    qm[j] -= h;
    force_error = std::max(
        force_error,
        std::abs((strip.energy(qp) - strip.energy(qm)) / (2 * h) - f[j]));
    strip.internal_force(qp, fp, nullptr);
    strip.internal_force(qm, fm, nullptr);
    tangent_error
        = std::max(tangent_error, ((fp - fm) / (2 * h) - k.col(j)).norm());
  }
  EXPECT_LT(force_error, 1e-6 * f.lpNorm<Eigen::Infinity>());
  EXPECT_LT(tangent_error, 1e-6 * k.norm());

  // the loads' derivatives: the end moment's (symmetric) and the
  // follower pressure's
  auto residual = [&](const ExactStrip::Vector& x, ExactStrip::Matrix* t)
  {
    ExactStrip::Vector r;
    strip.internal_force(x, r, t);
    ExactStrip::Vector fe = ExactStrip::Vector::Zero(x.size());
    strip.end_moment(x, 3e-2, fe, t);
    strip.pressure_force(
        x, [](double s) { return 40.0 + 1e4 * s; }, fe, t);
    return ExactStrip::Vector(r - fe);
  };
  ExactStrip::Matrix t;
  residual(q, &t);
  double load_error = 0.0;
  for (int j = 0; j < q.size(); ++j)
  {
    ExactStrip::Vector qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    load_error = std::max(
        load_error,
        ((residual(qp, nullptr) - residual(qm, nullptr)) / (2 * h) - t.col(j))
            .norm());
  }
  EXPECT_LT(load_error, 1e-6 * t.norm());
}

// An end moment M bends the strip into a circle of radius D / M
// (stretch-free: no axial force); at ML/D = 2 pi it is a full ring, the
// tip back on the clamp. The tip's error over L converges at the cubic
// basis's order 4 and is below 1e-6 on the finest grid.
TEST(StripExact, EndMomentRollsToAFullCircle)
{
  const auto sec = section(1000.0);
  const double L = sec.length, pi = std::numbers::pi;
  for (const double phi : {0.5 * pi, pi, 2.0 * pi})
  {
    test::ConvergenceTable table(
        fmt::format("end moment ML/D = {:.4f}: |tip - exact| / L", phi));
    double finest = 0.0;
    for (const int n : {8, 16, 32, 64})
    {
      ExactStrip strip(sec, n);
      StripLoad load;
      load.end_moment = phi * sec.bending_stiffness / L;
      const auto sol = solve_static(strip, load, {.increments = 8});
      const double e
          = distance(strip.position(sol.q, L), arc_tip(L, 0.0, phi / L)) / L;
      table.add(n, e);
      finest = e;
      // the end's rotation, unwrapped past pi: 2.9e-6 off at 2 pi on the
      // finest grid when written
      if (n == 64)
        EXPECT_NEAR(strip.rotation(sol.q, L), phi, 1e-5);
    }
    table.print();
    EXPECT_LT(finest, 1e-6) << "ML/D = " << phi;
    EXPECT_GT(table.last_rate(), 3.5) << "ML/D = " << phi;
  }
}

// Mattiasson (1981): the cantilever under a tip load P perpendicular to
// the undeformed strip; w/L and u/L at PL^2/D = 1, 2, 5, 10 within 1e-4.
// L/h = 1000: the extensible strip's axial strain P/A ~ k (h/L)^2 / 12
// is below 1e-6 of the inextensible answer; 64 intervals, as the
// axial constraint stiffens coarser grids at this slenderness (membrane
// locking: w/L = 0.8067 at 16 intervals, 0.8105 at 32, 0.81061 at 64 for
// k = 10).
TEST(StripExact, TipLoadMatchesMattiasson1981)
{
  const auto table
      = test::read_csv(std::string(LCEFSI_TEST_DATA_DIR)
                       + "/mattiasson1981_cantilever_tip_load.csv");
  const auto sec = section(1000.0);
  const double L = sec.length;
  ASSERT_EQ(table.at("k").size(), 4u);
  ExactStrip strip(sec, 64);
  for (std::size_t i = 0; i < table.at("k").size(); ++i)
  {
    const double k = table.at("k")[i];
    StripLoad load;
    load.tip_force = {0.0, k * sec.bending_stiffness / (L * L)};
    const auto sol = solve_static(strip, load, {.increments = 5});
    const auto tip = strip.position(sol.q, L);
    const double w = tip[1] / L, u = (L - tip[0]) / L;
    std::printf("k = %g: w/L = %.6f (%.5f), u/L = %.6f (%.5f)\n", k, w,
                table.at("w_over_L")[i], u, table.at("u_over_L")[i]);
    EXPECT_NEAR(w, table.at("w_over_L")[i], 1e-4) << "k = " << k;
    EXPECT_NEAR(u, table.at("u_over_L")[i], 1e-4) << "k = " << k;
  }
}

// A uniform photostrain (stretch e_0, curvature k_0 in the material frame)
// leaves the free strip stress-free on the arc it describes: the tip at
// (1 + e_0) / k_0 (sin k_0 L, 1 - cos k_0 L), here at the main job's tip
// slope (0.76 rad) and beyond a half turn, to the quadrature's round-off
// of a state with no stress (the arc is not a spline: the discrete
// state's error is the grid's, order 4).
TEST(StripExact, UniformPhotostrainIsTheExactArc)
{
  const auto sec = section(500.0);
  const double L = sec.length;
  for (const double slope : {0.76, 4.0})
  {
    test::ConvergenceTable table(
        fmt::format("photostrain arc, slope {}: |tip - exact| / L", slope));
    double finest = 0.0;
    for (const int n : {8, 16, 32, 64})
    {
      ExactStrip strip(sec, n);
      StripLoad load;
      load.spontaneous = {-2e-3, slope / L};
      const auto sol = solve_static(strip, load, {.increments = 4});
      finest = distance(strip.position(sol.q, L), arc_tip(L, -2e-3, slope / L))
               / L;
      table.add(n, finest);
    }
    table.print();
    // the finest grid's error, 4.4e-11 and 8.9e-8 when written: a tenth
    // of the way to the next-coarser grid's at the observed order 4
    EXPECT_LT(finest, slope < 1.0 ? 1e-9 : 1e-6) << "slope " << slope;
    EXPECT_GT(table.last_rate(), 3.5);
  }
}

// Small amplitudes: the strip's tangent at the straight state is the
// linear plate's. (1) The first bending frequencies against the
// Euler-Bernoulli cantilever's roots (tests/data), as the plate's own test;
// (2) a small photo-moment's tip deflection equals the linear spline
// plate's (nu = 0: no anticlastic bending) with the difference of order
// slope^2 (the linearisation error).
TEST(StripExact, SmallAmplitudesAreTheLinearPlates)
{
  const auto beam = test::read_csv(std::string(LCEFSI_TEST_DATA_DIR)
                                   + "/cantilever_beam_eigenvalues.csv");
  const auto sec = section(200.0);
  const double L = sec.length;
  ExactStrip strip(sec, 32);
  ExactStrip::Vector f;
  ExactStrip::Matrix k;
  strip.internal_force(ExactStrip::Vector::Zero(strip.size()), f, &k);
  EXPECT_LT(f.norm(), 1e-14);
  const int nu = strip.u_size(), nw = strip.size() - nu;
  // the axial block decouples at the straight state
  EXPECT_LT(k.block(0, nu, nu, nw).norm(), 1e-12 * k.norm());
  Eigen::GeneralizedSelfAdjointEigenSolver<ExactStrip::Matrix> modes(
      k.block(nu, nu, nw, nw), strip.mass().block(nu, nu, nw, nw));
  for (int m = 0; m < 4; ++m)
  {
    const double beta_l
        = std::sqrt(std::sqrt(modes.eigenvalues()[m] * sec.mass_per_length
                              / sec.bending_stiffness))
          * L;
    // the grid's error at 32 intervals: 5e-6 for the fourth mode
    EXPECT_NEAR(beta_l, beam.at("betaL")[m], 1e-5 * beam.at("betaL")[m])
        << "mode " << m + 1;
  }

  // the linear plate: same D (E h^3 / 12 at nu = 0), a photo moment M_xx
  const double h = 1e-5, width = 1e-3;
  const PlateGeometry g{
      L,   width, h, 1000.0, 12.0 * sec.bending_stiffness / (h * h * h),
      0.0, 0.0};
  SplinePlate plate(g, {32, 2});
  ASSERT_NEAR(plate.flexural_rigidity(), sec.bending_stiffness,
              1e-12 * sec.bending_stiffness);
  double previous = 0.0;
  for (const double slope : {1e-2, 1e-3})
  {
    const double m_ph = -slope / L * sec.bending_stiffness;
    auto fl = plate.create_vector();
    plate.photo_moment_load({m_ph, 0.0, 0.0}, fl);
    const auto wl = test::solve_static(plate, fl.get());
    const double linear = plate.evaluate(wl.vec(), {L, 0.5 * width});
    StripLoad load;
    load.spontaneous = {0.0, -m_ph / sec.bending_stiffness};
    const auto sol = solve_static(strip, load);
    const double exact = strip.position(sol.q, L)[1];
    const double d = std::abs(exact / linear - 1.0);
    std::printf("slope %g: linear tip %.9e m, exact %.9e m, |ratio - 1| "
                "%.3e\n",
                slope, linear, exact, d);
    // the arc's tip over the parabola's: 1 - slope^2 / 12 + ...
    EXPECT_NEAR(d, slope * slope / 12.0, 0.05 * slope * slope / 12.0);
    if (previous > 0.0)
      EXPECT_NEAR(previous / d, 100.0, 5.0);
    previous = d;
  }
}

// Bad input is refused with the value named; a load Newton cannot follow
// in one increment stops with the increment, iteration and residual.
TEST(StripExact, BadInputAndDivergenceAreNamed)
{
  auto sec = section(100.0);
  sec.bending_stiffness = -1.0;
  EXPECT_THROW(ExactStrip(sec, 8), Error);
  EXPECT_THROW(ExactStrip(section(100.0), 0), Error);
  ExactStrip strip(section(100.0), 8);
  StripLoad load;
  load.end_moment = 40.0 * std::numbers::pi * strip.section().bending_stiffness
                    / strip.section().length;
  try
  {
    solve_static(strip, load, {.increments = 1, .max_iterations = 5});
    FAIL() << "twenty turns in one Newton increment converged";
  }
  catch (const Divergence& e)
  {
    const std::string m = e.what();
    EXPECT_NE(m.find("increment 1"), std::string::npos) << m;
    EXPECT_NE(m.find("residual"), std::string::npos) << m;
  }
}

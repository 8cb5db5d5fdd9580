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
#include "plate/StripDynamics.h"
#include "time/Newmark.h"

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

/// The largest relative difference of two matrices over their u-u, u-w,
/// w-u and w-w blocks (the axial blocks are 1e4 times the bending ones).
double block_difference(const ExactStrip::Matrix& a,
                        const ExactStrip::Matrix& b, int nu)
{
  const int n = a.rows(), nw = n - nu;
  double worst = 0.0;
  for (const auto [r, c, nr, nc] :
       {std::array{0, 0, nu, nu}, std::array{0, nu, nu, nw},
        std::array{nu, 0, nw, nu}, std::array{nu, nu, nw, nw}})
    worst
        = std::max(worst, (a.block(r, c, nr, nc) - b.block(r, c, nr, nc)).norm()
                              / b.block(r, c, nr, nc).norm());
  return worst;
}

/// Central differences of a vector function of q.
template <class F>
ExactStrip::Matrix jacobian(F&& f, const ExactStrip::Vector& q, double h)
{
  ExactStrip::Matrix j(q.size(), q.size());
  for (int c = 0; c < q.size(); ++c)
  {
    ExactStrip::Vector qp = q, qm = q;
    qp[c] += h;
    qm[c] -= h;
    j.col(c) = (f(qp) - f(qm)) / (2 * h);
  }
  return j;
}
} // namespace

// The internal force is the energy's gradient and the tangent the force's
// Jacobian, on a strongly bent, stretched, curled state; likewise the
// loads' derivatives and the mean (discrete-gradient) force's derivative
// in q1. Central differences (h = 1e-7 on coefficients ~1e-3) agree to
// their truncation error in each block (the axial blocks are 1e4 times the
// bending ones): 1e-8 asserted, 1e-7 for the mean force's (measured when
// written: 1.4e-8, its Gonzalez correction varies faster).
TEST(StripExact, TangentIsTheEnergysHessian)
{
  ExactStrip strip(section(50.0), 6);
  strip.set_spontaneous({-0.01, 200.0});
  const int nu = strip.u_size();
  ExactStrip::Vector q(strip.size());
  for (int i = 0; i < q.size(); ++i)
    q[i] = 1e-3 * std::sin(1.7 * i + 0.3) * (i < nu ? 0.5 : 1.5);
  ExactStrip::Vector f;
  ExactStrip::Matrix k;
  strip.internal_force(q, f, &k);
  EXPECT_NEAR((k - k.transpose()).norm(), 0.0, 1e-12 * k.norm());
  const double h = 1e-7;
  ExactStrip::Vector gradient(q.size());
  for (int j = 0; j < q.size(); ++j)
  {
    ExactStrip::Vector qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    gradient[j] = (strip.energy(qp) - strip.energy(qm)) / (2 * h);
  }
  EXPECT_LT((gradient - f).head(nu).norm(), 1e-7 * f.head(nu).norm());
  EXPECT_LT((gradient - f).tail(q.size() - nu).norm(),
            1e-7 * f.tail(q.size() - nu).norm());
  auto force = [&](const ExactStrip::Vector& x)
  {
    ExactStrip::Vector r;
    strip.internal_force(x, r, nullptr);
    return r;
  };
  EXPECT_LT(block_difference(jacobian(force, q, h), k, nu), 1e-8);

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
  EXPECT_LT(block_difference(jacobian([&](const ExactStrip::Vector& x)
                                      { return residual(x, nullptr); },
                                      q, h),
                             t, nu),
            1e-8);

  // the mean force of a step q -> q1: the energy difference exactly, its
  // derivative in q1, and the midpoint gradient as q1 -> q
  ExactStrip::Vector q1 = q;
  for (int i = 0; i < q.size(); ++i)
    q1[i] += 4e-4 * std::cos(0.9 * i);
  ExactStrip::Vector fm;
  ExactStrip::Matrix km;
  strip.mean_internal_force(q, q1, fm, &km);
  const double du = strip.energy(q1) - strip.energy(q);
  EXPECT_NEAR((q1 - q).dot(fm), du, 1e-12 * std::abs(du));
  auto mean = [&](const ExactStrip::Vector& x)
  {
    ExactStrip::Vector r;
    strip.mean_internal_force(q, x, r, nullptr);
    return r;
  };
  EXPECT_LT(block_difference(jacobian(mean, q1, h), km, nu), 1e-7);
  ExactStrip::Vector f_same;
  strip.mean_internal_force(q, q, f_same, nullptr);
  EXPECT_LT((f_same - f).norm(), 1e-12 * f.norm());

  // lit by a beam at 0.3 rad from +z: the spontaneous strains follow the
  // surface's tilt (not varied: no energy is the force's potential), and
  // both tangents take that change
  strip.set_beam(std::array{std::sin(0.3), std::cos(0.3)});
  strip.internal_force(q, f, &k);
  EXPECT_LT(block_difference(jacobian(force, q, h), k, nu), 1e-8);
  strip.mean_internal_force(q, q1, fm, &km);
  EXPECT_LT(block_difference(jacobian(mean, q1, h), km, nu), 1e-7);
}

// A uniform photostrain lit by a beam of fixed direction e = +z: the
// spontaneous strains scale with the irradiance factor cos(theta) on the
// tilted surface, so the free strip is stress-free where theta' = k_0
// cos(theta): theta = gd(k_0 s), the Gudermannian, which never passes pi/2
// (the film cannot curl past the light's direction); the tip at
// ([gd(k L) + e tanh(k L)] / k, [ln cosh(k L) + e (1 - sech(k L))] / k)
// with the stretch e cos(theta). Its error converges at order 4, 1e-6 on
// the finest grid.
TEST(StripExact, BeamLitArcIsTheGudermannian)
{
  const auto sec = section(500.0);
  const double L = sec.length, e = -2e-3;
  for (const double slope : {-0.76, -4.0})
  {
    const double k = slope / L, u = k * L;
    const double gd = 2.0 * std::atan(std::tanh(0.5 * u));
    const std::array<double, 2> exact{
        (gd + e * std::tanh(u)) / k,
        (std::log(std::cosh(u)) + e * (1.0 - 1.0 / std::cosh(u))) / k};
    test::ConvergenceTable table(
        fmt::format("beam-lit arc, k_0 L = {}: |tip - exact| / L", slope));
    double finest = 0.0;
    for (const int n : {8, 16, 32, 64})
    {
      ExactStrip strip(sec, n);
      strip.set_beam(std::array{0.0, 1.0});
      StripLoad load;
      load.spontaneous = {e, k};
      const auto sol = solve_static(strip, load, {.increments = 8});
      finest = distance(strip.position(sol.q, L), exact) / L;
      table.add(n, finest);
      if (n == 64)
        EXPECT_NEAR(strip.rotation(sol.q, L), gd, 1e-6);
    }
    table.print();
    EXPECT_LT(finest, 1e-6) << "k_0 L = " << slope;
    EXPECT_GT(table.last_rate(), 3.5) << "k_0 L = " << slope;
  }
}

// The dead loads' generalised forces are their virtual work: f . q = int
// t . (r(s; q) - (s, 0)) ds for a uniform traction t (the clamp's in-plane
// inertia weights), F . (r(L) - (L, 0)) for a tip force, on a random
// state (r is linear in q); the integral by 4-point Gauss per knot
// interval, exact for the cubic displacement.
TEST(StripExact, DeadLoadsAreTheirVirtualWork)
{
  const auto sec = section(100.0);
  ExactStrip strip(sec, 7);
  ExactStrip::Vector q(strip.size());
  for (int i = 0; i < q.size(); ++i)
    q[i] = 1e-4 * std::cos(2.1 * i + 0.4);
  const double L = sec.length, h = L / 7;
  const std::array<double, 2> t{0.7, -1.3};
  double work = 0.0;
  for (int e = 0; e < 7; ++e)
    for (int k = 0; k < 4; ++k)
    {
      const double x = (e + gauss_x[k]) * h;
      const auto r = strip.position(q, x);
      work += gauss_w[k] * h * (t[0] * (r[0] - x) + t[1] * r[1]);
    }
  EXPECT_NEAR(strip.distributed_force(t).dot(q), work,
              1e-14 * std::abs(work) + 1e-20);
  const auto tip = strip.position(q, L);
  EXPECT_NEAR(strip.point_force(L, t).dot(q),
              t[0] * (tip[0] - L) + t[1] * tip[1], 1e-18);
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

namespace
{
/// The strip bent by a tip force P L^2 / D = k, the start of a free swing.
ExactStrip::Vector bent_by_tip_force(ExactStrip& strip, double k)
{
  const auto& s = strip.section();
  StripLoad load;
  load.tip_force = {0.0, k * s.bending_stiffness / (s.length * s.length)};
  return solve_static(strip, load, {.increments = 5}).q;
}

/// Period of the first bending mode of the strip's section [s].
double first_period(const StripSection& s)
{
  const double b = 1.8751040687 / s.length;
  return 2.0 * std::numbers::pi
         / (b * b * std::sqrt(s.bending_stiffness / s.mass_per_length));
}
} // namespace

// A large free swing of the undamped, unloaded strip (L/h = 100, released
// from rest under a tip force PL^2/D = 5: the tip at z = 0.71 L, its
// rotation 1.4 rad), five periods. The energy-conserving scheme keeps the
// energy to its Newton tolerance at 50 steps a period. The trapezoidal
// rule and generalised-alpha (f_int at the alpha level) have no such
// property on a nonlinear system (Simo and Tarnow 1992; Kuhl and Crisfield
// 1999): the unresolved axial modes (155 times the first bending
// frequency) take energy until Newton fails, and that stop names the step
// and the residual; at 400 steps a period they hold the energy to 1e-3.
// Measured when written (largest |E/E0 - 1|): energy-conserving 2.9e-10
// (50 steps a period), 3.6e-10 (100), 1.3e-10 (200), 4.1e-10 (400);
// trapezoidal: stops at step 23 (50 a period, +8 %), 81 (100, +4.9 %),
// 273 (200, +4.1 %), 3.2e-4 at 400; generalised-alpha 0.8: stops at step
// 8 (50), 2.3e-2 (100), 1.4e-3 (200), 4.3e-4 (400).
TEST(StripDynamics, LargeSwingKeepsItsEnergy)
{
  const auto sec = section(100.0);
  ExactStrip strip(sec, 16);
  const ExactStrip::Vector q0 = bent_by_tip_force(strip, 5.0);
  const ExactStrip::Vector v0 = ExactStrip::Vector::Zero(strip.size());
  const double T = first_period(sec);
  struct Result
  {
    double worst = 0.0, rise = 0.0, lowest_tip = 1.0;
    int newton = 0;
    std::string stop;
  };
  auto swing = [&](StripScheme scheme, time::NewmarkParameters p, int per)
  {
    p.max_iterations = 30;
    StripDynamics d(strip, scheme, p);
    d.initialize(q0, v0);
    const double e0 = d.energy();
    double previous = e0;
    Result r;
    for (int i = 0; i < 5 * per; ++i)
    {
      try
      {
        r.newton = std::max(r.newton, d.step(T / per));
      }
      catch (const Divergence& e)
      {
        r.stop = e.what();
        break;
      }
      const double e = d.energy();
      r.worst = std::max(r.worst, std::abs(e / e0 - 1.0));
      r.rise = std::max(r.rise, (e - previous) / e0);
      previous = e;
      r.lowest_tip = std::min(r.lowest_tip, strip.position(d.q(), sec.length)[1]
                                                / sec.length);
    }
    std::printf("%d steps a period: largest |E/E0 - 1| %.3e, largest rise "
                "a step %.3e, lowest tip z/L %.4f, Newton <= %d%s%s\n",
                per, r.worst, r.rise, r.lowest_tip, r.newton,
                r.stop.empty() ? "" : "; stopped: ", r.stop.c_str());
    return r;
  };
  const auto alpha = time::NewmarkParameters::generalized_alpha(0.8);
  std::printf("energy-conserving\n");
  const Result ec = swing(StripScheme::energy_conserving, {}, 50);
  EXPECT_TRUE(ec.stop.empty()) << ec.stop;
  EXPECT_LT(ec.worst, 1e-8);
  // the swing passes the straight state to the mirror of its start
  EXPECT_LT(ec.lowest_tip, -0.7);
  for (const auto& [name, p] :
       {std::pair{"trapezoidal", time::NewmarkParameters{}},
        std::pair{"generalised-alpha 0.8", alpha}})
  {
    std::printf("%s\n", name);
    const Result coarse = swing(StripScheme::newmark, p, 50);
    if (!coarse.stop.empty())
    {
      EXPECT_NE(coarse.stop.find("step"), std::string::npos) << coarse.stop;
      EXPECT_NE(coarse.stop.find("residual"), std::string::npos) << coarse.stop;
    }
    const Result fine = swing(StripScheme::newmark, p, 400);
    EXPECT_TRUE(fine.stop.empty()) << name << ": " << fine.stop;
    EXPECT_LT(fine.worst, 1e-3) << name;
  }
}

// Second order in time: the straight strip struck in its first mode (the
// tip's speed 0.5 L omega_1: a swing to about 0.45 L, smooth, with no
// step in the axial force to ring the axial modes), the tip at t = T_1
// against 8 times the finest step; the energy-conserving scheme at 40 ..
// 320 steps a period, the trapezoidal rule likewise.
TEST(StripDynamics, SecondOrderInTime)
{
  const auto sec = section(100.0);
  ExactStrip strip(sec, 8);
  const double T = first_period(sec), L = sec.length;
  ExactStrip::Vector f;
  ExactStrip::Matrix k;
  const ExactStrip::Vector zero = ExactStrip::Vector::Zero(strip.size());
  strip.internal_force(zero, f, &k);
  const int nu = strip.u_size(), nw = strip.size() - nu;
  Eigen::GeneralizedSelfAdjointEigenSolver<ExactStrip::Matrix> modes(
      k.block(nu, nu, nw, nw), strip.mass().block(nu, nu, nw, nw));
  ExactStrip::Vector v0 = zero;
  v0.tail(nw) = modes.eigenvectors().col(0);
  v0 *= 0.5 * L * 2.0 * std::numbers::pi / T
        / std::abs(strip.position(v0, L)[1]);
  for (const auto scheme :
       {StripScheme::energy_conserving, StripScheme::newmark})
  {
    auto tip = [&](int steps)
    {
      time::NewmarkParameters p;
      p.max_iterations = 30;
      StripDynamics d(strip, scheme, p);
      d.initialize(zero, v0);
      for (int i = 0; i < steps; ++i)
        d.step(T / steps);
      return strip.position(d.q(), L);
    };
    const auto reference = tip(8 * 320);
    test::ConvergenceTable table(
        scheme == StripScheme::newmark
            ? "trapezoidal: |tip - tip_ref| / L"
            : "energy-conserving: |tip - tip_ref| / L");
    for (const int steps : {40, 80, 160, 320})
      table.add(steps, distance(tip(steps), reference) / L);
    table.print();
    EXPECT_NEAR(table.fitted_order(), 2.0, 0.3);
  }
}

// Small amplitudes: released from a photo-bent shape of tip slope 1e-3,
// the strip's tip history equals the linear spline plate's (nu = 0, the
// same D and rho h, the same Newmark steps) to the linearisation error,
// a relative O(slope^2).
TEST(StripDynamics, SmallAmplitudeIsTheLinearPlates)
{
  const auto sec = section(100.0);
  const double L = sec.length, slope = 1e-3;
  ExactStrip strip(sec, 16);
  StripLoad photo;
  photo.spontaneous = {0.0, slope / L};
  const ExactStrip::Vector q0 = solve_static(strip, photo).q;
  strip.set_spontaneous({});

  const double h = 1e-5, width = 1e-3;
  const PlateGeometry g{L,
                        width,
                        h,
                        sec.mass_per_length / h,
                        12.0 * sec.bending_stiffness / (h * h * h),
                        0.0,
                        0.0};
  SplinePlate plate(g, {16, 1});
  auto f = plate.create_vector();
  plate.photo_moment_load({-slope / L * sec.bending_stiffness, 0.0, 0.0}, f);
  auto u0 = test::solve_static(plate, f.get());
  auto zero = plate.create_vector();
  time::Newmark linear(plate.mass(), nullptr, plate.stiffness());
  linear.initialize(u0.vec(), zero.get(), zero.get());

  StripDynamics exact(strip, StripScheme::newmark);
  exact.initialize(q0, ExactStrip::Vector::Zero(strip.size()));
  const double dt = first_period(sec) / 40.0;
  const double amplitude = 0.5 * slope * L;
  double worst = 0.0;
  for (int i = 0; i < 120; ++i)
  {
    linear.step(dt, zero.get());
    exact.step(dt);
    worst = std::max(worst,
                     std::abs(strip.position(exact.q(), L)[1]
                              - plate.evaluate(linear.u(), {L, 0.5 * width})));
  }
  std::printf("small swing: largest tip difference %.3e of the amplitude\n",
              worst / amplitude);
  EXPECT_LT(worst, 10.0 * slope * slope * amplitude);
}

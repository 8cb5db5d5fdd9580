// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [time] Newmark (average acceleration) on the spline plate: energy
// conservation, second order in dt, modal damping decay.
#include "../common/ConvergenceTable.h"
#include "../common/plate_helpers.h"
#include "common/error.h"
#include "plate/SplinePlate.h"
#include "plate/modes.h"
#include "time/Newmark.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <numbers>

using namespace lcefsi;
using namespace lcefsi::plate;
using dolfinx::la::petsc::Vector;

namespace
{
PlateGeometry film(double damping)
{
  return {5e-3, 1e-3, 50e-6, 1000.0, 2e9, 0.33, damping};
}

} // namespace

TEST(Newmark, UndampedEnergyIsConserved)
{
  // Free vibration from the static shape under a tip-heavy pressure (all
  // modes excited): average acceleration conserves E = v^T M v/2 + u^T K u/2
  // exactly in exact arithmetic; round-off only.
  SplinePlate p(film(0.0), {8, 8});
  const auto modes = natural_modes(p, 1);
  Vector f(p.create_vector().release(), false),
      u0(p.create_vector().release(), false),
      v0(p.create_vector().release(), false),
      zero(p.create_vector().release(), false);
  p.pressure_load([](Point x) { return 1.0 + 1e3 * x[0]; }, f.vec());
  VecCopy(test::solve_static(p, f.vec()).vec(), u0.vec());

  time::Newmark nm(p.mass(), nullptr, p.stiffness());
  nm.initialize(u0.vec(), v0.vec(), zero.vec());
  const double e0 = test::energy(p, u0.vec(), v0.vec());
  const double dt = 2 * std::numbers::pi / modes[0].omega / 40;
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n)
  {
    nm.step(dt, zero.vec());
    if (n % 50 == 49)
      worst = std::max(worst,
                       std::abs(test::energy(p, nm.u(), nm.v()) / e0 - 1.0));
  }
  worst = std::max(worst, std::abs(test::energy(p, nm.u(), nm.v()) / e0 - 1.0));
  std::printf("energy drift over 1000 steps: %.2e\n", worst);
  EXPECT_LT(worst, 1e-10);
}

TEST(Newmark, SecondOrderInTime)
{
  // u0 = phi_1 + 0.3 phi_2, v0 = 0, no load: the exact semi-discrete tip
  // history is sum_i c_i phi_i(tip) cos(omega_i t). Modes from a dense
  // generalised eigensolver, so the start holds no other modes to round-off.
  SplinePlate p(film(0.0), {8, 4});
  const Eigen::MatrixXd M = test::dense(p.mass()),
                        K = test::dense(p.stiffness());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
  const Eigen::VectorXd phi1 = es.eigenvectors().col(0),
                        phi2 = es.eigenvectors().col(1);
  const double om1 = std::sqrt(es.eigenvalues()[0]),
               om2 = std::sqrt(es.eigenvalues()[1]);
  const Point tip = {5e-3, 0.5e-3};
  Vector u0(p.create_vector().release(), false),
      v0(p.create_vector().release(), false),
      zero(p.create_vector().release(), false),
      s1(p.create_vector().release(), false),
      s2(p.create_vector().release(), false);
  test::assign(u0.vec(), phi1 + 0.3 * phi2);
  test::assign(s1.vec(), phi1);
  test::assign(s2.vec(), phi2);
  const double w1 = p.evaluate(s1.vec(), tip), w2 = p.evaluate(s2.vec(), tip);
  const double T1 = 2 * std::numbers::pi / om1;
  // An end time where neither mode sits at a phase that hides the
  // leading-order phase error (sin(omega t) far from 0).
  const double t_end = 1.37 * T1;
  const double exact
      = w1 * std::cos(om1 * t_end) + 0.3 * w2 * std::cos(om2 * t_end);
  const double scale = std::abs(w1) + 0.3 * std::abs(w2);
  test::ConvergenceTable t("Newmark tip error at t = 1.37 T_1, relative");
  for (int steps_per_t1 : {400, 800, 1600, 3200})
  {
    time::Newmark nm(p.mass(), nullptr, p.stiffness());
    nm.initialize(u0.vec(), v0.vec(), zero.vec());
    const int n = static_cast<int>(std::lround(1.37 * steps_per_t1));
    for (int k = 0; k < n; ++k)
      nm.step(t_end / n, zero.vec());
    t.add(steps_per_t1, std::abs(p.evaluate(nm.u(), tip) - exact) / scale);
  }
  t.print();
  EXPECT_GT(t.fitted_order(), 1.8);
  EXPECT_LT(t.fitted_order(), 2.2);
}

TEST(Newmark, GeneralizedAlphaIsSecondOrderForEveryRhoInfinity)
{
  // The same free vibration with generalised-alpha over the whole range of
  // time.rho_infinity, its ends included: second order for every rho (its
  // dissipation of the resolved modes is O((omega dt)^3) per step). rho < 0.41
  // gives beta > 1/2 and gamma > 1, outside the classical Newmark bounds.
  SplinePlate p(film(0.0), {8, 4});
  const Eigen::MatrixXd M = test::dense(p.mass()),
                        K = test::dense(p.stiffness());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
  const Eigen::VectorXd phi1 = es.eigenvectors().col(0);
  const double om1 = std::sqrt(es.eigenvalues()[0]);
  const Point tip = {5e-3, 0.5e-3};
  Vector u0(p.create_vector().release(), false),
      v0(p.create_vector().release(), false),
      zero(p.create_vector().release(), false);
  test::assign(u0.vec(), phi1);
  const double w1 = p.evaluate(u0.vec(), tip);
  const double t_end = 1.37 * 2 * std::numbers::pi / om1;
  const double exact = w1 * std::cos(om1 * t_end);
  for (double rho : {0.0, 0.2, 0.4, 0.6, 0.8, 1.0})
  {
    test::ConvergenceTable t(
        fmt::format("generalised-alpha (rho_inf {}) tip error, relative", rho));
    for (int steps : {200, 400, 800, 1600})
    {
      time::Newmark nm(p.mass(), nullptr, p.stiffness(),
                       time::NewmarkParameters::generalized_alpha(rho));
      nm.initialize(u0.vec(), v0.vec(), zero.vec());
      for (int k = 0; k < steps; ++k)
        nm.step(t_end / steps, zero.vec());
      t.add(steps, std::abs(p.evaluate(nm.u(), tip) - exact) / std::abs(w1));
    }
    t.print();
    EXPECT_GT(t.fitted_order(), 1.8) << "rho_inf " << rho;
    EXPECT_LT(t.fitted_order(), 2.2) << "rho_inf " << rho;
  }
}

TEST(Newmark, ParameterBoundsBelongToTheMethod)
{
  // generalised-alpha for every rho_inf in [0, 1] is accepted (its own
  // stability bounds), while classical Newmark keeps beta <= 1/2
  for (int m = 0; m <= 20; ++m)
    EXPECT_NO_THROW(
        time::validate(time::NewmarkParameters::generalized_alpha(m / 20.0)))
        << "rho_inf " << m / 20.0;
  time::NewmarkParameters bad;
  bad.beta = 0.7;
  EXPECT_THROW(time::validate(bad), Error);
  // alpha_m > alpha_f, or beta below 1/4 + (alpha_f - alpha_m)/2: unstable
  auto p = time::NewmarkParameters::generalized_alpha(0.5);
  p.alpha_m = p.alpha_f + 0.1;
  EXPECT_THROW(time::validate(p), Error);
  p = time::NewmarkParameters::generalized_alpha(0.5);
  p.beta = 0.2;
  EXPECT_THROW(time::validate(p), Error);
}

TEST(Newmark, GeneralizedAlphaParameters)
{
  // Chung and Hulbert (1993): rho_inf = 1 is the trapezoidal rule
  // (beta 1/4, gamma 1/2, alpha_m = alpha_f = 1/2); rho_inf = 0 is the
  // asymptotically annihilating case (alpha_m = -1, alpha_f = 0, gamma 3/2,
  // beta 1)
  const auto one = time::NewmarkParameters::generalized_alpha(1.0);
  EXPECT_DOUBLE_EQ(one.alpha_m, 0.5);
  EXPECT_DOUBLE_EQ(one.alpha_f, 0.5);
  EXPECT_DOUBLE_EQ(one.gamma, 0.5);
  EXPECT_DOUBLE_EQ(one.beta, 0.25);
  const auto zero = time::NewmarkParameters::generalized_alpha(0.0);
  EXPECT_DOUBLE_EQ(zero.alpha_m, -1.0);
  EXPECT_DOUBLE_EQ(zero.alpha_f, 0.0);
  EXPECT_DOUBLE_EQ(zero.gamma, 1.5);
  EXPECT_DOUBLE_EQ(zero.beta, 1.0);
  EXPECT_THROW(time::NewmarkParameters::generalized_alpha(1.5), Error);
}

TEST(Newmark, DampedDecayMatchesModalDampingRatio)
{
  // Q = c K: mode 1 decays with zeta = c omega_1 / 2. Start in mode 1 and
  // measure the logarithmic decrement of the tip peaks.
  const double zeta_target = 0.02;
  SplinePlate p0(film(0.0), {8, 4});
  const double omega1 = natural_modes(p0, 1)[0].omega;
  const double c = 2 * zeta_target / omega1;
  SplinePlate p(film(c), {8, 4});
  const auto modes = natural_modes(p, 1);
  Vector v0(p.create_vector().release(), false),
      zero(p.create_vector().release(), false);
  time::Newmark nm(p.mass(), p.damping(), p.stiffness());
  nm.initialize(modes[0].shape.vec(), v0.vec(), zero.vec());
  const Point tip = {5e-3, 0.5e-3};
  const double T = 2 * std::numbers::pi / omega1;
  const int per = 400;
  std::vector<double> w = {p.evaluate(nm.u(), tip)};
  for (int k = 0; k < 8 * per; ++k)
  {
    nm.step(T / per, zero.vec());
    w.push_back(p.evaluate(nm.u(), tip));
  }
  // Peaks with parabolic refinement.
  std::vector<double> peaks;
  for (std::size_t i = 1; i + 1 < w.size(); ++i)
    if (w[i] > w[i - 1] && w[i] >= w[i + 1] && w[i] > 0)
    {
      const double a = w[i - 1], b = w[i], cc = w[i + 1];
      const double s = 0.5 * (a - cc) / (a - 2 * b + cc);
      peaks.push_back(b - 0.25 * (a - cc) * s);
    }
  ASSERT_GE(peaks.size(), 6u);
  const double delta = std::log(peaks[1] / peaks.back()) / (peaks.size() - 2);
  const double zeta
      = delta
        / std::sqrt(4 * std::numbers::pi * std::numbers::pi + delta * delta);
  std::printf("damped decay: zeta measured %.6f, c omega_1 / 2 = %.6f\n", zeta,
              0.5 * c * modes[0].omega);
  EXPECT_NEAR(zeta / (0.5 * c * modes[0].omega), 1.0, 0.01);
}

// Transactional steps, as a coupled run tries a step several times before it
// keeps it: a trial solved again from the accepted level gives exactly the
// plain step's answer whatever was tried before, reject_step() shows level n
// again, and restore() of a saved level repeats the steps that followed it
// exactly. Newmark and generalised-alpha (which also keeps f_n), damped.
TEST(Newmark, TransactionalStepsRepeatExactly)
{
  SplinePlate p(film(2.5e-4), {8, 4});
  const auto modes = natural_modes(p, 1);
  const double dt = 0.05 * 2 * std::numbers::pi / modes[0].omega;
  Vector f(p.create_vector().release(), false),
      wrong(p.create_vector().release(), false),
      v0(p.create_vector().release(), false),
      zero(p.create_vector().release(), false);
  p.photo_moment_load({1e-3, 2e-4, 0.0}, f.vec());
  VecCopy(f.vec(), wrong.vec());
  VecScale(wrong.vec(), -3.0);
  auto max_diff = [](Vec a, Vec b)
  {
    petsc::OwnedVec d;
    VecDuplicate(a, d.out());
    VecWAXPY(d, -1.0, b, a);
    PetscReal n;
    VecNorm(d, NORM_INFINITY, &n);
    return static_cast<double>(n);
  };
  for (const auto& params : {time::NewmarkParameters{},
                             time::NewmarkParameters::generalized_alpha(0.5)})
  {
    time::Newmark plain(p.mass(), p.damping(), p.stiffness(), params);
    time::Newmark tried(p.mass(), p.damping(), p.stiffness(), params);
    plain.initialize(modes[0].shape.vec(), v0.vec(), zero.vec());
    tried.initialize(modes[0].shape.vec(), v0.vec(), zero.vec());
    time::NewmarkState at5;
    std::vector<double> u10_first;
    for (int n = 1; n <= 10; ++n)
    {
      plain.step(dt, f.vec());
      // a wrong trial, rejected; another wrong one, then the right one
      tried.solve_step(dt, wrong.vec());
      tried.reject_step();
      if (n > 1)
        EXPECT_EQ(max_diff(tried.u(), plain.u()) > 0.0, true); // level n
      tried.solve_step(dt, wrong.vec());
      tried.solve_step(dt, f.vec());
      tried.accept_step();
      EXPECT_EQ(max_diff(tried.u(), plain.u()), 0.0) << "step " << n;
      EXPECT_EQ(max_diff(tried.v(), plain.v()), 0.0) << "step " << n;
      EXPECT_EQ(max_diff(tried.a(), plain.a()), 0.0) << "step " << n;
      if (n == 5)
        at5 = tried.save();
    }
    EXPECT_EQ(tried.steps(), 10);
    Vector u10(p.create_vector().release(), false);
    VecCopy(tried.u(), u10.vec());
    // back to step 5 and the same five steps again
    tried.restore(at5);
    EXPECT_EQ(tried.steps(), 5);
    for (int n = 6; n <= 10; ++n)
      tried.step(dt, f.vec());
    EXPECT_EQ(max_diff(tried.u(), u10.vec()), 0.0);
  }
}

// Newmark's discrete energy identity, the balance a coupled run's film side
// sums: with average acceleration and any loads f_n, step by step
//   E_(n+1) - E_n = (f_n + f_(n+1)) / 2 . (u_(n+1) - u_n)
//                   - (u_(n+1) - u_n) . C (u_(n+1) - u_n) / dt
// (E = v M v / 2 + u K u / 2) exactly, so a run's film-side energy balance
// closes to round-off whatever the loads are: it checks the integrator,
// not where the loads came from. Damped film, loads of changing shape and
// sign each step (a gas's load would be one such sequence).
TEST(Newmark, EnergyChangeIsTheLoadsWorkLessTheDissipation)
{
  SplinePlate p(film(2.5e-4), {8, 4});
  Vector u0(p.create_vector().release(), false),
      v0(p.create_vector().release(), false),
      f0(p.create_vector().release(), false),
      f1(p.create_vector().release(), false),
      du(p.create_vector().release(), false),
      work(p.create_vector().release(), false);
  time::Newmark nm(p.mass(), p.damping(), p.stiffness());
  nm.initialize(u0.vec(), v0.vec(), f0.vec());
  const double omega1 = natural_modes(p, 1)[0].omega;
  const double dt = 2 * std::numbers::pi / omega1 / 30;
  double e_prev = test::energy(p, nm.u(), nm.v());
  double loads = 0.0, damped = 0.0, worst = 0.0, scale = 0.0;
  for (int n = 1; n <= 200; ++n)
  {
    const double a = std::sin(0.37 * n), b = std::cos(1.3 * n);
    p.pressure_load([&](Point x) { return a + 3e3 * b * x[0]; }, f1.vec());
    VecCopy(nm.u(), du.vec());
    nm.step(dt, f1.vec());
    VecAYPX(du.vec(), -1.0, nm.u());
    PetscScalar w0, w1, c;
    VecDot(f0.vec(), du.vec(), &w0);
    VecDot(f1.vec(), du.vec(), &w1);
    MatMult(p.damping(), du.vec(), work.vec());
    VecDot(du.vec(), work.vec(), &c);
    const double step_loads = 0.5 * (w0 + w1), step_damped = c / dt;
    loads += step_loads;
    damped += step_damped;
    const double e = test::energy(p, nm.u(), nm.v());
    worst = std::max(worst, std::abs(e - e_prev - step_loads + step_damped));
    scale = std::max(scale, std::abs(step_loads) + std::abs(step_damped) + e);
    e_prev = e;
    VecCopy(f1.vec(), f0.vec());
  }
  std::printf("energy identity: worst step %.2e of the step's terms; "
              "loads %.4e J, damped %.4e J\n",
              worst / scale, loads, damped);
  ASSERT_GT(damped, 0.0);
  // a step's terms are sums of a few hundred products: 1e-12 of them
  EXPECT_LT(worst, 1e-12 * scale);
}

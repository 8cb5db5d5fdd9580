// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [coupling] The coupling accelerations on maps with known answers and on
// fake participants (a mass-spring structure and an analytic added-mass
// "fluid"), as preCICE tests its coupling schemes. The problems whose
// iteration counts are asserted run with their interface vector split over
// MPI_COMM_WORLD (a block of rows per rank) and whole on MPI_COMM_SELF: the
// counts must agree.
#include "common/error.h"
#include "coupling/coupling.h"
#include "driver/ledger.h"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <functional>
#include <gtest/gtest.h>
#include <limits>
#include <mpi.h>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace lcefsi;
using namespace lcefsi::coupling;

namespace
{

int rank_of(MPI_Comm comm)
{
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}

int size_of(MPI_Comm comm)
{
  int s = 0;
  MPI_Comm_size(comm, &s);
  return s;
}

/// Block partition of n global rows over comm: this rank's first row and
/// the counts of all ranks.
struct Split
{
  Split(int n, MPI_Comm c) : comm(c)
  {
    const int size = size_of(c);
    for (int r = 0; r < size; ++r)
    {
      counts.push_back(n / size + (r < n % size ? 1 : 0));
      offsets.push_back(r == 0 ? 0 : offsets.back() + counts[r - 1]);
    }
    offset = offsets[rank_of(c)];
    count = counts[rank_of(c)];
  }
  Eigen::VectorXd local(const Eigen::VectorXd& global) const
  {
    return global.segment(offset, count);
  }
  Eigen::VectorXd gather(const Eigen::VectorXd& local) const
  {
    Eigen::VectorXd g(offsets.back() + counts.back());
    MPI_Allgatherv(local.data(), count, MPI_DOUBLE, g.data(), counts.data(),
                   offsets.data(), MPI_DOUBLE, comm);
    return g;
  }
  MPI_Comm comm;
  int offset = 0, count = 0;
  std::vector<int> counts, offsets;
};

/// Q diag(eigenvalues) Q^T with Q a random orthogonal matrix (QR of a
/// Gaussian matrix; fixed seed, the same on every rank).
Eigen::MatrixXd symmetric_with_spectrum(const Eigen::VectorXd& eigenvalues,
                                        unsigned seed, Eigen::MatrixXd* q_out)
{
  const Eigen::Index n = eigenvalues.size();
  std::mt19937 gen(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd g(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i)
      g(i, j) = normal(gen);
  const Eigen::MatrixXd q
      = Eigen::HouseholderQR<Eigen::MatrixXd>(g).householderQ()
        * Eigen::MatrixXd::Identity(n, n);
  if (q_out)
    *q_out = q;
  return q * eigenvalues.asDiagonal() * q.transpose();
}

/// The affine map x -> A x + b on the rows this rank owns.
FixedPointMap affine_map(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                         const Split& split)
{
  return [&a, &b, &split](const Eigen::VectorXd& x)
  {
    const Eigen::VectorXd xg = split.gather(x);
    return Eigen::VectorXd(a.middleRows(split.offset, split.count) * xg
                           + split.local(b));
  };
}

bool message_names(const lcefsi::Error& e, const std::string& what)
{
  return std::string(e.what()).find(what) != std::string::npos;
}

CouplingParameters with(AccelerationKind kind, double omega = 0.1)
{
  CouplingParameters p;
  p.acceleration = kind;
  p.initial_relaxation = omega;
  return p;
}

} // namespace

// ---------------------------------------------------------------- parameters

TEST(Coupling, ValidateNamesTheBadField)
{
  const CouplingParameters good;
  EXPECT_NO_THROW(validate(good));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case
  {
    std::function<void(CouplingParameters&)> spoil;
    const char* field;
  };
  const std::vector<Case> cases = {
      {[](auto& p) { p.filter_epsilon = 0.0; }, "filter_epsilon"},
      {[](auto& p) { p.filter_epsilon = 1.0; }, "filter_epsilon"},
      {[](auto& p) { p.filter_epsilon = -1e-3; }, "filter_epsilon"},
      {[=](auto& p) { p.filter_epsilon = nan; }, "filter_epsilon"},
      {[](auto& p) { p.rtol = 0.0; }, "rtol"},
      {[](auto& p) { p.rtol = 1.0; }, "rtol"},
      {[=](auto& p) { p.rtol = nan; }, "rtol"},
      {[](auto& p) { p.atol = -1e-12; }, "atol"},
      {[=](auto& p) { p.atol = inf; }, "atol"},
      {[](auto& p) { p.initial_relaxation = 0.0; }, "initial_relaxation"},
      {[](auto& p) { p.initial_relaxation = 2.0; }, "initial_relaxation"},
      {[=](auto& p) { p.initial_relaxation = nan; }, "initial_relaxation"},
      {[](auto& p) { p.aitken_initial_omega = 0.0; }, "aitken_initial_omega"},
      {[](auto& p) { p.aitken_initial_omega = 1.5; }, "aitken_initial_omega"},
      {[](auto& p) { p.max_columns = 0; }, "max_columns"},
      {[](auto& p) { p.reuse_steps = -1; }, "reuse_steps"},
      {[](auto& p) { p.max_iterations = 0; }, "max_iterations"},
  };
  for (const auto& c : cases)
  {
    CouplingParameters p;
    c.spoil(p);
    try
    {
      validate(p);
      ADD_FAILURE() << "validate() accepted a bad " << c.field;
    }
    catch (const lcefsi::Error& e)
    {
      EXPECT_TRUE(message_names(e, std::string("coupling.") + c.field))
          << e.what();
    }
  }
  // the factory validates too
  CouplingParameters p;
  p.filter_epsilon = 2.0;
  EXPECT_THROW(make_acceleration(p, MPI_COMM_WORLD), lcefsi::Error);
}

TEST(Coupling, ConvergenceMeasureEdgeCases)
{
  for (MPI_Comm comm : {MPI_COMM_SELF, MPI_COMM_WORLD})
  {
    // 3 unknowns split over the ranks: on 2 ranks rank 1 owns one, on 4 a
    // rank owns none
    const Split s(3, comm);
    const ConvergenceMeasure m(1e-6, 1e-12, comm);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(s.count);

    // zero vectors: residual 0 meets both tests
    auto st = m.measure(zero, zero);
    EXPECT_EQ(st.residual, 0.0);
    EXPECT_EQ(st.relative, 0.0);
    EXPECT_TRUE(st.relative_met && st.absolute_met && st.converged);

    // x̃ = 0 (interface at rest), x != 0: the relative test cannot pass;
    // the absolute floor decides
    const Eigen::VectorXd tiny = s.local(Eigen::Vector3d(3e-13, 0.0, 4e-13));
    st = m.measure(tiny, zero);
    EXPECT_DOUBLE_EQ(st.residual, 5e-13);
    EXPECT_TRUE(std::isinf(st.relative));
    EXPECT_FALSE(st.relative_met);
    EXPECT_TRUE(st.absolute_met && st.converged);
    st = m.measure(Eigen::VectorXd(1e3 * tiny), zero);
    EXPECT_FALSE(st.absolute_met || st.converged);

    // relative met, absolute not: converged (either test stops)
    const Eigen::VectorXd big = s.local(Eigen::Vector3d(3.0, 0.0, 4.0));
    const Eigen::VectorXd near
        = s.local(Eigen::Vector3d(3.0 + 3e-7, 0.0, 4.0 + 4e-7));
    st = m.measure(near, big);
    EXPECT_NEAR(st.relative, 1e-7, 1e-15);
    EXPECT_TRUE(st.relative_met);
    EXPECT_FALSE(st.absolute_met);
    EXPECT_TRUE(st.converged);
    // neither
    st = m.measure(Eigen::VectorXd(big * 1.001), big);
    EXPECT_FALSE(st.relative_met || st.absolute_met || st.converged);

    // a NaN on one rank's entry is seen by all and never converges
    Eigen::VectorXd bad = s.local(
        Eigen::Vector3d(0.0, 0.0, std::numeric_limits<double>::quiet_NaN()));
    st = m.measure(zero, bad);
    EXPECT_TRUE(std::isnan(st.residual));
    EXPECT_FALSE(st.converged);
  }
  EXPECT_THROW(ConvergenceMeasure(0.0, 0.0, MPI_COMM_WORLD), lcefsi::Error);
  EXPECT_THROW(ConvergenceMeasure(1e-6, -1.0, MPI_COMM_WORLD), lcefsi::Error);
}

// ------------------------------------------------------------- affine maps

namespace
{
/// The affine test map: n = 20 unknowns, A symmetric with eigenvalues
/// evenly spread over [-3, 0.9] (spectral radius 3: Gauss-Seidel diverges;
/// I - A has eigenvalues in [0.1, 4], condition number 40), b Gaussian.
/// The spectrum is the reference script's (notes/coupling-checks).
struct AffineProblem
{
  static constexpr int n = 20;
  static constexpr double spectral_radius = 3.0;
  AffineProblem()
  {
    a = symmetric_with_spectrum(
        Eigen::VectorXd::LinSpaced(n, -spectral_radius, 0.3 * spectral_radius),
        7, nullptr);
    std::mt19937 gen(11);
    std::normal_distribution<double> normal;
    b.resize(n);
    for (int i = 0; i < n; ++i)
      b(i) = normal(gen);
    fixed_point = (Eigen::MatrixXd::Identity(n, n) - a).lu().solve(b);
  }
  Eigen::MatrixXd a;
  Eigen::VectorXd b, fixed_point;
};
} // namespace

TEST(Coupling, IqnIlsIsGmresOnAnAffineMap)
{
  // With full memory and no filter IQN-ILS on an affine map is GMRES
  // (Degroote et al. 2009): after the relaxation step, n secant columns
  // span the space, so x^{n+1}, the (n+1)-th update, is the fixed point and
  // the (n+2)-th map evaluation confirms it. rtol = 1e-13: the relative
  // residual reached at x^{n+1} is 1e-15..1e-14 (round-off of a
  // condition-40 system), so the test stops there and the error is below
  // cond(I - A) rtol |x| = 4e-12 |x| < 1e-10.
  const AffineProblem prob;
  CouplingParameters p = with(AccelerationKind::IqnIls);
  p.filter = QrFilter::None;
  p.reuse_steps = 0;
  p.rtol = 1e-13;
  p.max_iterations = 100;
  std::vector<int> counts;
  for (MPI_Comm comm : {MPI_COMM_SELF, MPI_COMM_WORLD})
  {
    const Split s(AffineProblem::n, comm);
    const auto out = iterate(affine_map(prob.a, prob.b, s),
                             Eigen::VectorXd::Zero(s.count), p, comm);
    ASSERT_TRUE(out.converged);
    EXPECT_LE(out.iterations, AffineProblem::n + 2);
    counts.push_back(out.iterations);
    const double err
        = (s.gather(out.x) - prob.fixed_point).lpNorm<Eigen::Infinity>();
    EXPECT_LT(err, 1e-10);
    if (rank_of(comm) == 0 && comm == MPI_COMM_WORLD)
      std::printf("  affine n = %d, rho = %g: IQN-ILS %d iterations "
                  "(bound n + 2 = %d), max error %.1e\n",
                  AffineProblem::n, AffineProblem::spectral_radius,
                  out.iterations, AffineProblem::n + 2, err);
  }
  EXPECT_EQ(counts[0], counts[1]) << "serial and split runs differ";

  // Plain Gauss-Seidel diverges (amplification 3): stopped by the growth
  // rule, not by a NaN.
  const Split s(AffineProblem::n, MPI_COMM_WORLD);
  CouplingParameters gs = with(AccelerationKind::Constant, 1.0);
  gs.max_iterations = 100;
  try
  {
    iterate(affine_map(prob.a, prob.b, s), Eigen::VectorXd::Zero(s.count), gs,
            MPI_COMM_WORLD);
    ADD_FAILURE() << "Gauss-Seidel did not diverge";
  }
  catch (const lcefsi::Divergence& e)
  {
    EXPECT_TRUE(message_names(e, "has not decreased for 5 iterations"))
        << e.what();
  }
}

TEST(Coupling, IqnIlsFiltersOnAnAffineMap)
{
  // The filters must not cost the GMRES property where no column is nearly
  // dependent: on this condition-40 map QR2 at preCICE's 1e-2 and QR1 at
  // 1e-6 filter none (measured, printed) and keep the n + 2 bound.
  const AffineProblem prob;
  const Split s(AffineProblem::n, MPI_COMM_WORLD);
  for (auto [filter, eps] :
       {std::pair{QrFilter::Qr1, 1e-6}, std::pair{QrFilter::Qr2, 1e-2}})
  {
    CouplingParameters p = with(AccelerationKind::IqnIls);
    p.filter = filter;
    p.filter_epsilon = eps;
    p.reuse_steps = 0;
    p.rtol = 1e-12;
    p.max_iterations = 100;
    IqnIls acc(p, MPI_COMM_WORLD);
    const auto out
        = iterate(affine_map(prob.a, prob.b, s), Eigen::VectorXd::Zero(s.count),
                  acc, p, MPI_COMM_WORLD);
    ASSERT_TRUE(out.converged) << acc.name();
    EXPECT_LE(out.iterations, AffineProblem::n + 2) << acc.name();
    EXPECT_LT((s.gather(out.x) - prob.fixed_point).lpNorm<Eigen::Infinity>(),
              1e-9);
    if (rank_of(MPI_COMM_WORLD) == 0)
      std::printf("  affine n = %d: %s %d iterations, %ld columns filtered\n",
                  AffineProblem::n, acc.name().c_str(), out.iterations,
                  acc.n_filtered());
  }
}

TEST(Coupling, IqnIlsReusesOnlyConvergedStepsAndNeverOnThePredictor)
{
  // solids4foam's lessons (notes/coupling.md): the secant pairs of a step
  // accepted unconverged are dropped, and reused columns are never applied
  // to a step's first (predictor) residual.
  const AffineProblem prob;
  const Split s(AffineProblem::n, MPI_COMM_WORLD);
  const FixedPointMap map = affine_map(prob.a, prob.b, s);
  CouplingParameters p = with(AccelerationKind::IqnIls);
  p.filter = QrFilter::None; // keep every independent column
  p.reuse_steps = 10;
  p.rtol = 1e-3;
  p.max_iterations = 100;
  IqnIls acc(p, MPI_COMM_WORLD);

  // step 1 converges: one column per update after the first relaxation
  const auto step1
      = iterate(map, Eigen::VectorXd::Zero(s.count), acc, p, MPI_COMM_WORLD);
  ASSERT_TRUE(step1.converged);
  const int columns1 = step1.iterations - 2;
  ASSERT_GT(columns1, 0);
  ASSERT_LT(columns1 + 2, AffineProblem::n); // all stay independent

  // step 2 stops after 3 evaluations, unconverged, having added a column
  CouplingParameters short_step = p;
  short_step.max_iterations = 3;
  const Eigen::VectorXd x2 = s.local(Eigen::VectorXd::Constant(prob.n, 0.3));
  ASSERT_FALSE(iterate(map, x2, acc, short_step, MPI_COMM_WORLD).converged);

  // step 3: iteration 0 is the plain relaxation, bit for bit
  const Eigen::VectorXd x0 = s.local(Eigen::VectorXd::LinSpaced(prob.n, -1, 1));
  const Eigen::VectorXd xt0 = map(x0);
  const Eigen::VectorXd x1 = acc.accelerate(x0, xt0);
  EXPECT_EQ(acc.n_columns_used(), 0);
  EXPECT_EQ((x1 - (x0 + p.initial_relaxation * (xt0 - x0))).norm(), 0.0);
  // iteration 1: its own column and step 1's, not step 2's
  acc.accelerate(x1, map(x1));
  EXPECT_EQ(acc.n_columns_used(), 1 + columns1);

  // the column limit holds whatever is stored
  CouplingParameters few = p;
  few.max_columns = 3;
  IqnIls limited(few, MPI_COMM_WORLD);
  iterate(map, Eigen::VectorXd::Zero(s.count), limited, p, MPI_COMM_WORLD);
  limited.accelerate(x0, xt0);
  limited.accelerate(x1, map(x1));
  EXPECT_EQ(limited.n_columns_used(), 3);
}

TEST(Coupling, AitkenStartsAStepFromTheLastOmegaCapped)
{
  // (C4): omega_0 = sign(omega_prev) min(omega_init, |omega_prev|). On
  // x -> -mu x + b a step ends at omega = 1/(1 + mu).
  for (double mu : {0.1, 10.0})
  {
    CouplingParameters p = with(AccelerationKind::Aitken);
    p.rtol = 1e-10;
    Aitken acc(p.aitken_initial_omega, MPI_COMM_SELF);
    const Eigen::VectorXd b = Eigen::VectorXd::Constant(1, 2.0);
    const FixedPointMap map = [mu, &b](const Eigen::VectorXd& x)
    { return Eigen::VectorXd(-mu * x + b); };
    ASSERT_TRUE(iterate(map, Eigen::VectorXd::Zero(1), acc, p, MPI_COMM_SELF)
                    .converged);
    EXPECT_NEAR(acc.omega(), 1.0 / (1.0 + mu), 1e-12);
    const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(1, 5.0);
    acc.accelerate(x0, map(x0));
    EXPECT_NEAR(acc.omega(), std::min(p.aitken_initial_omega, 1.0 / (1.0 + mu)),
                1e-12)
        << mu;
  }
}

// ------------------------------------------------- lumped added-mass map

namespace
{
/// The lumped added-mass interface x -> -mu x + b (the Dirichlet-Neumann
/// iteration of a mass m_s loaded by an added mass m_a = mu m_s, in the
/// limit dt -> 0; Causin, Gerbeau and Nobile 2005), on 4 unknowns.
constexpr int n_lumped = 4;
const Eigen::Vector4d b_lumped(1.0, -2.0, 0.5, 3.0);

IterationResult run_lumped(double mu, const CouplingParameters& p,
                           MPI_Comm comm)
{
  const Split s(n_lumped, comm);
  const Eigen::VectorXd b = s.local(b_lumped);
  return iterate([mu, b](const Eigen::VectorXd& x)
                 { return Eigen::VectorXd(-mu * x + b); },
                 Eigen::VectorXd::Zero(s.count), p, comm);
}

/// Round-off of an exact step, relative to (1 + mu) ||b||: the update
/// cancels x̃ and the correction, both O(mu) ||b||, down to x^2 = b/(1 + mu);
/// measured up to 1.3e-15 (IQN-ILS, mu = 100), bound 1e-14
constexpr double exact_step_round_off = 1e-14;
} // namespace

TEST(Coupling, GaussSeidelDivergesFromUnitAddedMass)
{
  // amplification -mu: converges below mu = 1, diverges from it (at mu = 1
  // the residual's norm is constant: "not decreased" stops it too)
  CouplingParameters p = with(AccelerationKind::Constant, 1.0);
  p.rtol = 1e-10;
  p.max_iterations = 1000;
  for (MPI_Comm comm : {MPI_COMM_SELF, MPI_COMM_WORLD})
  {
    EXPECT_TRUE(run_lumped(0.9, p, comm).converged);
    for (double mu : {1.0, 1.1, 10.0})
      EXPECT_THROW(run_lumped(mu, p, comm), lcefsi::Divergence) << mu;
  }
}

TEST(Coupling, ConstantRelaxationConvergesBelowTheBound)
{
  // x^{k+1} = x^k + omega r^k has amplification 1 - omega (1 + mu): it
  // converges iff 0 < omega < 2 / (1 + mu). 5 % either side of the bound
  // gives |amplification| 0.95 or 1.05.
  for (double mu : {0.1, 1.0, 10.0})
  {
    const double bound = 2.0 / (1.0 + mu);
    CouplingParameters p = with(AccelerationKind::Constant, 0.95 * bound);
    p.rtol = 1e-10;
    p.max_iterations = 2000;
    const auto below = run_lumped(mu, p, MPI_COMM_WORLD);
    EXPECT_TRUE(below.converged) << mu;
    EXPECT_EQ(below.iterations, run_lumped(mu, p, MPI_COMM_SELF).iterations);
    p.initial_relaxation = 1.05 * bound;
    EXPECT_THROW(run_lumped(mu, p, MPI_COMM_WORLD), lcefsi::Divergence) << mu;
    // the optimum 1/(1 + mu) is exact after one update
    p.initial_relaxation = 1.0 / (1.0 + mu);
    EXPECT_EQ(run_lumped(mu, p, MPI_COMM_WORLD).iterations, 2) << mu;
  }
}

TEST(Coupling, AitkenAndIqnIlsAreExactAfterTwoUpdates)
{
  // Aitken's second omega is -omega_0 r0.(r1 - r0)/|r1 - r0|^2 =
  // 1/(1 + mu), the optimum, so x^2 is the fixed point; IQN-ILS's one
  // secant column spans the (scalar) Jacobian, so x^2 is exact too. The
  // third evaluation confirms: 3 iterations, residual of x^2 at round-off.
  // rtol 1e-10 stays above the round-off floor of the relative residual,
  // (1 + mu)^2 eps = 2e-12 at mu = 100.
  for (auto kind : {AccelerationKind::Aitken, AccelerationKind::IqnIls})
    for (double mu : {0.1, 0.6, 2.0, 10.0, 100.0})
      for (MPI_Comm comm : {MPI_COMM_SELF, MPI_COMM_WORLD})
      {
        CouplingParameters p = with(kind);
        p.rtol = 1e-10;
        const auto out = run_lumped(mu, p, comm);
        ASSERT_TRUE(out.converged) << to_string(kind) << " mu " << mu;
        EXPECT_EQ(out.iterations, 3) << to_string(kind) << " mu " << mu;
        EXPECT_LE(out.residuals[2],
                  exact_step_round_off * (1.0 + mu) * b_lumped.norm())
            << to_string(kind) << " mu " << mu;
      }
}

// ------------------------------------------------------ fake participants

namespace
{
/// Newmark's average acceleration (beta = 1/4, gamma = 1/2), the plate's
/// default (src/time/Newmark.h); written out here for 1x1 blocks.
constexpr double newmark_beta = 0.25;
constexpr double newmark_gamma = 0.5;

/// A bank of n identical mass-spring-dampers (the structure), one per
/// interface unknown, m_s u'' + c u' + k u = F, loaded by a stand-in fluid
/// F = -m_a P u'' - c_a P u' with P = Q diag(lambda) Q^T symmetric positive
/// definite, lambda_j = 1/(j + 1): a dense added-mass operator whose modal
/// added masses fall off like the 1/n of a ring's modes in a wide annulus
/// (notes/coupling.md). Mode j is a single oscillator of mass
/// m_s + m_a lambda_j: the coupled system is diagonal in Q. n = 1 is the
/// single oscillator with P = 1.
struct Oscillators
{
  /// Interface unknowns
  int n = 8;
  /// Structural mass of each oscillator [kg]
  double m_s = 1.0;
  /// Stiffness [N/m]: a dry frequency of 1 Hz
  double k = 4.0 * std::numbers::pi * std::numbers::pi;
  /// Structural damping [N s/m]
  double c = 0.0;
  /// Added mass of the most loaded mode [kg]; mu = m_a / m_s
  double m_a = 1.0;
  /// Fluid damping of the most loaded mode [N s/m]
  double c_a = 0.0;
  /// Time step [s]: 40 steps per dry period
  double dt = 1.0 / 40.0;

  /// |J| of the Dirichlet-Neumann map on the most loaded mode [-]: the
  /// structure's Newmark step answers an interface displacement x through
  /// a = (x - u*) / (beta dt^2), so J = -(m_a + gamma dt c_a) / (m_s +
  /// gamma dt c + beta dt^2 k) -> -m_a/m_s as dt -> 0 (docs/theory.md, C10)
  double amplification() const
  {
    return (m_a + newmark_gamma * dt * c_a)
           / (m_s + newmark_gamma * dt * c + newmark_beta * dt * dt * k);
  }
};

/// The two participants on one communicator: the state (u, v, a) of the
/// rows this rank owns, Newmark predictors, and the map x -> x̃ of a step.
class FakeFsi
{
public:
  /// @param[in] alpha0 Initial modal displacements [m] (global, length n)
  FakeFsi(const Oscillators& o, MPI_Comm comm, const Eigen::VectorXd& alpha0)
      : _o(o), _split(o.n, comm)
  {
    Eigen::VectorXd lambda(o.n);
    for (int j = 0; j < o.n; ++j)
      lambda(j) = 1.0 / (j + 1.0);
    _lambda = lambda;
    Eigen::MatrixXd q;
    const Eigen::MatrixXd p = symmetric_with_spectrum(lambda, 3, &q);
    _p_rows = p.middleRows(_split.offset, _split.count);
    _q_rows = q.middleRows(_split.offset, _split.count);
    // u0 = Q alpha0, v0 = 0 and the coupled (monolithic) initial
    // acceleration a0 = -k (m_s + m_a lambda_j)^{-1} per mode
    const Eigen::VectorXd a_modal
        = (-o.k * alpha0.array() / (o.m_s + o.m_a * lambda.array())).matrix();
    _u = _q_rows * alpha0;
    _v = Eigen::VectorXd::Zero(_split.count);
    _a = _q_rows * a_modal;
    begin_step();
  }

  /// x^0: the structure's second-order extrapolation u + dt v + dt^2/2 a
  Eigen::VectorXd predictor() const
  {
    return _u + _o.dt * _v + 0.5 * _o.dt * _o.dt * _a;
  }

  /// One fluid solve (the load of the interface displacement x) and one
  /// structure solve (its Newmark step under that load).
  Eigen::VectorXd operator()(const Eigen::VectorXd& x)
  {
    const double bdt2 = newmark_beta * _o.dt * _o.dt;
    const double gdt = newmark_gamma * _o.dt;
    // fluid: the interface acceleration and velocity x implies
    const Eigen::VectorXd a_f = (x - _u_star) / bdt2;
    const Eigen::VectorXd v_f = _v_star + gdt * a_f;
    const Eigen::VectorXd load = -_o.m_a * (_p_rows * _split.gather(a_f))
                                 - _o.c_a * (_p_rows * _split.gather(v_f));
    // structure: (m_s + gamma dt c + beta dt^2 k) a = F - c v* - k u*
    _a_last = (load - _o.c * _v_star - _o.k * _u_star)
              / (_o.m_s + gdt * _o.c + bdt2 * _o.k);
    return _u_star + bdt2 * _a_last;
  }

  /// Accept the structure's state of the last map evaluation.
  void accept()
  {
    _a = _a_last;
    _u = _u_star + newmark_beta * _o.dt * _o.dt * _a;
    _v = _v_star + newmark_gamma * _o.dt * _a;
    begin_step();
  }

  /// @return Modal displacement q_j^T u [m]
  double modal(int j) const { return dot(_q_rows.col(j), _u, _split.comm); }
  double lambda(int j) const { return _lambda(j); }

private:
  void begin_step()
  {
    const double dt = _o.dt;
    _u_star = _u + dt * _v + dt * dt * (0.5 - newmark_beta) * _a;
    _v_star = _v + dt * (1.0 - newmark_gamma) * _a;
  }

  Oscillators _o;
  Split _split;
  Eigen::VectorXd _lambda;
  Eigen::MatrixXd _p_rows, _q_rows;
  Eigen::VectorXd _u, _v, _a, _u_star, _v_star, _a_last;
};

/// What a strongly coupled run did.
struct RunStats
{
  int steps = 0;
  long iterations = 0;
  bool diverged = false;
  int unconverged_steps = 0;
  std::string message;
  std::vector<double> time, top, low;
  double mean() const
  {
    return steps > 0 ? static_cast<double>(iterations) / steps : 0.0;
  }
};

/// Strongly coupled steps: per step, iterate() the participants' map from
/// the predictor, then accept the structure's state.
RunStats run(const Oscillators& o, const CouplingParameters& p, MPI_Comm comm,
             int n_steps, const Eigen::VectorXd& alpha0)
{
  FakeFsi fsi(o, comm, alpha0);
  auto acceleration = make_acceleration(p, comm);
  RunStats st;
  auto record = [&](double t)
  {
    st.time.push_back(t);
    st.top.push_back(fsi.modal(0));
    st.low.push_back(fsi.modal(o.n - 1));
  };
  record(0.0);
  for (int step = 0; step < n_steps; ++step)
  {
    try
    {
      const auto out
          = iterate(std::ref(fsi), fsi.predictor(), *acceleration, p, comm);
      st.iterations += out.iterations;
      st.unconverged_steps += out.converged ? 0 : 1;
    }
    catch (const lcefsi::Divergence& e)
    {
      st.diverged = true;
      st.message = fmt::format("step {}: {}", step + 1, e.what());
      return st;
    }
    fsi.accept();
    ++st.steps;
    record((step + 1) * o.dt);
  }
  return st;
}

/// A period measured from up-crossings of zero.
struct Period
{
  /// Mean period [s]
  double period;
  /// Periods between the first and the last up-crossing
  int n_periods;
};

/// Mean period between up-crossings of zero (linear interpolation).
Period mean_period(const std::vector<double>& t, const std::vector<double>& y)
{
  std::vector<double> up;
  for (std::size_t i = 1; i < y.size(); ++i)
    if (y[i - 1] < 0.0 && y[i] >= 0.0)
      up.push_back(t[i - 1]
                   + (t[i] - t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]));
  if (up.size() < 2)
    return {std::numeric_limits<double>::quiet_NaN(), 0};
  const int n = static_cast<int>(up.size()) - 1;
  return {(up.back() - up.front()) / n, n};
}

/// The period Newmark's average acceleration gives an undamped oscillator
/// of frequency omega: its step is a rotation by 2 atan(omega dt / 2)
/// (trapezoidal rule), so T_h / T = (omega dt / 2) / atan(omega dt / 2)
/// = 1 + (omega dt)^2 / 12 + O((omega dt)^4).
double newmark_period(double omega, double dt)
{
  return 2.0 * std::numbers::pi * dt / (2.0 * std::atan(0.5 * omega * dt));
}

CouplingParameters oscillator_parameters(AccelerationKind kind, double omega,
                                         int reuse)
{
  CouplingParameters p = with(kind, omega);
  p.reuse_steps = reuse;
  // amplitude 1e-3 m: rtol 1e-8 is 1e-11 m; atol 1e-15 m is a floor far
  // below it (for a state passing near rest)
  p.rtol = 1e-8;
  p.atol = 1e-15;
  p.max_iterations = 500;
  return p;
}

/// Both the most and the least loaded modes, 1 mm each.
Eigen::VectorXd two_modes(int n)
{
  Eigen::VectorXd alpha = Eigen::VectorXd::Zero(n);
  alpha(0) = 1e-3;
  alpha(n - 1) = 1e-3;
  return alpha;
}

/// Every mode, 1 mm each with alternating sign.
Eigen::VectorXd all_modes(int n)
{
  Eigen::VectorXd alpha(n);
  for (int j = 0; j < n; ++j)
    alpha(j) = (j % 2 == 0 ? 1e-3 : -1e-3);
  return alpha;
}
} // namespace

TEST(Coupling, CoupledFrequencyIsTheAddedMassClosedForm)
{
  // Converged coupling makes the partitioned step the monolithic Newmark
  // step of (m_s + m_a lambda_j) u'' + k u = 0 per mode, so the measured
  // period is T_h = newmark_period(sqrt(k / (m_s + m_a lambda_j)), dt):
  // the closed form sqrt(k / (m_s + m_a)) up to Newmark's period error
  // (omega dt)^2 / 12. Nine periods of the slowest mode, so eight lie
  // between its first and last up-crossings (it starts at a maximum).
  // Tolerance on T_h: linear interpolation puts a zero of sin between
  // samples h = omega dt apart off by at most h^3 / (36 sqrt 3) < h^3 / 62
  // in phase (the maximum of a (h - a) (h - 2 a) / 6 over a), at the first
  // and at the last up-crossing, so the mean period over N periods errs by
  // at most h^3 / (62 pi N) relative (measured: up to 0.85 of it). A step
  // converged to rtol leaves an error of order rtol in the state, a phase
  // error of at most rtol a step: rtol times the steps per period is added
  // for the coupling (rtol = 1e-10; at 1e-8 Aitken's period at mu = 10
  // moved by 1.2e-7 against IQN-ILS's).
  const int n_periods = 8;
  for (double mu : {0.1, 1.0, 10.0})
    for (auto [kind, reuse] : {std::pair{AccelerationKind::Constant, 0},
                               std::pair{AccelerationKind::Aitken, 0},
                               std::pair{AccelerationKind::IqnIls, 10}})
    {
      Oscillators o;
      o.m_a = mu * o.m_s;
      // Gauss-Seidel diverges from mu = 1.0062 (next test) and crawls just
      // below (|J| = 0.994 at mu = 1): run it where it contracts by 2
      if (kind == AccelerationKind::Constant && o.amplification() > 0.5)
        continue;
      const double t_top
          = 2.0 * std::numbers::pi * std::sqrt((o.m_s + o.m_a) / o.k);
      const int n_steps
          = static_cast<int>(std::ceil((n_periods + 1) * t_top / o.dt));
      auto p = oscillator_parameters(kind, 1.0, reuse);
      p.rtol = 1e-10;
      const RunStats st = run(o, p, MPI_COMM_WORLD, n_steps, two_modes(o.n));
      ASSERT_FALSE(st.diverged) << st.message;
      ASSERT_EQ(st.unconverged_steps, 0);
      for (int j : {0, o.n - 1})
      {
        const double m = o.m_s + o.m_a / (j + 1.0);
        const double omega = std::sqrt(o.k / m);
        const double closed = 2.0 * std::numbers::pi / omega;
        const double newmark = newmark_period(omega, o.dt);
        const Period per = mean_period(st.time, j == 0 ? st.top : st.low);
        const double measured = per.period;
        const double h = omega * o.dt, z2 = h * h;
        const double tolerance
            = h * h * h / (62.0 * std::numbers::pi * per.n_periods)
              + p.rtol * (2.0 * std::numbers::pi / omega) / o.dt;
        ASSERT_GE(per.n_periods, n_periods);
        EXPECT_NEAR(measured / newmark, 1.0, tolerance)
            << "mu " << mu << " mode " << j;
        // the integrator's error and nothing else: T_h / T - 1 = z^2 / 12
        // - z^4 / 180 + O(z^6), z = omega dt
        EXPECT_NEAR(measured / closed - 1.0, z2 / 12.0,
                    z2 * z2 / 100.0 + tolerance)
            << "mu " << mu << " mode " << j;
        if (rank_of(MPI_COMM_WORLD) == 0)
          std::printf("  mu %4g %-28s mode %d: T %.7f s, closed form "
                      "%.7f s, rel. %.2e ((omega dt)^2/12 = %.2e), vs "
                      "Newmark's %.1e (bound %.1e)\n",
                      mu, make_acceleration(p, MPI_COMM_SELF)->name().c_str(),
                      j, measured, closed, measured / closed - 1.0, z2 / 12.0,
                      measured / newmark - 1.0, tolerance);
      }
    }
}

namespace
{
/// The accelerations of the mass-ratio table.
struct Method
{
  const char* label;
  AccelerationKind kind;
  double omega;
  int reuse;
};
const std::vector<Method> table_methods = {
    {"gauss-seidel", AccelerationKind::Constant, 1.0, 0},
    {"constant 0.5", AccelerationKind::Constant, 0.5, 0},
    {"aitken", AccelerationKind::Aitken, 0.1, 0},
    {"iqn-ils", AccelerationKind::IqnIls, 0.1, 0},
    {"iqn-ils reuse 10", AccelerationKind::IqnIls, 0.1, 10},
};
const std::vector<double> table_mass_ratios = {0.1, 0.9, 1.0, 1.1, 10.0};
/// Five dry periods
constexpr int table_steps = 200;
/// Relative difference allowed between split and serial mean iterations
/// (see AddedMassInstabilityAndIterationTable)
constexpr double split_round_off = 0.01;

/// Mean iterations a step, or -1 if the run diverged.
double mean_iterations(double mu, const Method& m, MPI_Comm comm)
{
  Oscillators o;
  o.m_a = mu * o.m_s;
  const RunStats st = run(o, oscillator_parameters(m.kind, m.omega, m.reuse),
                          comm, table_steps, all_modes(o.n));
  if (st.diverged || st.unconverged_steps > 0)
    return -1.0;
  return st.mean();
}
} // namespace

TEST(Coupling, AddedMassInstabilityAndIterationTable)
{
  // The Dirichlet-Neumann (Gauss-Seidel) iteration amplifies the most
  // loaded mode by -m_a/m_s as dt -> 0 (Causin, Gerbeau and Nobile 2005);
  // here by |J| = mu / (1 + beta (omega_dry dt)^2) = mu / 1.0062, so the
  // measured threshold lies between mu = 0.9 and 1.1.
  // The split and the serial runs must take the same iterations, up to
  // round-off: near convergence r carries a relative round-off of
  // eps ||x̃|| / ||r|| ~ 1e-8 at rtol 1e-8, so the order of the sums can
  // move a step's last residual across rtol. Measured: equal everywhere but
  // Aitken at mu = 10 (2868 against 2860 iterations in 200 steps, 0.3 %);
  // bound 1 %. The table printed is the split run's.
  std::vector<std::vector<double>> table;
  for (const auto& m : table_methods)
  {
    std::vector<double> row;
    for (double mu : table_mass_ratios)
    {
      const double split = mean_iterations(mu, m, MPI_COMM_WORLD);
      const double whole = mean_iterations(mu, m, MPI_COMM_SELF);
      EXPECT_NEAR(split, whole, split_round_off * std::abs(whole))
          << m.label << " mu " << mu;
      row.push_back(split);
    }
    table.push_back(row);
  }
  if (rank_of(MPI_COMM_WORLD) == 0)
  {
    std::printf("  mean coupling iterations a step, %d oscillators, %d "
                "steps, rtol 1e-8 (- = diverges)\n  %-18s",
                Oscillators{}.n, table_steps, "mu");
    for (double mu : table_mass_ratios)
      std::printf(" %8g", mu);
    std::printf("\n");
    for (std::size_t i = 0; i < table.size(); ++i)
    {
      std::printf("  %-18s", table_methods[i].label);
      for (double v : table[i])
        v < 0 ? std::printf(" %8s", "-") : std::printf(" %8.2f", v);
      std::printf("\n");
    }
    Oscillators o;
    o.m_a = 1.0;
    std::printf("  Gauss-Seidel |J| at mu = 1: %.5f (threshold mu = %.5f)\n",
                o.amplification(), 1.0 / o.amplification());
  }
  auto at = [&](const char* label, double mu)
  {
    for (std::size_t i = 0; i < table_methods.size(); ++i)
      for (std::size_t j = 0; j < table_mass_ratios.size(); ++j)
        if (std::string(table_methods[i].label) == label
            && table_mass_ratios[j] == mu)
          return table[i][j];
    return std::numeric_limits<double>::quiet_NaN();
  };
  EXPECT_GT(at("gauss-seidel", 0.1), 0.0);
  EXPECT_GT(at("gauss-seidel", 0.9), 0.0);
  EXPECT_LT(at("gauss-seidel", 1.1), 0.0);
  EXPECT_LT(at("gauss-seidel", 10.0), 0.0);
  for (const char* m : {"aitken", "iqn-ils", "iqn-ils reuse 10"})
    for (double mu : table_mass_ratios)
      EXPECT_GT(at(m, mu), 0.0) << m << " mu " << mu;
  // reuse of past steps' columns never costs iterations here
  for (double mu : table_mass_ratios)
    EXPECT_LE(at("iqn-ils reuse 10", mu), at("iqn-ils", mu)) << mu;
}

// The window's gas-side work is the trapezoid of the gas's power: on a power
// that grows through the window (a flap still gaining amplitude) it is
// second order in dt against the exact integral, where the step sums dt
// P_(n+1) carry the end term (dt / 2) (P(t1) - P(t0)), first order.
TEST(CouplingEnergyLedger, WindowGasWorkIsTheTrapezoidOfThePower)
{
  struct Step
  {
    double time, fluid_work, gas_side_work, dissipation, film_energy;
  };
  auto power = [](double t) { return t * t * std::sin(20.0 * t); };
  auto exact = [](double t) // int_0^t power, by parts
  {
    const double w = 20.0;
    return -t * t * std::cos(w * t) / w + 2.0 * t * std::sin(w * t) / (w * w)
           + 2.0 * (std::cos(w * t) - 1.0) / (w * w * w);
  };
  double errors[2][2];
  for (int r = 0; r < 2; ++r)
  {
    const int n = 200 << r;
    const double dt = 1.0 / n;
    std::vector<Step> steps;
    double rectangle = 0.0;
    for (int k = 1; k <= n; ++k)
    {
      rectangle += dt * power(k * dt);
      // the gas's work on the film: minus the work on the gas
      steps.push_back({k * dt, 0.0, -rectangle, 0.0, 0.0});
    }
    const std::size_t i0 = n / 4, i1 = n;
    const auto w = lcefsi::driver::window_energy(steps, i0, i1, 0.0);
    const double integral = exact(1.0) - exact(0.25);
    const double step_sum
        = steps[i1 - 1].gas_side_work - steps[i0 - 1].gas_side_work;
    errors[r][0] = w.on_gas_gas_side - integral;
    errors[r][1] = -step_sum - integral;
  }
  const double trapezoid_order = std::log2(errors[0][0] / errors[1][0]);
  const double step_sum_order = std::log2(errors[0][1] / errors[1][1]);
  std::printf("window gas work: trapezoid error %.3e -> %.3e (order %.2f), "
              "step sums %.3e -> %.3e (order %.2f)\n",
              errors[0][0], errors[1][0], trapezoid_order, errors[0][1],
              errors[1][1], step_sum_order);
  EXPECT_NEAR(trapezoid_order, 2.0, 0.1);
  EXPECT_NEAR(step_sum_order, 1.0, 0.1);
}

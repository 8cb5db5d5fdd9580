// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "coupling/iterate.h"
#include "common/error.h"
#include "coupling/ConvergenceMeasure.h"

#include <cmath>
#include <limits>

namespace lcefsi::coupling
{

IterationResult iterate(const FixedPointMap& map, const Eigen::VectorXd& x0,
                        Acceleration& acceleration, const CouplingParameters& p,
                        MPI_Comm comm,
                        const std::function<bool()>& inner_converged,
                        const Eigen::VectorXd* x_n)
{
  validate(p);
  LCEFSI_CHECK(p.reference == ToleranceReference::Iterate || x_n,
               "coupling: a tolerance against the step's increment needs the "
               "last accepted interface state");
  const Eigen::VectorXd* reference
      = p.reference == ToleranceReference::Increment ? x_n : nullptr;
  const ConvergenceMeasure measure(p.rtol, p.atol, comm);
  IterationResult out;
  Eigen::VectorXd x = x0;
  int without_decrease = 0;
  double smallest = std::numeric_limits<double>::infinity();
  // interleaved: whether the inner solve had converged by the last map
  bool inner = !inner_converged;
  // the acceleration's step ends however the iteration does: an error
  // thrown by the map ends it unconverged
  struct StepEnd
  {
    Acceleration& a;
    const IterationResult& out;
    bool thrown = true;
    ~StepEnd()
    {
      a.end_step(!thrown && out.converged ? StepOutcome::Converged
                                          : StepOutcome::Unconverged);
    }
  } step_end{acceleration, out};
  for (int k = 0; k < p.max_iterations; ++k)
  {
    Eigen::VectorXd x_tilde = map(x);
    const ConvergenceStatus s = measure.measure(x, x_tilde, reference);
    bool restarted = false;
    if (!inner && inner_converged())
    {
      restarted = true;
      // the secant pairs so far came from a map still moving with the
      // inner solve: drop them (the pairs of earlier steps stay) and
      // start the acceleration again, with its first relaxation
      inner = true;
      acceleration.end_step(StepOutcome::Unconverged);
    }
    out.iterations = k + 1;
    out.residuals.push_back(s.residual);
    out.interface_met = s.converged;
    // the norm is reduced, so every rank sees the same value and throws
    // together
    if (!std::isfinite(s.residual))
      throw Divergence(
          fmt::format("coupling iteration {}: the interface residual is {} "
                      "(not finite)",
                      k + 1, s.residual));
    // before the inner solve converged the map still moves: no count of
    // iterations without decrease, only a growth by phase1_growth over
    // the step's smallest residual
    smallest = std::min(smallest, s.residual);
    if (!inner && s.residual > phase1_growth * smallest)
      throw Divergence(fmt::format(
          "coupling iteration {}: the interface residual {:.3e} grew to "
          "{:.0f} times its smallest {:.3e} of the step while the fluid "
          "was converging: the coupling iteration diverges; use a smaller "
          "relaxation, Aitken or IQN-ILS",
          k + 1, s.residual, s.residual / smallest, smallest));
    if (inner && k > 0 && !restarted && s.residual >= out.residuals[k - 1]
        && !s.converged)
      ++without_decrease;
    else
      without_decrease = 0;
    if (s.converged && inner)
    {
      out.converged = true;
      out.x = std::move(x_tilde);
      break;
    }
    if (without_decrease >= n_iterations_without_decrease)
      throw Divergence(fmt::format(
          "coupling iteration {}: the interface residual {:.3e} has not "
          "decreased for {} iterations in a row (from {:.3e} at iteration "
          "{}): the coupling iteration diverges, or stalls at the noise "
          "of inexact solves; use a smaller relaxation, Aitken or "
          "IQN-ILS, or a coupling tolerance the fluid's sub-iteration "
          "tolerance can reach",
          k + 1, s.residual, without_decrease,
          out.residuals[k - without_decrease], k + 1 - without_decrease));
    if (k + 1 == p.max_iterations)
    {
      out.x = std::move(x_tilde);
      break;
    }
    x = acceleration.accelerate(x, x_tilde);
  }
  step_end.thrown = false;
  return out;
}

IterationResult iterate(const FixedPointMap& map, const Eigen::VectorXd& x0,
                        const CouplingParameters& p, MPI_Comm comm)
{
  auto acceleration = make_acceleration(p, comm);
  return iterate(map, x0, *acceleration, p, comm);
}

} // namespace lcefsi::coupling

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "coupling/Acceleration.h"
#include "coupling/CouplingParameters.h"

#include <Eigen/Core>
#include <functional>
#include <mpi.h>
#include <vector>

namespace lcefsi::coupling
{

/// Interleaved loop: before the inner solve converges, a residual this many
/// times the step's smallest is divergence (C9 counts only after it: the
/// map still moves with the inner solve, and IQN-ILS's residual may rise for
/// a few iterations, 9 times on the flap at a fluid drop of 1e-5; Gauss-Seidel
/// on a flap ten times too light grows 6 times an iteration)
inline constexpr double phase1_growth = 100.0;

/// One fluid solve followed by one structure solve: the interface state x
/// the fluid is given -> the structure's answer x̃ [unit of x] (C1).
/// Collective on the interface communicator.
using FixedPointMap = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/// The residual must decrease at least once in this many iterations in a
/// row, else the iteration stops as divergent (C9). Five: a contraction
/// shows within one or two iterations on an affine map, and Aitken's or
/// IQN-ILS's transient growth on the maps of tests/unit/test_coupling.cpp
/// lasts at most two.
inline constexpr int n_iterations_without_decrease = 5;

/// What one time step's coupling iterations did.
struct IterationResult
{
  /// Map evaluations (coupling iterations), the one that met (C8) included
  int iterations = 0;
  /// ||x̃^k - x^k||_2 per iteration [unit of x]
  std::vector<double> residuals;
  /// Whether (C8) was met within max_iterations
  bool converged = false;
  /// Whether the last iteration's interface residual met (C8), whatever
  /// the inner solve did (the interleaved loop's fluid may have used up its
  /// budget while the interface met its tolerance)
  bool interface_met = false;
  /// x̃ of the last iteration: the structure's state the step ends in
  /// [unit of x]
  Eigen::VectorXd x;
};

/// @brief Run one time step's coupling iterations x^{k+1} =
/// acceleration.accelerate(x^k, map(x^k)) from x^0 until (C8) holds or
/// max_iterations maps were evaluated.
/// @param[in] map The coupled solvers' fixed-point map
/// @param[in] x0 Predictor x^0 [unit of x]
/// @param[in,out] acceleration Kept across steps (Aitken's omega, IQN-ILS's
///               reused columns)
/// @param[in] p rtol, atol and max_iterations are used
/// @param[in] comm Communicator of the interface vector
/// @post acceleration.end_step() was called, with Converged iff the step
///       converged (also when it throws)
/// @throws lcefsi::Divergence naming the iteration and residual when the
///         residual is not finite or has not decreased for
///         n_iterations_without_decrease iterations in a row (C9)
/// @note Collective: every rank takes the same decisions
/// @param[in] inner_converged If given, a step also needs it to return true
///            after the map's last evaluation: the interleaved loop, whose
///            map runs only some of the fluid's sub-iterations, ends a step
///            when the fluid has converged as well as the interface. The
///            secant pairs gathered before the inner solve first converged
///            are dropped then (the acceleration restarts), and (C9)
///            counts from there; before, phase1_growth guards
/// @param[in] x_n The last accepted interface state: needed when
///            p.reference is Increment (the tolerance's reference is then
///            ||x̃ - x_n||)
IterationResult iterate(const FixedPointMap& map, const Eigen::VectorXd& x0,
                        Acceleration& acceleration, const CouplingParameters& p,
                        MPI_Comm comm,
                        const std::function<bool()>& inner_converged = {},
                        const Eigen::VectorXd* x_n = nullptr);

/// @brief iterate() with a fresh acceleration made from p: a single step,
/// nothing carried over.
IterationResult iterate(const FixedPointMap& map, const Eigen::VectorXd& x0,
                        const CouplingParameters& p, MPI_Comm comm);

} // namespace lcefsi::coupling

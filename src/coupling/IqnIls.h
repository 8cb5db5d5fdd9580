// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "coupling/Acceleration.h"

#include <deque>
#include <optional>
#include <vector>

namespace lcefsi::coupling
{

/// @brief Interface quasi-Newton with an inverse-Jacobian least-squares
/// model (IQN-ILS; Degroote, Bathe and Vierendeels 2009, Comput. Struct.
/// 87:793; Anderson acceleration).
///
/// Per time step:
///  1. iteration 0: x^1 = x^0 + omega_0 r^0 (C2). The residual of the
///     step's predictor is never combined with reused columns (solids4foam:
///     they were built for other predictors and steer it wrongly);
///  2. iteration k >= 1: append the secant pair v = r^k - r^{k-1},
///     w = x̃^k - x̃^{k-1} to this step's columns (C5); stack them, newest
///     first, before the columns of the last `reuse_steps` converged steps
///     (newest step first), cut to `max_columns`;
///  3. QR of V by classical Gram-Schmidt with one re-orthogonalisation
///     (CGS2: two reductions per column, orthogonal to round-off), newest
///     column first, with the QR1 or QR2 filter dropping nearly dependent
///     columns from storage (C7); the newest column is never filtered
///     (it holds the latest secant information) unless it is dependent to
///     round-off;
///  4. solve R c = -Q^T r^k (back substitution, the same on every rank) and
///     x^{k+1} = x̃^k + W c (C6).
/// end_step(Converged) keeps the step's columns for reuse;
/// end_step(Unconverged) drops them. With full memory on an affine map of n
/// unknowns the iteration is GMRES: x^{n+1} is the fixed point.
class IqnIls : public Acceleration
{
public:
  /// @param[in] p initial_relaxation, max_columns, reuse_steps, filter and
  ///            filter_epsilon are used
  /// @param[in] comm Communicator of the interface vector (not owned)
  /// @throws lcefsi::Error if p is invalid
  IqnIls(const CouplingParameters& p, MPI_Comm comm);

  Eigen::VectorXd accelerate(const Eigen::VectorXd& x,
                             const Eigen::VectorXd& x_tilde) override;
  void end_step(StepOutcome outcome) override;
  std::string name() const override;
  void save(archive::Writer& w) const override;
  void load(archive::Reader& r) override;

  /// @return Columns used by the last quasi-Newton update (after the
  /// filter), 0 after a relaxation step
  int n_columns_used() const { return _n_columns_used; }
  /// @return Columns dropped by the filter so far
  long n_filtered() const { return _n_filtered; }

private:
  /// A secant pair: v = Δr, w = Δx̃ [unit of x]
  struct Column
  {
    Eigen::VectorXd v, w;
  };
  /// Build the QR of the stacked columns, dropping filtered ones from
  /// storage; returns Q (local rows), R and the kept columns' W
  void factorize(Eigen::MatrixXd& q, Eigen::MatrixXd& r, Eigen::MatrixXd& w);

  double _omega;
  int _max_columns;
  int _reuse_steps;
  QrFilter _filter;
  double _epsilon;
  MPI_Comm _comm;
  /// This step's columns, newest first
  std::deque<Column> _current;
  /// Columns of past converged steps, newest step first
  std::deque<std::deque<Column>> _past;
  /// r^{k-1} and x̃^{k-1} of this step; empty at iteration 0
  std::optional<Eigen::VectorXd> _r_prev, _x_tilde_prev;
  int _n_columns_used = 0;
  long _n_filtered = 0;
};

} // namespace lcefsi::coupling

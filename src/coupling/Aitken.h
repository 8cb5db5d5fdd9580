// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "coupling/Acceleration.h"

#include <optional>

namespace lcefsi::coupling
{

/// @brief Aitken's dynamic relaxation (Küttler and Wall 2008, Comput. Mech.
/// 43:61), x^{k+1} = x^k + omega_k r^k with
///   omega_k = -omega_{k-1} (r^{k-1})^T (r^k - r^{k-1}) / ||r^k - r^{k-1}||^2
/// (C3), and the first omega of a step taken from the last one of the step
/// before as sign(omega_prev) min(omega_init, |omega_prev|) (C4, preCICE).
///
/// On a scalar affine map it finds the optimal omega = 1/(1 - J) from two
/// residuals, so x^2 is exact. If r^k = r^{k-1} exactly, omega is kept.
/// Two reductions per iteration.
class Aitken : public Acceleration
{
public:
  /// @param[in] omega_init First omega of the first step [-], in (0, 1]
  /// @param[in] comm Communicator of the interface vector (not owned)
  /// @throws lcefsi::Error if omega_init is outside (0, 1]
  Aitken(double omega_init, MPI_Comm comm);

  Eigen::VectorXd accelerate(const Eigen::VectorXd& x,
                             const Eigen::VectorXd& x_tilde) override;
  void end_step(StepOutcome outcome) override;
  std::string name() const override { return "aitken"; }
  void save(archive::Writer& w) const override;
  void load(archive::Reader& r) override;

  /// @return The omega of the last iteration [-]
  double omega() const { return _omega; }

private:
  double _omega_init;
  MPI_Comm _comm;
  double _omega;
  /// r^{k-1} of this step; empty at iteration 0
  std::optional<Eigen::VectorXd> _r_prev;
};

} // namespace lcefsi::coupling

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "coupling/Acceleration.h"

namespace lcefsi::coupling
{

/// @brief Constant under-relaxation x^{k+1} = x^k + omega r^k (C2).
///
/// omega = 1 is plain block Gauss-Seidel (Dirichlet-Neumann). On an
/// interface of amplification -mu (added mass, Causin et al. 2005) it
/// converges iff 0 < omega < 2 / (1 + mu), fastest at omega = 1/(1 + mu).
/// Needs no reduction.
class ConstantRelaxation : public Acceleration
{
public:
  /// @param[in] omega Relaxation factor [-], in (0, 2)
  /// @throws lcefsi::Error if omega is outside (0, 2)
  explicit ConstantRelaxation(double omega);

  Eigen::VectorXd accelerate(const Eigen::VectorXd& x,
                             const Eigen::VectorXd& x_tilde) override;
  void end_step(StepOutcome) override {}
  std::string name() const override;

private:
  double _omega;
};

} // namespace lcefsi::coupling

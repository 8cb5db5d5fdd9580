// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>
#include <mpi.h>

namespace lcefsi::coupling
{

/// Both tests of one coupling iteration (C8), reduced over the interface.
struct ConvergenceStatus
{
  /// ||x̃ - x||_2 [unit of x]
  double residual = 0.0;
  /// ||x̃||_2, or ||x̃ - x_n||_2 [unit of x]
  double reference = 0.0;
  /// residual / reference [-]; +inf when reference = 0 and residual > 0,
  /// 0 when both are 0
  double relative = 0.0;
  /// residual <= rtol reference
  bool relative_met = false;
  /// residual <= atol
  bool absolute_met = false;
  /// relative_met || absolute_met, and the residual is finite
  bool converged = false;
};

/// @brief The coupling convergence measure (C8):
/// converged when ||x̃ - x||_2 <= rtol ||x̃||_2 **or** ||x̃ - x||_2 <= atol.
///
/// The relative test is preCICE's relative-convergence-measure; the
/// absolute one is a floor for an interface at rest (x̃ = 0), where the
/// relative test can never pass. Either one stops: keep atol far below rtol
/// times the interface amplitude, or it stops a moving interface early
/// (solids4foam's test on min(relative, absolute) stopped too early,
/// notes/coupling.md). Both results are reported; atol = 0 leaves the
/// relative test alone in charge.
///
/// @note The communicator is not owned and must outlive the object.
class ConvergenceMeasure
{
public:
  /// @param[in] rtol Relative tolerance [-], in (0, 1)
  /// @param[in] atol Absolute tolerance [unit of x], >= 0
  /// @param[in] comm Communicator of the interface vector
  /// @throws lcefsi::Error if a tolerance is out of range
  ConvergenceMeasure(double rtol, double atol, MPI_Comm comm);

  /// @brief Measure one iteration's pair.
  /// @note Collective (one reduction of two values)
  /// @param[in] x_n If given, the reference is ||x̃ - x_n|| (the step's
  /// increment from the last accepted x_n) instead of ||x̃||
  ConvergenceStatus measure(const Eigen::VectorXd& x,
                            const Eigen::VectorXd& x_tilde,
                            const Eigen::VectorXd* x_n = nullptr) const;

  /// @return rtol [-]
  double rtol() const { return _rtol; }
  /// @return atol [unit of x]
  double atol() const { return _atol; }

private:
  double _rtol, _atol;
  MPI_Comm _comm;
};

} // namespace lcefsi::coupling

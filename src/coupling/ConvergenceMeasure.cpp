// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "coupling/ConvergenceMeasure.h"
#include "common/error.h"

#include <array>
#include <cmath>
#include <limits>

namespace lcefsi::coupling
{

ConvergenceMeasure::ConvergenceMeasure(double rtol, double atol, MPI_Comm comm)
    : _rtol(rtol), _atol(atol), _comm(comm)
{
  LCEFSI_CHECK(rtol > 0.0 && rtol < 1.0, "coupling.rtol = {} must be in (0, 1)",
               rtol);
  LCEFSI_CHECK(atol >= 0.0 && std::isfinite(atol),
               "coupling.atol = {} must be finite and 0 or more", atol);
}

ConvergenceStatus ConvergenceMeasure::measure(const Eigen::VectorXd& x,
                                              const Eigen::VectorXd& x_tilde,
                                              const Eigen::VectorXd* x_n) const
{
  // both squared norms in one reduction
  const std::array<double, 2> local
      = {(x_tilde - x).squaredNorm(),
         x_n ? (x_tilde - *x_n).squaredNorm() : x_tilde.squaredNorm()};
  std::array<double, 2> global{};
  MPI_Allreduce(local.data(), global.data(), 2, MPI_DOUBLE, MPI_SUM, _comm);

  ConvergenceStatus s;
  s.residual = std::sqrt(global[0]);
  s.reference = std::sqrt(global[1]);
  if (s.reference > 0.0)
    s.relative = s.residual / s.reference;
  else
    s.relative
        = s.residual > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
  // comparisons are false on NaN, so a non-finite residual never converges
  s.relative_met = s.residual <= _rtol * s.reference;
  s.absolute_met = s.residual <= _atol;
  s.converged = std::isfinite(s.residual) && (s.relative_met || s.absolute_met);
  return s;
}

} // namespace lcefsi::coupling

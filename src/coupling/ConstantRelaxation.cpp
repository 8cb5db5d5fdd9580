// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "coupling/ConstantRelaxation.h"
#include "common/error.h"

#include <fmt/format.h>

namespace lcefsi::coupling
{

ConstantRelaxation::ConstantRelaxation(double omega) : _omega(omega)
{
  LCEFSI_CHECK(omega > 0.0 && omega < 2.0,
               "constant relaxation: omega = {} must be in (0, 2)", omega);
}

Eigen::VectorXd ConstantRelaxation::accelerate(const Eigen::VectorXd& x,
                                               const Eigen::VectorXd& x_tilde)
{
  return x + _omega * (x_tilde - x);
}

std::string ConstantRelaxation::name() const
{
  return _omega == 1.0 ? std::string("gauss-seidel")
                       : fmt::format("constant {:g}", _omega);
}

} // namespace lcefsi::coupling

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "coupling/CouplingParameters.h"
#include "common/error.h"

#include <cmath>

namespace lcefsi::coupling
{

void validate(const CouplingParameters& p)
{
  // a non-finite value fails every comparison below, so each check is
  // written to pass only on finite values
  // over-relaxation (omega > 1) helps weakly coupled problems; on an
  // interface of amplification -mu (mu >= 0, added mass) relaxation
  // converges iff omega < 2 / (1 + mu) <= 2
  LCEFSI_CHECK(p.initial_relaxation > 0.0 && p.initial_relaxation < 2.0,
               "coupling.initial_relaxation = {} must be in (0, 2)",
               p.initial_relaxation);
  LCEFSI_CHECK(p.aitken_initial_omega > 0.0 && p.aitken_initial_omega <= 1.0,
               "coupling.aitken_initial_omega = {} must be in (0, 1]",
               p.aitken_initial_omega);
  LCEFSI_CHECK(p.max_columns >= 1,
               "coupling.max_columns = {} must be at least 1", p.max_columns);
  LCEFSI_CHECK(p.reuse_steps >= 0,
               "coupling.reuse_steps = {} must be 0 (no reuse) or more",
               p.reuse_steps);
  LCEFSI_CHECK(p.filter_epsilon > 0.0 && p.filter_epsilon < 1.0,
               "coupling.filter_epsilon = {} must be in (0, 1)",
               p.filter_epsilon);
  LCEFSI_CHECK(p.rtol > 0.0 && p.rtol < 1.0,
               "coupling.rtol = {} must be in (0, 1)", p.rtol);
  LCEFSI_CHECK(p.atol >= 0.0 && std::isfinite(p.atol),
               "coupling.atol = {} must be finite and 0 or more", p.atol);
  LCEFSI_CHECK(p.max_iterations >= 1,
               "coupling.max_iterations = {} must be at least 1",
               p.max_iterations);
}

const char* to_string(AccelerationKind kind)
{
  switch (kind)
  {
  case AccelerationKind::Constant:
    return "constant";
  case AccelerationKind::Aitken:
    return "aitken";
  case AccelerationKind::IqnIls:
    return "iqn-ils";
  }
  return "unknown";
}

const char* to_string(QrFilter filter)
{
  switch (filter)
  {
  case QrFilter::None:
    return "none";
  case QrFilter::Qr1:
    return "qr1";
  case QrFilter::Qr2:
    return "qr2";
  }
  return "unknown";
}

} // namespace lcefsi::coupling

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "coupling/Aitken.h"
#include "common/archive.h"
#include "common/error.h"
#include "coupling/interface_vector.h"

#include <algorithm>
#include <cmath>

namespace lcefsi::coupling
{

Aitken::Aitken(double omega_init, MPI_Comm comm)
    : _omega_init(omega_init), _comm(comm), _omega(omega_init)
{
  LCEFSI_CHECK(omega_init > 0.0 && omega_init <= 1.0,
               "Aitken: initial omega = {} must be in (0, 1]", omega_init);
}

Eigen::VectorXd Aitken::accelerate(const Eigen::VectorXd& x,
                                   const Eigen::VectorXd& x_tilde)
{
  Eigen::VectorXd r = x_tilde - x;
  if (!_r_prev)
    // (C4): start no larger than omega_init, keeping the sign learnt
    _omega = std::copysign(std::min(_omega_init, std::abs(_omega)), _omega);
  else
  {
    const Eigen::VectorXd dr = r - *_r_prev;
    const double dr2 = dot(dr, dr, _comm);
    const double num = dot(*_r_prev, dr, _comm);
    // (C3); r^k = r^{k-1} carries no information: keep omega
    if (dr2 > 0.0)
      _omega = -_omega * num / dr2;
  }
  Eigen::VectorXd next = x + _omega * r;
  _r_prev = std::move(r);
  return next;
}

void Aitken::end_step(StepOutcome)
{
  // omega carries over to the next step through (C4), converged or not: it
  // is capped by omega_init there
  _r_prev.reset();
}

void Aitken::save(archive::Writer& w) const
{
  w(_omega);
}

void Aitken::load(archive::Reader& r)
{
  r(_omega);
  _r_prev.reset();
}

} // namespace lcefsi::coupling

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "coupling/Acceleration.h"
#include "coupling/Aitken.h"
#include "coupling/ConstantRelaxation.h"
#include "coupling/IqnIls.h"

namespace lcefsi::coupling
{

std::unique_ptr<Acceleration> make_acceleration(const CouplingParameters& p,
                                                MPI_Comm comm)
{
  validate(p);
  switch (p.acceleration)
  {
  case AccelerationKind::Constant:
    return std::make_unique<ConstantRelaxation>(p.initial_relaxation);
  case AccelerationKind::Aitken:
    return std::make_unique<Aitken>(p.aitken_initial_omega, comm);
  case AccelerationKind::IqnIls:
    return std::make_unique<IqnIls>(p, comm);
  }
  return nullptr;
}

} // namespace lcefsi::coupling

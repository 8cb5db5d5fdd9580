// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "fluid/FluidSolver.h"

#include <cstdlib>
#include <string>

namespace lcefsi::test
{
/// @brief The pseudo-time solver a fluid verification test runs with:
/// AF-ADI alone, or FAS multigrid when LCEFSI_TEST_FLUID_SOLVER=multigrid,
/// or Newton-Krylov when it is newton_krylov.
/// ctest runs the fluid verification tests both ways: the solver changes
/// the iteration's path, not the discretisation, so both must meet the same
/// analytic and published answers.
inline fluid::FluidParameters with_test_solver(fluid::FluidParameters p)
{
  const char* s = std::getenv("LCEFSI_TEST_FLUID_SOLVER");
  if (s && std::string(s) == "multigrid")
    p.solver = fluid::PseudoSolver::Multigrid;
  if (s && std::string(s) == "newton_krylov")
    p.solver = fluid::PseudoSolver::NewtonKrylov;
  return p;
}
} // namespace lcefsi::test

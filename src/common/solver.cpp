// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "common/solver.h"
#include "common/error.h"
#include "common/petsc.h"

#include <limits>

namespace lcefsi::petsc
{

void make_direct(KSP ksp, const std::string& prefix)
{
  LCEFSI_PETSC_CHECK(KSPSetType(ksp, KSPPREONLY));
  PC pc;
  LCEFSI_PETSC_CHECK(KSPGetPC(ksp, &pc));
  LCEFSI_PETSC_CHECK(PCSetType(pc, PCLU));
  // PETSc's own LU is serial only: distributed operators are factored by
  // MUMPS
  MPI_Comm comm;
  LCEFSI_PETSC_CHECK(
      PetscObjectGetComm(reinterpret_cast<PetscObject>(ksp), &comm));
  int size = 1;
  MPI_Comm_size(comm, &size);
  if (size > 1)
    LCEFSI_PETSC_CHECK(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  LCEFSI_PETSC_CHECK(
      PCFactorSetZeroPivot(pc, std::numeric_limits<double>::min()));
  LCEFSI_PETSC_CHECK(KSPSetErrorIfNotConverged(ksp, PETSC_FALSE));
  if (!prefix.empty())
    LCEFSI_PETSC_CHECK(KSPSetOptionsPrefix(ksp, prefix.c_str()));
  LCEFSI_PETSC_CHECK(KSPSetFromOptions(ksp));
}

void solve_checked(KSP ksp, Vec b, Vec x, const std::string& what)
{
  LCEFSI_PETSC_CHECK(KSPSolve(ksp, b, x));
  KSPConvergedReason reason;
  LCEFSI_PETSC_CHECK(KSPGetConvergedReason(ksp, &reason));
  if (reason < 0)
  {
    PC pc;
    KSPGetPC(ksp, &pc);
    PCFailedReason pcr = PC_NOERROR;
    PCGetFailedReason(pc, &pcr);
    throw Divergence(fmt::format("{}: linear solve failed ({}; {})", what,
                                 KSPConvergedReasons[reason],
                                 PCFailedReasons[pcr]));
  }
}

} // namespace lcefsi::petsc

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/solver.h"
#include "petsc_eigen.h"
#include "plate/Plate.h"

#include <dolfinx/la/petsc.h>

namespace lcefsi::test
{

/// Discrete energy v^T M v / 2 + u^T K u / 2 of a plate state [J].
inline double energy(const plate::Plate& p, Vec u, Vec v)
{
  const Eigen::MatrixXd M = dense(p.mass()), K = dense(p.stiffness());
  const Eigen::VectorXd uu = dense(u), vv = dense(v);
  return 0.5 * vv.dot(M * vv) + 0.5 * uu.dot(K * uu);
}

/// Static solution K w = f of a plate, by the library's checked LU.
inline dolfinx::la::petsc::Vector solve_static(const plate::Plate& p, Vec f)
{
  dolfinx::la::petsc::Vector w(p.create_vector().release(), false);
  dolfinx::la::petsc::KrylovSolver lu(p.comm());
  petsc::make_direct(lu.ksp(), "test_static_");
  KSPSetOperators(lu.ksp(), p.stiffness(), p.stiffness());
  petsc::solve_checked(lu.ksp(), f, w.vec(), "test: K w = f");
  return w;
}

} // namespace lcefsi::test

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Dense>
#include <petscmat.h>
#include <petscvec.h>

namespace lcefsi::test
{

/// Dense copy of a small sequential PETSc matrix (tests only).
inline Eigen::MatrixXd dense(Mat a)
{
  PetscInt m, n;
  MatGetSize(a, &m, &n);
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(m, n);
  for (PetscInt i = 0; i < m; ++i)
  {
    PetscInt nc;
    const PetscInt* cols;
    const PetscScalar* vals;
    MatGetRow(a, i, &nc, &cols, &vals);
    for (PetscInt k = 0; k < nc; ++k)
      d(i, cols[k]) = vals[k];
    MatRestoreRow(a, i, &nc, &cols, &vals);
  }
  return d;
}

/// Copy of a sequential PETSc vector.
inline Eigen::VectorXd dense(Vec v)
{
  PetscInt n;
  VecGetSize(v, &n);
  const PetscScalar* a;
  VecGetArrayRead(v, &a);
  Eigen::VectorXd d = Eigen::Map<const Eigen::VectorXd>(a, n);
  VecRestoreArrayRead(v, &a);
  return d;
}

/// Set a sequential PETSc vector from a dense one.
inline void assign(Vec v, const Eigen::VectorXd& d)
{
  PetscScalar* a;
  VecGetArray(v, &a);
  for (Eigen::Index i = 0; i < d.size(); ++i)
    a[i] = d[i];
  VecRestoreArray(v, &a);
}

} // namespace lcefsi::test

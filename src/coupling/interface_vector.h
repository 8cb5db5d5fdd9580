// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>
#include <mpi.h>

/// Reductions on distributed interface vectors: each rank holds the entries
/// of the interface unknowns it owns (no ghosts), so a global dot product
/// is the sum of the local ones.
namespace lcefsi::coupling
{

/// @return Global a^T b
/// @note Collective on comm
double dot(const Eigen::Ref<const Eigen::VectorXd>& a,
           const Eigen::Ref<const Eigen::VectorXd>& b, MPI_Comm comm);

/// @return Global Euclidean norm ||a||_2 (NaN if any entry is NaN)
/// @note Collective on comm
double norm(const Eigen::Ref<const Eigen::VectorXd>& a, MPI_Comm comm);

/// @return Q^T v for a matrix Q whose rows are distributed like v, in one
/// reduction of Q.cols() values (the same on every rank)
/// @note Collective on comm
Eigen::VectorXd transpose_product(const Eigen::Ref<const Eigen::MatrixXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& v,
                                  MPI_Comm comm);

} // namespace lcefsi::coupling

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "coupling/interface_vector.h"

#include <cmath>

namespace lcefsi::coupling
{

double dot(const Eigen::Ref<const Eigen::VectorXd>& a,
           const Eigen::Ref<const Eigen::VectorXd>& b, MPI_Comm comm)
{
  const double local = a.dot(b);
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, comm);
  return global;
}

double norm(const Eigen::Ref<const Eigen::VectorXd>& a, MPI_Comm comm)
{
  return std::sqrt(dot(a, a, comm));
}

Eigen::VectorXd transpose_product(const Eigen::Ref<const Eigen::MatrixXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& v,
                                  MPI_Comm comm)
{
  const Eigen::VectorXd local = q.transpose() * v;
  Eigen::VectorXd global(local.size());
  MPI_Allreduce(local.data(), global.data(), static_cast<int>(local.size()),
                MPI_DOUBLE, MPI_SUM, comm);
  return global;
}

} // namespace lcefsi::coupling

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/error.h"

#include <functional>
#include <mpi.h>
#include <string>

namespace lcefsi
{

/// @brief Run `work` on rank 0 of `comm` only (reading a file, preparing a
/// folder) and tell every rank whether it failed.
/// @return Empty if `work` succeeded, else the message of the lcefsi::Error
/// it raised, on every rank (collective: every rank must call it)
inline std::string run_on_rank0(MPI_Comm comm,
                                const std::function<void()>& work)
{
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string failure;
  if (rank == 0)
    try
    {
      work();
    }
    catch (const Error& e)
    {
      failure = e.what();
    }
  int length = static_cast<int>(failure.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  failure.resize(length);
  if (length > 0)
    MPI_Bcast(failure.data(), length, MPI_CHAR, 0, comm);
  return failure;
}

} // namespace lcefsi

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <mpi.h>

namespace lcefsi
{

/// @brief Owns the process-wide libraries: MPI, then PETSc/SLEPc, then
/// logging; finalises them in reverse order (deal.II's MPI_InitFinalize).
///
/// Create exactly one, first thing in `main`; every solver lives in a
/// scope nested inside it.
class Runtime
{
public:
  /// @note Collective on MPI_COMM_WORLD.
  Runtime(int& argc, char**& argv, int verbosity = 0);
  ~Runtime();

  // Not copyable, not movable: one per process.
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;
  Runtime(Runtime&&) = delete;
  Runtime& operator=(Runtime&&) = delete;

  /// @return Rank in MPI_COMM_WORLD
  static int rank();
  /// @return Size of MPI_COMM_WORLD
  static int size();

private:
  bool _finalize_mpi = false;
};

} // namespace lcefsi

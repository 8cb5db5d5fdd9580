// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "common/Runtime.h"
#include "common/log.h"

#include <dolfinx/common/log.h>
#include <petscsys.h>
#include <slepcsys.h>
#include <spdlog/sinks/stdout_color_sinks.h>

namespace lcefsi
{

Runtime::Runtime(int& argc, char**& argv, int verbosity)
{
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized)
  {
    MPI_Init(&argc, &argv);
    _finalize_mpi = true;
  }
  // PETSc options come from code and the scene, never from our argv.
  SlepcInitializeNoArguments();
  log::init(verbosity);
  // DOLFINx logs every mesh and topology step at INFO to stderr
  loguru::g_stderr_verbosity
      = verbosity >= 3 ? loguru::Verbosity_INFO : loguru::Verbosity_WARNING;
}

Runtime::~Runtime()
{
  SlepcFinalize();
  if (_finalize_mpi)
    MPI_Finalize();
}

int Runtime::rank()
{
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int Runtime::size()
{
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

void log::init(int verbosity)
{
  auto logger = spdlog::stderr_color_st("lcefsi");
  logger->set_pattern("%^[%l]%$ %v");
  spdlog::set_default_logger(logger);
  if (Runtime::rank() != 0)
    spdlog::set_level(spdlog::level::err);
  else if (verbosity >= 3)
    spdlog::set_level(spdlog::level::trace);
  else if (verbosity >= 2)
    spdlog::set_level(spdlog::level::debug);
  else
    spdlog::set_level(spdlog::level::info);
}

} // namespace lcefsi

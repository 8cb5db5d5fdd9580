// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <spdlog/spdlog.h>

namespace lcefsi::log
{

/// @brief Configure logging: info on rank 0, errors only on other ranks.
/// @note Collective on MPI_COMM_WORLD (reads the rank); call after MPI_Init.
void init(int verbosity);

using spdlog::debug;
using spdlog::error;
using spdlog::info;
using spdlog::trace;
using spdlog::warn;

} // namespace lcefsi::log

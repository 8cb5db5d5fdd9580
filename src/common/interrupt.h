// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <mpi.h>
#include <string>

/// A run stopped by the user: SIGINT (Ctrl-C) or SIGTERM (a queue's limit)
/// ends a coupled run after its current step, with what it has written; a
/// second signal stops it at once.
namespace lcefsi::interrupt
{

/// @brief Catch the first SIGINT or SIGTERM (the handler only records it and
/// restores the default action, so that a second one stops at once).
void install();

/// @brief Restore the default actions.
void uninstall();

/// @return The signal caught (SIGINT, SIGTERM), or 0
int caught();

/// @return The signal caught on any rank of comm, or 0: every rank sees the
/// same answer, so that all stop after the same step
/// @note Collective on comm
int caught(MPI_Comm comm);

/// @return "SIGINT", "SIGTERM" or "signal N"
std::string name(int signal);

} // namespace lcefsi::interrupt

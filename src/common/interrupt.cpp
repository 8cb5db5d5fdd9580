// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "common/interrupt.h"

#include <csignal>
#include <fmt/format.h>

namespace lcefsi::interrupt
{
namespace
{
volatile std::sig_atomic_t g_caught = 0;

extern "C" void on_signal(int s)
{
  g_caught = s;
  // a second signal takes the default action: the run stops at once
  std::signal(s == SIGINT ? SIGTERM : SIGINT, SIG_DFL);
  std::signal(s, SIG_DFL);
}
} // namespace

void install()
{
  g_caught = 0;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

void uninstall()
{
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

int caught()
{
  return g_caught;
}

int caught(MPI_Comm comm)
{
  int mine = g_caught, any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, comm);
  return any;
}

std::string name(int s)
{
  if (s == SIGINT)
    return "SIGINT";
  if (s == SIGTERM)
    return "SIGTERM";
  return fmt::format("signal {}", s);
}

} // namespace lcefsi::interrupt

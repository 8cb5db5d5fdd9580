// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/archive.h"

#include <filesystem>
#include <functional>
#include <mpi.h>
#include <optional>
#include <string>

/// Checkpoints of a run: every rank's state at the end of a time step, in
/// checkpoints/step_<n>/ of the run's output folder (rank_<r>.bin, one a rank,
/// and checkpoint.txt naming the run kind, step, time and ranks). A
/// checkpoint is written into a temporary folder and renamed only when every
/// rank's file is complete, so a crash while writing never leaves a torn one.
namespace lcefsi::checkpoint
{

/// What a driver is asked to do with checkpoints.
struct Control
{
  /// The run's output folder; empty: no checkpoints at all
  std::filesystem::path dir;
  /// A checkpoint every this many steps (0: only at a signal)
  int interval = 0;
  /// Checkpoints kept, newest first
  int keep = 2;
  /// The checkpoint to start from (empty: the run starts at t = 0)
  std::filesystem::path resume;
  /// The run's scene as resolved (file and keys, an archive), written
  /// beside the state as scene.bin: lcefsi resume runs that scene
  std::string scene;
  /// The same as a scene file (scene::to_toml), written as scene.toml
  std::string scene_toml;
  /// Test hook: the process kills itself (SIGKILL) after this step
  long kill_after_step = 0;

  bool enabled() const { return !dir.empty(); }
  bool due(long step) const
  {
    return enabled() && interval > 0 && step % interval == 0;
  }
  bool resuming() const { return !resume.empty(); }
};

/// A checkpoint found on disk.
struct Info
{
  std::filesystem::path path; ///< its folder
  std::string kind;           ///< "film", "fluid" or "coupled"
  long step = 0;              ///< the last completed time step
  double time = 0.0;          ///< [s] at that step
  int ranks = 1;              ///< the MPI ranks that wrote it
};

/// @brief Write this rank's state of the run after time step `step`
/// (collective on comm); then remove all but the newest control.keep.
/// @throws lcefsi::Error on every rank if any rank could not write
void write(const Control& control, const std::string& kind, long step,
           double time, const archive::Writer& state, MPI_Comm comm);

/// @return The newest complete checkpoint of a run's output folder
/// @throws lcefsi::Error naming the folder when it holds none
Info newest(const std::filesystem::path& run_dir);

/// @return This rank's state from a checkpoint (collective on comm)
/// @throws lcefsi::Error if it is of another kind, was written on another
/// number of ranks, or its file is damaged
archive::Reader read(const std::filesystem::path& checkpoint,
                     const std::string& kind, MPI_Comm comm);

/// @brief The test hook of Control: kill this process after `step`.
void maybe_kill(const Control& control, long step);

} // namespace lcefsi::checkpoint

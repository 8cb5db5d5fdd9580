// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <vector>

/// `lcefsi converge`: a scene run on systematically refined levels (each an
/// ordinary `lcefsi run` of a sweep), and the discretization uncertainty of
/// every scalar of its results (Celik et al. 2008).
namespace lcefsi::converge
{

struct Options
{
  std::filesystem::path scene_file;
  std::vector<std::string> overrides; ///< --set, applied to every level
  std::string refine = "grid";        ///< grid, dt or grid,dt
  int levels = 3;
  double ratio = 2.0;
  /// The GCI a level must reach on the chosen quantities [-] (0.01 = 1 %)
  double target = 0.01;
  /// --quantity: the results.json scalars the target applies to (empty:
  /// every answer, not the diagnostics: interface sizes, grid quality,
  /// solver effort, the ring-down fit's bookkeeping)
  std::vector<std::string> quantities;
  /// The discretization's formal order, used where the observed one is
  /// implausible
  double formal_order = 2.0;
  std::filesystem::path out_dir;
  int jobs = 0;  ///< levels run at once; 0 = the cores over `ranks`
  int ranks = 1; ///< MPI ranks of each level
  int verbosity = 0;
};

/// @brief Validate every level, run the unfinished ones through the sweep
/// machinery (out_dir/level_<k>, and out_dir/level_<L-1>_tight with the
/// iteration tolerances ten times tighter), then write converge.csv,
/// converge.json and converge.png and print the table.
/// @return 0 if every level completed, 2 if some missed a tolerance, 1 if
/// some failed
/// @throws lcefsi::Error before any run on a bad argument, scene or folder
int run(const Options& o);

/// @brief Parse a --target value: "1%" or "0.01"
/// @throws lcefsi::Error naming the argument
double parse_target(const std::string& text);

} // namespace lcefsi::converge

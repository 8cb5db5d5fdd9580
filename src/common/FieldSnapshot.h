// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace lcefsi
{

/// One snapshot of a coupled run: the moving grid's nodes, the cells'
/// (p, u1, u2, u3) and the film's mid-surface.
struct FieldSnapshot
{
  double time = 0.0; ///< [s]
  /// (x, y, z) of every grid node [m], node (i, j, k) at i + (n0 + 1) (j +
  /// (n1 + 1) k)
  std::vector<double> nodes;
  /// (p, u1, u2, u3) per cell, as FluidSolver::gather returns
  std::vector<double> cells;
  /// The film's mid-surface: film_n[0] x film_n[1] points (the first
  /// fastest), their (x, y, z) [m] and deflection w [m]
  std::array<std::int64_t, 2> film_n{0, 0};
  std::vector<double> film_xyz, film_w;
};

} // namespace lcefsi

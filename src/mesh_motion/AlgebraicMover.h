// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "fluid/Grid.h"

#include <array>
#include <cstdint>
#include <functional>

/// Grid motion: node positions of a structured fluid grid that follow a
/// moving wall (docs/architecture.md, "Mesh motion"; paper Sec. 5).
namespace lcefsi::mesh_motion
{

using fluid::NodeFunction;
using fluid::Vec3;

/// @brief A moving grid surface: the nodes with index `index` along
/// `direction`, over the node ranges range[0] of direction (direction+1)%3
/// and range[1] of (direction+2)%3 (inclusive; a periodic direction must be
/// covered whole). The surface can be a domain face (index 0 or n) or a
/// surface inside the grid (a film's internal wall).
struct MovingSurface
{
  int direction = 2;
  std::int64_t index = 0;
  std::array<std::array<std::int64_t, 2>, 2> range{};
};

/// Displacement [m] of a surface node from its initial position x0, given
/// x0 and the node's global index.
using SurfaceMotion = std::function<Vec3(const Vec3& x0, std::int64_t i,
                                         std::int64_t j, std::int64_t k)>;

/// How the algebraic mover measures a node's way from the surface to a face
enum class Blend
{
  Length, ///< by length along the grid line (the mover's own)
  Index   ///< by index (ASMRM's start, with which its iteration was tuned)
};

/// @brief The algebraic mover: transfinite blending of the surface
/// displacement into the grid, decaying with distance along the grid lines
/// from the surface to the grid's far faces.
///
/// Node (i, j, k) moves by phi(s_n) prod_t phi(s_t) d(p), with p its
/// projection on the surface (its transverse indices clamped to the
/// surface's range), s_n the distance (in the initial grid, node to node)
/// from the surface along `direction`'s grid line over the distance to the
/// face on that side, s_t the distance beyond the surface's edge in each
/// transverse direction over the distance to the face on that side (on a
/// uniform grid, index distances; on a grid clustered at the surface, its
/// thin cells move as one with it), and phi(s) = (1 - s)^2 (1 + 2 s): one
/// at the surface, zero at the far faces, with zero slope at both ends, so
/// the cells next to the surface move almost rigidly with it and keep
/// their spacing, and the far faces stay fixed. Costs O(1) per node; no
/// communication.
class AlgebraicMover
{
public:
  /// @param[in] initial Node positions of the undeformed grid
  /// @param[in] n_cells Cells per direction
  /// @param[in] periodic Periodic directions
  /// @param[in] surface The moving surface
  /// @throws lcefsi::Error if the surface is not a grid surface
  /// @param[in] blend By length (default) or by index
  AlgebraicMover(NodeFunction initial, std::array<std::int32_t, 3> n_cells,
                 std::array<bool, 3> periodic, MovingSurface surface,
                 Blend blend = Blend::Length);

  /// @return Node positions with the surface displaced by `motion`
  NodeFunction nodes(SurfaceMotion motion) const;

  /// @return The blending weight phi(s) = (1 - s)^2 (1 + 2 s), 0 <= s <= 1
  static double decay(double s)
  {
    return (1.0 - s) * (1.0 - s) * (1.0 + 2.0 * s);
  }

  /// @return The initial node positions
  const NodeFunction& initial() const { return _x0; }

private:
  NodeFunction _x0;
  std::array<std::int32_t, 3> _n;
  std::array<bool, 3> _periodic;
  MovingSurface _s;
  Blend _blend;
};

} // namespace lcefsi::mesh_motion

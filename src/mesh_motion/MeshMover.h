// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "mesh_motion/AlgebraicMover.h"
#include "mesh_motion/Asmrm.h"

#include <memory>
#include <string>
#include <vector>

namespace lcefsi::archive
{
class Writer;
class Reader;
} // namespace lcefsi::archive

namespace lcefsi::mesh_motion
{

/// Outcome of one grid update of a mover.
struct MoveResult
{
  /// Pseudo-time iterations (0 for a direct mover)
  int iterations = 0;
  /// Last largest node update over the local spacing [-] (iterative movers)
  double change = 0.0;
  bool converged = true;
};

/// @brief The one interface the driver holds for carrying a fluid grid
/// with its moving surface (docs/architecture.md, "Mesh motion"): the
/// algebraic mover or ASMRM. A coupled step asks for the grid several times
/// with nearby surface positions, so an iterative mover starts from its last
/// answer.
class MeshMover
{
public:
  virtual ~MeshMover() = default;

  /// @brief The grid with the surface displaced by `motion`. An iterative
  /// mover starts from its last grid, shifted by the change of the algebraic
  /// blend between the two surface positions (the surface nodes exactly at
  /// the new position).
  /// @param[out] result Iterations and final change, if not null
  virtual NodeFunction move(const SurfaceMotion& motion,
                            MoveResult* result = nullptr)
      = 0;

  /// @return "algebraic" or "asmrm"
  virtual std::string name() const = 0;

  /// @brief Write the mover's state between time steps (the last grid it
  /// made, where it starts from) for a checkpoint; a stateless mover
  /// writes nothing.
  virtual void save(archive::Writer&) const {}
  /// @brief Restore what save() wrote.
  virtual void load(archive::Reader&) {}
};

/// @return The algebraic mover behind the MeshMover interface
std::unique_ptr<MeshMover>
make_algebraic_mover(NodeFunction initial, std::array<std::int32_t, 3> n_cells,
                     std::array<bool, 3> periodic, MovingSurface surface);

/// @return ASMRM behind the MeshMover interface, warm-started
std::unique_ptr<MeshMover> make_asmrm_mover(NodeFunction initial,
                                            std::array<std::int32_t, 3> n_cells,
                                            std::array<bool, 3> periodic,
                                            MovingSurface surface,
                                            AsmrmParameters parameters);

} // namespace lcefsi::mesh_motion

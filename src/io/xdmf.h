// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/FieldSnapshot.h"
#include "fluid/Grid.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lcefsi::io
{

/// @brief Write a structured-grid flow field for ParaView: `<name>.h5`
/// (node coordinates, cell p [Pa] and u [m/s]) and `<name>.xdmf` (a 3DSMesh
/// with cell-centred attributes).
/// @param[in] cells (p, u1, u2, u3) per cell, cell (i, j, k) at i + n0 (j +
///            n1 k), as FluidSolver::gather returns on rank 0
/// @note Call on rank 0 only; node positions come from grid.node().
void write_xdmf(const std::filesystem::path& dir, const std::string& name,
                const fluid::Grid& grid, const std::vector<double>& cells);

/// @brief Cell-centred vorticity curl u [1/s] of a structured grid's cell
/// field, from central differences in the grid's index space and the
/// chain rule through the cell centres' Jacobian (one-sided at the
/// boundaries; a direction of one cell, a 2-D span, has no derivative).
/// @return (w1, w2, w3) per cell
std::vector<double> cell_vorticity(const std::array<std::int64_t, 3>& n,
                                   const std::vector<double>& nodes,
                                   const std::vector<double>& cells);

/// @brief Write snapshots as `<name>.h5` (a group /s<index> a snapshot:
/// geometry, p, u, vorticity; film_geometry, film_w) and `<name>.xdmf`
/// (a temporal collection of spatial collections: the fluid's 3DSMesh
/// with cell-centred p [Pa], u [m/s] and vorticity [1/s], the film's
/// 2DSMesh with its deflection w [m]).
/// @note Call on rank 0 only.
void write_xdmf_series(const std::filesystem::path& dir,
                       const std::string& name,
                       const std::array<std::int64_t, 3>& n,
                       const std::vector<lcefsi::FieldSnapshot>& snapshots);

} // namespace lcefsi::io

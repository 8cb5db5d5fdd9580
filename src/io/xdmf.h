// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "fluid/Grid.h"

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

} // namespace lcefsi::io

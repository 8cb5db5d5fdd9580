// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "driver/run.h"
#include "fluid/FluidSolver.h"

#include <array>

/// The pieces the flow run and the coupled run share (driver-internal).
namespace lcefsi::driver
{

/// The fluid of a scene, before any solver: its parameters (density,
/// viscosity, boundary conditions, bodies snapped to the grid) and its
/// undeformed grid.
struct FluidSetup
{
  fluid::FluidParameters p;
  fluid::NodeFunction nodes;
  std::array<std::int32_t, 3> cells{};
  std::array<bool, 3> periodic{};
};

/// @brief The scene's fluid parameters and grid (bodies snapped to grid
/// lines, reported in the log).
/// @throws lcefsi::Error naming a body thinner than a cell
FluidSetup fluid_setup(const Scene& scene);

/// @brief Append the force of the fluid on every named wall (per unit span
/// in a 2-D scene) and its drag and lift coefficients to r.walls.
void record_wall_forces(const Scene& scene, fluid::FluidSolver& solver,
                        FluidRunResult& r);

} // namespace lcefsi::driver

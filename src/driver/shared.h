// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "driver/run.h"
#include "fluid/FluidSolver.h"
#include "mesh_motion/MeshMover.h"
#include "photo/schedule.h"
#include "plate/Plate.h"
#include "time/Newmark.h"

#include <array>
#include <dolfinx/la/petsc.h>
#include <memory>

/// The pieces the film, flow and coupled runs share (driver-internal).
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

/// @return The mover effects.mesh_motion asks for, carrying the grid with
/// `surface` (ASMRM with the scene's [mesh_motion] parameters, warm-started)
std::unique_ptr<mesh_motion::MeshMover>
make_mover(const Scene& scene, const FluidSetup& setup,
           const mesh_motion::MovingSurface& surface);

/// @brief Append the force of the fluid on every named wall (per unit span
/// in a 2-D scene) and its drag and lift coefficients to r.walls.
void record_wall_forces(const Scene& scene, fluid::FluidSolver& solver,
                        FluidRunResult& r);

/// @brief Statistics of every named wall over [t0, t1]: mean drag and lift
/// coefficients, the lift's half swing, and its frequency and Strouhal
/// number when it oscillates (a swing above 1e-6 of the dynamic pressure).
void wall_statistics(FluidRunResult& r, double t0, double t1);

/// @return The tip deflection of the static film under the load f (K u = f)
/// [m]
double static_tip(const plate::Plate& p, Vec f, plate::Point tip);

/// @brief The film's steady numbers from its tip history: the window of
/// whole light periods from output.analysis_start (default: the second half)
/// to the end, the tip's first harmonic (amplitude, mean, phase lag behind
/// the light along the static bending direction), its period and the photo
/// work per light cycle; with no periodic light the half swing and the
/// period of the mean crossings. What cannot be computed goes to
/// r.not_computed with the reason.
void film_statistics(const Scene& scene, const photo::LightSchedule& light,
                     const Probes& probes, RunResult& r);

/// A PETSc vector the caller owns, as DOLFINx's owning vector
inline dolfinx::la::petsc::Vector wrap(petsc::OwnedVec v)
{
  return dolfinx::la::petsc::Vector(v.release(), false);
}

/// @return a^T b
/// @note Collective
double dot(Vec a, Vec b);

/// @return The photo-moment resultant of the scene's film under full light
/// (M_xx, M_yy, M_xy) [N]
std::array<double, 3> full_light_moment(const Scene& scene);

/// @return The structure's time scheme: Newmark's beta and gamma, or
/// generalised-alpha at time.rho_infinity
time::NewmarkParameters newmark_parameters(const Scene& scene);

/// The film's w at one point as a 1-row evaluation matrix, built once.
class PointProbe
{
public:
  PointProbe(const plate::Plate& plate, plate::Point point);
  /// @return w(point) of a plate vector, on every rank
  /// @note Collective
  double operator()(Vec w) const;

private:
  dolfinx::la::petsc::Matrix _h;
  dolfinx::la::petsc::Vector _value;
};

/// @brief The film's largest slope |dw/dx| [rad] and largest bending strain
/// at its surfaces (h/2) |w_xx| [-] so far: the linear plate's range.
/// Sampled on 65 stations along the film's centre line (from the clamp to
/// the middle of the free edge: a bending film's largest slope and strain,
/// and on any film shape), by finite differences of w there (central,
/// second-order one-sided at the tip; the curvature at the clamp by linear
/// extrapolation from the first two interior stations).
class LinearRange
{
public:
  LinearRange(const plate::Plate& plate, double thickness);
  /// @brief Take the displacement w into the maxima
  /// @note Collective
  void update(Vec w);
  double max_slope_rad() const { return _slope; }
  double max_surface_strain() const { return _strain; }

  static constexpr int intervals = 64;

private:
  dolfinx::la::petsc::Matrix _h;
  dolfinx::la::petsc::Vector _values;
  petsc::OwnedVec _all;
  petsc::OwnedScatter _to_all;
  double _dx = 0.0, _half_h = 0.0, _slope = 0.0, _strain = 0.0;
};

} // namespace lcefsi::driver

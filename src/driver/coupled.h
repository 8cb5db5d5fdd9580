// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/FieldSnapshot.h"
#include "driver/run.h"
#include "fluid/stokes_cylinder.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace lcefsi::driver
{

/// One time step of a coupled run.
struct CouplingStep
{
  /// Time at the end of the step [s]
  double time = 0.0;
  /// Coupling iterations (fluid-then-film solves) of the step
  int iterations = 0;
  /// ||x~ - x||_2 of the last iteration [m] (interface displacements)
  double residual = 0.0;
  /// ... over ||x~||_2 [-] (0 for an interface at rest)
  double relative_residual = 0.0;
  bool converged = true;
  /// Fluid pseudo-time sub-iterations of all the step's iterations, and
  /// whether the last fluid solve met its tolerance
  int fluid_subiterations = 0;
  bool fluid_converged = true;
  /// Work done by the fluid on the film up to the end of the step [J]
  double fluid_work = 0.0;
  /// The film's energy (kinetic + strain) at the end of the step [J]
  double film_energy = 0.0;
  /// Energy the structural damping dissipated up to the end of the step [J]
  double dissipation = 0.0;
  /// The same work as fluid_work, measured by the gas [J]: the sum over the
  /// steps of dt times the face forces of the fluid's residual (wall_flux)
  /// dotted with the wall velocities it used (the BDF derivative of the
  /// face centres of its moving grid)
  double gas_side_work = 0.0;
  /// The largest difference over the film's faces between the wall velocity
  /// the fluid used and the film's velocity (Newmark's) mapped to the faces,
  /// H_f v, along the film's normal [m/s]; and the largest |H_f v| [m/s]
  double interface_velocity_mismatch = 0.0, film_face_velocity_max = 0.0;
};

/// Outcome of a coupled run: a film in a fluid.
struct CoupledRunResult
{
  /// The film: modes, tip probes and their statistics over the window
  RunResult film;
  /// The fluid: cells, force history of every named wall, grid quality,
  /// mesh-mover iterations
  FluidRunResult fluid;
  std::vector<CouplingStep> steps;
  /// Over the steps taken
  double coupling_iterations_mean = 0.0;
  int coupling_iterations_max = 0;
  double fluid_subiterations_mean = 0.0;
  long coupling_unconverged_steps = 0, fluid_unconverged_steps = 0;
  /// The interface: node rows and face rows (stations in 2-D)
  std::int64_t interface_nodes = 0, interface_faces = 0;
  /// Work of the fluid and of the light on the film over the run [J], and
  /// the film's energy change; with Newmark's average acceleration and no
  /// structural damping the change is their sum to round-off
  double fluid_work_j = 0.0, photo_work_j = 0.0, film_energy_change_j = 0.0;
  /// Energy the structural damping dissipated over the run [J]
  double structural_dissipation_j = 0.0;
  /// Per light period over the steady window (whole periods; empty without
  /// a periodic light, the reason in film.not_computed): the work the film
  /// does on the gas, the structural dissipation [J], their efficiency
  /// fluid work / photo work [-], and the energy balance's error: the
  /// film's energy change over the window minus (photo work - work on the
  /// gas - dissipation), over the photo work [-] (round-off with Newmark's
  /// average acceleration, which conserves the discrete energy exactly)
  std::optional<double> fluid_work_per_cycle_j,
      structural_dissipation_per_cycle_j, efficiency, energy_balance_error;
  /// The work of the fluid on the film over the run as the gas measures it
  /// (CouplingStep::gas_side_work) [J], beside the film's fluid_work_j
  double fluid_work_gas_side_j = 0.0;
  /// Per light period over the window: the work the film does on the gas as
  /// the gas measures it [J]; the interface's energy error, (film-side minus
  /// gas-side work on the gas over the window) / photo work [-]: the energy
  /// the partitioned coupling creates or destroys at the interface (Piperno
  /// & Farhat, Comput. Methods Appl. Mech. Engrg. 190, 2001), from the
  /// coupling residual and from the two sides' time integrators
  std::optional<double> fluid_work_gas_side_per_cycle_j, interface_energy_error;
  /// The interface's energy error over the window in joules (film-side
  /// minus gas-side work on the gas), also without light (Wall's flap)
  double interface_energy_error_j = 0.0;
  /// Over the window: the largest interface velocity mismatch over the
  /// largest film face velocity [-] (CouplingStep)
  std::optional<double> interface_velocity_mismatch;
  /// Per step: the force of the film on its clamp [N] along x and z, the
  /// gas's force on the film less the film's inertia int rho h w'' dA (the
  /// photo-moments and the damping are internal); along x the gas's force
  /// less int rho h u'' dA, which only the geometrically exact film has
  /// (the Kirchhoff plate has no in-plane motion)
  std::vector<std::array<double, 2>> clamp_force;
  /// Over the window's whole light periods: the clamp force's mean (along
  /// x, the thrust a flapper feels, positive along +x, away from the wall)
  /// and half its peak-to-peak swing [N]
  std::optional<double> clamp_force_x_mean_n, clamp_force_x_amplitude_n,
      clamp_force_z_mean_n, clamp_force_z_amplitude_n;
  /// The gas load on the first mode, from the window's first harmonics of
  /// the modal displacement q = phi^T M u and the modal gas force G =
  /// phi^T f_gas (phi mass-normalised) at the light's omega: G/q = omega^2
  /// m_a - i omega c_a. added_mass_ratio m_a [-] (over the film's modal
  /// mass), gas_damping_ratio c_a / (2 omega_R (1 + m_a)) [-], the
  /// fluid-loaded resonance f_R = f_1 / sqrt(1 + m_a) [Hz], the quality
  /// factor of the film as run (gas and structural damping) and of the gas
  /// alone [-]. Measured at the run's amplitude (tip_amplitude_m): the
  /// equivalent linear load of the gas at that swing
  std::optional<double> added_mass_ratio, gas_damping_ratio, fluid_resonance_hz,
      quality_factor, gas_quality_factor;
  /// A 3-D scene (the film's width on the grid, not a span): Sader's
  /// slender-beam theory of the film's first mode in the fluid at rest
  /// (fluid::stokes::sader_cantilever with the film's width, mass per
  /// length and first vacuum mode), the reference for fluid_resonance_hz
  /// and quality_factor
  std::optional<fluid::stokes::CantileverInFluid> sader;
  /// false when the run stopped early (diverged, or a step short of a
  /// tolerance with on_unconverged_step = "stop"); `failure` says why. The
  /// histories up to the failure are kept
  bool completed = true;
  std::string failure;
  /// The signal (SIGINT, SIGTERM) that stopped the run after a step, or 0
  int interrupted_by = 0;
  /// output.field_interval > 0: the fluid and the film at t = 0 and every
  /// field_interval steps (rank 0 only; empty elsewhere)
  std::vector<FieldSnapshot> snapshots;
};

/// @brief Run a film in a fluid: the scene's coupling (strong, weak or
/// one_way) of the plate, the fluid and the mesh mover through the
/// interface map, step by step (docs/theory.md, "Partitioned coupling").
/// A numerical failure ends the run with completed = false and the
/// histories so far.
/// @throws lcefsi::Error on a scene the fluid grid cannot hold
/// @note Collective on MPI_COMM_WORLD
CoupledRunResult run_coupled(const Scene& scene,
                             const checkpoint::Control* checkpoints = nullptr);

} // namespace lcefsi::driver

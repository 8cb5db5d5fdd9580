// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/signal.h"
#include "fluid/Grid.h"
#include "scene/Scene.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lcefsi::plate
{
class Plate;
}
namespace lcefsi::fluid
{
class Grid;
}

/// The run of a scene: the solvers its effects call for, driven over its
/// time, and the results (src/scene reads and validates scenes only).
namespace lcefsi::checkpoint
{
struct Control;
}

namespace lcefsi::driver
{
using scene::Scene;

/// Time series at the tip probe (free-edge midpoint x = length, y = width/2).
struct Probes
{
  std::vector<double> time;             ///< [s]
  std::vector<double> tip_displacement; ///< w [m]
  std::vector<double> tip_velocity;     ///< dw/dt [m/s]
  /// in-plane displacement of the tip along x [m] (0 for the linear plate)
  std::vector<double> tip_x_displacement;
  std::vector<double> light;          ///< relative intensity [-]
  std::vector<double> photo_moment_x; ///< M_ph,xx [N]
  std::vector<double> photo_work;     ///< cumulative photo work [J]
};

/// Headline numbers and cost of a run (results.json).
struct RunResult
{
  /// False when the run stopped early (a signal): the histories are those
  /// up to the step named in failure
  bool completed = true;
  std::string failure;
  /// The signal that stopped the run (SIGINT, SIGTERM), or 0
  int interrupted_by = 0;
  /// Natural frequencies [Hz], ascending
  std::vector<double> modes_hz;
  /// Light frequency used [Hz]
  double light_frequency_hz = 0.0;
  /// Steady tip amplitude [m]: first harmonic at the light frequency for a
  /// sine light, half the peak-to-peak swing otherwise
  double tip_amplitude_m = 0.0;
  /// Half the peak-to-peak tip swing in the steady window [m]
  double tip_half_swing_m = 0.0;
  /// Mean tip displacement in the steady window [m]
  double tip_mean_m = 0.0;
  /// Tip displacement of the static film under full light [m]
  double tip_static_m = 0.0;
  /// Position (x, y, z) [m] of the tip's centre of the static film under
  /// full light (the linear plate's: (L, W/2, tip_static_m))
  std::array<double, 3> tip_static_position_m{};
  /// Which film ran and why (scene::kinematics_choice)
  bool nonlinear = false;
  std::string kinematics_reason;
  /// The linear plate's range over the run (LinearRange): the film's
  /// largest slope |dw/dx| [rad] and bending strain at its surfaces [-]
  double max_slope_rad = 0.0, max_surface_strain = 0.0;
  /// Mean period of the tip oscillation [s]
  std::optional<double> period_s;
  /// Phase lag of the tip behind the light [rad], the tip measured along its
  /// static photo-bending direction: 0 quasi-static, pi/2 at resonance
  std::optional<double> phase_lag_rad;
  /// Modal damping ratio of mode 1, zeta = damping * omega_1 / 2 [-]
  double damping_ratio_mode1 = 0.0;
  /// Photomechanical work done on the film per light cycle [J]
  std::optional<double> photo_work_per_cycle_j;
  /// Steady window [s, s] used for the numbers above
  std::array<double, 2> steady_window_s = {0.0, 0.0};
  /// After a finite pulse train (light.pulses > 0): the free decay of the
  /// tip from output.analysis_start (default: the end of the last pulse)
  /// to the end, fitted by signal::ring_down (its first mode: frequency,
  /// quality factor, damping ratio)
  std::optional<signal::RingDown> ring_down;
  std::array<double, 2> ring_down_window_s = {0.0, 0.0};
  /// Results that could not be computed from this run, with the reason
  /// (results.json "not_computed"; their values are null there)
  std::map<std::string, std::string> not_computed;
  /// Steps taken, largest Newton iterations in a step, largest residual
  long steps = 0;
  int newton_iterations_max = 0;
  double newton_residual_max = 0.0;
  /// Plate unknowns
  std::int64_t plate_unknowns = 0;
  /// Wall time per component [s]
  std::map<std::string, double> wall_time_s;
  /// Tip probe series
  Probes probes;
};

/// A sampled line: points and (p [Pa], u1, u2, u3 [m/s]) at each.
struct LineSamples
{
  std::string name;
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<double, 4>> values;
};

/// Force history and its statistics for one named wall (unsteady runs).
struct WallSeries
{
  std::string name;
  /// Force of the fluid on the wall per step: per unit span [N/m] in a 2-D
  /// scene, [N] in 3-D; drag along x, lift along z
  std::vector<std::array<double, 3>> force;
  /// Drag and lift coefficients per step: F / (rho U^2 L_ref / 2) (times
  /// the span in 3-D)
  std::vector<double> cd, cl;
  /// The coefficients' divisor rho U^2 L_ref / 2 (times the span in 3-D)
  double q_ref = 0.0;
  /// Over the analysis window (the second half of the run):
  double drag_coefficient_mean = 0.0;
  double lift_coefficient_mean = 0.0;
  double lift_coefficient_amplitude = 0.0; ///< half the peak-to-peak swing
  /// Lift (force along z) mean and half peak-to-peak swing [N/m in 2-D, N]
  double lift_mean = 0.0, lift_amplitude = 0.0;
  std::optional<double> frequency_hz; ///< of the lift oscillation
  std::optional<double> strouhal;     ///< f L_ref / U_ref
};

/// Outcome of a pure flow run (effects.fluid, no structure).
struct FluidRunResult
{
  /// False when the run stopped early (a signal): the histories are those
  /// up to the step named in failure
  bool completed = true;
  std::string failure;
  /// The signal that stopped the run (SIGINT, SIGTERM), or 0
  int interrupted_by = 0;
  /// Unsteady runs: time of each step [s], sub-iterations, final residual
  /// and convergence of each step, the force history of every named wall
  bool unsteady = false;
  std::vector<double> time;
  std::vector<int> subiterations;
  std::vector<double> step_residual;
  std::vector<bool> step_converged;
  std::vector<WallSeries> walls;
  /// A prescribed wall motion (fluid.motion): the wall's in-line force per
  /// unit span (2-D) or force (3-D) F(t) = A cos(omega t - phi) over the
  /// whole periods of the second half of the run, for the displacement
  /// X cos(omega t); the worst grid quality over all steps
  bool moving = false;
  fluid::Vec3 motion_direction{}; ///< unit direction of the motion
  double motion_force_amplitude = 0.0, motion_force_phase = 0.0;
  /// false when the run was too short for the force's harmonic fit
  bool motion_force_fitted = false;
  double body_size = 0.0; ///< o_grid: the diameter; box: reference length
  std::vector<double> motion_force; ///< in-line force at every step
  fluid::GridQuality grid_quality_worst;
  /// ASMRM: pseudo-time iterations of every grid update, and the updates
  /// that reached mesh_motion.max_iterations before the tolerance
  std::vector<int> mesh_iterations;
  int mesh_unconverged = 0;
  std::array<double, 2> analysis_window_s = {0.0, 0.0};
  /// Results that could not be computed from this run, with the reason
  /// (results.json "not_computed"; their values are null there)
  std::map<std::string, std::string> not_computed;
  double reference_length = 0.0;
  std::int64_t cells = 0;
  int iterations = 0;
  /// The iterations' work in fine-grid AF-ADI iterations, and the grid
  /// levels of the pseudo-time solver (1 = AF-ADI alone)
  double work_units = 0.0;
  int levels = 1;
  bool converged = false;
  /// Final residual norms (continuity, momentum x, y, z)
  std::array<double, 4> residual{};
  /// (iteration, largest residual norm)
  std::vector<std::pair<int, double>> history;
  double density = 0.0, viscosity = 0.0, beta = 0.0, velocity_scale = 0.0;
  /// Reynolds number U_ref L_ref / nu with L_ref the largest grid edge
  double reynolds = 0.0;
  std::map<std::string, double> wall_time_s;
  std::vector<LineSamples> lines;
  /// The grid and the gathered cell field (p, u1, u2, u3) on rank 0
  std::shared_ptr<fluid::Grid> grid;
  std::vector<double> field;
};

/// @brief Run a pure flow scene: to its steady state, or in time (dual time
/// stepping) when fluid.mode = "unsteady".
/// @throws lcefsi::Divergence naming step, cell and residual when a step
/// misses its tolerance and fluid.on_unconverged_step = "stop"
/// @note Collective on MPI_COMM_WORLD
FluidRunResult run_fluid(const Scene& scene,
                         const checkpoint::Control* checkpoints = nullptr);

/// @brief The plate the scene asks for.
std::unique_ptr<plate::Plate> make_plate(const Scene& scene);

/// @brief Natural frequencies of the scene's film [Hz], ascending.
/// @note Collective on MPI_COMM_WORLD
std::vector<double> film_modes_hz(const Scene& scene);

/// @brief Run a scene (this version: the film in vacuum under its light).
/// @note Collective on MPI_COMM_WORLD
RunResult run(const Scene& scene,
              const checkpoint::Control* checkpoints = nullptr);

} // namespace lcefsi::driver

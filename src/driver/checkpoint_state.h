// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

// The members of the run results that a checkpoint holds: the histories so
// far and the counters the results are made of. What a run computes only at
// its end (statistics, the final field, the grid handle) is left out and
// computed again by the resumed run.

#include "common/FieldSnapshot.h"
#include "common/archive.h"
#include "common/checkpoint.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "common/log.h"
#include "driver/coupled.h"
#include "driver/run.h"
#include "fluid/Grid.h"
#include "time/Newmark.h"

namespace lcefsi
{
template <class Archive>
void serialize(Archive& ar, FieldSnapshot& f)
{
  ar(f.time, f.nodes, f.cells, f.film_n, f.film_xyz, f.film_w);
}
} // namespace lcefsi

namespace lcefsi::fluid
{
template <class Archive>
void serialize(Archive& ar, GridQuality& q)
{
  ar(q.min_volume, q.max_skewness, q.max_aspect_change);
}
} // namespace lcefsi::fluid

namespace lcefsi::time
{
template <class Archive>
void serialize(Archive& ar, NewmarkState& s)
{
  ar(s.u, s.v, s.a, s.f, s.steps);
}
} // namespace lcefsi::time

namespace lcefsi::driver
{
template <class Archive>
void serialize(Archive& ar, Probes& p)
{
  ar(p.time, p.tip_displacement, p.tip_velocity, p.tip_x_displacement, p.light,
     p.photo_moment_x, p.photo_work);
}

template <class Archive>
void serialize(Archive& ar, RunResult& r)
{
  ar(r.modes_hz, r.light_frequency_hz, r.tip_static_m, r.tip_static_position_m,
     r.damping_ratio_mode1, r.not_computed, r.steps, r.newton_iterations_max,
     r.newton_residual_max, r.plate_unknowns, r.probes, r.max_slope_rad,
     r.max_surface_strain);
}

template <class Archive>
void serialize(Archive& ar, WallSeries& w)
{
  ar(w.name, w.force, w.cd, w.cl, w.q_ref);
}

template <class Archive>
void serialize(Archive& ar, FluidRunResult& r)
{
  ar(r.unsteady, r.time, r.subiterations, r.step_residual, r.step_converged,
     r.walls, r.moving, r.motion_direction, r.motion_force,
     r.grid_quality_worst, r.mesh_iterations, r.mesh_unconverged,
     r.not_computed, r.cells, r.iterations, r.work_units, r.levels, r.converged,
     r.residual);
}

template <class Archive>
void serialize(Archive& ar, CouplingStep& c)
{
  ar(c.time, c.iterations, c.residual, c.relative_residual, c.converged,
     c.fluid_subiterations, c.fluid_converged, c.fluid_work, c.film_energy,
     c.dissipation, c.gas_side_work, c.interface_velocity_mismatch,
     c.film_face_velocity_max);
}

template <class Archive>
void serialize(Archive& ar, CoupledRunResult& r)
{
  ar(r.film, r.fluid, r.steps, r.coupling_unconverged_steps,
     r.fluid_unconverged_steps, r.clamp_force, r.snapshots);
}

/// @brief The end of time step n of a run (collective): a checkpoint of
/// `state` when one is due or a signal was caught on any rank.
/// @param[in] checkpoints The run's checkpoints (null: none, and no test
///            hook)
/// @param[in] kind "film", "fluid" or "coupled"
/// @param[in] state Visits the run's state with an archive: state(ar)
/// @return The signal caught (SIGINT, SIGTERM) on any rank, or 0: the run
/// stops after this step when it is not 0
template <class State>
int end_of_step(const checkpoint::Control* checkpoints, const char* kind,
                long n, double t, State&& state)
{
  const int sig = interrupt::caught(MPI_COMM_WORLD);
  if (!checkpoints)
    return sig;
  if (checkpoints->due(n) || (sig != 0 && checkpoints->enabled()))
  {
    archive::Writer w;
    w(n);
    state(w);
    checkpoint::write(*checkpoints, kind, n, t, w, MPI_COMM_WORLD);
  }
  checkpoint::maybe_kill(*checkpoints, n);
  return sig;
}

/// @brief Restore a run's state from the checkpoint it resumes from (a
/// no-op when it starts afresh).
/// @return The first time step to solve: 1, or the checkpoint's step + 1
template <class State>
long resume_from(const checkpoint::Control* checkpoints, const char* kind,
                 State&& state)
{
  if (!checkpoints || !checkpoints->resuming())
    return 1;
  archive::Reader r
      = checkpoint::read(checkpoints->resume, kind, MPI_COMM_WORLD);
  long n = 0;
  r(n);
  state(r);
  LCEFSI_CHECK(r.at_end(),
               "checkpoint {} holds more than this run's state: it was "
               "written by another version or for another scene",
               r.source());
  log::info("resumed after time step {} from {}", n,
            checkpoints->resume.string());
  return n + 1;
}

/// @brief Mark a run's result stopped by signal `sig` after step n of
/// n_steps (completed: false, the signal, the message), and log it.
template <class Result>
void mark_interrupted(Result& r, int sig, long n, long n_steps, double t,
                      const checkpoint::Control* checkpoints)
{
  r.completed = false;
  r.interrupted_by = sig;
  r.failure = fmt::format(
      "interrupted by {} after time step {} of {} (t = {:.6g} s); the "
      "histories up to it are kept{}",
      interrupt::name(sig), n, n_steps, t,
      checkpoints && checkpoints->enabled()
          ? ", and lcefsi resume continues the run"
          : "");
  log::warn("{}", r.failure);
}

} // namespace lcefsi::driver

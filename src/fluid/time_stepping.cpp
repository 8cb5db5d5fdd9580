// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// The pseudo-time iteration and its two uses: the steady solve and dual
// time stepping (BDF1/BDF2, docs/theory.md Eq. F23) with transactional
// steps (solve_step as often as asked, accept_step, reject_step).
#include "common/Timer.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "common/log.h"
#include "common/petsc.h"
#include "fluid/FluidSolver.h"
#include "fluid/detail.h"

#include <petscdmda.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace lcefsi::fluid
{
using namespace detail;

FluidSolver::PseudoRun
FluidSolver::pseudo_iterate(double rtol, double atol, int max_iterations,
                            std::vector<std::pair<int, double>>* history,
                            bool progress, const std::string& where,
                            double reference)
{
  PseudoRun res;
  // growth of the residual over its start that stops the iteration as
  // diverged: no shipped scene or test comes near it (the whole suite and
  // the smoke runs of every scene pass with it), the 32^2 cavity at CFL 1e5
  // crosses it while still finite (stability_fluid_large_dt)
  constexpr double divergence_growth = 1e6;
  std::array<double, 4> r0{};
  const Box& o = _grid->owned();
  auto last_report = std::chrono::steady_clock::now();
  // a time step's sub-iterations on a fixed grid keep the spatial part of
  // their residuals: the last one's starts the next step's reference
  _keep_spatial = _bdf[0] != 0.0 && !_grid->moving();
  _q_spatial.clear();
  for (int it = 0;; ++it)
  {
    update_ghosts();
    LCEFSI_PETSC_CHECK(VecGetArrayRead(_q_local, &_ql));
    compute_residual();
    const auto norms = residual_norms(_r);
    // the residuals of all four equations share a unit (R / V in m/s^2):
    // converged when the largest has dropped by rtol from the largest of
    // the first iteration, or fell below the floor atol (a per-equation
    // drop would chase the round-off of an equation that starts at zero)
    double worst = 0.0;
    bool finite = true;
    for (int c = 0; c < 4; ++c)
    {
      if (it == 0)
        r0[c] = norms[c];
      finite &= std::isfinite(norms[c]);
      worst = std::max(worst, norms[c]);
    }
    const double worst0
        = reference > 0.0 ? reference : *std::max_element(r0.begin(), r0.end());
    const double worst_rel = worst0 > 0.0 ? worst / worst0 : 0.0;
    const bool done = worst <= std::max(rtol * worst0, atol);
    res.residual = norms;
    res.iterations = it;
    res.worst = worst;
    res.drop = worst_rel;
    if (it == 0)
      res.first = worst;
    if (history)
      history->emplace_back(it, worst);
    if (spdlog::should_log(spdlog::level::trace))
    {
      const auto [cell, value] = worst_cell();
      log::trace("fluid: {}pseudo-iteration {}: residual {:.3e}, drop {:.3e}, "
                 "worst cell ({}, {}, {}) {:.3e}",
                 where, it, worst, worst_rel, cell[0], cell[1], cell[2], value);
    }
    // progress on rank 0 about every 5 s, with a guess of the iterations
    // left from the mean convergence rate so far
    if (progress
        && std::chrono::steady_clock::now() - last_report
               > std::chrono::seconds(5))
    {
      last_report = std::chrono::steady_clock::now();
      const double drop = worst_rel > 0.0 ? worst_rel : 1.0;
      const double rate = it > 0 ? std::log(drop) / it : 0.0;
      const std::string left
          = rate < 0.0 ? fmt::format("~{:.0f}", std::log(rtol / drop) / rate)
                       : std::string("?");
      log::info("fluid: pseudo-iteration {}, residual {:.3e} (drop {:.2e} of "
                "{:.0e}), {} iterations left at the mean rate",
                it, worst, drop, rtol, left);
    }
    // a residual grown this far above where it started is a diverging
    // iteration: stop while the worst cell can still be told (a few
    // iterations on, the whole field is NaN and every cell is the worst)
    if (finite && worst > divergence_growth * worst0 && worst0 > 0.0)
    {
      LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
      _ql = nullptr;
      const auto [cell, value] = worst_cell();
      throw Divergence(fmt::format(
          "fluid: the residual {}grew to {:.3e} m/s^2 at pseudo-iteration {}, "
          "{:.1e} times the {:.3e} it dropped from: the iteration diverges "
          "(lower fluid.cfl); worst cell ({}, {}, {}) with {:.3e}",
          where, worst, it, worst / worst0, worst0, cell[0], cell[1], cell[2],
          value));
    }
    if (!finite)
    {
      LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
      _ql = nullptr;
      const auto [cell, value] = worst_cell();
      throw Divergence(fmt::format(
          "fluid: non-finite residual {}at pseudo-iteration {}, worst cell "
          "({}, {}, {}); residual norms (continuity, momentum) = ({:.3e}, "
          "{:.3e}, {:.3e}, {:.3e})",
          where, it, cell[0], cell[1], cell[2], norms[0], norms[1], norms[2],
          norms[3]));
    }
    if (done)
    {
      res.converged = true;
      LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
      _ql = nullptr;
      if (_keep_spatial)
      {
        const PetscScalar* q;
        LCEFSI_PETSC_CHECK(VecGetArrayRead(_q, &q));
        _q_spatial.assign(q, q + _r.size());
        LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q, &q));
      }
      break;
    }
    if (it >= max_iterations)
    {
      LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
      _ql = nullptr;
      break;
    }
    // a steady solve (the one that reports progress) stops at a signal with
    // its current iterate: every rank asks every 10 iterations, so all stop
    // at the same one (a time step's sub-iterations end with their step)
    if (progress && it > 0 && it % 10 == 0)
      if (const int sig = interrupt::caught(_grid->comm()))
      {
        res.interrupted_by = sig;
        LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
        _ql = nullptr;
        break;
      }
    if (_p.solver == PseudoSolver::NewtonKrylov)
      res.work_units
          += newton_krylov_update(worst > 0.0 ? res.first / worst : 1.0);
    else if (_coarse.empty())
    {
      af_adi_update();
      res.work_units += 1.0;
    }
    else
    {
      // a FAS cycle whose first smoothing starts from this residual
      double work = 0.0;
      int done = 0;
      if (_p.multigrid.pre_smoothing > 0)
      {
        af_adi_update();
        work = 1.0;
        done = 1;
      }
      else
      {
        LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
        _ql = nullptr;
      }
      cycle(0, work, done);
      res.work_units += work;
    }
  }
  _keep_spatial = false;
  return res;
}

double FluidSolver::reference_from_last_step()
{
  // the kept residual belongs to Q^n where its state is Q^n bit for bit
  // (a step accepted as it converged; not after a rejected trial, a
  // pressure level fixed afterwards, a checkpoint or a state set anew),
  // decided on every rank together
  int mine
      = !_grid->moving() && !_q_spatial.empty()
        && _r_spatial.size() == _r.size()
        && _q_spatial.size() == _q_level_n.size()
        && std::equal(_q_spatial.begin(), _q_spatial.end(), _q_level_n.begin());
  int all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, _grid->comm());
  if (!all)
    return -1.0;
  // compute_residual's time terms at Q^n, in its order of operations
  std::vector<double> r = _r_spatial;
  const Grid& gr = *_grid;
  const Box& o = gr.owned();
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
      {
        const auto id = 4 * o(i, j, k);
        const double v = gr.volume(i, j, k);
        for (int c = 1; c < 4; ++c)
          r[id + c] += v * _bdf[0] * _q_level_n[id + c] + _bdf[1] * _qn[id + c]
                       + _bdf[2] * _qnm1[id + c];
      }
  const auto r0 = residual_norms(r);
  return *std::max_element(r0.begin(), r0.end());
}

void FluidSolver::fix_pressure_level()
{
  // With no outflow the pressure level is free (only gradients enter the
  // momentum balance, and the residual is gauge invariant): fix it so the
  // volume-weighted mean pressure is zero, independently of the iteration
  // path and of the decomposition.
  bool level_fixed = false;
  for (const auto& b : _p.boundary)
    level_fixed
        |= b.type == BoundaryType::Outflow || b.type == BoundaryType::Farfield;
  for (const auto& bp : _p.patches)
    level_fixed |= bp.condition.type == BoundaryType::Outflow
                   || bp.condition.type == BoundaryType::Farfield;
  if (level_fixed)
    return;
  const Box& o = _grid->owned();
  PetscScalar* q;
  LCEFSI_PETSC_CHECK(VecGetArray(_q, &q));
  double sums[2] = {0.0, 0.0}, all[2];
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
      {
        const double v = _grid->volume(i, j, k);
        sums[0] += v * q[4 * o(i, j, k)];
        sums[1] += v;
      }
  MPI_Allreduce(sums, all, 2, MPI_DOUBLE, MPI_SUM, _grid->comm());
  const double mean = all[0] / all[1];
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
        q[4 * o(i, j, k)] -= mean;
  LCEFSI_PETSC_CHECK(VecRestoreArray(_q, &q));
}

SteadyResult FluidSolver::solve_steady()
{
  SteadyResult res;
  Timer timer;
  timer.start();
  _bdf = {0.0, 0.0, 0.0};
  sync_levels();
  const PseudoRun run = pseudo_iterate(_p.rtol, _p.atol, _p.max_iterations,
                                       &res.history, true, "");
  res.iterations = run.iterations;
  res.work_units = run.work_units;
  res.converged = run.converged;
  res.residual = run.residual;
  res.interrupted_by = run.interrupted_by;
  fix_pressure_level();
  timer.stop();
  res.wall_time_s = timer.seconds();
  return res;
}

void FluidSolver::store_time_level(const PetscScalar* q,
                                   std::vector<double>& vq) const
{
  // V Q of every owned cell at this time level (the volume of the level:
  // a moving grid supplies it from the geometric conservation law)
  const Box& o = _grid->owned();
  vq.assign(q, q + _r.size());
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
      {
        const auto id = 4 * o(i, j, k);
        const double v = _grid->volume(i, j, k);
        for (int c = 0; c < 4; ++c)
          vq[id + c] *= v;
      }
}

void FluidSolver::start_unsteady(double t0)
{
  _time = t0;
  _step = 0;
  _dt_last = 0.0;
  const PetscScalar* q;
  LCEFSI_PETSC_CHECK(VecGetArrayRead(_q, &q));
  store_time_level(q, _qn);
  _qnm1 = _qn;
  _q_level_n.assign(q, q + _r.size());
  _q_level_nm1 = _q_level_n;
  LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q, &q));
}

StepResult FluidSolver::advance(double dt, const DualTimeParameters& p)
{
  const StepResult res = solve_step(dt, p);
  accept_step();
  return res;
}

void FluidSolver::accept_step()
{
  LCEFSI_CHECK(_pending, "fluid: accept_step() without a solved step");
  // shift the time levels, the grid's and the face velocities' history
  const PetscScalar* q;
  LCEFSI_PETSC_CHECK(VecGetArrayRead(_q, &q));
  std::swap(_qnm1, _qn);
  store_time_level(q, _qn);
  std::swap(_q_level_nm1, _q_level_n);
  _q_level_n.assign(q, q + _r.size());
  LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q, &q));
  for (int l = 0; l < levels(); ++l)
  {
    FluidSolver& s = level(l);
    s._grid->commit();
    if (s._grid->moving())
      for (int d = 0; d < 3; ++d)
      {
        s._uf_nm1[d] = s._uf_n[d];
        s._uf_n[d] = s._uf[d];
      }
  }
  _last_converged = _pending_converged;
  _time += _pending_dt;
  _dt_last = _pending_dt;
  ++_step;
  _bdf = {0.0, 0.0, 0.0};
  _pending = false;
}

void FluidSolver::reject_step()
{
  // the state of level n again; the grid keeps its trial position until
  // the next move_grid()
  PetscScalar* q;
  LCEFSI_PETSC_CHECK(VecGetArray(_q, &q));
  std::copy(_q_level_n.begin(), _q_level_n.end(), q);
  LCEFSI_PETSC_CHECK(VecRestoreArray(_q, &q));
  _bdf = {0.0, 0.0, 0.0};
  _pending = false;
}

StepResult FluidSolver::solve_step(double dt, const DualTimeParameters& p)
{
  LCEFSI_CHECK(dt > 0.0 && std::isfinite(dt),
               "fluid: time step dt = {} s must be > 0", dt);
  LCEFSI_CHECK(!_qn.empty(), "fluid: advance() before start_unsteady()");
  // every trial starts from the accepted level n (a warm start keeps the
  // last trial to start from once the reference residual is known)
  const bool warm = p.warm_start && _pending;
  std::vector<double> trial;
  {
    PetscScalar* q;
    LCEFSI_PETSC_CHECK(VecGetArray(_q, &q));
    if (warm)
      trial.assign(q, q + _q_level_n.size());
    std::copy(_q_level_n.begin(), _q_level_n.end(), q);
    LCEFSI_PETSC_CHECK(VecRestoreArray(_q, &q));
  }
  // BDF weights over dt (docs/theory.md Eq. F23): BDF1 on the first step,
  // then variable-step BDF2 with w = dt_n / dt_(n-1)
  if (_step == 0)
    _bdf = {1.0 / dt, -1.0 / dt, 0.0};
  else
  {
    const double w = dt / _dt_last;
    _bdf = {(1.0 + 2.0 * w) / ((1.0 + w) * dt), -(1.0 + w) / dt,
            w * w / ((1.0 + w) * dt)};
  }
  compute_grid_fluxes();
  sync_levels();
  // first sub-iterate: Q^n, or its velocity extrapolated linearly from the
  // levels n and n-1 when the last step converged (extrapolating an unconverged
  // step amplifies its error: the impulsive start of a cylinder diverged).
  // Q^(n-1) is kept as a state, not recovered from V^(n-1) Q^(n-1): the
  // grid's volume now is that of level n+1
  // The step's residual drop is measured from the residual of Q^n at the
  // new level in both cases, so that a better first iterate ends the step
  // sooner instead of asking for a smaller residual.
  // A warm trial (a coupling iteration after the first) keeps the first
  // trial's reference: the interface has moved a little since, and its
  // residual evaluation was 4 % of a coupled run's instructions.
  double reference = warm ? _pending_reference : 0.0;
  const bool extrapolate
      = !warm && p.extrapolate && _step > 0 && _last_converged;
  if (extrapolate && !warm)
    reference = reference_from_last_step();
  if ((warm && reference <= 0.0) || (extrapolate && reference <= 0.0))
  {
    update_ghosts();
    LCEFSI_PETSC_CHECK(VecGetArrayRead(_q_local, &_ql));
    compute_residual();
    LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
    _ql = nullptr;
    const auto r0 = residual_norms(_r);
    reference = *std::max_element(r0.begin(), r0.end());
  }
  if (warm)
  {
    PetscScalar* q;
    LCEFSI_PETSC_CHECK(VecGetArray(_q, &q));
    std::copy(trial.begin(), trial.end(), q);
    LCEFSI_PETSC_CHECK(VecRestoreArray(_q, &q));
  }
  else if (extrapolate)
  {
    const double w = dt / _dt_last;
    PetscScalar* q;
    LCEFSI_PETSC_CHECK(VecGetArray(_q, &q));
    // the velocity only: an extrapolated pressure (the multiplier of the
    // divergence constraint) starts pseudo-acoustic waves that the
    // sub-iterations must then damp; on the oscillating wire, extrapolating
    // all of Q took 30 sub-iterations a step, the velocity only 17, none 19
    for (std::size_t id = 0; id < _q_level_n.size(); ++id)
      q[id] = id % 4 == 0
                  ? _q_level_n[id]
                  : _q_level_n[id] + w * (_q_level_n[id] - _q_level_nm1[id]);
    LCEFSI_PETSC_CHECK(VecRestoreArray(_q, &q));
  }
  StepResult res;
  res.step = _step + 1;
  const PseudoRun run
      = pseudo_iterate(p.rtol, p.atol, p.max_subiterations, nullptr, false,
                       fmt::format("in time step {} ", res.step), reference);
  if (reference > 0.0)
    log::debug("fluid: step {}: residual of Q^n {:.3e}, extrapolated first "
               "iterate {:.3e}, {} sub-iterations",
               res.step, reference, run.first, run.iterations);
  res.subiterations = run.iterations;
  res.work_units = run.work_units;
  res.converged = run.converged;
  res.residual = run.residual;
  res.residual_max = run.worst;
  res.residual_drop = run.drop;
  res.worst_cell = worst_cell().first;
  fix_pressure_level();
  _pending = true;
  _pending_converged = run.converged;
  _pending_reference = reference > 0.0 ? reference : run.first;
  _pending_dt = dt;
  res.time = _time + dt;
  return res;
}

} // namespace lcefsi::fluid

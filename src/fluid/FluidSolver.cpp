// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// The solver's state: construction, the state's set and get, the grid's
// motion and its face fluxes (the GCL), the gathered field.
#include "fluid/FluidSolver.h"
#include "common/archive.h"
#include "common/error.h"
#include "common/log.h"
#include "common/petsc.h"
#include "fluid/detail.h"

#include <petscdmda.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lcefsi::fluid
{
using namespace detail;

FluidSolver::FluidSolver(std::shared_ptr<Grid> grid, const FluidParameters& p)
    : _grid(std::move(grid)), _p(p), _nu(p.viscosity / p.density)
{
  LCEFSI_CHECK(p.beta > 0.0, "fluid: beta = {} m^2/s^2 must be > 0", p.beta);
  LCEFSI_CHECK(p.density > 0.0 && p.viscosity > 0.0,
               "fluid: density {} kg/m^3 and viscosity {} Pa s must be > 0",
               p.density, p.viscosity);
  LCEFSI_CHECK(p.cfl > 0.0, "fluid: cfl = {} must be > 0", p.cfl);
  for (int d = 0; d < 3; ++d)
  {
    const bool per = _grid->periodic()[d];
    for (int s = 0; s < 2; ++s)
      LCEFSI_CHECK(per == (bc(d, s).type == BoundaryType::Periodic),
                   "fluid: boundary {} of direction {} is {}periodic but the "
                   "grid is {}periodic there",
                   s == 0 ? "min" : "max", d, per ? "not " : "",
                   per ? "" : "not ");
    _skip[d] = _grid->n_cells()[d] == 1
               && bc(d, 0).type == BoundaryType::Symmetry
               && bc(d, 1).type == BoundaryType::Symmetry;
  }
  const auto& nc = _grid->n_cells();
  for (std::size_t m = 0; m < p.patches.size(); ++m)
  {
    const BoundaryPatch& bp = p.patches[m];
    LCEFSI_CHECK(bp.face >= 0 && bp.face < 6,
                 "fluid: boundary patch {} has face {}; allowed 0..5", m + 1,
                 bp.face);
    const int d = bp.face / 2;
    LCEFSI_CHECK(!_grid->periodic()[d]
                     && bp.condition.type != BoundaryType::Periodic,
                 "fluid: boundary patch {} lies on a periodic face or is "
                 "periodic; periodicity belongs to whole faces",
                 m + 1);
    for (int t = 0; t < 2; ++t)
    {
      const int e = (d + 1 + t) % 3;
      const auto [lo, hi] = bp.range[t];
      LCEFSI_CHECK(0 <= lo && lo < hi && hi <= nc[e],
                   "fluid: boundary patch {} covers cells [{}, {}) along "
                   "direction {}, outside the grid's 0..{} cells; allowed: "
                   "0 <= lo < hi <= {}",
                   m + 1, lo, hi, e, nc[e], nc[e]);
    }
  }
  build_bodies();
  LCEFSI_PETSC_CHECK(DMCreateGlobalVector(_grid->cell_dm(), _q.out()));
  LCEFSI_PETSC_CHECK(DMCreateLocalVector(_grid->cell_dm(), _q_local.out()));
  // ghosts nothing fills (a skipped direction's) stay NaN, so that a stencil
  // reading one fails at once instead of using a stale value
  LCEFSI_PETSC_CHECK(
      VecSet(_q_local, std::numeric_limits<double>::quiet_NaN()));
  const auto n = _grid->owned().size();
  _r.assign(4 * n, 0.0);
  _dtau.assign(n, 0.0);
  _x1.assign(4 * n, 0.0);
  _x2.assign(4 * n, 0.0);
  _dq.assign(4 * n, 0.0);
  set_uniform(p.initial_pressure, p.initial_velocity);
  if (p.solver == PseudoSolver::Multigrid)
    build_levels();
  if (p.source)
  {
    _source.assign(4 * n, 0.0);
    const Box& o = _grid->owned();
    for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
      for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
        for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
        {
          const auto sv = p.source(_grid->centre(i, j, k));
          const double v = _grid->volume(i, j, k);
          for (int c = 0; c < 4; ++c)
            _source[4 * o(i, j, k) + c] = v * sv[c];
        }
  }
}

FluidSolver::~FluidSolver() = default;

void FluidSolver::set_uniform(double pressure, const Vec3& u)
{
  set(
      [&](const Vec3&) -> std::array<double, 4> {
        return {pressure, u[0], u[1], u[2]};
      });
}

void FluidSolver::set(
    const std::function<std::array<double, 4>(const Vec3&)>& f)
{
  PetscScalar* a;
  LCEFSI_PETSC_CHECK(VecGetArray(_q, &a));
  const Box& o = _grid->owned();
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
      {
        const auto v = f(_grid->centre(i, j, k));
        const auto id = 4 * o(i, j, k);
        a[id] = v[0] / _p.density;
        for (int c = 1; c < 4; ++c)
          a[id + c] = v[c];
      }
  LCEFSI_PETSC_CHECK(VecRestoreArray(_q, &a));
}

ac::State FluidSolver::cell_state(std::int32_t i, std::int32_t j,
                                  std::int32_t k) const
{
  const PetscScalar* a;
  LCEFSI_PETSC_CHECK(VecGetArrayRead(_q, &a));
  const auto id = 4 * _grid->owned()(i, j, k);
  State s(a[id], a[id + 1], a[id + 2], a[id + 3]);
  LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q, &a));
  return s;
}

void FluidSolver::compute_grid_fluxes()
{
  // G_f = a0 dV^(n+1/2) - a2 dV^(n-1/2) (docs/theory.md Eq. F25 with the
  // step's BDF weights): the cell sum of outward G_f is then the BDF volume
  // rate a0 V^(n+1) + a1 V^n + a2 V^(n-1), to round-off (Eq. F26)
  // and the face velocities by the same weights on the face centres
  if (!_grid->moving())
    return;
  const Grid& gr = *_grid;
  const Box& g = gr.ghosted();
  for (int d = 0; d < 3; ++d)
  {
    _kt[d].assign(g.size(), 0.0);
    // the velocities of the last two accepted steps (zero before the grid
    // moved; accept_step() shifts them)
    if (_uf_n[d].empty())
      _uf_n[d].assign(g.size(), Vec3d::Zero());
    if (_uf_nm1[d].empty())
      _uf_nm1[d].assign(g.size(), Vec3d::Zero());
    _uf[d].assign(g.size(), Vec3d::Zero());
    _af[d].assign(g.size(), Vec3d::Zero());
    for (std::int32_t k = g.lo[2]; k < g.lo[2] + g.n[2]; ++k)
      for (std::int32_t j = g.lo[1]; j < g.lo[1] + g.n[1]; ++j)
        for (std::int32_t i = g.lo[0]; i < g.lo[0] + g.n[0]; ++i)
        {
          const auto id = g(i, j, k);
          _kt[d][id] = -(_bdf[0] * gr.sweep(d, i, j, k)
                         - _bdf[2] * gr.sweep_previous(d, i, j, k));
          _uf[d][id] = _bdf[0] * v3(gr.face_centre_level(0, d, i, j, k))
                       + _bdf[1] * v3(gr.face_centre_level(1, d, i, j, k))
                       + _bdf[2] * v3(gr.face_centre_level(2, d, i, j, k));
          _af[d][id] = _bdf[0] * _uf[d][id] + _bdf[1] * _uf_n[d][id]
                       + _bdf[2] * _uf_nm1[d][id];
        }
  }
}

void FluidSolver::move_grid(const NodeFunction& next)
{
  LCEFSI_CHECK(!_qn.empty(), "fluid: move_grid() before start_unsteady()");
  _grid->move(next, fmt::format(" at time step {} (from t = {:.6g} s)",
                                _step + 1, _time));
  // the coarse levels' nodes are a subset of the fine ones
  NodeFunction f = next;
  for (int l = 1; l < levels(); ++l)
  {
    f = Grid::coarse_nodes(f, level(l - 1)._grid->n_cells());
    level(l)._grid->move(f, fmt::format(" (multigrid level {}) at time step "
                                        "{} (from t = {:.6g} s)",
                                        l, _step + 1, _time));
  }
}

void FluidSolver::save(archive::Writer& w) const
{
  LCEFSI_CHECK(!_pending, "fluid: save() with a step solved but neither "
                          "accepted nor rejected");
  w(_time, _dt_last, _step, _last_converged, _qn, _qnm1, _q_level_n,
    _q_level_nm1);
  for (int l = 0; l < levels(); ++l)
  {
    const FluidSolver& s = l == 0 ? *this : *_coarse[l - 1];
    const PetscScalar* q;
    PetscInt n;
    LCEFSI_PETSC_CHECK(VecGetLocalSize(s._q, &n));
    LCEFSI_PETSC_CHECK(VecGetArrayRead(s._q, &q));
    const std::vector<double> values(q, q + n);
    LCEFSI_PETSC_CHECK(VecRestoreArrayRead(s._q, &q));
    w(values, s._uf_n, s._uf_nm1);
    s._grid->save(w);
  }
}

void FluidSolver::load(archive::Reader& r)
{
  r(_time, _dt_last, _step, _last_converged, _qn, _qnm1, _q_level_n,
    _q_level_nm1);
  LCEFSI_CHECK(_qn.size() == _r.size() && _q_level_n.size() == _r.size(),
               "checkpoint {}: {} fluid values where this run's partition "
               "holds {}",
               r.source(), _qn.size(), _r.size());
  for (int l = 0; l < levels(); ++l)
  {
    FluidSolver& s = level(l);
    std::vector<double> values;
    r(values, s._uf_n, s._uf_nm1);
    PetscInt n;
    LCEFSI_PETSC_CHECK(VecGetLocalSize(s._q, &n));
    LCEFSI_CHECK(static_cast<std::size_t>(n) == values.size(),
                 "checkpoint {}: {} values on fluid level {} where this run "
                 "holds {}",
                 r.source(), values.size(), l, n);
    PetscScalar* q;
    LCEFSI_PETSC_CHECK(VecGetArray(s._q, &q));
    std::copy(values.begin(), values.end(), q);
    LCEFSI_PETSC_CHECK(VecRestoreArray(s._q, &q));
    s._grid->load(r);
  }
  _bdf = {0.0, 0.0, 0.0};
  _pending = false;
}

std::vector<double> FluidSolver::gather() const
{
  DM dm = _grid->cell_dm();
  petsc::OwnedVec natural, zero;
  petsc::OwnedScatter scatter;
  LCEFSI_PETSC_CHECK(DMDACreateNaturalVector(dm, natural.out()));
  LCEFSI_PETSC_CHECK(DMDAGlobalToNaturalBegin(dm, _q, INSERT_VALUES, natural));
  LCEFSI_PETSC_CHECK(DMDAGlobalToNaturalEnd(dm, _q, INSERT_VALUES, natural));
  LCEFSI_PETSC_CHECK(
      VecScatterCreateToZero(natural, scatter.out(), zero.out()));
  LCEFSI_PETSC_CHECK(
      VecScatterBegin(scatter, natural, zero, INSERT_VALUES, SCATTER_FORWARD));
  LCEFSI_PETSC_CHECK(
      VecScatterEnd(scatter, natural, zero, INSERT_VALUES, SCATTER_FORWARD));
  std::vector<double> out = petsc::local_values(zero);
  for (std::size_t c = 0; c < out.size(); c += 4)
    out[c] *= _p.density;
  return out;
}

} // namespace lcefsi::fluid

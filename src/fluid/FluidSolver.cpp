// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "fluid/FluidSolver.h"
#include "common/Timer.h"
#include "common/error.h"
#include "common/log.h"
#include "common/petsc.h"
#include "fluid/impl/block_tridiagonal.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <petscdmda.h>

namespace lcefsi::fluid
{
namespace
{
using ac::Block;
using ac::State;
using ac::Vec3d;
using Idx = Idx3;

Vec3d v3(const Vec3& a)
{
  return {a[0], a[1], a[2]};
}

Idx shifted(Idx c, int d, int by)
{
  c[d] += by;
  return c;
}

/// The rows of face_gradient's difference matrices for face (cn - 1/2) of
/// direction d, of a vector field: across the face at(N) - at(P); along each
/// other direction l the mean central difference over P and N, with
/// beside(c, l, dir) for the neighbours when bodies may mirror them, at()
/// of the neighbours otherwise; rows `zero` are zero (a velocity's along a
/// skipped direction, whose mirror ghosts would give zero)
template <class At, class Beside>
Eigen::Matrix3d face_differences(int d, const Idx& cn, bool bodies,
                                 const std::array<bool, 3>& zero, At at,
                                 Beside beside)
{
  const Idx cp = shifted(cn, d, -1);
  Eigen::Matrix3d m;
  for (int l = 0; l < 3; ++l)
  {
    Vec3d r;
    if (zero[l])
      r.setZero();
    else if (l == d)
      r = at(cn) - at(cp);
    else if (bodies)
    {
      const Vec3d pp = beside(cp, l, 1), pm = beside(cp, l, -1);
      const Vec3d np = beside(cn, l, 1), nm = beside(cn, l, -1);
      r = 0.25 * (pp + np - pm - nm);
    }
    else
      r = 0.25
          * (at(shifted(cp, l, 1)) + at(shifted(cn, l, 1))
             - at(shifted(cp, l, -1)) - at(shifted(cn, l, -1)));
    m.row(l) = r.transpose();
  }
  return m;
}

/// Line-solve block data of one face.
struct FaceBlocks
{
  Block ap, am; ///< split Jacobians
  double nv;    ///< viscous diagonal nu |S|^2 / V_f
  double kt;    ///< grid term of the face [m^3/s]
};

} // namespace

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
  LCEFSI_PETSC_CHECK(DMCreateGlobalVector(_grid->cell_dm(), &_q));
  LCEFSI_PETSC_CHECK(DMCreateLocalVector(_grid->cell_dm(), &_q_local));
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

void FluidSolver::build_bodies()
{
  const auto& nc = _grid->n_cells();
  for (std::size_t m = 0; m < _p.blanked.size(); ++m)
  {
    const BlankedBlock& b = _p.blanked[m];
    for (int d = 0; d < 3; ++d)
      LCEFSI_CHECK(0 <= b.lo[d] && b.lo[d] < b.hi[d] && b.hi[d] <= nc[d],
                   "fluid: blanked block {} covers cells [{}, {}) along "
                   "direction {}, outside the grid's {} cells; allowed: 0 <= "
                   "lo < hi <= {}",
                   m + 1, b.lo[d], b.hi[d], d, nc[d], nc[d]);
  }
  for (std::size_t m = 0; m < _p.internal_walls.size(); ++m)
  {
    const InternalWall& w = _p.internal_walls[m];
    LCEFSI_CHECK(w.direction >= 0 && w.direction < 3,
                 "fluid: internal wall {} has direction {}; allowed 0, 1, 2",
                 m + 1, w.direction);
    const int d = w.direction;
    LCEFSI_CHECK(w.index >= 1 && w.index < nc[d],
                 "fluid: internal wall {} lies on grid surface {} of "
                 "direction {}; allowed: an interior surface 1 .. {}",
                 m + 1, w.index, d, nc[d] - 1);
    for (int t = 0; t < 2; ++t)
    {
      const int e = (d + 1 + t) % 3;
      LCEFSI_CHECK(0 <= w.range[t][0] && w.range[t][0] < w.range[t][1]
                       && w.range[t][1] <= nc[e],
                   "fluid: internal wall {} covers cells [{}, {}) along "
                   "direction {}, outside the grid's {} cells",
                   m + 1, w.range[t][0], w.range[t][1], e, nc[e]);
    }
  }
  _bodies = !_p.blanked.empty() || !_p.internal_walls.empty();
  if (!_bodies)
    return;
  const Box& g = _grid->ghosted();
  _blank.assign(g.size(), 0);
  std::vector<int> block_of(g.size(), -1);
  for (std::size_t m = 0; m < _p.blanked.size(); ++m)
    _wall_info.push_back(
        {_p.blanked[m].name, v3(_p.blanked[m].velocity), _p.blanked[m].moving});
  for (const auto& w : _p.internal_walls)
    _wall_info.push_back({w.name, v3(w.velocity), w.moving});
  for (std::int32_t k = g.lo[2]; k < g.lo[2] + g.n[2]; ++k)
    for (std::int32_t j = g.lo[1]; j < g.lo[1] + g.n[1]; ++j)
      for (std::int32_t i = g.lo[0]; i < g.lo[0] + g.n[0]; ++i)
        for (std::size_t m = 0; m < _p.blanked.size(); ++m)
        {
          const BlankedBlock& b = _p.blanked[m];
          if (i >= b.lo[0] && i < b.hi[0] && j >= b.lo[1] && j < b.hi[1]
              && k >= b.lo[2] && k < b.hi[2])
          {
            _blank[g(i, j, k)] = 1;
            block_of[g(i, j, k)] = static_cast<int>(m);
          }
        }
  for (int d = 0; d < 3; ++d)
  {
    _wall_face[d].assign(g.size(), -1);
    for (std::int32_t k = g.lo[2]; k < g.lo[2] + g.n[2]; ++k)
      for (std::int32_t j = g.lo[1]; j < g.lo[1] + g.n[1]; ++j)
        for (std::int32_t i = g.lo[0]; i < g.lo[0] + g.n[0]; ++i)
        {
          const Idx cn = {i, j, k};
          const Idx cp = shifted(cn, d, -1);
          if (!g.contains(cp[0], cp[1], cp[2]))
            continue;
          const auto in = g(i, j, k), ip = g(cp[0], cp[1], cp[2]);
          if (_blank[in] != _blank[ip])
            _wall_face[d][in] = static_cast<std::int16_t>(
                _blank[in] ? block_of[in] : block_of[ip]);
          for (std::size_t m = 0; m < _p.internal_walls.size(); ++m)
          {
            const InternalWall& w = _p.internal_walls[m];
            if (w.direction != d || cn[d] != w.index)
              continue;
            bool in_range = true;
            for (int t = 0; t < 2; ++t)
            {
              const int e = (d + 1 + t) % 3;
              in_range &= cn[e] >= w.range[t][0] && cn[e] < w.range[t][1];
            }
            if (in_range)
              _wall_face[d][in]
                  = static_cast<std::int16_t>(_p.blanked.size() + m);
          }
        }
  }
}

std::pair<ac::Vec3d, ac::Vec3d> FluidSolver::neighbour(const Idx3& c, int l,
                                                       int dir) const
{
  const Idx nb = shifted(c, l, dir);
  const Grid& gr = *_grid;
  const Idx face = dir > 0 ? nb : c; // face (face - 1/2) between c and nb
  const int w = wall_at(l, face);
  if (w < 0)
    return {Vec3d(local_state(nb[0], nb[1], nb[2]).tail<3>()),
            v3(gr.centre(nb[0], nb[1], nb[2]))};
  const Vec3d uc = local_state(c[0], c[1], c[2]).tail<3>();
  const Vec3d xc = v3(gr.centre(c[0], c[1], c[2]));
  const Vec3d xf = v3(gr.face_centre(l, face[0], face[1], face[2]));
  return {2.0 * body_velocity(w, l, face) - uc, 2.0 * xf - xc};
}

ac::Vec3d FluidSolver::neighbour_centre(const Idx3& c, int l, int dir) const
{
  const Idx nb = shifted(c, l, dir);
  const Grid& gr = *_grid;
  const Idx face = dir > 0 ? nb : c;
  if (wall_at(l, face) < 0)
    return v3(gr.centre(nb[0], nb[1], nb[2]));
  const Vec3d xc = v3(gr.centre(c[0], c[1], c[2]));
  const Vec3d xf = v3(gr.face_centre(l, face[0], face[1], face[2]));
  return 2.0 * xf - xc;
}

Eigen::Matrix3d FluidSolver::wall_gradient(int d, const Idx3& cf, const Idx3& c,
                                           const Vec3d& uw) const
{
  const Grid& gr = *_grid;
  const bool lower = c == cf; // the wall is the lower face of c
  const int away = lower ? 1 : -1;
  const Vec3d u1 = local_state(c[0], c[1], c[2]).tail<3>();
  // second cell away from the wall, or the linear ghost if a wall is there
  const auto [u2, x2] = neighbour(c, d, away);
  (void)x2;
  const Vec3d ug = (8.0 * uw - 6.0 * u1 + u2) / 3.0;
  const Vec3d x1 = v3(gr.centre(c[0], c[1], c[2]));
  const Vec3d xg = 2.0 * v3(gr.face_centre(d, cf[0], cf[1], cf[2])) - x1;
  Eigen::Matrix3d x, du;
  for (int l = 0; l < 3; ++l)
  {
    Vec3d dx, dv;
    if (l == d)
    {
      dx = lower ? Vec3d(x1 - xg) : Vec3d(xg - x1);
      dv = lower ? Vec3d(u1 - ug) : Vec3d(ug - u1);
    }
    else
    {
      // along the wall: its velocity is uniform, so no tangential change;
      // the spacing from the fluid cell's neighbours (centres are defined
      // for ghost cells too)
      const Idx a = shifted(c, l, 1), b = shifted(c, l, -1);
      dx = 0.5
           * (v3(gr.centre(a[0], a[1], a[2]))
              - v3(gr.centre(b[0], b[1], b[2])));
      dv.setZero();
    }
    x.row(l) = dx.transpose();
    du.row(l) = dv.transpose();
  }
  return x.inverse() * du;
}

FluidSolver::~FluidSolver()
{
  if (_q)
    VecDestroy(&_q);
  if (_q_local)
    VecDestroy(&_q_local);
}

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

void FluidSolver::update_ghosts()
{
  // Neighbour and periodic ghosts from PETSc, then boundary ghosts (two
  // layers, mirrored; direction by direction so edges and corners are set).
  LCEFSI_PETSC_CHECK(
      DMGlobalToLocal(_grid->cell_dm(), _q, INSERT_VALUES, _q_local));
  PetscScalar* q;
  LCEFSI_PETSC_CHECK(VecGetArray(_q_local, &q));
  const Box& g = _grid->ghosted();
  const Box& o = _grid->owned();
  const auto& n = _grid->n_cells();
  for (int d = 0; d < 3; ++d)
  {
    // A skipped direction (the span of a 2-D scene) has no ghosts: no flux
    // crosses its faces and its differences are zero (face_differences);
    // its four layers were four times the owned cells, a fifth of a 2-D
    // run's time.
    if (_grid->periodic()[d] || _skip[d])
      continue;
    // the ghost layers beyond the boundary faces of direction d only
    for (int side = 0; side < 2; ++side)
    {
      Idx lo = g.lo,
          hi = {g.lo[0] + g.n[0], g.lo[1] + g.n[1], g.lo[2] + g.n[2]};
      for (int e = 0; e < 3; ++e)
        if (_skip[e])
        {
          lo[e] = o.lo[e];
          hi[e] = o.lo[e] + o.n[e];
        }
      if (side == 0)
        hi[d] = std::min(hi[d], 0);
      else
        lo[d] = std::max(lo[d], n[d]);
      for (std::int32_t k = lo[2]; k < hi[2]; ++k)
        for (std::int32_t j = lo[1]; j < hi[1]; ++j)
          for (std::int32_t i = lo[0]; i < hi[0]; ++i)
          {
            const Idx c = {i, j, k};
            const int layer = side == 0 ? -c[d] : c[d] - n[d] + 1; // 1 or 2
            Idx m = c;
            m[d] = side == 0 ? layer - 1 : n[d] - layer;
            m[d] = std::clamp(m[d], 0, n[d] - 1);
            const auto im = 4 * g(m[0], m[1], m[2]);
            const auto ig = 4 * g(i, j, k);
            const BoundaryCondition& b = bc(d, side, c);
            const double pm = q[im];
            const Vec3d um(q[im + 1], q[im + 2], q[im + 3]);
            // boundary face of this column (transverse index clamped to the
            // owned range where the ghost lies beyond it)
            Idx f = c;
            f[d] = side == 0 ? 0 : n[d];
            for (int e = 0; e < 3; ++e)
              if (e != d)
                f[e] = std::clamp(f[e], o.lo[e], o.lo[e] + o.n[e] - 1);
            // second interior cell, for quadratic/linear extrapolation
            Idx m2 = c;
            m2[d] = side == 0 ? 1 : n[d] - 2;
            const bool have2 = n[d] >= 2;
            const auto i2 = have2 ? 4 * g(m2[0], m2[1], m2[2]) : im;
            double pg = pm;
            Vec3d ug = um;
            switch (b.type)
            {
            case BoundaryType::Wall:
            case BoundaryType::Inflow:
            {
              // velocity given on the face. Layer 1: quadratic extrapolation
              // through the face value and the first two cells, so the face
              // shear is second order (docs/theory.md Eq. F13); layer 2: mirror
              const Vec3d uw = boundary_velocity(b, d, f);
              if (layer == 1 && have2)
                ug = (8.0 * uw - 6.0 * um
                      + Vec3d(q[i2 + 1], q[i2 + 2], q[i2 + 3]))
                     / 3.0;
              else
                ug = 2.0 * uw - um;
              // inflow: pressure extrapolated linearly from the interior
              if (b.type == BoundaryType::Inflow && layer == 1 && have2)
                pg = 2.0 * pm - q[i2];
              // a wall: the linear mirror of the face pressure of
              // wall_pressure (both layers on the line through the first two
              // cells)
              if (b.type == BoundaryType::Wall)
              {
                Idx c1 = c, c2;
                c1[d] = side == 0 ? 0 : n[d] - 1;
                const bool wall2 = second_cell(d, f, c1, c2);
                const double p1 = q[4 * g(c1[0], c1[1], c1[2])];
                pg = 2.0
                         * wall_pressure(d, f, c1, p1,
                                         wall2 ? q[4 * g(c2[0], c2[1], c2[2])]
                                               : p1,
                                         wall2, b.moving)
                     - pm;
              }
              break;
            }
            case BoundaryType::Outflow:
              pg = 2.0
                       * (b.pressure_profile ? b.pressure_profile(
                              _grid->face_centre(d, f[0], f[1], f[2]))
                                             : b.pressure)
                       / _p.density
                   - pm;
              // velocity: quadratic extrapolation (layer 1), so the viscous
              // stress on the face is second order; linear with two cells
              if (layer == 1 && n[d] >= 3)
              {
                Idx m3 = c;
                m3[d] = side == 0 ? 2 : n[d] - 3;
                const auto i3 = 4 * g(m3[0], m3[1], m3[2]);
                ug = 3.0 * um - 3.0 * Vec3d(q[i2 + 1], q[i2 + 2], q[i2 + 3])
                     + Vec3d(q[i3 + 1], q[i3 + 2], q[i3 + 3]);
              }
              else if (have2)
                ug = 2.0 * um - Vec3d(q[i2 + 1], q[i2 + 2], q[i2 + 3]);
              break;
            case BoundaryType::Extrapolation:
            {
              Idx f0 = c;
              f0[d] = side == 0 ? 0 : n[d] - 1;
              const auto i0 = 4 * g(f0[0], f0[1], f0[2]);
              pg = q[i0];
              ug = Vec3d(q[i0 + 1], q[i0 + 2], q[i0 + 3]);
              break;
            }
            case BoundaryType::Symmetry:
            {
              const Vec3d s = v3(_grid->face(d, f[0], f[1], f[2])).normalized();
              ug = um - 2.0 * s.dot(um) * s;
              break;
            }
            case BoundaryType::Farfield:
            {
              // ghost = linear mirror of the characteristic face state
              const Vec3d sf = v3(_grid->face(d, f[0], f[1], f[2]));
              const State q1(pm, um[0], um[1], um[2]);
              const double kt = grid_flux(d, f[0], f[1], f[2]);
              const State qb
                  = farfield_state(b, q1, side == 0 ? Vec3d(-sf) : sf,
                                   side == 0 ? -kt : kt, nullptr);
              pg = 2.0 * qb[0] - pm;
              ug = 2.0 * qb.tail<3>() - um;
              break;
            }
            case BoundaryType::Periodic:
              break;
            }
            q[ig] = pg;
            for (int e = 0; e < 3; ++e)
              q[ig + 1 + e] = ug[e];
          }
    }
  }
  LCEFSI_PETSC_CHECK(VecRestoreArray(_q_local, &q));
}

ac::State FluidSolver::farfield_state(const BoundaryCondition& b,
                                      const State& q1, const Vec3d& s_out,
                                      double kt_out, Block* p_out) const
{
  // Q_b = Q_ref + P_out (Q_1 - Q_ref) with P_out the projectors of the
  // waves leaving the domain through the face (eigenvalues > 0 along the
  // outward normal), evaluated at the interior state (docs/theory.md
  // Eq. F24)
  const State qref(b.pressure / _p.density, b.velocity[0], b.velocity[1],
                   b.velocity[2]);
  // The tangent waves (vorticity) leave where the normal velocity U^ > 0
  // and enter where it is < 0. Switched at U^ = 0, a face whose normal
  // velocity passes through zero with a tangential velocity flips between
  // the two states, and the pseudo-iteration locks into a cycle (5
  // iterations long on the heaving plate, where the far field's normal
  // velocity changes sign every half period); blended linearly over
  // |U^| < 1 % of the pseudo-sound speed sqrt(beta), the state is
  // continuous and the switch outside the band as before.
  const ac::Spectrum sp = ac::spectrum(q1, s_out, kt_out, _p.beta);
  const double band = 1e-2 * std::sqrt(_p.beta);
  const double out = std::clamp(0.5 + 0.5 * sp.u_hat / band, 0.0, 1.0);
  Block p = sp.p_plus() + out * sp.p_tangent();
  if (p_out)
    *p_out = p;
  return qref + p * (q1 - qref);
}

Eigen::Matrix3d FluidSolver::face_spacing(int d, const Idx3& cn) const
{
  const Grid& gr = *_grid;
  return face_differences(
      d, cn, _bodies, {false, false, false},
      [&](const Idx& c) { return v3(gr.centre(c[0], c[1], c[2])); },
      [&](const Idx& c, int l, int dir)
      { return neighbour_centre(c, l, dir); });
}

void FluidSolver::update_face_spacing()
{
  _face_revision = _grid->revision();
  const Box& o = _grid->owned();
  for (int d = 0; d < 3; ++d)
  {
    if (_skip[d])
    {
      _face_inverse[d].clear();
      continue;
    }
    Box& fb = _face_box[d];
    fb = o;
    fb.n[d] += 1;
    _face_inverse[d].resize(static_cast<std::size_t>(fb.size()));
    for (std::int32_t k = fb.lo[2]; k < fb.lo[2] + fb.n[2]; ++k)
      for (std::int32_t j = fb.lo[1]; j < fb.lo[1] + fb.n[1]; ++j)
        for (std::int32_t i = fb.lo[0]; i < fb.lo[0] + fb.n[0]; ++i)
          // closed-form 3 x 3 inverse: X is a well-conditioned cell-spacing
          // matrix
          _face_inverse[d][fb(i, j, k)] = face_spacing(d, {i, j, k}).inverse();
  }
}

Eigen::Matrix3d FluidSolver::face_gradient(int d, std::int32_t i,
                                           std::int32_t j, std::int32_t k) const
{
  // Face (i-1/2) of direction d between P = c - e_d and N = c: grad u from
  // the same differences of centres and velocities (docs/theory.md Eq. F12),
  // exact for linear fields on any grid; flux nu S . grad u on the momentum
  // rows. The centres' part X^-1 is cached (update_face_spacing).
  const Idx cn = {i, j, k};
  const Eigen::Matrix3d du = face_differences(
      d, cn, _bodies, _skip,
      [&](const Idx& c)
      { return Vec3d(local_state(c[0], c[1], c[2]).tail<3>()); },
      [&](const Idx& c, int l, int dir)
      { return neighbour_velocity(c, l, dir); });
  // grad u (rows x_m, columns components) = X^-1 dU
  const Box& fb = _face_box[d];
  if (_face_revision == _grid->revision() && !_face_inverse[d].empty()
      && fb.contains(i, j, k))
    return _face_inverse[d][fb(i, j, k)] * du;
  return face_spacing(d, cn).inverse() * du;
}

ac::State FluidSolver::face_viscous_flux(int d, std::int32_t i, std::int32_t j,
                                         std::int32_t k) const
{
  const Eigen::Matrix3d grad = face_gradient(d, i, j, k);
  const Vec3d s = v3(_grid->face(d, i, j, k));
  State f;
  f[0] = 0.0;
  f.tail<3>() = _nu * (grad.transpose() * s);
  return f;
}

const BoundaryCondition& FluidSolver::bc(int d, int side, const Idx3& c) const
{
  const int face = 2 * d + side;
  for (auto it = _p.patches.rbegin(); it != _p.patches.rend(); ++it)
  {
    if (it->face != face)
      continue;
    // ghosts beyond the face's edges belong to the nearest column
    bool in = true;
    for (int t = 0; t < 2; ++t)
    {
      const int e = (d + 1 + t) % 3;
      const std::int32_t ce = std::clamp(c[e], 0, _grid->n_cells()[e] - 1);
      in &= ce >= it->range[t][0] && ce < it->range[t][1];
    }
    if (in)
      return it->condition;
  }
  return _p.boundary[face];
}

ac::State FluidSolver::boundary_state(int d, int side, const Idx3& ci,
                                      const Idx3& ci2, const Idx3& cf) const
{
  // The state on a boundary face (docs/theory.md, "Boundary faces"): what
  // the condition gives, the rest from the interior (linear extrapolation in
  // index space where a second cell exists).
  const BoundaryCondition& b = bc(d, side, ci);
  const State q1 = local_state(ci[0], ci[1], ci[2]);
  const bool have2 = _grid->n_cells()[d] >= 2;
  const State q2 = have2 ? local_state(ci2[0], ci2[1], ci2[2]) : q1;
  State qb = q1;
  switch (b.type)
  {
  case BoundaryType::Wall:
  {
    Idx c2;
    const bool wall2 = second_cell(d, cf, ci, c2);
    qb[0] = wall_pressure(d, cf, ci, q1[0], q2[0], wall2, b.moving);
    qb.tail<3>() = boundary_velocity(b, d, cf);
    break;
  }
  case BoundaryType::Inflow:
    qb[0] = 1.5 * q1[0] - 0.5 * q2[0];
    qb.tail<3>() = boundary_velocity(b, d, cf);
    break;
  case BoundaryType::Outflow:
    qb[0]
        = (b.pressure_profile
               ? b.pressure_profile(_grid->face_centre(d, cf[0], cf[1], cf[2]))
               : b.pressure)
          / _p.density;
    // velocity extrapolated linearly: a consistent outflow for any smooth
    // flow (zero gradient would impose du/dn = 0)
    qb.tail<3>() = 1.5 * q1.tail<3>() - 0.5 * q2.tail<3>();
    break;
  case BoundaryType::Symmetry:
  {
    const Vec3d n = v3(_grid->face(d, cf[0], cf[1], cf[2])).normalized();
    qb.tail<3>() = q1.tail<3>() - n.dot(q1.tail<3>()) * n;
    break;
  }
  case BoundaryType::Farfield:
  {
    const Vec3d sf = v3(_grid->face(d, cf[0], cf[1], cf[2]));
    const double kt = grid_flux(d, cf[0], cf[1], cf[2]);
    qb = farfield_state(b, q1, side == 0 ? Vec3d(-sf) : sf,
                        side == 0 ? -kt : kt, nullptr);
    break;
  }
  case BoundaryType::Extrapolation:
  case BoundaryType::Periodic:
    break;
  }
  return qb;
}

ac::Block FluidSolver::boundary_state_derivative(int d, int side,
                                                 const Idx3& cf) const
{
  // B = d Q_b / d Q_1 of boundary_state (the second cell lagged)
  const BoundaryCondition& b = bc(d, side, cf);
  Block m = Block::Identity();
  switch (b.type)
  {
  case BoundaryType::Farfield:
  {
    Idx ci = cf;
    if (side == 1)
      ci[d] -= 1;
    const Vec3d sf = v3(_grid->face(d, cf[0], cf[1], cf[2]));
    const double kt = grid_flux(d, cf[0], cf[1], cf[2]);
    farfield_state(b, local_state(ci[0], ci[1], ci[2]),
                   side == 0 ? Vec3d(-sf) : sf, side == 0 ? -kt : kt, &m);
    break;
  }
  case BoundaryType::Wall:
  case BoundaryType::Inflow:
  {
    m.bottomRightCorner<3, 3>().setZero();
    Idx ci = cf, c2;
    if (side == 1)
      ci[d] -= 1;
    m(0, 0) = b.type == BoundaryType::Inflow
                  ? 1.5
                  : wall_pressure_weight(second_cell(d, cf, ci, c2));
    break;
  }
  case BoundaryType::Outflow:
    m(0, 0) = 0.0;
    m.bottomRightCorner<3, 3>() *= 1.5;
    break;
  case BoundaryType::Symmetry:
  {
    const Vec3d n = v3(_grid->face(d, cf[0], cf[1], cf[2])).normalized();
    m.bottomRightCorner<3, 3>()
        = Eigen::Matrix3d::Identity() - n * n.transpose();
    break;
  }
  default:
    break;
  }
  return m;
}

ac::Vec3d FluidSolver::face_velocity(int d, const Idx3& f) const
{
  return _uf[d].empty() ? Vec3d::Zero()
                        : _uf[d][_grid->ghosted()(f[0], f[1], f[2])];
}

ac::Vec3d FluidSolver::boundary_velocity(const BoundaryCondition& b, int d,
                                         const Idx3& f) const
{
  if (b.moving)
    return face_velocity(d, f);
  if (b.profile)
    return v3(b.profile(_grid->face_centre(d, f[0], f[1], f[2])));
  return v3(b.velocity);
}

double FluidSolver::wall_pressure(int d, const Idx3& f, const Idx3& c,
                                  double p_c, double p_2, bool have2,
                                  bool moving) const
{
  if (have2)
    return 1.5 * p_c - 0.5 * p_2;
  if (!moving || _af[d].empty())
    return p_c;
  // p_w = p_c + (x_f - x_c) . grad p with grad p . n = -a . n
  const Vec3d n = v3(_grid->face(d, f[0], f[1], f[2])).normalized();
  const double dn = (v3(_grid->face_centre(d, f[0], f[1], f[2]))
                     - v3(_grid->centre(c[0], c[1], c[2])))
                        .dot(n);
  return p_c - dn * face_acceleration(d, f).dot(n);
}

bool FluidSolver::second_cell(int d, const Idx3& f, const Idx3& c,
                              Idx3& c2) const
{
  const int away = c[d] == f[d] ? 1 : -1; // f is c's lower or upper face
  c2 = shifted(c, d, away);
  return c2[d] >= 0 && c2[d] < _grid->n_cells()[d]
         && wall_at(d, away > 0 ? c2 : c) < 0;
}

FluidSolver::WallFlux FluidSolver::wall_flux(int d, const Idx3& f,
                                             const Idx3& c, int body) const
{
  const Vec3d s = v3(_grid->face(d, f[0], f[1], f[2]));
  const double kt = grid_flux(d, f[0], f[1], f[2]);
  WallFlux w;
  if (body < 0)
  {
    // a domain wall: the face state of boundary_state, the viscous flux from
    // the ghost cells (quadratic through the wall velocity, docs/theory.md)
    const int side = c[d] == f[d] ? 0 : 1;
    const Idx c2 = shifted(c, d, side == 0 ? 1 : -1);
    w.inviscid = ac::flux(boundary_state(d, side, c, c2, f), s, kt, _p.beta);
    w.viscous = face_viscous_flux(d, f[0], f[1], f[2]).tail<3>();
    return w;
  }
  // a wall inside the grid: this side's own face state and quadratic ghost
  const Vec3d uw = body_velocity(body, d, f);
  State qb = local_state(c[0], c[1], c[2]);
  Idx c2;
  const bool have2 = second_cell(d, f, c, c2);
  qb[0] = wall_pressure(d, f, c, qb[0],
                        have2 ? local_state(c2[0], c2[1], c2[2])[0] : qb[0],
                        have2, _wall_info[body].moving);
  qb.tail<3>() = uw;
  w.inviscid = ac::flux(qb, s, kt, _p.beta);
  w.viscous = _nu * (wall_gradient(d, f, c, uw).transpose() * s);
  return w;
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
  _grid->move(next,
              fmt::format(" at time step {} (t = {:.6g} s)", _step + 1, _time));
  // the coarse levels' nodes are a subset of the fine ones
  NodeFunction f = next;
  for (int l = 1; l < levels(); ++l)
  {
    f = Grid::coarse_nodes(f, level(l - 1)._grid->n_cells());
    level(l)._grid->move(f, fmt::format(" (multigrid level {}) at time step "
                                        "{} (t = {:.6g} s)",
                                        l, _step + 1, _time));
  }
}

void FluidSolver::compute_residual()
{
  if (_face_revision != _grid->revision())
    update_face_spacing();
  if (_source.empty())
    std::fill(_r.begin(), _r.end(), 0.0);
  else
    for (std::size_t m = 0; m < _r.size(); ++m)
      _r[m] = -_source[m];
  const Grid& gr = *_grid;
  const Box& o = gr.owned();
  const auto& n = gr.n_cells();
  const double beta = _p.beta;
  const double eps_u = std::pow(1e-3 * _p.velocity_scale, 2);
  const double eps_p
      = std::pow(1e-3 * _p.velocity_scale * _p.velocity_scale, 2);
  for (int d = 0; d < 3; ++d)
  {
    if (_skip[d])
      continue;
    const bool per = gr.periodic()[d];
    std::array<std::int32_t, 3> hi
        = {o.lo[0] + o.n[0], o.lo[1] + o.n[1], o.lo[2] + o.n[2]};
    hi[d] += 1; // faces: one more than cells along d
    for (std::int32_t k = o.lo[2]; k < hi[2]; ++k)
      for (std::int32_t j = o.lo[1]; j < hi[1]; ++j)
        for (std::int32_t i = o.lo[0]; i < hi[0]; ++i)
        {
          const Idx cn = {i, j, k};
          const Idx cp = shifted(cn, d, -1);
          const int f = cn[d];
          const Vec3d s = v3(gr.face(d, i, j, k));
          const bool lower = !per && f == 0, upper = !per && f == n[d];
          State flux;
          if (lower || upper)
          {
            const Idx ci = lower ? cn : cp; // interior cell
            if (bc(d, lower ? 0 : 1, ci).type == BoundaryType::Wall)
              flux = wall_flux(d, cn, ci, -1).total();
            else
            {
              const Idx ci2 = shifted(ci, d, lower ? 1 : -1);
              const State qb = boundary_state(d, lower ? 0 : 1, ci, ci2, cn);
              flux = ac::flux(qb, s, grid_flux(d, i, j, k), beta)
                     - face_viscous_flux(d, i, j, k);
            }
          }
          else
          {
            const int w = wall_at(d, cn);
            if (w >= 0 || blanked(cn) || blanked(cp))
            {
              // a wall inside the grid: each fluid side sees its own wall
              // face, with its own pressure and viscous stress
              if (w < 0)
                continue; // both cells blanked
              for (int side = 0; side < 2; ++side)
              {
                const Idx c = side == 0 ? cp : cn;
                if (blanked(c) || !o.contains(c[0], c[1], c[2]))
                  continue;
                const State fw = wall_flux(d, cn, c, w).total();
                const auto id = 4 * o(c[0], c[1], c[2]);
                for (int q = 0; q < 4; ++q)
                  _r[id + q] += side == 0 ? fw[q] : -fw[q];
              }
              continue;
            }
            // MUSCL states either side of the face (mirrored across a wall
            // behind either cell: the wall velocity's mirror, and the
            // linear mirror of wall_pressure through the cell and the one
            // across this face, as at a domain wall)
            const State qp = local_state(cp[0], cp[1], cp[2]);
            const State qn = local_state(cn[0], cn[1], cn[2]);
            auto behind
                = [&](const Idx& c, int dir, const State& qc, const State& qo)
            {
              const Idx nb = shifted(c, d, dir);
              const Idx wf = dir > 0 ? nb : c;
              const int wb = wall_at(d, wf);
              if (wb < 0)
                return local_state(nb[0], nb[1], nb[2]);
              State m;
              m[0] = 2.0
                         * wall_pressure(d, wf, c, qc[0], qo[0], true,
                                         _wall_info[wb].moving)
                     - qc[0];
              m.tail<3>() = 2.0 * body_velocity(wb, d, wf) - qc.tail<3>();
              return m;
            };
            const State qpp
                = _bodies ? behind(cp, -1, qp, qn)
                          : local_state(cp[0] - (d == 0), cp[1] - (d == 1),
                                        cp[2] - (d == 2));
            const State qnn
                = _bodies ? behind(cn, 1, qn, qp)
                          : local_state(cn[0] + (d == 0), cn[1] + (d == 1),
                                        cn[2] + (d == 2));
            State ql = qp, qr = qn;
            for (int c = 0; c < 4; ++c)
            {
              const double eps = c == 0 ? eps_p : eps_u;
              ql[c] += ac::increment(_p.reconstruction, qp[c] - qpp[c],
                                     qn[c] - qp[c], _p.kappa, eps);
              qr[c] -= ac::increment(_p.reconstruction, qnn[c] - qn[c],
                                     qn[c] - qp[c], _p.kappa, eps);
            }
            flux = ac::roe_flux(ql, qr, s, grid_flux(d, i, j, k), beta)
                   - face_viscous_flux(d, i, j, k);
          }
          if (o.contains(cp[0], cp[1], cp[2]))
          {
            const auto id = 4 * o(cp[0], cp[1], cp[2]);
            for (int c = 0; c < 4; ++c)
              _r[id + c] += flux[c];
          }
          if (o.contains(cn[0], cn[1], cn[2]))
          {
            const auto id = 4 * o(cn[0], cn[1], cn[2]);
            for (int c = 0; c < 4; ++c)
              _r[id + c] -= flux[c];
          }
        }
  }
  // a coarse level's FAS forcing (zero in blanked cells)
  if (!_forcing.empty())
    for (std::size_t m = 0; m < _r.size(); ++m)
      _r[m] += _forcing[m];
  // blanked cells are not solved
  if (_bodies)
    for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
      for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
        for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
          if (blanked({i, j, k}))
            for (int c = 0; c < 4; ++c)
              _r[4 * o(i, j, k) + c] = 0.0;
  // physical-time term on the momentum rows (docs/theory.md Eq. F22):
  // a0 V^(n+1) Q + a1 V^n Q^n + a2 V^(n-1) Q^(n-1), the weights already
  // divided by dt
  if (_bdf[0] != 0.0)
  {
    for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
      for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
        for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
        {
          const auto id = 4 * o(i, j, k);
          const auto ig = 4 * gr.ghosted()(i, j, k);
          const double v = gr.volume(i, j, k);
          for (int c = 1; c < 4; ++c)
            _r[id + c] += v * _bdf[0] * _ql[ig + c] + _bdf[1] * _qn[id + c]
                          + _bdf[2] * _qnm1[id + c];
        }
  }
}

void FluidSolver::compute_pseudo_time_steps()
{
  // dtau = CFL V / sum_k [ |S^k| (|mh| + ch) + 2 nu |S^k|^2 / V ]
  // (docs/theory.md Eq. F18)
  const Grid& gr = *_grid;
  const Box& o = gr.owned();
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
      {
        const double v = gr.volume(i, j, k);
        const State q = local_state(i, j, k);
        double sum = 0.0;
        for (int d = 0; d < 3; ++d)
        {
          if (_skip[d])
            continue;
          const Idx c = {i, j, k};
          const Idx up = shifted(c, d, 1);
          const Vec3d s = 0.5
                          * (v3(gr.face(d, i, j, k))
                             + v3(gr.face(d, up[0], up[1], up[2])));
          const double area = s.norm();
          // m = U - kt/2 = theta + kt/2 (docs/theory.md Eq. F3)
          const double kt
              = 0.25
                * (grid_flux(d, i, j, k) + grid_flux(d, up[0], up[1], up[2]));
          const double mh = (s.dot(q.tail<3>()) + kt) / area;
          const double ch = std::sqrt(mh * mh + _p.beta);
          sum += area * (std::abs(mh) + ch) + 2.0 * _nu * area * area / v;
        }
        _dtau[o(i, j, k)] = _p.cfl * v / sum;
      }
}

void FluidSolver::sweep(int d, const std::vector<double>& rhs,
                        std::vector<double>& x)
{
  // (D + L_d) x = rhs along every d-line of owned cells (docs/theory.md
  // Eqs. F19-F20).
  const Grid& gr = *_grid;
  const Box& o = gr.owned();
  const auto& n = gr.n_cells();
  const bool per = gr.periodic()[d];
  const int len = o.n[d];
  std::vector<Block> a(len), b(len), c(len);
  std::vector<State> r(len);
  std::vector<FaceBlocks> fb(len + 1);
  const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
  for (std::int32_t t2 = o.lo[e2]; t2 < o.lo[e2] + o.n[e2]; ++t2)
    for (std::int32_t t1 = o.lo[e1]; t1 < o.lo[e1] + o.n[e1]; ++t1)
    {
      auto cell = [&](std::int32_t s)
      {
        Idx c;
        c[d] = s;
        c[e1] = t1;
        c[e2] = t2;
        return c;
      };
      // face blocks, faces lo .. lo + len
      for (int f = 0; f <= len; ++f)
      {
        const Idx cn = cell(o.lo[d] + f), cp = cell(o.lo[d] + f - 1);
        const Vec3d s = v3(gr.face(d, cn[0], cn[1], cn[2]));
        const State qm = 0.5
                         * (local_state(cp[0], cp[1], cp[2])
                            + local_state(cn[0], cn[1], cn[2]));
        fb[f].kt = grid_flux(d, cn[0], cn[1], cn[2]);
        ac::split_jacobians(ac::spectrum(qm, s, fb[f].kt, _p.beta), fb[f].ap,
                            fb[f].am);
        const double vf = 0.5
                          * (gr.volume(cp[0], cp[1], cp[2])
                             + gr.volume(cn[0], cn[1], cn[2]));
        fb[f].nv = _nu * s.squaredNorm() / vf;
      }
      Block ip = Block::Identity();
      ip(0, 0) = 0.0;
      for (int t = 0; t < len; ++t)
      {
        const Idx ci = cell(o.lo[d] + t);
        const auto id = o(ci[0], ci[1], ci[2]);
        const FaceBlocks& lo = fb[t];
        const FaceBlocks& up = fb[t + 1];
        a[t] = -lo.ap - lo.nv * ip;
        b[t] = up.ap - lo.am + (up.nv + lo.nv) * ip;
        c[t] = up.am - up.nv * ip;
        const double vol = gr.volume(ci[0], ci[1], ci[2]);
        for (int q = 0; q < 4; ++q)
          b[t](q, q) += diagonal(id, vol, q);
        r[t] = State(rhs[4 * id], rhs[4 * id + 1], rhs[4 * id + 2],
                     rhs[4 * id + 3]);
      }
      // Walls inside the grid cut the line: both sides get the wall's
      // implicit closure (as at a physical wall); blanked cells are rows
      // of the identity with no correction.
      if (_bodies)
      {
        for (int t = 0; t < len; ++t)
        {
          const Idx ci = cell(o.lo[d] + t);
          if (blanked(ci))
          {
            a[t].setZero();
            c[t].setZero();
            b[t].setIdentity();
            r[t].setZero();
          }
        }
        for (int t = 1; t < len; ++t)
        {
          const Idx cn = cell(o.lo[d] + t), cp = cell(o.lo[d] + t - 1);
          const int w = wall_at(d, cn);
          if (w < 0)
            continue;
          const FaceBlocks& f = fb[t];
          const Vec3d s = v3(gr.face(d, cn[0], cn[1], cn[2]));
          // the wall state takes p from its cell (dp_w / dp_c, the second
          // cell lagged) and u from the wall
          Block bw = Block::Zero();
          const Block vis = 2.0 * f.nv * ip;
          Idx c2;
          if (!blanked(cp))
          {
            State qb = local_state(cp[0], cp[1], cp[2]);
            qb.tail<3>() = body_velocity(w, d, cn);
            bw(0, 0) = wall_pressure_weight(second_cell(d, cn, cp, c2));
            b[t - 1] += -f.ap + ac::jacobian(qb, s, f.kt, _p.beta) * bw + vis
                        - f.nv * ip;
          }
          if (!blanked(cn))
          {
            State qb = local_state(cn[0], cn[1], cn[2]);
            qb.tail<3>() = body_velocity(w, d, cn);
            bw(0, 0) = wall_pressure_weight(second_cell(d, cn, cn, c2));
            b[t] += f.am - ac::jacobian(qb, s, f.kt, _p.beta) * bw + vis
                    - f.nv * ip;
          }
          c[t - 1].setZero();
          a[t].setZero();
        }
      }
      // A periodic line held whole by this rank is cyclic (docs/theory.md
      // Eq. F21).
      if (per && len == n[d])
      {
        impl::cyclic_block_thomas(a, b, c, r);
        for (int t = 0; t < len; ++t)
        {
          const Idx ci = cell(o.lo[d] + t);
          const auto id = 4 * o(ci[0], ci[1], ci[2]);
          for (int q = 0; q < 4; ++q)
            x[id + q] = r[t][q];
        }
        continue;
      }
      // Line ends: physical boundaries get their implicit closure; subdomain
      // ends drop the coupling (neighbour correction lagged to zero).
      for (int side = 0; side < 2; ++side)
      {
        const int t = side == 0 ? 0 : len - 1;
        const std::int32_t face_index = side == 0 ? o.lo[d] : o.lo[d] + len;
        const bool physical = !per && face_index == (side == 0 ? 0 : n[d]);
        Block& off = side == 0 ? a[t] : c[t];
        if (physical)
        {
          // The face flux is E(Q_b): replace its upwind linearisation by
          // A(Q_b) dQ_b/dQ_1, and close the viscous ghost: u_g = M_u u_1.
          const BoundaryCondition& bcnd = bc(d, side, cell(face_index));
          const FaceBlocks& fbb = side == 0 ? fb[0] : fb[len];
          const Idx ci = cell(side == 0 ? o.lo[d] : o.lo[d] + len - 1);
          const Idx cf = cell(face_index);
          const Idx ci2 = shifted(ci, d, side == 0 ? 1 : -1);
          const Vec3d s = v3(gr.face(d, cf[0], cf[1], cf[2]));
          const State qb = boundary_state(d, side, ci, ci2, cf);
          const Block jb = ac::jacobian(qb, s, fbb.kt, _p.beta)
                           * boundary_state_derivative(d, side, cf);
          Block mu = Block::Identity();
          if (bcnd.type == BoundaryType::Wall
              || bcnd.type == BoundaryType::Inflow)
            mu = -Block::Identity();
          else if (bcnd.type == BoundaryType::Symmetry)
          {
            const Vec3d nn = s.normalized();
            mu.bottomRightCorner<3, 3>()
                = Eigen::Matrix3d::Identity() - 2.0 * nn * nn.transpose();
          }
          const Block vis = fbb.nv * ip * (Block::Identity() - mu);
          if (side == 0)
            b[t] += fbb.am - jb + vis - fbb.nv * ip;
          else
            b[t] += -fbb.ap + jb + vis - fbb.nv * ip;
        }
        off.setZero();
      }
      impl::block_thomas(a, b, c, r, static_cast<std::size_t>(len));
      for (int t = 0; t < len; ++t)
      {
        const Idx ci = cell(o.lo[d] + t);
        const auto id = 4 * o(ci[0], ci[1], ci[2]);
        for (int q = 0; q < 4; ++q)
          x[id + q] = r[t][q];
      }
    }
}

std::array<double, 4>
FluidSolver::residual_norms(const std::vector<double>& r) const
{
  std::array<double, 4> s{0, 0, 0, 0};
  const Box& o = _grid->owned();
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
      {
        const auto id = o(i, j, k);
        const double v = _grid->volume(i, j, k);
        for (int c = 0; c < 4; ++c)
          s[c] += std::pow(r[4 * id + c] / v, 2);
      }
  std::array<double, 4> g;
  MPI_Allreduce(s.data(), g.data(), 4, MPI_DOUBLE, MPI_SUM, _grid->comm());
  for (auto& x : g)
    x = std::sqrt(x / static_cast<double>(_grid->size()));
  return g;
}

std::vector<std::array<double, 4>>
FluidSolver::sample(const std::vector<Vec3>& points)
{
  update_ghosts();
  LCEFSI_PETSC_CHECK(VecGetArrayRead(_q_local, &_ql));
  const Grid& gr = *_grid;
  const Box& o = gr.owned();
  const auto& n = gr.n_cells();
  std::vector<std::array<double, 4>> out(points.size(), {0, 0, 0, 0});
  int rank = 0;
  MPI_Comm_rank(gr.comm(), &rank);
  // value of a cell of the 2x2x2 stencil: outside the domain, the linear
  // mirror of the boundary-face state, so the boundary value is exact
  auto interior_or_boundary = [&](const Idx& c) -> State
  {
    for (int d = 0; d < 3; ++d)
    {
      if (gr.periodic()[d] || (c[d] >= 0 && c[d] < n[d]))
        continue;
      const int side = c[d] < 0 ? 0 : 1;
      Idx ci = c, cf = c;
      ci[d] = side == 0 ? 0 : n[d] - 1;
      cf[d] = side == 0 ? 0 : n[d];
      for (int e = 0; e < 3; ++e)
        if (e != d)
          cf[e] = std::clamp(cf[e], o.lo[e], o.lo[e] + o.n[e] - 1);
      const Idx ci2 = shifted(ci, d, side == 0 ? 1 : -1);
      const State qb = boundary_state(d, side, ci, ci2, cf);
      return 2.0 * qb - local_state(ci[0], ci[1], ci[2]);
    }
    return local_state(c[0], c[1], c[2]);
  };
  // across a skipped direction's symmetry plane (which has no ghosts): the
  // cell's own value with the velocity reflected
  auto value = [&](Idx c) -> State
  {
    std::array<int, 3> reflect{-1, -1, -1};
    for (int d = 0; d < 3; ++d)
      if (_skip[d] && (c[d] < 0 || c[d] >= n[d]))
      {
        reflect[d] = c[d] < 0 ? 0 : 1;
        c[d] = 0;
      }
    State q = interior_or_boundary(c);
    for (int d = 0; d < 3; ++d)
      if (reflect[d] >= 0)
      {
        Idx f = c;
        for (int e = 0; e < 3; ++e)
          f[e] = std::clamp(f[e], o.lo[e], o.lo[e] + o.n[e] - 1);
        f[d] = reflect[d];
        const Vec3d nrm = v3(gr.face(d, f[0], f[1], f[2])).normalized();
        const Vec3d u = q.tail<3>();
        q.tail<3>() = u - 2.0 * nrm.dot(u) * nrm;
      }
    return q;
  };
  for (std::size_t pi = 0; pi < points.size(); ++pi)
  {
    const Vec3d x = v3(points[pi]);
    // nearest owned cell centre, then the owning rank interpolates
    struct
    {
      double d;
      int rank;
    } mine{std::numeric_limits<double>::max(), rank}, best{};
    Idx near{0, 0, 0};
    for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
      for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
        for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
        {
          const double dd = (v3(gr.centre(i, j, k)) - x).squaredNorm();
          if (dd < mine.d)
          {
            mine.d = dd;
            near = {i, j, k};
          }
        }
    MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MINLOC, gr.comm());
    std::array<double, 4> v{0, 0, 0, 0};
    int inside = 1;
    std::string locate_failure;
    if (rank == best.rank)
    {
      // lower corner of the stencil along each direction
      Idx lo = near;
      for (int d = 0; d < 3; ++d)
      {
        const Vec3d a = v3(gr.centre(near[0] + (d == 0), near[1] + (d == 1),
                                     near[2] + (d == 2)))
                        - v3(gr.centre(near[0] - (d == 0), near[1] - (d == 1),
                                       near[2] - (d == 2)));
        if ((x - v3(gr.centre(near[0], near[1], near[2]))).dot(a) < 0.0)
          lo[d] -= 1;
      }
      auto corner = [&](int a, int b, int c) {
        return Idx{lo[0] + a, lo[1] + b, lo[2] + c};
      };
      // Newton for the local coordinates t of the trilinear map of the
      // stencil's eight cell centres; false if it does not converge
      Vec3d t(0.5, 0.5, 0.5);
      double f_norm = 0.0;
      auto locate = [&]()
      {
        t = Vec3d(0.5, 0.5, 0.5);
        for (int it = 0; it < 30; ++it)
        {
          Vec3d f = -x;
          Eigen::Matrix3d jac = Eigen::Matrix3d::Zero();
          for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b)
              for (int c = 0; c < 2; ++c)
              {
                const Idx q = corner(a, b, c);
                const Vec3d xc = v3(gr.centre(q[0], q[1], q[2]));
                const double wa = a ? t[0] : 1 - t[0], wb = b ? t[1] : 1 - t[1],
                             wc = c ? t[2] : 1 - t[2];
                f += wa * wb * wc * xc;
                jac.col(0) += (a ? 1.0 : -1.0) * wb * wc * xc;
                jac.col(1) += (b ? 1.0 : -1.0) * wa * wc * xc;
                jac.col(2) += (c ? 1.0 : -1.0) * wa * wb * xc;
              }
          f_norm = f.norm();
          if (f_norm < 1e-13 * (1.0 + x.norm()))
            return true;
          t -= jac.partialPivLu().solve(f);
          if (!t.allFinite())
            return false;
        }
        return false;
      };
      // The stencil around the nearest centre need not hold the point on a
      // distorted grid: walk it one cell towards t until 0 <= t <= 1, within
      // the ghost layers and, along a non-periodic direction, the boundary's
      // mirror cells (lo from -1 to n - 1)
      const Box& gb = gr.ghosted();
      const double slack = 1e-9;
      bool converged = false;
      for (int walk = 0; walk < 8; ++walk)
      {
        converged = locate();
        bool moved = false;
        for (int d = 0; d < 3; ++d)
        {
          const std::int32_t lo_min
              = gr.periodic()[d] ? gb.lo[d] : std::max(gb.lo[d], -1);
          const std::int32_t lo_max
              = gr.periodic()[d] ? gb.lo[d] + gb.n[d] - 2
                                 : std::min(gb.lo[d] + gb.n[d] - 2, n[d] - 1);
          if (!converged || !(t[d] >= -slack && t[d] <= 1 + slack))
          {
            const int step = converged ? (t[d] < 0.0 ? -1 : 1) : 0;
            if (step != 0 && lo[d] + step >= lo_min && lo[d] + step <= lo_max)
            {
              lo[d] += step;
              moved = true;
            }
          }
        }
        if (!moved)
          break;
      }
      if (!converged)
        locate_failure
            = fmt::format("probe point ({}, {}, {}) m could not be located "
                          "near cell ({}, {}, {}): the Newton iteration on "
                          "the cell-centre map stopped at |x(t) - x| = {:.3e} "
                          "m",
                          points[pi][0], points[pi][1], points[pi][2], near[0],
                          near[1], near[2], f_norm);
      for (int d = 0; d < 3; ++d)
        if (t[d] < -slack || t[d] > 1 + slack)
          inside = 0;
      State q = State::Zero();
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
          for (int c = 0; c < 2; ++c)
          {
            const double wa = a ? t[0] : 1 - t[0], wb = b ? t[1] : 1 - t[1],
                         wc = c ? t[2] : 1 - t[2];
            q += wa * wb * wc * value(corner(a, b, c));
          }
      v = {q[0] * _p.density, q[1], q[2], q[3]};
    }
    int located = locate_failure.empty() ? 1 : 0;
    MPI_Bcast(&located, 1, MPI_INT, best.rank, gr.comm());
    MPI_Bcast(&inside, 1, MPI_INT, best.rank, gr.comm());
    MPI_Bcast(v.data(), 4, MPI_DOUBLE, best.rank, gr.comm());
    if (!located)
    {
      LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
      _ql = nullptr;
      throw Error(locate_failure.empty() ? fmt::format(
                      "probe point ({}, {}, {}) m could not be "
                      "located (on rank {})",
                      points[pi][0], points[pi][1], points[pi][2], best.rank)
                                         : locate_failure);
    }
    if (!inside)
    {
      LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
      _ql = nullptr;
      throw Error(fmt::format("probe point ({}, {}, {}) m lies outside the "
                              "fluid grid",
                              points[pi][0], points[pi][1], points[pi][2]));
    }
    out[pi] = v;
  }
  LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
  _ql = nullptr;
  return out;
}

void FluidSolver::for_each_wall_face(const std::string& name,
                                     const WallFaceVisitor& visit)
{
  update_ghosts();
  LCEFSI_PETSC_CHECK(VecGetArrayRead(_q_local, &_ql));
  const Grid& gr = *_grid;
  const Box& o = gr.owned();
  const auto& n = gr.n_cells();
  for (int d = 0; d < 3; ++d)
  {
    if (gr.periodic()[d] || _skip[d])
      continue;
    for (int side = 0; side < 2; ++side)
    {
      const std::int32_t cd = side == 0 ? 0 : n[d] - 1;
      if (cd < o.lo[d] || cd >= o.lo[d] + o.n[d])
        continue;
      const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
      for (std::int32_t t2 = o.lo[e2]; t2 < o.lo[e2] + o.n[e2]; ++t2)
        for (std::int32_t t1 = o.lo[e1]; t1 < o.lo[e1] + o.n[e1]; ++t1)
        {
          Idx ci;
          ci[d] = cd;
          ci[e1] = t1;
          ci[e2] = t2;
          const BoundaryCondition& b = bc(d, side, ci);
          if (b.type != BoundaryType::Wall || b.name != name || blanked(ci))
            continue;
          Idx cf = ci;
          cf[d] = side == 0 ? 0 : n[d];
          visit(d, cf, wall_flux(d, cf, ci, -1), side == 0 ? -1.0 : 1.0);
        }
    }
  }
  // walls inside the grid: every fluid side of a named wall face
  if (_bodies)
    for (int d = 0; d < 3; ++d)
    {
      if (_skip[d])
        continue;
      for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2] + (d == 2); ++k)
        for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1] + (d == 1); ++j)
          for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0] + (d == 0); ++i)
          {
            const Idx cn = {i, j, k};
            const int w = wall_at(d, cn);
            if (w < 0 || _wall_info[w].name != name)
              continue;
            const Idx cp = shifted(cn, d, -1);
            for (int side = 0; side < 2; ++side)
            {
              const Idx c = side == 0 ? cp : cn;
              if (blanked(c) || !o.contains(c[0], c[1], c[2]))
                continue;
              visit(d, cn, wall_flux(d, cn, c, w), side == 0 ? 1.0 : -1.0);
            }
          }
    }
  LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
  _ql = nullptr;
}

WallForce FluidSolver::wall_force(const std::string& name)
{
  const Grid& gr = *_grid;
  double sum[7] = {0, 0, 0, 0, 0, 0, 0};
  // the flux of wall face f out of a fluid cell, sign +1 if the cell lies
  // below the face (S points out of the fluid), -1 above it
  for_each_wall_face(name,
                     [&](int d, const Idx3& f, const WallFlux& w, double sign)
                     {
                       for (int q = 0; q < 3; ++q)
                       {
                         sum[q] += sign * _p.density * w.inviscid[1 + q];
                         sum[3 + q] -= sign * _p.density * w.viscous[q];
                       }
                       sum[6] += v3(gr.face(d, f[0], f[1], f[2])).norm();
                     });
  double all[7];
  MPI_Allreduce(sum, all, 7, MPI_DOUBLE, MPI_SUM, gr.comm());
  WallForce f;
  for (int c = 0; c < 3; ++c)
  {
    f.pressure[c] = all[c];
    f.viscous[c] = all[3 + c];
  }
  f.area = all[6];
  return f;
}

std::vector<FaceForce> FluidSolver::wall_face_forces(const std::string& name)
{
  std::vector<FaceForce> out;
  for_each_wall_face(
      name,
      [&](int d, const Idx3& f, const WallFlux& w, double sign)
      {
        if (out.empty() || out.back().direction != d || out.back().face != f)
          out.push_back({d, f, {0.0, 0.0, 0.0}});
        for (int q = 0; q < 3; ++q)
          out.back().force[q]
              += sign * _p.density * (w.inviscid[1 + q] - w.viscous[q]);
      });
  return out;
}

std::vector<double> FluidSolver::gather() const
{
  DM dm = _grid->cell_dm();
  Vec natural, zero;
  VecScatter scatter;
  LCEFSI_PETSC_CHECK(DMDACreateNaturalVector(dm, &natural));
  LCEFSI_PETSC_CHECK(DMDAGlobalToNaturalBegin(dm, _q, INSERT_VALUES, natural));
  LCEFSI_PETSC_CHECK(DMDAGlobalToNaturalEnd(dm, _q, INSERT_VALUES, natural));
  LCEFSI_PETSC_CHECK(VecScatterCreateToZero(natural, &scatter, &zero));
  LCEFSI_PETSC_CHECK(
      VecScatterBegin(scatter, natural, zero, INSERT_VALUES, SCATTER_FORWARD));
  LCEFSI_PETSC_CHECK(
      VecScatterEnd(scatter, natural, zero, INSERT_VALUES, SCATTER_FORWARD));
  std::vector<double> out;
  PetscInt n;
  LCEFSI_PETSC_CHECK(VecGetLocalSize(zero, &n));
  if (n > 0)
  {
    const PetscScalar* a;
    LCEFSI_PETSC_CHECK(VecGetArrayRead(zero, &a));
    out.assign(a, a + n);
    LCEFSI_PETSC_CHECK(VecRestoreArrayRead(zero, &a));
    for (std::size_t c = 0; c < out.size(); c += 4)
      out[c] *= _p.density;
  }
  VecScatterDestroy(&scatter);
  VecDestroy(&zero);
  VecDestroy(&natural);
  return out;
}

const std::vector<double>& FluidSolver::residual()
{
  update_ghosts();
  LCEFSI_PETSC_CHECK(VecGetArrayRead(_q_local, &_ql));
  compute_residual();
  LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
  _ql = nullptr;
  return _r;
}

std::pair<Idx3, double> FluidSolver::worst_cell() const
{
  const Box& o = _grid->owned();
  struct
  {
    double v;
    int rank;
  } mine{-1.0, 0}, all{};
  MPI_Comm_rank(_grid->comm(), &mine.rank);
  Idx where{o.lo[0], o.lo[1], o.lo[2]};
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
        for (int c = 0; c < 4; ++c)
        {
          const double v = _r[4 * o(i, j, k) + c] / _grid->volume(i, j, k);
          const double m = std::isfinite(v)
                               ? std::abs(v)
                               : std::numeric_limits<double>::max();
          if (m > mine.v)
          {
            mine.v = m;
            where = {i, j, k};
          }
        }
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE_INT, MPI_MAXLOC, _grid->comm());
  MPI_Bcast(where.data(), 3, MPI_INT32_T, all.rank, _grid->comm());
  return {where, all.v};
}

FluidSolver::PseudoRun
FluidSolver::pseudo_iterate(double rtol, double atol, int max_iterations,
                            std::vector<std::pair<int, double>>* history,
                            bool progress, const std::string& where,
                            double reference)
{
  PseudoRun res;
  std::array<double, 4> r0{};
  const Box& o = _grid->owned();
  auto last_report = std::chrono::steady_clock::now();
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
      break;
    }
    if (it >= max_iterations)
    {
      LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
      _ql = nullptr;
      break;
    }
    if (_coarse.empty())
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
  return res;
}

void FluidSolver::af_adi_update()
{
  const Box& o = _grid->owned();
  compute_pseudo_time_steps();
  // (D + L_xi) X1 = -R, (D + L_eta) X2 = D X1, (D + L_zeta) dQ = D X2
  for (std::size_t m = 0; m < _r.size(); ++m)
    _x2[m] = -_r[m];
  int last = -1;
  for (int d = 0; d < 3; ++d)
  {
    if (_skip[d])
      continue;
    if (last >= 0)
      for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
        for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
          for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
          {
            const auto id = o(i, j, k);
            const double v = _grid->volume(i, j, k);
            for (int c = 0; c < 4; ++c)
              _x2[4 * id + c] = diagonal(id, v, c) * _x1[4 * id + c];
          }
    sweep(d, _x2, _x1);
    last = d;
  }
  LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
  _ql = nullptr;
  PetscScalar* q;
  LCEFSI_PETSC_CHECK(VecGetArray(_q, &q));
  for (std::size_t m = 0; m < _x1.size(); ++m)
    q[m] += _x1[m];
  LCEFSI_PETSC_CHECK(VecRestoreArray(_q, &q));
}

void FluidSolver::smooth(int n)
{
  for (int it = 0; it < n; ++it)
  {
    update_ghosts();
    LCEFSI_PETSC_CHECK(VecGetArrayRead(_q_local, &_ql));
    compute_residual();
    af_adi_update();
  }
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
  if ((warm && reference <= 0.0) || extrapolate)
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

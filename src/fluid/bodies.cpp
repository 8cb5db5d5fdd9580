// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// Bodies inside the grid: blanked blocks and zero-thickness walls, their
// mirrored neighbours, wall gradients and fluxes, and the forces and
// tractions on named walls.
#include "common/error.h"
#include "common/log.h"
#include "common/petsc.h"
#include "fluid/FluidSolver.h"
#include "fluid/detail.h"

#include <petscdmda.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lcefsi::fluid
{
using namespace detail;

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
  // the faces no wall or blanked cell comes near: compute_residual's
  // stencil of face (cn - 1/2) of direction d (P = cn - e_d, N, PP, NN
  // along d, and P, N +- e_l for the viscous differences) as on a grid
  // without bodies
  for (int d = 0; d < 3; ++d)
  {
    _plain_face[d].assign(g.size(), 0);
    for (std::int32_t k = g.lo[2]; k < g.lo[2] + g.n[2]; ++k)
      for (std::int32_t j = g.lo[1]; j < g.lo[1] + g.n[1]; ++j)
        for (std::int32_t i = g.lo[0]; i < g.lo[0] + g.n[0]; ++i)
        {
          const Idx cn = {i, j, k};
          const Idx cp = shifted(cn, d, -1);
          bool plain = wall_at(d, cn) < 0 && wall_at(d, cp) < 0
                       && wall_at(d, shifted(cn, d, 1)) < 0 && !blanked(cn)
                       && !blanked(cp);
          for (int l = 0; l < 3 && plain; ++l)
            if (l != d && !_skip[l])
              for (const Idx& c : {cp, cn})
                plain &= wall_at(l, c) < 0 && wall_at(l, shifted(c, l, 1)) < 0;
          _plain_face[d][g(i, j, k)] = plain;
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
    const State qf = boundary_state(d, side, c, c2, f);
    w.inviscid = ac::flux(qf, s, kt, _p.beta);
    w.velocity = qf.tail<3>();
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
  w.velocity = uw;
  w.viscous = _nu * (wall_gradient(d, f, c, uw).transpose() * s);
  return w;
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
          out.push_back({d,
                         f,
                         {0.0, 0.0, 0.0},
                         {w.velocity[0], w.velocity[1], w.velocity[2]}});
        for (int q = 0; q < 3; ++q)
          out.back().force[q]
              += sign * _p.density * (w.inviscid[1 + q] - w.viscous[q]);
      });
  return out;
}

} // namespace lcefsi::fluid

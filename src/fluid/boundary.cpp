// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// Boundary conditions (docs/theory.md, "Boundary faces"): the ghost
// layers, the face states and their derivatives, the far field (F24), the
// wall pressure.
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

} // namespace lcefsi::fluid

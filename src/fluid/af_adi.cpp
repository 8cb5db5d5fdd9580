// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// The Beam-Warming AF-ADI iteration (docs/theory.md Eqs. F18-F21): local
// pseudo-time steps and the block-tridiagonal line sweeps.
#include "common/error.h"
#include "common/log.h"
#include "common/petsc.h"
#include "fluid/FluidSolver.h"
#include "fluid/detail.h"
#include "fluid/impl/block_tridiagonal.h"

#include <petscdmda.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lcefsi::fluid
{
using namespace detail;
namespace
{
/// Line-solve block data of one face.
struct FaceBlocks
{
  Block ap, am; ///< split Jacobians
  double nv;    ///< viscous diagonal nu |S|^2 / V_f
  double kt;    ///< grid term of the face [m^3/s]
};
} // namespace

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
  // strides along d of the ghosted and of the owned cells
  const Box& gb = gr.ghosted();
  const std::int64_t sg = gb.stride(d), so = o.stride(d);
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
      // face blocks, faces lo .. lo + len; the line's cells by their
      // strides from its first (ghosted g0, owned o0)
      const Idx first = cell(o.lo[d]);
      const std::int64_t g0 = gb(first[0], first[1], first[2]);
      const std::int64_t o0 = o(first[0], first[1], first[2]);
      for (int f = 0; f <= len; ++f)
      {
        const std::int64_t gn = g0 + f * sg, gp = gn - sg;
        const Vec3d s = v3(gr.face_at(d, gn));
        const State qm = 0.5
                         * (Eigen::Map<const State>(_ql + 4 * gp)
                            + Eigen::Map<const State>(_ql + 4 * gn));
        fb[f].kt = _kt[d].empty() ? 0.0 : _kt[d][gn];
        ac::split_jacobians(ac::spectrum(qm, s, fb[f].kt, _p.beta), fb[f].ap,
                            fb[f].am);
        const double vf = 0.5 * (gr.volume_at(gp) + gr.volume_at(gn));
        fb[f].nv = _nu * s.squaredNorm() / vf;
      }
      Block ip = Block::Identity();
      ip(0, 0) = 0.0;
      for (int t = 0; t < len; ++t)
      {
        const std::int64_t id = o0 + t * so;
        const FaceBlocks& lo = fb[t];
        const FaceBlocks& up = fb[t + 1];
        a[t] = -lo.ap - lo.nv * ip;
        b[t] = up.ap - lo.am + (up.nv + lo.nv) * ip;
        c[t] = up.am - up.nv * ip;
        const double vol = gr.volume_at(g0 + t * sg);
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
          const std::int64_t id = 4 * (o0 + t * so);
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
          if (bcnd.type == BoundaryType::Symmetry)
          {
            // the face's flux is the interior one with the ghost Q_g = M
            // Q_1 (compute_residual): its upwind linearisation A+ Q_g +
            // A- Q_1 (lower) or A+ Q_1 + A- Q_g (upper) with M the mirror
            // (pressure kept, velocity reflected)
            if (side == 0)
              b[t] += -fbb.ap * mu + vis - fbb.nv * ip;
            else
              b[t] += fbb.am * mu + vis - fbb.nv * ip;
          }
          else if (side == 0)
            b[t] += fbb.am - jb + vis - fbb.nv * ip;
          else
            b[t] += -fbb.ap + jb + vis - fbb.nv * ip;
        }
        off.setZero();
      }
      impl::block_thomas(a, b, c, r, static_cast<std::size_t>(len));
      for (int t = 0; t < len; ++t)
      {
        const std::int64_t id = 4 * (o0 + t * so);
        for (int q = 0; q < 4; ++q)
          x[id + q] = r[t][q];
      }
    }
}

void FluidSolver::factored_solve()
{
  // (D + L_xi) X1 = rhs, (D + L_eta) X2 = D X1, (D + L_zeta) x = D X2
  const Box& o = _grid->owned();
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
}

void FluidSolver::af_adi_update()
{
  compute_pseudo_time_steps();
  for (std::size_t m = 0; m < _r.size(); ++m)
    _x2[m] = -_r[m];
  factored_solve();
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

} // namespace lcefsi::fluid

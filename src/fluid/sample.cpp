// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// Point samples of the flow: trilinear interpolation between cell
// centres, the boundary values exact (line probes and probes).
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

} // namespace lcefsi::fluid

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// The residual R(Q) of the finite-volume discretisation (docs/theory.md
// Eqs. F7-F13, F22): upwind MUSCL fluxes, central viscous fluxes, the
// physical-time terms; its norms and worst cell.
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
namespace
{
/// The rows of the face gradient's difference matrices for face (cn - 1/2) of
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
} // namespace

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
      _face_weight[d].clear();
      continue;
    }
    Box& fb = _face_box[d];
    fb = o;
    fb.n[d] += 1;
    _face_weight[d].resize(static_cast<std::size_t>(fb.size()));
    for (std::int32_t k = fb.lo[2]; k < fb.lo[2] + fb.n[2]; ++k)
      for (std::int32_t j = fb.lo[1]; j < fb.lo[1] + fb.n[1]; ++j)
        for (std::int32_t i = fb.lo[0]; i < fb.lo[0] + fb.n[0]; ++i)
          // closed-form 3 x 3 inverse: X is a well-conditioned cell-spacing
          // matrix
          _face_weight[d][fb(i, j, k)]
              = face_spacing(d, {i, j, k}).inverse().transpose()
                * v3(_grid->face(d, i, j, k));
  }
}

Eigen::Matrix3d FluidSolver::face_velocity_differences(int d, std::int32_t i,
                                                       std::int32_t j,
                                                       std::int32_t k) const
{
  return face_differences(
      d, {i, j, k}, _bodies, _skip,
      [&](const Idx& c)
      { return Vec3d(local_state(c[0], c[1], c[2]).tail<3>()); },
      [&](const Idx& c, int l, int dir)
      { return neighbour_velocity(c, l, dir); });
}

ac::State FluidSolver::face_viscous_flux(int d, std::int32_t i, std::int32_t j,
                                         std::int32_t k) const
{
  // Face (i-1/2) of direction d between P = c - e_d and N = c: grad u =
  // X^-1 dU from the same differences of centres and velocities
  // (docs/theory.md Eq. F12), exact for linear fields on any grid; the flux
  // nu S . grad u on the momentum rows, = nu dU^T (X^-T S) with the weights
  // X^-T S cached until the grid moves (update_face_spacing)
  const Box& fb = _face_box[d];
  const Vec3d g = _face_revision == _grid->revision()
                          && !_face_weight[d].empty() && fb.contains(i, j, k)
                      ? _face_weight[d][fb(i, j, k)]
                      : Vec3d(face_spacing(d, {i, j, k}).inverse().transpose()
                              * v3(_grid->face(d, i, j, k)));
  State f;
  f[0] = 0.0;
  if (_bodies)
  {
    const Eigen::Matrix3d du = face_velocity_differences(d, i, j, k);
    f.tail<3>() = _nu * (du.transpose() * g);
    return f;
  }
  f.tail<3>() = viscous_momentum_flux(d, _grid->ghosted()(i, j, k), g);
  return f;
}

Vec3d FluidSolver::viscous_momentum_flux(int d, std::int64_t g,
                                         const Vec3d& w) const
{
  // no bodies: the differences of face_differences straight from the
  // ghosted state, the same terms (a tenth of a residual's work went to
  // building dU through its general path); g is the ghosted index of N
  const Box& gb = _grid->ghosted();
  const std::array<std::int64_t, 3> stride
      = {4 * gb.stride(0), 4 * gb.stride(1), 4 * gb.stride(2)};
  const double* qn = _ql + 4 * g + 1;
  const double* qp = qn - stride[d];
  Vec3d v = Vec3d::Zero();
  for (int l = 0; l < 3; ++l)
  {
    if (_skip[l])
      continue;
    Vec3d r;
    if (l == d)
      r = Vec3d(qn[0] - qp[0], qn[1] - qp[1], qn[2] - qp[2]);
    else
    {
      const std::int64_t sl = stride[l];
      for (int c = 0; c < 3; ++c)
        r[c] = 0.25 * (qp[sl + c] + qn[sl + c] - qp[-sl + c] - qn[-sl + c]);
    }
    v += w[l] * r;
  }
  return _nu * v;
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
  // the MUSCL states either side of a face from P, N and the cells beyond
  // them (PP, NN)
  auto reconstruct = [&](const State& qpp, const State& qp, const State& qn,
                         const State& qnn, State& ql, State& qr)
  {
    ql = qp;
    qr = qn;
    for (int c = 0; c < 4; ++c)
    {
      const double eps = c == 0 ? eps_p : eps_u;
      ql[c] += ac::increment(_p.reconstruction, qp[c] - qpp[c], qn[c] - qp[c],
                             _p.kappa, eps);
      qr[c] -= ac::increment(_p.reconstruction, qnn[c] - qn[c], qn[c] - qp[c],
                             _p.kappa, eps);
    }
  };
  for (int d = 0; d < 3; ++d)
  {
    if (_skip[d])
      continue;
    const bool per = gr.periodic()[d];
    std::array<std::int32_t, 3> hi
        = {o.lo[0] + o.n[0], o.lo[1] + o.n[1], o.lo[2] + o.n[2]};
    hi[d] += 1; // faces: one more than cells along d
    // the faces of direction d in the order of _face_box[d] (fi), the
    // strides of N's neighbours in the ghosted state (sd) and of P in the
    // owned cells (so)
    std::int64_t fi = -1;
    const Box& gb = gr.ghosted();
    const std::int64_t sd = 4 * gb.stride(d), so = 4 * o.stride(d);
    const std::vector<Vec3d>& weights = _face_weight[d];
    for (std::int32_t k = o.lo[2]; k < hi[2]; ++k)
      for (std::int32_t j = o.lo[1]; j < hi[1]; ++j)
        for (std::int32_t i = o.lo[0]; i < hi[0]; ++i)
        {
          ++fi;
          const Idx cn = {i, j, k};
          const int f = cn[d];
          const bool lower = !per && f == 0, upper = !per && f == n[d];
          if (!lower && !upper && (!_bodies || _plain_face[d][gb(i, j, k)]))
          {
            // an interior face no body comes near: P, N, PP and NN
            // by their strides, the face's data by its indices (the
            // general path below, without its lookups: a tenth of the
            // residual was index arithmetic)
            const std::int64_t g = gb(i, j, k);
            const double* qnp = _ql + 4 * g;
            const State qpp = Eigen::Map<const State>(qnp - 2 * sd);
            const State qp = Eigen::Map<const State>(qnp - sd);
            const State qn = Eigen::Map<const State>(qnp);
            const State qnn = Eigen::Map<const State>(qnp + sd);
            State ql, qr;
            reconstruct(qpp, qp, qn, qnn, ql, qr);
            const Vec3d s = v3(gr.face_at(d, g));
            const double kt = _kt[d].empty() ? 0.0 : _kt[d][g];
            State flux = ac::roe_flux(ql, qr, s, kt, beta);
            flux.tail<3>() -= viscous_momentum_flux(d, g, weights[fi]);
            const std::int64_t id = 4 * o(i, j, k);
            if (f > o.lo[d])
              for (int c = 0; c < 4; ++c)
                _r[id - so + c] += flux[c];
            if (f < o.lo[d] + o.n[d])
              for (int c = 0; c < 4; ++c)
                _r[id + c] -= flux[c];
            continue;
          }
          const Idx cp = shifted(cn, d, -1);
          const Vec3d s = v3(gr.face(d, i, j, k));
          State flux;
          // the upwind flux of the MUSCL states either side of the face,
          // from P, N and the cells beyond them (PP, NN)
          auto muscl_flux = [&](const State& qpp, const State& qp,
                                const State& qn, const State& qnn)
          {
            State ql, qr;
            reconstruct(qpp, qp, qn, qnn, ql, qr);
            return State(ac::roe_flux(ql, qr, s, grid_flux(d, i, j, k), beta)
                         - face_viscous_flux(d, i, j, k));
          };
          if (lower || upper)
          {
            const Idx ci = lower ? cn : cp; // interior cell
            const BoundaryType type = bc(d, lower ? 0 : 1, ci).type;
            if (type == BoundaryType::Wall)
              flux = wall_flux(d, cn, ci, -1).total();
            else if (type == BoundaryType::Symmetry)
            {
              // the face as inside the mirrored flow: its two ghost layers
              // are the first two cells reflected, so that half a
              // symmetric flow has the whole one's fluxes (a symmetry
              // plane through a film, coupling.symmetry_plane)
              const Idx pp = shifted(cp, d, -1), nn = shifted(cn, d, 1);
              flux = muscl_flux(local_state(pp[0], pp[1], pp[2]),
                                local_state(cp[0], cp[1], cp[2]),
                                local_state(cn[0], cn[1], cn[2]),
                                local_state(nn[0], nn[1], nn[2]));
            }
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
            flux = muscl_flux(qpp, qp, qn, qnn);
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
  if (_keep_spatial)
    _r_spatial.assign(_r.begin(), _r.end());
  // physical-time term on the momentum rows (docs/theory.md Eq. F22):
  // a0 V^(n+1) Q + a1 V^n Q^n + a2 V^(n-1) Q^(n-1), the weights already
  // divided by dt (added as well by reference_from_last_step)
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

} // namespace lcefsi::fluid

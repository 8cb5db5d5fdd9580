// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "fluid/Grid.h"
#include "common/archive.h"
#include "common/error.h"
#include "common/petsc.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <petscdmda.h>

namespace lcefsi::fluid
{
namespace
{
Vec3 sub(const Vec3& a, const Vec3& b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
          a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 half_cross(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1)
{
  const Vec3 c = cross(sub(a1, a0), sub(b1, b0));
  return {0.5 * c[0], 0.5 * c[1], 0.5 * c[2]};
}
/// Volume of the trilinear hexahedron with nodes x[a + 2 b + 4 c] at the
/// corner offsets (a, b, c) along (xi, eta, zeta): docs/theory.md
/// Eqs. F14-F15, the same face vectors as the grid's cells, origin at the
/// first node.
double hex_volume(const std::array<Vec3, 8>& x)
{
  auto X = [&](int a, int b, int c) { return sub(x[a + 2 * b + 4 * c], x[0]); };
  double v = 0.0;
  for (int e = 0; e < 2; ++e)
  {
    const double sign = e == 1 ? 1.0 : -1.0;
    // xi face at a = e
    {
      const Vec3 c00 = X(e, 0, 0), c11 = X(e, 1, 1), c01 = X(e, 0, 1),
                 c10 = X(e, 1, 0);
      const Vec3 s = half_cross(c00, c11, c10, c01);
      Vec3 m;
      for (int q = 0; q < 3; ++q)
        m[q] = 0.25 * (c00[q] + c11[q] + c01[q] + c10[q]);
      v += sign * dot(s, m);
    }
    // eta face at b = e
    {
      const Vec3 c00 = X(0, e, 0), c11 = X(1, e, 1), c01 = X(0, e, 1),
                 c10 = X(1, e, 0);
      const Vec3 s = half_cross(c00, c11, c01, c10);
      Vec3 m;
      for (int q = 0; q < 3; ++q)
        m[q] = 0.25 * (c00[q] + c11[q] + c01[q] + c10[q]);
      v += sign * dot(s, m);
    }
    // zeta face at c = e
    {
      const Vec3 c00 = X(0, 0, e), c11 = X(1, 1, e), c01 = X(0, 1, e),
                 c10 = X(1, 0, e);
      const Vec3 s = half_cross(c00, c11, c10, c01);
      Vec3 m;
      for (int q = 0; q < 3; ++q)
        m[q] = 0.25 * (c00[q] + c11[q] + c01[q] + c10[q]);
      v += sign * dot(s, m);
    }
  }
  return v / 3.0;
}
} // namespace

Grid::Grid(MPI_Comm comm, std::array<std::int32_t, 3> n_cells,
           std::array<bool, 3> periodic, const NodeFunction& node)
    : Grid(comm, n_cells, periodic, node, nullptr)
{
}

Grid::Grid(MPI_Comm comm, std::array<std::int32_t, 3> n_cells,
           std::array<bool, 3> periodic, const NodeFunction& node,
           const std::array<std::vector<PetscInt>, 3>* ownership)
    : _comm(comm), _node(node), _n(n_cells), _periodic(periodic)
{
  for (int d = 0; d < 3; ++d)
    LCEFSI_CHECK(n_cells[d] >= (periodic[d] ? 2 : 1),
                 "fluid grid: {} cells in direction {} (need >= {})",
                 n_cells[d], d, periodic[d] ? 2 : 1);
  auto bt = [&](int d)
  { return periodic[d] ? DM_BOUNDARY_PERIODIC : DM_BOUNDARY_GHOSTED; };
  // Two ghost layers: MUSCL reaches two cells on each side of a face.
  constexpr PetscInt stencil_width = 2;
  // Process grid: the least interface area such that every rank holds at
  // least stencil_width cells in each split direction (PETSc's own choice
  // may leave a rank thinner than the stencil and then fail on that rank
  // alone). The decision is the same on every rank.
  int size = 1;
  MPI_Comm_size(comm, &size);
  std::array<int, 3> procs = {0, 0, 0};
  double best = std::numeric_limits<double>::infinity();
  for (int a = 1; a <= size; ++a)
    for (int b = 1; a * b <= size; ++b)
    {
      if (size % (a * b) != 0)
        continue;
      const std::array<int, 3> p = {a, b, size / (a * b)};
      bool ok = true;
      double area = 0.0;
      for (int d = 0; d < 3; ++d)
      {
        ok &= p[d] == 1 || n_cells[d] >= stencil_width * p[d];
        area += (p[d] - 1.0) * n_cells[(d + 1) % 3] * n_cells[(d + 2) % 3];
      }
      if (ok && area < best)
      {
        best = area;
        procs = p;
      }
    }
  if (ownership)
    for (int d = 0; d < 3; ++d)
      procs[d] = static_cast<int>((*ownership)[d].size());
  if (procs[0] == 0)
    throw Error(fmt::format(
        "fluid grid: {} x {} x {} cells cannot be split over {} MPI ranks "
        "with at least {} cells per rank in every split direction; use "
        "fewer ranks or more cells",
        n_cells[0], n_cells[1], n_cells[2], size, stencil_width));
  // Cells per rank: balanced, with every rank's first cell a multiple of
  // the largest power of two a <= n / (8 p) (within a / 2 of the balanced
  // split, so at most 1/8 from balance), so that the multigrid's coarse
  // levels, which halve the index ranges, keep each coarse cell's fine
  // cells on one rank.
  std::array<std::vector<PetscInt>, 3> own;
  if (ownership)
    own = *ownership;
  else
    for (int d = 0; d < 3; ++d)
    {
      std::int64_t align = 1;
      while (2 * align * 8 * procs[d] <= n_cells[d])
        align *= 2;
      std::vector<std::int64_t> start(procs[d] + 1, n_cells[d]);
      for (int r = 0; r < procs[d]; ++r)
      {
        const double ideal = static_cast<double>(r) * n_cells[d] / procs[d];
        start[r] = r == 0 ? 0
                          : static_cast<std::int64_t>(
                              std::llround(ideal / align) * align);
      }
      for (int r = 0; r < procs[d]; ++r)
        own[d].push_back(static_cast<PetscInt>(start[r + 1] - start[r]));
    }
  for (int d = 0; d < 3; ++d)
  {
    LCEFSI_CHECK(static_cast<int>(own[d].size()) == procs[d],
                 "fluid grid: {} ownership ranges in direction {} for {} "
                 "ranks",
                 own[d].size(), d, procs[d]);
    for (const PetscInt m : own[d])
      LCEFSI_CHECK(procs[d] == 1 || m >= stencil_width,
                   "fluid grid: a rank would hold {} cells in direction {}, "
                   "fewer than the stencil's {}",
                   m, d, stencil_width);
  }
  _own = own;
  LCEFSI_PETSC_CHECK(DMDACreate3d(
      comm, bt(0), bt(1), bt(2), DMDA_STENCIL_BOX, n_cells[0], n_cells[1],
      n_cells[2], procs[0], procs[1], procs[2], 4, stencil_width, own[0].data(),
      own[1].data(), own[2].data(), _cell_dm.out()));
  LCEFSI_PETSC_CHECK(DMSetUp(_cell_dm));
  PetscInt xs, ys, zs, xm, ym, zm, gxs, gys, gzs, gxm, gym, gzm;
  LCEFSI_PETSC_CHECK(DMDAGetCorners(_cell_dm, &xs, &ys, &zs, &xm, &ym, &zm));
  LCEFSI_PETSC_CHECK(
      DMDAGetGhostCorners(_cell_dm, &gxs, &gys, &gzs, &gxm, &gym, &gzm));
  _owned = {{static_cast<std::int32_t>(xs), static_cast<std::int32_t>(ys),
             static_cast<std::int32_t>(zs)},
            {static_cast<std::int32_t>(xm), static_cast<std::int32_t>(ym),
             static_cast<std::int32_t>(zm)}};
  _ghosted = {{static_cast<std::int32_t>(gxs), static_cast<std::int32_t>(gys),
               static_cast<std::int32_t>(gzs)},
              {static_cast<std::int32_t>(gxm), static_cast<std::int32_t>(gym),
               static_cast<std::int32_t>(gzm)}};
  load_nodes(node);
  compute_metrics();
  check_volumes("");
  _aspect0 = cell_aspect_ratios();
}

bool Grid::coarsenable() const
{
  for (int d = 0; d < 3; ++d)
  {
    if (_n[d] == 1)
      continue;
    // a periodic direction (an O-grid's circumference) keeps at least four
    // cells: two would be a degenerate ring
    if (_periodic[d] && (_n[d] % 2 != 0 || _n[d] < 8))
      return false;
    std::int64_t start = 0;
    for (const PetscInt m : _own[d])
    {
      // every rank's first cell even, and at least two coarse cells a rank
      if (start % 2 != 0 || (start + m + 1) / 2 - start / 2 < 2)
        return false;
      start += m;
    }
  }
  return true;
}

std::shared_ptr<Grid> Grid::coarsened() const
{
  LCEFSI_CHECK(coarsenable(),
               "fluid grid: {} x {} x {} cells cannot be coarsened on this "
               "decomposition",
               _n[0], _n[1], _n[2]);
  std::array<std::int32_t, 3> nc;
  std::array<std::vector<PetscInt>, 3> own;
  for (int d = 0; d < 3; ++d)
  {
    nc[d] = (_n[d] + 1) / 2;
    std::int64_t start = 0;
    for (const PetscInt m : _own[d])
    {
      own[d].push_back(static_cast<PetscInt>(
          _n[d] == 1 ? 1 : (start + m + 1) / 2 - start / 2));
      start += m;
    }
  }
  // coarse node I is fine node min(2 I, n): the coarse cell I is the fine
  // cells 2 I and 2 I + 1 (only 2 I at the end of an odd count)
  return std::make_shared<Grid>(_comm, nc, _periodic, coarse_nodes(_node, _n),
                                &own);
}

NodeFunction Grid::coarse_nodes(const NodeFunction& fine,
                                const std::array<std::int32_t, 3>& n)
{
  return [fine, n](std::int64_t i, std::int64_t j, std::int64_t k)
  {
    auto f = [](std::int64_t c, std::int32_t nd)
    { return nd == 1 ? c : std::min<std::int64_t>(2 * c, nd); };
    return fine(f(i, n[0]), f(j, n[1]), f(k, n[2]));
  };
}

Grid::~Grid() = default;

void Grid::load_nodes(const NodeFunction& node)
{
  // Node positions for every node of the ghosted cell box, evaluated
  // locally (no communication). In a periodic direction an index outside
  // [0, n] is the periodic image of node (i mod n) shifted by the period
  // node(n) - node(0) (zero for closed O-grids); in the other directions only
  // nodes inside [0, n] exist.
  const Box& gc = _ghosted;
  Box nodes_box = gc;
  for (int d = 0; d < 3; ++d)
  {
    nodes_box.n[d] += 1;
    if (!_periodic[d])
    {
      const std::int32_t lo = std::max(gc.lo[d], 0);
      const std::int32_t hi = std::min(gc.lo[d] + gc.n[d] + 1, _n[d] + 1);
      nodes_box.lo[d] = lo;
      nodes_box.n[d] = hi - lo;
    }
  }
  _nodes_box = nodes_box;
  std::vector<Vec3>& xn = _x;
  xn.assign(nodes_box.size(), Vec3{0, 0, 0});
  for (std::int32_t k = nodes_box.lo[2]; k < nodes_box.lo[2] + nodes_box.n[2];
       ++k)
    for (std::int32_t j = nodes_box.lo[1]; j < nodes_box.lo[1] + nodes_box.n[1];
         ++j)
      for (std::int32_t i = nodes_box.lo[0];
           i < nodes_box.lo[0] + nodes_box.n[0]; ++i)
      {
        std::array<std::int64_t, 3> c = {i, j, k}, w = c;
        std::array<std::int64_t, 3> wraps = {0, 0, 0};
        for (int d = 0; d < 3; ++d)
          if (_periodic[d])
          {
            wraps[d] = (c[d] >= 0 ? c[d] : c[d] - _n[d] + 1) / _n[d];
            w[d] = c[d] - wraps[d] * _n[d];
          }
        Vec3 x = node(w[0], w[1], w[2]);
        for (int d = 0; d < 3; ++d)
          if (wraps[d] != 0)
          {
            std::array<std::int64_t, 3> top = w, bot = w;
            top[d] = _n[d];
            bot[d] = 0;
            const Vec3 per = sub(node(top[0], top[1], top[2]),
                                 node(bot[0], bot[1], bot[2]));
            for (int q = 0; q < 3; ++q)
              x[q] += wraps[d] * per[q];
          }
        xn[nodes_box(i, j, k)] = x;
      }
}

void Grid::compute_metrics()
{
  ++_revision;
  const Box& nodes_box = _nodes_box;
  auto X = [&](std::int32_t i, std::int32_t j, std::int32_t k) -> Vec3
  { return _x[nodes_box(i, j, k)]; };
  auto have_nodes = [&](std::int32_t i, std::int32_t j, std::int32_t k,
                        std::array<int, 3> extent)
  {
    return nodes_box.contains(i, j, k)
           && nodes_box.contains(i + extent[0], j + extent[1], k + extent[2]);
  };

  const Box& gb = _ghosted;
  const auto ng = gb.size();
  for (int d = 0; d < 3; ++d)
  {
    _face[d].assign(ng, Vec3{0, 0, 0});
    _face_centre[d].assign(ng, Vec3{0, 0, 0});
  }
  _volume.assign(ng, 0.0);
  _centre.assign(ng, Vec3{0, 0, 0});
  std::vector<char> known(ng, 0);

  auto for_ghosted = [&](auto&& f)
  {
    for (std::int32_t k = gb.lo[2]; k < gb.lo[2] + gb.n[2]; ++k)
      for (std::int32_t j = gb.lo[1]; j < gb.lo[1] + gb.n[1]; ++j)
        for (std::int32_t i = gb.lo[0]; i < gb.lo[0] + gb.n[0]; ++i)
          f(i, j, k);
  };

  // 1. Faces (docs/theory.md Eq. F14) wherever their four nodes are local:
  //    every face of every in-domain cell of the ghosted box, and the upper
  //    boundary faces.
  for_ghosted(
      [&](std::int32_t i, std::int32_t j, std::int32_t k)
      {
        for (int d = 0; d < 3; ++d)
        {
          std::array<int, 3> ext = {1, 1, 1};
          ext[d] = 0;
          if (!have_nodes(i, j, k, ext))
            continue;
          Vec3 c00 = X(i, j, k), c11, c01, c10;
          Vec3 s;
          if (d == 0)
          {
            c11 = X(i, j + 1, k + 1), c01 = X(i, j, k + 1),
            c10 = X(i, j + 1, k);
            s = half_cross(c00, c11, c10, c01);
          }
          else if (d == 1)
          {
            c11 = X(i + 1, j, k + 1), c01 = X(i, j, k + 1),
            c10 = X(i + 1, j, k);
            s = half_cross(c00, c11, c01, c10);
          }
          else
          {
            c11 = X(i + 1, j + 1, k), c01 = X(i, j + 1, k),
            c10 = X(i + 1, j, k);
            s = half_cross(c00, c11, c10, c01);
          }
          const auto id = gb(i, j, k);
          _face[d][id] = s;
          for (int c = 0; c < 3; ++c)
            _face_centre[d][id][c] = 0.25 * (c00[c] + c01[c] + c10[c] + c11[c]);
        }
      });

  // 2. Volumes (docs/theory.md Eq. F15, origin at the cell's first node) and
  //    centres of the cells whose eight nodes are local.
  for_ghosted(
      [&](std::int32_t i, std::int32_t j, std::int32_t k)
      {
        if (!have_nodes(i, j, k, {1, 1, 1}))
          return;
        const Vec3 x0 = X(i, j, k);
        double v = 0.0;
        const std::array<std::int32_t, 3> c = {i, j, k};
        for (int d = 0; d < 3; ++d)
        {
          std::array<std::int32_t, 3> up = c;
          up[d] += 1;
          const auto iu = gb(up[0], up[1], up[2]);
          const auto il = gb(i, j, k);
          if (gb.contains(up[0], up[1], up[2]))
            v += dot(_face[d][iu], sub(_face_centre[d][iu], x0));
          else
          {
            // upper face beyond the ghosted box: compute it on the fly
            std::array<int, 3> ext = {1, 1, 1};
            ext[d] = 0;
            Vec3 a0 = X(up[0], up[1], up[2]), s, fc;
            Vec3 a11, a01, a10;
            if (d == 0)
            {
              a11 = X(up[0], j + 1, k + 1), a01 = X(up[0], j, k + 1),
              a10 = X(up[0], j + 1, k);
              s = half_cross(a0, a11, a10, a01);
            }
            else if (d == 1)
            {
              a11 = X(i + 1, up[1], k + 1), a01 = X(i, up[1], k + 1),
              a10 = X(i + 1, up[1], k);
              s = half_cross(a0, a11, a01, a10);
            }
            else
            {
              a11 = X(i + 1, j + 1, up[2]), a01 = X(i, j + 1, up[2]),
              a10 = X(i + 1, j, up[2]);
              s = half_cross(a0, a11, a10, a01);
            }
            for (int q = 0; q < 3; ++q)
              fc[q] = 0.25 * (a0[q] + a11[q] + a01[q] + a10[q]);
            v += dot(s, sub(fc, x0));
          }
          v -= dot(_face[d][il], sub(_face_centre[d][il], x0));
        }
        Vec3 ctr = {0, 0, 0};
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b)
            for (int e = 0; e < 2; ++e)
            {
              const Vec3 p = X(i + a, j + b, k + e);
              for (int q = 0; q < 3; ++q)
                ctr[q] += 0.125 * p[q];
            }
        const auto id = gb(i, j, k);
        _volume[id] = v / 3.0;
        _centre[id] = ctr;
        known[id] = 1;
      });

  // 4. Ghosts outside the domain: mirror images of the interior cells across
  //    the boundary face of their column (volume copied); ghosts outside in
  //    two or three directions by the parallelogram rule from their mirrors.
  for (int pass = 0; pass < 3; ++pass)
    for_ghosted(
        [&](std::int32_t i, std::int32_t j, std::int32_t k)
        {
          const auto id = gb(i, j, k);
          if (known[id])
            return;
          const std::array<std::int32_t, 3> c = {i, j, k};
          for (int d = 0; d < 3; ++d)
          {
            if (_periodic[d] || (c[d] >= 0 && c[d] < _n[d]))
              continue;
            std::array<std::int32_t, 3> m = c, f = c;
            m[d] = c[d] < 0 ? -1 - c[d] : 2 * _n[d] - 1 - c[d];
            f[d] = c[d] < 0 ? 0 : _n[d];
            if (!gb.contains(m[0], m[1], m[2]) || !known[gb(m[0], m[1], m[2])])
              continue;
            const auto im = gb(m[0], m[1], m[2]);
            if (gb.contains(f[0], f[1], f[2])
                && dot(_face[d][gb(f[0], f[1], f[2])],
                       _face[d][gb(f[0], f[1], f[2])])
                       > 0.0)
            {
              const Vec3& fc = _face_centre[d][gb(f[0], f[1], f[2])];
              for (int q = 0; q < 3; ++q)
                _centre[id][q] = 2.0 * fc[q] - _centre[im][q];
              _volume[id] = _volume[im];
              known[id] = 1;
              return;
            }
          }
          // parallelogram rule: x(c) = x(c - e_a) + x(c - e_b) - x(c - e_a -
          // e_b) towards the domain, for two outside directions a, b
          for (int a = 0; a < 3; ++a)
            for (int b = a + 1; b < 3; ++b)
            {
              auto inward = [&](std::array<std::int32_t, 3> p, int d)
              {
                p[d] += c[d] < 0 ? 1 : -1;
                return p;
              };
              const bool oa = !_periodic[a] && (c[a] < 0 || c[a] >= _n[a]);
              const bool ob = !_periodic[b] && (c[b] < 0 || c[b] >= _n[b]);
              if (!oa || !ob)
                continue;
              const auto pa = inward(c, a), pb = inward(c, b),
                         pab = inward(pa, b);
              if (!gb.contains(pa[0], pa[1], pa[2])
                  || !gb.contains(pb[0], pb[1], pb[2])
                  || !gb.contains(pab[0], pab[1], pab[2]))
                continue;
              const auto ia = gb(pa[0], pa[1], pa[2]),
                         ib = gb(pb[0], pb[1], pb[2]),
                         iab = gb(pab[0], pab[1], pab[2]);
              if (!known[ia] || !known[ib] || !known[iab])
                continue;
              for (int q = 0; q < 3; ++q)
                _centre[id][q]
                    = _centre[ia][q] + _centre[ib][q] - _centre[iab][q];
              _volume[id] = _volume[iab];
              known[id] = 1;
              return;
            }
        });
}

void Grid::check_volumes(const std::string& context) const
{
  // An inverted or degenerate cell is an error naming the cell
  // (collectively, so that every rank throws the same message).
  const Box& o = _owned;
  double vmin = std::numeric_limits<double>::infinity();
  std::array<std::int64_t, 3> worst = {0, 0, 0};
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
      {
        // a non-finite volume (nodes at nan or inf) counts as the worst
        const double v = std::isfinite(volume(i, j, k))
                             ? volume(i, j, k)
                             : -std::numeric_limits<double>::infinity();
        if (v < vmin)
        {
          vmin = v;
          worst = {i, j, k};
        }
      }
  struct
  {
    double v;
    int rank;
  } mine{vmin, 0}, all{};
  MPI_Comm_rank(_comm, &mine.rank);
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE_INT, MPI_MINLOC, _comm);
  std::array<std::int64_t, 3> where = worst;
  MPI_Bcast(where.data(), 3, MPI_INT64_T, all.rank, _comm);
  if (!(all.v > 0.0))
  {
    const std::string msg = fmt::format(
        "fluid grid{}: cell ({}, {}, {}) has volume {:.3e} m^3; every cell "
        "must have a positive volume (an inverted or degenerate grid)",
        context, where[0], where[1], where[2], all.v);
    // a grid the run moved there is a numerical failure (the run keeps its
    // histories); a grid built so is bad input
    if (_moving)
      throw Divergence(msg);
    throw Error(msg);
  }
}

double Grid::min_volume() const
{
  double v = std::numeric_limits<double>::infinity();
  const Box& o = _owned;
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
        v = std::min(v, volume(i, j, k));
  double g;
  MPI_Allreduce(&v, &g, 1, MPI_DOUBLE, MPI_MIN, _comm);
  return g;
}

} // namespace lcefsi::fluid

namespace lcefsi::fluid
{
void Grid::move(const NodeFunction& node, const std::string& context)
{
  if (!_moving)
  {
    // the grid as built is the committed level n (and n - 1)
    _x_n = _x;
    _fc_n = _face_centre;
    _fc_nm1 = _face_centre;
    for (int d = 0; d < 3; ++d)
      _sweep_prev[d].assign(_ghosted.size(), 0.0);
    _moving = true;
  }
  _node = node;
  load_nodes(node);
  compute_metrics();
  check_volumes(context);
  // Swept volume of every face from x^n to x^(n+1): the hexahedron spanned
  // by the face at both levels, time taking the place of the face's own
  // direction (positive when the face moves along +xi^d, i.e. along S).
  const Box& nb = _nodes_box;
  const Box& gb = _ghosted;
  for (int d = 0; d < 3; ++d)
  {
    _sweep[d].assign(gb.size(), 0.0);
    for (std::int32_t k = gb.lo[2]; k < gb.lo[2] + gb.n[2]; ++k)
      for (std::int32_t j = gb.lo[1]; j < gb.lo[1] + gb.n[1]; ++j)
        for (std::int32_t i = gb.lo[0]; i < gb.lo[0] + gb.n[0]; ++i)
        {
          std::array<std::int32_t, 3> ext = {1, 1, 1};
          ext[d] = 0;
          if (!nb.contains(i, j, k)
              || !nb.contains(i + ext[0], j + ext[1], k + ext[2]))
            continue;
          std::array<Vec3, 8> h;
          for (int c = 0; c < 2; ++c)
            for (int b = 0; b < 2; ++b)
              for (int a = 0; a < 2; ++a)
              {
                std::array<int, 3> off = {a, b, c};
                const int level = off[d];
                off[d] = 0;
                const auto id = nb(i + off[0], j + off[1], k + off[2]);
                h[a + 2 * b + 4 * c] = level == 0 ? _x_n[id] : _x[id];
              }
          _sweep[d][gb(i, j, k)] = hex_volume(h);
        }
  }
}

void Grid::commit()
{
  if (!_moving)
    return;
  _x_n = _x;
  _fc_nm1 = _fc_n;
  _fc_n = _face_centre;
  for (int d = 0; d < 3; ++d)
  {
    _sweep_prev[d] = _sweep[d];
    std::fill(_sweep[d].begin(), _sweep[d].end(), 0.0);
  }
}

void Grid::save(archive::Writer& w) const
{
  // the node function's positions: the grid's nodes for outputs and for
  // coarsened levels
  std::vector<Vec3> all;
  all.reserve(static_cast<std::size_t>(_n[0] + 1) * (_n[1] + 1) * (_n[2] + 1));
  for (std::int64_t k = 0; k <= _n[2]; ++k)
    for (std::int64_t j = 0; j <= _n[1]; ++j)
      for (std::int64_t i = 0; i <= _n[0]; ++i)
        all.push_back(_node(i, j, k));
  w(_n, _nodes_box.lo, _nodes_box.n, all, _x, _x_n, _moving, _sweep,
    _sweep_prev, _fc_n, _fc_nm1);
}

void Grid::load(archive::Reader& r)
{
  std::array<std::int32_t, 3> n{}, lo{}, nb{};
  r(n, lo, nb);
  LCEFSI_CHECK(n == _n && lo == _nodes_box.lo && nb == _nodes_box.n,
               "checkpoint {}: a grid of {} x {} x {} cells (nodes from ({}, "
               "{}, {})) where this run has {} x {} x {} (from ({}, {}, {}))",
               r.source(), n[0], n[1], n[2], lo[0], lo[1], lo[2], _n[0], _n[1],
               _n[2], _nodes_box.lo[0], _nodes_box.lo[1], _nodes_box.lo[2]);
  auto all = std::make_shared<std::vector<Vec3>>();
  r(*all, _x, _x_n, _moving, _sweep, _sweep_prev, _fc_n, _fc_nm1);
  _node = [all, n](std::int64_t i, std::int64_t j, std::int64_t k)
  {
    return (
        *all)[static_cast<std::size_t>((k * (n[1] + 1) + j) * (n[0] + 1) + i)];
  };
  compute_metrics();
}

std::vector<double> Grid::cell_aspect_ratios() const
{
  // longest over shortest distance between opposite face centres, over the
  // directions with more than one cell
  const Box& o = _owned;
  std::vector<double> a(o.size(), 1.0);
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
      {
        double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
        for (int d = 0; d < 3; ++d)
        {
          if (_n[d] == 1)
            continue;
          std::array<std::int32_t, 3> up = {i, j, k};
          up[d] += 1;
          const Vec3 e = sub(face_centre(d, up[0], up[1], up[2]),
                             face_centre(d, i, j, k));
          const double l = std::sqrt(dot(e, e));
          lo = std::min(lo, l);
          hi = std::max(hi, l);
        }
        if (hi > 0.0)
          a[o(i, j, k)] = hi / lo;
      }
  return a;
}

GridQuality Grid::quality() const
{
  const Box& o = _owned;
  GridQuality q;
  q.min_volume = std::numeric_limits<double>::infinity();
  const std::vector<double> aspect = cell_aspect_ratios();
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
      {
        q.min_volume = std::min(q.min_volume, volume(i, j, k));
        // skewness: largest |cos| between the cell's three face-centre
        // connectors (0 for an orthogonal cell, 1 for a collapsed one)
        std::array<Vec3, 3> e;
        for (int d = 0; d < 3; ++d)
        {
          std::array<std::int32_t, 3> up = {i, j, k};
          up[d] += 1;
          e[d] = sub(face_centre(d, up[0], up[1], up[2]),
                     face_centre(d, i, j, k));
        }
        for (int a = 0; a < 3; ++a)
          for (int b = a + 1; b < 3; ++b)
            q.max_skewness
                = std::max(q.max_skewness,
                           std::abs(dot(e[a], e[b]))
                               / std::sqrt(dot(e[a], e[a]) * dot(e[b], e[b])));
        const double r = aspect[o(i, j, k)] / _aspect0[o(i, j, k)];
        q.max_aspect_change
            = std::max(q.max_aspect_change, std::max(r, 1.0 / r));
      }
  double mine[3] = {q.min_volume, -q.max_skewness, -q.max_aspect_change};
  double all[3];
  MPI_Allreduce(mine, all, 3, MPI_DOUBLE, MPI_MIN, _comm);
  q.min_volume = all[0];
  q.max_skewness = -all[1];
  q.max_aspect_change = -all[2];
  return q;
}
} // namespace lcefsi::fluid

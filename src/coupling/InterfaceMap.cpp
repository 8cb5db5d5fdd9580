// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "coupling/InterfaceMap.h"
#include "common/error.h"
#include "common/petsc.h"
#include "plate/Plate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lcefsi::coupling
{
namespace
{
/// Gauss-Legendre points and weights on [0, 1] (weights sum to one), by
/// Newton's method on the Legendre polynomial P_n
std::vector<std::array<double, 2>> gauss_legendre(int n)
{
  std::vector<std::array<double, 2>> g;
  for (int i = 1; i <= n; ++i)
  {
    double x = std::cos(std::numbers::pi * (i - 0.25) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it)
    {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k)
      {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16)
        break;
    }
    g.push_back({0.5 * (1.0 - x), 1.0 / ((1.0 - x * x) * dp * dp)});
  }
  return g;
}

/// All entries of a distributed (or sequential) vector on every rank of its
/// communicator
Eigen::VectorXd gather_all(Vec v)
{
  MPI_Comm comm;
  LCEFSI_PETSC_CHECK(
      PetscObjectGetComm(reinterpret_cast<PetscObject>(v), &comm));
  PetscInt n_local, n;
  LCEFSI_PETSC_CHECK(VecGetLocalSize(v, &n_local));
  LCEFSI_PETSC_CHECK(VecGetSize(v, &n));
  int size;
  MPI_Comm_size(comm, &size);
  std::vector<int> counts(size), offsets(size, 0);
  const int mine = static_cast<int>(n_local);
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 1; r < size; ++r)
    offsets[r] = offsets[r - 1] + counts[r - 1];
  Eigen::VectorXd all(n);
  const std::vector<double> local = petsc::local_values(v);
  MPI_Allgatherv(local.data(), mine, MPI_DOUBLE, all.data(), counts.data(),
                 offsets.data(), MPI_DOUBLE, comm);
  return all;
}
/// [A; B] of two matrices with the same columns, on A's communicator (the
/// rows of B after A's)
petsc::OwnedMat stack(Mat a, Mat b)
{
  PetscInt ma, n, mb, nb;
  LCEFSI_PETSC_CHECK(MatGetSize(a, &ma, &n));
  LCEFSI_PETSC_CHECK(MatGetSize(b, &mb, &nb));
  LCEFSI_CHECK(n == nb, "interface: stacking {} and {} columns", n, nb);
  petsc::OwnedMat s;
  LCEFSI_PETSC_CHECK(MatCreateAIJ(
      PetscObjectComm(reinterpret_cast<PetscObject>(a)), PETSC_DECIDE,
      PETSC_DECIDE, ma + mb, n, 32, nullptr, 32, nullptr, s.out()));
  LCEFSI_PETSC_CHECK(
      MatSetOption(s, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_FALSE));
  for (const auto& [m, offset] : {std::pair{a, PetscInt{0}}, std::pair{b, ma}})
  {
    PetscInt lo, hi;
    LCEFSI_PETSC_CHECK(MatGetOwnershipRange(m, &lo, &hi));
    for (PetscInt r = lo; r < hi; ++r)
    {
      PetscInt nc;
      const PetscInt* cols;
      const PetscScalar* vals;
      LCEFSI_PETSC_CHECK(MatGetRow(m, r, &nc, &cols, &vals));
      const PetscInt row = r + offset;
      LCEFSI_PETSC_CHECK(
          MatSetValues(s, 1, &row, nc, cols, vals, INSERT_VALUES));
      LCEFSI_PETSC_CHECK(MatRestoreRow(m, r, &nc, &cols, &vals));
    }
  }
  LCEFSI_PETSC_CHECK(MatAssemblyBegin(s, MAT_FINAL_ASSEMBLY));
  LCEFSI_PETSC_CHECK(MatAssemblyEnd(s, MAT_FINAL_ASSEMBLY));
  return s;
}
} // namespace

std::array<std::int64_t, 3> surface_node(const InterfaceSurface& s,
                                         std::int64_t p, std::int64_t q)
{
  const int d = s.direction;
  std::array<std::int64_t, 3> c{};
  c[d] = s.index;
  c[(d + 1) % 3] = s.range[0][0] + p;
  c[(d + 2) % 3] = s.range[1][0] + q;
  return c;
}

InterfaceMap::InterfaceMap(const plate::Plate& plate,
                           const InterfaceSurface& surface,
                           const fluid::NodeFunction& nodes)
    : _s(surface)
{
  const int d = _s.direction;
  const int a2 = (d + 2) % 3;
  const auto [length, width] = plate.extent();
  _width = width;
  const auto& r = _s.range;
  for (int t = 0; t < 2; ++t)
    LCEFSI_CHECK(r[t][0] < r[t][1],
                 "interface: empty cell range [{}, {}) along grid direction {}",
                 r[t][0], r[t][1], (d + 1 + t) % 3);
  LCEFSI_CHECK(!_s.span || r[1][1] - r[1][0] == 1,
               "interface: a 2-D interface spans one cell along grid direction "
               "{}, not {}",
               a2, r[1][1] - r[1][0]);
  const std::int64_t n1 = r[0][1] - r[0][0], n2 = r[1][1] - r[1][0];
  _rows = {n1 + 1, _s.span ? 1 : n2 + 1};
  _n_nodes = _rows[0] * _rows[1];
  _n_faces = n1 * (_s.span ? 1 : n2);

  std::vector<std::array<double, 2>> at_nodes;
  for (std::int64_t q = 0; q < _rows[1]; ++q)
    for (std::int64_t p = 0; p < _rows[0]; ++p)
    {
      const auto c = surface_node(_s, p, q);
      at_nodes.push_back(film_point(nodes(c[0], c[1], c[2])));
    }
  for (std::size_t k = 0; k < at_nodes.size(); ++k)
  {
    auto& pt = at_nodes[k];
    const double tol_x = 1e-9 * length, tol_y = 1e-9 * width;
    LCEFSI_CHECK(
        pt[0] >= -tol_x && pt[0] <= length + tol_x
            && (_s.span || (pt[1] >= -tol_y && pt[1] <= width + tol_y)),
        "interface: node row {} of the grid lies at ({:.6g}, {:.6g}) "
        "m in the film's frame, off the film [0, {}] x [0, {}] m",
        k, pt[0], pt[1], length, width);
    pt[0] = std::clamp(pt[0], 0.0, length);
    pt[1] = std::clamp(pt[1], 0.0, width);
  }
  _components = plate.moves_in_plane() ? 2 : 1;
  _hn = build(plate, at_nodes, false);
  _hf = face_centre_map(_hn);
  if (_components == 2)
  {
    LCEFSI_CHECK(!_s.mirror, "interface: a film that moves in its plane "
                             "has no symmetry plane");
    const petsc::OwnedMat hu = build(plate, at_nodes, true);
    const petsc::OwnedMat hfu = face_centre_map(hu);
    _hn = stack(_hn, hu);
    _hf = stack(_hf, hfu);
  }
  if (_s.mirror)
  {
    LCEFSI_CHECK(!_s.span, "interface: a 2-D interface has no width to "
                           "mirror");
    // the same faces on the film's other half
    std::vector<std::array<double, 2>> mirrored = at_nodes;
    for (auto& pt : mirrored)
      pt[1] = width - pt[1];
    const petsc::OwnedMat hn_m = build(plate, mirrored, false);
    _hf_load = face_centre_map(hn_m);
    LCEFSI_PETSC_CHECK(MatAXPY(_hf_load, 1.0, _hf, DIFFERENT_NONZERO_PATTERN));
  }
  LCEFSI_PETSC_CHECK(MatCreateVecs(_hn, nullptr, _node_vec.out()));
  LCEFSI_PETSC_CHECK(MatCreateVecs(_hf, nullptr, _face_vec.out()));
}

std::array<double, 2> InterfaceMap::film_point(const fluid::Vec3& x) const
{
  const int d = _s.direction;
  const int a1 = (d + 1) % 3, a2 = (d + 2) % 3;
  return {x[a1] - _s.origin[a1], x[a2] - _s.origin[a2]};
}

petsc::OwnedMat InterfaceMap::face_centre_map(Mat h) const
{
  // A: a face centre is the mean of its corners (Grid's face_centre); in
  // 2-D the two span nodes of a station move alike, so a face's centre
  // moves by the mean of its two stations
  const std::int64_t n1 = _s.range[0][1] - _s.range[0][0];
  petsc::OwnedMat a;
  PetscInt hn_lo, hn_hi;
  LCEFSI_PETSC_CHECK(MatGetOwnershipRange(h, &hn_lo, &hn_hi));
  LCEFSI_PETSC_CHECK(MatCreateAIJ(
      PetscObjectComm(reinterpret_cast<PetscObject>(h)), PETSC_DECIDE,
      hn_hi - hn_lo, static_cast<PetscInt>(_n_faces),
      static_cast<PetscInt>(_n_nodes), 4, nullptr, 4, nullptr, a.out()));
  PetscInt lo, hi;
  LCEFSI_PETSC_CHECK(MatGetOwnershipRange(a, &lo, &hi));
  for (PetscInt row = lo; row < hi; ++row)
  {
    const std::int64_t p = row % n1, q = row / n1;
    std::vector<PetscInt> cols;
    if (_s.span)
      cols = {static_cast<PetscInt>(p), static_cast<PetscInt>(p + 1)};
    else
      for (int e = 0; e < 4; ++e)
        cols.push_back(
            static_cast<PetscInt>((p + e % 2) + _rows[0] * (q + e / 2)));
    const std::vector<PetscScalar> weights(cols.size(), 1.0 / cols.size());
    LCEFSI_PETSC_CHECK(
        MatSetValues(a, 1, &row, static_cast<PetscInt>(cols.size()),
                     cols.data(), weights.data(), INSERT_VALUES));
  }
  LCEFSI_PETSC_CHECK(MatAssemblyBegin(a, MAT_FINAL_ASSEMBLY));
  LCEFSI_PETSC_CHECK(MatAssemblyEnd(a, MAT_FINAL_ASSEMBLY));
  petsc::OwnedMat hf;
  LCEFSI_PETSC_CHECK(
      MatMatMult(a, h, MAT_INITIAL_MATRIX, PETSC_DEFAULT, hf.out()));
  return hf;
}

petsc::OwnedMat
InterfaceMap::build(const plate::Plate& plate,
                    const std::vector<std::array<double, 2>>& at,
                    bool in_plane) const
{
  auto rows = [&](const std::vector<std::array<double, 2>>& p)
  {
    return in_plane ? plate.in_plane_evaluation_matrix(p)
                    : plate.evaluation_matrix(p);
  };
  if (!_s.span)
    return rows(at);
  // the mean over the width: sum_q w_q H(x, y_q)
  petsc::OwnedMat h;
  std::vector<std::array<double, 2>> rule;
  for (int part = 0; part < width_parts; ++part)
    for (const auto& [y, weight] : gauss_legendre(2))
      rule.push_back({(part + y) / width_parts, weight / width_parts});
  for (const auto& [y, weight] : rule)
  {
    std::vector<std::array<double, 2>> pts = at;
    for (auto& p : pts)
      p[1] = y * _width;
    petsc::OwnedMat e = rows(pts);
    if (!h)
    {
      h = std::move(e);
      LCEFSI_PETSC_CHECK(MatScale(h, weight));
      continue;
    }
    LCEFSI_PETSC_CHECK(MatAXPY(h, weight, e, DIFFERENT_NONZERO_PATTERN));
  }
  return h;
}

Eigen::VectorXd InterfaceMap::node_displacements(Vec w) const
{
  LCEFSI_PETSC_CHECK(MatMult(_hn, w, _node_vec));
  return gather_all(_node_vec);
}

Eigen::VectorXd InterfaceMap::face_values(Vec w) const
{
  LCEFSI_PETSC_CHECK(MatMult(_hf, w, _face_vec));
  return gather_all(_face_vec);
}

Eigen::VectorXd
InterfaceMap::face_normal_forces(std::span<const fluid::FaceForce> forces,
                                 MPI_Comm comm) const
{
  Eigen::VectorXd local = Eigen::VectorXd::Zero(_n_faces), all(_n_faces);
  for (const auto& f : forces)
    if (f.direction == _s.direction)
      if (const auto row = face_row(f.face); row >= 0)
        local[row] += f.force[_s.direction];
  MPI_Allreduce(local.data(), all.data(), static_cast<int>(_n_faces),
                MPI_DOUBLE, MPI_SUM, comm);
  return all;
}

Eigen::VectorXd
InterfaceMap::face_forces(std::span<const fluid::FaceForce> forces,
                          MPI_Comm comm) const
{
  if (_components == 1)
    return face_normal_forces(forces, comm);
  const int a1 = (_s.direction + 1) % 3;
  Eigen::VectorXd local = Eigen::VectorXd::Zero(2 * _n_faces),
                  all(2 * _n_faces);
  for (const auto& f : forces)
    if (f.direction == _s.direction)
      if (const auto row = face_row(f.face); row >= 0)
      {
        local[row] += f.force[_s.direction];
        local[_n_faces + row] += f.force[a1];
      }
  MPI_Allreduce(local.data(), all.data(), static_cast<int>(2 * _n_faces),
                MPI_DOUBLE, MPI_SUM, comm);
  return all;
}

Eigen::VectorXd
InterfaceMap::face_normal_velocities(std::span<const fluid::FaceForce> forces,
                                     MPI_Comm comm) const
{
  // the sum and count of each face's listings: a face whose two sides lie
  // on two ranks is listed on both with the same velocity
  Eigen::VectorXd local = Eigen::VectorXd::Zero(2 * _n_faces),
                  all(2 * _n_faces);
  for (const auto& f : forces)
    if (f.direction == _s.direction)
      if (const auto row = face_row(f.face); row >= 0)
      {
        local[row] += f.velocity[_s.direction];
        local[_n_faces + row] += 1.0;
      }
  MPI_Allreduce(local.data(), all.data(), static_cast<int>(2 * _n_faces),
                MPI_DOUBLE, MPI_SUM, comm);
  Eigen::VectorXd v(_n_faces);
  for (std::int64_t r = 0; r < _n_faces; ++r)
    v[r] = all[_n_faces + r] > 0.0 ? all[r] / all[_n_faces + r] : 0.0;
  return v;
}

void InterfaceMap::plate_load(const Eigen::VectorXd& face_forces, Vec f) const
{
  LCEFSI_CHECK(face_forces.size() == _components * _n_faces,
               "interface: {} face forces for {} faces of {} components",
               face_forces.size(), _n_faces, _components);
  PetscInt lo, hi;
  LCEFSI_PETSC_CHECK(VecGetOwnershipRange(_face_vec, &lo, &hi));
  {
    const petsc::VecArray a(_face_vec);
    for (PetscInt r = lo; r < hi; ++r)
      a[r - lo] = face_forces[r];
  }
  LCEFSI_PETSC_CHECK(
      MatMultTranspose(_s.mirror ? _hf_load.get() : _hf.get(), _face_vec, f));
}

std::int64_t InterfaceMap::node_row(std::int64_t i, std::int64_t j,
                                    std::int64_t k) const
{
  const std::array<std::int64_t, 3> c = {i, j, k};
  const int d = _s.direction;
  const std::int64_t p = c[(d + 1) % 3] - _s.range[0][0];
  const std::int64_t q = _s.span ? 0 : c[(d + 2) % 3] - _s.range[1][0];
  LCEFSI_ASSERT(
      p >= 0 && p < _rows[0] && q >= 0 && q < _rows[1] && c[d] == _s.index,
      "interface: node ({}, {}, {}) is not on the interface", i, j, k);
  return p + _rows[0] * q;
}

std::int64_t InterfaceMap::face_row(const std::array<std::int32_t, 3>& f) const
{
  const int d = _s.direction;
  if (f[d] != _s.index)
    return -1;
  const std::int64_t p = f[(d + 1) % 3] - _s.range[0][0];
  const std::int64_t q = f[(d + 2) % 3] - _s.range[1][0];
  const std::int64_t n1 = _s.range[0][1] - _s.range[0][0];
  const std::int64_t n2 = _s.range[1][1] - _s.range[1][0];
  if (p < 0 || p >= n1 || q < 0 || q >= n2)
    return -1;
  return p + n1 * q;
}

std::function<fluid::Vec3(const fluid::Vec3&, std::int64_t, std::int64_t,
                          std::int64_t)>
InterfaceMap::motion(const Eigen::VectorXd& node_displacements) const
{
  LCEFSI_CHECK(node_displacements.size() == unknowns(),
               "interface: {} node displacements for {} nodes of {} "
               "components",
               node_displacements.size(), _n_nodes, _components);
  return [this, dn = node_displacements](const fluid::Vec3&, std::int64_t i,
                                         std::int64_t j, std::int64_t k)
  {
    fluid::Vec3 u{0.0, 0.0, 0.0};
    const std::int64_t row = node_row(i, j, k);
    u[_s.direction] = dn[row];
    if (_components == 2)
      u[(_s.direction + 1) % 3] = dn[_n_nodes + row];
    return u;
  };
}

} // namespace lcefsi::coupling

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "plate/SplinePlate.h"
#include "common/error.h"
#include "common/petsc.h"

#include <cmath>
#include <vector>

namespace lcefsi::plate
{
namespace
{
constexpr int bw = SplineBasis1D::bandwidth;

/// One Kronecker-product term c * (A_x kron B_y) of a 2-D operator.
struct KronTerm
{
  double c;
  const Band1D* x;
  const Band1D* y;
};

/// Assemble sum_t c_t A_x(t) kron B_y(t) into a new SeqAIJ matrix. Every
/// band entry is inserted (zeros too), so all plate matrices share one
/// nonzero pattern and can be added with SAME_NONZERO_PATTERN.
Mat assemble_kron(int nx, int ny, const std::vector<KronTerm>& terms)
{
  const PetscInt n = static_cast<PetscInt>(nx) * ny;
  Mat a;
  LCEFSI_PETSC_CHECK(MatCreateSeqAIJ(PETSC_COMM_SELF, n, n,
                                     (2 * bw + 1) * (2 * bw + 1), nullptr, &a));
  std::vector<PetscInt> cols;
  std::vector<PetscScalar> vals;
  for (int p = 0; p < nx; ++p)
    for (int q = 0; q < ny; ++q)
    {
      cols.clear();
      vals.clear();
      for (int m = std::max(0, p - bw); m <= std::min(nx - 1, p + bw); ++m)
        for (int k = std::max(0, q - bw); k <= std::min(ny - 1, q + bw); ++k)
        {
          double v = 0.0;
          for (const KronTerm& t : terms)
            v += t.c * (*t.x)(p, m) * (*t.y)(q, k);
          cols.push_back(static_cast<PetscInt>(m) * ny + k);
          vals.push_back(v);
        }
      const PetscInt row = static_cast<PetscInt>(p) * ny + q;
      LCEFSI_PETSC_CHECK(MatSetValues(a, 1, &row, cols.size(), cols.data(),
                                      vals.data(), INSERT_VALUES));
    }
  LCEFSI_PETSC_CHECK(MatAssemblyBegin(a, MAT_FINAL_ASSEMBLY));
  LCEFSI_PETSC_CHECK(MatAssemblyEnd(a, MAT_FINAL_ASSEMBLY));
  return a;
}

/// Transpose of a band matrix.
Band1D transpose(const Band1D& a)
{
  Band1D t(a.size());
  for (int i = 0; i < a.size(); ++i)
    for (int j = std::max(0, i - bw); j <= std::min(a.size() - 1, i + bw); ++j)
      t.at(i, j) = a(j, i);
  return t;
}

struct Operators
{
  Mat mass, stiffness;
};

Operators build(const PlateGeometry& g, const SplineBasis1D& bx,
                const SplineBasis1D& by)
{
  const double nu = g.poisson_ratio;
  const double d
      = g.youngs_modulus * std::pow(g.thickness, 3) / (12.0 * (1.0 - nu * nu));
  const Band1D mx = integrate_product(bx, 0, 0),
               my = integrate_product(by, 0, 0);
  const Band1D kx1 = integrate_product(bx, 1, 1),
               ky1 = integrate_product(by, 1, 1);
  const Band1D kx2 = integrate_product(bx, 2, 2),
               ky2 = integrate_product(by, 2, 2);
  // c_x(p, m) = int phi_p phi_m'' (test undifferentiated, trial twice)
  const Band1D cx = integrate_product(bx, 0, 2),
               cy = integrate_product(by, 0, 2);
  const Band1D cxt = transpose(cx), cyt = transpose(cy);
  const int nx = bx.size(), ny = by.size();
  // a(w, v): w_xx v_xx, w_yy v_yy, nu (w_xx v_yy + w_yy v_xx), 2(1-nu) w_xy
  // v_xy
  Mat k = assemble_kron(nx, ny,
                        {{d, &kx2, &my},
                         {d, &mx, &ky2},
                         {d * nu, &cx, &cyt},
                         {d * nu, &cxt, &cy},
                         {2.0 * d * (1.0 - nu), &kx1, &ky1}});
  Mat m = assemble_kron(nx, ny, {{g.density * g.thickness, &mx, &my}});
  return {m, k};
}

} // namespace

SplinePlate::SplinePlate(const PlateGeometry& geometry,
                         std::array<int, 2> n_intervals)
    : _geometry(geometry), _bx(geometry.length, n_intervals[0], true),
      _by(geometry.width, n_intervals[1], false), _nx(_bx.size()),
      _ny(_by.size()), _mass(nullptr, false), _stiffness(nullptr, false)
{
  LCEFSI_CHECK(geometry.thickness > 0 && geometry.density > 0
                   && geometry.youngs_modulus > 0 && geometry.poisson_ratio > -1
                   && geometry.poisson_ratio < 0.5 && geometry.damping >= 0,
               "spline plate: invalid material (h = {} m, rho = {} kg/m^3, "
               "E = {} Pa, nu = {}, damping = {} s)",
               geometry.thickness, geometry.density, geometry.youngs_modulus,
               geometry.poisson_ratio, geometry.damping);
  auto ops = build(geometry, _bx, _by);
  _mass = dolfinx::la::petsc::Matrix(ops.mass, false);
  _stiffness = dolfinx::la::petsc::Matrix(ops.stiffness, false);
  if (geometry.damping > 0.0)
  {
    Mat q;
    LCEFSI_PETSC_CHECK(MatDuplicate(ops.stiffness, MAT_COPY_VALUES, &q));
    LCEFSI_PETSC_CHECK(MatScale(q, geometry.damping));
    _damping.emplace(q, false);
  }
}

double SplinePlate::flexural_rigidity() const
{
  const double nu = _geometry.poisson_ratio;
  return _geometry.youngs_modulus * std::pow(_geometry.thickness, 3)
         / (12.0 * (1.0 - nu * nu));
}

petsc::OwnedVec SplinePlate::create_vector() const
{
  petsc::OwnedVec v;
  LCEFSI_PETSC_CHECK(VecCreateSeq(PETSC_COMM_SELF, size(), v.out()));
  LCEFSI_PETSC_CHECK(VecSet(v, 0.0));
  return v;
}

void SplinePlate::photo_moment_load(std::array<double, 3> moment, Vec f) const
{
  // f_(p,q) = -[M_xx I2x_p I0y_q + M_yy I0x_p I2y_q + 2 M_xy I1x_p I1y_q]
  const auto ix0 = integrate(_bx, 0), ix1 = integrate(_bx, 1),
             ix2 = integrate(_bx, 2);
  const auto iy0 = integrate(_by, 0), iy1 = integrate(_by, 1),
             iy2 = integrate(_by, 2);
  PetscScalar* a;
  LCEFSI_PETSC_CHECK(VecGetArray(f, &a));
  for (int p = 0; p < _nx; ++p)
    for (int q = 0; q < _ny; ++q)
      a[p * _ny + q]
          = -(moment[0] * ix2[p] * iy0[q] + moment[1] * ix0[p] * iy2[q]
              + 2.0 * moment[2] * ix1[p] * iy1[q]);
  LCEFSI_PETSC_CHECK(VecRestoreArray(f, &a));
}

void SplinePlate::pressure_load(const std::function<double(Point)>& pressure,
                                Vec f) const
{
  // 4 x 4 Gauss per cell: exact for a pressure that is cubic per cell.
  constexpr std::array<double, 4> gx = {0.0694318442029737, 0.3300094782075719,
                                        0.6699905217924281, 0.9305681557970263};
  constexpr std::array<double, 4> gw = {0.1739274225687269, 0.3260725774312731,
                                        0.3260725774312731, 0.1739274225687269};
  LCEFSI_PETSC_CHECK(VecSet(f, 0.0));
  PetscScalar* a;
  LCEFSI_PETSC_CHECK(VecGetArray(f, &a));
  const double hx = _bx.spacing(), hy = _by.spacing();
  for (int ex = 0; ex < _bx.n_intervals(); ++ex)
    for (int ey = 0; ey < _by.n_intervals(); ++ey)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
        {
          const Point p = {(ex + gx[i]) * hx, (ey + gx[j]) * hy};
          const double w = gw[i] * gw[j] * hx * hy * pressure(p);
          const auto vx = _bx.evaluate(p[0], 0);
          const auto vy = _by.evaluate(p[1], 0);
          for (int s = 0; s < vx.count; ++s)
            for (int t = 0; t < vy.count; ++t)
              a[vx.index[s] * _ny + vy.index[t]]
                  += w * vx.value[s] * vy.value[t];
        }
  LCEFSI_PETSC_CHECK(VecRestoreArray(f, &a));
}

petsc::OwnedMat
SplinePlate::evaluation_matrix(std::span<const Point> points) const
{
  petsc::OwnedMat h;
  LCEFSI_PETSC_CHECK(MatCreateSeqAIJ(PETSC_COMM_SELF, points.size(), size(), 16,
                                     nullptr, h.out()));
  std::vector<PetscInt> cols;
  std::vector<PetscScalar> vals;
  for (std::size_t r = 0; r < points.size(); ++r)
  {
    const Point& p = points[r];
    LCEFSI_CHECK(p[0] >= 0 && p[0] <= _geometry.length && p[1] >= 0
                     && p[1] <= _geometry.width,
                 "plate evaluation point ({}, {}) m lies outside the film "
                 "[0, {}] x [0, {}] m",
                 p[0], p[1], _geometry.length, _geometry.width);
    const auto vx = _bx.evaluate(p[0], 0);
    const auto vy = _by.evaluate(p[1], 0);
    cols.clear();
    vals.clear();
    for (int s = 0; s < vx.count; ++s)
      for (int t = 0; t < vy.count; ++t)
      {
        cols.push_back(vx.index[s] * _ny + vy.index[t]);
        vals.push_back(vx.value[s] * vy.value[t]);
      }
    const PetscInt row = static_cast<PetscInt>(r);
    LCEFSI_PETSC_CHECK(MatSetValues(h, 1, &row, cols.size(), cols.data(),
                                    vals.data(), INSERT_VALUES));
  }
  LCEFSI_PETSC_CHECK(MatAssemblyBegin(h, MAT_FINAL_ASSEMBLY));
  LCEFSI_PETSC_CHECK(MatAssemblyEnd(h, MAT_FINAL_ASSEMBLY));
  return h;
}

double SplinePlate::evaluate(Vec w, Point p) const
{
  const auto vx = _bx.evaluate(p[0], 0);
  const auto vy = _by.evaluate(p[1], 0);
  const PetscScalar* a;
  LCEFSI_PETSC_CHECK(VecGetArrayRead(w, &a));
  double s = 0.0;
  for (int i = 0; i < vx.count; ++i)
    for (int j = 0; j < vy.count; ++j)
      s += a[vx.index[i] * _ny + vy.index[j]] * vx.value[i] * vy.value[j];
  LCEFSI_PETSC_CHECK(VecRestoreArrayRead(w, &a));
  return s;
}

} // namespace lcefsi::plate

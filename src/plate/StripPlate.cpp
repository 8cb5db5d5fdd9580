// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "plate/StripPlate.h"
#include "common/error.h"
#include "common/petsc.h"

namespace lcefsi::plate
{
namespace
{
/// A dense Eigen matrix times s as a sequential AIJ matrix (its nonzeros)
Mat to_petsc(const ExactStrip::Matrix& a, double s)
{
  const auto n = static_cast<PetscInt>(a.rows());
  Mat m;
  LCEFSI_PETSC_CHECK(MatCreateSeqAIJ(
      PETSC_COMM_SELF, n, n, static_cast<PetscInt>(a.cols()), nullptr, &m));
  for (PetscInt i = 0; i < n; ++i)
    for (PetscInt j = 0; j < n; ++j)
      if (a(i, j) != 0.0)
      {
        const PetscScalar v = s * a(i, j);
        LCEFSI_PETSC_CHECK(MatSetValues(m, 1, &i, 1, &j, &v, INSERT_VALUES));
      }
  LCEFSI_PETSC_CHECK(MatAssemblyBegin(m, MAT_FINAL_ASSEMBLY));
  LCEFSI_PETSC_CHECK(MatAssemblyEnd(m, MAT_FINAL_ASSEMBLY));
  return m;
}

ExactStrip::Matrix straight_tangent(const ExactStrip& strip)
{
  ExactStrip::Vector f;
  ExactStrip::Matrix k;
  ExactStrip copy = strip;
  copy.set_spontaneous({});
  copy.internal_force(ExactStrip::Vector::Zero(strip.size()), f, &k);
  return k;
}
} // namespace

StripPlate::StripPlate(const ExactStrip& strip, double width, double damping)
    : _strip(strip), _width(width), _mass(to_petsc(strip.mass(), width), false),
      _stiffness(to_petsc(straight_tangent(strip), width), false)
{
  LCEFSI_CHECK(width > 0.0, "strip plate: width {} m; allowed: > 0", width);
  if (damping > 0.0)
  {
    Mat q;
    LCEFSI_PETSC_CHECK(MatDuplicate(_stiffness.mat(), MAT_COPY_VALUES, &q));
    LCEFSI_PETSC_CHECK(MatScale(q, damping));
    _damping.emplace(q, false);
  }
}

petsc::OwnedVec StripPlate::create_vector() const
{
  petsc::OwnedVec v;
  LCEFSI_PETSC_CHECK(MatCreateVecs(_mass.mat(), v.out(), nullptr));
  LCEFSI_PETSC_CHECK(VecSet(v, 0.0));
  return v;
}

void StripPlate::photo_moment_load(std::array<double, 3> moment, Vec f) const
{
  // the w unknowns' -M_xx int phi'': the straight tangent's load of the
  // spontaneous curvature -M_xx / D (D kappa_0 int phi_w'')
  ExactStrip copy = _strip;
  const double d = _strip.section().bending_stiffness;
  copy.set_spontaneous({0.0, -moment[0] / d});
  ExactStrip::Vector fi;
  copy.internal_force(ExactStrip::Vector::Zero(size()), fi, nullptr);
  const petsc::VecArray a(f);
  for (int i = 0; i < size(); ++i)
    a[i] = -_width * fi[i];
}

void StripPlate::pressure_load(const std::function<double(Point)>& pressure,
                               Vec f) const
{
  ExactStrip::Vector g = ExactStrip::Vector::Zero(size());
  // the strip's follower load at the straight state is the linear one
  _strip.pressure_force(
      ExactStrip::Vector::Zero(size()),
      [&](double s) {
        return pressure({s, 0.5 * _width});
      },
      g, nullptr);
  const petsc::VecArray a(f);
  for (int i = 0; i < size(); ++i)
    a[i] = _width * g[i];
}

void StripPlate::in_plane_load(double traction, Vec f) const
{
  const ExactStrip::Vector g = _strip.distributed_force({traction, 0.0});
  const petsc::VecArray a(f);
  for (int i = 0; i < size(); ++i)
    a[i] = _width * g[i];
}

petsc::OwnedMat StripPlate::rows(std::span<const Point> points,
                                 int component) const
{
  petsc::OwnedMat h;
  LCEFSI_PETSC_CHECK(MatCreateSeqAIJ(PETSC_COMM_SELF,
                                     static_cast<PetscInt>(points.size()),
                                     size(), 4, nullptr, h.out()));
  const double L = _strip.section().length;
  for (std::size_t r = 0; r < points.size(); ++r)
  {
    const Point& p = points[r];
    LCEFSI_CHECK(p[0] >= 0 && p[0] <= L && p[1] >= 0 && p[1] <= _width,
                 "plate evaluation point ({}, {}) m lies outside the film "
                 "[0, {}] x [0, {}] m",
                 p[0], p[1], L, _width);
    // the point force's generalised force along the component is H's row
    std::array<double, 2> unit{0.0, 0.0};
    unit[component] = 1.0;
    const ExactStrip::Vector row = _strip.point_force(p[0], unit);
    const PetscInt i = static_cast<PetscInt>(r);
    for (PetscInt j = 0; j < size(); ++j)
      if (row[j] != 0.0)
        LCEFSI_PETSC_CHECK(
            MatSetValues(h, 1, &i, 1, &j, &row[j], INSERT_VALUES));
  }
  LCEFSI_PETSC_CHECK(MatAssemblyBegin(h, MAT_FINAL_ASSEMBLY));
  LCEFSI_PETSC_CHECK(MatAssemblyEnd(h, MAT_FINAL_ASSEMBLY));
  return h;
}

petsc::OwnedMat
StripPlate::evaluation_matrix(std::span<const Point> points) const
{
  return rows(points, 1);
}

petsc::OwnedMat
StripPlate::in_plane_evaluation_matrix(std::span<const Point> points) const
{
  return rows(points, 0);
}

double StripPlate::evaluate(Vec w, Point p) const
{
  const std::vector<double> q = petsc::local_values(w);
  const ExactStrip::Vector v
      = Eigen::Map<const ExactStrip::Vector>(q.data(), size());
  return _strip.position(v, p[0])[1];
}

} // namespace lcefsi::plate

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "plate/Plate.h"
#include "plate/bspline.h"

#include <dolfinx/la/petsc.h>
#include <optional>

namespace lcefsi::plate
{

/// Material and geometry of a rectangular plate, SI units.
struct PlateGeometry
{
  /// Length along x [m]
  double length;
  /// Width along y [m]
  double width;
  /// Thickness h [m]
  double thickness;
  /// Density [kg/m^3]
  double density;
  /// Young's modulus [Pa]
  double youngs_modulus;
  /// Poisson ratio [-]
  double poisson_ratio;
  /// Kelvin-Voigt time constant [s]; Q = damping * K, 0 = undamped
  double damping;
};

/// @brief Cubic B-spline Galerkin Kirchhoff plate, clamped at x = 0 and free
/// on the other edges (paper Eqs. 9-13).
///
/// Trial and test space: tensor products phi_m(x) phi_n(y) of the clamped
/// basis (Eq. 11) in x (N_x + 1 functions) and the free basis in y (N_y + 3),
/// Eq. (12). The bilinear form is the full Kirchhoff bending energy
///   a(w, v) = D int [w_xx v_xx + w_yy v_yy + nu (w_xx v_yy + w_yy v_xx)
///                    + 2 (1 - nu) w_xy v_xy] dA,  D = E h^3 / (12 (1 - nu^2)),
/// so K, M = rho h int w v dA and all loads are Kronecker sums of 1-D
/// integrals, computed exactly by Gauss quadrature. Unknown (m, n) has index
/// m * (N_y + 3) + n.
///
/// @note The plate is small (99 unknowns at 8 x 8) and is replicated on
/// every rank: its matrices live on PETSC_COMM_SELF, so every rank holds the
/// same answer.
class SplinePlate final : public Plate
{
public:
  /// @param[in] geometry Film geometry and material
  /// @param[in] n_intervals (N_x, N_y)
  SplinePlate(const PlateGeometry& geometry, std::array<int, 2> n_intervals);

  MPI_Comm comm() const override { return PETSC_COMM_SELF; }
  std::int64_t size() const override { return _nx * _ny; }
  Mat mass() const override { return _mass.mat(); }
  Mat stiffness() const override { return _stiffness.mat(); }
  Mat damping() const override { return _damping ? _damping->mat() : nullptr; }
  petsc::OwnedVec create_vector() const override;
  void photo_moment_load(std::array<double, 3> moment, Vec f) const override;
  void pressure_load(const std::function<double(Point)>& pressure,
                     Vec f) const override;
  petsc::OwnedMat
  evaluation_matrix(std::span<const Point> points) const override;
  double evaluate(Vec w, Point p) const override;
  std::array<double, 2> extent() const override
  {
    return {_geometry.length, _geometry.width};
  }

  /// @return Flexural rigidity D [N m]
  double flexural_rigidity() const;

private:
  PlateGeometry _geometry;
  SplineBasis1D _bx, _by;
  std::int32_t _nx, _ny;
  dolfinx::la::petsc::Matrix _mass, _stiffness;
  std::optional<dolfinx::la::petsc::Matrix> _damping;
};

} // namespace lcefsi::plate

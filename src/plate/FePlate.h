// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "plate/Plate.h"
#include "plate/SplinePlate.h"
#include "plate/film_mesh.h"

#include <memory>
#include <string>
#include <vector>

namespace lcefsi::plate
{

/// Discretisation choices of the FE plate.
struct FePlateOptions
{
  /// Lagrange degree: 2 or 3 (the C0 interior penalty method needs >= 2)
  int degree = 3;
  /// Interior-penalty parameter alpha [-] of alpha D / h [[dw/dn]] [[dv/dn]];
  /// 0 takes default_penalty(degree)
  double penalty = 0.0;

  /// @return 8 (degree - 1): 8 for P2, 16 for P3. Measured on the square
  /// cantilever: alpha <= 2 gives spurious modes; P3 with alpha = 8 still
  /// gives two spurious modes among the first five on 4 x 4 cells and
  /// errors of either sign, with 16 every mode converges from above (1.4e-4
  /// at 16 x 16); larger values stiffen P2.
  static double default_penalty(int degree) { return 8.0 * (degree - 1); }
};

/// @brief The Kirchhoff photoplate of paper Eqs. (6)-(9) by finite
/// elements: the UFL forms of forms/plate.py.in (C0 interior penalty on
/// Lagrange P2/P3 triangles or Q2/Q3 quadrilaterals), compiled by FFCx and
/// assembled by DOLFINx, on any film outline gmsh can mesh.
///
/// Clamped along x = 0 (w = 0 on the clamp's nodes, the slope by Nitsche's
/// penalty), free elsewhere. Unknowns are distributed over the ranks of the
/// communicator (mesh ghosted by shared facets, as the interior-facet
/// integrals need). The clamped rows of M and K hold M_bc and K_bc on their
/// diagonal, M_bc = max_i M_ii (the largest assembled mass diagonal) and
/// K_bc = 1e3 max_i (K_ii / M_ii) M_bc: a non-singular M of the assembled
/// scale for Newmark's first acceleration, and clamp eigenvalues K_bc / M_bc
/// far above every mode of the mesh, which never appear among the lowest.
///
/// All DOLFINx types stay in FePlate.cpp.
class FePlate final : public Plate
{
public:
  /// @param[in] comm Communicator of the plate
  /// @param[in] geometry Thickness and material (length and width come from
  ///            the mesh)
  /// @param[in] mesh The film mesh, read on rank 0 (ignored elsewhere)
  /// @param[in] options Degree and penalty
  /// @param[in] source Where the mesh came from, for error messages
  /// @throws lcefsi::Error before any assembly if the degree or penalty is
  ///         not allowed or the mesh has no edge on x = 0 to clamp
  FePlate(MPI_Comm comm, const PlateGeometry& geometry, const FilmMesh& mesh,
          FePlateOptions options, const std::string& source);
  ~FePlate() override;

  MPI_Comm comm() const override;
  std::int64_t size() const override;
  Mat mass() const override;
  Mat stiffness() const override;
  Mat damping() const override;
  petsc::OwnedVec create_vector() const override;
  void photo_moment_load(std::array<double, 3> moment, Vec f) const override;
  void pressure_load(const std::function<double(Point)>& pressure,
                     Vec f) const override;
  /// H: one row per point, on the plate's communicator, each row set by the
  /// lowest rank whose owned cells hold the point (a point on a cell edge
  /// takes that rank's cell: w is continuous)
  /// @throws lcefsi::Error naming the first point outside the film
  petsc::OwnedMat
  evaluation_matrix(std::span<const Point> points) const override;
  double evaluate(Vec w, Point p) const override;
  std::array<double, 2> extent() const override;
  std::vector<Point> tip_points() const override;

  /// @return Flexural rigidity D [N m]
  double flexural_rigidity() const;

private:
  struct Impl;
  std::unique_ptr<Impl> _impl;
};

/// @brief The lowest natural angular frequencies [rad/s] of the clamped film
/// by the Hellan-Herrmann-Johnson mixed form HHJ_k x P_k+1 (triangles), an
/// independent discretisation for cross-checks of FePlate.
/// @param[in] degree k: 1 or 2
std::vector<double> hhj_frequencies(MPI_Comm comm,
                                    const PlateGeometry& geometry,
                                    const FilmMesh& mesh, int degree,
                                    int n_modes);

} // namespace lcefsi::plate

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/petsc_handle.h"

#include <array>
#include <functional>
#include <mpi.h>
#include <petscmat.h>
#include <petscvec.h>
#include <span>
#include <vector>

namespace lcefsi::plate
{

/// Mid-surface point (x, y) [m] of the film.
using Point = std::array<double, 2>;

/// @brief The Kirchhoff photoplate M w'' + Q w' + K w = f (paper Eqs. 6-13),
/// as seen by time integrators, modal analysis and the fluid coupling.
///
/// Sign convention: w is the displacement along +z; the lit surface is
/// z = -h/2. The photo-moment M_ph = int C eps_ph z dz enters the moment
/// resultant as M = -D kappa(w) - M_ph, so its load is f = -int M_ph :
/// grad grad phi dA (a uniform photo-moment bends the film with no point
/// loads).
///
/// @note The returned Mat and Vec handles are owned by the plate (or, for
/// created ones, by the caller as stated); they live as long as the plate.
class Plate
{
public:
  virtual ~Plate() = default;

  /// @return Communicator of the plate's matrices and vectors
  virtual MPI_Comm comm() const = 0;
  /// @return Number of unknowns (global)
  virtual std::int64_t size() const = 0;

  /// @return Mass matrix M [kg] (owned by the plate)
  virtual Mat mass() const = 0;
  /// @return Stiffness matrix K [N/m] (owned by the plate)
  virtual Mat stiffness() const = 0;
  /// @return Damping matrix Q [N s/m], or nullptr when undamped
  virtual Mat damping() const = 0;

  /// @return A new zero vector of the plate's layout, owned by the caller
  virtual petsc::OwnedVec create_vector() const = 0;

  /// @brief Load vector of a uniform photo-moment field, f = -int M_ph :
  /// grad grad phi dA.
  /// @param[in] moment (M_xx, M_yy, M_xy) per unit width [N], tensor
  ///            components
  /// @param[out] f Load vector [N]
  virtual void photo_moment_load(std::array<double, 3> moment, Vec f) const = 0;

  /// @brief Load vector of a surface pressure p(x, y) acting along +z,
  /// f = int p phi dA.
  /// @param[in] pressure Pressure [Pa] at a mid-surface point
  /// @param[out] f Load vector [N]
  virtual void pressure_load(const std::function<double(Point)>& pressure,
                             Vec f) const = 0;

  /// @brief H: w at the given mid-surface points, w(points) = H w. The
  /// columns of clamped unknowns are zero, so H^T F is a load vector like
  /// the others (point forces F at the points).
  /// @return A new (n_points x size) matrix, owned by the caller
  virtual petsc::OwnedMat
  evaluation_matrix(std::span<const Point> points) const = 0;

  /// @brief The in-plane displacement along x at the points, as
  /// evaluation_matrix() the normal one, for a film that moves in its plane
  /// (the geometrically exact strip); an empty handle for a plate with no
  /// in-plane motion (the Kirchhoff plates, the default)
  virtual petsc::OwnedMat
  in_plane_evaluation_matrix(std::span<const Point>) const
  {
    return {};
  }
  /// @return Whether in_plane_evaluation_matrix() has rows
  virtual bool moves_in_plane() const { return false; }
  /// @brief Load vector of a uniform in-plane traction t [Pa] along x on
  /// the film, f = int t phi_u dA (zero for a plate with no in-plane
  /// motion: f is left as it is)
  virtual void in_plane_load(double, Vec) const {}

  /// @return w(x, y) [m] of a plate vector w
  virtual double evaluate(Vec w, Point p) const = 0;

  /// @return Film length [m] (x, clamped at x = 0) and width [m] (y)
  virtual std::array<double, 2> extent() const = 0;

  /// @return Points on the free edge farthest from the clamp (x = length),
  /// which fix the sign of mode shapes and read the tip deflection; by
  /// default nine points across the full width
  virtual std::vector<Point> tip_points() const
  {
    const auto [length, width] = extent();
    std::vector<Point> p;
    for (int i = 0; i <= 8; ++i)
      p.push_back({length, width * i / 8.0});
    return p;
  }
};

} // namespace lcefsi::plate

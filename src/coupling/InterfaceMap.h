// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/petsc_handle.h"
#include "fluid/FluidSolver.h"
#include "fluid/Grid.h"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <petscmat.h>
#include <petscvec.h>
#include <span>
#include <vector>

namespace lcefsi::plate
{
class Plate;
}

namespace lcefsi::coupling
{

/// @brief Where the film's mid-surface lies on the fluid grid: the grid
/// surface of node index `index` along `direction` (the film's normal),
/// over the cells lo <= c < hi of the two other directions (d+1, d+2) mod 3
/// (a zero-thickness internal wall, or a part of a wall face).
///
/// The film frame: the film's x (its length, clamped at x = 0) runs along
/// the grid's (d+1) mod 3 axis, its y (width) along (d+2) mod 3, its w along
/// d, from `origin`, the fluid point of the film's corner (0, 0).
struct InterfaceSurface
{
  int direction = 2;
  std::int32_t index = 1;
  std::array<std::array<std::int32_t, 2>, 2> range{};
  fluid::Vec3 origin{0.0, 0.0, 0.0};
  /// A 2-D scene: the grid has one cell across the film's width (the span),
  /// the film's width is the span, and every quantity is its mean over the
  /// width (see InterfaceMap)
  bool span = false;
  /// The surface is half the film, cut along its centre line by a symmetry
  /// plane of the grid: the film frame's y of the other half is width - y
  /// (see InterfaceMap)
  bool mirror = false;
};

/// @return The grid index (i, j, k) of the surface's node (p, q): p along
/// the film's length, q across it, from the film's corner (0, 0)
std::array<std::int64_t, 3> surface_node(const InterfaceSurface& surface,
                                         std::int64_t p, std::int64_t q);

/// @brief The map between the plate's unknowns and the fluid grid's
/// interface (docs/theory.md, "Interface map"): built once from
/// Plate::evaluation_matrix, it lives between the solvers (neither knows
/// the other).
///
/// - H_n (interface nodes x plate unknowns): the film's displacement w at the
///   interface nodes of the undeformed grid, d_n = H_n w, moved along the
///   film's normal (the Kirchhoff plate's w; no in-plane motion).
/// - H_f = A H_n (interface faces x plate unknowns): the motion of the
///   interface face centres the fluid computes, A the mean of a face's
///   corner nodes (fluid::Grid's face centre; in 2-D the mean of the face's
///   two stations). A face's force F (its normal component: the pressure
///   and viscous traction jump across the film times the face area, from
///   FluidSolver::wall_face_forces) goes to the plate as f = H_f^T F, so the
///   virtual work F . dx_f of the fluid over the face-centre motion dx_f =
///   A H_n dw it performs is the plate's f . dw, to round-off, on any grid
///   (not only where the centres are the film's mid-points).
///
/// With a symmetry plane (InterfaceSurface::mirror) the rows are the half
/// of the film on the grid; the gas's load acts on both halves, f = (H_f +
/// H_f')^T F with H_f' the same faces mirrored onto the other half (y ->
/// width - y), so that the plate's f . dw of a symmetric motion is twice
/// the grid's F . dx_f (copies() = 2: the whole film's power and work).
///
/// In a 2-D scene (InterfaceSurface::span) a row is a station along the
/// film's length, not a node or face: its H row is the mean of w across the
/// width (composite Gauss, `width_parts`), the same for the
/// two span nodes; a face's force (over the span's width) is spread over
/// those points by their weights, i.e. uniformly across the width.
///
/// A film that moves in its plane (Plate::moves_in_plane(), the
/// geometrically exact strip; 2-D scenes) has two components: H_n and H_f
/// stack the normal rows and the in-plane rows (the displacement along the
/// film's length, the grid's (d+1) mod 3 axis), the interface vector is
/// (normal; in-plane) and the face forces are (F_d; F_(d+1)), so f =
/// H_f^T F is the virtual work of the whole face force over the face
/// centre's whole motion.
///
/// Parallel layout: H_n and H_f are PETSc matrices on the plate's
/// communicator (rows by PETSC_DECIDE); the interface vectors handed to the
/// fluid side (node displacements, face forces) are replicated on every
/// rank, the mover holding the whole grid anyway.
class InterfaceMap
{
public:
  /// The width mean of a 2-D scene: two-point Gauss-Legendre rules on this
  /// many equal parts of the width (the plate's kinks between elements fall
  /// inside parts: the mean is exact to ~1e-6 of w for the spline plate and
  /// ~1e-5 for the FE plate on the test meshes)
  static constexpr int width_parts = 32;

  /// @param[in] plate The film
  /// @param[in] surface Where it lies on the grid
  /// @param[in] nodes Node positions of the undeformed grid
  /// @throws lcefsi::Error naming the node or face that lies off the film
  InterfaceMap(const plate::Plate& plate, const InterfaceSurface& surface,
               const fluid::NodeFunction& nodes);
  InterfaceMap(const InterfaceMap&) = delete;
  InterfaceMap& operator=(const InterfaceMap&) = delete;

  /// @return Interface nodes (stations in 2-D)
  std::int64_t nodes() const { return _n_nodes; }
  /// @return Displacement components a node carries: 1 (normal), or 2
  /// (normal, in-plane) for a film that moves in its plane
  int components() const { return _components; }
  /// @return The interface vector's length, components() * nodes()
  std::int64_t unknowns() const { return _components * _n_nodes; }
  /// @return Interface face rows (stations in 2-D)
  std::int64_t faces() const { return _n_faces; }
  /// @return The surface
  const InterfaceSurface& surface() const { return _s; }
  /// @return How many copies of the grid's half the film is: 2 with a
  /// symmetry plane, else 1 (the gas's forces, power and work on the film
  /// are this times the grid's)
  int copies() const { return _s.mirror ? 2 : 1; }

  /// @return d_n = H_n w [m] on every rank, row node_row(i, j, k) (and
  /// nodes() + node_row() for the in-plane component)
  /// @note Collective on the plate's communicator
  Eigen::VectorXd node_displacements(Vec w) const;
  /// @return H_f w [m] (or of a velocity) on every rank, row face_row()
  /// (and faces() + face_row() for the in-plane component)
  /// @note Collective on the plate's communicator
  Eigen::VectorXd face_values(Vec w) const;

  /// @return The normal components of the face forces [N], summed over the
  /// ranks, row face_row(); faces of other walls are ignored
  /// @note Collective on comm
  Eigen::VectorXd face_normal_forces(std::span<const fluid::FaceForce> forces,
                                     MPI_Comm comm) const;
  /// @return The face forces the map carries [N]: the normal components,
  /// then (two components) those along the film's length, summed over the
  /// ranks
  /// @note Collective on comm
  Eigen::VectorXd face_forces(std::span<const fluid::FaceForce> forces,
                              MPI_Comm comm) const;
  /// @return The normal components of the faces' wall velocities [m/s]
  /// (FaceForce::velocity), row face_row(), on every rank (a face listed on
  /// two ranks counted once)
  /// @note Collective on comm
  Eigen::VectorXd
  face_normal_velocities(std::span<const fluid::FaceForce> forces,
                         MPI_Comm comm) const;
  /// @brief f = H_f^T F [N] ((H_f + H_f')^T F with a symmetry plane).
  /// @param[in] face_forces F, replicated, as face_forces() gives them
  /// @param[out] f Plate load vector
  /// @note Collective on the plate's communicator
  void plate_load(const Eigen::VectorXd& face_forces, Vec f) const;

  /// @return The row of interface node (i, j, k) (its global grid index)
  std::int64_t node_row(std::int64_t i, std::int64_t j, std::int64_t k) const;
  /// @return The row of interface face (f - 1/2) of the surface's direction,
  /// or -1 if the face is not on the interface
  std::int64_t face_row(const std::array<std::int32_t, 3>& f) const;

  /// @return The interface node displacements as a surface motion of the
  /// grid: d along the film's normal at node (i, j, k) (and the in-plane
  /// component along the film's length)
  std::function<fluid::Vec3(const fluid::Vec3&, std::int64_t, std::int64_t,
                            std::int64_t)>
  motion(const Eigen::VectorXd& node_displacements) const;

  /// @return H_n and H_f (owned by the map)
  Mat node_matrix() const { return _hn; }
  Mat face_matrix() const { return _hf; }

private:
  /// H with rows at `stations` (film frame), each the mean over the width
  /// points in 2-D
  petsc::OwnedMat build(const plate::Plate& plate,
                        const std::vector<std::array<double, 2>>& stations,
                        bool in_plane) const;
  /// A H, A the face-centre mean of the face's corner node rows (H_f = A
  /// H_n)
  petsc::OwnedMat face_centre_map(Mat h) const;
  /// The film-frame point of a fluid point
  std::array<double, 2> film_point(const fluid::Vec3& x) const;

  InterfaceSurface _s;
  double _width = 0.0;
  std::int64_t _n_nodes = 0, _n_faces = 0;
  int _components = 1;
  std::array<std::int64_t, 2> _rows{}; ///< node rows per transverse direction
  petsc::OwnedMat _hn, _hf;
  /// With a symmetry plane: H_f + H_f', the load's map
  petsc::OwnedMat _hf_load;
  petsc::OwnedVec _node_vec, _face_vec;
};

} // namespace lcefsi::coupling

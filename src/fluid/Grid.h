// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/petsc_handle.h"
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <mpi.h>
#include <petscdm.h>
#include <string>
#include <vector>

namespace lcefsi::archive
{
class Writer;
class Reader;
} // namespace lcefsi::archive

namespace lcefsi::fluid
{

using Vec3 = std::array<double, 3>;

/// Grid node position [m] from its global node index (i, j, k).
using NodeFunction
    = std::function<Vec3(std::int64_t i, std::int64_t j, std::int64_t k)>;

/// @brief Index helper for arrays laid out like a DMDA's ghosted local
/// vector: i fastest, then j, then k (indices i, j, k follow xi, eta, zeta).
struct Box
{
  std::array<std::int32_t, 3> lo{}; ///< first index per direction
  std::array<std::int32_t, 3> n{};  ///< count per direction
  std::int64_t size() const
  {
    return static_cast<std::int64_t>(n[0]) * n[1] * n[2];
  }
  std::int64_t operator()(std::int32_t i, std::int32_t j, std::int32_t k) const
  {
    return (static_cast<std::int64_t>(k - lo[2]) * n[1] + (j - lo[1])) * n[0]
           + (i - lo[0]);
  }
  /// The index step of one cell along direction d
  std::int64_t stride(int d) const
  {
    return d == 0   ? 1
           : d == 1 ? static_cast<std::int64_t>(n[0])
                    : static_cast<std::int64_t>(n[0]) * n[1];
  }
  bool contains(std::int32_t i, std::int32_t j, std::int32_t k) const
  {
    return i >= lo[0] && i < lo[0] + n[0] && j >= lo[1] && j < lo[1] + n[1]
           && k >= lo[2] && k < lo[2] + n[2];
  }
};

/// Quality figures of a grid (collective minima and maxima over all cells).
struct GridQuality
{
  double min_volume = 0.0;   ///< smallest cell volume [m^3]
  double max_skewness = 0.0; ///< largest |cos| between a cell's face-centre
                             ///< connectors [-] (0 orthogonal)
  double max_aspect_change = 1.0; ///< largest change factor (>= 1) of a
                                  ///< cell's aspect ratio from the initial
                                  ///< grid [-]
};

/// @brief A 3-D structured curvilinear grid of hexahedral cells on PETSc
/// DMDAs (finite-volume metrics of docs/theory.md Sec. 3, Eqs. F14-F16).
///
/// Cells (i, j, k), 0 <= i < n_cells[0] etc., hold the solution on a DMDA
/// with two ghost layers (box stencil): periodic directions wrap, the others
/// have ghost cells outside the domain for boundary conditions. Node
/// positions come from a NodeFunction of the global node index, evaluated by
/// each rank for the nodes its cells and ghosts need, which it keeps (no
/// node vector is exchanged). move() takes the nodes of the next time
/// level the same way and keeps the face sweeps for the geometric
/// conservation law (docs/theory.md, "Moving grids (ALE)", Eq. F25).
///
/// Metrics, per rank: the area vector S of every face bounding an owned cell
/// (face i-1/2 of direction 0 is stored at cell index i, oriented along +xi),
/// computed once from the four face nodes (Eq. F14) so that neighbours share
/// it and every closed cell surface sums to zero (Eq. F16); cell volumes
/// (Eq. F15) and centres for owned and ghost cells (ghosts outside the domain
/// mirrored across the boundary face; periodic ghosts shifted by the period).
///
/// @note Collective on the communicator for construction.
class Grid
{
public:
  /// @param[in] comm Communicator
  /// @param[in] n_cells Cells per direction (>= 1; >= 2 if periodic)
  /// @param[in] periodic Periodic directions
  /// @param[in] node Node position function
  /// @throws lcefsi::Error on a cell with non-positive volume, naming it
  Grid(MPI_Comm comm, std::array<std::int32_t, 3> n_cells,
       std::array<bool, 3> periodic, const NodeFunction& node);
  /// @brief As above, with the cells per rank of every direction given
  /// (ownership[d][r]: the r-th rank's count along d; the process grid is
  /// their sizes)
  Grid(MPI_Comm comm, std::array<std::int32_t, 3> n_cells,
       std::array<bool, 3> periodic, const NodeFunction& node,
       const std::array<std::vector<PetscInt>, 3>* ownership);
  ~Grid();

  /// @return Whether coarsened() can build the next coarser grid: every
  /// rank's first cell even in each direction with more than one cell, at
  /// least two coarse cells a rank, an even count of at least eight in
  /// periodic directions
  bool coarsenable() const;
  /// @brief The grid coarsened by two in every direction with more than one
  /// cell (multigrid): coarse node I is fine node min(2 I, n), so a coarse
  /// cell is two fine cells (one, at the end of an odd count), held by the
  /// same rank. Metrics come from the coarse nodes (docs/theory.md,
  /// "Multigrid").
  std::shared_ptr<Grid> coarsened() const;
  /// @return The node function of the coarse grid of a grid of n cells
  /// whose nodes are `fine`
  static NodeFunction coarse_nodes(const NodeFunction& fine,
                                   const std::array<std::int32_t, 3>& n);
  /// @return Cells per rank along each direction (the process grid)
  const std::array<std::vector<PetscInt>, 3>& ownership() const { return _own; }

  Grid(const Grid&) = delete;
  Grid& operator=(const Grid&) = delete;
  Grid(Grid&&) = delete;
  Grid& operator=(Grid&&) = delete;

  /// @return The cell DMDA (dof 4: p, u1, u2, u3)
  DM cell_dm() const { return _cell_dm; }
  /// @return Communicator
  MPI_Comm comm() const { return _comm; }
  /// @return Global cells per direction
  const std::array<std::int32_t, 3>& n_cells() const { return _n; }
  /// @return Total number of cells
  std::int64_t size() const
  {
    return static_cast<std::int64_t>(_n[0]) * _n[1] * _n[2];
  }
  /// @return Periodic directions
  const std::array<bool, 3>& periodic() const { return _periodic; }
  /// @return Owned cells of this rank
  const Box& owned() const { return _owned; }
  /// @return Owned and ghost cells of this rank (the local vector layout)
  const Box& ghosted() const { return _ghosted; }

  /// @return Area vector [m^2] of face (i-1/2, j, k) in direction d (d = 0)
  /// etc., along +xi^d; defined for the faces of owned cells
  const Vec3& face(int d, std::int32_t i, std::int32_t j, std::int32_t k) const
  {
    return _face[d][_ghosted(i, j, k)];
  }
  /// @return The area vector of face(d, ...) of the ghosted cell index g
  const Vec3& face_at(int d, std::int64_t g) const { return _face[d][g]; }
  /// @return The volume of the ghosted cell index g
  double volume_at(std::int64_t g) const { return _volume[g]; }
  /// @return Volume [m^3] of an owned or ghost cell
  double volume(std::int32_t i, std::int32_t j, std::int32_t k) const
  {
    return _volume[_ghosted(i, j, k)];
  }
  /// @return Centre [m] of an owned or ghost cell
  const Vec3& centre(std::int32_t i, std::int32_t j, std::int32_t k) const
  {
    return _centre[_ghosted(i, j, k)];
  }
  /// @return Centre [m] of face (i-1/2, j, k) of direction d (mean of its
  /// four nodes)
  const Vec3& face_centre(int d, std::int32_t i, std::int32_t j,
                          std::int32_t k) const
  {
    return _face_centre[d][_ghosted(i, j, k)];
  }

  /// @return Position of node (i, j, k) [m], 0 <= i <= n_cells[0] etc.
  Vec3 node(std::int64_t i, std::int64_t j, std::int64_t k) const
  {
    return _node(i, j, k);
  }

  /// @brief Move the nodes to level n+1 (from level n, the last committed
  /// one): recompute every metric and the swept volume of every face.
  /// May be called again before commit() (a new trial position of the
  /// same step).
  /// @param[in] node Node positions at the new level
  /// @param[in] context Text for the error message (e.g. the time step)
  /// @throws lcefsi::Divergence on a cell with non-positive volume, naming
  /// it (a numerical failure of the run, which keeps its histories)
  /// @note Collective
  void move(const NodeFunction& node, const std::string& context = "");
  /// @brief Make the current nodes level n (after a time step): the swept
  /// volumes become those of the previous step, the current ones zero.
  void commit();
  /// @brief Write the grid's state between time steps (its levels, swept
  /// volumes and node positions) for a checkpoint.
  void save(archive::Writer& w) const;
  /// @brief Restore what save() wrote on the same decomposition; the
  /// metrics are recomputed from the nodes, bit for bit.
  void load(archive::Reader& r);
  /// @return True once move() has been called
  bool moving() const { return _moving; }
  /// @return A number that changes whenever the metrics do (construction,
  /// move()): caches of geometric quantities compare it
  std::uint64_t revision() const { return _revision; }
  /// @return Volume [m^3] swept by face (i-1/2, j, k) of direction d from
  /// level n to n+1, positive along its area vector (0 on a fixed grid)
  double sweep(int d, std::int32_t i, std::int32_t j, std::int32_t k) const
  {
    return _moving ? _sweep[d][_ghosted(i, j, k)] : 0.0;
  }
  /// @return The swept volume of the previous step (n-1 to n)
  double sweep_previous(int d, std::int32_t i, std::int32_t j,
                        std::int32_t k) const
  {
    return _moving ? _sweep_prev[d][_ghosted(i, j, k)] : 0.0;
  }
  /// @return Face centre [m] at level n (lvl = 1) or n-1 (lvl = 2); level
  /// 0 is the current one
  const Vec3& face_centre_level(int lvl, int d, std::int32_t i, std::int32_t j,
                                std::int32_t k) const
  {
    if (!_moving || lvl == 0)
      return face_centre(d, i, j, k);
    return (lvl == 1 ? _fc_n : _fc_nm1)[d][_ghosted(i, j, k)];
  }
  /// @return Quality figures of the current grid
  /// @note Collective
  GridQuality quality() const;

  /// @return Smallest owned cell volume over all ranks [m^3]
  /// @note Collective
  double min_volume() const;

private:
  void load_nodes(const NodeFunction& node);
  void compute_metrics();
  void check_volumes(const std::string& context) const;
  std::vector<double> cell_aspect_ratios() const;

  MPI_Comm _comm;
  NodeFunction _node;
  std::array<std::int32_t, 3> _n;
  std::array<bool, 3> _periodic;
  std::array<std::vector<PetscInt>, 3> _own;
  petsc::OwnedDm _cell_dm;
  Box _owned, _ghosted;
  std::array<std::vector<Vec3>, 3> _face, _face_centre;
  std::vector<double> _volume;
  std::vector<Vec3> _centre;
  // local nodes (the ghosted cell box plus one) at level n+1 and n
  Box _nodes_box;
  std::vector<Vec3> _x, _x_n;
  // moving grids: face sweeps and face centres of the committed levels
  bool _moving = false;
  std::uint64_t _revision = 0;
  std::array<std::vector<double>, 3> _sweep, _sweep_prev;
  std::array<std::vector<Vec3>, 3> _fc_n, _fc_nm1;
  std::vector<double> _aspect0;
};

} // namespace lcefsi::fluid

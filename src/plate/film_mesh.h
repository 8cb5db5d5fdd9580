// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

/// Film meshes for the FE plate, made and read with the gmsh C++ API. This
/// header does not include gmsh.h or DOLFINx.
namespace lcefsi::plate
{

/// Cell shape of a film mesh.
enum class CellShape
{
  Triangle,
  Quadrilateral
};

/// @brief The film's outline in the x-y plane, clamped along x = 0 over
/// 0 <= y <= width.
struct FilmShape
{
  enum class Kind
  {
    Rectangle, ///< [0, length] x [0, width]
    Tapered,   ///< trapezoid: width at the clamp, tip_width at x = length,
               ///< symmetric about y = width / 2
    Hole       ///< rectangle with a circular hole
  };
  Kind kind = Kind::Rectangle;
  double length = 1.0;    ///< [m]
  double width = 1.0;     ///< at the clamp [m]
  double tip_width = 0.5; ///< Tapered: width at x = length [m]
  /// Hole: centre [m] and radius [m]; the hole must lie inside the film
  std::array<double, 2> hole_centre = {0.5, 0.5};
  double hole_radius = 0.2;
};

/// Mesh resolution and cell type.
struct FilmMeshOptions
{
  /// Divisions along x and y (Rectangle, Tapered: structured; Hole: the
  /// element size is min(length / nx, width / ny), half that on the hole)
  std::array<int, 2> divisions = {8, 8};
  CellShape cell = CellShape::Triangle;
  /// Ratio of the largest to the smallest division along x, the smallest
  /// at the clamp (geometric progression); 1 = uniform. Structured only.
  double grading = 1.0;
};

/// @brief A straight-sided film mesh in gmsh's node order.
struct FilmMesh
{
  CellShape cell = CellShape::Triangle;
  /// Node coordinates, 3 per node (z = 0) [m]
  std::vector<double> x;
  /// Cell nodes (0-based), nodes_per_cell() per cell, gmsh order
  std::vector<std::int64_t> cells;

  int nodes_per_cell() const { return cell == CellShape::Triangle ? 3 : 4; }
  std::size_t num_nodes() const { return x.size() / 3; }
  std::size_t num_cells() const { return cells.size() / nodes_per_cell(); }
  /// @return x_min, x_max, y_min, y_max [m]
  std::array<double, 4> bounds() const;
  /// @return The film's area [m^2] (sum of the cell areas)
  double area() const;
  /// @return Number of boundary edges (edges of one cell only) with both
  /// ends on x = 0, within 1e-9 of the mesh size: the clamp
  std::size_t clamp_edges() const;
};

/// @brief Mesh a film outline with gmsh.
/// @param[in] write_to If given, the mesh is also written there (.msh 4)
/// @throws lcefsi::Error naming the parameter and value that is not allowed
FilmMesh generate_film_mesh(const FilmShape& shape,
                            const FilmMeshOptions& options,
                            const std::optional<std::filesystem::path>& write_to
                            = std::nullopt);

/// @brief Read a straight-sided 2-D gmsh mesh (triangles or quadrilaterals,
/// one kind, in the plane z = 0).
/// @throws lcefsi::Error naming the file if it is missing or unreadable or
/// its mesh is not such a mesh
FilmMesh read_film_mesh(const std::filesystem::path& file);

} // namespace lcefsi::plate

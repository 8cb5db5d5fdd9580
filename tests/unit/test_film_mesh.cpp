// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [plate] Film meshes made and read with gmsh: cell counts of the structured
// outlines, areas against the exact ones, the grading's first division, a
// write/read round trip, and the errors for bad shapes and bad files.
#include "common/error.h"
#include "plate/film_mesh.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <mpi.h>

using namespace lcefsi::plate;

namespace
{
std::filesystem::path scratch(const std::string& name)
{
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const auto dir = std::filesystem::temp_directory_path()
                   / ("lcefsi_film_mesh_" + std::to_string(rank));
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string message(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch (const lcefsi::Error& e)
  {
    return e.what();
  }
  return "no error";
}
} // namespace

TEST(PlateFilmMesh, StructuredRectangleAndTaper)
{
  FilmShape s;
  s.length = 5e-3;
  s.width = 1e-3;
  FilmMeshOptions o;
  o.divisions = {10, 4};
  const FilmMesh tri = generate_film_mesh(s, o);
  EXPECT_EQ(tri.num_cells(), 2u * 10 * 4);
  EXPECT_EQ(tri.num_nodes(), 11u * 5);
  EXPECT_EQ(tri.clamp_edges(), 4u);
  EXPECT_NEAR(tri.area() / (s.length * s.width), 1.0, 1e-12);
  o.cell = CellShape::Quadrilateral;
  const FilmMesh quad = generate_film_mesh(s, o);
  EXPECT_EQ(quad.cell, CellShape::Quadrilateral);
  EXPECT_EQ(quad.num_cells(), 10u * 4);
  EXPECT_NEAR(quad.area() / (s.length * s.width), 1.0, 1e-12);
  // a trapezoid: (W + W_tip) L / 2 exactly
  s.kind = FilmShape::Kind::Tapered;
  s.tip_width = 0.4e-3;
  const FilmMesh taper = generate_film_mesh(s, o);
  EXPECT_NEAR(taper.area() / (0.5 * (s.width + s.tip_width) * s.length), 1.0,
              1e-12);
  const auto b = taper.bounds();
  EXPECT_NEAR(b[0], 0.0, 1e-15);
  EXPECT_NEAR(b[1], s.length, 1e-15);
}

TEST(PlateFilmMesh, GradedTowardTheClamp)
{
  // divisions along x in geometric progression, the largest `grading`
  // times the smallest (at the clamp): first = L (r - 1) / (r^n - 1)
  FilmShape s;
  FilmMeshOptions o;
  o.divisions = {8, 2};
  o.grading = 4.0;
  const FilmMesh m = generate_film_mesh(s, o);
  std::vector<double> xs;
  for (std::size_t n = 0; n < m.num_nodes(); ++n)
    if (std::abs(m.x[3 * n + 1]) < 1e-12)
      xs.push_back(m.x[3 * n]);
  std::sort(xs.begin(), xs.end());
  ASSERT_EQ(xs.size(), 9u);
  const double r = std::pow(4.0, 1.0 / 7.0);
  EXPECT_NEAR(xs[1], (r - 1.0) / (std::pow(r, 8) - 1.0), 1e-9);
  // (gmsh's progression is good to about 1e-8)
  EXPECT_NEAR((xs[8] - xs[7]) / xs[1], 4.0, 1e-6);
}

TEST(PlateFilmMesh, HoleAndRoundTrip)
{
  FilmShape s;
  s.kind = FilmShape::Kind::Hole;
  s.length = 2.0;
  s.width = 1.0;
  s.hole_centre = {1.0, 0.5};
  s.hole_radius = 0.25;
  FilmMeshOptions o;
  o.divisions = {32, 16};
  const auto file = scratch("hole.msh");
  const FilmMesh m = generate_film_mesh(s, o, file);
  // the hole's polygon of n segments has an area short of pi r^2 by about
  // 2 pi^2 / (3 n^2) of it: below 1.7e-2 for n >= 20 (edges of h / 2 =
  // 1/32 on a circle of radius 1/4 would give 50)
  const double hole = M_PI * s.hole_radius * s.hole_radius;
  const double polygon = s.length * s.width - m.area();
  EXPECT_LT(polygon, hole);
  EXPECT_GT(polygon, hole * (1.0 - 1.7e-2));
  const FilmMesh back = read_film_mesh(file);
  EXPECT_EQ(back.num_cells(), m.num_cells());
  EXPECT_EQ(back.num_nodes(), m.num_nodes());
  EXPECT_NEAR(back.area(), m.area(), 1e-14);
}

TEST(PlateFilmMesh, BadShapesAndFilesAreNamed)
{
  FilmShape s;
  s.kind = FilmShape::Kind::Hole;
  s.hole_centre = {0.9, 0.5};
  s.hole_radius = 0.2;
  EXPECT_NE(message([&] { generate_film_mesh(s, {}); })
                .find("does not lie inside the film"),
            std::string::npos);
  s.kind = FilmShape::Kind::Rectangle;
  s.width = -1.0;
  EXPECT_NE(message([&] { generate_film_mesh(s, {}); }).find("width = -1"),
            std::string::npos);
  const auto missing = scratch("no_such.msh");
  std::filesystem::remove(missing);
  EXPECT_NE(message([&] { read_film_mesh(missing); }).find("no such mesh file"),
            std::string::npos);
  const auto junk = scratch("junk.msh");
  {
    std::ofstream f(junk);
    f << "$MeshFormat\nthis is not a mesh\n";
  }
  const FilmMesh shifted = read_film_mesh(std::string(LCEFSI_TEST_DATA_DIR)
                                          + "/meshes/film_no_clamp.msh");
  EXPECT_EQ(shifted.num_cells(), 2u);
  EXPECT_EQ(shifted.clamp_edges(), 0u);
  const std::string m = message([&] { read_film_mesh(junk); });
  EXPECT_NE(m.find(junk.string()), std::string::npos) << m;
  EXPECT_EQ(m.find("no error"), std::string::npos) << m;
}

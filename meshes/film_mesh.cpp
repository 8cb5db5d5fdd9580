// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// lcefsi_film_mesh: writes a gmsh film mesh for plate.model = "fe"
// (plate.mesh = "<file>.msh"), clamped along x = 0.
#include "plate/film_mesh.h"
#include "common/error.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <map>

int main(int argc, char** argv)
{
  using namespace lcefsi::plate;
  CLI::App app{"Film mesh for the lcefsi FE plate (gmsh), clamped at x = 0"};
  std::string shape = "rectangle", cell = "triangle", out;
  FilmShape s;
  FilmMeshOptions o;
  app.add_option("--shape", shape, "rectangle, tapered or hole")
      ->check(CLI::IsMember({"rectangle", "tapered", "hole"}));
  app.add_option("--length", s.length, "length along x [m]");
  app.add_option("--width", s.width, "width at the clamp [m]");
  app.add_option("--tip-width", s.tip_width, "tapered: width at the tip [m]");
  app.add_option("--hole-centre", s.hole_centre, "hole: centre x y [m]");
  app.add_option("--hole-radius", s.hole_radius, "hole: radius [m]");
  app.add_option("--divisions", o.divisions, "divisions along x and y");
  app.add_option("--cell", cell, "triangle or quadrilateral")
      ->check(CLI::IsMember({"triangle", "quadrilateral"}));
  app.add_option("--grading", o.grading,
                 "largest over smallest division along x (structured)");
  app.add_option("-o,--output", out, "output .msh file")->required();
  CLI11_PARSE(app, argc, argv);
  const std::map<std::string, FilmShape::Kind> kinds
      = {{"rectangle", FilmShape::Kind::Rectangle},
         {"tapered", FilmShape::Kind::Tapered},
         {"hole", FilmShape::Kind::Hole}};
  s.kind = kinds.at(shape);
  o.cell = cell == "triangle" ? CellShape::Triangle : CellShape::Quadrilateral;
  try
  {
    const FilmMesh m = generate_film_mesh(s, o, out);
    std::printf("%s: %zu %s, %zu nodes, area %.6g m^2\n", out.c_str(),
                m.num_cells(),
                o.cell == CellShape::Triangle ? "triangles" : "quadrilaterals",
                m.num_nodes(), m.area());
  }
  catch (const lcefsi::Error& e)
  {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}

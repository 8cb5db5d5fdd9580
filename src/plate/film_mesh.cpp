// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "plate/film_mesh.h"
#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <gmsh.h>
#include <limits>
#include <map>
#include <string>

namespace lcefsi::plate
{
namespace
{
// gmsh element types (gmsh reference manual, "MSH file format")
constexpr int gmsh_triangle3 = 2;
constexpr int gmsh_quadrilateral4 = 3;

/// gmsh is initialised once per process and reused; each use starts from
/// an empty model.
void start_gmsh()
{
  static bool initialised = false;
  if (!initialised)
  {
    gmsh::initialize(0, nullptr, false);
    initialised = true;
  }
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 1);
  gmsh::clear();
}

std::string what(const std::exception_ptr& e)
{
  try
  {
    std::rethrow_exception(e);
  }
  catch (const std::exception& x)
  {
    return x.what();
  }
  catch (const std::string& s)
  {
    return s;
  }
  catch (...)
  {
    return "unknown gmsh error";
  }
}

/// Clears gmsh's current model when it goes, on an error too.
struct ClearedModel
{
  ClearedModel() = default;
  ClearedModel(const ClearedModel&) = delete;
  ClearedModel& operator=(const ClearedModel&) = delete;
  ~ClearedModel() { gmsh::clear(); }
};

/// The 2-D cells and their nodes of gmsh's current model.
FilmMesh extract(const std::string& source)
{
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> tags, nodes;
  gmsh::model::mesh::getElements(types, tags, nodes, 2);
  LCEFSI_CHECK(!types.empty(),
               "{}: the mesh has no 2-D cells; allowed: a film mesh of "
               "triangles or quadrilaterals",
               source);
  LCEFSI_CHECK(types.size() == 1,
               "{}: the mesh mixes {} kinds of 2-D cells; allowed: "
               "triangles only or quadrilaterals only",
               source, types.size());
  const int type = types[0];
  LCEFSI_CHECK(type == gmsh_triangle3 || type == gmsh_quadrilateral4,
               "{}: 2-D cells of gmsh element type {}; allowed: straight "
               "3-node triangles (type 2) or 4-node quadrilaterals (type 3)",
               source, type);
  FilmMesh m;
  m.cell
      = type == gmsh_triangle3 ? CellShape::Triangle : CellShape::Quadrilateral;
  // the nodes the cells use, numbered 0.. in order of first use
  std::vector<std::size_t> node_tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(node_tags, coord, param, -1, -1, true, false);
  std::map<std::size_t, std::size_t> where;
  for (std::size_t n = 0; n < node_tags.size(); ++n)
    where[node_tags[n]] = n;
  std::map<std::size_t, std::int64_t> number;
  m.cells.reserve(nodes[0].size());
  for (std::size_t t : nodes[0])
  {
    auto [it, added]
        = number.try_emplace(t, static_cast<std::int64_t>(number.size()));
    if (added)
    {
      const auto w = where.find(t);
      LCEFSI_CHECK(w != where.end(),
                   "{}: a cell uses node {}, which the mesh "
                   "does not define",
                   source, t);
      for (int d = 0; d < 3; ++d)
        m.x.push_back(coord[3 * w->second + d]);
    }
    m.cells.push_back(it->second);
  }
  for (std::size_t n = 0; n < m.num_nodes(); ++n)
    LCEFSI_CHECK(std::isfinite(m.x[3 * n]) && std::isfinite(m.x[3 * n + 1])
                     && std::isfinite(m.x[3 * n + 2]),
                 "{}: node {} has coordinates ({}, {}, {}) m; allowed: finite "
                 "numbers",
                 source, n, m.x[3 * n], m.x[3 * n + 1], m.x[3 * n + 2]);
  const auto b = m.bounds();
  const double size = std::max(b[1] - b[0], b[3] - b[2]);
  for (std::size_t n = 0; n < m.num_nodes(); ++n)
    LCEFSI_CHECK(std::abs(m.x[3 * n + 2]) <= 1e-9 * size,
                 "{}: node {} has z = {} m; allowed: a film in the plane "
                 "z = 0",
                 source, n, m.x[3 * n + 2]);
  return m;
}

void check_positive(const char* name, double v)
{
  LCEFSI_CHECK(std::isfinite(v) && v > 0.0,
               "film mesh: {} = {} m; allowed: a number > 0", name, v);
}
} // namespace

std::array<double, 4> FilmMesh::bounds() const
{
  std::array<double, 4> b = {std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()};
  for (std::size_t n = 0; n < num_nodes(); ++n)
  {
    b[0] = std::min(b[0], x[3 * n]);
    b[1] = std::max(b[1], x[3 * n]);
    b[2] = std::min(b[2], x[3 * n + 1]);
    b[3] = std::max(b[3], x[3 * n + 1]);
  }
  return b;
}

double FilmMesh::area() const
{
  // shoelace formula over each cell's corners (gmsh order is cyclic)
  const int nc = nodes_per_cell();
  double a = 0.0;
  for (std::size_t c = 0; c < num_cells(); ++c)
    for (int v = 0; v < nc; ++v)
    {
      const auto p = cells[c * nc + v], q = cells[c * nc + (v + 1) % nc];
      a += 0.5 * (x[3 * p] * x[3 * q + 1] - x[3 * q] * x[3 * p + 1]);
    }
  return a;
}

std::size_t FilmMesh::clamp_edges() const
{
  const auto b = bounds();
  const double tol = 1e-9 * std::max(b[1] - b[0], b[3] - b[2]);
  const int nc = nodes_per_cell();
  std::map<std::pair<std::int64_t, std::int64_t>, int> edges;
  for (std::size_t c = 0; c < num_cells(); ++c)
    for (int v = 0; v < nc; ++v)
    {
      const auto p = cells[c * nc + v], q = cells[c * nc + (v + 1) % nc];
      ++edges[{std::min(p, q), std::max(p, q)}];
    }
  std::size_t n = 0;
  for (const auto& [e, count] : edges)
    n += count == 1 && std::abs(x[3 * e.first]) <= tol
         && std::abs(x[3 * e.second]) <= tol;
  return n;
}

FilmMesh generate_film_mesh(const FilmShape& s, const FilmMeshOptions& o,
                            const std::optional<std::filesystem::path>& out)
{
  check_positive("length", s.length);
  check_positive("width", s.width);
  const auto [nx, ny] = o.divisions;
  LCEFSI_CHECK(nx >= 1 && ny >= 1,
               "film mesh: divisions {} x {}; allowed: at least 1 each", nx,
               ny);
  LCEFSI_CHECK(std::isfinite(o.grading) && o.grading >= 1.0,
               "film mesh: grading = {}; allowed: a number >= 1 (largest over "
               "smallest division along x)",
               o.grading);
  if (s.kind == FilmShape::Kind::Tapered)
    check_positive("tip_width", s.tip_width);
  if (s.kind == FilmShape::Kind::Hole)
  {
    check_positive("hole_radius", s.hole_radius);
    const auto [xc, yc] = s.hole_centre;
    const double r = s.hole_radius;
    LCEFSI_CHECK(xc - r > 0.0 && xc + r < s.length && yc - r > 0.0
                     && yc + r < s.width,
                 "film mesh: a hole of radius {} m at ({}, {}) m does not lie "
                 "inside the film [0, {}] x [0, {}] m; allowed: a hole "
                 "clear of every edge",
                 r, xc, yc, s.length, s.width);
    LCEFSI_CHECK(o.grading == 1.0,
                 "film mesh: grading = {} with a hole; allowed: 1 (the mesh "
                 "around a hole is unstructured)",
                 o.grading);
  }
  start_gmsh();
  const ClearedModel cleared;
  gmsh::model::add("film");
  namespace geo = gmsh::model::geo;
  const double h = std::min(s.length / nx, s.width / ny);
  const double y_tip0
      = s.kind == FilmShape::Kind::Tapered ? 0.5 * (s.width - s.tip_width) : 0;
  const double y_tip1 = s.kind == FilmShape::Kind::Tapered
                            ? 0.5 * (s.width + s.tip_width)
                            : s.width;
  const int p1 = geo::addPoint(0, 0, 0, h),
            p2 = geo::addPoint(s.length, y_tip0, 0, h),
            p3 = geo::addPoint(s.length, y_tip1, 0, h),
            p4 = geo::addPoint(0, s.width, 0, h);
  // bottom and top both run from the clamp to the tip
  const int bottom = geo::addLine(p1, p2), tip = geo::addLine(p2, p3),
            top = geo::addLine(p4, p3), clamp = geo::addLine(p1, p4);
  std::vector<int> loops = {geo::addCurveLoop({bottom, tip, -top, -clamp})};
  if (s.kind == FilmShape::Kind::Hole)
  {
    const auto [xc, yc] = s.hole_centre;
    const double r = s.hole_radius, hh = 0.5 * h;
    const int c = geo::addPoint(xc, yc, 0, hh);
    std::array<int, 4> q;
    for (int k = 0; k < 4; ++k)
      q[k] = geo::addPoint(xc + r * std::cos(0.5 * M_PI * k),
                           yc + r * std::sin(0.5 * M_PI * k), 0, hh);
    std::vector<int> arcs;
    for (int k = 0; k < 4; ++k)
      arcs.push_back(geo::addCircleArc(q[k], c, q[(k + 1) % 4]));
    loops.push_back(geo::addCurveLoop(arcs));
  }
  const int surface = geo::addPlaneSurface(loops);
  if (s.kind != FilmShape::Kind::Hole)
  {
    // structured: nx divisions along x, graded towards the clamp
    const double r
        = nx > 1 ? std::pow(o.grading, 1.0 / static_cast<double>(nx - 1)) : 1.0;
    geo::mesh::setTransfiniteCurve(bottom, nx + 1, "Progression", r);
    geo::mesh::setTransfiniteCurve(top, nx + 1, "Progression", r);
    geo::mesh::setTransfiniteCurve(tip, ny + 1);
    geo::mesh::setTransfiniteCurve(clamp, ny + 1);
    geo::mesh::setTransfiniteSurface(surface, "Alternate");
  }
  if (o.cell == CellShape::Quadrilateral)
    geo::mesh::setRecombine(2, surface);
  geo::synchronize();
  // gmsh 4.8.4: Mesh.Algorithm 8 crashes; 6 (Frontal-Delaunay) recombines
  gmsh::option::setNumber("Mesh.Algorithm", 6);
  gmsh::model::mesh::generate(2);
  FilmMesh m = extract("film mesh");
  if (out)
  {
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::write(out->string());
  }
  return m;
}

FilmMesh read_film_mesh(const std::filesystem::path& file)
{
  LCEFSI_CHECK(std::filesystem::is_regular_file(file),
               "{}: no such mesh file; allowed: an existing gmsh .msh file",
               file.string());
  start_gmsh();
  const ClearedModel cleared;
  // gmsh throws what it likes: any of it becomes the user's message
  std::exception_ptr failure;
  try
  {
    gmsh::open(file.string());
  }
  catch (...)
  {
    failure = std::current_exception();
  }
  if (failure)
    throw Error(fmt::format("{}: gmsh cannot read it ({}); allowed: a gmsh "
                            ".msh file",
                            file.string(), what(failure)));
  return extract(file.string());
}

} // namespace lcefsi::plate

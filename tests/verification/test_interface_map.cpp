// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [coupling] The interface map between the plate and the fluid grid: the
// fluid's work over the face-centre motion its grid performs is the
// plate's (to round-off),
// the face loads of a uniform pressure converge to the plate's consistent
// pressure load at second order, and the node displacements are the
// plate's w there; spline and FE plates, 3-D and 2-D (span) surfaces, on 1
// and 2 ranks.
#include "../common/plate_helpers.h"
#include "common/error.h"
#include "coupling/InterfaceMap.h"
#include "fluid/Grid.h"
#include "fluid/generators.h"
#include "plate/FePlate.h"
#include "plate/SplinePlate.h"
#include "plate/film_mesh.h"

#include <cmath>
#include <gtest/gtest.h>
#include <memory>
#include <random>

using namespace lcefsi;

namespace
{
/// Wall's flap as a plate: 4 cm x 1 cm x 0.6 mm (the numbers do not matter)
const plate::PlateGeometry flap{0.04, 0.01, 6e-4, 100.0, 2.5e5, 0.35, 0.0};

std::unique_ptr<plate::Plate> make(bool fe)
{
  if (!fe)
    return std::make_unique<plate::SplinePlate>(flap, std::array<int, 2>{8, 4});
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  plate::FilmMesh mesh;
  if (rank == 0)
  {
    plate::FilmShape s;
    s.length = flap.length;
    s.width = flap.width;
    plate::FilmMeshOptions o;
    o.divisions = {8, 2};
    mesh = plate::generate_film_mesh(s, o);
  }
  return std::make_unique<plate::FePlate>(
      MPI_COMM_WORLD, flap, mesh, plate::FePlateOptions{2, 0.0}, "test mesh");
}

/// A box grid whose surface k = 1 (z = 0) is the film, n cells along its
/// length and (3-D) n / 4 across, or one cell across (the span of 2-D)
struct GridSurface
{
  coupling::InterfaceSurface surface;
  fluid::NodeFunction nodes;
  double dx = 0.0, dy = 0.0;
};

GridSurface setup(int n, bool span)
{
  GridSurface s;
  fluid::BoxGridParameters b;
  const int m = span ? 1 : std::max(1, n / 4);
  b.cells = {n, m, 2};
  b.origin = {0.1, -0.2, -0.01}; // the film's corner (0.1, -0.2, 0)
  b.length = {flap.length, flap.width, 0.02};
  s.nodes = fluid::box_nodes(b);
  s.surface.direction = 2;
  s.surface.index = 1;
  s.surface.range = {{{0, n}, {0, m}}};
  s.surface.origin = {0.1, -0.2, 0.0};
  s.surface.span = span;
  s.dx = flap.length / n;
  s.dy = flap.width / m;
  return s;
}

double vec_dot(Vec a, Vec b)
{
  PetscScalar s;
  VecDot(a, b, &s);
  return s;
}

class InterfaceMapTest : public ::testing::TestWithParam<std::tuple<bool, bool>>
{
};

std::string name(const ::testing::TestParamInfo<std::tuple<bool, bool>>& i)
{
  return std::string(std::get<0>(i.param) ? "Fe" : "Spline")
         + (std::get<1>(i.param) ? "Span" : "Surface");
}
} // namespace

// The fluid's work over the motion it performs is the plate's: on a grid
// stretched along the film (and across it in 3-D) and deflected by a bent
// plate w0, a further plate motion dw moves the fluid's face centres
// (fluid::Grid, the mean of a face's corners) by dx_f; for random face
// forces F, F . dx_f (the work the gas does, as the fluid's grid moves)
// equals (H_f^T F) . dw (the work the film receives) to round-off. The
// face centres come from the fluid's own grid, not from the map.
TEST_P(InterfaceMapTest, FaceCentreWorkIsThePlates)
{
  const auto [fe, span] = GetParam();
  auto plate = make(fe);
  const int n = 16, m = span ? 1 : 4;
  GridSurface s = setup(n, span);
  // stretched: x = L (t + 0.6 sin(2 pi t) / (2 pi)), the same across
  const fluid::NodeFunction flat = s.nodes;
  auto stretch = [](double t)
  { return t + 0.6 * std::sin(2.0 * M_PI * t) / (2.0 * M_PI); };
  s.nodes = [=](std::int64_t i, std::int64_t j, std::int64_t k)
  {
    fluid::Vec3 x = flat(i, j, k);
    x[0] = 0.1 + flap.length * stretch(double(i) / n);
    if (!span)
      x[1] = -0.2 + flap.width * stretch(double(j) / m);
    return x;
  };
  const coupling::InterfaceMap map(*plate, s.surface, s.nodes);
  // w0: the static deflection under a uniform pressure, 2 mm at the tip;
  // dw: a different shape, 0.5 mm
  dolfinx::la::petsc::Vector f(plate->create_vector().release(), false);
  plate->pressure_load([](plate::Point) { return 1.0; }, f.vec());
  auto w0 = test::solve_static(*plate, f.vec());
  plate->pressure_load([](plate::Point p) { return std::cos(150.0 * p[0]); },
                       f.vec());
  auto dw = test::solve_static(*plate, f.vec());
  const plate::Point tip = {flap.length, 0.5 * flap.width};
  VecScale(w0.vec(), 2e-3 / std::abs(plate->evaluate(w0.vec(), tip)));
  VecScale(dw.vec(), 5e-4 / std::abs(plate->evaluate(dw.vec(), tip)));
  dolfinx::la::petsc::Vector w1(plate->create_vector().release(), false);
  VecWAXPY(w1.vec(), 1.0, w0.vec(), dw.vec());
  // the grid's interface nodes moved by H_n w, the others where they were
  auto moved = [&](Vec w)
  {
    const Eigen::VectorXd d = map.node_displacements(w);
    return [&map, d, nodes = s.nodes](std::int64_t i, std::int64_t j,
                                      std::int64_t k)
    {
      fluid::Vec3 x = nodes(i, j, k);
      if (k == 1 && i <= 16)
        x[2] += map.motion(d)(x, i, j, k)[2];
      return x;
    };
  };
  fluid::Grid grid(MPI_COMM_WORLD, {n, m, 2}, {false, false, false},
                   moved(w0.vec()));
  std::vector<fluid::Vec3> before;
  const auto& o = grid.owned();
  auto each_face = [&](auto&& visit)
  {
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
        if (o.contains(i, j, 1))
          visit(i, j);
  };
  each_face([&](std::int32_t i, std::int32_t j)
            { before.push_back(grid.face_centre(2, i, j, 1)); });
  grid.move(moved(w1.vec()));
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd force(map.faces());
  for (auto& x : force)
    x = u(gen);
  double fluid_work = 0.0, scale = 0.0;
  std::size_t at = 0;
  each_face(
      [&](std::int32_t i, std::int32_t j)
      {
        const double dz = grid.face_centre(2, i, j, 1)[2] - before[at++][2];
        const double fz = force[map.face_row({i, j, 1})];
        fluid_work += fz * dz;
        scale += std::abs(fz * dz);
      });
  MPI_Allreduce(MPI_IN_PLACE, &fluid_work, 1, MPI_DOUBLE, MPI_SUM,
                MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &scale, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  dolfinx::la::petsc::Vector load(plate->create_vector().release(), false);
  map.plate_load(force, load.vec());
  const double plate_work = vec_dot(load.vec(), dw.vec());
  ASSERT_GT(scale, 0.0);
  // the face centre's position is a sum of four node positions of about
  // 0.1 m moved by 1e-3 m: round-off of 1e-16 x 0.1 m on a motion of 5e-4
  // m, 1e-12 of the work
  EXPECT_NEAR(fluid_work, plate_work, 1e-11 * scale)
      << "fluid " << fluid_work << " J, plate " << plate_work << " J";
  // and the map's face values are that motion, face by face
  const Eigen::VectorXd hdw = map.face_values(dw.vec());
  at = 0;
  each_face(
      [&](std::int32_t i, std::int32_t j)
      {
        const double dz = grid.face_centre(2, i, j, 1)[2] - before[at++][2];
        EXPECT_NEAR(dz, hdw[map.face_row({i, j, 1})], 1e-14)
            << "face (" << i << ", " << j << ")";
      });
}

// A uniform pressure p on the faces, F_i = p A_i: H_f^T F (H_f the mean of
// a face's corner values) is the trapezoidal rule for int p phi dA, the
// plate's consistent pressure load, so the difference falls at second order
// in the face size.
TEST_P(InterfaceMapTest, UniformPressureLoadConvergesAtSecondOrder)
{
  const auto [fe, span] = GetParam();
  auto plate = make(fe);
  const double p = 2.0; // Pa
  dolfinx::la::petsc::Vector exact(plate->create_vector().release(), false);
  plate->pressure_load([p](plate::Point) { return p; }, exact.vec());
  PetscReal norm_exact;
  VecNorm(exact.vec(), NORM_2, &norm_exact);
  std::vector<double> error;
  for (int n : {8, 16, 32, 64})
  {
    const GridSurface s = setup(n, span);
    const coupling::InterfaceMap map(*plate, s.surface, s.nodes);
    const Eigen::VectorXd force
        = Eigen::VectorXd::Constant(map.faces(), p * s.dx * s.dy);
    dolfinx::la::petsc::Vector f(plate->create_vector().release(), false);
    map.plate_load(force, f.vec());
    VecAXPY(f.vec(), -1.0, exact.vec());
    PetscReal e;
    VecNorm(f.vec(), NORM_2, &e);
    error.push_back(e / norm_exact);
  }
  for (std::size_t k = 1; k < error.size(); ++k)
  {
    const double order = std::log2(error[k - 1] / error[k]);
    EXPECT_GT(order, 1.8) << "faces doubled to step " << k << ": error "
                          << error[k - 1] << " -> " << error[k];
  }
  // the FE plate's P2 pieces with kinks between triangles: 2.3 % at 64 faces
  // (the spline's 0.15 %)
  EXPECT_LT(error.back(), 3e-2);
}

// d_n = H_n w is w at the nodes (3-D), or its mean across the width (2-D),
// for a bent plate (the static deflection under a uniform pressure).
TEST_P(InterfaceMapTest, NodeDisplacementsAreThePlatesDeflection)
{
  const auto [fe, span] = GetParam();
  auto plate = make(fe);
  dolfinx::la::petsc::Vector f(plate->create_vector().release(), false);
  plate->pressure_load([](plate::Point) { return 1.0; }, f.vec());
  auto w = test::solve_static(*plate, f.vec());
  const GridSurface s = setup(16, span);
  const coupling::InterfaceMap map(*plate, s.surface, s.nodes);
  const Eigen::VectorXd d = map.node_displacements(w.vec());
  const double tip
      = std::abs(plate->evaluate(w.vec(), {flap.length, 0.5 * flap.width}));
  ASSERT_GT(tip, 0.0);
  const int m = span ? 1 : 4;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= 16; ++i)
    {
      const plate::Point pt = {i * s.dx, j * s.dy};
      double expected = 0.0;
      if (!span)
        expected = plate->evaluate(w.vec(), pt);
      else
      {
        const int q = 400; // midpoint rule across the width
        for (int k = 0; k < q; ++k)
          expected
              += plate->evaluate(w.vec(), {pt[0], (k + 0.5) * flap.width / q})
                 / q;
      }
      // the tolerance of the width mean (InterfaceMap::width_parts)
      const double got = d[map.node_row(i, j, 1)];
      EXPECT_NEAR(got, expected, (span ? 1e-5 : 1e-12) * tip)
          << "node (" << i << ", " << j << ")";
      // the motion handed to the mover: along z, the node's own value
      const auto u = map.motion(d)(s.nodes(i, j, 1), i, j, 1);
      EXPECT_EQ(u[0], 0.0);
      EXPECT_EQ(u[2], got);
    }
}

INSTANTIATE_TEST_SUITE_P(Coupling, InterfaceMapTest,
                         ::testing::Combine(::testing::Bool(),
                                            ::testing::Bool()),
                         name);

// A node off the film is refused, naming it.
TEST(CouplingInterfaceMap, NodeOffTheFilmIsRefused)
{
  auto plate = make(false);
  GridSurface s = setup(8, true);
  s.surface.origin[0] = 0.105; // the film starts 5 mm into the grid surface
  try
  {
    const coupling::InterfaceMap map(*plate, s.surface, s.nodes);
    FAIL() << "accepted a surface longer than the film";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("off the film"), std::string::npos)
        << e.what();
  }
}

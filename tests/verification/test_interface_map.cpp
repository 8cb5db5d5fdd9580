// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [coupling] The interface map between the plate and the fluid grid: the
// fluid's virtual work on any plate motion is the plate's (to round-off),
// the face loads of a uniform pressure converge to the plate's consistent
// pressure load at second order, and the node displacements are the
// plate's w there; spline and FE plates, 3-D and 2-D (span) surfaces, on 1
// and 2 ranks.
#include "../common/plate_helpers.h"
#include "common/error.h"
#include "coupling/InterfaceMap.h"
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

// F . (H_f dw) = (H_f^T F) . dw for random F and dw: the load handed to the
// plate does the fluid's work on every plate motion.
TEST_P(InterfaceMapTest, FluidVirtualWorkIsThePlates)
{
  const auto [fe, span] = GetParam();
  auto plate = make(fe);
  const GridSurface s = setup(16, span);
  const coupling::InterfaceMap map(*plate, s.surface, s.nodes);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd force(map.faces());
  for (auto& x : force)
    x = u(gen);
  dolfinx::la::petsc::Vector dw(plate->create_vector().release(), false);
  dolfinx::la::petsc::Vector f(plate->create_vector().release(), false);
  // a motion that is the same whatever the layout: w = sin of the row
  PetscInt lo, hi;
  VecGetOwnershipRange(dw.vec(), &lo, &hi);
  for (PetscInt r = lo; r < hi; ++r)
    VecSetValue(dw.vec(), r, 1e-3 * std::sin(0.7 * r + 0.3), INSERT_VALUES);
  VecAssemblyBegin(dw.vec());
  VecAssemblyEnd(dw.vec());
  map.plate_load(force, f.vec());
  const Eigen::VectorXd hw = map.face_values(dw.vec());
  const double fluid_work = force.dot(hw);
  const double plate_work = vec_dot(f.vec(), dw.vec());
  const double scale = force.cwiseAbs().dot(hw.cwiseAbs());
  EXPECT_NEAR(fluid_work, plate_work, 1e-14 * scale)
      << "fluid " << fluid_work << " J, plate " << plate_work << " J";
}

// A uniform pressure p on the faces, F_i = p A_i: H_f^T F is the midpoint
// rule for int p phi dA, the plate's consistent pressure load, so the
// difference falls at second order in the face size.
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

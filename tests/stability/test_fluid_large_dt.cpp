// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [fluid] Hard cases: the cylinder at Re = 1000 with a physical CFL above 10
// stays bounded; a diverging pseudo-iteration stops while it can name its
// worst cell.
#include "common/error.h"
#include "fluid/FluidSolver.h"
#include "fluid/generators.h"

#include <cmath>
#include <gtest/gtest.h>
#include <memory>
#include <string>

using namespace lcefsi;
using namespace lcefsi::fluid;

// O-grid 64 x 48 around D = 1 (first radial cell 0.037 D), U = 1,
// nu = 1e-3, dt = 0.5: U dt / h = 13 at the wall. BDF2 is A-stable and
// the sub-iterations are implicit: the state must stay finite and bounded
// (|u| below 3 U, the potential-flow peak being 2 U) for 30 steps, whether
// or not every step meets its tolerance.
TEST(StabilityFluid, CylinderAtRe1000WithPhysicalCflAbove10)
{
  OGridParameters g;
  g.cells = {64, 1, 48};
  g.radius = 0.5;
  g.outer_radius = 15.0;
  g.span = 0.1;
  auto grid = std::make_shared<Grid>(MPI_COMM_WORLD, g.cells,
                                     std::array<bool, 3>{true, false, false},
                                     o_grid_nodes(g));
  const double h = grid->centre(0, 0, 1)[0] - grid->centre(0, 0, 0)[0];
  const double dt = 0.5;
  std::printf("physical CFL at the wall: U dt / h = %.1f\n", dt / std::abs(h));
  ASSERT_GT(dt / std::abs(h), 10.0);
  FluidParameters p;
  p.density = 1.0;
  p.viscosity = 1e-3;
  p.beta = 4.0;
  p.cfl = 10.0;
  using B = BoundaryType;
  p.boundary[0].type = p.boundary[1].type = B::Periodic;
  p.boundary[2].type = p.boundary[3].type = B::Symmetry;
  p.boundary[4].type = B::Wall;
  p.boundary[5].type = B::Farfield;
  p.boundary[5].velocity = {1.0, 0.0, 0.0};
  p.initial_velocity = {1.0, 0.0, 0.2};
  FluidSolver s(grid, p);
  DualTimeParameters dp;
  dp.rtol = 1e-3;
  dp.max_subiterations = 30;
  s.start_unsteady(0.0);
  int converged = 0;
  double umax = 0.0;
  for (int n = 0; n < 30; ++n)
  {
    converged += s.advance(dt, dp).converged ? 1 : 0;
    const Box& o = grid->owned();
    double m = 0.0;
    for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
      {
        const auto q = s.cell_state(i, 0, k);
        ASSERT_TRUE(q.allFinite()) << "step " << n + 1;
        m = std::max(m, q.tail<3>().norm());
      }
    MPI_Allreduce(&m, &umax, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    ASSERT_LT(umax, 3.0) << "step " << n + 1;
  }
  std::printf("30 steps of dt = %.2f: max |u| %.3f, %d steps met the "
              "tolerance\n",
              dt, umax, converged);
}

// A pseudo-time CFL far beyond what the factored scheme tolerates (1e5 on
// the 32^2 cavity at Re 100; it converges at 1e3): the iteration diverges.
// It must stop while the residual is still finite, so that the worst cell
// it names is where the divergence grows, not the first of a field of NaN.
TEST(StabilityFluid, DivergingIterationStopsWhileFinite)
{
  BoxGridParameters g;
  g.cells = {32, 1, 32};
  g.length = {1.0, 0.1, 1.0};
  auto grid = std::make_shared<Grid>(MPI_COMM_WORLD, g.cells,
                                     std::array<bool, 3>{false, false, false},
                                     box_nodes(g));
  FluidParameters p;
  p.viscosity = 1.0 / 100.0;
  p.beta = 1.0;
  p.cfl = 1e5;
  p.rtol = 1e-8;
  p.max_iterations = 20000;
  for (auto& b : p.boundary)
    b.type = BoundaryType::Wall;
  p.boundary[2].type = p.boundary[3].type = BoundaryType::Symmetry;
  p.boundary[5].velocity = {1.0, 0.0, 0.0};
  FluidSolver s(grid, p);
  try
  {
    s.solve_steady();
    FAIL() << "the iteration at CFL 1e5 converged";
  }
  catch (const Divergence& e)
  {
    const std::string what = e.what();
    std::printf("%s\n", what.c_str());
    EXPECT_NE(what.find("grew to"), std::string::npos) << what;
    EXPECT_NE(what.find("worst cell"), std::string::npos) << what;
    EXPECT_EQ(what.find("non-finite"), std::string::npos) << what;
  }
}

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [fluid] Steady flows: plane Poiseuille flow exactly and at second order.
#include "../common/ConvergenceTable.h"
#include "fluid/FluidSolver.h"
#include "fluid/generators.h"

#include <cmath>
#include <gtest/gtest.h>
#include <memory>

using namespace lcefsi;
using namespace lcefsi::fluid;

namespace
{
// Channel 0 <= x <= L, 0 <= z <= H (2-D: one cell across the span y):
// u = 4 U z (H - z) / H^2, p / rho = 8 nu U (L - x) / H^2.
constexpr double L = 2.0, H = 1.0, U = 1.0, nu = 0.1;

double u_exact(const Vec3& x)
{
  return 4 * U * x[2] * (H - x[2]) / (H * H);
}
double p_exact(const Vec3& x)
{
  return 8 * nu * U * (L - x[0]) / (H * H);
}

struct Channel
{
  std::shared_ptr<Grid> grid;
  std::unique_ptr<FluidSolver> solver;
};

Channel channel(int nx, int nz, double clustering)
{
  BoxGridParameters g;
  g.cells = {nx, 1, nz};
  g.length = {L, 0.1, H};
  g.clustering = {0.0, 0.0, clustering};
  Channel c;
  c.grid = std::make_shared<Grid>(MPI_COMM_WORLD, g.cells,
                                  std::array<bool, 3>{false, false, false},
                                  box_nodes(g));
  FluidParameters p;
  p.density = 1.0;
  p.viscosity = nu;
  p.beta = 5.0;
  p.cfl = 5.0;
  p.rtol = 1e-12;
  p.atol = 1e-13;
  p.max_iterations = 20000;
  using B = BoundaryType;
  p.boundary[0].type = B::Inflow;
  p.boundary[0].profile = [](const Vec3& x) -> Vec3 {
    return {u_exact(x), 0, 0};
  };
  p.boundary[1].type = B::Outflow;
  p.boundary[1].pressure = 0.0;
  p.boundary[2].type = p.boundary[3].type = B::Symmetry;
  p.boundary[4].type = p.boundary[5].type = B::Wall;
  c.solver = std::make_unique<FluidSolver>(c.grid, p);
  return c;
}

/// Max errors (u, p) over owned cells, all ranks.
std::array<double, 2> errors(const FluidSolver& s)
{
  const Grid& g = s.grid();
  const Box& o = g.owned();
  std::array<double, 2> e{0, 0};
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
      {
        const auto q = s.cell_state(i, j, k);
        const Vec3& x = g.centre(i, j, k);
        e[0] = std::max({e[0], std::abs(q[1] - u_exact(x)), std::abs(q[2]),
                         std::abs(q[3])});
        e[1] = std::max(e[1], std::abs(q[0] - p_exact(x)));
      }
  std::array<double, 2> all;
  MPI_Allreduce(e.data(), all.data(), 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return all;
}
} // namespace

TEST(FluidPoiseuille, ExactParabolaIsADiscreteSteadyState)
{
  // On a uniform grid the scheme holds the parabola and the linear pressure
  // exactly: central viscous differences and the quadratic wall ghost are
  // exact for quadratics, MUSCL is exact for linear data.
  auto c = channel(8, 8, 0.0);
  c.solver->set(
      [](const Vec3& x) -> std::array<double, 4> {
        return {p_exact(x), u_exact(x), 0.0, 0.0};
      });
  const auto norms = c.solver->residual_norms(c.solver->residual());
  std::printf("exact Poiseuille state: residual norms %.2e %.2e %.2e %.2e\n",
              norms[0], norms[1], norms[2], norms[3]);
  for (double n : norms)
    EXPECT_LT(n, 1e-12);
}

TEST(FluidPoiseuille, ConvergesToTheExactParabolaFromRest)
{
  auto c = channel(16, 12, 0.0);
  const auto r = c.solver->solve_steady();
  const auto e = errors(*c.solver);
  std::printf("Poiseuille from rest: %d iterations, converged %d, max error "
              "u %.2e, p %.2e, %.2f s\n",
              r.iterations, r.converged, e[0], e[1], r.wall_time_s);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(e[0], 1e-9);
  EXPECT_LT(e[1], 1e-9);
}

TEST(FluidPoiseuille, SecondOrderOnAStretchedGrid)
{
  // Clustered towards the walls (tanh, delta = 1.5): the centre value of a
  // non-uniform grid is no longer exact; the error must fall at order 2.
  test::ConvergenceTable t("Poiseuille on a stretched grid, max |u - u_exact|");
  for (int n : {16, 32, 64})
  {
    auto c = channel(4, n, 1.5);
    const auto r = c.solver->solve_steady();
    ASSERT_TRUE(r.converged) << n;
    t.add(n, errors(*c.solver)[0]);
  }
  t.print();
  EXPECT_GT(t.fitted_order(), 1.8);
}

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [fluid] FAS multigrid around the AF-ADI iteration (docs/theory.md,
// "Multigrid"): the work to converge does not grow with the grid, and the
// converged answer is the single-grid one, on any number of ranks.
#include "fluid/FluidSolver.h"
#include "fluid/generators.h"

#include <cmath>
#include <gtest/gtest.h>
#include <memory>

using namespace lcefsi;
using namespace lcefsi::fluid;

namespace
{
struct Cavity
{
  SteadyResult result;
  int levels = 1;
  std::vector<double> field; ///< gathered (p, u) on rank 0
};

/// Unit lid-driven cavity at Re 100 in the x-z plane (the set-up of
/// test_fluid_cavity.cpp, unlimited MUSCL), solved to a residual drop rtol;
/// `cube`: the unit cube, walls on all six faces, n cells each way
Cavity cavity(MPI_Comm comm, int n, PseudoSolver solver, double rtol,
              bool cube = false)
{
  BoxGridParameters g;
  g.cells = {n, cube ? n : 1, n};
  g.length = {1.0, cube ? 1.0 : 0.1, 1.0};
  auto grid = std::make_shared<Grid>(
      comm, g.cells, std::array<bool, 3>{false, false, false}, box_nodes(g));
  FluidParameters p;
  p.viscosity = 1.0 / 100.0;
  p.beta = 4.0;
  p.cfl = 10.0;
  p.rtol = rtol;
  p.atol = 0.0;
  p.max_iterations = 20000;
  p.solver = solver;
  // the kappa = 1/3 scheme without a limiter: van Albada's limiter, switching
  // near the walls, holds the multigrid cycle at a residual drop of 1e-3 to
  // 1e-6 (docs/theory.md, "Multigrid")
  p.reconstruction = ac::Reconstruction::Unlimited;
  for (auto& b : p.boundary)
    b.type = BoundaryType::Wall;
  if (!cube)
    p.boundary[2].type = p.boundary[3].type = BoundaryType::Symmetry;
  p.boundary[5].velocity = {1.0, 0.0, 0.0};
  FluidSolver s(grid, p);
  Cavity c;
  c.result = s.solve_steady();
  c.levels = s.levels();
  c.field = s.gather();
  return c;
}

double max_difference(const std::vector<double>& a,
                      const std::vector<double>& b)
{
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}
/// Multigrid work units to a drop of 1e-8 on each grid (every run
/// converged, with at least 4 levels); each grid's growth over the last at
/// most 1.3
void expect_work_does_not_grow(std::initializer_list<int> grids, bool cube)
{
  std::vector<double> work;
  for (int n : grids)
  {
    const auto c
        = cavity(MPI_COMM_WORLD, n, PseudoSolver::Multigrid, 1e-8, cube);
    ASSERT_TRUE(c.result.converged) << n;
    std::printf("multigrid %s Re 100, %d^%d, %d levels: %d cycles, %.1f "
                "work units, %.2f s\n",
                cube ? "cube cavity" : "cavity", n, cube ? 3 : 2, c.levels,
                c.result.iterations, c.result.work_units, c.result.wall_time_s);
    EXPECT_GE(c.levels, 4) << n;
    work.push_back(c.result.work_units);
  }
  for (std::size_t i = 1; i < work.size(); ++i)
    EXPECT_LE(work[i] / work[i - 1], 1.3) << i;
}
/// The cavity on 32^2 cells to a drop of 1e-11 with `solver` and with AF-ADI
/// alone: the fields agree to the residual left (1e-7 of the lid speed),
/// not to the discretisation error (which is 1e-3 here)
void expect_same_answer_as_af_adi(PseudoSolver solver, const char* name)
{
  const auto m = cavity(MPI_COMM_WORLD, 32, solver, 1e-11);
  const auto a = cavity(MPI_COMM_WORLD, 32, PseudoSolver::AfAdi, 1e-11);
  ASSERT_TRUE(m.result.converged && a.result.converged);
  std::printf("%s: %d iterations, %.0f work units; AF-ADI %d iterations\n",
              name, m.result.iterations, m.result.work_units,
              a.result.iterations);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
  {
    const double d = max_difference(m.field, a.field);
    std::printf("max |%s - AF-ADI| = %.3e (lid speed 1)\n", name, d);
    EXPECT_LT(d, 1e-7);
  }
}

/// The cavity on n^2 cells to a drop of 1e-10 on all ranks and on one: the
/// path changes with the ranks (the AF-ADI lines are cut at their
/// boundaries), the answer, set by the fine residual alone, does not
void expect_decomposed_answer_is_serial(PseudoSolver solver, int n)
{
  const auto all = cavity(MPI_COMM_WORLD, n, solver, 1e-10);
  ASSERT_TRUE(all.result.converged);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
  {
    const auto one = cavity(MPI_COMM_SELF, n, solver, 1e-10);
    ASSERT_TRUE(one.result.converged);
    const double d = max_difference(all.field, one.field);
    std::printf("%d and %d levels: max |ranks - serial| = %.3e\n", all.levels,
                one.levels, d);
    EXPECT_LT(d, 1e-7);
  }
}
} // namespace

TEST(FluidMultigrid, CavityWorkDoesNotGrowWithTheGrid)
{
  // Work units (fine-grid AF-ADI iterations) to a drop of 1e-8 on 32^2,
  // 64^2 and 128^2: measured 184, 157, 140 (it falls: the finer grids have
  // more levels). The goal: growth of at most 1.3 a grid doubling. AF-ADI
  // alone grows 2.1 times (523 -> 1090 iterations), so the test tells the
  // two apart.
  expect_work_does_not_grow({32, 64, 128}, false);
  const auto a32 = cavity(MPI_COMM_WORLD, 32, PseudoSolver::AfAdi, 1e-8);
  const auto a64 = cavity(MPI_COMM_WORLD, 64, PseudoSolver::AfAdi, 1e-8);
  std::printf("AF-ADI alone: %.0f and %.0f iterations on 32^2 and 64^2\n",
              a32.result.work_units, a64.result.work_units);
  EXPECT_GT(a64.result.work_units / a32.result.work_units, 1.8);
}

TEST(FluidMultigrid, CubeCavityWorkDoesNotGrowWithTheGrid)
{
  // The 3-D cavity (unit cube, lid z = 1 along x, Re 100, beta 4) to a
  // drop of 1e-8: measured 389 and 269 work units on 16^3 and 32^3 (4 and 5
  // levels), falling as in 2-D. The goal: growth of at most 1.3 a grid
  // doubling. AF-ADI alone grows 1.76 times (311 -> 548 iterations; on
  // 8^3 the flow is not resolved and it needs more, 455), so the test, at
  // 1.5, tells the two apart.
  expect_work_does_not_grow({16, 32}, true);
  const auto a16 = cavity(MPI_COMM_WORLD, 16, PseudoSolver::AfAdi, 1e-8, true);
  const auto a32 = cavity(MPI_COMM_WORLD, 32, PseudoSolver::AfAdi, 1e-8, true);
  std::printf("AF-ADI alone: %.0f and %.0f iterations on 16^3 and 32^3\n",
              a16.result.work_units, a32.result.work_units);
  EXPECT_GT(a32.result.work_units / a16.result.work_units, 1.5);
}

TEST(FluidMultigrid, SameConvergedAnswerAsAfAdi)
{
  expect_same_answer_as_af_adi(PseudoSolver::Multigrid, "multigrid");
}

TEST(FluidNewtonKrylov, SameConvergedAnswerAsAfAdi)
{
  expect_same_answer_as_af_adi(PseudoSolver::NewtonKrylov, "Newton-Krylov");
}

TEST(FluidNewtonKrylov, DecomposedAnswerIsTheSerialOne)
{
  expect_decomposed_answer_is_serial(PseudoSolver::NewtonKrylov, 32);
}

TEST(FluidMultigrid, DecomposedAnswerIsTheSerialOne)
{
  // the coarse levels follow the fine decomposition
  expect_decomposed_answer_is_serial(PseudoSolver::Multigrid, 64);
}

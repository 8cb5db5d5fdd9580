// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [fluid] Lid-driven cavity against Ghia, Ghia & Shin (1982), Tables I-II
// (tests/data/ghia1982_*.csv, with their sources and flagged points).
#include "../common/csv.h"
#include "../common/fluid_solver.h"
#include "fluid/FluidSolver.h"
#include "fluid/generators.h"

#include <cmath>
#include <gtest/gtest.h>
#include <memory>

using namespace lcefsi;
using namespace lcefsi::fluid;

namespace
{
struct CavityError
{
  double u_max, v_max;
  int iterations;
  double seconds;
};

/// Unit cavity in the x-z plane, lid z = 1 moving at +1 along x, one cell
/// across the span; max |error| of the centreline profiles against Ghia.
CavityError cavity(int n, int re, double cfl, double beta,
                   const std::string& u_col, const std::string& v_col)
{
  BoxGridParameters g;
  g.cells = {n, 1, n};
  g.length = {1.0, 0.1, 1.0};
  auto grid = std::make_shared<Grid>(MPI_COMM_WORLD, g.cells,
                                     std::array<bool, 3>{false, false, false},
                                     box_nodes(g));
  FluidParameters p;
  p.density = 1.0;
  p.viscosity = 1.0 / re;
  p.beta = beta;
  p.cfl = cfl;
  p.rtol = 1e-8;
  p.max_iterations = 20000;
  for (auto& b : p.boundary)
    b.type = BoundaryType::Wall;
  p.boundary[2].type = p.boundary[3].type = BoundaryType::Symmetry;
  p.boundary[5].velocity = {1.0, 0.0, 0.0};
  FluidSolver s(grid, test::with_test_solver(p));
  const auto r = s.solve_steady();
  EXPECT_TRUE(r.converged) << "n = " << n << " Re = " << re;

  const std::string dir = LCEFSI_TEST_DATA_DIR;
  const auto tu = test::read_csv(dir + "/ghia1982_u_vertical_centerline.csv");
  const auto tv = test::read_csv(dir + "/ghia1982_v_horizontal_centerline.csv");
  // Ghia's (x, y) is our (x, z); Ghia's v is our u3.
  std::vector<Vec3> pu, pv;
  for (double y : tu.at("y"))
    pu.push_back({0.5, 0.05, y});
  for (double x : tv.at("x"))
    pv.push_back({x, 0.05, 0.5});
  const auto su = s.sample(pu), sv = s.sample(pv);
  // Points flagged in the tables' KNOWN ISSUES are skipped: Re 400 v at
  // x = 0.9063, Re 3200 u at y = 0.4531, Re 10000 u at y = 0.5.
  auto flagged = [&](const std::string& col, double at)
  {
    return (col == "v_Re400" && std::abs(at - 0.9063) < 1e-4)
           || (col == "u_Re3200" && std::abs(at - 0.4531) < 1e-4)
           || (col == "u_Re10000" && std::abs(at - 0.5) < 1e-4);
  };
  CavityError e{0.0, 0.0, r.iterations, r.wall_time_s};
  for (std::size_t i = 0; i < pu.size(); ++i)
    if (!flagged(u_col, tu.at("y")[i]))
      e.u_max = std::max(e.u_max, std::abs(su[i][1] - tu.at(u_col)[i]));
  for (std::size_t i = 0; i < pv.size(); ++i)
    if (!flagged(v_col, tv.at("x")[i]))
      e.v_max = std::max(e.v_max, std::abs(sv[i][3] - tv.at(v_col)[i]));
  return e;
}
} // namespace

TEST(FluidCavity, Re100AgainstGhia)
{
  const auto e = cavity(48, 100, 10.0, 4.0, "u_Re100", "v_Re100");
  std::printf("cavity Re 100, 48 x 48: max |u - Ghia| %.4f, max |v - Ghia| "
              "%.4f (lid speed 1), %d iterations, %.2f s\n",
              e.u_max, e.v_max, e.iterations, e.seconds);
  // Second-order upwind on 48 x 48 against Ghia's 129 x 129 multigrid
  // solution (itself ~1e-3 from grid-converged values): measured 0.0030 /
  // 0.0058; allow 0.01 of the lid speed.
  EXPECT_LT(e.u_max, 0.01);
  EXPECT_LT(e.v_max, 0.01);
}

TEST(FluidCavity, Re400AgainstGhia)
{
  // CFL 10 stalls at Re 400 (a limit cycle at a residual drop of 30);
  // CFL 3 converges: the usable CFL of the factored scheme is case-dependent.
  const auto e = cavity(48, 400, 3.0, 1.0, "u_Re400", "v_Re400");
  std::printf("cavity Re 400, 48 x 48: max |u - Ghia| %.4f, max |v - Ghia| "
              "%.4f (lid speed 1), %d iterations, %.2f s\n",
              e.u_max, e.v_max, e.iterations, e.seconds);
  // measured 0.0175 / 0.0238 at 48 x 48; allow 0.03 of the lid speed
  EXPECT_LT(e.u_max, 0.03);
  EXPECT_LT(e.v_max, 0.03);
}

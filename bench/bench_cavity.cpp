// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// Lid-driven cavity: pseudo-iterations to a residual drop, wall time and
// microseconds per cell per pseudo-iteration (residual + three ADI sweeps).
//
//   build/bench/bench_cavity N RE [CFL] [BETA] [RTOL] [MAX_IT] [3d]
// With "3d" the cavity is a cube of N^3 cells with walls on all sides.
// LCEFSI_MG="levels cycle pre post coarsest [first_order]" (e.g. "0 1 1 1 4")
// selects the FAS multigrid with those parameters instead of AF-ADI alone;
// LCEFSI_RECONSTRUCTION=unlimited|minmod|van_albada the MUSCL limiter.
#include "common/Runtime.h"
#include "fluid/FluidSolver.h"
#include "fluid/generators.h"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

using namespace lcefsi;
using namespace lcefsi::fluid;

int main(int argc, char** argv)
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 64;
  const double re = argc > 2 ? std::atof(argv[2]) : 100.0;
  const double cfl = argc > 3 ? std::atof(argv[3]) : 10.0;
  const double beta = argc > 4 ? std::atof(argv[4]) : 4.0;
  const double rtol = argc > 5 ? std::atof(argv[5]) : 1e-10;
  const int max_it = argc > 6 ? std::atoi(argv[6]) : 50000;
  const bool three_d = argc > 7 && std::string(argv[7]) == "3d";
  Runtime rt(argc, argv);
  BoxGridParameters g;
  g.cells = {n, three_d ? n : 1, n};
  g.length = {1.0, three_d ? 1.0 : 0.1, 1.0};
  auto grid = std::make_shared<Grid>(MPI_COMM_WORLD, g.cells,
                                     std::array<bool, 3>{false, false, false},
                                     box_nodes(g));
  FluidParameters p;
  p.viscosity = 1.0 / re;
  p.beta = beta;
  p.cfl = cfl;
  p.rtol = rtol;
  p.atol = 0.0;
  p.max_iterations = max_it;
  for (auto& b : p.boundary)
    b.type = BoundaryType::Wall;
  if (!three_d)
    p.boundary[2].type = p.boundary[3].type = BoundaryType::Symmetry;
  p.boundary[5].velocity = {1.0, 0.0, 0.0};
  if (const char* rec = std::getenv("LCEFSI_RECONSTRUCTION"))
    p.reconstruction
        = std::string(rec) == "unlimited"
              ? ac::Reconstruction::Unlimited
              : (std::string(rec) == "minmod" ? ac::Reconstruction::Minmod
                                              : ac::Reconstruction::VanAlbada);
  if (const char* mg = std::getenv("LCEFSI_MG"))
  {
    p.solver = PseudoSolver::Multigrid;
    int first = 1;
    std::sscanf(mg, "%d %d %d %d %d %d", &p.multigrid.levels,
                &p.multigrid.cycle, &p.multigrid.pre_smoothing,
                &p.multigrid.post_smoothing, &p.multigrid.coarsest_iterations,
                &first);
    p.multigrid.coarse_first_order = first != 0;
  }
  FluidSolver s(grid, p);
  const auto r = s.solve_steady();
  for (std::size_t i = 0; i < r.history.size();
       i += std::max<std::size_t>(1, r.history.size() / 20))
    std::printf("  it %6d  residual %.3e\n", r.history[i].first,
                r.history[i].second);
  std::printf("final residual norms (continuity, momentum x, y, z): %.3e %.3e "
              "%.3e %.3e\n",
              r.residual[0], r.residual[1], r.residual[2], r.residual[3]);
  std::printf("n %d Re %g cfl %g beta %g levels %d: %d iterations, %.1f work "
              "units, converged %d, %.2f s, %.3f us per cell-iteration\n",
              n, re, cfl, beta, s.levels(), r.iterations, r.work_units,
              r.converged, r.wall_time_s,
              1e6 * r.wall_time_s
                  / (double(grid->size()) * std::max(1, r.iterations)));
  return 0;
}

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// The cost of one mesh update against one fluid sub-iteration on the same
// grid: the O-grid of the oscillating cylinder (diameter 1 m, outer radius
// 20 D) with the cylinder displaced by 1 % of its diameter. For each grid
// size: the algebraic mover (node function plus Grid::move, i.e. metrics
// and swept volumes), ASMRM (from the algebraic grid to a node change of
// 1e-4 of the local spacing) and one AF-ADI sub-iteration of the flow
// (median of the sub-iterations of 10 time steps of the Re 10 oscillation).
// Prints a Markdown table; medians of 5 repetitions.
//
//   build/bench/bench_mesh_motion ["64x48 128x96 ..."]
#include "common/Runtime.h"
#include "common/Timer.h"
#include "fluid/FluidSolver.h"
#include "fluid/generators.h"
#include "mesh_motion/AlgebraicMover.h"
#include "mesh_motion/Asmrm.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace lcefsi;
using namespace lcefsi::fluid;

namespace
{
double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
} // namespace

int main(int argc, char** argv)
{
  Runtime rt(argc, argv);
  std::string sizes = argc > 1 ? argv[1] : "64x48 128x96 256x192";
  std::printf("| grid | cells | algebraic update [ms] | ASMRM update [ms] "
              "(iterations) | "
              "one sub-iteration [ms] | algebraic / sub-iteration | ASMRM / "
              "sub-iteration |\n|---|---|---|---|---|---|---|\n");
  std::istringstream in(sizes);
  std::string size;
  while (in >> size)
  {
    const auto x = size.find('x');
    const std::int32_t na = std::stoi(size.substr(0, x)),
                       nr = std::stoi(size.substr(x + 1));
    OGridParameters og;
    og.cells = {na, 1, nr};
    og.radius = 0.5;
    og.outer_radius = 20.0;
    og.first_spacing = 0.5 * std::numbers::pi / na;
    const std::array<bool, 3> periodic = {true, false, false};
    const mesh_motion::MovingSurface wall{2, 0, {{{0, na}, {0, 1}}}};
    auto shift = [](double a)
    {
      return [a](const Vec3&, std::int64_t, std::int64_t, std::int64_t) {
        return Vec3{a, 0.0, 0.0};
      };
    };
    const mesh_motion::AlgebraicMover alg(o_grid_nodes(og), og.cells, periodic,
                                          wall);
    auto grid = std::make_shared<Grid>(MPI_COMM_WORLD, og.cells, periodic,
                                       alg.nodes(shift(0.0)));
    std::vector<double> t_alg, t_asmrm;
    mesh_motion::AsmrmResult res;
    for (int rep = 0; rep < 5; ++rep)
    {
      Timer t;
      t.start();
      grid->move(alg.nodes(shift(0.01 * (rep + 1))));
      t.stop();
      t_alg.push_back(t.seconds());
    }
    mesh_motion::AsmrmParameters ap;
    ap.tolerance = 1e-4;
    ap.max_iterations = 5000;
    const mesh_motion::Asmrm asmrm(o_grid_nodes(og), og.cells, periodic, wall,
                                   ap);
    for (int rep = 0; rep < 3; ++rep)
    {
      Timer t;
      t.start();
      grid->move(asmrm.nodes(shift(0.01 * (rep + 1)), &res));
      t.stop();
      t_asmrm.push_back(t.seconds());
    }
    // the flow: Re 10 oscillation, 10 steps of a 40-step period
    auto g2 = std::make_shared<Grid>(MPI_COMM_WORLD, og.cells, periodic,
                                     alg.nodes(shift(0.01)));
    FluidParameters p;
    p.viscosity = 1.0 / 40.0;
    p.beta = 10.0;
    p.cfl = 30.0;
    p.reconstruction = ac::Reconstruction::Unlimited;
    p.velocity_scale = 0.01;
    p.boundary[0].type = p.boundary[1].type = BoundaryType::Periodic;
    p.boundary[2].type = p.boundary[3].type = BoundaryType::Symmetry;
    p.boundary[4].type = BoundaryType::Wall;
    p.boundary[4].moving = true;
    p.boundary[5].type = BoundaryType::Farfield;
    FluidSolver solver(g2, p);
    solver.start_unsteady(0.0);
    DualTimeParameters dp;
    dp.rtol = 1e-4;
    dp.max_subiterations = 300;
    const double dt = 2.0 * std::numbers::pi / 40.0;
    std::vector<double> t_sub;
    for (int m = 1; m <= 10; ++m)
    {
      solver.move_grid(alg.nodes(shift(0.01 * std::cos(m * dt))));
      Timer t;
      t.start();
      const StepResult r = solver.advance(dt, dp);
      t.stop();
      t_sub.push_back(t.seconds() / std::max(r.subiterations, 1));
    }
    const double a = 1e3 * median(t_alg), b = 1e3 * median(t_asmrm),
                 c = 1e3 * median(t_sub);
    std::printf("| %d x %d | %lld | %.2f | %.1f (%d) | %.2f | %.2f | %.0f |\n",
                na, nr, static_cast<long long>(grid->size()), a, b,
                res.iterations, c, a / c, b / c);
    std::fflush(stdout);
  }
  return 0;
}

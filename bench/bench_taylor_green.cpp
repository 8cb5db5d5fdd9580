// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// What accuracy costs in time, unsteady: the Taylor-Green vortex (periodic
// box 2 pi x 2 pi, nu = 0.25, to t = 1) for sub-iteration tolerances and
// time steps: the RMS velocity error that the time step and the
// sub-iterations add, against a reference on the same grid (dt = 0.0125,
// drop 1e-9), beside the total error against the exact decay (which the
// spatial error dominates); sub-iterations per step and wall time. Prints a
// Markdown table and CSV rows (prefix "csv,") for scripts/plot_error_cost.py.
//
//   build/bench/bench_taylor_green [N] [BETA] [CFL] [extrapolate]
#include "common/Runtime.h"
#include "common/Timer.h"
#include "fluid/FluidSolver.h"
#include "fluid/generators.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

using namespace lcefsi;
using namespace lcefsi::fluid;

namespace
{
std::array<double, 4> exact(const Vec3& x, double nu, double t)
{
  const double f = std::exp(-2.0 * nu * t);
  return {-0.25 * (std::cos(2 * x[0]) + std::cos(2 * x[2])) * f * f,
          -std::cos(x[0]) * std::sin(x[2]) * f, 0.0,
          std::sin(x[0]) * std::cos(x[2]) * f};
}
} // namespace

int main(int argc, char** argv)
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 32;
  const double beta = argc > 2 ? std::atof(argv[2]) : 16.0;
  const double cfl = argc > 3 ? std::atof(argv[3]) : 10.0;
  const bool extrapolate = argc > 4 && std::string(argv[4]) == "extrapolate";
  Runtime rt(argc, argv);
  const double nu = 0.25, end = 1.0, two_pi = 2.0 * std::numbers::pi;
  BoxGridParameters g;
  g.cells = {n, 1, n};
  g.length = {two_pi, 0.1, two_pi};
  auto grid = std::make_shared<Grid>(MPI_COMM_WORLD, g.cells,
                                     std::array<bool, 3>{true, false, true},
                                     box_nodes(g));
  std::printf("Taylor-Green %d^2, nu %.3g, beta %.3g, CFL %.3g, to t = %.3g\n",
              n, nu, beta, cfl, end);
  std::vector<ac::State> ref;
  std::printf("| dt | drop | sub-iterations a step | ms a step | wall [s] | "
              "error u (time + iterations) | error u (exact) |\n"
              "|---|---|---|---|---|---|---|\n");
  std::vector<std::pair<double, double>> settings = {{0.0125, 1e-9}};
  for (double dt : {0.2, 0.1, 0.05, 0.025})
    for (double rtol : {1e-1, 1e-2, 1e-3, 1e-4, 1e-6})
      settings.emplace_back(dt, rtol);
  for (auto [dt, rtol] : settings)
  {
    FluidParameters p;
    p.viscosity = nu;
    p.beta = beta;
    p.cfl = cfl;
    using B = BoundaryType;
    p.boundary[0].type = p.boundary[1].type = B::Periodic;
    p.boundary[4].type = p.boundary[5].type = B::Periodic;
    p.boundary[2].type = p.boundary[3].type = B::Symmetry;
    FluidSolver s(grid, p);
    s.set([nu](const Vec3& x) { return exact(x, nu, 0.0); });
    DualTimeParameters dp;
    dp.rtol = rtol;
    dp.atol = 1e-12;
    dp.max_subiterations = 5000;
    dp.extrapolate = extrapolate && rtol > 1e-9;
    const int steps = static_cast<int>(std::lround(end / dt));
    Timer t;
    t.start();
    s.start_unsteady(0.0);
    long subits = 0;
    for (int m = 0; m < steps; ++m)
      subits += s.advance(dt, dp).subiterations;
    t.stop();
    const Box& o = grid->owned();
    const bool is_ref = ref.empty();
    double e[3] = {0, 0, 0}, a[3];
    std::size_t m = 0;
    for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i, ++m)
      {
        const auto q = s.cell_state(i, 0, k);
        const auto x = exact(grid->centre(i, 0, k), nu, s.time());
        e[0] += std::pow(q[1] - x[1], 2) + std::pow(q[3] - x[3], 2);
        if (is_ref)
          ref.push_back(q);
        else
          e[1] += (q.tail<3>() - ref[m].tail<3>()).squaredNorm();
        e[2] += 1.0;
      }
    MPI_Allreduce(e, a, 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    const double err = std::sqrt(a[0] / a[2]), err_t = std::sqrt(a[1] / a[2]);
    std::printf("| %g | %.0e | %.1f | %.2f | %.3f | %s | %.3e |\n", dt, rtol,
                double(subits) / steps, 1e3 * t.seconds() / steps, t.seconds(),
                is_ref ? "reference" : fmt::format("{:.3e}", err_t).c_str(),
                err);
    if (!is_ref)
      std::printf("csv,%g,%g,%g,%g,%g,%g\n", dt, rtol, double(subits) / steps,
                  t.seconds(), err_t, err);
  }
  return 0;
}

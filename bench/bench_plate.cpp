// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// Accuracy against cost for the cubic B-spline plate: square cantilever
// (nu = 0.3) at N x N = 8 .. 64. Prints, per resolution: unknowns, assembly
// time, Newmark set-up (LU) and step time (median of repeats), SLEPc time for
// five modes, and the relative error of lambda_1..5 against the converged
// values (tests/data/square_cantilever_plate.csv).
//
//   build/bench/bench_plate [--repeats 5] [--steps 200]
#include "common/Runtime.h"
#include "plate/SplinePlate.h"
#include "plate/modes.h"
#include "time/Newmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace lcefsi;
using clk = std::chrono::steady_clock;

namespace
{
double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double since(clk::time_point t0)
{
  return std::chrono::duration<double>(clk::now() - t0).count();
}
} // namespace

int main(int argc, char** argv)
{
  int repeats = 5, steps = 200;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--repeats"))
      repeats = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--steps"))
      steps = std::atoi(argv[i + 1]);
  }
  Runtime rt(argc, argv);
  // Converged values: C0-IP P3 and HHJ agreeing (tests/data).
  const double ref[5] = {3.4710, 8.5061, 21.284, 27.199, 30.954};
  const plate::PlateGeometry g{1e-2, 1e-2, 1e-4, 1000.0, 2e9, 0.3, 2.5e-4};
  std::printf("| N | unknowns | assembly [ms] | Newmark LU [ms] | Newmark step "
              "[ms] | 5 modes [ms] | err l1 | err l2 | err l3 | err l4 | err "
              "l5 |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : {8, 16, 32, 64})
  {
    std::vector<double> t_asm, t_lu, t_step, t_modes;
    std::vector<double> lam;
    for (int r = 0; r < repeats; ++r)
    {
      auto t0 = clk::now();
      plate::SplinePlate p(g, {n, n});
      t_asm.push_back(since(t0));

      t0 = clk::now();
      auto modes = plate::natural_modes(p, 5);
      t_modes.push_back(since(t0));
      if (r == 0)
        for (auto& m : modes)
          lam.push_back(
              m.omega * g.length * g.length
              * std::sqrt(g.density * g.thickness / p.flexural_rigidity()));

      const petsc::OwnedVec u0 = p.create_vector(), v0 = p.create_vector(),
                            f = p.create_vector();
      p.pressure_load([](plate::Point) { return 1.0; }, f);
      time::Newmark nm(p.mass(), p.damping(), p.stiffness());
      nm.initialize(u0, v0, f);
      const double dt = 1e-5;
      t0 = clk::now();
      nm.step(dt, f); // factorises S
      t_lu.push_back(since(t0));
      std::vector<double> per;
      for (int k = 0; k < steps; ++k)
      {
        t0 = clk::now();
        nm.step(dt, f);
        per.push_back(since(t0));
      }
      t_step.push_back(median(per));
    }
    std::printf("| %d | %d | %.3f | %.3f | %.4f | %.1f |", n, (n + 1) * (n + 3),
                1e3 * median(t_asm), 1e3 * median(t_lu), 1e3 * median(t_step),
                1e3 * median(t_modes));
    for (int i = 0; i < 5; ++i)
      std::printf(" %.1e |", lam[i] / ref[i] - 1.0);
    std::printf("\n");
  }
  return 0;
}

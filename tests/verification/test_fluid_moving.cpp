// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [fluid] Moving grids: the discrete geometric conservation law (swept face
// volumes add up to the volume change) and free-stream preservation of a
// uniform flow on a 3-D grid that deforms non-uniformly, with BDF2 at
// variable steps.
#include "fluid/FluidSolver.h"
#include "fluid/generators.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <memory>
#include <numbers>

using namespace lcefsi;
using namespace lcefsi::fluid;

namespace
{
constexpr double two_pi = 2.0 * std::numbers::pi;

// A periodic unit box whose nodes move by a smooth, non-rigid, periodic
// displacement of 6 % of the box with three incommensurate time histories.
NodeFunction deformed_box(int n, double t)
{
  BoxGridParameters g;
  g.cells = {n, n, n};
  const NodeFunction x0 = box_nodes(g);
  return [x0, t](std::int64_t i, std::int64_t j, std::int64_t k)
  {
    Vec3 x = x0(i, j, k);
    const double a = 0.06;
    const double gx = std::sin(3.0 * t), gy = std::sin(2.3 * t + 0.4),
                 gz = std::sin(1.7 * t + 1.1);
    const Vec3 d = {a * gx * std::sin(two_pi * x[1]) * std::sin(two_pi * x[2]),
                    a * gy * std::sin(two_pi * x[2]) * std::cos(two_pi * x[0]),
                    a * gz * std::cos(two_pi * x[0]) * std::sin(two_pi * x[1])};
    return Vec3{x[0] + d[0], x[1] + d[1], x[2] + d[2]};
  };
}

FluidParameters periodic_parameters(const Vec3& u0)
{
  FluidParameters p;
  p.density = 1.0;
  p.viscosity = 1e-2;
  p.beta = 4.0;
  p.cfl = 5.0;
  p.reconstruction = ac::Reconstruction::Unlimited;
  for (auto& b : p.boundary)
    b.type = BoundaryType::Periodic;
  p.initial_velocity = u0;
  p.initial_pressure = 0.3;
  return p;
}
} // namespace

// The swept volumes of a cell's six faces add up to its volume change, on
// every cell, for a non-rigid motion (notes Sec. 7: an exact identity).
TEST(FluidGcl, SweptVolumesAddUpToTheVolumeChange)
{
  const int n = 6;
  auto grid = std::make_shared<Grid>(
      MPI_COMM_WORLD, std::array<std::int32_t, 3>{n, n, n},
      std::array<bool, 3>{true, true, true}, deformed_box(n, 0.0));
  const Box& o = grid->owned();
  std::vector<double> v0;
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
        v0.push_back(grid->volume(i, j, k));
  grid->move(deformed_box(n, 0.4));
  double worst = 0.0, change = 0.0;
  std::size_t m = 0;
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i, ++m)
      {
        double sum = 0.0;
        for (int d = 0; d < 3; ++d)
        {
          std::array<std::int32_t, 3> up = {i, j, k};
          up[d] += 1;
          sum += grid->sweep(d, up[0], up[1], up[2]) - grid->sweep(d, i, j, k);
        }
        const double dv = grid->volume(i, j, k) - v0[m];
        change = std::max(change, std::abs(dv));
        worst = std::max(worst, std::abs(sum - dv));
      }
  const double h3 = 1.0 / (n * n * n);
  EXPECT_GT(change, 1e-2 * h3); // the motion changes the volumes
  EXPECT_LT(worst, 1e-14 * h3);
}

// A uniform flow stays uniform on a non-uniformly deforming 3-D grid over
// 40 BDF2 steps of varying size: the residual of the uniform state stays at
// round-off at every step, relative to |u|^2 / h (notes Eq. 34).
TEST(FluidGcl, FreeStreamPreservedOnADeformingGrid)
{
  const int n = 8;
  const Vec3 u0 = {0.3, -0.2, 0.5};
  auto grid = std::make_shared<Grid>(
      MPI_COMM_WORLD, std::array<std::int32_t, 3>{n, n, n},
      std::array<bool, 3>{true, true, true}, deformed_box(n, 0.0));
  FluidSolver solver(grid, periodic_parameters(u0));
  const double scale = (u0[0] * u0[0] + u0[1] * u0[1] + u0[2] * u0[2]) * n;
  DualTimeParameters dt;
  dt.rtol = 1e-6;
  dt.atol = 1e-12 * scale;
  dt.max_subiterations = 20;
  solver.start_unsteady(0.0);
  double t = 0.0, worst_residual = 0.0, worst_velocity = 0.0;
  for (int step = 0; step < 40; ++step)
  {
    const double h = step % 3 == 0 ? 0.05 : (step % 3 == 1 ? 0.08 : 0.035);
    t += h;
    solver.move_grid(deformed_box(n, t));
    const StepResult r = solver.advance(h, dt);
    worst_residual = std::max(worst_residual, r.residual_max);
    const Box& o = grid->owned();
    for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
      for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
        for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
        {
          const auto q = solver.cell_state(i, j, k);
          for (int c = 0; c < 3; ++c)
            worst_velocity
                = std::max(worst_velocity, std::abs(q[1 + c] - u0[c]));
        }
  }
  const GridQuality quality = grid->quality();
  std::printf("free stream, 40 steps: residual %.2e of |u|^2/h, velocity "
              "error %.2e m/s, max skewness %.3f\n",
              worst_residual / scale, worst_velocity, quality.max_skewness);
  EXPECT_GT(quality.max_skewness, 0.1); // the grid did deform
  EXPECT_LT(worst_residual / scale, 1e-12);
  EXPECT_LT(worst_velocity, 1e-12);
}

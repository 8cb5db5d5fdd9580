// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "fluid/generators.h"

#include <cmath>
#include <cstdint>
#include <numbers>

namespace lcefsi::fluid
{
namespace
{
/// Clustered coordinate s in [0, 1] -> [0, 1].
double cluster(double s, double delta)
{
  if (delta <= 0.0)
    return s;
  return 0.5 * (1.0 + std::tanh(delta * (2.0 * s - 1.0)) / std::tanh(delta));
}
} // namespace

NodeFunction box_nodes(const BoxGridParameters& p)
{
  return [p](std::int64_t i, std::int64_t j, std::int64_t k) -> Vec3
  {
    const std::array<std::int64_t, 3> idx = {i, j, k};
    Vec3 x;
    for (int d = 0; d < 3; ++d)
      x[d] = p.origin[d]
             + p.length[d]
                   * cluster(static_cast<double>(idx[d]) / p.cells[d],
                             p.clustering[d]);
    return x;
  };
}

NodeFunction perturbed_box_nodes(const BoxGridParameters& p, double amplitude,
                                 double jitter)
{
  const NodeFunction base = box_nodes(p);
  return [p, base, amplitude, jitter](std::int64_t i, std::int64_t j,
                                      std::int64_t k) -> Vec3
  {
    Vec3 x = base(i, j, k);
    const std::array<std::int64_t, 3> idx = {i, j, k};
    // A direction with one cell is a 2-D span: the mapping does not vary
    // along it, so the grid stays an extrusion.
    Vec3 s;
    for (int d = 0; d < 3; ++d)
      s[d] = p.cells[d] < 2 ? 0.5 : static_cast<double>(idx[d]) / p.cells[d];
    const double pi = std::numbers::pi;
    // A fixed smooth mapping: each coordinate displaced by a field that
    // vanishes on the two boundary planes normal to it.
    for (int d = 0; d < 3; ++d)
    {
      if (p.cells[d] < 2)
        continue;
      const int e = (d + 1) % 3, f = (d + 2) % 3;
      x[d] += amplitude * p.length[d] * std::sin(pi * s[d])
              * std::sin(2 * pi * s[e] + 0.3) * std::cos(pi * s[f] + 0.7);
      // Node noise, a deterministic hash of the node index (the same on
      // every MPI layout), of relative size jitter of the spacing.
      if (jitter > 0.0 && idx[d] > 0 && idx[d] < p.cells[d])
      {
        std::uint64_t hsh = static_cast<std::uint64_t>(i) * 73856093ULL
                            ^ static_cast<std::uint64_t>(j) * 19349663ULL
                            ^ static_cast<std::uint64_t>(k) * 83492791ULL
                            ^ static_cast<std::uint64_t>(d + 1) * 2654435761ULL;
        hsh ^= hsh >> 33;
        hsh *= 0xff51afd7ed558ccdULL;
        hsh ^= hsh >> 33;
        const double r = static_cast<double>(hsh % 1000000) / 1000000.0 - 0.5;
        x[d] += jitter * (p.length[d] / p.cells[d]) * r;
      }
    }
    return x;
  };
}

NodeFunction o_grid_nodes(const OGridParameters& p)
{
  return [p](std::int64_t i, std::int64_t j, std::int64_t k) -> Vec3
  {
    const double nk = p.cells[2];
    // geometric radial growth from radius to outer_radius
    const double g = std::pow(p.outer_radius / p.radius, 1.0 / nk);
    const double r = p.radius * std::pow(g, static_cast<double>(k));
    // clockwise in x-z seen from +y makes (theta, y, r) right-handed
    const double t = -2.0 * std::numbers::pi
                     * static_cast<double>(i % p.cells[0]) / p.cells[0];
    return {r * std::cos(t), p.span * static_cast<double>(j) / p.cells[1],
            r * std::sin(t)};
  };
}

} // namespace lcefsi::fluid

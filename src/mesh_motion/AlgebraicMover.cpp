// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "mesh_motion/AlgebraicMover.h"
#include "common/error.h"

#include <algorithm>

namespace lcefsi::mesh_motion
{

AlgebraicMover::AlgebraicMover(NodeFunction initial,
                               std::array<std::int32_t, 3> n_cells,
                               std::array<bool, 3> periodic,
                               MovingSurface surface)
    : _x0(std::move(initial)), _n(n_cells), _periodic(periodic), _s(surface)
{
  const int d = _s.direction;
  LCEFSI_CHECK(d >= 0 && d < 3,
               "mesh motion: surface direction {}; allowed "
               "0, 1, 2",
               d);
  LCEFSI_CHECK(!_periodic[d],
               "mesh motion: the moving surface cannot be "
               "normal to a periodic direction ({})",
               d);
  LCEFSI_CHECK(_s.index >= 0 && _s.index <= _n[d],
               "mesh motion: surface node index {} along direction {} is "
               "outside 0..{}",
               _s.index, d, _n[d]);
  for (int t = 0; t < 2; ++t)
  {
    const int e = (d + 1 + t) % 3;
    const auto [lo, hi] = _s.range[t];
    if (_periodic[e])
      LCEFSI_CHECK(lo == 0 && hi >= _n[e] - 1,
                   "mesh motion: the surface must cover periodic direction "
                   "{} whole (nodes 0..{}), not {}..{}",
                   e, _n[e] - 1, lo, hi);
    else
      LCEFSI_CHECK(0 <= lo && lo <= hi && hi <= _n[e],
                   "mesh motion: surface node range {}..{} of direction {} "
                   "is outside 0..{}",
                   lo, hi, e, _n[e]);
  }
}

NodeFunction AlgebraicMover::nodes(SurfaceMotion motion) const
{
  return [x0 = _x0, n = _n, periodic = _periodic, s = _s,
          motion = std::move(motion)](std::int64_t i, std::int64_t j,
                                      std::int64_t k) -> Vec3
  {
    const int d = s.direction;
    std::array<std::int64_t, 3> c = {i, j, k}, p = c;
    // normal distance to the surface, over the distance to the face beyond
    double w = 1.0;
    if (c[d] != s.index)
    {
      const double dist = static_cast<double>(std::abs(c[d] - s.index));
      const double room = c[d] < s.index ? static_cast<double>(s.index)
                                         : static_cast<double>(n[d] - s.index);
      w *= decay(dist / room);
    }
    p[d] = s.index;
    for (int t = 0; t < 2; ++t)
    {
      const int e = (d + 1 + t) % 3;
      if (periodic[e])
        continue;
      const auto [lo, hi] = s.range[t];
      if (c[e] < lo)
        w *= decay(static_cast<double>(lo - c[e]) / static_cast<double>(lo));
      else if (c[e] > hi)
        w *= decay(static_cast<double>(c[e] - hi)
                   / static_cast<double>(n[e] - hi));
      p[e] = std::clamp(c[e], lo, hi);
    }
    Vec3 x = x0(i, j, k);
    if (w == 0.0)
      return x;
    const Vec3 dp = motion(x0(p[0], p[1], p[2]), p[0], p[1], p[2]);
    for (int q = 0; q < 3; ++q)
      x[q] += w * dp[q];
    return x;
  };
}

} // namespace lcefsi::mesh_motion

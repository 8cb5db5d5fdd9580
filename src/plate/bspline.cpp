// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "plate/bspline.h"
#include "common/error.h"

#include <algorithm>
#include <cmath>

namespace lcefsi::plate
{
namespace
{

/// The four uniform cubic B-spline segments on an interval, local t in
/// [0, 1], for the splines centred at e-1, e, e+1, e+2 (interval e).
std::array<double, 4> segments(double t, int derivative)
{
  const double s = 1.0 - t;
  switch (derivative)
  {
  case 0:
    return {s * s * s / 6.0, (3 * t * t * t - 6 * t * t + 4) / 6.0,
            (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6.0, t * t * t / 6.0};
  case 1:
    return {-s * s / 2.0, (3 * t * t - 4 * t) / 2.0,
            (-3 * t * t + 2 * t + 1) / 2.0, t * t / 2.0};
  default:
    return {s, 3 * t - 2, -3 * t + 1, t};
  }
}
} // namespace

SplineBasis1D::SplineBasis1D(double length, int n_intervals,
                             bool clamped_at_zero)
    : _length(length), _n(n_intervals), _h(length / n_intervals),
      _clamped(clamped_at_zero)
{
  LCEFSI_CHECK(length > 0.0 && n_intervals >= 1,
               "spline basis needs length > 0 and at least one interval "
               "(got length {} m, {} intervals)",
               length, n_intervals);
}

SplineBasis1D::Values SplineBasis1D::evaluate(double x, int derivative) const
{
  const double u = x / _h;
  const int e = std::clamp(static_cast<int>(std::floor(u)), 0, _n - 1);
  const double t = u - e;
  const auto seg = segments(t, derivative);
  const double scale = std::pow(_h, -derivative);

  Values v;
  for (int k = 0; k < 4; ++k)
  {
    // raw spline r = e - 1 + k, raw position rho = r + 1 = e + k
    const int rho = e + k;
    const double val = seg[k] * scale;
    if (!_clamped)
    {
      v.index[v.count] = rho;
      v.value[v.count++] = val;
      continue;
    }
    if (rho <= 2)
    {
      // B_{-1}, B_0, B_1 enter only through B_0 - 2 B_{-1} - 2 B_1 (index 0)
      const double c = (rho == 1) ? 1.0 : -2.0;
      if (v.count > 0 && v.index[0] == 0)
        v.value[0] += c * val;
      else
      {
        // index 0 is always the first entry when present
        v.index[v.count] = 0;
        v.value[v.count++] = c * val;
      }
    }
    else
    {
      v.index[v.count] = rho - 2;
      v.value[v.count++] = val;
    }
  }
  return v;
}

Band1D integrate_product(const SplineBasis1D& basis, int a, int b)
{
  Band1D m(basis.size());
  const double h = basis.spacing();
  for (int e = 0; e < basis.n_intervals(); ++e)
    for (int q = 0; q < 4; ++q)
    {
      const double x = (e + gauss_x[q]) * h;
      const double w = gauss_w[q] * h;
      const auto va = basis.evaluate(x, a);
      const auto vb = basis.evaluate(x, b);
      for (int i = 0; i < va.count; ++i)
        for (int j = 0; j < vb.count; ++j)
          m.at(va.index[i], vb.index[j]) += w * va.value[i] * vb.value[j];
    }
  return m;
}

std::vector<double> integrate(const SplineBasis1D& basis, int a)
{
  std::vector<double> s(basis.size(), 0.0);
  const double h = basis.spacing();
  for (int e = 0; e < basis.n_intervals(); ++e)
    for (int q = 0; q < 4; ++q)
    {
      const auto v = basis.evaluate((e + gauss_x[q]) * h, a);
      for (int i = 0; i < v.count; ++i)
        s[v.index[i]] += gauss_w[q] * h * v.value[i];
    }
  return s;
}

} // namespace lcefsi::plate

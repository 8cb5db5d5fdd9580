// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "common/signal.h"
#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace lcefsi::signal
{

Harmonic harmonic(std::span<const double> t, std::span<const double> y,
                  double omega, double phase_ref, double t0, double t1)
{
  LCEFSI_CHECK(t.size() == y.size() && t.size() >= 2 && t1 > t0,
               "harmonic: need matching samples and t1 > t0");
  // Least squares y ~ m + a sin + b cos over exactly [t0, t1]: the sample
  // intervals clipped to the window (y linear between samples), products
  // by the trapezoid rule. A projection over the samples inside the window
  // alone would let the mean leak into a and b where the window's ends fall
  // between samples.
  double g[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, r[3] = {0, 0, 0};
  double span = 0.0;
  auto add = [&](double ta, double ya, double tb, double yb)
  {
    const double h = tb - ta;
    const double pa[3] = {1.0, std::sin(omega * ta + phase_ref),
                          std::cos(omega * ta + phase_ref)};
    const double pb[3] = {1.0, std::sin(omega * tb + phase_ref),
                          std::cos(omega * tb + phase_ref)};
    for (int j = 0; j < 3; ++j)
    {
      r[j] += 0.5 * h * (ya * pa[j] + yb * pb[j]);
      for (int k = 0; k < 3; ++k)
        g[j][k] += 0.5 * h * (pa[j] * pa[k] + pb[j] * pb[k]);
    }
    span += h;
  };
  for (std::size_t i = 1; i < t.size(); ++i)
  {
    const double ta = std::max(t[i - 1], t0), tb = std::min(t[i], t1);
    if (tb <= ta)
      continue;
    const double d = t[i] - t[i - 1];
    auto at = [&](double s)
    { return y[i - 1] + (y[i] - y[i - 1]) * (s - t[i - 1]) / d; };
    add(ta, at(ta), tb, at(tb));
  }
  LCEFSI_CHECK(span > 0.0, "harmonic: no samples in [{}, {}] s", t0, t1);
  // 3 x 3 normal equations by Cramer's rule
  auto det3 = [](const double m[3][3])
  {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
           - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
           + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double det = det3(g);
  LCEFSI_CHECK(std::abs(det) > 1e-14 * span * span * span,
               "harmonic: the window [{}, {}] s is too short for omega = {} "
               "rad/s",
               t0, t1, omega);
  double c[3];
  for (int j = 0; j < 3; ++j)
  {
    double m[3][3];
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q)
        m[p][q] = q == j ? r[p] : g[p][q];
    c[j] = det3(m) / det;
  }
  return {c[0], std::hypot(c[1], c[2]), std::atan2(c[2], c[1])};
}

std::optional<double> crossing_period(std::span<const double> t,
                                      std::span<const double> y, double level,
                                      double t0, double t1, double band)
{
  double first = 0.0, last = 0.0;
  int n = 0;
  bool armed = band <= 0.0;
  for (std::size_t i = 1; i < t.size(); ++i)
  {
    if (t[i - 1] < t0 || t[i] > t1)
      continue;
    const double a = y[i - 1] - level, b = y[i] - level;
    armed |= a < -band;
    if (armed && a < 0.0 && b >= 0.0)
    {
      armed = band <= 0.0;
      const double tc = t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a);
      if (n == 0)
        first = tc;
      last = tc;
      ++n;
    }
  }
  if (n < 2)
    return std::nullopt;
  return (last - first) / (n - 1);
}

std::pair<double, double> range(std::span<const double> t,
                                std::span<const double> y, double t0, double t1)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1)
    {
      lo = std::min(lo, y[i]);
      hi = std::max(hi, y[i]);
    }
  return {lo, hi};
}

} // namespace lcefsi::signal

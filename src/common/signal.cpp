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
  // Trapezoid sums of y, y sin, y cos over samples inside [t0, t1].
  double s0 = 0.0, ss = 0.0, sc = 0.0, span = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i)
  {
    if (t[i - 1] < t0 - 1e-12 * std::abs(t1)
        || t[i] > t1 + 1e-12 * std::abs(t1))
      continue;
    const double dt = t[i] - t[i - 1];
    const double a0 = omega * t[i - 1] + phase_ref,
                 a1 = omega * t[i] + phase_ref;
    s0 += 0.5 * dt * (y[i - 1] + y[i]);
    ss += 0.5 * dt * (y[i - 1] * std::sin(a0) + y[i] * std::sin(a1));
    sc += 0.5 * dt * (y[i - 1] * std::cos(a0) + y[i] * std::cos(a1));
    span += dt;
  }
  LCEFSI_CHECK(span > 0.0, "harmonic: no samples in [{}, {}] s", t0, t1);
  const double mean = s0 / span;
  const double a = 2.0 * ss / span, b = 2.0 * sc / span;
  return {mean, std::hypot(a, b), std::atan2(b, a)};
}

std::optional<double> crossing_period(std::span<const double> t,
                                      std::span<const double> y, double level,
                                      double t0, double t1)
{
  double first = 0.0, last = 0.0;
  int n = 0;
  for (std::size_t i = 1; i < t.size(); ++i)
  {
    if (t[i - 1] < t0 || t[i] > t1)
      continue;
    const double a = y[i - 1] - level, b = y[i] - level;
    if (a < 0.0 && b >= 0.0)
    {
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

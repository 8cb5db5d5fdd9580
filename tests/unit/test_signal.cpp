// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [io] Steady-state analysis of time series.
#include "common/signal.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <vector>

using namespace lcefsi;

TEST(Signal, HarmonicOfAKnownSine)
{
  const double f = 50.0, w = 2 * std::numbers::pi * f;
  std::vector<double> t, y;
  for (int i = 0; i <= 4000; ++i)
  {
    t.push_back(i * 1e-5);
    y.push_back(0.3 + 2.0 * std::sin(w * t.back() + 0.1 - 0.7));
  }
  const auto h = signal::harmonic(t, y, w, 0.1, 0.0, 0.04);
  EXPECT_NEAR(h.mean, 0.3, 1e-6);
  EXPECT_NEAR(h.amplitude, 2.0, 1e-6);
  EXPECT_NEAR(h.phase, -0.7, 1e-6);
  const auto p = signal::crossing_period(t, y, 0.3, 0.0, 0.04);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(*p, 1.0 / f, 1e-8);
  const auto [lo, hi] = signal::range(t, y, 0.0, 0.04);
  EXPECT_NEAR(lo, -1.7, 1e-3);
  EXPECT_NEAR(hi, 2.3, 1e-3);
}

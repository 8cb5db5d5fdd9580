// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [io] Steady-state analysis of time series.
#include "common/signal.h"

#include <cmath>
#include <cstdio>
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

TEST(Signal, CrossingPeriodIgnoresARippleWithHysteresis)
{
  // A swing of period 0.3 s growing from 0.2 to 1 (Wall's flap locking in)
  // with a ripple of 0.25 at 6 Hz (the square's shedding): near the start
  // the ripple dips across the mean and back, extra up-crossings that
  // shorten the mean spacing (to 0.264 s); a band of a tenth of the last
  // half swing skips them.
  const double T = 0.3, dt = 1e-3;
  std::vector<double> t, y;
  for (int i = 0; i <= 3000; ++i)
  {
    const double s = i * dt;
    t.push_back(s);
    y.push_back((0.2 + 0.8 * s / 3.0) * std::sin(2 * std::numbers::pi * s / T)
                + 0.25 * std::sin(2 * std::numbers::pi * 6.0 * s + 2.0));
  }
  const auto plain = signal::crossing_period(t, y, 0.0, 0.0, 3.0);
  const auto band = signal::crossing_period(t, y, 0.0, 0.0, 3.0, 0.1);
  ASSERT_TRUE(plain.has_value());
  ASSERT_TRUE(band.has_value());
  std::printf("period: plain %.4f s, with the band %.4f s (true %.4f s)\n",
              *plain, *band, T);
  EXPECT_LT(*plain, 0.95 * T); // the ripple's crossings are counted
  EXPECT_NEAR(*band, T, 0.01 * T);
}

TEST(Signal, HarmonicOnAWindowThatSamplesDoNotAlign)
{
  // A run's steady window spans whole light periods, but its ends fall
  // between samples: a large mean (a lit film's static offset) must not
  // leak into the amplitude. y = -0.9 + 1.1 sin(w t + 0.4), dt = 2e-5 s,
  // period 1/464 s, window of 4 periods ending at a sample. The projection
  // over the samples inside the window alone was off by 1e-3 relative
  // (mean * dt / window); a least-squares fit over the exact window is
  // good to the trapezoid rule's O(dt^2).
  const double f = 464.03, w = 2 * std::numbers::pi * f, dt = 2e-5;
  double worst_mean = 0.0, worst_amplitude = 0.0, worst_phase = 0.0;
  for (int k = 0; k < 16; ++k)
  {
    const double phi = 0.4 + 2 * std::numbers::pi * k / 16;
    std::vector<double> t, y;
    for (int i = 0; i <= 1000; ++i)
    {
      t.push_back(i * dt);
      y.push_back(-0.9 + 1.1 * std::sin(w * t.back() + phi));
    }
    const double t1 = t.back(), t0 = t1 - 4.0 / f;
    const auto h = signal::harmonic(t, y, w, 0.0, t0, t1);
    worst_mean = std::max(worst_mean, std::abs(h.mean + 0.9));
    worst_amplitude
        = std::max(worst_amplitude, std::abs(h.amplitude / 1.1 - 1));
    worst_phase = std::max(
        worst_phase,
        std::abs(std::remainder(h.phase - phi, 2 * std::numbers::pi)));
  }
  std::printf("unaligned window: worst mean error %.1e, amplitude %.1e, "
              "phase %.1e rad\n",
              worst_mean, worst_amplitude, worst_phase);
  EXPECT_LT(worst_mean, 1e-5);
  EXPECT_LT(worst_amplitude, 2e-5);
  EXPECT_LT(worst_phase, 1e-5);
}

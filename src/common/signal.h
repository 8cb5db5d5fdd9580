// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <span>

/// Steady-state analysis of sampled time series.
namespace lcefsi::signal
{

/// First harmonic of y(t) at a known angular frequency over a window:
/// y ~ mean + amplitude sin(omega t + phase_ref + phase).
struct Harmonic
{
  /// Mean over the window [unit of y]
  double mean;
  /// First-harmonic amplitude [unit of y]
  double amplitude;
  /// Phase relative to sin(omega t + phase_ref) [rad], in (-pi, pi]
  double phase;
};

/// @brief Least-squares fit of mean + sin/cos(omega t + phase_ref) to y over
/// exactly [t0, t1] (samples linear between them, trapezoid rule); for a
/// window of whole periods it is the Fourier projection.
/// @param[in] t Sample times [s], increasing
/// @param[in] y Samples
/// @param[in] omega Angular frequency [rad/s]
/// @param[in] phase_ref Reference phase [rad]
/// @param[in] t0 Window start [s]
/// @param[in] t1 Window end [s]
Harmonic harmonic(std::span<const double> t, std::span<const double> y,
                  double omega, double phase_ref, double t0, double t1);

/// @brief Mean spacing of the upward crossings of y = level in [t0, t1]
/// (linear interpolation between samples). With a `band` > 0 a crossing
/// counts only once y has been below level - band since the last one (a
/// Schmitt trigger): a ripple riding on the swing (the shedding on Wall's
/// flap) that dips across the level and back is not a period.
/// @return Period [s], or nullopt with fewer than two crossings
std::optional<double> crossing_period(std::span<const double> t,
                                      std::span<const double> y, double level,
                                      double t0, double t1, double band = 0.0);

/// @return (min, max) of y over t in [t0, t1]
std::pair<double, double> range(std::span<const double> t,
                                std::span<const double> y, double t0,
                                double t1);

} // namespace lcefsi::signal

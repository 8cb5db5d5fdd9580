// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

namespace lcefsi::photo
{

/// Time dependence of the light.
enum class ScheduleKind
{
  Off,      ///< no light: 0
  Constant, ///< steady light: 1
  Sine,     ///< mean + amplitude sin(2 pi f t + phase); (1 + sin)/2 default
  Pulse     ///< 1 for the first duty_cycle of each period, then 0
};

/// @brief Relative light intensity I0(t)/I0_max. The photostrain follows the
/// intensity, so the lit-surface strain is surface_strain * value(t).
struct LightSchedule
{
  ScheduleKind kind = ScheduleKind::Sine;
  /// Frequency f [Hz] (sine, pulse)
  double frequency = 0.0;
  /// Phase [rad] (sine, pulse: the pulse starts at t = -phase / (2 pi f))
  double phase = 0.0;
  /// Mean of the sine [-]
  double mean = 0.5;
  /// Amplitude of the sine [-]; mean - amplitude >= 0 keeps light >= 0
  double amplitude = 0.5;
  /// Fraction of each period that a pulse is on [-], in (0, 1]
  double duty_cycle = 0.5;

  /// @param[in] t Time [s]
  /// @return Relative intensity at t [-]
  double value(double t) const;
};

} // namespace lcefsi::photo

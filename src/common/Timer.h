// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>

namespace lcefsi
{

/// @brief Wall-clock stopwatch that accumulates over start/stop pairs.
class Timer
{
public:
  /// Start (or restart) the current interval.
  void start() { _t0 = clock::now(); }
  /// Stop the current interval and add it to the total.
  void stop()
  {
    _total += std::chrono::duration<double>(clock::now() - _t0).count();
  }
  /// @return Accumulated wall time [s]
  double seconds() const { return _total; }

private:
  using clock = std::chrono::steady_clock;
  clock::time_point _t0 = clock::now();
  double _total = 0.0;
};

} // namespace lcefsi

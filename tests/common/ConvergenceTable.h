// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace lcefsi::test
{

/// @brief Collects (resolution, error) pairs of a convergence study, prints
/// them with the observed rates (deal.II step-7 style) and fits the order.
class ConvergenceTable
{
public:
  explicit ConvergenceTable(std::string title) : _title(std::move(title)) {}

  /// @param[in] n Resolution (intervals per unit length, or 1/dt)
  /// @param[in] error Error at that resolution, > 0
  void add(double n, double error)
  {
    _n.push_back(n);
    _e.push_back(error);
  }

  /// @return Observed order between the last two levels
  double last_rate() const { return rate(_n.size() - 1); }

  /// @return Observed order between levels i-1 and i
  double rate(std::size_t i) const
  {
    return std::log(_e[i - 1] / _e[i]) / std::log(_n[i] / _n[i - 1]);
  }

  /// @return Least-squares slope of -log(error) against log(n)
  double fitted_order() const
  {
    const std::size_t m = _n.size();
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < m; ++i)
    {
      const double x = std::log(_n[i]), y = -std::log(_e[i]);
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
    }
    return (m * sxy - sx * sy) / (m * sxx - sx * sx);
  }

  void print() const
  {
    std::printf("%s\n  %10s %14s %8s\n", _title.c_str(), "n", "error", "rate");
    for (std::size_t i = 0; i < _n.size(); ++i)
    {
      if (i == 0)
        std::printf("  %10g %14.4e %8s\n", _n[i], _e[i], "-");
      else
        std::printf("  %10g %14.4e %8.2f\n", _n[i], _e[i], rate(i));
    }
    std::printf("  fitted order %.2f\n", fitted_order());
  }

private:
  std::string _title;
  std::vector<double> _n, _e;
};

} // namespace lcefsi::test

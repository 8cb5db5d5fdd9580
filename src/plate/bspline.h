// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace lcefsi::plate
{

/// Gauss-Legendre, 4 points on [0, 1]: exact to degree 7 (the spline
/// integrals of degree <= 6 exactly).
inline constexpr std::array<double, 4> gauss_x
    = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
       0.9305681557970263};
inline constexpr std::array<double, 4> gauss_w
    = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
       0.1739274225687269};

/// @brief Uniform cubic B-spline basis on [0, length] with n intervals
/// (paper Eqs. 11-12).
///
/// The raw basis has n + 3 splines B_r, r = -1 .. n + 1, centred on the
/// nodes r * length / n and normalised to a partition of unity. A basis
/// clamped at x = 0 (w = w' = 0 there) replaces B_{-1}, B_0, B_1 by the one
/// combination B_0 - 2 B_{-1} - 2 B_1 of Eq. (11) and keeps B_2 .. B_{n+1}:
/// n + 1 functions. A free basis keeps all n + 3.
class SplineBasis1D
{
public:
  /// @param[in] length Interval length [m], > 0
  /// @param[in] n_intervals Number of equal intervals, >= 1
  /// @param[in] clamped_at_zero Eq. (11) at x = 0, else free ends
  SplineBasis1D(double length, int n_intervals, bool clamped_at_zero);

  /// @return Number of basis functions
  int size() const { return _clamped ? _n + 1 : _n + 3; }
  /// @return Number of intervals
  int n_intervals() const { return _n; }
  /// @return Interval length [m]
  double spacing() const { return _h; }
  /// @return Total length [m]
  double length() const { return _length; }

  /// Nonzero basis functions at a point: up to 4 (index, value) pairs.
  struct Values
  {
    int count = 0;
    std::array<std::int32_t, 6> index{};
    std::array<double, 6> value{};
  };

  /// @brief Values of the nonzero basis functions (or their derivative) at x
  /// @param[in] x Point in [0, length] (closed; the last interval holds x =
  ///            length)
  /// @param[in] derivative 0, 1 or 2 [1/m^derivative]
  Values evaluate(double x, int derivative) const;

  /// @return Largest |i - j| with overlapping supports
  static constexpr int bandwidth = 3;

private:
  double _length;
  int _n;
  double _h;
  bool _clamped;
};

/// @brief Banded square matrix of 1-D basis integrals, |i - j| <= bandwidth.
class Band1D
{
public:
  explicit Band1D(int n) : _n(n), _a(static_cast<std::size_t>(n) * width, 0.0)
  {
  }
  int size() const { return _n; }
  double operator()(int i, int j) const
  {
    const int d = j - i + SplineBasis1D::bandwidth;
    return (d < 0 || d >= width) ? 0.0 : _a[i * width + d];
  }
  double& at(int i, int j)
  {
    return _a[i * width + (j - i + SplineBasis1D::bandwidth)];
  }

private:
  static constexpr int width = 2 * SplineBasis1D::bandwidth + 1;
  int _n;
  std::vector<double> _a;
};

/// @brief int_0^L d^a phi_i/dx^a * d^b phi_j/dx^b dx, by 4-point Gauss per
/// interval (exact: the integrand is a polynomial of degree <= 6).
Band1D integrate_product(const SplineBasis1D& basis, int a, int b);

/// @brief int_0^L d^a phi_i/dx^a dx, exact.
std::vector<double> integrate(const SplineBasis1D& basis, int a);

} // namespace lcefsi::plate

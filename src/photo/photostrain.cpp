// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "photo/photostrain.h"

#include <cmath>

namespace lcefsi::photo
{
namespace
{
/// g(x) = 1 - (1 + x) exp(-x), without cancellation for small x.
/// Series: g = sum_{n>=2} (-1)^n (n - 1) x^n / n!.
double one_minus_one_plus_x_exp(double x)
{
  // Below this x the direct form loses more than ~1e-15 / g(x) digits;
  // above it the series needs more than ~20 terms.
  constexpr double series_limit = 0.5;
  if (x >= series_limit)
    return 1.0 - (1.0 + x) * std::exp(-x);
  double term = x; // x^n / n! at n = 1
  double sum = 0.0;
  for (int n = 2; n < 40; ++n)
  {
    term *= x / n;
    const double add = (n % 2 == 0 ? 1.0 : -1.0) * (n - 1) * term;
    sum += add;
    if (std::abs(add) < 1e-18 * std::abs(sum))
      break;
  }
  return sum;
}
} // namespace

double attenuation(double z, double thickness, double depth)
{
  return std::exp(-(z + 0.5 * thickness) / depth);
}

double profile_strain(double z, double thickness, double depth,
                      double surface_strain)
{
  return -surface_strain * attenuation(z, thickness, depth);
}

std::array<double, 3> polarization_factors(double theta)
{
  const double c = std::cos(theta), s = std::sin(theta);
  const double a = std::abs(c) / 4.0;
  const double c2 = std::cos(2.0 * theta);
  return {a * (1.0 + 3.0 * c2), a * (1.0 - 3.0 * c2), a * 6.0 * s * c};
}

Bilayer dunn_bilayer(double thickness, double depth, double surface_strain)
{
  // Eq. (5) divided through by exp(2h/d): with x = h/d, q = 1 - exp(-x) and
  // g = 1 - (1 + x) exp(-x) = q - x exp(-x):
  //   eps_pl = eps_ps q^2 / (2 g),   h1 = 2 d g / q.
  const double x = thickness / depth;
  const double q = -std::expm1(-x);
  const double g = one_minus_one_plus_x_exp(x);
  return {surface_strain * q * q / (2.0 * g), 2.0 * depth * g / q};
}

std::array<double, 2> profile_moments(double thickness, double depth,
                                      double surface_strain)
{
  // With s = z + h/2: int_0^h e^{-s/d} ds = d q, int_0^h s e^{-s/d} ds = d^2 g
  const double x = thickness / depth;
  const double q = -std::expm1(-x);
  const double g = one_minus_one_plus_x_exp(x);
  const double m0 = depth * q;
  const double m1 = depth * depth * g - 0.5 * thickness * m0;
  return {-surface_strain * m0, -surface_strain * m1};
}

std::array<double, 2> bilayer_moments(const Bilayer& b, double thickness)
{
  // Layer 1: -h/2 <= z <= -h/2 + h1, strain -eps_pl.
  const double m0 = b.h1;
  const double m1 = 0.5 * b.h1 * (b.h1 - thickness);
  return {-b.strain * m0, -b.strain * m1};
}

Resultants resultants(const Material& material, std::array<double, 2> moments,
                      double theta)
{
  const auto f = polarization_factors(theta);
  const double e = material.youngs_modulus;
  const double nu = material.poisson_ratio;
  const double c = e / (1.0 - nu * nu);
  // Plane stress on engineering strains (xx, yy, gamma_xy = 2 eps_xy).
  const std::array<double, 3> cf
      = {c * (f[0] + nu * f[1]), c * (nu * f[0] + f[1]),
         c * 0.5 * (1.0 - nu) * 2.0 * f[2]};
  Resultants r{};
  for (int i = 0; i < 3; ++i)
  {
    r.force[i] = cf[i] * moments[0];
    r.moment[i] = cf[i] * moments[1];
  }
  return r;
}

double free_curvature_x(const Material& material, double thickness,
                        const std::array<double, 3>& moment)
{
  const double nu = material.poisson_ratio;
  return -12.0 * (moment[0] - nu * moment[1])
         / (material.youngs_modulus * thickness * thickness * thickness);
}

double arc_over_linear_tip(double theta)
{
  if (std::abs(theta) < 1e-4)
    return 1.0 - theta * theta / 12.0; // the series: cos's next term
  return 2.0 * (1.0 - std::cos(theta)) / (theta * theta);
}

} // namespace lcefsi::photo

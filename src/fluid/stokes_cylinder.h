// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
#include <complex>
#include <numbers>

/// The force on a circular cylinder oscillating in a still viscous fluid
/// (the unsteady Stokes solution), through Sader's hydrodynamic function.
namespace lcefsi::fluid::stokes
{

using cplx = std::complex<double>;

/// @brief Modified Bessel functions K0(z), K1(z) of complex z, Re z > 0:
/// ascending series (Abramowitz & Stegun 9.6.13, 9.6.11) for |z| <= 8,
/// asymptotic series (A&S 9.7.2, truncated at its smallest term) above.
/// Relative accuracy about 1e-10 for 0.1 <= |z| <= 20 (checked against
/// the Wronskian I0 K1 + I1 K0 = 1/z by the tests that use it).
inline void bessel_k01(cplx z, cplx& k0, cplx& k1, cplx* i0 = nullptr,
                       cplx* i1 = nullptr)
{
  constexpr double euler_gamma = 0.57721566490153286061;
  if (std::abs(z) <= 8.0)
  {
    const cplx q = 0.25 * z * z;
    const cplx lg = std::log(0.5 * z);
    cplx term0 = 1.0, sum_i0 = 1.0, sum_k0 = 0.0;
    cplx term1 = 1.0, sum_i1 = 1.0;
    // psi(k+1) + psi(k+2) for k = 0: -2 gamma + 1
    double h = 0.0; // harmonic number H_k
    cplx sum_k1 = (1.0 - 2.0 * euler_gamma);
    for (int k = 1; k < 200; ++k)
    {
      term0 *= q / (static_cast<double>(k) * k);
      term1 *= q / (static_cast<double>(k) * (k + 1));
      h += 1.0 / k;
      sum_i0 += term0;
      sum_k0 += term0 * h;
      sum_i1 += term1;
      // psi(k+1) = H_k - gamma, psi(k+2) = H_(k+1) - gamma
      sum_k1 += term1 * (2.0 * h + 1.0 / (k + 1) - 2.0 * euler_gamma);
      if (std::abs(term0) < 1e-18 * std::abs(sum_i0))
        break;
    }
    const cplx bi0 = sum_i0, bi1 = 0.5 * z * sum_i1;
    k0 = -(lg + euler_gamma) * bi0 + sum_k0;
    k1 = 1.0 / z + lg * bi1 - 0.25 * z * sum_k1;
    if (i0)
      *i0 = bi0;
    if (i1)
      *i1 = bi1;
    return;
  }
  auto asymptotic = [&](double nu)
  {
    const double mu = 4.0 * nu * nu;
    cplx sum = 1.0, term = 1.0;
    double last = 1.0;
    for (int k = 1; k < 60; ++k)
    {
      term *= (mu - (2.0 * k - 1) * (2.0 * k - 1)) / (8.0 * k * z);
      if (std::abs(term) > last)
        break;
      last = std::abs(term);
      sum += term;
    }
    return std::sqrt(std::numbers::pi / (2.0 * z)) * std::exp(-z) * sum;
  };
  k0 = asymptotic(0.0);
  k1 = asymptotic(1.0);
  if (i0)
    *i0 = 0.0;
  if (i1)
    *i1 = 0.0;
}

/// @brief Sader's hydrodynamic function of a circular cylinder (Sader 1998,
/// J. Appl. Phys. 84, 64, Eq. 18; time factor e^{-i omega t}):
/// Gamma(Re) = 1 + 4 i K1(-i sqrt(i Re)) / (sqrt(i Re) K0(-i sqrt(i Re))),
/// Re = rho omega b^2 / (4 mu) with b the diameter.
inline cplx hydrodynamic_function(double re)
{
  const cplx s = std::sqrt(cplx(0.0, re));
  cplx k0, k1;
  bessel_k01(cplx(0.0, -1.0) * s, k0, k1);
  return 1.0 + cplx(0.0, 4.0) * k1 / (s * k0);
}

/// In-line force per unit length F(t) = A cos(omega t - phi) on a cylinder
/// of diameter b displaced by X cos(omega t): A e^{i phi} = (pi/4) rho
/// omega^2 b^2 X Gamma (phi = 0 pure added mass, pi/2 pure damping).
struct StokesForce
{
  double amplitude; ///< A [N/m]
  double phase;     ///< phi [rad]
};

inline StokesForce stokes_cylinder_force(double rho, double mu, double b,
                                         double omega, double x)
{
  const cplx g = hydrodynamic_function(rho * omega * b * b / (4.0 * mu));
  const double scale
      = 0.25 * std::numbers::pi * rho * omega * omega * b * b * x;
  return {scale * std::abs(g), std::arg(g)};
}

} // namespace lcefsi::fluid::stokes

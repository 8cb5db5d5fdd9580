// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace lcefsi::test
{

/// @brief The added mass [kg] of a film of length L and width b clamped to
/// a wall, in a 2-D section of an unbounded inviscid fluid of density rho,
/// moving in the shape phi(x) (x in [0, L], the normal velocity's shape):
/// the Chebyshev-series solution of thin-plate potential flow, a method
/// independent of lcefsi's finite volumes, for the 2-D coupled
/// verification. The wall x = 0 is a plane of symmetry: the film and its
/// image are a plate on [-L, L] moving as phi(|x|), a dipole sheet whose
/// strength is the potential's jump g(x). With x = L t and phi(L |t|) =
/// sum_n w_n U_(n-1)(t) (Chebyshev polynomials of the second kind), the
/// sheet g = L sum_n c_n sqrt(1 - t^2) U_(n-1)(t) has the normal velocity
/// -(1/2) sum_n n c_n U_(n-1)(t) (the finite Hilbert transform of
/// sqrt(1 - t^2) U_(n-1) is T_n, and T_n' = n U_(n-1): the thin-airfoil
/// series, e.g. Newman, Marine Hydrodynamics, MIT Press 1977, Sec. 5.9),
/// so c_n = -2 w_n / n, and the fluid's inertia over the half plate is
///   m_a = b (pi / 2) rho L^2 sum_n w_n^2 / n
/// (a rigid plate, w_1 = 1: the whole plate's rho pi L^2 per width, the
/// classic flat-plate added mass). w_n = (2 / pi) int phi(L |t|) U_(n-1)(t)
/// sqrt(1 - t^2) dt by Gauss-Chebyshev quadrature of the second kind.
/// @param[in] phi The shape at x in [0, L] [m/s per unit modal velocity]
inline double clamped_plate_added_mass(const std::function<double(double)>& phi,
                                       double length, double width, double rho,
                                       int n_terms = 60, int n_quadrature = 400)
{
  const double pi = std::numbers::pi;
  std::vector<double> theta(n_quadrature), weighted(n_quadrature);
  for (int k = 0; k < n_quadrature; ++k)
  {
    theta[k] = (k + 1) * pi / (n_quadrature + 1);
    const double w = pi / (n_quadrature + 1) * std::pow(std::sin(theta[k]), 2);
    weighted[k] = w * phi(length * std::abs(std::cos(theta[k])));
  }
  double sum = 0.0;
  for (int n = 1; n <= n_terms; ++n)
  {
    double wn = 0.0;
    for (int k = 0; k < n_quadrature; ++k)
      wn += weighted[k] * std::sin(n * theta[k]) / std::sin(theta[k]);
    wn *= 2.0 / pi;
    sum += wn * wn / n;
  }
  return width * 0.5 * pi * rho * length * length * sum;
}

/// @brief The clamped film's fluid-loaded first mode in the same 2-D
/// section of an unbounded inviscid fluid: the lowest eigenvalue of
/// (K, M + M_a) in the film's first n_modes Euler-Bernoulli modes (clamped-
/// free, beta_n L from Blevins, Formulas for Natural Frequency and Mode
/// Shape, Van Nostrand 1979, Table 8-1), M_a the added-mass matrix of
/// clamped_plate_added_mass's bilinear form (by polarization), M the modal
/// masses rho_s h b L (int phi^2 = L). Returns (omega_vacuum / omega_loaded)^2
/// - 1, the first mode's effective added mass over its modal mass [-]: what
/// a ring-down's frequency gives against the film's in vacuum.
/// @param[in] mass_per_area rho_s h of the film [kg/m^2]
inline double clamped_plate_loaded_mode(double length, double width, double rho,
                                        double mass_per_area, int n_modes = 4)
{
  constexpr std::array<double, 6> beta_l
      = {1.8751040687119611, 4.6940911329741745, 7.8547574382376126,
         10.995540734875467, 14.137168391046471, 17.278759532088237};
  const int n = std::min<int>(n_modes, beta_l.size());
  auto mode = [&](int i, double x)
  {
    const double b = beta_l[i], k = b / length;
    const double s
        = (std::cosh(b) + std::cos(b)) / (std::sinh(b) + std::sin(b));
    return std::cosh(k * x) - std::cos(k * x)
           - s * (std::sinh(k * x) - std::sin(k * x));
  };
  const double modal_mass = mass_per_area * width * length;
  auto added = [&](const std::function<double(double)>& phi)
  { return clamped_plate_added_mass(phi, length, width, rho, 80, 800); };
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n), m(n, n);
  for (int i = 0; i < n; ++i)
  {
    k(i, i) = std::pow(beta_l[i] / beta_l[0], 4);
    for (int j = 0; j < n; ++j)
    {
      const double sum
          = added([&](double x) { return mode(i, x) + mode(j, x); });
      const double ii = added([&](double x) { return mode(i, x); });
      const double jj = added([&](double x) { return mode(j, x); });
      m(i, j) = (i == j ? 1.0 : 0.0) + 0.5 * (sum - ii - jj) / modal_mass;
    }
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(k, m);
  return 1.0 / eig.eigenvalues()(0) - 1.0;
}

} // namespace lcefsi::test

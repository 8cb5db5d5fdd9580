// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

namespace lcefsi::time
{

/// Newmark parameters; average acceleration (beta = 1/4, gamma = 1/2,
/// alpha_m = alpha_f = 0) is second-order, unconditionally stable and
/// conserves the energy of a free undamped linear system, but leaves the
/// modes far above 1/dt undamped (its spectral radius is 1 there).
/// generalized_alpha(rho_inf) damps them to rho_inf per step and stays
/// second order (Chung and Hulbert 1993).
struct NewmarkParameters
{
  /// beta [-]
  double beta = 0.25;
  /// gamma [-]
  double gamma = 0.5;
  /// Generalised-alpha weights [-]: the balance holds at the levels
  /// a_{n+1-alpha_m}, (u, v, f)_{n+1-alpha_f}; 0 = Newmark
  double alpha_m = 0.0;
  double alpha_f = 0.0;

  /// @brief The generalised-alpha method with spectral radius rho_inf at
  /// omega dt -> infinity (Chung and Hulbert 1993, Eqs. 25 and 17):
  /// alpha_m = (2 rho - 1) / (rho + 1), alpha_f = rho / (rho + 1),
  /// gamma = 1/2 - alpha_m + alpha_f, beta = (1 - alpha_m + alpha_f)^2 / 4.
  /// rho_inf = 1 is the trapezoidal rule at the mid-level (no dissipation).
  /// @throws lcefsi::Error unless 0 <= rho_inf <= 1
  static NewmarkParameters generalized_alpha(double rho_inf);
  /// Newton-Raphson: tolerance on the normwise backward error of the step,
  /// |R| / (|M| |a| + |Q| |v| + |K| |u| + |f|) (infinity norms); a direct
  /// solve reaches ~1e-16 whatever the conditioning
  double rtol = 1e-10;
  /// Newton-Raphson iteration limit per step
  int max_iterations = 10;
};

/// @brief Check the parameters: classical Newmark within beta in (0, 1/2],
/// gamma in [1/2, 1]; generalised-alpha within its unconditional-stability
/// bounds (Chung and Hulbert 1993). Throws lcefsi::Error naming them.
void validate(const NewmarkParameters& p);

} // namespace lcefsi::time

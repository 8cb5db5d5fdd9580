// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

namespace lcefsi::coupling
{

/// How the coupling iteration turns x^k and x̃^k into x^{k+1}
/// (docs/theory.md, "Partitioned coupling: accelerations").
enum class AccelerationKind
{
  /// x^{k+1} = x^k + omega r^k with a fixed omega (C2); omega = 1 is plain
  /// block Gauss-Seidel
  Constant,
  /// Aitken's dynamic relaxation (C3)-(C4), Küttler and Wall 2008
  Aitken,
  /// Interface quasi-Newton with an inverse-Jacobian least-squares model
  /// (C5)-(C7), Degroote et al. 2009
  IqnIls,
};

/// Filter of IQN-ILS against nearly linearly dependent secant columns
/// (preCICE's QRFactorization filters).
enum class QrFilter
{
  /// No filter: only exactly dependent (zero) columns are dropped
  None,
  /// Drop column i > 0 when |R_ii| < epsilon ||R||_F
  Qr1,
  /// Drop a column whose part orthogonal to the newer kept ones is below
  /// epsilon times its norm
  Qr2,
};

/// @brief Parameters of the partitioned coupling iteration of one time step.
///
/// The interface vector x is what the structure hands to the fluid (the
/// interface displacement [m]; any consistent unit works: atol is in the
/// unit of x). Defaults are preCICE's IQN-ILS defaults as gathered in
/// notes/coupling.md unless stated.
/// What the relative tolerance of (C8) measures the residual against
enum class ToleranceReference
{
  Iterate,  ///< ||x̃||: the interface displacement itself (preCICE's)
  Increment ///< ||x̃ - x_n||: the step's change, from the last accepted x_n
};

struct CouplingParameters
{
  /// Acceleration of the coupling iteration
  AccelerationKind acceleration = AccelerationKind::IqnIls;
  /// Relaxation factor omega [-]: the factor of every iteration of
  /// `Constant`, and of the first iteration of each step of `IqnIls`
  /// (preCICE's IQN-ILS default 0.1); in (0, 2)
  double initial_relaxation = 0.1;
  /// Aitken's omega of the first iteration of the first step [-]; later
  /// steps start from sign(omega_prev) min(aitken_initial_omega,
  /// |omega_prev|) (preCICE's rule). 0.5 as in
  /// notes/coupling-checks/accelerations.py
  double aitken_initial_omega = 0.5;
  /// IQN-ILS: largest number of secant columns kept, this step's and reused
  /// ones together (preCICE's max-used-iterations default 100)
  int max_columns = 100;
  /// IQN-ILS: secant columns of this many past converged time steps are
  /// reused (preCICE's time-windows-reused default 10); 0 = none
  int reuse_steps = 10;
  /// IQN-ILS filter against nearly dependent columns
  QrFilter filter = QrFilter::Qr2;
  /// Filter threshold epsilon [-], in (0, 1): QR2 1e-3..1e-2 (preCICE
  /// default 1e-2), QR1 1e-6..1e-5 (notes/coupling.md)
  double filter_epsilon = 1e-2;
  /// Relative tolerance [-] of ||x̃ - x||_2 <= rtol ||x̃||_2 (C8); 1e-6 is
  /// the solids4foam Turek-Hron FSI2 setting (notes/coupling.md); keep the
  /// inner solvers' tolerances two orders below
  double rtol = 1e-6;
  /// ... against ||x̃|| or the step's increment ||x̃ - x_n|| (iterate() then
  /// needs x_n): the wall velocity the fluid derives from the interface
  /// moves with the residual over dt, so a residual relative to ||x̃|| is a
  /// velocity error of rtol ||x̃|| / dt, growing as the step shrinks; one
  /// relative to the increment stays rtol of the velocity
  ToleranceReference reference = ToleranceReference::Iterate;
  /// Absolute tolerance [unit of x] of ||x̃ - x||_2 <= atol (C8): the floor
  /// for an interface at rest, where the relative test cannot pass. 0 = only
  /// an exactly zero residual; set it far below rtol times the expected
  /// interface amplitude, or it stops a moving interface early
  double atol = 0.0;
  /// Coupling iterations (map evaluations) per time step at most; 30 is the
  /// seed's sub-iteration count (notes/coupling.md, Wall's flap)
  int max_iterations = 30;
};

/// @brief Check the parameters.
/// @throws lcefsi::Error naming the bad field, its value and what is allowed
void validate(const CouplingParameters& p);

/// @return The enumerator's name as written in docs ("constant", "aitken",
/// "iqn-ils")
const char* to_string(AccelerationKind kind);

/// @return "none", "qr1" or "qr2"
const char* to_string(QrFilter filter);

} // namespace lcefsi::coupling

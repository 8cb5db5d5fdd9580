// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "plate/Plate.h"

#include <dolfinx/la/petsc.h>
#include <string>
#include <vector>

namespace lcefsi::plate
{

/// One natural mode of the undamped plate, K x = omega^2 M x.
struct Mode
{
  /// Angular frequency omega [rad/s]
  double omega;
  /// Frequency omega / (2 pi) [Hz]
  double frequency;
  /// Mode shape, mass-normalised (x^T M x = 1 [kg]) and signed so that the
  /// largest |w| at the free edge x = length is positive
  dolfinx::la::petsc::Vector shape;
};

/// @brief The lowest natural modes of a plate, ascending, by SLEPc
/// (generalised Hermitian problem, shift-and-invert about 0, direct LU).
/// @param[in] plate The plate
/// @param[in] n_modes Number of modes, >= 1
/// @note Collective on plate.comm()
/// @throws lcefsi::Divergence when SLEPc converges fewer than n_modes
std::vector<Mode> natural_modes(const Plate& plate, int n_modes);

/// @brief omega = sqrt(lambda) of an eigenvalue of K x = lambda M x.
/// @param[in] index 0-based number of the eigenvalue, for the message
/// @param[in] what Which problem (named in the message)
/// @throws lcefsi::Divergence if lambda <= 0 (a singular or indefinite
/// stiffness: a defect, reported, never clamped to 0)
double angular_frequency(double lambda, int index, const std::string& what);

/// @brief The n lowest eigenvalues of K x = lambda M x, ascending, by the
/// same SLEPc solve (M symmetric positive semi-definite; a saddle-point K,
/// such as a mixed form's, is factored by MUMPS with pivoting).
/// @note Collective on K's communicator
/// @throws lcefsi::Divergence when SLEPc converges fewer than n
std::vector<double> lowest_eigenvalues(Mat K, Mat M, int n,
                                       bool saddle_point = false);

} // namespace lcefsi::plate

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <petscksp.h>
#include <string>

namespace lcefsi::petsc
{

/// @brief Make a KSP a direct solver: preonly + LU (options prefix `prefix`
/// may override). The zero-pivot threshold is set to the smallest normal
/// double: PETSc's absolute default (1e-12) would call legitimate pivots of
/// SI-unit matrices zero (a plate mass matrix entry is ~1e-10 kg).
void make_direct(KSP ksp, const std::string& prefix);

/// @brief Solve and check: throw lcefsi::Divergence naming `what` if PETSc
/// reports a failed solve (for example a zero pivot).
void solve_checked(KSP ksp, Vec b, Vec x, const std::string& what);

} // namespace lcefsi::petsc

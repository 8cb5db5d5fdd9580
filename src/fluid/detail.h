// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// Small helpers shared by the FluidSolver's translation units (not part of
// the solver's interface).
#pragma once

#include "fluid/FluidSolver.h"

namespace lcefsi::fluid::detail
{
using ac::Block;
using ac::State;
using ac::Vec3d;
using Idx = Idx3;

inline Vec3d v3(const Vec3& a)
{
  return {a[0], a[1], a[2]};
}

/// c moved by `by` cells along direction d
inline Idx shifted(Idx c, int d, int by)
{
  c[d] += by;
  return c;
}
} // namespace lcefsi::fluid::detail

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [plate] The cubic B-spline bases of Eqs. (11)-(12).
#include "plate/bspline.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace lcefsi::plate;

TEST(PlateBasis, FreeBasisIsAPartitionOfUnity)
{
  SplineBasis1D b(2.0, 5, false);
  EXPECT_EQ(b.size(), 8);
  for (int i = 0; i <= 50; ++i)
  {
    const double x = 2.0 * i / 50;
    double s0 = 0, s1 = 0, s2 = 0, sx = 0;
    for (int d = 0; d < 3; ++d)
    {
      const auto v = b.evaluate(x, d);
      for (int k = 0; k < v.count; ++k)
        (d == 0 ? s0 : d == 1 ? s1 : s2) += v.value[k];
      if (d == 0)
        for (int k = 0; k < v.count; ++k)
          sx += v.value[k] * (v.index[k] - 1) * 0.4; // node positions
    }
    EXPECT_NEAR(s0, 1.0, 1e-14) << x;
    EXPECT_NEAR(s1, 0.0, 1e-13) << x;
    EXPECT_NEAR(s2, 0.0, 1e-12) << x;
    EXPECT_NEAR(sx, x, 1e-14) << x; // linear precision
  }
}

TEST(PlateBasis, ClampedBasisVanishesWithZeroSlopeAtTheClamp)
{
  SplineBasis1D b(1.0, 4, true);
  EXPECT_EQ(b.size(), 5);
  const auto v = b.evaluate(0.0, 0), d = b.evaluate(0.0, 1);
  for (int k = 0; k < v.count; ++k)
    EXPECT_NEAR(v.value[k], 0.0, 1e-15) << "index " << v.index[k];
  for (int k = 0; k < d.count; ++k)
    EXPECT_NEAR(d.value[k], 0.0, 1e-14) << "index " << d.index[k];
  // ... and is not identically zero: the combination of Eq. (11) has
  // curvature at x = 0.
  const auto c = b.evaluate(0.0, 2);
  EXPECT_GT(std::abs(c.value[0]), 1.0);
}

TEST(PlateBasis, IntegralsAreExact)
{
  // int_0^L sum_i phi_i = L (partition of unity); mass matrix row sums too.
  SplineBasis1D b(3.0, 6, false);
  double s = 0.0;
  for (double v : integrate(b, 0))
    s += v;
  EXPECT_NEAR(s, 3.0, 1e-13);
  const Band1D m = integrate_product(b, 0, 0);
  double total = 0.0;
  for (int i = 0; i < m.size(); ++i)
    for (int j = 0; j < m.size(); ++j)
      total += m(i, j);
  EXPECT_NEAR(total, 3.0, 1e-13);
  // int (sum phi_i'')(sum phi_j'') = 0 since the sum is constant.
  const Band1D k = integrate_product(b, 2, 2);
  double kt = 0.0;
  for (int i = 0; i < k.size(); ++i)
    for (int j = 0; j < k.size(); ++j)
      kt += k(i, j);
  EXPECT_NEAR(kt, 0.0, 1e-9);
}

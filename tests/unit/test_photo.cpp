// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [photo] Beer-Lambert absorption, photostrain tensor and Dunn's bilayer
// (paper Eqs. 1-5), against closed forms and independent quadrature.
#include "photo/photostrain.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <vector>

using namespace lcefsi::photo;

namespace
{
/// Composite 5-point Gauss-Legendre over [a, b] with n panels.
template <typename F>
double gauss(F f, double a, double b, int n)
{
  const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831,
                       -0.9061798459386640, 0.9061798459386640};
  const double w[5]
      = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
         0.2369268850561891, 0.2369268850561891};
  const double hp = (b - a) / n;
  double s = 0.0;
  for (int p = 0; p < n; ++p)
  {
    const double c = a + (p + 0.5) * hp;
    for (int q = 0; q < 5; ++q)
      s += 0.5 * hp * w[q] * f(c + 0.5 * hp * x[q]);
  }
  return s;
}

std::vector<double> depth_ratios()
{
  // d/h from 0.01 to 100, 41 values, log-spaced.
  std::vector<double> r;
  for (int i = 0; i <= 40; ++i)
    r.push_back(std::pow(10.0, -2.0 + 4.0 * i / 40.0));
  return r;
}
} // namespace

TEST(Photo, AttenuationIsBeerLambert)
{
  const double h = 50e-6, d = 10e-6;
  EXPECT_DOUBLE_EQ(attenuation(-0.5 * h, h, d), 1.0);
  EXPECT_NEAR(attenuation(-0.5 * h + d, h, d), std::exp(-1.0), 1e-15);
  EXPECT_NEAR(attenuation(0.5 * h, h, d), std::exp(-5.0), 1e-15);
  EXPECT_NEAR(profile_strain(-0.5 * h, h, d, 0.01), -0.01, 1e-17);
}

TEST(Photo, ProfileMomentsMatchQuadrature)
{
  // The closed-form moments against 1000-point composite Gauss quadrature,
  // which is accurate to ~1e-15 even for the steepest profile (d/h = 0.01).
  const double h = 50e-6, eps = 0.01;
  for (double r : depth_ratios())
  {
    const double d = r * h;
    auto e = [&](double z) { return profile_strain(z, h, d, eps); };
    const double m0 = gauss(e, -h / 2, h / 2, 200);
    const double m1
        = gauss([&](double z) { return e(z) * z; }, -h / 2, h / 2, 200);
    const auto m = profile_moments(h, d, eps);
    EXPECT_NEAR(m[0] / m0, 1.0, 1e-12) << "d/h = " << r;
    EXPECT_NEAR(m[1] / m1, 1.0, 1e-10) << "d/h = " << r;
  }
}

TEST(Photo, BilayerReproducesForceAndMomentToRoundOff)
{
  // Dunn's bilayer is defined by equal force and first moment, Eq. (5).
  // The first moment about the mid-plane cancels for d >> h (relative size
  // ~ h/(6d)), which costs up to 3 digits at d/h = 100: tolerance 1e-12.
  const double h = 50e-6, eps = 0.01;
  for (double r : depth_ratios())
  {
    const double d = r * h;
    const auto b = dunn_bilayer(h, d, eps);
    const auto mp = profile_moments(h, d, eps);
    const auto mb = bilayer_moments(b, h);
    EXPECT_NEAR(mb[0] / mp[0], 1.0, 1e-14) << "d/h = " << r;
    EXPECT_NEAR(mb[1] / mp[1], 1.0, 1e-12) << "d/h = " << r;
  }
}

TEST(Photo, BilayerIsTheLiteralFormulaOfTheSeed)
{
  // Eq. (5) as printed, where it neither overflows nor cancels (h/d = 2).
  const double h = 50e-6, d = 25e-6, eps = 0.02;
  const double E = std::exp(h / d);
  const double eps_pl
      = d * (E - 1) * (E - 1) * eps / (2 * (d * (E - 1) - h) * E);
  const double h1 = 2 * (d * (E - 1) - h) / (E - 1);
  const auto b = dunn_bilayer(h, d, eps);
  EXPECT_NEAR(b.strain / eps_pl, 1.0, 1e-14);
  EXPECT_NEAR(b.h1 / h1, 1.0, 1e-14);
}

TEST(Photo, BilayerLimits)
{
  const double h = 50e-6, eps = 0.01;
  // d >> h: h1 = h (1 - h/(6d) + ...), eps_pl = eps_ps (1 - h/(3d) + ...).
  for (double r : {1e2, 1e3, 1e4})
  {
    const auto b = dunn_bilayer(h, r * h, eps);
    EXPECT_NEAR(b.h1 / h, 1.0 - 1.0 / (6 * r), 1.0 / (r * r)) << r;
    EXPECT_NEAR(b.strain / eps, 1.0 - 1.0 / (3 * r), 1.0 / (r * r)) << r;
  }
  // d << h: h1 -> 2d, eps_pl -> eps_ps/2; exp(h/d) would overflow at 1e-4.
  for (double r : {1e-2, 1e-3, 1e-4})
  {
    const auto b = dunn_bilayer(h, r * h, eps);
    ASSERT_TRUE(std::isfinite(b.h1) && std::isfinite(b.strain));
    EXPECT_NEAR(b.h1 / (2 * r * h), 1.0, 1e-12) << r;
    EXPECT_NEAR(b.strain / (eps / 2), 1.0, 1e-12) << r;
  }
}

TEST(Photo, PolarizationFactorsByHand)
{
  auto f0 = polarization_factors(0.0);
  EXPECT_NEAR(f0[0], 1.0, 1e-15);
  EXPECT_NEAR(f0[1], -0.5, 1e-15);
  EXPECT_NEAR(f0[2], 0.0, 1e-15);
  // 45 degrees: (sqrt(2)/8) (1, 1, 3)
  auto f45 = polarization_factors(std::numbers::pi / 4);
  const double s = std::sqrt(2.0) / 8.0;
  EXPECT_NEAR(f45[0], s, 1e-15);
  EXPECT_NEAR(f45[1], s, 1e-15);
  EXPECT_NEAR(f45[2], 3 * s, 1e-15);
  // 90 degrees: |cos| = 0, no absorption, no strain.
  for (double v : polarization_factors(std::numbers::pi / 2))
    EXPECT_NEAR(v, 0.0, 1e-15);
}

TEST(Photo, PolarizationTensorIsRotatedVolumeConservingUniaxial)
{
  // (2) is |cos t| R(t) diag(1, -1/2) R(t)^T: eigenvalues |cos t| (1, -1/2)
  // with the principal axis along the polarisation; with eps_zz = -1/2 the
  // trace vanishes (volume conserved).
  for (int i = 0; i <= 36; ++i)
  {
    const double t = -std::numbers::pi + 2 * std::numbers::pi * i / 36.0;
    const auto f = polarization_factors(t);
    const double a = std::abs(std::cos(t));
    const double tr = f[0] + f[1];
    const double det = f[0] * f[1] - f[2] * f[2];
    EXPECT_NEAR(tr, 0.5 * a, 1e-15) << t;
    EXPECT_NEAR(det, -0.5 * a * a, 1e-15) << t;
    EXPECT_NEAR(tr + (-0.5 * a), 0.0, 1e-15) << t;
    // principal direction (cos t, sin t) with eigenvalue |cos t|
    const double c = std::cos(t), sn = std::sin(t);
    EXPECT_NEAR(f[0] * c + f[2] * sn, a * c, 1e-15) << t;
    EXPECT_NEAR(f[2] * c + f[1] * sn, a * sn, 1e-15) << t;
  }
}

TEST(Photo, ResultantsArePlaneStressIntegrals)
{
  // N and M by quadrature of sigma = C eps_ph(z) and sigma z.
  const Material mat{2e9, 0.33};
  const double h = 50e-6, d = 10e-6, eps = 0.01, theta = 0.3;
  const auto r = resultants(mat, profile_moments(h, d, eps), theta);
  const auto f = polarization_factors(theta);
  const double c
      = mat.youngs_modulus / (1 - mat.poisson_ratio * mat.poisson_ratio);
  const double nu = mat.poisson_ratio;
  const double g = mat.youngs_modulus / (2 * (1 + nu));
  auto sig = [&](int i, double z)
  {
    const double e = profile_strain(z, h, d, eps);
    if (i == 0)
      return c * (f[0] + nu * f[1]) * e;
    if (i == 1)
      return c * (nu * f[0] + f[1]) * e;
    return g * 2 * f[2] * e; // G * gamma_xy
  };
  for (int i = 0; i < 3; ++i)
  {
    const double n
        = gauss([&](double z) { return sig(i, z); }, -h / 2, h / 2, 200);
    const double m
        = gauss([&](double z) { return sig(i, z) * z; }, -h / 2, h / 2, 200);
    EXPECT_NEAR(r.force[i] / n, 1.0, 1e-12) << i;
    EXPECT_NEAR(r.moment[i] / m, 1.0, 1e-10) << i;
  }
}

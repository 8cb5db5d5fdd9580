// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [fluid] Sader's hydrodynamic function of a thin blade and his cantilever
// theory (the reference of the 3-D film in a fluid).
#include "../common/potential_plate.h"
#include "fluid/stokes_cylinder.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace lcefsi::fluid;

TEST(FluidSader, BladeFunctionIsBrumleysTable)
{
  // Sader's closed form (his Omega fit to Tuck's numerical solution times
  // the exact circular function) against the published table of the thin
  // blade (tests/data/brumley2010_gamma_thin_rectangle.csv). Sader states
  // his fit to better than 0.1 %; with the misprinted N_i coefficient
  // -0.000045510 that public codes carry, Gamma_i is 0.14 % off at
  // Re = 1000, so 0.1 % tells the two apart.
  std::ifstream in(std::string(LCEFSI_TEST_DATA_DIR)
                   + "/brumley2010_gamma_thin_rectangle.csv");
  std::string line;
  int rows = 0;
  double worst_r = 0.0, worst_i = 0.0;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#' || line.rfind("log10", 0) == 0)
      continue;
    std::stringstream ss(line);
    std::string a, b, c;
    std::getline(ss, a, ',');
    std::getline(ss, b, ',');
    std::getline(ss, c, ',');
    const double re = std::pow(10.0, std::stod(a));
    const stokes::cplx g = stokes::hydrodynamic_function_rectangle(re);
    const double er = g.real() / std::stod(b) - 1.0;
    const double ei = g.imag() / std::stod(c) - 1.0;
    worst_r = std::max(worst_r, std::abs(er));
    worst_i = std::max(worst_i, std::abs(ei));
    EXPECT_LT(std::abs(er), 1e-3) << "Re " << re;
    EXPECT_LT(std::abs(ei), 1e-3) << "Re " << re;
    ++rows;
  }
  EXPECT_EQ(rows, 13);
  std::printf("blade Gamma against Brumley et al. (2010), Re 1e-3 .. 1e3: "
              "worst %.3f %% (real), %.3f %% (imaginary)\n",
              100 * worst_r, 100 * worst_i);
}

TEST(FluidSader, CantileverTheory)
{
  // The default LCE film (b = 1 mm, 50 um, 1000 kg/m^3, 465.44 Hz in
  // vacuum) in water at 20 C and in air at 1 atm.
  const double b = 1e-3, m = 1000.0 * 50e-6 * b, f_vac = 465.44;
  for (const auto [rho, mu] : {std::array<double, 2>{998.2, 1.002e-3},
                               std::array<double, 2>{1.204, 1.81e-5}})
  {
    const auto c = stokes::sader_cantilever(rho, mu, b, m, f_vac);
    // the fixed point: f_R is the frequency its own Gamma_r gives
    const double w = 2 * std::numbers::pi * c.resonance_hz;
    const auto g
        = stokes::hydrodynamic_function_rectangle(rho * w * b * b / (4 * mu));
    EXPECT_NEAR(c.resonance_hz, f_vac / std::sqrt(1 + c.mass_ratio * g.real()),
                1e-12 * f_vac);
    EXPECT_NEAR(c.mass_ratio, std::numbers::pi * rho * b * b / (4 * m),
                1e-14 * c.mass_ratio);
    // Q from its definition: the modal mass (1 + T Gamma_r) over the
    // damping T Gamma_i
    EXPECT_NEAR(c.quality_factor,
                (1.0 + c.mass_ratio * g.real()) / (c.mass_ratio * g.imag()),
                1e-12 * c.quality_factor);
    std::printf("rho %.4g kg/m^3: T %.4g, f_R %.3f Hz (%.4f of vacuum), Re "
                "%.1f, Gamma %.4f + %.4fi, Q %.2f\n",
                rho, c.mass_ratio, c.resonance_hz, c.resonance_hz / f_vac,
                c.reynolds, c.gamma.real(), c.gamma.imag(), c.quality_factor);
  }
}

// The potential-flow reference of the 2-D coupled verification (the clamped
// film's added mass, tests/common/potential_plate.h) on shapes with a
// closed form: a rigid film (phi = 1) has the half of the flat plate's
// classic rho pi L^2 per width (Lamb, Hydrodynamics, Sec. 71; Newman 1977,
// Sec. 4.13); phi(x) = 4 (x / L)^2 - 1 is U_2 of the image plate, b pi rho
// L^2 / 6; their sum 4 (x / L)^2 the sum of both (U_0 and U_2 are
// orthogonal). To 1e-12: the quadrature is exact on these polynomials. And
// the clamped beam's first mode (Euler-Bernoulli, the main job's film,
// 5 mm x 1 mm x 50 um, 1000 kg/m^3, in air of 1.2041 kg/m^3): 0.08966 of
// its modal mass, converged in the series to 1e-8 (10 terms to 80).
TEST(FluidPotentialPlate, ClampedFilmAddedMass)
{
  const double L = 5e-3, b = 1e-3, rho = 1.2041, pi = std::numbers::pi;
  const double rigid = lcefsi::test::clamped_plate_added_mass(
      [](double) { return 1.0; }, L, b, rho);
  EXPECT_NEAR(rigid / (0.5 * rho * pi * L * L * b), 1.0, 1e-12);
  const double u2 = lcefsi::test::clamped_plate_added_mass(
      [&](double x) { return 4.0 * (x / L) * (x / L) - 1.0; }, L, b, rho);
  EXPECT_NEAR(u2 / (rho * pi * L * L * b / 6.0), 1.0, 1e-12);
  const double both = lcefsi::test::clamped_plate_added_mass(
      [&](double x) { return 4.0 * (x / L) * (x / L); }, L, b, rho);
  EXPECT_NEAR(both / (rigid + u2), 1.0, 1e-12);
  // the beam's first mode, beta L = 1.87510407
  const double bl = 1.8751040687119611;
  const double s
      = (std::cosh(bl) + std::cos(bl)) / (std::sinh(bl) + std::sin(bl));
  auto mode = [&](double x)
  {
    const double k = bl / L;
    return std::cosh(k * x) - std::cos(k * x)
           - s * (std::sinh(k * x) - std::sin(k * x));
  };
  // the beam mode's integral of phi^2 over [0, L] is L (tip value 2)
  const double modal_mass = 1000.0 * 50e-6 * b * L;
  const double ratio
      = lcefsi::test::clamped_plate_added_mass(mode, L, b, rho) / modal_mass;
  const double coarse
      = lcefsi::test::clamped_plate_added_mass(mode, L, b, rho, 10)
        / modal_mass;
  std::printf("clamped film: added mass %.8f of the modal mass (10 terms "
              "%.8f)\n",
              ratio, coarse);
  EXPECT_NEAR(ratio, 0.0896578, 1e-6);
  EXPECT_NEAR(coarse, ratio, 1e-7);
  // the fluid-loaded first mode: in one beam mode the Rayleigh quotient
  // above; the second mode's coupling (m_a12 = 0.0632 of the modal mass)
  // lowers it further, and more modes change it below 1e-6
  const double one
      = lcefsi::test::clamped_plate_loaded_mode(L, b, rho, 1000.0 * 50e-6, 1);
  const double four
      = lcefsi::test::clamped_plate_loaded_mode(L, b, rho, 1000.0 * 50e-6, 4);
  const double six
      = lcefsi::test::clamped_plate_loaded_mode(L, b, rho, 1000.0 * 50e-6, 6);
  std::printf("fluid-loaded first mode: (f_vac / f)^2 - 1 = %.7f (one mode "
              "%.7f, six %.7f)\n",
              four, one, six);
  EXPECT_NEAR(one, ratio, 1e-6);
  EXPECT_GT(four, one + 5e-5);
  EXPECT_NEAR(six, four, 1e-6);
}

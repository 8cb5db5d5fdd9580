// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [plate] The cubic B-spline Kirchhoff plate against published frequencies,
// beam theory and closed-form photo-bending.
#include "../common/ConvergenceTable.h"
#include "../common/csv.h"
#include "../common/plate_helpers.h"
#include "common/error.h"
#include "common/petsc.h"
#include "photo/photostrain.h"
#include "plate/SplinePlate.h"
#include "plate/modes.h"

#include <cmath>
#include <gtest/gtest.h>
#include <petscksp.h>

using namespace lcefsi;
using namespace lcefsi::plate;

namespace
{
/// lambda_i = omega_i a^2 sqrt(rho h / D) of a plate, first n modes.
std::vector<double> lambdas(const PlateGeometry& g, std::array<int, 2> n,
                            int n_modes)
{
  SplinePlate p(g, n);
  const double D = p.flexural_rigidity();
  std::vector<double> l;
  for (auto& m : natural_modes(p, n_modes))
    l.push_back(m.omega * g.length * g.length
                * std::sqrt(g.density * g.thickness / D));
  return l;
}

PlateGeometry square(double nu)
{
  return {1e-2, 1e-2, 1e-4, 1000.0, 2e9, nu, 0.0};
}

/// A spline plate whose stiffness is shifted to K - s M: indefinite for s
/// above its lowest eigenvalue (a defective operator, for the mode solver).
class ShiftedPlate final : public Plate
{
public:
  ShiftedPlate(const PlateGeometry& g, std::array<int, 2> n, double s)
      : _p(g, n)
  {
    MatDuplicate(_p.stiffness(), MAT_COPY_VALUES, _k.out());
    MatAXPY(_k, -s, _p.mass(), SUBSET_NONZERO_PATTERN);
  }
  ShiftedPlate(const ShiftedPlate&) = delete;
  ShiftedPlate& operator=(const ShiftedPlate&) = delete;
  ShiftedPlate(ShiftedPlate&&) = delete;
  ShiftedPlate& operator=(ShiftedPlate&&) = delete;
  ~ShiftedPlate() override = default;
  MPI_Comm comm() const override { return _p.comm(); }
  std::int64_t size() const override { return _p.size(); }
  Mat mass() const override { return _p.mass(); }
  Mat stiffness() const override { return _k; }
  Mat damping() const override { return _p.damping(); }
  petsc::OwnedVec create_vector() const override { return _p.create_vector(); }
  void photo_moment_load(std::array<double, 3> m, Vec f) const override
  {
    _p.photo_moment_load(m, f);
  }
  void pressure_load(const std::function<double(Point)>& p,
                     Vec f) const override
  {
    _p.pressure_load(p, f);
  }
  petsc::OwnedMat evaluation_matrix(std::span<const Point> x) const override
  {
    return _p.evaluation_matrix(x);
  }
  double evaluate(Vec w, Point x) const override { return _p.evaluate(w, x); }
  std::array<double, 2> extent() const override { return _p.extent(); }

private:
  SplinePlate _p;
  petsc::OwnedMat _k;
};

} // namespace

// A negative eigenvalue of K x = lambda M x is a defect (an indefinite or
// singular stiffness) and is reported as one, never clamped to omega = 0.
TEST(PlateModes, NegativeEigenvalueIsReported)
{
  const PlateGeometry g = square(0.3);
  const double omega1 = natural_modes(SplinePlate(g, {8, 8}), 1)[0].omega;
  // K - 0.5 omega1^2 M: positive, its lowest omega is omega1 / sqrt(2)
  const auto shifted
      = natural_modes(ShiftedPlate(g, {8, 8}, 0.5 * omega1 * omega1), 2);
  EXPECT_NEAR(shifted[0].omega, omega1 / std::sqrt(2.0), 1e-8 * omega1);
  // K - 2 omega1^2 M: its lowest eigenvalue is -omega1^2
  try
  {
    natural_modes(ShiftedPlate(g, {8, 8}, 2.0 * omega1 * omega1), 2);
    ADD_FAILURE() << "an indefinite stiffness gave modes";
  }
  catch (const Divergence& e)
  {
    EXPECT_NE(std::string(e.what()).find("singular or indefinite"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(angular_frequency(0.0, 0, "test"), Divergence);
  EXPECT_DOUBLE_EQ(angular_frequency(4.0, 0, "test"), 2.0);
}

TEST(PlateSpline, SquareCantileverAgainstLeissa)
{
  const auto ref = test::read_csv(std::string(LCEFSI_TEST_DATA_DIR)
                                  + "/square_cantilever_plate.csv");
  const auto& leissa = ref.at("leissa_ritz");
  const auto& conv = ref.at("converged");
  // N = 8 (the paper's resolution): within 1 % of Leissa's Ritz values.
  // The spline Galerkin method is conforming, so its values are upper
  // bounds too: none may fall below the converged values (which carry 5
  // significant digits, hence the 2e-5 slack).
  const auto l8 = lambdas(square(0.3), {8, 8}, 5);
  for (int i = 0; i < 5; ++i)
  {
    std::printf("N = 8  mode %d  lambda %.5f  Leissa %.3f (%+.2f %%)  "
                "converged %.4f (%+.3f %%)\n",
                i + 1, l8[i], leissa[i], 100 * (l8[i] / leissa[i] - 1), conv[i],
                100 * (l8[i] / conv[i] - 1));
    EXPECT_LT(std::abs(l8[i] / leissa[i] - 1.0), 0.01) << "mode " << i + 1;
    EXPECT_GT(l8[i] / conv[i], 1.0 - 2e-5) << "mode " << i + 1;
  }
  // N = 16: within 0.1 % of the converged values, still from above.
  const auto l16 = lambdas(square(0.3), {16, 16}, 5);
  for (int i = 0; i < 5; ++i)
  {
    std::printf("N = 16 mode %d  lambda %.5f  converged %.4f (%+.4f %%)\n",
                i + 1, l16[i], conv[i], 100 * (l16[i] / conv[i] - 1));
    EXPECT_LT(std::abs(l16[i] / conv[i] - 1.0), 1e-3) << "mode " << i + 1;
    EXPECT_GT(l16[i] / conv[i], 1.0 - 2e-5) << "mode " << i + 1;
    EXPECT_LE(l16[i], l8[i] * (1 + 1e-12)) << "not monotone, mode " << i + 1;
  }
}

TEST(PlateSpline, SquareCantileverConvergenceOrder)
{
  // Observed order of lambda_1 (self-convergence against N = 64). Cubic
  // splines would give O(h^4) for a smooth solution (see the strip below);
  // the square's clamped-free corners carry corner singularities that cap
  // it: observed 2.0-2.2 (the C0-IP FE plate shows 1.67 for P2 and 2.09
  // for P3 on the same problem, test_fe_plate.cpp). Assert the observed
  // order minus 0.2.
  const double l64 = lambdas(square(0.3), {64, 64}, 1)[0];
  test::ConvergenceTable t("square cantilever, lambda_1 - lambda_1(N=64)");
  for (int n : {4, 8, 16})
    t.add(n, lambdas(square(0.3), {n, n}, 1)[0] - l64);
  t.print();
  EXPECT_GT(t.fitted_order(), 1.8);
}

TEST(PlateSpline, SmoothStripConvergesAtDesignOrder)
{
  // nu = 0: a strip bends as an Euler-Bernoulli beam with EI = D b exactly
  // (no anticlastic coupling, no corner singularity), lambda_1 = 1.87510^2.
  // Galerkin cubic splines: eigenvalue error O(h^4).
  const auto beam = test::read_csv(std::string(LCEFSI_TEST_DATA_DIR)
                                   + "/cantilever_beam_eigenvalues.csv");
  const double bl2 = beam.at("betaL_squared")[0];
  PlateGeometry g{1e-2, 1e-3, 1e-5, 1000.0, 2e9, 0.0, 0.0};
  test::ConvergenceTable t("strip nu = 0, |lambda_1 - 1.87510^2|");
  for (int n : {2, 4, 8})
    t.add(n, std::abs(lambdas(g, {n, 2}, 1)[0] - bl2));
  t.print();
  EXPECT_GT(t.fitted_order(), 3.8);
}

TEST(PlateSpline, NarrowStripIsAnEulerBernoulliBeam)
{
  // a/b = 10: lambda_1 lies between the beam with EI = E h^3 b / 12
  // (1.87510^2 sqrt(1 - nu^2)) and the plate strip with EI = D b (1.87510^2),
  // close to the former: the free long edges let the strip bend
  // anticlastically except in a clamp boundary layer of length ~ b.
  const auto beam = test::read_csv(std::string(LCEFSI_TEST_DATA_DIR)
                                   + "/cantilever_beam_eigenvalues.csv");
  const double bl2 = beam.at("betaL_squared")[0]; // 3.51601527
  const double nu = 0.3;
  PlateGeometry g{1e-2, 1e-3, 1e-5, 1000.0, 2e9, nu, 0.0};
  const double l = lambdas(g, {32, 4}, 1)[0];
  const double lo = bl2 * std::sqrt(1 - nu * nu);
  std::printf("strip a/b = 10: lambda_1 = %.5f, beam %.5f, plate strip %.5f "
              "(%+.3f %% from the beam)\n",
              l, lo, bl2, 100 * (l / lo - 1));
  EXPECT_GT(l, lo);
  EXPECT_LT(l, bl2);
  // Measured: 0.7 % above the beam at a/b = 10 (0.13 % of which is the
  // discretisation); the clamp layer correction scales like b/a.
  EXPECT_LT(l / lo - 1.0, 0.01);
}

TEST(PlateSpline, UniformPhotoMomentBendsExactly)
{
  // nu = 0, M_ph = (M, 0, 0): D w_xx = -M, w = -M x^2 / (2 D), which the
  // cubic spline space contains: the Galerkin solution is exact to round-off.
  PlateGeometry g{5e-3, 1e-3, 50e-6, 1000.0, 2e9, 0.0, 0.0};
  SplinePlate p(g, {8, 8});
  const double M = 2.5e-3; // N
  dolfinx::la::petsc::Vector f(p.create_vector().release(), false);
  p.photo_moment_load({M, 0.0, 0.0}, f.vec());
  auto w = test::solve_static(p, f.vec());
  const double D = p.flexural_rigidity();
  const double tip = M * g.length * g.length / (2 * D);
  double worst = 0.0;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 4; ++j)
    {
      const double x = g.length * i / 10, y = g.width * j / 4;
      const double exact = -M * x * x / (2 * D);
      worst = std::max(worst, std::abs(p.evaluate(w.vec(), {x, y}) - exact));
    }
  std::printf("uniform photo-moment: worst |w - exact| / tip = %.2e\n",
              worst / tip);
  EXPECT_LT(worst / tip, 1e-10);
}

TEST(PlateSpline, PhotoBentStripMatchesBeamTheory)
{
  // nu = 0.33, the paper's photostrain (theta = 0): away from the clamp a
  // free strip takes the curvature kappa_x = -12 m1 / h^3 (m1 = int eps_ph z
  // dz; M_x = M_y = 0 there), so w_tip = -6 m1 a^2 / h^3. The clamp
  // suppresses the anticlastic curvature over a length ~ b, so the error
  // falls like b/a.
  const double h = 50e-6, d = 10e-6, eps = 0.01, nu = 0.33;
  const auto m = photo::profile_moments(h, d, eps);
  double previous = 1.0;
  for (double ratio : {10.0, 20.0})
  {
    PlateGeometry g{5e-3, 5e-3 / ratio, h, 1000.0, 2e9, nu, 0.0};
    SplinePlate p(g, {static_cast<int>(4 * ratio), 4});
    const auto r = photo::resultants({g.youngs_modulus, nu}, m, 0.0);
    dolfinx::la::petsc::Vector f(p.create_vector().release(), false);
    p.photo_moment_load(r.moment, f.vec());
    auto w = test::solve_static(p, f.vec());
    const double beam = -6.0 * m[1] * g.length * g.length / (h * h * h);
    const double tip = p.evaluate(w.vec(), {g.length, 0.5 * g.width});
    const double err = std::abs(tip / beam - 1.0);
    std::printf("photo-bent strip a/b = %g: tip %.6e m, beam %.6e m, "
                "relative difference %.3e\n",
                ratio, tip, beam, err);
    // Measured 1.2e-2 at a/b = 10 and 6e-3 at 20: allow 2 % and 1 %.
    EXPECT_LT(err, 0.2 / ratio);
    EXPECT_LT(err, previous);
    previous = err;
  }
}

TEST(PlateSpline, PressureLoadAndEvaluationAreAdjoint)
{
  // H (evaluation at points) and the pressure load are consistent: H^T of a
  // unit pressure sampled on a fine midpoint grid, times the cell area, is a
  // quadrature of f = int phi dA (midpoint rule, error O(h^2)).
  PlateGeometry g{5e-3, 1e-3, 50e-6, 1000.0, 2e9, 0.33, 0.0};
  SplinePlate p(g, {8, 4});
  dolfinx::la::petsc::Vector f(p.create_vector().release(), false);
  p.pressure_load([](Point) { return 1.0; }, f.vec());
  // Midpoint rule over a fine grid of points with H: sum_k H_k dA -> f.
  const int nx = 400, ny = 80;
  std::vector<Point> pts;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      pts.push_back({(i + 0.5) * g.length / nx, (j + 0.5) * g.width / ny});
  const petsc::OwnedMat H = p.evaluation_matrix(pts);
  petsc::OwnedVec ones, hf;
  MatCreateVecs(H, nullptr, ones.out());
  VecSet(ones, g.length * g.width / (nx * ny));
  VecDuplicate(f.vec(), hf.out());
  MatMultTranspose(H, ones, hf);
  VecAXPY(hf, -1.0, f.vec());
  PetscReal diff, ref;
  VecNorm(hf, NORM_INFINITY, &diff);
  VecNorm(f.vec(), NORM_INFINITY, &ref);
  // midpoint rule error O(h^2) with h = L/400: ~1e-5 relative
  EXPECT_LT(diff / ref, 1e-4);
}

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [plate] The FE plate (C0 interior penalty on Lagrange P2/P3, UFL forms
// solved by DOLFINx) against Leissa's table, the converged values of two
// discretisations, the spline plate, the HHJ mixed form, closed-form photo-
// bending and the beam; on 1 and 2 ranks.
#include "../common/ConvergenceTable.h"
#include "../common/csv.h"
#include "../common/plate_helpers.h"
#include "common/error.h"
#include "plate/FePlate.h"
#include "plate/SplinePlate.h"
#include "plate/film_mesh.h"
#include "plate/modes.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace lcefsi;
using namespace lcefsi::plate;

namespace
{
PlateGeometry square(double nu)
{
  return {1e-2, 1e-2, 1e-4, 1000.0, 2e9, nu, 0.0};
}

double rigidity(const PlateGeometry& g)
{
  return g.youngs_modulus * std::pow(g.thickness, 3)
         / (12.0 * (1.0 - g.poisson_ratio * g.poisson_ratio));
}

/// Om_k = omega_k a^2 sqrt(rho h / D), a the length
std::vector<double> scaled(const PlateGeometry& g, std::vector<double> omega)
{
  for (double& o : omega)
    o *= g.length * g.length * std::sqrt(g.density * g.thickness / rigidity(g));
  return omega;
}

FilmMesh film_mesh(MPI_Comm comm, const PlateGeometry& g, int n,
                   CellShape cell = CellShape::Triangle,
                   FilmShape::Kind kind = FilmShape::Kind::Rectangle)
{
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank != 0)
    return {};
  FilmShape s;
  s.kind = kind;
  s.length = g.length;
  s.width = g.width;
  s.tip_width = 0.5 * g.width;
  s.hole_centre = {0.5 * g.length, 0.5 * g.width};
  s.hole_radius = 0.25 * std::min(g.length, g.width);
  FilmMeshOptions o;
  o.divisions
      = {n, std::max(1, static_cast<int>(std::lround(n * g.width / g.length)))};
  o.cell = cell;
  return generate_film_mesh(s, o);
}

std::vector<double> fe_om(MPI_Comm comm, const PlateGeometry& g, int n,
                          int degree, int modes = 5,
                          CellShape cell = CellShape::Triangle,
                          FilmShape::Kind kind = FilmShape::Kind::Rectangle)
{
  const FePlate p(comm, g, film_mesh(comm, g, n, cell, kind), {degree, 0.0},
                  "test mesh");
  std::vector<double> omega;
  for (const auto& m : natural_modes(p, modes))
    omega.push_back(m.omega);
  return scaled(g, omega);
}

std::vector<double> spline_om(const PlateGeometry& g, int n)
{
  const SplinePlate p(g, {n, n});
  std::vector<double> omega;
  for (const auto& m : natural_modes(p, 5))
    omega.push_back(m.omega);
  return scaled(g, omega);
}

/// All entries of a (distributed) vector, on every rank
Eigen::VectorXd gathered(Vec v)
{
  petsc::OwnedScatter scatter;
  petsc::OwnedVec all;
  VecScatterCreateToAll(v, scatter.out(), all.out());
  VecScatterBegin(scatter, v, all, INSERT_VALUES, SCATTER_FORWARD);
  VecScatterEnd(scatter, v, all, INSERT_VALUES, SCATTER_FORWARD);
  return test::dense(all);
}

std::vector<double> column(const std::string& name)
{
  return test::read_csv(std::string(LCEFSI_TEST_DATA_DIR)
                        + "/square_cantilever_plate.csv")
      .at(name);
}
} // namespace

TEST(PlateFe, SquareCantileverAgainstLeissa)
{
  // Leissa's Ritz values are upper bounds; the converged values (CIP P3 and
  // HHJ agreeing) lie 0.2-0.7 % below them. P3 on 16 x 16 (2.9k unknowns)
  // and P2 on 32 x 32 (4.9k) must lie within 1 % of Leissa and below it,
  // and within the measured distance (with a factor 2) of the converged
  // values: 1.4e-4 (P3) and 2.5e-3 (P2), both from above.
  const auto leissa = column("leissa_ritz"), conv = column("converged");
  for (const auto& [degree, n, close] :
       {std::tuple{3, 16, 3e-4}, std::tuple{2, 32, 5e-3}})
  {
    const auto om = fe_om(MPI_COMM_WORLD, square(0.3), n, degree);
    for (int i = 0; i < 5; ++i)
    {
      std::printf("P%d %d x %d mode %d: Om %.5f, Leissa %.3f (%+.3f %%), "
                  "converged %.4f (%+.4f %%)\n",
                  degree, n, n, i + 1, om[i], leissa[i],
                  100 * (om[i] / leissa[i] - 1), conv[i],
                  100 * (om[i] / conv[i] - 1));
      EXPECT_LT(om[i], leissa[i]) << "mode " << i + 1;
      EXPECT_GT(om[i], 0.99 * leissa[i]) << "mode " << i + 1;
      EXPECT_LT(std::abs(om[i] / conv[i] - 1.0), close) << "mode " << i + 1;
    }
  }
}

TEST(PlateFe, CoarseMeshHasNoSpuriousModes)
{
  // A penalty too small lets the jumps of the slope cost too little: P3 on
  // 4 x 4 cells with alpha = 8 put two spurious modes (Om 18.9 and 21.3)
  // below mode 3 (21.28). With the default 8 (degree - 1) every one of the
  // first five lies above the converged values there, within 1 % for P3
  // and 8 % for P2 (measured at most 0.57 % and 7.0 %).
  const auto conv = column("converged");
  for (int degree : {2, 3})
  {
    const auto om = fe_om(MPI_COMM_WORLD, square(0.3), 4, degree);
    for (int i = 0; i < 5; ++i)
    {
      std::printf("P%d 4 x 4 mode %d: Om %.4f (%+.3f %%)\n", degree, i + 1,
                  om[i], 100 * (om[i] / conv[i] - 1));
      EXPECT_GT(om[i], conv[i] * (1 - 1e-4))
          << "P" << degree << " mode " << i + 1;
      EXPECT_LT(om[i], conv[i] * (degree == 3 ? 1.01 : 1.08))
          << "P" << degree << " mode " << i + 1;
    }
  }
}

TEST(PlateFe, SplineAndFeAgree)
{
  // Both converge to the same plate: P3 on 32 x 32 (11k unknowns) and
  // cubic splines on 32 x 32 (1.2k) agree to 0.1 % on all five modes.
  const auto fe = fe_om(MPI_COMM_WORLD, square(0.3), 32, 3);
  const auto sp = spline_om(square(0.3), 32);
  for (int i = 0; i < 5; ++i)
  {
    std::printf("mode %d: FE P3 %.5f, spline %.5f (%+.4f %%)\n", i + 1, fe[i],
                sp[i], 100 * (fe[i] / sp[i] - 1));
    EXPECT_LT(std::abs(fe[i] / sp[i] - 1.0), 1e-3) << "mode " << i + 1;
  }
}

TEST(PlateFe, ConvergenceOrderOfTheFirstMode)
{
  // Observed order of Om_1 from three meshes (Richardson, no reference
  // needed). CIP P_k eigenvalues converge as h^(2(k-1)) for smooth modes;
  // the square's clamped-free corners are singular and cap both degrees
  // near 2 (the spline plate sees 2.0-2.2 there too).
  for (const auto& [degree, n0, lo] :
       {std::tuple{2, 8, 1.5}, std::tuple{3, 4, 1.5}})
  {
    test::ConvergenceTable t("CIP P" + std::to_string(degree)
                             + ", Om_1(h) - Om_1(h/2)");
    std::vector<double> om;
    for (int n : {n0, 2 * n0, 4 * n0, 8 * n0})
      om.push_back(fe_om(MPI_COMM_WORLD, square(0.3), n, degree, 1)[0]);
    for (int i = 0; i < 3; ++i)
      t.add(n0 << i, std::abs(om[i] - om[i + 1]));
    t.print();
    EXPECT_GT(t.fitted_order(), lo) << "P" << degree;
    EXPECT_LT(t.fitted_order(), 4.5) << "P" << degree;
  }
}

TEST(PlateFe, HhjAndCipAgree)
{
  // Two independent discretisations of the same plate: HHJ_2 x P3 and CIP
  // P3, both on 16 x 16, agree to 0.1 % (each is within 1.5e-4 of the
  // converged values).
  const auto g = square(0.3);
  const auto cip = fe_om(MPI_COMM_WORLD, g, 16, 3);
  const auto hhj
      = scaled(g, hhj_frequencies(MPI_COMM_WORLD, g,
                                  film_mesh(MPI_COMM_WORLD, g, 16), 2, 5));
  for (int i = 0; i < 5; ++i)
  {
    std::printf("mode %d: CIP P3 %.5f, HHJ2 %.5f (%+.4f %%)\n", i + 1, cip[i],
                hhj[i], 100 * (cip[i] / hhj[i] - 1));
    EXPECT_LT(std::abs(cip[i] / hhj[i] - 1.0), 1e-3) << "mode " << i + 1;
  }
}

TEST(PlateFe, UniformPhotoMomentBendsExactly)
{
  // nu = 0, M_ph = (M, 0, 0): w = -M x^2 / (2 D) makes the total moment
  // vanish everywhere, so it solves the plate on any outline clamped at
  // x = 0; P2 and P3 hold x^2 and the consistent load (with its facet
  // terms) reproduces it to round-off: rectangle, taper, quadrilaterals,
  // a film with a hole (whose edge is free as well).
  PlateGeometry g{5e-3, 1e-3, 50e-6, 1000.0, 2e9, 0.0, 0.0};
  const double M = 2.5e-3, D = rigidity(g);
  const double tip = M * g.length * g.length / (2 * D);
  for (const auto& [degree, cell, kind] :
       {std::tuple{2, CellShape::Triangle, FilmShape::Kind::Rectangle},
        std::tuple{3, CellShape::Triangle, FilmShape::Kind::Tapered},
        std::tuple{2, CellShape::Quadrilateral, FilmShape::Kind::Tapered},
        std::tuple{3, CellShape::Triangle, FilmShape::Kind::Hole}})
  {
    const FePlate p(MPI_COMM_WORLD, g,
                    film_mesh(MPI_COMM_WORLD, g, 10, cell, kind), {degree, 0.0},
                    "test mesh");
    dolfinx::la::petsc::Vector f(p.create_vector().release(), false);
    p.photo_moment_load({M, 0.0, 0.0}, f.vec());
    auto w = test::solve_static(p, f.vec());
    double worst = 0.0;
    for (int i = 0; i <= 10; ++i)
    {
      const double x = g.length * i / 10;
      const double half = kind == FilmShape::Kind::Tapered
                              ? 0.5 * g.width * (1.0 - 0.5 * x / g.length)
                              : 0.5 * g.width;
      for (int j = -2; j <= 2; ++j)
      {
        const double y = 0.5 * g.width + half * j / 2.0;
        if (kind == FilmShape::Kind::Hole
            && std::hypot(x - 0.5 * g.length, y - 0.5 * g.width)
                   <= 0.26 * g.width)
          continue; // in the hole
        worst = std::max(
            worst, std::abs(p.evaluate(w.vec(), {x, y}) + M * x * x / (2 * D)));
      }
    }
    std::printf("uniform photo-moment, P%d %s %s: worst |w - exact| / tip = "
                "%.2e\n",
                degree, cell == CellShape::Triangle ? "triangles" : "quads",
                kind == FilmShape::Kind::Tapered ? "taper"
                : kind == FilmShape::Kind::Hole  ? "with a hole"
                                                 : "rectangle",
                worst / tip);
    EXPECT_LT(worst / tip, 1e-8);
  }
}

TEST(PlateFe, TaperedFilmSelfConverges)
{
  // The taper (clamp width b, tip b / 2) has no closed form: Om_1 against
  // P3 on the finest mesh, the differences falling with h.
  PlateGeometry g = square(0.3);
  std::vector<double> om;
  for (int n : {4, 8, 16, 32})
    om.push_back(fe_om(MPI_COMM_WORLD, g, n, 3, 1, CellShape::Triangle,
                       FilmShape::Kind::Tapered)[0]);
  test::ConvergenceTable t("taper, P3, |Om_1(h) - Om_1(h/32)|");
  for (int i = 0; i < 3; ++i)
    t.add(4 << i, std::abs(om[i] - om[3]));
  t.print();
  EXPECT_GT(t.fitted_order(), 1.5);
  EXPECT_LT(std::abs(om[2] / om[3] - 1.0), 1e-4);
}

TEST(PlateFe, UniformPressureIsTheBeam)
{
  // nu = 0: a cantilever plate under uniform pressure bends as the beam,
  // w = p x^2 (6 L^2 - 4 L x + x^2) / (24 D), free edges included; the tip
  // p L^4 / (8 D). P3 on 16 x 4 within 1e-6 (measured below).
  PlateGeometry g{5e-3, 1e-3, 50e-6, 1000.0, 2e9, 0.0, 0.0};
  const double pr = 3.0, D = rigidity(g);
  const FePlate p(MPI_COMM_WORLD, g, film_mesh(MPI_COMM_WORLD, g, 16), {3, 0.0},
                  "test mesh");
  dolfinx::la::petsc::Vector f(p.create_vector().release(), false);
  p.pressure_load([pr](Point) { return pr; }, f.vec());
  auto w = test::solve_static(p, f.vec());
  const double beam = pr * std::pow(g.length, 4) / (8 * D);
  const double tip = p.evaluate(w.vec(), {g.length, 0.5 * g.width});
  std::printf("uniform pressure, P3 16 x 4: tip %.8e m, beam %.8e m (%.2e)\n",
              tip, beam, tip / beam - 1);
  EXPECT_LT(std::abs(tip / beam - 1.0), 1e-6);
}

TEST(PlateFe, EvaluationMatrixMatchesEvaluate)
{
  // H w at points inside cells, on cell edges and on the boundary equals
  // the pointwise evaluation, and is exact for the photo-bent film
  // (w = -M x^2 / (2 D) lies in P2)
  PlateGeometry g{5e-3, 1e-3, 50e-6, 1000.0, 2e9, 0.0, 0.0};
  const double M = 1e-3, D = rigidity(g);
  const FePlate p(MPI_COMM_WORLD, g, film_mesh(MPI_COMM_WORLD, g, 10), {2, 0.0},
                  "test mesh");
  dolfinx::la::petsc::Vector f(p.create_vector().release(), false);
  p.photo_moment_load({M, 0.0, 0.0}, f.vec());
  auto w = test::solve_static(p, f.vec());
  std::vector<Point> pts;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 4; ++j)
      pts.push_back({g.length * i / 20.0, g.width * j / 4.0});
  pts.push_back({0.3173 * g.length, 0.6711 * g.width});
  const petsc::OwnedMat H = p.evaluation_matrix(pts);
  petsc::OwnedVec hw;
  MatCreateVecs(H, nullptr, hw.out());
  MatMult(H, w.vec(), hw);
  const Eigen::VectorXd v = gathered(hw);
  const double tip = M * g.length * g.length / (2 * D);
  double worst = 0.0, worst_eval = 0.0;
  for (std::size_t k = 0; k < pts.size(); ++k)
  {
    const double x = pts[k][0];
    worst = std::max(worst, std::abs(v[k] + M * x * x / (2 * D)));
    worst_eval
        = std::max(worst_eval, std::abs(v[k] - p.evaluate(w.vec(), pts[k])));
  }
  std::printf("H w: worst error %.2e of the tip, against evaluate %.2e\n",
              worst / tip, worst_eval / tip);
  EXPECT_LT(worst / tip, 1e-8);
  EXPECT_LT(worst_eval / tip, 1e-12);
  // a point off the film is named
  const std::vector<Point> off = {{1.5 * g.length, 0.5 * g.width}};
  try
  {
    const petsc::OwnedMat bad = p.evaluation_matrix(off);
    ADD_FAILURE() << "no error for a point off the film";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("outside the film"),
              std::string::npos);
  }
}

TEST(PlateFe, DecomposedFrequenciesMatchOneRank)
{
  // every rank solves the plate alone (MPI_COMM_SELF) and together
  // (MPI_COMM_WORLD): the frequencies agree to 1e-8 relative
  const auto g = square(0.3);
  const auto alone = fe_om(MPI_COMM_SELF, g, 16, 3);
  const auto together = fe_om(MPI_COMM_WORLD, g, 16, 3);
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  for (int i = 0; i < 5; ++i)
  {
    std::printf("ranks %d, mode %d: %.12f against %.12f (%.1e)\n", size, i + 1,
                together[i], alone[i], together[i] / alone[i] - 1);
    EXPECT_LT(std::abs(together[i] / alone[i] - 1.0), 1e-8);
  }
}

TEST(PlateFe, BadInputIsNamedBeforeAssembly)
{
  const auto g = square(0.3);
  auto message = [](const std::function<void()>& f)
  {
    try
    {
      f();
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string data = LCEFSI_TEST_DATA_DIR;
  const std::string none = message(
      [&]
      {
        FilmMesh m;
        int rank = 0;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        if (rank == 0)
          m = read_film_mesh(data + "/meshes/film_no_clamp.msh");
        FePlate(MPI_COMM_WORLD, g, m, {3, 0.0}, "film_no_clamp.msh");
      });
  EXPECT_NE(none.find("no edge on x = 0 to clamp"), std::string::npos) << none;
  EXPECT_NE(none.find("film_no_clamp.msh"), std::string::npos) << none;
  const std::string degree = message(
      [&]
      {
        FePlate(MPI_COMM_WORLD, g, film_mesh(MPI_COMM_WORLD, g, 4), {1, 0.0},
                "film.msh");
      });
  EXPECT_NE(degree.find("plate.degree = 1"), std::string::npos) << degree;
  const std::string missing
      = message([&] { read_film_mesh(data + "/meshes/no_such_film.msh"); });
  EXPECT_NE(missing.find("no_such_film.msh"), std::string::npos) << missing;
  const std::string junk
      = message([&] { read_film_mesh(data + "/meshes/film_unreadable.msh"); });
  EXPECT_NE(junk.find("film_unreadable.msh"), std::string::npos) << junk;
  EXPECT_EQ(junk.find("no error"), std::string::npos) << junk;
}

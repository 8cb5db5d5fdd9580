// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// # Spline plate against FE plate, one film outline per executable
//
// Each executable (demo_plate_compare_<geometry>) runs the scene of
// film.toml beside this file, a film clamped along x = 0 lit at its own
// first natural frequency in vacuum, once per discretisation:
//
//   - cubic B-splines (paper Eqs. 11-12) on N x N_y intervals, where the
//     outline is a rectangle;
//   - C0 interior penalty FE on Lagrange P2 and P3 (forms/plate.py.in) on
//     gmsh meshes of n x n_y divisions, any outline.
//
// and reports, with the number of unknowns and the wall times of assembly,
// modes and one Newmark step: the first five natural frequencies, the static
// tip deflection under full light and the steady resonant tip amplitude
// under the sine light. The amplitude carries Newmark's time error: about
// 3e-4 at the scene's dt = 2e-5 s, 2e-5 at 5e-6 s (bench/plate_compare.sh
// uses 5e-6 s). Errors are
// against the finest FE P3 case (the reference, last in the list); for the
// square also against the converged values of
// tests/data/square_cantilever_plate.csv (Om_k, nu = 0.3).
//
// Geometries: film (the paper's 5 mm x 1 mm film), square (5 mm x 5 mm,
// nu = 0.3), tapered (5 mm long, 1 mm at the clamp, 0.5 mm at the tip: FE
// only).
//
// ## Sample runs
//
//   build/demos/demo_plate_compare_film --out out/plate_compare
//   build/demos/demo_plate_compare_square --smoke
//
// ## Output
//
//   <out>/plate_compare_<geometry>.csv and .md: one row per case.
//   bench/plate_compare.sh runs all three and draws docs/plate_compare.png.
#include "common/Runtime.h"
#include "common/error.h"
#include "driver/run.h"
#include "plate/film_mesh.h"
#include "scene/Scene.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>

#ifndef LCEFSI_COMPARE_GEOMETRY
#error "LCEFSI_COMPARE_GEOMETRY must name the geometry"
#endif

namespace
{
struct Case
{
  bool fe = false;
  int degree = 0;
  std::array<int, 2> elements{};
};

struct Row
{
  Case c;
  lcefsi::driver::RunResult r;
};

std::string label(const Case& c)
{
  return c.fe ? fmt::format("FE P{} {}x{}", c.degree, c.elements[0],
                            c.elements[1])
              : fmt::format("spline {}x{}", c.elements[0], c.elements[1]);
}
} // namespace

int main(int argc, char** argv)
{
  const std::string geometry = LCEFSI_COMPARE_GEOMETRY;
  CLI::App app{"Spline against FE plate on the " + geometry
               + " outline (lcefsi demo)"};
  std::string out = "out/plate_compare";
  bool smoke = false;
  double dt = 0.0;
  std::vector<std::string> extra;
  app.add_option("--out", out, "Output folder");
  app.add_option("--set", extra, "Override a scene key in every case");
  app.add_option("--dt", dt,
                 "Newmark time step [s] (default: the scene's 2e-5 s)");
  app.add_flag("--smoke", smoke, "Three coarse cases, 50 steps each");
  CLI11_PARSE(app, argc, argv);

  lcefsi::Runtime runtime(argc, argv);
  try
  {
    const bool square = geometry == "square", tapered = geometry == "tapered";
    const double length = 5e-3, width = square ? 5e-3 : 1e-3;
    // cells per unit of x over cells per unit of y in the mesh
    auto ny = [&](int nx)
    { return std::max(2, static_cast<int>(std::lround(nx * width / length))); };
    std::vector<Case> cases;
    if (!tapered)
      for (int n :
           smoke ? std::vector<int>{4} : std::vector<int>{4, 8, 16, 32, 64})
        cases.push_back({false, 0, {n, square ? n : std::max(2, n / 4)}});
    const std::vector<int> sizes = smoke    ? std::vector<int>{4}
                                   : square ? std::vector<int>{8, 16, 32, 42}
                                            : std::vector<int>{10, 20, 40, 80};
    for (int degree : {2, 3})
      for (int n : sizes)
        cases.push_back({true, degree, {n, ny(n)}});
    // the reference: P3, twice the finest size
    const int fine = smoke ? 8 : square ? 64 : 160;
    cases.push_back({true, 3, {fine, ny(fine)}});

    std::filesystem::create_directories(out);
    std::vector<Row> rows;
    for (const Case& c : cases)
    {
      std::vector<std::string> set
          = {fmt::format("film.length={}", length),
             fmt::format("film.width={}", width),
             fmt::format("plate.model=\"{}\"", c.fe ? "fe" : "spline")};
      if (square)
        set.push_back("film.poisson_ratio=0.3");
      if (smoke)
        set.push_back("time.end=1e-3");
      if (dt > 0.0)
        set.push_back(fmt::format("time.dt={}", dt));
      set.insert(set.end(), extra.begin(), extra.end());
      if (c.fe)
      {
        set.push_back(fmt::format("plate.degree={}", c.degree));
        if (tapered)
        {
          // the outline as a mesh file, written by rank 0
          const auto file = std::filesystem::absolute(
              std::filesystem::path(out)
              / fmt::format("tapered_{}x{}.msh", c.elements[0], c.elements[1]));
          if (lcefsi::Runtime::rank() == 0)
          {
            lcefsi::plate::FilmShape s;
            s.kind = lcefsi::plate::FilmShape::Kind::Tapered;
            s.length = length;
            s.width = width;
            s.tip_width = 0.5 * width;
            lcefsi::plate::FilmMeshOptions o;
            o.divisions = c.elements;
            lcefsi::plate::generate_film_mesh(s, o, file);
          }
          MPI_Barrier(MPI_COMM_WORLD);
          set.push_back(fmt::format("plate.mesh=\"{}\"", file.string()));
        }
        else
          set.push_back(fmt::format("plate.elements=[{},{}]", c.elements[0],
                                    c.elements[1]));
      }
      else
        set.push_back(fmt::format("plate.elements=[{},{}]", c.elements[0],
                                  c.elements[1]));
      const auto scene = lcefsi::scene::load(LCEFSI_DEMO_SCENE, set);
      rows.push_back({c, lcefsi::driver::run(scene)});
      const auto& r = rows.back().r;
      if (lcefsi::Runtime::rank() == 0)
        fmt::print("{:<18} {:>7} unknowns  f1 {:.3f} Hz  static tip {:.5e} m  "
                   "resonant tip {:.5e} m  modes {:.3f} s\n",
                   label(c), r.plate_unknowns, r.modes_hz[0], r.tip_static_m,
                   r.tip_amplitude_m, r.wall_time_s.at("modes"));
    }
    const auto& ref = rows.back().r;
    // converged Om_k of the square (nu = 0.3), for the square only
    const std::array<double, 5> converged
        = {3.4710, 8.5061, 21.284, 27.199, 30.954};
    const double D = 2e9 * std::pow(50e-6, 3) / (12 * (1 - 0.3 * 0.3));
    const double om_scale
        = 2 * M_PI * length * length * std::sqrt(1000.0 * 50e-6 / D);
    if (lcefsi::Runtime::rank() == 0)
    {
      const auto base
          = std::filesystem::path(out) / ("plate_compare_" + geometry);
      std::ofstream csv(base.string() + ".csv"), md(base.string() + ".md");
      csv << "geometry,model,degree,elements_x,elements_y,unknowns,f1_hz,f2_hz,"
             "f3_hz,f4_hz,f5_hz,f_error_max,tip_static_m,tip_static_error,"
             "tip_amplitude_m,tip_amplitude_error,om_error_converged,"
             "t_assembly_s,t_modes_s,t_step_s\n";
      md << "| case | unknowns | f1..f5 [Hz] | max f error | static tip [m] "
            "(error) | resonant tip [m] (error) |"
         << (square ? " max Om error vs converged |" : "")
         << " assembly [s] | modes [s] | Newmark step [ms] |\n|---|---|---|---|"
            "---|---|"
         << (square ? "---|" : "") << "---|---|---|\n";
      for (const Row& row : rows)
      {
        const auto& r = row.r;
        double f_err = 0.0, om_err = 0.0;
        for (int k = 0; k < 5; ++k)
        {
          f_err
              = std::max(f_err, std::abs(r.modes_hz[k] / ref.modes_hz[k] - 1));
          om_err = std::max(
              om_err, std::abs(r.modes_hz[k] * om_scale / converged[k] - 1));
        }
        const double static_err
            = std::abs(r.tip_static_m / ref.tip_static_m - 1);
        const double amp_err
            = std::abs(r.tip_amplitude_m / ref.tip_amplitude_m - 1);
        const double t_step = r.wall_time_s.at("time_integration")
                              / static_cast<double>(r.steps);
        csv << fmt::format(
            "{},{},{},{},{},{},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.3e},{:.8e}"
            ","
            "{:.3e},{:.8e},{:.3e},{},{:.4g},{:.4g},{:.4g}\n",
            geometry, row.c.fe ? "fe" : "spline", row.c.degree,
            row.c.elements[0], row.c.elements[1], r.plate_unknowns,
            r.modes_hz[0], r.modes_hz[1], r.modes_hz[2], r.modes_hz[3],
            r.modes_hz[4], f_err, r.tip_static_m, static_err, r.tip_amplitude_m,
            amp_err, square ? fmt::format("{:.3e}", om_err) : std::string(),
            r.wall_time_s.at("assembly"), r.wall_time_s.at("modes"), t_step);
        md << fmt::format(
            "| {} | {} | {:.2f}, {:.2f}, {:.2f}, {:.2f}, {:.2f} | {:.1e} | "
            "{:.5e} ({:.1e}) | {:.5e} ({:.1e}) |",
            label(row.c), r.plate_unknowns, r.modes_hz[0], r.modes_hz[1],
            r.modes_hz[2], r.modes_hz[3], r.modes_hz[4], f_err, r.tip_static_m,
            static_err, r.tip_amplitude_m, amp_err);
        if (square)
          md << fmt::format(" {:.1e} |", om_err);
        md << fmt::format(" {:.4f} | {:.4f} | {:.3f} |\n",
                          r.wall_time_s.at("assembly"),
                          r.wall_time_s.at("modes"), 1e3 * t_step);
      }
      fmt::print("written {}.csv and .md (reference: {})\n", base.string(),
                 label(rows.back().c));
    }
  }
  catch (const std::exception& e)
  {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}

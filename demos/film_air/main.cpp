// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// # A light-driven LCE film in still air
//
// The default film (5 mm x 1 mm x 50 um, rho 1000 kg/m^3, E 2 GPa, nu 0.33,
// Kelvin-Voigt damping 2.5e-4 s) clamped to a wall at mid-height of a 10 mm
// box of still air at one atmosphere, lit by sine light at its first mode in
// vacuum (465 Hz). The photostrain bends it; the air it pushes takes part of
// the light's work and adds mass (the seed's Sec. 7.2, Figs. 6-7). The demo
// runs the same film in vacuum first, then in the air, and says what the gas
// changed.
//
// ## Equations
//
// The film: Beer-Lambert light absorption, azobenzene photostrain and
// Dunn's bilayer equivalent give the photo-moment; the Kirchhoff plate
// rho h w'' + div div (D kappa(w + damping w')) = f with cubic B-splines and
// Newmark. The air: incompressible Navier-Stokes in ALE form on a grid that
// follows the film (artificial compressibility, dual time stepping, BDF2,
// the V(2,1) multigrid), its density p / (R T). The two: strong coupling,
// IQN-ILS (docs/theory.md).
//
// ## Parameters (scenes/film_air.toml, SI units)
//
//   gas.pressure 101325 Pa; fluid.grid.cells [64, 1, 64] (156 um cells);
//   time.dt 2e-5 s to 0.01 s (4.6 light periods), statistics from 5 ms.
//
// ## Sample runs
//
//   mpirun -np 2 build/demos/demo_film_air                  # about 3 minutes
//   build/demos/demo_film_air --set gas.pressure=1013.25    # a hundredth of it
//   build/demos/demo_film_air --set scale.factor=2          # a film twice as
//   large build/demos/demo_film_air --smoke                       # 2 periods,
//   20 x 20
//
// ## Expected output
//
//   In air the tip swings 0.990 mm against 1.128 mm in vacuum (-12 %), 0.09
//   rad later; 8.6 % of the light's work per cycle goes into the air; the
//   gas adds 8 % to the first mode's mass (fluid-loaded resonance 447 Hz)
//   and damps it with a quality factor near 9 (docs/cases/film_air.md).
#include "common/Runtime.h"
#include "common/error.h"
#include "common/rank0.h"
#include "driver/coupled.h"
#include "driver/run.h"
#include "io/output.h"
#include "scene/Scene.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

int main(int argc, char** argv)
{
  CLI::App app{"A light-driven LCE film in still air (lcefsi demo)"};
  std::string scene_file = LCEFSI_DEMO_SCENE;
  std::string out = "out/demo_film_air";
  std::vector<std::string> overrides;
  bool smoke = false;
  app.add_option("scene", scene_file, "Scene file")->check(CLI::ExistingFile);
  app.add_option("--set", overrides, "Override a scene key (repeatable)");
  app.add_option("--out", out,
                 "Output folder (the vacuum run goes to <out>_vacuum)");
  app.add_flag("--smoke", smoke,
               "A short run (2 light periods, 20 x 20 cells)");
  CLI11_PARSE(app, argc, argv);

  lcefsi::Runtime runtime(argc, argv);
  try
  {
    // read_config
    if (smoke)
      for (const char* o :
           {"fluid.grid.cells=[20,1,20]", "time.end=4.4e-3",
            "output.analysis_start=2.2e-3", "output.field_interval=0"})
        overrides.push_back(o);
    const auto scene = lcefsi::scene::load(scene_file, overrides);
    auto vacuum_overrides = overrides;
    vacuum_overrides.push_back("effects.fluid=false");
    const auto vacuum_scene = lcefsi::scene::load(scene_file, vacuum_overrides);
    // both output folders before any work: never a user's file overwritten
    const std::string vacuum_out = out + "_vacuum";
    if (const std::string failure = lcefsi::run_on_rank0(
            MPI_COMM_WORLD,
            [&]
            {
              lcefsi::io::prepare_output(out, "--out", scene);
              lcefsi::io::prepare_output(vacuum_out, "--out (vacuum)",
                                         vacuum_scene);
            });
        !failure.empty())
      throw lcefsi::Error(failure);
    // build_solvers, run: the film in vacuum, then in the gas
    const auto v = lcefsi::driver::run(vacuum_scene);
    const auto r = lcefsi::driver::run_coupled(scene);
    // write_results
    if (lcefsi::Runtime::rank() == 0)
    {
      lcefsi::io::write_run(vacuum_out, vacuum_scene, v);
      lcefsi::io::write_coupled_run(out, scene, r);
      const auto& f = r.film;
      auto opt = [](const std::optional<double>& x, const char* spec)
      { return x ? fmt::format(fmt::runtime(spec), *x) : std::string("-"); };
      fmt::print(
          "film {:.4g} x {:.4g} x {:.4g} mm at {:.6g} Pa, lit at {:.6g} Hz\n"
          "tip amplitude   {:.4f} mm in the gas, {:.4f} mm in vacuum ({:+.2f} "
          "%)\n"
          "phase lag       {} rad in the gas, {} rad in vacuum\n"
          "efficiency      {} of the photo work per cycle into the gas\n"
          "gas load        added mass {} of the modal mass, fluid-loaded "
          "resonance {} Hz, quality factor of the gas {}\n"
          "cost            {:.1f} s wall ({:.2f} coupling iterations, {:.1f} "
          "fluid sub-iterations a step); written to {} and {}\n",
          1e3 * scene.film.length, 1e3 * scene.film.width,
          1e3 * scene.film.thickness, scene.gas.pressure, f.light_frequency_hz,
          1e3 * f.tip_amplitude_m, 1e3 * v.tip_amplitude_m,
          100.0 * (f.tip_amplitude_m / v.tip_amplitude_m - 1.0),
          opt(f.phase_lag_rad, "{:.4f}"), opt(v.phase_lag_rad, "{:.4f}"),
          opt(r.efficiency, "{:.4f}"), opt(r.added_mass_ratio, "{:.4f}"),
          opt(r.fluid_resonance_hz, "{:.1f}"),
          opt(r.gas_quality_factor, "{:.3g}"), f.wall_time_s.at("total"),
          r.coupling_iterations_mean, r.fluid_subiterations_mean, out,
          vacuum_out);
    }
    if (!r.completed)
      throw lcefsi::Error(r.failure);
  }
  catch (const std::exception& e)
  {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}

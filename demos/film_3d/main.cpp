// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// # A thin LCE film ringing in air, in 3-D, against Sader's theory
//
// A 5 mm x 1 mm x 10 um film (rho 1000 kg/m^3, E 2 GPa, nu 0.33, no
// structural damping) clamped to the wall x = 0 in still air at one
// atmosphere. One light pulse (half a period at its first mode in vacuum,
// 93.0 Hz) bends it; then it rings down, the air flowing around its tip and
// both long edges taking its energy. The demo fits the ring-down (the
// matrix pencil) for the fluid-loaded resonance and quality factor and sets
// them beside Sader's slender-beam theory for the same film and gas (J.
// Appl. Phys. 84, 64, 1998).
//
// ## Equations
//
// The film: the photo-moment of Beer-Lambert absorption and azobenzene
// photostrain (Dunn's bilayer), the Kirchhoff plate with cubic B-splines and
// Newmark. The air: incompressible Navier-Stokes in ALE form on a 3-D grid
// that follows the film (artificial compressibility, dual time stepping,
// BDF2, multigrid), the film a zero-thickness wall on a grid surface. The
// two: strong coupling, IQN-ILS. Sader: omega_R / omega_vac = (1 + T
// Gamma_r(omega_R))^(-1/2), Q = (1/T + Gamma_r) / Gamma_i, T = pi rho b^2 /
// (4 m), Gamma the thin blade's hydrodynamic function.
//
// ## Parameters (scenes/film_3d.toml, SI units)
//
//   26 x 32 x 28 cells, the film's tip, edges and plane on grid lines
//   (cells 0.1 mm, 25 um, 25 um there); time.dt 2.5e-4 s to 0.05 s (the
//   pulse, then four periods).
//
// ## Sample runs
//
//   mpirun -np 2 build/demos/demo_film_3d            # about 7 minutes
//   build/demos/demo_film_3d scenes/film_3d_narrow.toml   # L/b = 10
//   build/demos/demo_film_3d --smoke                 # coarse, 40 steps
//
// ## Expected output
//
//   The film rings at 86.3 Hz with Q 11.8 (Sader: 85.4 Hz, Q 11.9, Re 8.9);
//   the air adds 16 % to its first mode's mass (docs/cases/film_3d.md).
#include "common/Runtime.h"
#include "common/error.h"
#include "common/rank0.h"
#include "driver/coupled.h"
#include "io/output.h"
#include "scene/Scene.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

int main(int argc, char** argv)
{
  CLI::App app{"A thin LCE film ringing in air, in 3-D (lcefsi demo)"};
  std::string scene_file = LCEFSI_DEMO_SCENE;
  std::string out = "out/demo_film_3d";
  std::vector<std::string> overrides;
  bool smoke = false;
  app.add_option("scene", scene_file, "Scene file")->check(CLI::ExistingFile);
  app.add_option("--set", overrides, "Override a scene key (repeatable)");
  app.add_option("--out", out, "Output folder");
  app.add_flag(
      "--smoke", smoke,
      "A short run on a coarse grid (the pulse and 1.2 periods, 40 steps)");
  CLI11_PARSE(app, argc, argv);

  lcefsi::Runtime runtime(argc, argv);
  try
  {
    // read_config
    if (smoke)
      for (const char* o :
           {"fluid.grid.segments_x=[10, 3]", "fluid.grid.segments_y=[5, 6, 5]",
            "fluid.grid.segments_z=[7, 7]",
            "fluid.grid.break_spacing=[2e-4, 5e-5, 5e-5]", "time.dt=5e-4",
            "time.end=0.02"})
        overrides.push_back(o);
    const auto scene = lcefsi::scene::load(scene_file, overrides);
    if (const std::string failure = lcefsi::run_on_rank0(
            MPI_COMM_WORLD,
            [&] { lcefsi::io::prepare_output(out, "--out", scene); });
        !failure.empty())
      throw lcefsi::Error(failure);
    // build_solvers, run
    const auto r = lcefsi::driver::run_coupled(scene);
    // write_results
    if (lcefsi::Runtime::rank() == 0)
    {
      lcefsi::io::write_coupled_run(out, scene, r);
      auto opt = [](const std::optional<double>& x, const char* spec)
      { return x ? fmt::format(fmt::runtime(spec), *x) : std::string("-"); };
      const auto& f = r.film;
      fmt::print("film {:.4g} x {:.4g} x {:.4g} mm (L/b {:.3g}) at {:.6g} Pa, "
                 "{:.6g} Hz in vacuum\n",
                 1e3 * scene.film.length, 1e3 * scene.film.width,
                 1e3 * scene.film.thickness,
                 scene.film.length / scene.film.width, scene.gas.pressure,
                 f.modes_hz.at(0));
      fmt::print("ring-down       f_R {} Hz, Q {}, added mass {} ({} periods "
                 "fitted, residual {})\n",
                 opt(r.fluid_resonance_hz, "{:.3f}"),
                 opt(r.quality_factor, "{:.3f}"),
                 opt(r.added_mass_ratio, "{:.4f}"),
                 f.ring_down ? fmt::format("{:.2f}", f.ring_down->periods)
                             : std::string("-"),
                 f.ring_down ? fmt::format("{:.1e}", f.ring_down->residual)
                             : std::string("-"));
      if (r.sader)
      {
        const auto& t = *r.sader;
        fmt::print("Sader's theory  f_R {:.3f} Hz, Q {:.3f}, Re {:.3g}, mass "
                   "ratio T {:.4g}",
                   t.resonance_hz, t.quality_factor, t.reynolds, t.mass_ratio);
        if (r.fluid_resonance_hz && r.quality_factor)
          fmt::print(" (the run {:+.2f} % and {:+.2f} %)",
                     100 * (*r.fluid_resonance_hz / t.resonance_hz - 1),
                     100 * (*r.quality_factor / t.quality_factor - 1));
        fmt::print("\n");
      }
      fmt::print("cost            {:.1f} s wall, {} cells ({:.2f} coupling "
                 "iterations, {:.1f} fluid sub-iterations a step); written "
                 "to {}\n",
                 f.wall_time_s.at("total"), r.fluid.cells,
                 r.coupling_iterations_mean, r.fluid_subiterations_mean, out);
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

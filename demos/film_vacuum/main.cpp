// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// # A light-driven LCE film in vacuum
//
// A 5 mm x 1 mm x 50 um azobenzene liquid-crystal-network film (E = 2 GPa,
// nu = 0.33, rho = 1000 kg/m^3, Kelvin-Voigt damping 2.5e-4 s), clamped
// along x = 0 and free elsewhere, is lit from its top surface by a light
// whose intensity follows (1 + sin(2 pi f t)) / 2 at the film's first
// natural frequency f_1.
//
// ## Equations
//
// Beer-Lambert absorption I(z) = I0 exp(-(z + h/2)/d) drives a photostrain
// eps_ph(z) = -eps_ps exp(-(z + h/2)/d) (1, -1/2, 0) (paper Eqs. 1-3); its
// through-thickness moment M_ph = int C eps_ph z dz loads the Kirchhoff plate
//   rho h w'' + div div (D kappa(w) + c D kappa(w') ) = -div div M_ph (Eq. 6),
// discretised with cubic B-splines (Eqs. 9-12) and integrated by Newmark
// (average acceleration).
//
// ## Parameters (film_vacuum.toml beside this file, SI units)
//
//   film.length 5e-3 m, film.width 1e-3 m, film.thickness 50e-6 m,
//   light.surface_strain 0.01, light.absorption_depth 10e-6 m,
//   plate.elements [8, 8] (99 unknowns), time.dt 2e-5 s, time.end 0.02 s.
//
// ## Sample runs
//
//   build/demos/demo_film_vacuum                # the default
//   build/demos/demo_film_vacuum --set plate.elements=[16,16]
//   build/demos/demo_film_vacuum --smoke        # 50 steps
//
// ## Expected output (default scene)
//
//   first mode 465.42 Hz; steady tip amplitude 1.128 mm at a phase lag of
//   1.513 rad behind the light; static tip deflection under full light
//   -1.777 mm; photo work 1.77 uJ per cycle, all dissipated by the film's
//   damping in vacuum. Files in out/film_vacuum/.
#include "common/Runtime.h"
#include "common/error.h"
#include "common/rank0.h"
#include "driver/run.h"
#include "io/output.h"
#include "scene/Scene.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

int main(int argc, char** argv)
{
  CLI::App app{"Light-driven LCE film in vacuum (lcefsi demo)"};
  std::string scene_file = LCEFSI_DEMO_SCENE;
  std::string out = "out/film_vacuum";
  std::vector<std::string> overrides;
  bool smoke = false;
  app.add_option("scene", scene_file, "Scene file")->check(CLI::ExistingFile);
  app.add_option("--set", overrides, "Override a scene key (repeatable)");
  app.add_option("--out", out, "Output folder");
  app.add_flag("--smoke", smoke, "A coarse, short run (50 steps)");
  CLI11_PARSE(app, argc, argv);

  lcefsi::Runtime runtime(argc, argv);
  try
  {
    // read_config
    if (smoke)
    {
      overrides.push_back("plate.elements=[4,2]");
      overrides.push_back("time.end=1e-3");
    }
    const auto scene = lcefsi::scene::load(scene_file, overrides);
    // the output folder before any work: never a user's file overwritten
    if (const std::string failure = lcefsi::run_on_rank0(
            MPI_COMM_WORLD,
            [&] { lcefsi::io::prepare_output(out, "--out", scene); });
        !failure.empty())
      throw lcefsi::Error(failure);
    // build_solvers, run
    const auto result = lcefsi::driver::run(scene);
    // write_results
    if (lcefsi::Runtime::rank() == 0)
    {
      lcefsi::io::write_run(out, scene, result);
      fmt::print(
          "first mode {:.2f} Hz, tip amplitude {:.4g} m, written to {}\n",
          result.modes_hz.front(), result.tip_amplitude_m, out);
    }
  }
  catch (const std::exception& e)
  {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// # Wall's elastic flap: a plate in the wake of a square
//
// A channel 19.5 cm x 12 cm of air (rho 1.18 kg/m^3, mu 1.82e-5 Pa s) with
// slip walls carries a uniform inflow of 51.3 cm/s past a 1 cm square; a
// flap 4 cm long and 0.06 cm thick (rho 100 kg/m^3, E 2.5e5 Pa, nu 0.35) is
// clamped to the square's rear face. The vortices the square sheds (Re 333)
// set the flap swinging near its first bending mode (3.1 Hz in vacuum)
// (Wall 1999; Wood et al. 2010; the seed's Sec. 7.1).
//
// ## Equations
//
// The flap: the Kirchhoff plate rho h w'' + div div (D kappa(w)) = f, cubic
// B-splines, Newmark (average acceleration). The air: incompressible
// Navier-Stokes in ALE form, artificial compressibility with dual time
// stepping (BDF2) on a grid that follows the flap (docs/theory.md, Sec. 3).
// The two meet through the interface map: the flap's w moves the grid's
// interface nodes, d = H_n w, and the faces' pressure and viscous force
// jumps F load the flap as f = H_f^T F. Each time step iterates fluid ->
// flap (block Gauss-Seidel) to |x~ - x| <= 1e-4 |x~| on the interface
// displacement, accelerated by IQN-ILS (docs/theory.md, "Partitioned
// coupling").
//
// ## Parameters (scenes/wall_flap.toml, SI units)
//
//   fluid.grid.cells [156, 1, 96] (1.25 mm cells), time.dt 2.5e-3 s,
//   time.end 4.5 s with the statistics over 3-4.5 s (output.analysis_start),
//   the fluid's V(2,1) multigrid: 18 minutes on 2 cores, 30 on one;
//   coupling.acceleration "iqn-ils", coupling.tolerance 1e-4.
//
// ## Sample runs
//
//   mpirun -np 2 build/demos/demo_wall_flap          # the scene as shipped
//   build/demos/demo_wall_flap --set time.end=7      # a longer saturated swing
//   build/demos/demo_wall_flap --smoke               # 5 steps on 2.5 mm cells
//
// ## Expected output
//
//   The published band (seed Table 1): period 0.31-0.36 s, tip amplitude
//   1.10-1.34 cm. The shipped run: amplitude 1.293 cm, period 0.3045 s
//   (0.3084 s with Poisson ratio 0, the beam of the published runs), 3.10
//   coupling iterations a step (docs/cases/wall_flap.md).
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
  CLI::App app{"Wall's elastic flap behind a square (lcefsi demo)"};
  std::string scene_file = LCEFSI_DEMO_SCENE;
  std::string out = "out/wall_flap";
  std::vector<std::string> overrides;
  bool smoke = false;
  app.add_option("scene", scene_file, "Scene file")->check(CLI::ExistingFile);
  app.add_option("--set", overrides, "Override a scene key (repeatable)");
  app.add_option("--out", out, "Output folder");
  app.add_flag("--smoke", smoke, "A short run (5 steps on 2.5 mm cells)");
  CLI11_PARSE(app, argc, argv);

  lcefsi::Runtime runtime(argc, argv);
  try
  {
    // read_config
    if (smoke)
      for (const char* o : {"fluid.grid.cells=[78,1,48]", "time.dt=5e-3",
                            "time.end=0.025", "output.analysis_start=0.0125"})
        overrides.push_back(o);
    const auto scene = lcefsi::scene::load(scene_file, overrides);
    // the output folder before any work: never a user's file overwritten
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
      const auto& f = r.film;
      auto band = [](double v, double lo, double hi) {
        return v < lo ? "below" : v > hi ? "above" : "inside";
      };
      fmt::print(
          "flap: first mode {:.3f} Hz in vacuum\n"
          "tip amplitude {:.4g} cm ({} the published 1.10-1.34 cm), period "
          "{} ({} the published 0.31-0.36 s) over {:.3g}..{:.3g} s\n"
          "{:.2f} coupling iterations and {:.1f} fluid sub-iterations a "
          "step, {:.1f} s wall; written to {}\n",
          f.modes_hz.front(), 100.0 * f.tip_amplitude_m,
          band(100.0 * f.tip_amplitude_m, 1.10, 1.34),
          f.period_s ? fmt::format("{:.4g} s", *f.period_s) : std::string("-"),
          f.period_s ? band(*f.period_s, 0.31, 0.36) : "not measured against",
          f.steady_window_s[0], f.steady_window_s[1],
          r.coupling_iterations_mean, r.fluid_subiterations_mean,
          f.wall_time_s.at("total"), out);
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

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// The lcefsi command line: check, run and analyse scenes.
#include "common/Runtime.h"
#include "common/error.h"
#include "common/log.h"
#include "io/output.h"
#include "scene/Scene.h"
#include "scene/run.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <fmt/format.h>
#include <string>
#include <vector>

namespace
{

struct Options
{
  std::string scene_file;
  std::vector<std::string> overrides;
  std::string out_dir;
  bool json = false;
  int verbosity = 0;
};

void add_scene_options(CLI::App* cmd, Options& o)
{
  cmd->add_option("scene", o.scene_file, "Scene file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", o.overrides,
                  "Override a scene key, e.g. --set film.thickness=25e-6 "
                  "--set plate.elements=[16,16] (repeatable; validated like "
                  "the file)")
      ->take_all()
      ->allow_extra_args(false);
}

/// Print on rank 0 only.
void print(const std::string& s)
{
  if (lcefsi::Runtime::rank() == 0)
  {
    std::fputs(s.c_str(), stdout);
    std::fflush(stdout);
  }
}

int cmd_check(const Options& o)
{
  const auto scene = lcefsi::scene::load(o.scene_file, o.overrides);
  print(lcefsi::scene::describe(scene));
  return 0;
}

int cmd_run(const Options& o)
{
  const auto scene = lcefsi::scene::load(o.scene_file, o.overrides);
  const std::filesystem::path out
      = o.out_dir.empty() ? scene.output.dir : std::filesystem::path(o.out_dir);
  if (scene.effects.fluid && !scene.effects.structure)
  {
    lcefsi::log::info("scene {}: {} flow, output {}", scene.file.string(),
                      scene.fluid.mode == lcefsi::scene::FluidMode::Unsteady
                          ? fmt::format("unsteady ({} s steps to {} s)",
                                        scene.time.dt, scene.time.end)
                          : std::string("steady"),
                      out.string());
    const auto f = lcefsi::scene::run_fluid(scene);
    if (lcefsi::Runtime::rank() == 0)
      lcefsi::io::write_fluid_run(out, scene, f);
    if (f.unsteady)
    {
      std::string walls;
      for (const auto& w : f.walls)
        walls += fmt::format(
            "wall {:<16} cd mean {:.4f}, cl amplitude {:.4f}, St {}\n", w.name,
            w.drag_coefficient_mean, w.lift_coefficient_amplitude,
            w.strouhal ? fmt::format("{:.4f}", *w.strouhal) : "-");
      if (f.moving)
        walls += fmt::format(
            "moving wall {:<9} in-line force {:.6g} N/m cos(omega t - "
            "{:.4f} rad); grid: min volume {:.3e} m^3, max skewness {:.3f}, "
            "aspect change x{:.3f}\n",
            scene.fluid.motion.wall, f.motion_force_amplitude,
            f.motion_force_phase, f.grid_quality_worst.min_volume,
            f.grid_quality_worst.max_skewness,
            f.grid_quality_worst.max_aspect_change);
      print(fmt::format(
          "flow                  {} cells, Re {:.6g}, beta {:.6g} m^2/s^2\n"
          "time steps            {} to t = {:.6g} s, {} sub-iterations "
          "({:.1f} a step){}\n"
          "{}"
          "cost                  {:.3f} s wall\n"
          "written               {}/results.json, steps.csv{}\n",
          f.cells, f.reynolds, f.beta, f.time.size(),
          f.time.empty() ? 0.0 : f.time.back(), f.iterations,
          f.time.empty() ? 0.0 : double(f.iterations) / f.time.size(),
          f.converged ? "" : ", some steps NOT converged", walls,
          f.wall_time_s.at("total"), out.string(),
          f.walls.empty() ? "" : ", forces.csv"));
      return f.converged ? 0 : 2;
    }
    print(fmt::format(
        "flow                  {} cells, Re {:.6g}, beta {:.6g} m^2/s^2\n"
        "pseudo-iterations     {} ({}), residual drop to {:.3e}\n"
        "cost                  {:.3f} s wall, {:.3f} us per cell-iteration\n"
        "written               {}/results.json, residual.csv{}\n",
        f.cells, f.reynolds, f.beta, f.iterations,
        f.converged ? "converged" : "NOT converged",
        f.history.empty() || f.history.front().second == 0.0
            ? 0.0
            : f.history.back().second / f.history.front().second,
        f.wall_time_s.at("total"),
        f.iterations > 0
            ? 1e6 * f.wall_time_s.at("fluid") / (double(f.cells) * f.iterations)
            : 0.0,
        out.string(), f.lines.empty() ? "" : ", line_*.csv"));
    return f.converged ? 0 : 2;
  }
  lcefsi::log::info("scene {}: film {} x {} x {} m, plate {} {} x {}, "
                    "dt {} s to {} s, output {}",
                    scene.file.string(), scene.film.length, scene.film.width,
                    scene.film.thickness,
                    lcefsi::scene::to_string(scene.plate.model),
                    scene.plate.elements[0], scene.plate.elements[1],
                    scene.time.dt, scene.time.end, out.string());
  const auto r = lcefsi::scene::run(scene);
  if (lcefsi::Runtime::rank() == 0)
    lcefsi::io::write_run(out, scene, r);
  std::string modes;
  for (double f : r.modes_hz)
    modes += fmt::format("{}{:.6g}", modes.empty() ? "" : ", ", f);
  print(fmt::format(
      "modes [Hz]            {}\n"
      "light frequency       {:.6g} Hz\n"
      "tip amplitude         {:.6g} m (static under full light {:.6g} m)\n"
      "period                {} s\n"
      "phase lag             {} rad\n"
      "photo work per cycle  {} J\n"
      "cost                  {} unknowns, {} steps, {:.3f} s wall\n"
      "written               {}/results.json, probes.csv, scene.toml\n",
      modes, r.light_frequency_hz, r.tip_amplitude_m, r.tip_static_m,
      r.period_s ? fmt::format("{:.6g}", *r.period_s) : "-",
      r.phase_lag_rad ? fmt::format("{:.4f}", *r.phase_lag_rad) : "-",
      r.photo_work_per_cycle_j
          ? fmt::format("{:.6g}", *r.photo_work_per_cycle_j)
          : "-",
      r.plate_unknowns, r.steps, r.wall_time_s.at("total"), out.string()));
  return 0;
}

int cmd_modes(const Options& o)
{
  const auto scene = lcefsi::scene::load(o.scene_file, o.overrides);
  const auto hz = lcefsi::scene::film_modes_hz(scene);
  if (o.json)
  {
    print(lcefsi::io::modes_json(hz));
    return 0;
  }
  std::string s = fmt::format("natural frequencies of {} ({} plate, {} x {})\n",
                              scene.file.string(),
                              lcefsi::scene::to_string(scene.plate.model),
                              scene.plate.elements[0], scene.plate.elements[1]);
  for (std::size_t i = 0; i < hz.size(); ++i)
    s += fmt::format("  mode {:2d}  {:14.6f} Hz\n", i + 1, hz[i]);
  print(s);
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  CLI::App app{"lcefsi: light-driven liquid-crystal-elastomer films in a gas, "
               "as a fluid-structure interaction problem.\n"
               "A scene file (TOML, SI units) names the film, the light, the "
               "gas, the numerics and the outputs."};
  app.require_subcommand(1);
  Options o;
  app.add_flag("-v,--verbose", o.verbosity, "More log output (repeatable)");
  app.set_version_flag("--version", "lcefsi 0.1.0");

  auto* check = app.add_subcommand(
      "check", "Validate a scene and print it resolved: every key with its "
               "value, unit and source, the effects that will run and the "
               "solvers they need. Does no computation.");
  add_scene_options(check, o);

  auto* run = app.add_subcommand(
      "run", "Run a scene; write results.json, probes.csv and fields to the "
             "output folder.");
  add_scene_options(run, o);
  run->add_option("--out", o.out_dir,
                  "Output folder (overrides output.dir of the scene)");

  auto* modes = app.add_subcommand(
      "modes", "Natural frequencies and mode shapes of the scene's film.");
  add_scene_options(modes, o);
  modes->add_flag("--json", o.json, "Print {\"modes_hz\": [...]} as JSON");

  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    return app.exit(e);
  }

  lcefsi::Runtime runtime(argc, argv, o.verbosity);
  try
  {
    if (*check)
      return cmd_check(o);
    if (*run)
      return cmd_run(o);
    if (*modes)
      return cmd_modes(o);
  }
  catch (const lcefsi::Error& e)
  {
    if (lcefsi::Runtime::rank() == 0)
      fmt::print(stderr, "error: {}\n", e.what());
    if (!e.where().empty())
      lcefsi::log::debug("raised at {}", e.where());
    return 1;
  }
  catch (const std::exception& e)
  {
    fmt::print(stderr, "error on rank {}: {}\n", lcefsi::Runtime::rank(),
               e.what());
    if (lcefsi::Runtime::size() > 1)
      MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  }
  return 0;
}

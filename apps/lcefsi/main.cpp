// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// The lcefsi command line: check, run and analyse scenes.
#include "common/Runtime.h"
#include "common/archive.h"
#include "common/checkpoint.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "common/log.h"
#include "common/rank0.h"
#include "common/text.h"
#include "converge.h"
#include "driver/coupled.h"
#include "driver/run.h"
#include "init.h"
#include "io/output.h"
#include "photo/photostrain.h"
#include "scene/Scene.h"
#include "sweep.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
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

/// The run's uncertainty from the study its scene names (output.uncertainty),
/// as results.json carries it: the main quantities' bands, or why there is
/// none; nothing without a study. Rank 0 reads results.json.
void print_uncertainty(const std::filesystem::path& out,
                       const lcefsi::scene::Scene& scene)
{
  if (scene.output.uncertainty.empty() || lcefsi::Runtime::rank() != 0)
    return;
  nlohmann::json j;
  try
  {
    std::ifstream in(out / "results.json");
    j = nlohmann::json::parse(in);
  }
  catch (const std::exception&)
  {
    return;
  }
  const auto& u = j["uncertainty"];
  if (u.is_null())
  {
    print(fmt::format("uncertainty           not computed: {}\n",
                      j["not_computed"].value("uncertainty", "")));
    return;
  }
  std::string line;
  int shown = 0;
  for (const char* q : {"tip_amplitude_m", "phase_lag_rad", "period_s",
                        "fluid_resonance_hz", "added_mass_ratio", "efficiency",
                        "gas_quality_factor", "modes_hz.0", "fluid_work_j"})
  {
    if (!u["quantities"].contains(q))
      continue;
    const auto& x = u["quantities"][q];
    // an exact quantity did not change with the refinement: the study did
    // not refine what sets it (the plate's modes in a fluid study)
    if (x["type"] == "exact")
      continue;
    // a divergent one has no band: said, not left out
    if (x["gci"].is_null() || x["band"].is_null())
    {
      line += fmt::format("{}{}: {}, no band", shown++ ? ", " : "", q,
                          x["type"].get<std::string>());
      continue;
    }
    line += fmt::format("{}{} +- {:.3g} (GCI {:.3g} %{})", shown++ ? ", " : "",
                        q, x["band"].get<double>(),
                        100.0 * x["gci"].get<double>(),
                        x["asymptotic"].get<bool>() ? "" : ", not asymptotic");
  }
  print(fmt::format(
      "uncertainty           {} of {} ({}): {}\n",
      u["level"].get<std::string>(),
      std::filesystem::path(u["study"].get<std::string>()).filename().string(),
      u["date"].get<std::string>(),
      line.empty() ? std::string("see results.json") : line));
}

/// An error every rank raises alike (a bad scene, a bad output folder):
/// printed once, and every rank returns 1.
struct CollectiveError : lcefsi::Error
{
  using lcefsi::Error::Error;
};

/// The output folder, prepared on rank 0 before any work; a refusal there
/// stops every rank with rank 0's message.
void prepare_output(const std::filesystem::path& out, const std::string& label,
                    const lcefsi::scene::Scene& scene)
{
  const std::string failure = lcefsi::run_on_rank0(
      MPI_COMM_WORLD, [&] { lcefsi::io::prepare_output(out, label, scene); });
  if (!failure.empty())
    throw CollectiveError(failure);
}

/// Test hook: LCEFSI_TEST_FAIL_ON_RANK=r raises an error on rank r only,
/// after the set-up, to test that such an error ends every rank.
void test_failure_hook()
{
  if (const char* r = std::getenv("LCEFSI_TEST_FAIL_ON_RANK"))
    if (std::atoi(r) == lcefsi::Runtime::rank())
      throw lcefsi::Error(fmt::format(
          "test failure raised on rank {} only (LCEFSI_TEST_FAIL_ON_RANK)",
          lcefsi::Runtime::rank()));
}

/// A scene loaded on every rank: its refusal is the same on all.
lcefsi::scene::Scene load_scene(const Options& o)
{
  try
  {
    return lcefsi::scene::load(o.scene_file, o.overrides);
  }
  catch (const lcefsi::Error& e)
  {
    throw CollectiveError(e.what(), e.where());
  }
}

int cmd_check(const Options& o)
{
  const auto scene = load_scene(o);
  print(lcefsi::scene::describe(scene));
  return 0;
}

} // namespace

namespace lcefsi::scene
{
template <class Archive>
void serialize(Archive& ar, ResolvedKey& k)
{
  ar(k.key, k.value, k.unit, k.allowed, k.doc, k.source);
}
} // namespace lcefsi::scene

namespace
{
/// The summary's gas-load line of a coupled run
std::string gas_load_line(const lcefsi::driver::CoupledRunResult& c)
{
  if (!c.fluid_resonance_hz)
    return "- (no whole light period in the window, no ring-down)";
  std::string t = fmt::format(
      "added mass {:.4g} of the modal mass, fluid-loaded resonance {:.6g} "
      "Hz, Q {:.4g} (gas alone {})",
      c.added_mass_ratio.value_or(0.0), *c.fluid_resonance_hz,
      c.quality_factor.value_or(0.0),
      c.gas_quality_factor ? fmt::format("{:.4g}", *c.gas_quality_factor)
                           : std::string("-"));
  if (c.film.ring_down)
    t += fmt::format(", from the ring-down ({:.2f} periods)",
                     c.film.ring_down->periods);
  if (c.clamp_force_x_mean_n)
    t += fmt::format("; clamp force mean ({:.4g}, {:.4g}) N, swing ({:.4g}, "
                     "{:.4g}) N",
                     *c.clamp_force_x_mean_n, *c.clamp_force_z_mean_n,
                     *c.clamp_force_x_amplitude_n,
                     *c.clamp_force_z_amplitude_n);
  return t;
}

/// The summary's line of the linear plate's range: the film's largest slope
/// and surface strain, and the circular arc's tip against the linear one
/// at that slope
std::string range_line(const lcefsi::driver::RunResult& r)
{
  if (r.nonlinear)
  {
    // the geometrically exact film: no linear range to leave; its tip's
    // way towards the clamp
    const auto& x = r.probes.tip_x_displacement;
    const double in = x.empty() ? 0.0 : *std::min_element(x.begin(), x.end());
    return fmt::format(
        "exact film            largest rotation {:.4f} rad, surface strain "
        "{:.3e}, the tip up to {:.4g} m towards the clamp; static tip at "
        "({:.6g}, {:.6g}) m\n",
        r.max_slope_rad, r.max_surface_strain, -in, r.tip_static_position_m[0],
        r.tip_static_position_m[2]);
  }
  const double arc = lcefsi::photo::arc_over_linear_tip(r.max_slope_rad);
  return fmt::format(
      "linear range          largest slope {:.4f} rad, surface strain "
      "{:.3e}{}\n",
      r.max_slope_rad, r.max_surface_strain,
      r.max_slope_rad > 0.2
          ? fmt::format(" (beyond the linear plate's 0.2 rad: an arc of that "
                        "slope puts the tip {:.1f} % lower)",
                        100.0 * (1.0 - arc))
          : "");
}

/// The summary's line of the interface's energy error and velocity mismatch
std::string interface_line(const lcefsi::driver::CoupledRunResult& c)
{
  auto value = [](const std::optional<double>& v)
  { return v ? fmt::format("{:.2e}", *v) : std::string("-"); };
  return fmt::format("energy error {} of the photo work (film side minus the "
                     "gas's), velocity mismatch {} of the film's largest",
                     value(c.interface_energy_error),
                     value(c.interface_velocity_mismatch));
}

/// The summary's line of Sader's theory for a 3-D film (empty without it)
std::string theory_line(const lcefsi::driver::CoupledRunResult& c)
{
  if (!c.sader)
    return {};
  const auto& t = *c.sader;
  std::string run;
  // the theory's Q against the gas's alone
  if (c.fluid_resonance_hz && c.gas_quality_factor)
    run = fmt::format(" (the run: f_R {:+.2f} %, the gas's Q {:+.2f} %)",
                      100 * (*c.fluid_resonance_hz / t.resonance_hz - 1),
                      100 * (*c.gas_quality_factor / t.quality_factor - 1));
  return fmt::format(
      "Sader's theory        f_R {:.6g} Hz, Q {:.4g}, Re {:.4g}, "
      "mass ratio {:.4g}{}\n",
      t.resonance_hz, t.quality_factor, t.reynolds, t.mass_ratio, run);
}

/// The kind of run a scene is, as its checkpoints name it
std::string run_kind(const lcefsi::scene::Scene& s)
{
  if (s.effects.fluid && s.effects.structure)
    return "coupled";
  return s.effects.fluid ? "fluid" : "film";
}

/// The checkpoints of a run of `scene` into `out`: its interval and keep,
/// the scene as resolved (for lcefsi resume), and the test hook
/// LCEFSI_TEST_KILL_AFTER_STEP=n (the process kills itself after step n)
lcefsi::checkpoint::Control checkpoints(const lcefsi::scene::Scene& scene,
                                        const std::filesystem::path& out)
{
  lcefsi::checkpoint::Control c;
  const bool stepped
      = !(scene.effects.fluid && !scene.effects.structure
          && scene.fluid.mode != lcefsi::scene::FluidMode::Unsteady);
  if (!stepped)
    return c; // a steady flow has no time steps to continue from
  c.dir = out;
  c.interval = scene.output.checkpoint_interval;
  c.keep = scene.output.checkpoint_keep;
  lcefsi::archive::Writer w;
  w(scene.file.string(), scene.resolved);
  c.scene = w.bytes();
  c.scene_toml = lcefsi::scene::to_toml(scene);
  if (const char* k = std::getenv("LCEFSI_TEST_KILL_AFTER_STEP"))
    c.kill_after_step = std::atol(k);
  return c;
}

/// Run a scene into `out` (prepared) and print its summary.
int execute(const lcefsi::scene::Scene& scene, const std::filesystem::path& out,
            const lcefsi::checkpoint::Control& ck)
{
  // Ctrl-C or a queue's SIGTERM ends the run after its current step, with a
  // checkpoint and what it has written (a second signal stops it at once)
  struct Interrupts
  {
    Interrupts() { lcefsi::interrupt::install(); }
    ~Interrupts() { lcefsi::interrupt::uninstall(); }
  };
  auto stopped = [&](int sig, const std::string& failure)
  {
    if (lcefsi::Runtime::rank() == 0)
      fmt::print(stderr,
                 "stopped: {} (completed: false in {}/results.json); exit "
                 "status {}\n",
                 failure, out.string(), 128 + sig);
    return 128 + sig;
  };
  if (scene.effects.fluid && !scene.effects.structure)
  {
    lcefsi::log::info("scene {}: {} flow, output {}", scene.file.string(),
                      scene.fluid.mode == lcefsi::scene::FluidMode::Unsteady
                          ? fmt::format("unsteady ({} s steps to {} s)",
                                        scene.time.dt, scene.time.end)
                          : std::string("steady"),
                      out.string());
    const auto f = [&]
    {
      Interrupts guard;
      return lcefsi::driver::run_fluid(scene, &ck);
    }();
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
            "moving wall {:<9} in-line force {}; grid: min volume {:.3e} "
            "m^3, max skewness {:.3f}, aspect change x{:.3f}\n",
            scene.fluid.motion.wall,
            f.motion_force_fitted
                ? fmt::format("{:.6g} N/m cos(omega t - {:.4f} rad)",
                              f.motion_force_amplitude, f.motion_force_phase)
                : std::string("- (run too short for the fit)"),
            f.grid_quality_worst.min_volume, f.grid_quality_worst.max_skewness,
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
      if (f.interrupted_by != 0)
        return stopped(f.interrupted_by, f.failure);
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
    if (f.interrupted_by != 0)
      return stopped(f.interrupted_by, f.failure);
    return f.converged ? 0 : 2;
  }
  if (scene.effects.fluid && scene.effects.structure)
  {
    lcefsi::log::info("scene {}: film {} x {} x {} m in a fluid, coupling {}, "
                      "{} s steps to {} s, output {}",
                      scene.file.string(), scene.film.length, scene.film.width,
                      scene.film.thickness,
                      lcefsi::scene::to_string(scene.effects.coupling),
                      scene.time.dt, scene.time.end, out.string());
    const auto c = [&]
    {
      Interrupts guard;
      return lcefsi::driver::run_coupled(scene, &ck);
    }();
    if (lcefsi::Runtime::rank() == 0)
      lcefsi::io::write_coupled_run(out, scene, c);
    const auto& r = c.film;
    print(fmt::format(
        "modes [Hz]            {}\n"
        "tip                   amplitude {:.6g} m, mean {:.6g} m, period {} s "
        "(window {:.4g}..{:.4g} s)\n{}"
        "coupling              {}: {:.2f} iterations a step (max {}), {} "
        "steps short of the tolerance\n"
        "fluid                 {} cells, {:.1f} sub-iterations a step, {} "
        "steps short of the tolerance\n"
        "energy                fluid work {:.6g} J (the gas's side {:.6g} J), "
        "photo work {:.6g} J, film energy change {:.6g} J\n"
        "interface             {}\n"
        "gas load              {}\n{}"
        "cost                  {} steps, {:.3f} s wall (fluid {:.3f} s, plate "
        "{:.3f} s, mesh {:.3f} s)\n"
        "written               {}/results.json, probes.csv, coupling.csv, "
        "forces.csv{}\n",
        fmt::join(r.modes_hz, ", "), r.tip_amplitude_m, r.tip_mean_m,
        r.period_s ? fmt::format("{:.6g}", *r.period_s) : std::string("-"),
        r.steady_window_s[0], r.steady_window_s[1], range_line(r),
        lcefsi::scene::to_string(scene.effects.coupling),
        c.coupling_iterations_mean, c.coupling_iterations_max,
        c.coupling_unconverged_steps, c.fluid.cells, c.fluid_subiterations_mean,
        c.fluid_unconverged_steps, c.fluid_work_j, c.fluid_work_gas_side_j,
        c.photo_work_j, c.film_energy_change_j, interface_line(c),
        gas_load_line(c), theory_line(c), r.steps, r.wall_time_s.at("total"),
        r.wall_time_s.at("fluid"), r.wall_time_s.at("plate"),
        r.wall_time_s.at("mesh_motion"), out.string(),
        c.snapshots.empty()
            ? std::string()
            : fmt::format(", fields.xdmf ({} snapshots)", c.snapshots.size())));
    if (c.interrupted_by != 0)
      return stopped(c.interrupted_by, c.failure);
    if (!c.completed)
      throw CollectiveError(
          fmt::format("the run stopped at t = {:.6g} s (completed: false in "
                      "{}/results.json, the histories so far kept): {}",
                      r.probes.time.back(), out.string(), c.failure));
    return c.coupling_unconverged_steps + c.fluid_unconverged_steps == 0 ? 0
                                                                         : 2;
  }
  lcefsi::log::info("scene {}: film {} x {} x {} m, plate {} {} x {}, "
                    "dt {} s to {} s, output {}",
                    scene.file.string(), scene.film.length, scene.film.width,
                    scene.film.thickness,
                    lcefsi::scene::to_string(scene.plate.model),
                    scene.plate.elements[0], scene.plate.elements[1],
                    scene.time.dt, scene.time.end, out.string());
  const auto r = [&]
  {
    Interrupts guard;
    return lcefsi::driver::run(scene, &ck);
  }();
  if (lcefsi::Runtime::rank() == 0)
    lcefsi::io::write_run(out, scene, r);
  std::string modes;
  for (double f : r.modes_hz)
    modes += fmt::format("{}{:.6g}", modes.empty() ? "" : ", ", f);
  print(fmt::format(
      "modes [Hz]            {}\n"
      "light frequency       {:.6g} Hz\n"
      "tip amplitude         {:.6g} m (static under full light {:.6g} m)\n{}"
      "period                {} s\n"
      "phase lag             {} rad\n"
      "photo work per cycle  {} J\n{}"
      "cost                  {} unknowns, {} steps, {:.3f} s wall\n"
      "written               {}/results.json, probes.csv, scene.toml\n",
      modes, r.light_frequency_hz, r.tip_amplitude_m, r.tip_static_m,
      range_line(r), r.period_s ? fmt::format("{:.6g}", *r.period_s) : "-",
      r.phase_lag_rad ? fmt::format("{:.4f}", *r.phase_lag_rad) : "-",
      r.photo_work_per_cycle_j
          ? fmt::format("{:.6g}", *r.photo_work_per_cycle_j)
          : "-",
      r.ring_down ? fmt::format(
          "ring-down             {:.6g} Hz, Q {:.5g} ({:.2f} "
          "periods from {:.4g} s, fit residual {:.1e})\n",
          r.ring_down->frequency_hz, r.ring_down->quality_factor,
          r.ring_down->periods, r.ring_down_window_s[0], r.ring_down->residual)
                  : std::string(),
      r.plate_unknowns, r.steps, r.wall_time_s.at("total"), out.string()));
  if (r.interrupted_by != 0)
    return stopped(r.interrupted_by, r.failure);
  return 0;
}

int cmd_run(const Options& o)
{
  const auto scene = load_scene(o);
  const std::filesystem::path out
      = o.out_dir.empty() ? scene.output.dir : std::filesystem::path(o.out_dir);
  prepare_output(out, o.out_dir.empty() ? "output.dir" : "--out", scene);
  test_failure_hook();
  const int status = execute(scene, out, checkpoints(scene, out));
  print_uncertainty(out, scene);
  return status;
}

/// lcefsi resume DIR: the run in DIR continued from its newest checkpoint,
/// with the scene it started with (only time.end may change)
int cmd_resume(const Options& o)
{
  namespace fs = std::filesystem;
  const fs::path dir = o.out_dir;
  using lcefsi::scene::ResolvedKey;
  lcefsi::checkpoint::Info info;
  std::string file;
  std::vector<ResolvedKey> then;
  lcefsi::scene::Scene scene;
  try
  {
    LCEFSI_CHECK(fs::is_directory(dir),
                 "lcefsi resume '{}': no such folder; "
                 "allowed: the output folder of an lcefsi run",
                 dir.string());
    for (const auto& a : o.overrides)
    {
      const std::string key = a.substr(0, a.find('='));
      LCEFSI_CHECK(key == "time.end",
                   "lcefsi resume --set {}: only time.end may change when a "
                   "run is resumed (the state was computed with the rest of "
                   "its scene)",
                   a);
    }
    info = lcefsi::checkpoint::newest(dir);
    lcefsi::archive::Reader r(
        [&]
        {
          std::ifstream in(info.path / "scene.bin", std::ios::binary);
          LCEFSI_CHECK(in.good(),
                       "checkpoint {} has no scene.bin: it is "
                       "damaged",
                       info.path.string());
          return std::string(std::istreambuf_iterator<char>(in), {});
        }(),
        (info.path / "scene.bin").string());
    r(file, then);
    // the run's scene from the checkpoint; the one in the folder (written
    // when a run ends or stops) must still be it
    scene = lcefsi::scene::load(info.path / "scene.toml", o.overrides);
    const fs::path in_folder = dir / "scene.toml";
    std::map<std::string, std::string> now;
    for (const auto& k : fs::exists(in_folder)
                             ? lcefsi::scene::load(in_folder).resolved
                             : scene.resolved)
      now[k.key] = k.value;
    std::vector<std::string> changed;
    for (const auto& k : then)
      if (k.key != "time.end" && now.count(k.key) && now[k.key] != k.value)
        changed.push_back(fmt::format("{} (the run's {}, now {})", k.key,
                                      k.value, now[k.key]));
    LCEFSI_CHECK(changed.empty(),
                 "lcefsi resume '{}': {} differs from the scene the run "
                 "started with in {}; allowed: the run's own scene, with "
                 "only time.end changed (--set time.end=...)",
                 dir.string(), in_folder.string(), fmt::join(changed, ", "));
    LCEFSI_CHECK(run_kind(scene) == info.kind,
                 "lcefsi resume '{}': the newest checkpoint {} is of a {} run, "
                 "the scene of a {} run",
                 dir.string(), info.path.string(), info.kind, run_kind(scene));
    LCEFSI_CHECK(info.ranks == lcefsi::Runtime::size(),
                 "lcefsi resume '{}': checkpoint {} was written on {} MPI "
                 "ranks; resume it on as many (mpirun -np {}), not on {}",
                 dir.string(), info.path.string(), info.ranks, info.ranks,
                 lcefsi::Runtime::size());
    // in steps, as the run counts them (the checkpoint's time carries the
    // round-off of its sum)
    const long steps = static_cast<long>(
        std::ceil(scene.time.end / scene.time.dt - 1e-9 /* round-off */));
    LCEFSI_CHECK(steps >= info.step,
                 "lcefsi resume --set time.end={}: the checkpoint is after "
                 "time step {} (t = {:.6g} s), the scene ends after step {}; "
                 "allowed: time.end >= {:.6g} s",
                 scene.time.end, info.step, info.time, steps, info.time);
  }
  catch (const lcefsi::Error& e)
  {
    throw CollectiveError(e.what(), e.where());
  }
  // the run's scene as it started (keys, sources, file), time.end as asked
  for (auto& k : then)
    if (k.key == "time.end")
      for (const auto& n : scene.resolved)
        if (n.key == "time.end" && n.value != k.value)
          k = n;
  scene.resolved = then;
  scene.file = file;
  lcefsi::log::info("resuming {} from {} (step {}, t = {:.6g} s)", dir.string(),
                    info.path.string(), info.step, info.time);
  auto ck = checkpoints(scene, dir);
  ck.resume = info.path;
  const int status = execute(scene, dir, ck);
  print_uncertainty(dir, scene);
  return status;
}

int cmd_modes(const Options& o)
{
  const auto scene = load_scene(o);
  if (!scene.effects.structure)
    throw CollectiveError(fmt::format(
        "{}: the scene has no film (effects.structure = false: a flow past "
        "rigid walls), so it has no natural frequencies; allowed: a scene "
        "with a [film] table",
        scene.file.string()));
  const auto hz = lcefsi::driver::film_modes_hz(scene);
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
  // -v after the command (lcefsi run scene.toml -v) is the app's flag too
  app.fallthrough();
  Options o;
  app.add_flag("-v,--verbose", o.verbosity, "More log output (repeatable)");
  app.set_version_flag("--version", "lcefsi 0.1.0");
  app.footer("Example:\n"
             "  lcefsi init film --out my_film.toml    # a first scene, "
             "commented\n"
             "  lcefsi check my_film.toml              # every key resolved\n"
             "  lcefsi run my_film.toml --out out/my_film\n"
             "Every scene key: lcefsi keys (docs/keys.md).");

  auto* check = app.add_subcommand(
      "check", "Validate a scene and print it resolved: every key with its "
               "value, unit and source, the effects that will run and the "
               "solvers they need. Does no computation.");
  add_scene_options(check, o);
  check->footer("Example: lcefsi check scenes/film_air.toml --set "
                "gas.pressure=1013.25");

  auto* run = app.add_subcommand(
      "run", "Run a scene; write results.json, probes.csv and fields to the "
             "output folder.");
  add_scene_options(run, o);
  // an empty path is no folder (it would silently mean output.dir)
  const CLI::Validator non_empty(
      [](std::string& v)
      {
        return v.empty() ? std::string("an empty path; allowed: a folder path")
                         : std::string();
      },
      "PATH");
  run->add_option("--out", o.out_dir,
                  "Output folder (overrides output.dir of the scene)")
      ->check(non_empty);
  run->footer("Example: mpirun -np 2 lcefsi run scenes/film_air.toml --out "
              "out/film_air --set time.end=0.02");

  auto* modes = app.add_subcommand(
      "modes", "Natural frequencies and mode shapes of the scene's film.");
  add_scene_options(modes, o);
  modes->add_flag("--json", o.json, "Print {\"modes_hz\": [...]} as JSON");
  modes->footer("Example: lcefsi modes scenes/film_default.toml --set "
                "plate.elements=[16,16]");

  lcefsi::sweep::Options so;
  auto* sweep = app.add_subcommand(
      "sweep", "Run a scene over the Cartesian product of varied keys, each "
               "case a normal run in its own folder below --out, as many at "
               "once as --jobs; cases already finished are skipped (a "
               "stopped sweep resumes). Writes sweep.csv (a row per case: the "
               "varied keys, then the results.json scalars) and sweep.png.");
  sweep->add_option("scene", so.scene_file, "Scene file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  sweep
      ->add_option("--vary", so.vary,
                   "KEY=v1,v2,... (repeatable: the cases are the product); "
                   "keys that change together: KEY1:KEY2=a1:a2,b1:b2")
      ->required()
      ->take_all()
      ->allow_extra_args(false);
  sweep
      ->add_option("--set", so.overrides,
                   "Override a scene key in every case (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  sweep->add_option("--out", so.out_dir, "Sweep folder")
      ->required()
      ->check(non_empty);
  sweep->footer(
      "Example: lcefsi sweep scenes/film_air.toml --out "
      "out/sweep --vary gas.pressure=101325,10132.5,1013.25 --jobs 2");
  sweep->add_option("--jobs", so.jobs,
                    "Cases run at once (default: the cores over --ranks)");
  sweep->add_option("--ranks", so.ranks,
                    "MPI ranks of each case (mpiexec -n; default 1)");
  sweep->add_option("--emit", so.emit,
                    "slurm: run nothing, write DIR/sweep.slurm, a Slurm "
                    "job-array script of one task an unfinished case (sbatch "
                    "it; then the same command without --emit writes "
                    "sweep.csv)");

  lcefsi::converge::Options co;
  std::string converge_target = "1%";
  auto* converge = app.add_subcommand(
      "converge",
      "Run a scene on three or more systematically refined levels (each an "
      "ordinary run of a sweep, in its own folder below --out; finished "
      "levels are skipped), and the finest level again with its iteration "
      "tolerances ten times tighter. For every scalar of results.json (and "
      "each named line probe's extremes, as line_<name>.u1_min): the "
      "observed order, the Richardson-extrapolated value, the fine-grid GCI "
      "(Celik et al. 2008) and the convergence type, and the cheapest level "
      "whose GCI meets --target. Writes converge.csv, converge.json and "
      "converge.png.");
  converge->add_option("scene", co.scene_file, "Scene file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  converge
      ->add_option("--refine", co.refine,
                   "What is refined: grid (the fluid's cells and the plate's "
                   "elements), fluid, plate, dt, joined by commas (grid,dt: "
                   "together)")
      ->required();
  converge->add_option("--levels", co.levels,
                       "Levels, the scene as given the coarsest (at least 3)");
  converge->add_option("--ratio", co.ratio,
                       "Refinement ratio between levels (at least 1.3)");
  converge->add_option("--target", converge_target,
                       "GCI the cheapest level must meet, as 1% or 0.01");
  converge
      ->add_option("--quantity", co.quantities,
                   "A results.json scalar the target applies to (repeatable; "
                   "default: every answer, not the diagnostics such as "
                   "interface.* and grid_quality.*)")
      ->take_all()
      ->allow_extra_args(false);
  converge->add_option("--formal-order", co.formal_order,
                       "The scheme's order, used where the observed one is "
                       "implausible");
  converge
      ->add_option("--set", co.overrides,
                   "Override a scene key in every level (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  converge->add_option("--out", co.out_dir, "Convergence-study folder")
      ->required()
      ->check(non_empty);
  converge->add_option("--jobs", co.jobs,
                       "Levels run at once (default: the cores over --ranks)");
  converge->add_option("--ranks", co.ranks,
                       "MPI ranks of each level (mpiexec -n; default 1)");
  converge->footer("Example: lcefsi converge scenes/film_default.toml "
                   "--refine grid --set \"plate.elements=[4,1]\" --out "
                   "out/converge --quantity modes_hz.0 --target 0.1%");

  auto* resume = app.add_subcommand(
      "resume", "Continue a run stopped by a signal or killed, in its output "
                "folder, from its newest checkpoint (output.checkpoint_interval"
                "): the outputs are those of the run uninterrupted, bit for "
                "bit. Run it on as many MPI ranks as the run had.");
  resume->footer("Example: lcefsi resume out/film_air --set time.end=0.02");
  resume->add_option("dir", o.out_dir, "The run's output folder")
      ->required()
      ->check(non_empty);
  resume
      ->add_option("--set", o.overrides,
                   "Only time.end=T: run on to a later end")
      ->take_all()
      ->allow_extra_args(false);

  std::string init_kind;
  std::string init_out;
  auto* init = app.add_subcommand(
      "init", "Write a short, commented first scene of one's own: film (a "
              "lit film in vacuum), gas (the film in air) or flap (Wall's "
              "flap). It passes check and runs as written; it never "
              "overwrites a file.");
  init->add_option("kind", init_kind, "film, gas or flap")
      ->required()
      ->check(CLI::IsMember(lcefsi::init::kinds()));
  init->add_option("--out", init_out, "The scene file to write (new)")
      ->required()
      ->check(non_empty);
  init->footer("Example: lcefsi init gas --out my_film_air.toml && lcefsi "
               "check my_film_air.toml");

  bool keys_markdown = false;
  auto* keys = app.add_subcommand(
      "keys", "Every scene key with its unit, default, allowed values and "
              "meaning, by table (docs/keys.md is `lcefsi keys --markdown`).");
  keys->add_flag("--markdown", keys_markdown,
                 "Print the reference as Markdown tables");
  keys->footer("Example: lcefsi keys | grep -A1 beta");

  // a mistyped command: name it and the commands there are
  const std::vector<std::string> commands = {
      "check", "run", "resume", "modes", "sweep", "converge", "keys", "init"};
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a.empty() || a[0] == '-')
      continue;
    if (std::find(commands.begin(), commands.end(), a) == commands.end())
    {
      std::string near;
      std::size_t best = 3; // at most two edits away
      for (const auto& c : commands)
        if (const std::size_t d = lcefsi::edit_distance(a, c); d < best)
        {
          best = d;
          near = c;
        }
      fmt::print(stderr,
                 "error: unknown command '{}'{}; allowed: {} (see "
                 "lcefsi --help)\n",
                 a,
                 near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near),
                 fmt::join(commands, ", "));
      return 1;
    }
    break;
  }
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    return app.exit(e);
  }

  if (*init)
  {
    // a file from a template: no scene to read, no MPI
    try
    {
      lcefsi::init::write(init_kind, init_out);
    }
    catch (const std::exception& e)
    {
      fmt::print(stderr, "error: {}\n", e.what());
      return 1;
    }
    fmt::print("wrote {} ({} scene); next: lcefsi check {}\n", init_out,
               init_kind, init_out);
    return 0;
  }
  if (*keys)
  {
    // the key table alone: no scene, no MPI
    fmt::print("{}", lcefsi::scene::keys_reference(keys_markdown));
    return 0;
  }
  if (*sweep)
  {
    // the cases are child processes with their own MPI: the sweep itself
    // starts none
    so.verbosity = o.verbosity;
    try
    {
      return lcefsi::sweep::run(so);
    }
    catch (const std::exception& e)
    {
      fmt::print(stderr, "error: {}\n", e.what());
      return 1;
    }
  }

  if (*converge)
  {
    // the levels are child processes with their own MPI
    co.verbosity = o.verbosity;
    try
    {
      co.target = lcefsi::converge::parse_target(converge_target);
      return lcefsi::converge::run(co);
    }
    catch (const std::exception& e)
    {
      fmt::print(stderr, "error: {}\n", e.what());
      return 1;
    }
  }

  lcefsi::Runtime runtime(argc, argv, o.verbosity);
  const int rank = lcefsi::Runtime::rank();
  const bool parallel = lcefsi::Runtime::size() > 1;
  try
  {
    if (*check)
      return cmd_check(o);
    if (*run)
      return cmd_run(o);
    if (*resume)
      return cmd_resume(o);
    if (*modes)
      return cmd_modes(o);
  }
  catch (const CollectiveError& e)
  {
    // raised alike on every rank: printed once, every rank returns
    if (rank == 0)
      fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  catch (const std::exception& e)
  {
    // raised on some ranks only, perhaps on one: the others may be waiting
    // in a collective call for it, so the run ends on every rank. Rank 0
    // prints at once; another rank prints after a moment, unless rank 0's
    // abort (the same error raised there too) has ended it first, so that
    // a message is printed once.
    const auto* lerr = dynamic_cast<const lcefsi::Error*>(&e);
    if (!parallel)
    {
      fmt::print(stderr, "error: {}\n", e.what());
      if (lerr && !lerr->where().empty())
        lcefsi::log::debug("raised at {}", lerr->where());
      return 1;
    }
    if (rank != 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    fmt::print(stderr, "error on rank {} of {}: {}\n", rank,
               lcefsi::Runtime::size(), e.what());
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  }
  return 0;
}

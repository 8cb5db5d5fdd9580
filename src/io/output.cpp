// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "io/output.h"
#include "common/Runtime.h"
#include "common/error.h"
#include "coupling/CouplingParameters.h"
#include "fluid/stokes_cylinder.h"
#include "io/xdmf.h"

#include <algorithm>
#include <fmt/format.h>
#include <fmt/os.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <unistd.h>

namespace lcefsi::io
{
namespace
{
nlohmann::json optional(const std::optional<double>& v)
{
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

void write_text(const std::filesystem::path& file, const std::string& text)
{
  // a temporary file, then a rename: a crash while writing never leaves a
  // torn results.json or scene.toml
  const std::filesystem::path tmp
      = file.parent_path()
        / fmt::format(".{}.lcefsi-{}.tmp", file.filename().string(),
                      static_cast<long>(getpid()));
  {
    std::ofstream out(tmp);
    LCEFSI_CHECK(out.good(), "cannot write {}", tmp.string());
    out << text;
    out.flush();
    LCEFSI_CHECK(out.good(), "error while writing {}", tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  LCEFSI_CHECK(!ec, "cannot rename {} to {}: {}", tmp.string(), file.string(),
               ec.message());
}

/// forces.csv: the force history of every named wall
void write_forces(const std::filesystem::path& dir,
                  const driver::FluidRunResult& r)
{
  auto csv = fmt::output_file((dir / "forces.csv").string());
  csv.print("time_s");
  for (const auto& w : r.walls)
    csv.print(",{0}_fx,{0}_fy,{0}_fz,{0}_cd,{0}_cl", w.name);
  csv.print("\n");
  for (std::size_t i = 0; i < r.time.size(); ++i)
  {
    csv.print("{:.9e}", r.time[i]);
    for (const auto& w : r.walls)
      csv.print(",{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}", w.force[i][0],
                w.force[i][1], w.force[i][2], w.cd[i], w.cl[i]);
    csv.print("\n");
  }
}

/// probes.csv: the film's tip history
void write_probes(const std::filesystem::path& dir, const driver::Probes& p)
{
  auto csv = fmt::output_file((dir / "probes.csv").string());
  csv.print("{}\n", probes_header);
  for (std::size_t i = 0; i < p.time.size(); ++i)
    csv.print("{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n", p.time[i],
              p.tip_displacement[i], p.tip_velocity[i], p.light[i],
              p.photo_moment_x[i], p.photo_work[i],
              i < p.tip_x_displacement.size() ? p.tip_x_displacement[i] : 0.0);
}

/// The statistics of every named wall over the analysis window
nlohmann::json walls_json(const driver::FluidRunResult& r)
{
  using nlohmann::json;
  json walls = json::object();
  for (const auto& w : r.walls)
  {
    json o;
    o["drag_coefficient_mean"] = w.drag_coefficient_mean;
    o["lift_coefficient_mean"] = w.lift_coefficient_mean;
    o["lift_coefficient_amplitude"] = w.lift_coefficient_amplitude;
    o["frequency_hz"] = w.frequency_hz ? json(*w.frequency_hz) : json();
    o["strouhal"] = w.strouhal ? json(*w.strouhal) : json();
    o["lift_mean"] = w.lift_mean;
    o["lift_amplitude"] = w.lift_amplitude;
    walls[w.name] = o;
  }
  return walls;
}

/// The fluid's properties: cells, density, viscosity, beta, velocity scale,
/// Reynolds number, reference length
void fluid_properties_json(nlohmann::json& j, const driver::FluidRunResult& r)
{
  j["cells"] = r.cells;
  j["density_kg_m3"] = r.density;
  j["viscosity_pa_s"] = r.viscosity;
  j["beta_m2_s2"] = r.beta;
  j["velocity_scale_m_s"] = r.velocity_scale;
  j["reynolds"] = r.reynolds;
  j["reference_length_m"] = r.reference_length;
}

/// A moving grid's mover iterations and worst quality
void grid_motion_json(nlohmann::json& j, const scene::Scene& s,
                      const driver::FluidRunResult& r)
{
  j["mesh_motion"] = scene::to_string(s.effects.mesh_motion);
  if (!r.mesh_iterations.empty())
  {
    double sum = 0.0;
    for (int it : r.mesh_iterations)
      sum += it;
    j["mesh_iterations_mean"] = sum / r.mesh_iterations.size();
    j["mesh_iterations_max"]
        = *std::max_element(r.mesh_iterations.begin(), r.mesh_iterations.end());
    j["mesh_unconverged_updates"] = r.mesh_unconverged;
  }
  const auto& q = r.grid_quality_worst;
  j["grid_quality"] = {{"min_volume_m3", q.min_volume},
                       {"max_skewness", q.max_skewness},
                       {"max_aspect_ratio_change", q.max_aspect_change}};
}
} // namespace

namespace
{
/// Two TOML values the same: numbers (or arrays of numbers) to 1e-9
/// relative, anything else as text
bool same_value(const std::string& a, const std::string& b)
{
  auto numbers = [](std::string t, std::vector<double>& v)
  {
    std::erase_if(t, [](char c) { return c == '[' || c == ']' || c == ' '; });
    std::size_t start = 0;
    while (start <= t.size())
    {
      const std::size_t end = std::min(t.find(',', start), t.size());
      const std::string item = t.substr(start, end - start);
      std::size_t used = 0;
      try
      {
        v.push_back(std::stod(item, &used));
      }
      catch (const std::exception&)
      {
        return false;
      }
      if (used != item.size())
        return false;
      start = end + 1;
    }
    return !v.empty();
  };
  std::vector<double> x, y;
  if (numbers(a, x) && numbers(b, y))
  {
    if (x.size() != y.size())
      return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (std::abs(x[i] - y[i])
          > 1e-9 * std::max(std::abs(x[i]), std::abs(y[i])))
        return false;
    return true;
  }
  return a == b;
}
/// results.json "uncertainty": where output.uncertainty names a converge
/// study and this scene's settings are one of its levels (every key the
/// study varied or set has the level's value, no other key was set on the
/// command line, and, where the study recorded each level's resolved
/// scene, every key but output.* has the level's value), that level's GCI
/// and band of each quantity, with the study's date and command; else null
/// and the reason under "not_computed"
void add_uncertainty(nlohmann::json& j, const scene::Scene& s)
{
  using nlohmann::json;
  if (s.output.uncertainty.empty())
    return;
  const std::string study = s.output.uncertainty.string();
  auto none = [&](const std::string& reason)
  {
    j["uncertainty"] = nullptr;
    if (!j.contains("not_computed") || !j["not_computed"].is_object())
      j["not_computed"] = json::object();
    j["not_computed"]["uncertainty"] = reason;
  };
  json c;
  try
  {
    std::ifstream in(s.output.uncertainty);
    c = json::parse(in);
  }
  catch (const json::exception& e)
  {
    return none(
        fmt::format("the study {} cannot be read: {}", study, e.what()));
  }
  // the run's value of a key, in TOML spelling, and whether --set gave it
  std::map<std::string, const scene::ResolvedKey*> run;
  for (const auto& k : s.resolved)
    run[k.key] = &k;
  // the study's own --set keys and values
  std::map<std::string, std::string> base;
  for (const auto& o : c.value("overrides", json::array()))
  {
    const std::string t = o.get<std::string>();
    const auto eq = t.find('=');
    base[t.substr(0, eq)] = eq == std::string::npos ? "" : t.substr(eq + 1);
  }
  std::string first_mismatch;
  for (std::size_t k = 0; k < c["levels"].size(); ++k)
  {
    const json& l = c["levels"][k];
    const std::string name = l.value("name", "");
    if (name.ends_with("_tight"))
      continue;
    std::map<std::string, std::string> want = base;
    for (auto it = l["set"].begin(); it != l["set"].end(); ++it)
      want[it.key()] = it.value().get<std::string>();
    std::string mismatch;
    if (l.contains("resolved") && l["resolved"].is_object())
    {
      // the study recorded every key of the level: all must match, so that
      // an edit of the scene file after the study is seen as well
      const json& lr = l["resolved"];
      for (auto it = lr.begin(); it != lr.end() && mismatch.empty(); ++it)
      {
        const auto r = run.find(it.key());
        const std::string value = it.value().get<std::string>();
        if (r == run.end() || !same_value(r->second->value, value))
          mismatch = fmt::format("{} = {} here, {} at {}", it.key(),
                                 r == run.end() ? "-" : r->second->value, value,
                                 name);
      }
      // a key the study did not have (a newer program's) only at its default
      for (const auto& key : s.resolved)
        if (mismatch.empty() && !key.key.starts_with("output.")
            && !lr.contains(key.key) && key.source != scene::Source::Default)
          mismatch = fmt::format("{} = {} here, a key {} does not have",
                                 key.key, key.value, name);
    }
    for (const auto& [key, value] : want)
    {
      if (!mismatch.empty())
        break;
      // what is written, not what is computed
      if (key == "output.field_interval" || key == "output.checkpoint_interval"
          || key == "output.checkpoint_keep" || key == "output.dir")
        continue;
      const auto r = run.find(key);
      if (r == run.end() || !same_value(r->second->value, value))
      {
        mismatch
            = fmt::format("{} = {} here, {} at {}", key,
                          r == run.end() ? "-" : r->second->value, value, name);
        break;
      }
    }
    // a key given on the command line that the study did not vary or set
    if (mismatch.empty())
      for (const auto& key : s.resolved)
        if (key.source == scene::Source::CommandLine && !want.count(key.key)
            && !key.key.starts_with("output."))
        {
          mismatch = fmt::format("--set {} = {} is no setting of the study",
                                 key.key, key.value);
          break;
        }
    if (!mismatch.empty())
    {
      if (first_mismatch.empty())
        first_mismatch = mismatch;
      continue;
    }
    json q = json::object();
    for (auto it = c["quantities"].begin(); it != c["quantities"].end(); ++it)
    {
      const json& v = it.value();
      const json& g = v["gci_by_level"];
      const json& u = v.value("uncertainty_by_level", json::array());
      const json& t = v.value("type_by_level", json::array());
      // from the third level on; a divergent quantity has no GCI there and
      // is carried with gci and band null, so that the run says so
      if (k < 2 || k >= g.size())
        continue;
      q[it.key()]
          = {{"gci", g[k]},
             {"band", k < u.size() ? u[k] : json(nullptr)},
             {"value_in_study", v["values"][k]},
             {"order", v["order"]},
             {"type", k < t.size() && !t[k].is_null() ? t[k] : v["type"]},
             {"asymptotic", v["asymptotic"]}};
    }
    if (q.empty())
      return none(fmt::format("the settings are level {} of the study {}, "
                              "one of its two coarsest: no GCI there",
                              name, study));
    j["uncertainty"] = {{"study", study},
                        {"date", c.value("date", "")},
                        {"command", c.value("command", "")},
                        {"level", name},
                        {"matched", l.contains("resolved")
                                        ? "every key of the level's scene"
                                        : "the keys the study set or varied "
                                          "(it records no resolved scene)"},
                        {"quantities", q}};
    return;
  }
  none(fmt::format("the settings are no level of the study {} ({})", study,
                   first_mismatch));
}
} // namespace

nlohmann::json effects_json(const scene::Scene& s)
{
  const auto& e = s.effects;
  return {{"light", e.light},
          {"fluid", e.fluid},
          {"structure", e.structure},
          {"rarefaction", e.rarefaction},
          {"structural_damping", e.structural_damping},
          {"mesh_motion", scene::to_string(e.mesh_motion)},
          {"coupling", scene::to_string(e.coupling)}};
}

nlohmann::json scene_json(const scene::Scene& s)
{
  nlohmann::json keys = nlohmann::json::object();
  for (const auto& k : s.resolved)
    keys[k.key] = {{"value", k.value},
                   {"unit", k.unit},
                   {"source", scene::to_string(k.source)}};
  return {{"file", s.file.string()}, {"keys", keys}};
}

std::string results_json(const scene::Scene& s, const driver::RunResult& r)
{
  using nlohmann::json;
  json j;
  // a run in vacuum that returns has reached time.end unless a signal
  // stopped it (a numerical failure throws)
  j["completed"] = r.completed;
  if (!r.completed)
    j["failure"] = r.failure;
  j["effects"] = effects_json(s);
  j["modes_hz"] = r.modes_hz;
  j["light_frequency_hz"] = r.light_frequency_hz;
  j["tip_amplitude_m"] = r.tip_amplitude_m;
  j["tip_half_swing_m"] = r.tip_half_swing_m;
  j["tip_mean_m"] = r.tip_mean_m;
  j["tip_static_m"] = r.tip_static_m;
  j["tip_static_position_m"] = r.tip_static_position_m;
  j["film_kinematics"] = {{"model", r.nonlinear ? "nonlinear" : "linear"},
                          {"reason", r.kinematics_reason}};
  j["max_slope_rad"] = r.max_slope_rad;
  j["max_surface_strain"] = r.max_surface_strain;
  j["period_s"] = optional(r.period_s);
  j["phase_lag_rad"] = optional(r.phase_lag_rad);
  j["damping_ratio_mode1"] = r.damping_ratio_mode1;
  j["photo_work_per_cycle_j"] = optional(r.photo_work_per_cycle_j);
  j["steady_window_s"] = r.steady_window_s;
  if (const auto& rd = r.ring_down)
    j["ring_down"] = {{"window_s", r.ring_down_window_s},
                      {"frequency_hz", rd->frequency_hz},
                      {"damped_frequency_hz", rd->damped_frequency_hz},
                      {"quality_factor", rd->quality_factor},
                      {"damping_ratio", rd->damping_ratio},
                      {"amplitude_m", rd->amplitude},
                      {"periods", rd->periods},
                      {"fit_residual", rd->residual},
                      {"poles", rd->poles}};
  else
    j["ring_down"] = nullptr;
  j["wall_time_s"] = r.wall_time_s;
  j["not_computed"] = r.not_computed;
  j["cost"] = {{"plate_model", scene::to_string(s.plate.model)},
               {"plate_unknowns", r.plate_unknowns},
               {"steps", r.steps},
               {"dt_s", s.time.dt},
               {"newton_iterations_max", r.newton_iterations_max},
               {"newton_residual_max", r.newton_residual_max}};
  j["scene"] = scene_json(s);
  j["ranks"] = Runtime::size();
  add_uncertainty(j, s);
  return j.dump(2) + "\n";
}

void write_fluid_run(const std::filesystem::path& dir, const scene::Scene& s,
                     const driver::FluidRunResult& r)
{
  using nlohmann::json;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  LCEFSI_CHECK(!ec, "cannot create output folder {}: {}", dir.string(),
               ec.message());
  json j;
  // the run reached its end (steady: converged or out of iterations, as
  // "converged" says; a numerical failure throws) unless a signal stopped it
  j["completed"] = r.completed;
  if (!r.completed)
    j["failure"] = r.failure;
  j["effects"] = effects_json(s);
  fluid_properties_json(j, r);
  j["iterations"] = r.iterations;
  j["fluid_solver"] = s.fluid.solver == scene::FluidSolverType::Multigrid
                          ? "multigrid"
                      : s.fluid.solver == scene::FluidSolverType::NewtonKrylov
                          ? "newton_krylov"
                          : "af_adi";
  j["multigrid_levels"] = r.levels;
  j["work_units"] = r.work_units;
  j["converged"] = r.converged;
  j["residual"] = {{"continuity", r.residual[0]},
                   {"momentum_x", r.residual[1]},
                   {"momentum_y", r.residual[2]},
                   {"momentum_z", r.residual[3]}};
  j["wall_time_s"] = r.wall_time_s;
  if (r.moving)
  {
    const auto& mo = s.fluid.motion;
    j["moving_wall"] = mo.wall;
    j["force_amplitude_n_per_m"] = r.motion_force_fitted
                                       ? json(r.motion_force_amplitude)
                                       : json(nullptr);
    j["force_phase_rad"]
        = r.motion_force_fitted ? json(r.motion_force_phase) : json(nullptr);
    j["diameter_m"] = r.body_size;
    j["frequency_hz"] = mo.frequency;
    j["amplitude_m"] = mo.amplitude;
    // a circle (o_grid) oscillating in fluid at rest: the unsteady Stokes
    // force of Sader's hydrodynamic function, the small-amplitude limit
    if (s.fluid.grid.type == scene::FluidGridType::OGrid
        && s.fluid.boundary[4].name == mo.wall
        && s.fluid.boundary[5].type == scene::FluidBoundaryType::Farfield
        && s.fluid.boundary[5].velocity == std::array<double, 3>{0, 0, 0})
    {
      const auto st = fluid::stokes::stokes_cylinder_force(
          r.density, r.viscosity, r.body_size,
          2.0 * std::numbers::pi * mo.frequency, mo.amplitude);
      j["stokes_force_amplitude_n_per_m"] = st.amplitude;
      j["stokes_force_phase_rad"] = st.phase;
    }
    grid_motion_json(j, s, r);
  }
  if (r.unsteady)
  {
    j["mode"] = "unsteady";
    j["steps"] = r.time.size();
    j["time_s"] = r.time.empty() ? 0.0 : r.time.back();
    long unconverged = 0;
    int most = 0;
    for (std::size_t i = 0; i < r.time.size(); ++i)
    {
      unconverged += r.step_converged[i] ? 0 : 1;
      most = std::max(most, r.subiterations[i]);
    }
    j["subiterations_total"] = r.iterations;
    j["subiterations_mean"]
        = r.time.empty() ? 0.0 : double(r.iterations) / r.time.size();
    j["subiterations_max"] = most;
    j["unconverged_steps"] = unconverged;
    j["analysis_window_s"] = r.analysis_window_s;
    j["walls"] = walls_json(r);
    // per wall at the top level too: <name>_lift_mean, <name>_lift_amplitude
    // [N/m of span in 2-D, N in 3-D]
    for (const auto& w : r.walls)
    {
      j[w.name + "_lift_mean"] = w.lift_mean;
      j[w.name + "_lift_amplitude"] = w.lift_amplitude;
    }
    // the headline numbers of the first named wall
    if (!r.walls.empty())
    {
      const auto& w = r.walls.front();
      j["strouhal"] = w.strouhal ? json(*w.strouhal) : json();
      j["shedding_frequency_hz"]
          = w.frequency_hz ? json(*w.frequency_hz) : json();
      j["drag_coefficient_mean"] = w.drag_coefficient_mean;
      j["lift_coefficient_amplitude"] = w.lift_coefficient_amplitude;
    }
  }
  else
  {
    j["mode"] = "steady";
    json walls = json::object();
    for (const auto& w : r.walls)
      walls[w.name] = {{"force", w.force.back()},
                       {"drag_coefficient", w.cd.back()},
                       {"lift_coefficient", w.cl.back()}};
    j["walls"] = walls;
    if (!r.walls.empty())
      j["drag_coefficient"] = r.walls.front().cd.back();
  }
  j["us_per_cell_iteration"]
      = r.iterations > 0 ? 1e6 * r.wall_time_s.at("fluid")
                               / (static_cast<double>(r.cells) * r.iterations)
                         : 0.0;
  j["not_computed"] = r.not_computed;
  j["scene"] = scene_json(s);
  j["ranks"] = Runtime::size();
  add_uncertainty(j, s);
  write_text(dir / "results.json", j.dump(2) + "\n");
  write_text(dir / "scene.toml", scene::to_toml(s));
  {
    auto csv = fmt::output_file((dir / "residual.csv").string());
    csv.print("iteration,residual\n");
    for (auto& [it, res] : r.history)
      csv.print("{},{:.6e}\n", it, res);
  }
  if (r.unsteady)
  {
    auto steps = fmt::output_file((dir / "steps.csv").string());
    steps.print("step,time_s,subiterations,residual,converged\n");
    for (std::size_t i = 0; i < r.time.size(); ++i)
      steps.print("{},{:.9e},{},{:.6e},{}\n", i + 1, r.time[i],
                  r.subiterations[i], r.step_residual[i],
                  r.step_converged[i] ? 1 : 0);
    if (!r.walls.empty())
      write_forces(dir, r);
  }
  if (r.grid && !r.field.empty())
    write_xdmf(dir, "fluid", *r.grid, r.field);
  for (const auto& l : r.lines)
  {
    auto csv = fmt::output_file((dir / ("line_" + l.name + ".csv")).string());
    csv.print("x,y,z,p,u1,u2,u3\n");
    for (std::size_t i = 0; i < l.points.size(); ++i)
      csv.print("{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n",
                l.points[i][0], l.points[i][1], l.points[i][2], l.values[i][0],
                l.values[i][1], l.values[i][2], l.values[i][3]);
  }
}

std::string modes_json(const std::vector<double>& modes_hz)
{
  return nlohmann::json{{"modes_hz", modes_hz}}.dump() + "\n";
}

void write_run(const std::filesystem::path& dir, const scene::Scene& s,
               const driver::RunResult& r)
{
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  LCEFSI_CHECK(!ec, "cannot create output folder {}: {}", dir.string(),
               ec.message());
  write_text(dir / "results.json", results_json(s, r));
  write_text(dir / "scene.toml", scene::to_toml(s));

  write_probes(dir, r.probes);
}

void write_coupled_run(const std::filesystem::path& dir, const scene::Scene& s,
                       const driver::CoupledRunResult& r)
{
  using nlohmann::json;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  LCEFSI_CHECK(!ec, "cannot create output folder {}: {}", dir.string(),
               ec.message());
  // the film's keys, then the coupling's and the fluid's
  json j = json::parse(results_json(s, r.film));
  const auto& fr = r.fluid;
  j["completed"] = r.completed;
  if (!r.completed)
    j["failure"] = r.failure;
  j["coupling"] = scene::to_string(s.effects.coupling);
  j["acceleration"]
      = s.effects.coupling == scene::Coupling::Strong
            ? json(coupling::to_string(s.coupling.iteration.acceleration))
            : json(nullptr);
  j["coupling_iterations_mean"] = r.coupling_iterations_mean;
  j["coupling_iterations_max"] = r.coupling_iterations_max;
  j["coupling_unconverged_steps"] = r.coupling_unconverged_steps;
  j["fluid_subiterations_mean"] = r.fluid_subiterations_mean;
  j["fluid_unconverged_steps"] = r.fluid_unconverged_steps;
  j["interface"] = {{"node_rows", r.interface_nodes},
                    {"face_rows", r.interface_faces},
                    {"plate_unknowns", r.film.plate_unknowns}};
  j["fluid_work_j"] = r.fluid_work_j;
  j["photo_work_j"] = r.photo_work_j;
  j["film_energy_change_j"] = r.film_energy_change_j;
  j["structural_dissipation_j"] = r.structural_dissipation_j;
  auto optional_value = [](const std::optional<double>& v)
  { return v ? json(*v) : json(nullptr); };
  j["fluid_work_per_cycle_j"] = optional_value(r.fluid_work_per_cycle_j);
  j["structural_dissipation_per_cycle_j"]
      = optional_value(r.structural_dissipation_per_cycle_j);
  j["efficiency"] = optional_value(r.efficiency);
  j["energy_balance_error"] = optional_value(r.energy_balance_error);
  j["fluid_work_gas_side_j"] = r.fluid_work_gas_side_j;
  j["fluid_work_gas_side_per_cycle_j"]
      = optional_value(r.fluid_work_gas_side_per_cycle_j);
  j["interface_energy_error"] = optional_value(r.interface_energy_error);
  j["interface_energy_error_j"] = r.interface_energy_error_j;
  j["interface_velocity_mismatch"]
      = optional_value(r.interface_velocity_mismatch);
  j["clamp_force_x_mean_n"] = optional_value(r.clamp_force_x_mean_n);
  j["clamp_force_x_amplitude_n"] = optional_value(r.clamp_force_x_amplitude_n);
  j["clamp_force_z_mean_n"] = optional_value(r.clamp_force_z_mean_n);
  j["clamp_force_z_amplitude_n"] = optional_value(r.clamp_force_z_amplitude_n);
  j["added_mass_ratio"] = optional_value(r.added_mass_ratio);
  j["gas_damping_ratio"] = optional_value(r.gas_damping_ratio);
  j["fluid_resonance_hz"] = optional_value(r.fluid_resonance_hz);
  j["quality_factor"] = optional_value(r.quality_factor);
  j["gas_quality_factor"] = optional_value(r.gas_quality_factor);
  if (const auto& t = r.sader)
  {
    j["sader"] = {{"theory", "slender beam (L >> b) in a viscous fluid at "
                             "rest, Sader, J. Appl. Phys. 84, 64 (1998)"},
                  {"fluid_resonance_hz", t->resonance_hz},
                  {"quality_factor", t->quality_factor},
                  {"reynolds", t->reynolds},
                  {"mass_ratio", t->mass_ratio},
                  {"gamma", {t->gamma.real(), t->gamma.imag()}}};
    // the theory's Q is the gas's alone: against the film's own damping
    // too it would compare the structure's
    if (r.fluid_resonance_hz && r.gas_quality_factor)
    {
      j["sader"]["fluid_resonance_error"]
          = *r.fluid_resonance_hz / t->resonance_hz - 1.0;
      j["sader"]["quality_factor_error"]
          = *r.gas_quality_factor / t->quality_factor - 1.0;
    }
  }
  else
    j["sader"] = nullptr;
  fluid_properties_json(j, fr);
  grid_motion_json(j, s, fr);
  j["walls"] = walls_json(fr);
  j["time_s"] = fr.time.empty() ? 0.0 : fr.time.back();
  write_text(dir / "results.json", j.dump(2) + "\n");
  write_text(dir / "scene.toml", scene::to_toml(s));
  write_probes(dir, r.film.probes);
  if (!fr.walls.empty())
    write_forces(dir, fr);
  {
    auto csv = fmt::output_file((dir / "coupling.csv").string());
    csv.print("{}\n", coupling_header);
    for (std::size_t i = 0; i < r.steps.size(); ++i)
    {
      const auto& c = r.steps[i];
      const std::array<double, 2> clamp = i < r.clamp_force.size()
                                              ? r.clamp_force[i]
                                              : std::array<double, 2>{};
      csv.print("{},{:.9e},{},{:.6e},{:.6e},{},{},{},{:.9e},{:.9e},{:.9e},{:."
                "9e},{:.9e},{:.9e},{:.6e},{:.6e}\n",
                i + 1, c.time, c.iterations, c.residual, c.relative_residual,
                c.converged ? 1 : 0, c.fluid_subiterations,
                c.fluid_converged ? 1 : 0, c.fluid_work, c.film_energy,
                c.dissipation, clamp[0], clamp[1], c.gas_side_work,
                c.interface_velocity_mismatch, c.film_face_velocity_max);
    }
  }
  if (!r.snapshots.empty() && fr.grid)
  {
    const auto& nc = fr.grid->n_cells();
    write_xdmf_series(dir, "fields", {nc[0], nc[1], nc[2]}, r.snapshots);
  }
  if (fr.grid && !fr.field.empty())
  {
    write_xdmf(dir, "fluid", *fr.grid, fr.field);
    // a 2-D scene's plane at the last step, for plots without HDF5: the
    // grid's nodes (j = 0) and the cells' p, u1, u3
    const auto& g = *fr.grid;
    const auto& n = g.n_cells();
    if (n[1] == 1)
    {
      auto nodes = fmt::output_file((dir / "plane_nodes.csv").string());
      nodes.print("i,k,x_m,z_m\n");
      for (std::int32_t k = 0; k <= n[2]; ++k)
        for (std::int32_t i = 0; i <= n[0]; ++i)
        {
          const auto x = g.node(i, 0, k);
          nodes.print("{},{},{:.9e},{:.9e}\n", i, k, x[0], x[2]);
        }
      auto cells = fmt::output_file((dir / "plane_cells.csv").string());
      cells.print("i,k,p_pa,u1_m_s,u3_m_s\n");
      for (std::int32_t k = 0; k < n[2]; ++k)
        for (std::int32_t i = 0; i < n[0]; ++i)
        {
          const std::size_t c = 4 * (static_cast<std::size_t>(i) + n[0] * k);
          cells.print("{},{},{:.9e},{:.9e},{:.9e}\n", i, k, fr.field[c],
                      fr.field[c + 1], fr.field[c + 3]);
        }
    }
  }
}

std::vector<std::string> planned_outputs(const scene::Scene& s)
{
  // "checkpoints" is the folder of a time-stepped run's checkpoints
  if (s.effects.fluid && s.effects.structure)
    // tip.png, flap.png and frames.png are drawn by scripts/plot_tip.py,
    // scripts/plot_flap.py and scripts/plot_frames.py
    return {"results.json",    "probes.csv", "scene.toml", "coupling.csv",
            "forces.csv",      "fluid.xdmf", "fluid.h5",   "plane_nodes.csv",
            "plane_cells.csv", "tip.png",    "flap.png",   "fields.xdmf",
            "fields.h5",       "frames.png", "checkpoints"};
  if (!(s.effects.fluid && !s.effects.structure))
    // tip.png is drawn by scripts/plot_tip.py from probes.csv
    return {"results.json", "probes.csv", "scene.toml", "tip.png",
            "checkpoints"};
  std::vector<std::string> f = {"results.json", "scene.toml", "residual.csv",
                                "fluid.xdmf", "fluid.h5"};
  if (s.fluid.mode == scene::FluidMode::Unsteady)
  {
    f.push_back("steps.csv");
    f.push_back("forces.csv");
    f.push_back("checkpoints");
  }
  for (const auto& l : s.output.lines)
    f.push_back("line_" + l.name + ".csv");
  return f;
}

void prepare_output(const std::filesystem::path& dir, const std::string& label,
                    const scene::Scene& s)
{
  namespace fs = std::filesystem;
  const std::string name = dir.string();
  std::error_code ec;
  // a path below a file: name the file
  for (fs::path p = dir; !p.empty() && p != p.parent_path();
       p = p.parent_path())
    if (fs::exists(p, ec) && !fs::is_directory(p, ec))
      throw Error(fmt::format(
          "output folder {} '{}': '{}' is a file, not a folder; allowed: a "
          "folder, or a path where one can be created",
          label, name, p.string()));
  fs::create_directories(dir, ec);
  if (ec)
    throw Error(fmt::format("output folder {} '{}' cannot be created: {}",
                            label, name, ec.message()));
  // a folder can exist and still refuse new files
  const fs::path probe
      = dir
        / fmt::format(".lcefsi_write_probe_{}", static_cast<long>(getpid()));
  {
    std::ofstream out(probe);
    out << "probe\n";
    out.flush();
    if (!out.good())
    {
      fs::remove(probe, ec);
      throw Error(fmt::format("output folder {} '{}' is not writable: a test "
                              "file cannot be created there",
                              label, name));
    }
  }
  fs::remove(probe, ec);

  // what an earlier lcefsi run wrote here
  std::set<std::string> earlier;
  const fs::path manifest = dir / manifest_name;
  if (fs::exists(manifest))
  {
    std::ifstream in(manifest);
    std::string line;
    while (std::getline(in, line))
      // plain file names only: a manifest never points outside its folder
      if (!line.empty() && line.find('/') == std::string::npos && line != "."
          && line != "..")
        earlier.insert(line);
  }
  const auto planned = planned_outputs(s);
  const fs::path scene_file = s.file;
  std::vector<std::string> conflicts;
  for (const auto& f : planned)
  {
    const fs::path p = dir / f;
    if (!fs::exists(p, ec))
      continue;
    if (fs::exists(scene_file, ec) && fs::equivalent(p, scene_file, ec))
      conflicts.push_back(
          fmt::format("'{}' is the scene file of this run", p.string()));
    else if (!earlier.count(f))
      conflicts.push_back(fmt::format(
          "'{}' exists and no lcefsi run wrote it (it is not listed in {})",
          p.string(), (dir / manifest_name).string()));
  }
  if (!conflicts.empty())
  {
    std::string msg = fmt::format(
        "output folder {} '{}' holds files this run would overwrite:", label,
        name);
    for (const auto& c : conflicts)
      msg += "\n  " + c;
    msg += "\nallowed: a new or empty folder, or one an earlier lcefsi run "
           "wrote; choose another output folder or move these files";
    throw Error(msg);
  }
  // the earlier run's files go, so that none stays beside the new results
  for (const auto& f : earlier)
  {
    const fs::path p = dir / f;
    if (fs::is_regular_file(p, ec)
        && !(fs::exists(scene_file, ec) && fs::equivalent(p, scene_file, ec)))
      fs::remove(p, ec);
    else if (f == "checkpoints" && fs::is_directory(p, ec))
    {
      // its checkpoints (step_<n>/ with checkpoint.txt, or a temporary one
      // of a write cut short) and nothing else
      std::vector<fs::path> ours;
      for (const auto& e : fs::directory_iterator(p, ec))
      {
        const std::string n = e.path().filename().string();
        if (e.is_directory()
            && ((n.rfind("step_", 0) == 0
                 && fs::exists(e.path() / "checkpoint.txt", ec))
                || (n.rfind(".step_", 0) == 0 && n.size() > 4
                    && n.substr(n.size() - 4) == ".tmp")))
          ours.push_back(e.path());
      }
      for (const auto& c : ours)
        fs::remove_all(c, ec);
      fs::remove(p, ec); // only if now empty
    }
  }
  std::string text;
  for (const auto& f : planned)
    text += f + "\n";
  write_text(manifest, text);
}

} // namespace lcefsi::io

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "io/output.h"
#include "common/error.h"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fstream>
#include <nlohmann/json.hpp>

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
  std::ofstream out(file);
  LCEFSI_CHECK(out.good(), "cannot write {}", file.string());
  out << text;
  LCEFSI_CHECK(out.good(), "error while writing {}", file.string());
}
} // namespace

std::string results_json(const scene::Scene& s, const scene::RunResult& r)
{
  using nlohmann::json;
  json j;
  const auto& e = s.effects;
  j["effects"] = {{"light", e.light},
                  {"fluid", e.fluid},
                  {"structure", e.structure},
                  {"rarefaction", e.rarefaction},
                  {"structural_damping", e.structural_damping},
                  {"mesh_motion", scene::to_string(e.mesh_motion)},
                  {"coupling", scene::to_string(e.coupling)}};
  j["modes_hz"] = r.modes_hz;
  j["light_frequency_hz"] = r.light_frequency_hz;
  j["tip_amplitude_m"] = r.tip_amplitude_m;
  j["tip_half_swing_m"] = r.tip_half_swing_m;
  j["tip_mean_m"] = r.tip_mean_m;
  j["tip_static_m"] = r.tip_static_m;
  j["period_s"] = optional(r.period_s);
  j["phase_lag_rad"] = optional(r.phase_lag_rad);
  j["damping_ratio_mode1"] = r.damping_ratio_mode1;
  j["photo_work_per_cycle_j"] = optional(r.photo_work_per_cycle_j);
  j["steady_window_s"] = r.steady_window_s;
  j["wall_time_s"] = r.wall_time_s;
  j["cost"] = {{"plate_model", scene::to_string(s.plate.model)},
               {"plate_unknowns", r.plate_unknowns},
               {"steps", r.steps},
               {"dt_s", s.time.dt},
               {"newton_iterations_max", r.newton_iterations_max},
               {"newton_residual_max", r.newton_residual_max}};
  json scene_keys = json::object();
  for (const auto& k : s.resolved)
    scene_keys[k.key] = {{"value", k.value},
                         {"unit", k.unit},
                         {"source", scene::to_string(k.source)}};
  j["scene"] = {{"file", s.file.string()}, {"keys", scene_keys}};
  return j.dump(2) + "\n";
}

std::string modes_json(const std::vector<double>& modes_hz)
{
  return nlohmann::json{{"modes_hz", modes_hz}}.dump() + "\n";
}

void write_run(const std::filesystem::path& dir, const scene::Scene& s,
               const scene::RunResult& r)
{
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  LCEFSI_CHECK(!ec, "cannot create output folder {}: {}", dir.string(),
               ec.message());
  write_text(dir / "results.json", results_json(s, r));
  write_text(dir / "scene.toml", scene::to_toml(s));

  const auto& p = r.probes;
  auto csv = fmt::output_file((dir / "probes.csv").string());
  csv.print("{}\n", probes_header);
  for (std::size_t i = 0; i < p.time.size(); ++i)
    csv.print("{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n", p.time[i],
              p.tip_displacement[i], p.tip_velocity[i], p.light[i],
              p.photo_moment_x[i], p.photo_work[i]);
}

} // namespace lcefsi::io

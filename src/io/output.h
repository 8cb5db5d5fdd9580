// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "scene/Scene.h"
#include "scene/run.h"

#include <filesystem>
#include <string>

/// Run outputs: results.json, probes.csv, the resolved scene.
namespace lcefsi::io
{

/// @brief Write results.json, probes.csv and scene.toml into dir (created).
/// @note Call on one rank only.
void write_run(const std::filesystem::path& dir, const scene::Scene& scene,
               const scene::RunResult& result);

/// @brief Write results.json, residual.csv, line_<name>.csv and scene.toml
/// of a flow run into dir (created). @note Call on one rank only.
void write_fluid_run(const std::filesystem::path& dir,
                     const scene::Scene& scene,
                     const scene::FluidRunResult& result);

/// @return results.json text of a run
std::string results_json(const scene::Scene& scene,
                         const scene::RunResult& result);

/// @return {"modes_hz": [...]} text
std::string modes_json(const std::vector<double>& modes_hz);

/// Column header of probes.csv
inline constexpr const char* probes_header
    = "time_s,tip_displacement_m,tip_velocity_m_s,light_intensity,"
      "photo_moment_x_n,photo_work_j";

} // namespace lcefsi::io

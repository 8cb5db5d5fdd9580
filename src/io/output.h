// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "driver/coupled.h"
#include "driver/run.h"
#include "scene/Scene.h"

#include <filesystem>
#include <string>

/// Run outputs: results.json, probes.csv, the resolved scene.
namespace lcefsi::io
{

/// @brief Write results.json, probes.csv and scene.toml into dir (created).
/// @note Call on one rank only.
void write_run(const std::filesystem::path& dir, const scene::Scene& scene,
               const driver::RunResult& result);

/// @brief Write results.json, residual.csv, line_<name>.csv and scene.toml
/// of a flow run into dir (created). @note Call on one rank only.
void write_fluid_run(const std::filesystem::path& dir,
                     const scene::Scene& scene,
                     const driver::FluidRunResult& result);

/// @brief Write results.json, probes.csv, coupling.csv, forces.csv, the
/// fluid field and scene.toml of a coupled run into dir (created); a run
/// that stopped early says completed: false and keeps its histories.
/// @note Call on one rank only.
void write_coupled_run(const std::filesystem::path& dir,
                       const scene::Scene& scene,
                       const driver::CoupledRunResult& result);
/// Column header of coupling.csv
inline constexpr const char* coupling_header
    = "step,time_s,coupling_iterations,residual_m,relative_residual,"
      "converged,fluid_subiterations,fluid_converged,fluid_work_j,"
      "film_energy_j,structural_dissipation_j,clamp_force_x_n,"
      "clamp_force_z_n,fluid_work_gas_side_j,interface_velocity_mismatch_m_s,"
      "film_face_velocity_max_m_s";
/// @return results.json text of a run
std::string results_json(const scene::Scene& scene,
                         const driver::RunResult& result);

/// @return {"modes_hz": [...]} text
std::string modes_json(const std::vector<double>& modes_hz);

/// The file in an output folder that lists what the lcefsi run there wrote
/// (one file name a line): an earlier run's files are recognised by it.
inline constexpr const char* manifest_name = "lcefsi_outputs.txt";

/// @return The names of the files a run of the scene writes into its output
/// folder (the manifest excluded)
std::vector<std::string> planned_outputs(const scene::Scene& scene);

/// @brief Make the output folder ready before any work is done: create it,
/// check that files can be written there, refuse a folder holding a file this
/// run would write that no lcefsi run wrote (a user's file, or the scene file
/// itself), remove the files an earlier run listed in the manifest (so no
/// stale output stays beside the new), and write the new manifest.
/// @param[in] dir The output folder
/// @param[in] label How the user named it ("--out" or "output.dir")
/// @param[in] scene The scene to run (its file is never overwritten)
/// @throws lcefsi::Error naming the folder, the file and what is allowed
void prepare_output(const std::filesystem::path& dir, const std::string& label,
                    const scene::Scene& scene);

/// Column header of probes.csv
inline constexpr const char* probes_header
    = "time_s,tip_displacement_m,tip_velocity_m_s,light_intensity,"
      "photo_moment_x_n,photo_work_j,tip_x_displacement_m";

} // namespace lcefsi::io

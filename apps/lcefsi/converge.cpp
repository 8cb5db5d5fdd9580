// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// `lcefsi converge`: the levels are the cases of a sweep whose one axis
// changes every refined key together; the estimate reads each level's
// results.json (docs/cost.md, "What accuracy costs: lcefsi converge").
#include "converge.h"

#include "sweep.h"

#include "analysis/grid_convergence.h"
#include "common/error.h"
#include "scene/Scene.h"
#include "scene/refine.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

namespace lcefsi::converge
{
namespace
{
namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* marker_name = ".lcefsi_converge";

/// results.json entries that describe the run's cost or set-up, not its
/// answer: no uncertainty is estimated for them
bool is_cost_or_setup(const std::string& key)
{
  static const std::vector<std::string> prefixes = {"wall_time_s",
                                                    "cells",
                                                    "steps",
                                                    "iterations",
                                                    "subiterations",
                                                    "work_units",
                                                    "us_per_cell",
                                                    "multigrid_levels",
                                                    "coupling_iterations",
                                                    "unconverged",
                                                    "plate_unknowns",
                                                    "ranks",
                                                    "memory",
                                                    "time_s",
                                                    "mesh_motion_iterations",
                                                    "coupling_unconverged",
                                                    "scene",
                                                    "residual",
                                                    "analysis_window_s",
                                                    "effects",
                                                    "cost",
                                                    "steady_window_s"};
  for (const auto& p : prefixes)
    if (key.rfind(p, 0) == 0)
      return true;
  return false;
}

/// A number that describes how a run was done or checks itself (the
/// interface map's sizes, grid quality, solver effort, the ring-down fit's
/// bookkeeping, the round-off-level audits): converge.csv has it, but the
/// target applies to the answers alone unless --quantity names it
bool is_diagnostic(const std::string& key)
{
  static const std::vector<std::string> prefixes
      = {"interface.",          "interface_energy_error",
         "interface_velocity",  "grid_quality.",
         "fluid_subiterations", "fluid_unconverged",
         "ring_down.poles",     "ring_down.periods",
         "ring_down.window_s",  "ring_down.fit_residual"};
  for (const auto& p : prefixes)
    if (key.rfind(p, 0) == 0)
      return true;
  return false;
}

/// Every number of a results.json, keyed by its dotted path (array elements
/// by their index: modes_hz.0)
void flatten(const json& j, const std::string& prefix,
             std::map<std::string, double>& out)
{
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it)
      flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(),
              out);
  else if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i)
      flatten(j[i], prefix + "." + std::to_string(i), out);
  else if (j.is_number() && !j.is_boolean())
    out[prefix] = j.get<double>();
}

/// The fields of one CSV line (a trailing '\r' dropped)
std::vector<std::string> csv_fields(std::string line)
{
  if (!line.empty() && line.back() == '\r')
    line.pop_back();
  std::vector<std::string> f;
  for (std::size_t a = 0, b; a <= line.size(); a = b + 1)
  {
    b = std::min(line.find(',', a), line.size());
    f.push_back(line.substr(a, b - a));
  }
  return f;
}

/// The named line probes of a level (output.line: line_<name>.csv with
/// columns x, y, z, p, u1, u2, u3): the smallest and largest sampled value
/// of p and of each velocity component, as line_<name>.<column>_min and
/// _max, leaving out an extreme that is zero but for round-off (a wall's
/// value, u2 in 2-D). The sample points are the same on every level, so
/// these follow one point each.
/// @throws lcefsi::Error on a row that is not as many numbers as the header
void line_extremes(const fs::path& folder, std::map<std::string, double>& out)
{
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
  {
    const std::string file = e.path().filename().string();
    if (file.rfind("line_", 0) != 0 || e.path().extension() != ".csv")
      continue;
    std::ifstream in(e.path());
    std::string header, row;
    if (!std::getline(in, header))
      continue;
    const std::vector<std::string> columns = csv_fields(header);
    std::vector<double> lo(columns.size(), HUGE_VAL),
        hi(columns.size(), -HUGE_VAL);
    for (int line = 2; std::getline(in, row); ++line)
    {
      if (row.empty() || row == "\r")
        continue;
      const std::vector<std::string> f = csv_fields(row);
      std::vector<double> v(f.size());
      bool ok = f.size() == columns.size();
      for (std::size_t c = 0; ok && c < f.size(); ++c)
      {
        char* end = nullptr;
        v[c] = std::strtod(f[c].c_str(), &end);
        ok = !f[c].empty() && end == f[c].c_str() + f[c].size();
      }
      if (!ok)
        throw Error(fmt::format("{}:{}: '{}' is not {} numbers (the "
                                "header's columns)",
                                e.path().string(), line, row, columns.size()));
      for (std::size_t c = 0; c < f.size(); ++c)
      {
        lo[c] = std::min(lo[c], v[c]);
        hi[c] = std::max(hi[c], v[c]);
      }
    }
    const std::string name = file.substr(0, file.size() - 4);
    // an extreme below 1e-9 of the largest of its kind on the line (the
    // pressure, or any velocity component) is round-off of a zero: a wall's
    // or a symmetry's velocity, u2 in 2-D
    auto kind = [&](std::size_t c) {
      return columns[c] == "p" ? 0 : columns[c].rfind("u", 0) == 0 ? 1 : -1;
    };
    double largest[2] = {0.0, 0.0};
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (kind(c) >= 0 && hi[c] >= lo[c])
        largest[kind(c)]
            = std::max({largest[kind(c)], std::abs(lo[c]), std::abs(hi[c])});
    for (std::size_t c = 0; c < columns.size(); ++c)
    {
      if (kind(c) < 0 || !(hi[c] >= lo[c]))
        continue; // the coordinates, or no samples
      const double floor = 1e-9 * largest[kind(c)];
      if (std::abs(lo[c]) > floor)
        out[name + "." + columns[c] + "_min"] = lo[c];
      if (std::abs(hi[c]) > floor)
        out[name + "." + columns[c] + "_max"] = hi[c];
    }
  }
}

json number(double v)
{
  return std::isfinite(v) ? json(v) : json(nullptr);
}

std::string real(double v)
{
  return fmt::format("{:.17g}", v);
}

struct Level
{
  std::string name;
  double factor = 1.0;
  double h = 1.0; ///< relative to the coarsest
  scene::KeyValues set;
  bool completed = false;
  double wall_time_s = std::numeric_limits<double>::quiet_NaN();
  int ranks = 0; ///< the MPI ranks the level ran on (results.json), 0 unknown
  std::map<std::string, double> values;
  /// every key of the level's resolved scene but output.*, in TOML
  /// spelling: what a run must match to carry the level's uncertainty
  std::map<std::string, std::string> resolved;
};

void prepare_folder(const fs::path& out)
{
  std::error_code ec;
  const bool ours = fs::exists(out / marker_name, ec);
  if (!ours)
    for (const char* f : {"results.json", "lcefsi_outputs.txt", ".lcefsi_sweep",
                          "converge.json", "converge.csv"})
      if (fs::exists(out / f, ec))
        throw Error(fmt::format(
            "converge folder --out '{}' holds '{}', which no lcefsi converge "
            "wrote (there is no {} beside it); allowed: a new or empty "
            "folder, or one an earlier lcefsi converge wrote",
            out.string(), (out / f).string(), marker_name));
  fs::create_directories(out, ec);
  if (ec)
    throw Error(fmt::format("converge folder --out '{}' cannot be created: {}",
                            out.string(), ec.message()));
  std::ofstream m(out / marker_name);
  m << "converge.csv\nconverge.json\nconverge.png\nplot_converge.log\n";
  if (!m.good())
    throw Error(fmt::format("converge folder --out '{}' is not writable",
                            out.string()));
}

/// The tolerances the iteration check tightens ten times: key, value
scene::KeyValues tolerances(const scene::Scene& s, double divide)
{
  scene::KeyValues kv;
  if (s.effects.fluid)
  {
    if (s.fluid.mode == scene::FluidMode::Steady)
      kv.emplace_back("fluid.tolerance", real(s.fluid.tolerance / divide));
    else
      kv.emplace_back("fluid.subiteration_tolerance",
                      real(s.fluid.subiteration_tolerance / divide));
    kv.emplace_back("fluid.absolute_tolerance",
                    real(s.fluid.absolute_tolerance / divide));
  }
  if (s.effects.coupling == scene::Coupling::Strong)
  {
    kv.emplace_back("coupling.tolerance",
                    real(s.coupling.iteration.rtol / divide));
    kv.emplace_back("coupling.absolute_tolerance",
                    real(s.coupling.iteration.atol / divide));
  }
  return kv;
}

} // namespace

double parse_target(const std::string& text)
{
  std::string t = text;
  double factor = 1.0;
  if (!t.empty() && t.back() == '%')
  {
    t.pop_back();
    factor = 0.01;
  }
  try
  {
    std::size_t used = 0;
    const double v = std::stod(t, &used) * factor;
    if (used == t.size() && std::isfinite(v) && v > 0.0)
      return v;
  }
  catch (const std::exception&)
  {
  }
  throw Error(fmt::format("--target {}: allowed: a relative uncertainty > 0, "
                          "as 1% or 0.01",
                          text));
}

int run(const Options& o)
{
  // the arguments, before the scene
  scene::Refinement what;
  {
    std::string rest = o.refine;
    std::set<std::string> seen;
    while (true)
    {
      const auto c = rest.find(',');
      const std::string part = rest.substr(0, c);
      if (part == "grid")
        what.fluid = what.plate = true;
      else if (part == "fluid")
        what.fluid = true;
      else if (part == "plate")
        what.plate = true;
      else if (part == "dt")
        what.dt = true;
      else
        throw Error(fmt::format("--refine {}: '{}' is not refinable; "
                                "allowed: grid (the fluid's cells and the "
                                "plate's elements), fluid, plate, dt, joined "
                                "by commas",
                                o.refine, part));
      if (!seen.insert(part).second)
        throw Error(
            fmt::format("--refine {}: '{}' given twice", o.refine, part));
      if (c == std::string::npos)
        break;
      rest = rest.substr(c + 1);
    }
  }
  if (o.ranks < 1)
    throw Error(fmt::format("--ranks {}: allowed: an integer >= 1 (MPI "
                            "ranks of each level)",
                            o.ranks));
  if (o.levels < 3)
    throw Error(fmt::format("--levels {}: allowed: at least 3 (an observed "
                            "order needs three solutions)",
                            o.levels));
  // Celik et al. (2008): "r = h_coarse / h_fine ... greater than 1.3"
  if (!(o.ratio >= 1.3))
    throw Error(fmt::format("--ratio {}: allowed: at least 1.3 (Celik et al. "
                            "2008: smaller ratios leave the differences to "
                            "round-off and iteration error)",
                            o.ratio));
  if (!(o.formal_order > 0.0))
    throw Error(fmt::format("--formal-order {}: allowed: > 0", o.formal_order));
  if (o.out_dir.empty())
    throw Error("lcefsi converge: --out DIR is required (each level runs in "
                "a folder below it)");

  const scene::Scene base = scene::load(o.scene_file, o.overrides);
  if (what.dt && base.effects.fluid
      && base.fluid.mode == scene::FluidMode::Steady && !base.effects.structure)
    throw Error(fmt::format("--refine {}: {} is a steady flow, which has no "
                            "time step; allowed: --refine grid",
                            o.refine, o.scene_file.string()));

  // every level's keys, validated before any run
  // the iteration check, where the scene has iteration tolerances
  const bool check_iterations = !tolerances(base, 1.0).empty();
  std::vector<Level> levels(o.levels + (check_iterations ? 1 : 0));
  const auto [cells0, dims] = scene::refinement_cells(base, what);
  for (int k = 0; k < o.levels; ++k)
  {
    Level& l = levels[k];
    l.name = fmt::format("level_{}", k);
    l.factor = std::pow(o.ratio, k);
    l.set = scene::refinement(
        base, l.factor, what,
        fmt::format("{}: --refine {} --ratio {:g}, level {}",
                    o.scene_file.string(), o.refine, o.ratio, k));
    const scene::KeyValues tol = tolerances(base, 1.0);
    l.set.insert(l.set.end(), tol.begin(), tol.end());
  }
  Level unused;
  Level& tight = check_iterations ? levels.back() : unused;
  if (check_iterations)
  {
    tight = levels[o.levels - 1];
    tight.name = fmt::format("level_{}_tight", o.levels - 1);
    // the finest level's keys, with the tolerances ten times tighter
    const scene::KeyValues tol = tolerances(base, 10.0);
    std::erase_if(tight.set,
                  [&](const auto& kv)
                  {
                    return std::any_of(tol.begin(), tol.end(),
                                       [&](const auto& t)
                                       { return t.first == kv.first; });
                  });
    tight.set.insert(tight.set.end(), tol.begin(), tol.end());
  }
  // the sizes from the levels' own counts
  for (Level& l : levels)
  {
    std::vector<std::string> set;
    for (const auto& [k, v] : l.set)
      set.push_back(k + "=" + v);
    std::vector<std::string> all = o.overrides;
    all.insert(all.end(), set.begin(), set.end());
    const scene::Scene s = scene::load(o.scene_file, all);
    for (const auto& k : s.resolved)
      if (!k.key.starts_with("output."))
        l.resolved[k.key] = k.value;
    if (what.fluid || what.plate)
    {
      const double cells = scene::refinement_cells(s, what).first;
      l.h = std::pow(cells0 / cells, 1.0 / dims);
    }
    else
      l.h = s.time.dt / base.time.dt;
  }

  prepare_folder(o.out_dir);

  // one sweep axis: every key of every level together
  std::vector<std::string> keys;
  for (const auto& [k, v] : levels[0].set)
    keys.push_back(k);
  for (const Level& l : levels)
  {
    std::vector<std::string> lk;
    for (const auto& [k, v] : l.set)
      lk.push_back(k);
    std::sort(lk.begin(), lk.end());
    std::vector<std::string> k0 = keys;
    std::sort(k0.begin(), k0.end());
    if (lk != k0)
      throw Error("lcefsi converge: the levels refine different keys");
  }
  std::string axis;
  for (std::size_t i = 0; i < keys.size(); ++i)
    axis += (i ? ":" : "") + keys[i];
  axis += "=";
  for (std::size_t l = 0; l < levels.size(); ++l)
  {
    axis += l ? "," : "";
    for (std::size_t i = 0; i < keys.size(); ++i)
    {
      const auto it
          = std::find_if(levels[l].set.begin(), levels[l].set.end(),
                         [&](const auto& kv) { return kv.first == keys[i]; });
      axis += (i ? ":" : "") + it->second;
    }
  }
  sweep::Options so;
  so.scene_file = o.scene_file;
  for (const auto& s : o.overrides)
    if (std::find(keys.begin(), keys.end(), s.substr(0, s.find('=')))
        == keys.end())
      so.overrides.push_back(s);
  so.vary = {axis};
  so.out_dir = o.out_dir;
  so.jobs = o.jobs;
  so.ranks = o.ranks;
  so.verbosity = o.verbosity;
  for (const Level& l : levels)
    so.case_names.push_back(l.name);
  fmt::print("converge {}: {} levels refined in {} by {:g} (h = ",
             o.scene_file.string(), o.levels, o.refine, o.ratio);
  for (int k = 0; k < o.levels; ++k)
    fmt::print("{}{:.4g}", k ? ", " : "", levels[k].h);
  if (check_iterations)
    fmt::print("), and {} with the tolerances ten times tighter\n", tight.name);
  else
    fmt::print("); no iteration tolerances to tighten\n");
  const int status = sweep::run(so);

  // each level's answers
  for (Level& l : levels)
  {
    std::ifstream in(o.out_dir / l.name / "results.json");
    if (!in)
      continue;
    try
    {
      const json j = json::parse(in);
      l.completed = j.value("completed", false);
      // a resumed study keeps the levels it had: their own rank counts
      l.ranks = j.value("ranks", 0);
      std::map<std::string, double> all;
      flatten(j, "", all);
      if (auto it = all.find("wall_time_s.total"); it != all.end())
        l.wall_time_s = it->second;
      for (const auto& [k, v] : all)
        if (!is_cost_or_setup(k))
          l.values[k] = v;
      line_extremes(o.out_dir / l.name, l.values);
    }
    catch (const json::exception&)
    {
    }
  }
  const int n = o.levels;
  bool all_completed = true;
  for (int k = 0; k < n; ++k)
    all_completed = all_completed && levels[k].completed;

  std::set<std::string> names;
  for (int k = 0; k < n; ++k)
    for (const auto& [key, v] : levels[k].values)
      names.insert(key);
  for (const auto& q : o.quantities)
  {
    if (!names.count(q) && all_completed)
      throw Error(fmt::format("--quantity {}: no such number in the levels' "
                              "results.json; allowed: one of their scalars, "
                              "as modes_hz.0 or tip_amplitude_m, or a line "
                              "probe's extreme, as line_u_vertical.u1_min",
                              q));
    // a quantity some levels have and others not has no estimate: said
    for (int k = 0; k < n && names.count(q); ++k)
      if (levels[k].completed && !levels[k].values.count(q))
        throw Error(fmt::format("--quantity {}: {} has no such number (the "
                                "other levels have it): no estimate; "
                                "allowed: a quantity every level reports",
                                q, levels[k].name));
  }

  json quantities = json::object();
  std::string csv = "quantity";
  for (int k = 0; k < n; ++k)
    csv += fmt::format(",level_{}", k);
  csv += ",order,extrapolated,gci,uncertainty,type,plausible_order,"
         "asymptotic,iteration_change,iteration_flag\n";
  // the largest GCI over the chosen quantities, per level from the third
  // (-1: no chosen quantity yet; an exact one sets it to 0)
  std::vector<double> worst(n, -1.0);
  std::vector<std::string> worst_name(n);
  for (const std::string& name : names)
  {
    std::vector<double> v, h;
    bool complete = true;
    for (int k = 0; k < n; ++k)
    {
      auto it = levels[k].values.find(name);
      if (it == levels[k].values.end())
      {
        complete = false;
        break;
      }
      v.push_back(it->second);
      h.push_back(levels[k].h);
    }
    if (!complete)
      continue;
    // finest first, as Celik numbers them
    std::vector<double> vf(v.rbegin(), v.rend()), hf(h.rbegin(), h.rend());
    analysis::GridConvergence g{};
    std::vector<double> gci_by_level(n, std::nan(""));
    std::vector<double> band_by_level(n, std::nan(""));
    json type_by_level = json::array();
    for (int k = 0; k < std::min(n, 2); ++k)
      type_by_level.push_back(nullptr);
    for (int k = 2; k < n; ++k)
    {
      // the triple whose finest is level k
      const std::vector<double> tv = {v[k], v[k - 1], v[k - 2]};
      const std::vector<double> th = {h[k], h[k - 1], h[k - 2]};
      const auto gk = analysis::grid_convergence(th, tv, o.formal_order);
      gci_by_level[k] = gk.gci;
      band_by_level[k] = gk.uncertainty;
      type_by_level.push_back(analysis::to_string(gk.type));
      if (k == n - 1)
        g = gk;
    }
    // the asymptotic range: a plausible order, and with four levels or
    // more the two finest triples' orders within a quarter of each other
    bool asymptotic = g.plausible_order;
    if (n >= 4 && asymptotic)
    {
      const std::vector<double> tv = {v[n - 2], v[n - 3], v[n - 4]};
      const std::vector<double> th = {h[n - 2], h[n - 3], h[n - 4]};
      const auto gc = analysis::grid_convergence(th, tv, o.formal_order);
      asymptotic = gc.plausible_order
                   && std::abs(gc.order - g.order) <= 0.25 * g.order;
    }
    double change = std::nan("");
    if (auto it = tight.values.find(name); it != tight.values.end())
      change = it->second - v[n - 1];
    const bool iteration_flag = std::isfinite(change)
                                && std::isfinite(g.uncertainty)
                                && std::abs(change) > 0.1 * g.uncertainty;
    const bool chosen
        = o.quantities.empty()
              ? !is_diagnostic(name)
              : std::find(o.quantities.begin(), o.quantities.end(), name)
                    != o.quantities.end();
    if (chosen)
      for (int k = 2; k < n; ++k)
      {
        // an exact quantity (the same on every level; zero has no relative
        // GCI) meets any target
        const double gk
            = type_by_level[k]
                      == analysis::to_string(analysis::ConvergenceType::Exact)
                  ? 0.0
              : std::isfinite(gci_by_level[k])
                  ? gci_by_level[k]
                  : std::numeric_limits<double>::infinity();
        if (gk > worst[k])
        {
          worst[k] = gk;
          worst_name[k] = name;
        }
      }
    json q;
    q["values"] = v;
    q["h"] = h;
    q["order"] = number(g.order);
    q["order_used"] = number(g.order_used);
    q["extrapolated"] = number(g.extrapolated);
    q["approximate_error"] = number(g.approximate_error);
    q["gci"] = number(g.gci);
    q["uncertainty"] = number(g.uncertainty);
    q["safety_factor"] = g.safety_factor;
    q["type"] = analysis::to_string(g.type);
    q["plausible_order"] = g.plausible_order;
    q["asymptotic"] = asymptotic;
    q["iteration_change"] = number(change);
    q["iteration_flag"] = iteration_flag;
    json gl = json::array();
    for (double x : gci_by_level)
      gl.push_back(number(x));
    q["gci_by_level"] = gl;
    json bl = json::array();
    for (double x : band_by_level)
      bl.push_back(number(x));
    q["uncertainty_by_level"] = bl;
    q["type_by_level"] = type_by_level;
    json wt = json::array();
    for (int k = 0; k < n; ++k)
      wt.push_back(number(levels[k].wall_time_s));
    q["wall_time_s"] = wt;
    quantities[name] = q;
    csv += name;
    for (double x : v)
      csv += "," + real(x);
    auto cell = [](double x)
    { return std::isfinite(x) ? fmt::format("{:.10g}", x) : std::string(); };
    csv += fmt::format(",{},{},{},{},{},{},{},{},{}\n", cell(g.order),
                       cell(g.extrapolated), cell(g.gci), cell(g.uncertainty),
                       analysis::to_string(g.type), g.plausible_order,
                       asymptotic, cell(change), iteration_flag);
  }
  int cheapest = -1;
  for (int k = 2; k < n; ++k)
    if (worst[k] <= o.target && !worst_name[k].empty())
    {
      cheapest = k;
      break;
    }

  json out;
  out["scene"] = o.scene_file.string();
  {
    // how to reproduce it, and when it was made
    std::string cmd = fmt::format("lcefsi converge {} --refine {} --levels {} "
                                  "--ratio {:g} --formal-order {:g}",
                                  o.scene_file.string(), o.refine, o.levels,
                                  o.ratio, o.formal_order);
    for (const auto& v : o.overrides)
      cmd += fmt::format(" --set '{}'", v);
    if (o.ranks > 1)
      cmd += fmt::format(" --ranks {}", o.ranks);
    out["command"] = cmd;
    out["ranks"] = o.ranks;
    out["overrides"] = o.overrides;
    const std::time_t now = std::time(nullptr);
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    out["date"] = date;
  }
  out["refine"] = o.refine;
  out["ratio"] = o.ratio;
  out["formal_order"] = o.formal_order;
  out["target"] = o.target;
  out["completed"] = all_completed;
  json lv = json::array();
  for (const Level& l : levels)
  {
    json x;
    x["name"] = l.name;
    x["h"] = l.h;
    x["factor"] = l.factor;
    x["completed"] = l.completed;
    x["wall_time_s"] = number(l.wall_time_s);
    x["ranks"] = l.ranks > 0 ? json(l.ranks) : json(nullptr);
    json set = json::object();
    for (const auto& [k, v] : l.set)
      set[k] = v;
    x["set"] = set;
    x["resolved"] = l.resolved;
    lv.push_back(x);
  }
  out["levels"] = lv;
  out["cheapest_level_under_target"]
      = cheapest >= 0 ? json(cheapest) : json(nullptr);
  out["quantities"] = quantities;
  {
    std::ofstream f(o.out_dir / "converge.json");
    f << out.dump(2) << "\n";
    std::ofstream c(o.out_dir / "converge.csv");
    c << csv;
    if (!f.good() || !c.good())
      throw Error(fmt::format("cannot write converge.json / converge.csv in "
                              "{}",
                              o.out_dir.string()));
  }

  // the table
  fmt::print("\n{:<44} {:>14} {:>7} {:>14} {:>9} {:<11} {}\n", "quantity",
             "finest", "order", "extrapolated", "GCI", "type", "flags");
  for (auto it = quantities.begin(); it != quantities.end(); ++it)
  {
    const json& q = it.value();
    auto num = [](const json& x, const char* f)
    {
      return x.is_null() ? std::string("-")
                         : fmt::format(fmt::runtime(f), x.get<double>());
    };
    std::string flags;
    if (!q["asymptotic"].get<bool>() && q["type"] != "exact")
      flags += " not-asymptotic";
    if (q["iteration_flag"].get<bool>())
      flags += " iteration-error";
    fmt::print("{:<44} {:>14.7g} {:>7} {:>14} {:>9} {:<11}{}\n", it.key(),
               q["values"].back().get<double>(), num(q["order"], "{:.2f}"),
               num(q["extrapolated"], "{:.7g}"),
               q["gci"].is_null()
                   ? std::string("-")
                   : fmt::format("{:.3g} %", 100.0 * q["gci"].get<double>()),
               q["type"].get<std::string>(), flags);
  }
  fmt::print("\n{:<16} {:>8} {:>12} {}\n", "level", "h", "wall [s]",
             "largest GCI of the chosen quantities");
  for (int k = 0; k < int(levels.size()); ++k)
  {
    const Level& l = levels[k];
    std::string g = "-";
    if (k >= 2 && k < n && !worst_name[k].empty())
      g = std::isfinite(worst[k])
              ? fmt::format("{:.3g} % ({})", 100.0 * worst[k], worst_name[k])
              : fmt::format("none ({} does not converge)", worst_name[k]);
    fmt::print("{:<16} {:>8.4g} {:>12.4g} {}\n", l.name, l.h, l.wall_time_s,
               k == n ? "iteration check" : g);
  }
  if (cheapest >= 0)
    fmt::print("cheapest level with GCI <= {:g} %: {} ({:.4g} s)\n",
               100.0 * o.target, levels[cheapest].name,
               levels[cheapest].wall_time_s);
  else
    fmt::print("no level reaches GCI <= {:g} % on the chosen quantities\n",
               100.0 * o.target);

  // converge.png, by the plot script of the source tree when it is there
  const fs::path script
      = fs::path(LCEFSI_SOURCE_DIR) / "scripts" / "plot_converge.py";
  std::string png = "converge.png not drawn";
  if (fs::exists(script) && fs::exists("/usr/bin/python3"))
  {
    std::string args;
    for (const auto& q : o.quantities)
      args += " '" + q + "'";
    const std::string cmd = fmt::format(
        "/usr/bin/python3 '{}' '{}'{} > '{}' 2>&1", script.string(),
        o.out_dir.string(), args, (o.out_dir / "plot_converge.log").string());
    png = std::system(cmd.c_str()) == 0
              ? "converge.png"
              : fmt::format("converge.png not drawn ({})",
                            (o.out_dir / "plot_converge.log").string());
  }
  fmt::print("written {}/converge.json, converge.csv, {}\n", o.out_dir.string(),
             png);
  return status;
}

} // namespace lcefsi::converge

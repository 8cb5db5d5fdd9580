// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "scene/refine.h"

#include "common/error.h"

#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace lcefsi::scene
{
namespace
{
constexpr std::array<const char*, 3> axis_names = {"x", "y", "z"};

/// count times factor, refused unless whole (to 1e-9 of one cell)
int scaled_count(int count, double factor, const std::string& key,
                 const std::string& where)
{
  const double v = count * factor;
  const double r = std::round(v);
  if (std::abs(v - r) > 1e-9 * std::max(1.0, v))
    throw Error(fmt::format(
        "{}: key '{}' = {} times the refinement ratio {:.6g} is {:.6g}, not "
        "a whole number; allowed: a ratio that takes every count to a whole "
        "number (2 always does)",
        where, key, count, factor, v));
  return static_cast<int>(r);
}

std::string real(double v)
{
  return fmt::format("{:.17g}", v);
}
} // namespace

KeyValues refinement(const Scene& s, double factor, Refinement what,
                     const std::string& where)
{
  KeyValues kv;
  const double scale = s.scale; // lengths and times given in file units
  if (what.fluid && s.effects.fluid)
  {
    if (!s.fluid.patches.empty())
      throw Error(fmt::format(
          "{}: the scene has {} [[fluid.patch]] given by cell indices, which "
          "a finer grid would misplace; allowed: a scene without patches",
          where, s.fluid.patches.size()));
    const FluidGridParameters& g = s.fluid.grid;
    std::array<int, 3> cells = g.cells;
    for (int d = 0; d < 3; ++d)
    {
      if (g.cells[d] == 1)
        continue; // the span of a 2-D scene
      if (!g.segment_cells[d].empty())
      {
        std::vector<int> seg;
        const std::string key
            = fmt::format("fluid.grid.segments_{}", axis_names[d]);
        for (int n : g.segment_cells[d])
          seg.push_back(scaled_count(n, factor, key, where));
        kv.emplace_back(key, fmt::format("[{}]", fmt::join(seg, ", ")));
        if (g.break_spacing[d] > 0.0)
          kv.emplace_back("fluid.grid.break_spacing", ""); // filled below
      }
      cells[d] = scaled_count(g.cells[d], factor, "fluid.grid.cells", where);
    }
    kv.emplace_back("fluid.grid.cells",
                    fmt::format("[{}, {}, {}]", cells[0], cells[1], cells[2]));
    // one break_spacing key for the three directions
    std::erase_if(kv, [](const auto& p)
                  { return p.first == "fluid.grid.break_spacing"; });
    if (g.break_spacing != std::array<double, 3>{0.0, 0.0, 0.0})
      kv.emplace_back("fluid.grid.break_spacing",
                      fmt::format("[{}, {}, {}]",
                                  real(g.break_spacing[0] / scale / factor),
                                  real(g.break_spacing[1] / scale / factor),
                                  real(g.break_spacing[2] / scale / factor)));
    if (g.type == FluidGridType::OGrid && g.first_spacing > 0.0)
      kv.emplace_back("fluid.grid.first_spacing",
                      real(g.first_spacing / scale / factor));
  }
  if (what.plate && s.effects.structure)
  {
    if (!s.plate.mesh.empty())
      throw Error(fmt::format(
          "{}: key 'plate.mesh' = '{}': a mesh file cannot be refined here; "
          "allowed: the generated rectangle (plate.elements), or meshes "
          "refined by hand and run with lcefsi sweep",
          where, s.plate.mesh.string()));
    const auto& n = s.plate.elements;
    kv.emplace_back(
        "plate.elements",
        fmt::format("[{}, {}]",
                    scaled_count(n[0], factor, "plate.elements", where),
                    scaled_count(n[1], factor, "plate.elements", where)));
  }
  if (what.dt)
  {
    kv.emplace_back("time.dt", real(s.time.dt / scale / factor));
    if (s.output.field_interval > 0)
      kv.emplace_back(
          "output.field_interval",
          std::to_string(scaled_count(s.output.field_interval, factor,
                                      "output.field_interval", where)));
    if (s.output.checkpoint_interval > 0)
      kv.emplace_back(
          "output.checkpoint_interval",
          std::to_string(scaled_count(s.output.checkpoint_interval, factor,
                                      "output.checkpoint_interval", where)));
  }
  return kv;
}

std::pair<double, int> refinement_cells(const Scene& s, Refinement what)
{
  if (s.effects.fluid && what.fluid)
  {
    double n = 1.0;
    int dims = 0;
    for (int c : s.fluid.grid.cells)
      if (c > 1)
      {
        n *= c;
        ++dims;
      }
    return {n, dims};
  }
  const auto& e = s.plate.elements;
  return {double(e[0]) * e[1], 2};
}

} // namespace lcefsi::scene

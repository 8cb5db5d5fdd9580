// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "mesh_motion/MeshMover.h"
#include "common/archive.h"

namespace lcefsi::mesh_motion
{
namespace
{
using Nodes = std::vector<Vec3>;

/// Node positions of a node function, i fastest
Nodes materialise(const NodeFunction& f, const std::array<std::int32_t, 3>& n)
{
  Nodes x;
  x.reserve(static_cast<std::size_t>(n[0] + 1) * (n[1] + 1) * (n[2] + 1));
  for (std::int64_t k = 0; k <= n[2]; ++k)
    for (std::int64_t j = 0; j <= n[1]; ++j)
      for (std::int64_t i = 0; i <= n[0]; ++i)
        x.push_back(f(i, j, k));
  return x;
}

NodeFunction node_function(std::shared_ptr<const Nodes> x,
                           std::array<std::int32_t, 3> n)
{
  return [x = std::move(x), n](std::int64_t i, std::int64_t j, std::int64_t k)
  {
    return (
        *x)[static_cast<std::size_t>((k * (n[1] + 1) + j) * (n[0] + 1) + i)];
  };
}

class Algebraic final : public MeshMover
{
public:
  Algebraic(NodeFunction initial, std::array<std::int32_t, 3> n,
            std::array<bool, 3> periodic, MovingSurface surface)
      : _mover(std::move(initial), n, periodic, surface), _n(n)
  {
  }
  NodeFunction move(const SurfaceMotion& motion, MoveResult* result) override
  {
    if (result)
      *result = {};
    // evaluated once: the motion may refer to data the caller changes later
    return node_function(
        std::make_shared<const Nodes>(materialise(_mover.nodes(motion), _n)),
        _n);
  }
  std::string name() const override { return "algebraic"; }

private:
  AlgebraicMover _mover;
  std::array<std::int32_t, 3> _n;
};

class Relaxed final : public MeshMover
{
public:
  Relaxed(NodeFunction initial, std::array<std::int32_t, 3> n,
          std::array<bool, 3> periodic, MovingSurface surface,
          AsmrmParameters p)
      : _algebraic(initial, n, periodic, surface, Blend::Index),
        _asmrm(initial, n, periodic, surface, p), _n(n)
  {
  }
  NodeFunction move(const SurfaceMotion& motion, MoveResult* result) override
  {
    auto blend = std::make_shared<const Nodes>(
        materialise(_algebraic.nodes(motion), _n));
    NodeFunction start;
    if (_last)
    {
      // the last grid, shifted by the change of the blend
      auto s = std::make_shared<Nodes>(*_last);
      for (std::size_t p = 0; p < s->size(); ++p)
        for (int c = 0; c < 3; ++c)
          (*s)[p][c] += (*blend)[p][c] - (*_last_blend)[p][c];
      start = node_function(s, _n);
    }
    AsmrmResult r;
    const NodeFunction x = _asmrm.nodes(motion, &r, start);
    _last = std::make_shared<const Nodes>(materialise(x, _n));
    _last_blend = blend;
    if (result)
      *result = {r.iterations, r.change, r.converged};
    return node_function(_last, _n);
  }
  std::string name() const override { return "asmrm"; }
  void save(archive::Writer& w) const override
  {
    const bool have = _last != nullptr;
    w(have);
    if (have)
      w(*_last, *_last_blend);
  }
  void load(archive::Reader& r) override
  {
    bool have = false;
    r(have);
    _last.reset();
    _last_blend.reset();
    if (!have)
      return;
    Nodes last, blend;
    r(last, blend);
    _last = std::make_shared<const Nodes>(std::move(last));
    _last_blend = std::make_shared<const Nodes>(std::move(blend));
  }

private:
  AlgebraicMover _algebraic;
  Asmrm _asmrm;
  std::array<std::int32_t, 3> _n;
  std::shared_ptr<const Nodes> _last, _last_blend;
};
} // namespace

std::unique_ptr<MeshMover>
make_algebraic_mover(NodeFunction initial, std::array<std::int32_t, 3> n_cells,
                     std::array<bool, 3> periodic, MovingSurface surface)
{
  return std::make_unique<Algebraic>(std::move(initial), n_cells, periodic,
                                     surface);
}

std::unique_ptr<MeshMover> make_asmrm_mover(NodeFunction initial,
                                            std::array<std::int32_t, 3> n_cells,
                                            std::array<bool, 3> periodic,
                                            MovingSurface surface,
                                            AsmrmParameters parameters)
{
  return std::make_unique<Relaxed>(std::move(initial), n_cells, periodic,
                                   surface, parameters);
}

} // namespace lcefsi::mesh_motion

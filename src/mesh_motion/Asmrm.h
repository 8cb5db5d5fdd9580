// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "mesh_motion/AlgebraicMover.h"

#include <memory>
#include <vector>

namespace lcefsi::mesh_motion
{

/// Pseudo-time iteration of the ASMRM mover.
struct AsmrmParameters
{
  /// Largest node update over the local grid spacing that ends the
  /// iteration [-]
  double tolerance = 1e-4;
  /// Iteration limit per grid update
  int max_iterations = 200;
  /// Relaxation of the Jacobi pseudo-time step (0, 1]
  double relaxation = 0.8;
  /// Node layers on each side of the moving surface that move rigidly with
  /// the surface's local frame (its displacement and rotation), so that the
  /// cells at the wall keep their initial size and shape; 0 for none
  int wall_layers = 3;
  /// Let nodes on planar fixed faces slide along them
  bool slide = true;
};

/// Outcome of one grid update.
struct AsmrmResult
{
  int iterations = 0;
  double change = 0.0; ///< last largest node update / local spacing [-]
  bool converged = false;
};

/// @brief The adaptive structured mesh redistribution method of the paper
/// (Eqs. 18-21): the node positions relax in pseudo time by
///   dx/dtau + x_(xi^m) (1/J) d/dxi^n (J g^mn / omega_m) = 0,
/// with J = det(dx/dxi) and the monitor functions
/// omega_1 = rho'_xi h_eta^2 h_zeta^2 / J (and cyclically) frozen from the
/// initial grid, rho'_xi the inverse mean of h_xi along the xi-line. At a
/// steady state each xi^m solves div(grad xi^m / omega_m) = 0: the grid
/// spacing follows 1/omega, i.e. the initial grid's spacing character.
///
/// Choices made here (the paper is silent): the initial grid's own T^m =
/// div(grad xi^m / omega_m) is subtracted (a control source, as in
/// Thompson's P, Q functions), so that the undeformed grid is exactly a
/// fixed point also where the discrete operator does not vanish on it; the
/// iteration is point Jacobi in pseudo time from the algebraic mover's
/// positions; nodes on the moving surface follow it. The equation alone
/// keeps the initial grid's spacing only in the relative sense (a line
/// stretched by 20 % has every cell stretched by about 20 %, and more near
/// a curved wall, as any elliptic generator without wall control): the first
/// `wall_layers` node layers off the surface therefore move rigidly with the
/// surface's local frame, translation and rotation, and the iteration
/// relaxes the rest. Nodes on a planar fixed face slide along it: their
/// displacement is the tangential part of the displacement of the node one
/// step inside (grid lines stay as orthogonal to the face as they were);
/// nodes on curved fixed faces stay where they are. A direction with a
/// single cell (the span of a 2-D grid) is an extrusion that moves as a
/// whole. Every rank holds and relaxes the whole node array (the
/// same answer on any number of ranks, at the memory cost of the global grid).
class Asmrm
{
public:
  /// @throws lcefsi::Error if the surface is not a grid surface
  Asmrm(NodeFunction initial, std::array<std::int32_t, 3> n_cells,
        std::array<bool, 3> periodic, MovingSurface surface,
        AsmrmParameters parameters = {});

  /// @brief The grid with the surface displaced by `motion`.
  /// @param[out] result Iterations and final change, if not null
  /// @param[in] start Positions to iterate from (a warm start; the surface
  /// and its wall layers are placed anew); empty: the algebraic mover's
  NodeFunction nodes(const SurfaceMotion& motion, AsmrmResult* result = nullptr,
                     const NodeFunction& start = {}) const;

private:
  using Nodes = std::vector<Vec3>;
  using C3 = std::array<std::int64_t, 3>;
  /// Wrap a periodic index into 0..n; returns the shift of the image
  Vec3 wrap(C3& c) const;
  /// Position of node c of x (periodic images shifted by the period)
  Vec3 node(const Nodes& x, C3 c) const;
  /// Covariant basis vector dx/dxi^d at node c of x
  Vec3 basis(const Nodes& x, const C3& c, int d) const;
  std::int64_t id(std::int64_t i, std::int64_t j, std::int64_t k) const
  {
    return (k * (_n[1] + 1) + j) * (_n[0] + 1) + i;
  }
  /// Residual x_(xi^m) (T^m - T0^m) at every free node, the inverse
  /// pseudo-time step, and T^m itself if t is not null.
  void residual(const Nodes& x, Nodes& r, std::vector<double>& diag,
                std::vector<std::array<double, 3>>* t = nullptr) const;
  /// Place the wall layers with the local frame of the displaced surface
  void place_wall_layers(Nodes& x) const;
  /// Orthonormal frame (two tangents, normal) of the surface at node c of x
  std::array<Vec3, 3> frame(const Nodes& x, const C3& c) const;
  /// Move the sliding nodes with the node one step inside
  void slide(Nodes& x) const;

  /// A rigid wall-layer node and the surface node it follows
  struct Layer
  {
    std::int64_t node, surface;
  };
  /// A sliding node: its inside neighbour and the normals of its faces
  /// (orthonormalised)
  struct Slider
  {
    std::int64_t node, inside;
    std::vector<Vec3> normals;
  };

  AlgebraicMover _algebraic;
  MovingSurface _surface;
  std::vector<Layer> _layers;
  std::vector<Slider> _sliders;
  std::array<std::int32_t, 3> _n;
  std::array<bool, 3> _periodic;
  AsmrmParameters _p;
  std::array<Vec3, 3> _period{};             ///< shift of a periodic direction
  std::array<std::vector<double>, 3> _omega; ///< monitors at the nodes
  std::vector<std::uint8_t> _free;           ///< nodes the iteration moves
  std::vector<std::uint8_t> _follows;        ///< nodes their copies follow
  std::vector<std::array<double, 3>> _t0;    ///< T^m of the initial grid
  Nodes _x0;
};

} // namespace lcefsi::mesh_motion

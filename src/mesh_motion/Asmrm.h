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
/// positions; nodes on the moving surface follow it, nodes on the other
/// non-periodic faces stay fixed (sliding along them is not implemented); a
/// direction with a single cell (the span of a 2-D grid) is an extrusion that
/// moves as a whole. Every rank holds and relaxes the whole node array (the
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
  NodeFunction nodes(const SurfaceMotion& motion,
                     AsmrmResult* result = nullptr) const;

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

  AlgebraicMover _algebraic;
  std::array<std::int32_t, 3> _n;
  std::array<bool, 3> _periodic;
  AsmrmParameters _p;
  std::array<Vec3, 3> _period{};             ///< shift of a periodic direction
  std::array<std::vector<double>, 3> _omega; ///< monitors at the nodes
  std::vector<std::uint8_t> _free;           ///< nodes the iteration moves
  std::vector<std::array<double, 3>> _t0;    ///< T^m of the initial grid
  Nodes _x0;
};

} // namespace lcefsi::mesh_motion

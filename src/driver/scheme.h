// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/archive.h"
#include "coupling/Acceleration.h"
#include "coupling/iterate.h"
#include "scene/Scene.h"

#include <Eigen/Core>
#include <deque>
#include <functional>
#include <memory>

/// The coupling scheme of a coupled run (driver-internal): one-way, weak or
/// strong, each a way to predict the interface displacement, solve the
/// participants on it and hand back the displacement the step ends in.
namespace lcefsi::driver
{

/// What the participants do for a scheme, on the interface displacement x
/// (the node rows of the interface map) [m].
struct CouplingMaps
{
  /// Move the grid to x, solve the fluid, hand its loads to the film, solve
  /// the film: the film's x~ (one coupling iteration, C1)
  coupling::FixedPointMap fluid_then_film;
  /// Solve the film alone (no gas load): its x
  std::function<Eigen::VectorXd()> film_alone;
  /// Move the grid to x and solve the fluid; its loads are reported, not
  /// applied
  std::function<void(const Eigen::VectorXd&)> fluid_alone;
  /// Whether the last fluid solve met its tolerance
  std::function<bool()> fluid_converged;
};

/// One time step of the scheme.
struct SchemeStep
{
  /// The interface displacement the step ends in [m]
  Eigen::VectorXd x;
  int iterations = 0;
  /// ||x~ - x|| of the last iteration [m], and over ||x~|| [-]
  double residual = 0.0, relative_residual = 0.0;
  /// The interface met the coupling tolerance (one-way and weak: by
  /// definition)
  bool converged = true;
};

/// @brief The scene's coupling (effects.coupling, [coupling]):
/// - one-way: the film alone, then the gas it moves;
/// - weak: one fluid-then-film solve from the predicted displacement (the
///   staggered scheme; its interface residual is reported);
/// - strong: coupling iterations from the prediction until the interface
///   meets the tolerance (coupling::iterate with the scene's acceleration,
///   nested or interleaved with the fluid's sub-iterations).
/// The prediction extrapolates the last accepted displacements at
/// coupling.predictor_order.
class CouplingScheme
{
public:
  /// @param[in] n_interface Interface rows (the displacement's size)
  CouplingScheme(const scene::Scene& scene, std::int64_t n_interface);

  /// @brief Solve the step ending at t (step n) from the prediction.
  /// @param[in] fluid_budget The fluid's sub-iterations a solve may take
  /// (the interleaved loop spreads them over its iterations)
  /// @throws lcefsi::Divergence naming the step when the iterations diverge
  /// @note Collective
  SchemeStep solve(const CouplingMaps& maps, long n, double t,
                   int fluid_budget);
  /// @brief Keep the step's displacement for the next prediction
  void accept(const Eigen::VectorXd& x);

  /// @brief Visit the scheme's state with a checkpoint archive: the
  /// acceleration's secant pairs and the prediction's history
  template <class Archive>
  void state(Archive& ar)
  {
    if (_acceleration)
      archive::state(ar, *_acceleration);
    ar(_history);
  }

private:
  Eigen::VectorXd predict() const;

  scene::Coupling _kind;
  coupling::CouplingParameters _p;
  bool _interleaved = false;
  int _chunk = 0;
  int _order = 0;
  std::unique_ptr<coupling::Acceleration> _acceleration;
  /// The last accepted displacements, newest first
  std::deque<Eigen::VectorXd> _history;
};

} // namespace lcefsi::driver

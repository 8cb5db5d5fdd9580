// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "time/NewmarkParameters.h"

#include <dolfinx/la/petsc.h>
#include <optional>
#include <petscksp.h>
#include <vector>

namespace lcefsi::time
{

/// The accepted level of a Newmark integrator, one rank's part: u [m],
/// v [m/s], a [m/s^2], f [N] as local arrays, and the steps taken.
struct NewmarkState
{
  std::vector<double> u, v, a, f;
  long steps = 0;
};

/// @brief Newmark (and generalised-alpha) time integration of
/// M a + Q v + K u = f(t), with a Newton-Raphson loop on the residual in
/// each step.
///
/// Step n -> n+1 with unknown a_{n+1}:
///   u_{n+1} = u_n + dt v_n + dt^2 [(1/2 - beta) a_n + beta a_{n+1}],
///   v_{n+1} = v_n + dt [(1 - gamma) a_n + gamma a_{n+1}],
///   R(a_{n+1}) = M a_{n+1-am} + Q v_{n+1-af} + K u_{n+1-af} - f_{n+1-af},
/// x_{n+1-alpha} = (1 - alpha) x_{n+1} + alpha x_n (am = af = 0: Newmark),
/// solved by a <- a - S^{-1} R with S = (1 - am) M + (1 - af) (gamma dt Q +
/// beta dt^2 K) (the exact Jacobian: one iteration for a linear plate; the
/// loop stays for nonlinear extensions). S is factorised by LU (KSP prefix
/// "newmark_") once per step size.
///
/// @note The matrices are not owned; they must outlive the integrator.
class Newmark
{
public:
  /// @param[in] mass M
  /// @param[in] damping Q, or nullptr
  /// @param[in] stiffness K
  Newmark(Mat mass, Mat damping, Mat stiffness, NewmarkParameters p = {});

  /// @brief Set u_0, v_0 and a_0 = M^{-1} (f_0 - Q v_0 - K u_0).
  /// @note Collective
  void initialize(Vec u0, Vec v0, Vec f0);

  /// @brief Advance one step to the load f_{n+1}: solve_step() and
  /// accept_step().
  /// @pre initialize() was called
  /// @post u(), v(), a() hold level n+1, the new accepted level
  /// @throws lcefsi::Divergence naming the step and residual when Newton
  ///         does not converge or the state is not finite
  /// @return Newton iterations used
  int step(double dt, Vec f_next);

  /// @brief Solve the step n -> n+1 to the load f_{n+1} from the accepted
  /// level n, as often as asked (a coupled step is tried until its
  /// interface converges); the accepted level stays.
  /// @post u(), v(), a() hold the trial level n+1
  /// @return Newton iterations used
  int solve_step(double dt, Vec f_next);
  /// @brief Keep the last solved trial as the accepted level n+1.
  void accept_step();
  /// @brief Drop the last solved trial: u(), v(), a() show level n again.
  void reject_step();
  /// @return The accepted level (u, v, a, f and the step count), this
  /// rank's part, for checkpoints and for retrying a run of steps
  /// @pre no trial pending (accepted or rejected)
  NewmarkState save() const;
  /// @brief Make a saved level the accepted one (and the current one).
  void restore(const NewmarkState& state);

  /// @return Displacement: the trial level after solve_step(), else the
  /// accepted one
  Vec u() const { return _u.vec(); }
  /// @return Velocity, as u()
  Vec v() const { return _v.vec(); }
  /// @return Acceleration, as u()
  Vec a() const { return _a.vec(); }
  /// @return Steps accepted
  long steps() const { return _steps; }
  /// @return Relative residual at the end of the last step
  double last_residual() const { return _last_residual; }

private:
  void factorize(double dt);
  double residual(Vec a, Vec u, Vec v, Vec f, Vec r, double scale = 0.0);

  Mat _m, _q, _k;
  double _norm_m = 0.0, _norm_q = 0.0, _norm_k = 0.0;
  NewmarkParameters _p;
  dolfinx::la::petsc::Vector _u, _v, _a, _u_pred, _v_pred, _r, _w;
  /// the accepted level n and the trial's load; the balance level
  /// (generalised-alpha only)
  dolfinx::la::petsc::Vector _u_n, _v_n, _a_n, _f_n, _f_next, _u_i, _v_i, _a_i,
      _f_i;
  bool _pending = false;
  std::optional<dolfinx::la::petsc::Matrix> _s;
  std::optional<dolfinx::la::petsc::KrylovSolver> _solver;
  double _dt = 0.0;
  long _steps = 0;
  double _last_residual = 0.0;
};

} // namespace lcefsi::time

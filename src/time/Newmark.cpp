// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "time/Newmark.h"
#include "common/error.h"
#include "common/petsc.h"
#include "common/solver.h"

#include <cmath>

namespace lcefsi::time
{
namespace
{
dolfinx::la::petsc::Vector duplicate(Mat a)
{
  Vec v;
  LCEFSI_PETSC_CHECK(MatCreateVecs(a, &v, nullptr));
  LCEFSI_PETSC_CHECK(VecSet(v, 0.0));
  return dolfinx::la::petsc::Vector(v, false);
}
double norm(Vec v)
{
  PetscReal n;
  LCEFSI_PETSC_CHECK(VecNorm(v, NORM_INFINITY, &n));
  return n;
}
double norm(Mat a)
{
  PetscReal n = 0.0;
  if (a)
    LCEFSI_PETSC_CHECK(MatNorm(a, NORM_INFINITY, &n));
  return n;
}
} // namespace

void validate(const NewmarkParameters& p)
{
  const bool alpha = p.alpha_m != 0.0 || p.alpha_f != 0.0;
  if (!alpha)
    // classical Newmark: the range of the scene keys (beta = 1/4, gamma =
    // 1/2 is unconditionally stable; smaller beta are conditionally stable)
    LCEFSI_CHECK(p.beta > 0.0 && p.beta <= 0.5 && p.gamma >= 0.5
                     && p.gamma <= 1.0,
                 "Newmark: beta = {} must be in (0, 0.5] and gamma = {} in "
                 "[0.5, 1]",
                 p.beta, p.gamma);
  else
    // unconditional stability of generalised-alpha (Chung and Hulbert 1993,
    // Eq. 24-25, in the convention x_i = (1 - alpha) x_n+1 + alpha x_n):
    // alpha_m <= alpha_f <= 1/2 and beta >= 1/4 + (alpha_f - alpha_m) / 2,
    // with gamma >= 1/2; rho_inf = 0 gives alpha_m = -1, beta = 1,
    // gamma = 3/2, outside the classical Newmark bounds but stable
    LCEFSI_CHECK(p.alpha_m >= -1.0 && p.alpha_m <= p.alpha_f && p.alpha_f <= 0.5
                     && p.gamma >= 0.5
                     && p.beta >= 0.25 + 0.5 * (p.alpha_f - p.alpha_m) - 1e-14,
                 "generalised-alpha: alpha_m = {}, alpha_f = {}, beta = {}, "
                 "gamma = {}; allowed (unconditional stability): -1 <= "
                 "alpha_m <= alpha_f <= 1/2, gamma >= 1/2, beta >= 1/4 + "
                 "(alpha_f - alpha_m)/2",
                 p.alpha_m, p.alpha_f, p.beta, p.gamma);
}

Newmark::Newmark(Mat mass, Mat damping, Mat stiffness, NewmarkParameters p)
    : _m(mass), _q(damping), _k(stiffness), _p(p), _u(duplicate(mass)),
      _v(duplicate(mass)), _a(duplicate(mass)), _u_pred(duplicate(mass)),
      _v_pred(duplicate(mass)), _r(duplicate(mass)), _w(duplicate(mass)),
      _u_n(duplicate(mass)), _v_n(duplicate(mass)), _a_n(duplicate(mass)),
      _f_n(duplicate(mass)), _f_next(duplicate(mass)), _u_i(duplicate(mass)),
      _v_i(duplicate(mass)), _a_i(duplicate(mass)), _f_i(duplicate(mass))
{
  validate(p);
  _norm_m = norm(mass);
  _norm_q = norm(damping);
  _norm_k = norm(stiffness);
}

NewmarkParameters NewmarkParameters::generalized_alpha(double rho_inf)
{
  LCEFSI_CHECK(rho_inf >= 0.0 && rho_inf <= 1.0,
               "generalised-alpha: rho_infinity = {}; allowed: 0 <= rho <= 1",
               rho_inf);
  NewmarkParameters p;
  p.alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
  p.alpha_f = rho_inf / (rho_inf + 1.0);
  p.gamma = 0.5 - p.alpha_m + p.alpha_f;
  const double s = 1.0 - p.alpha_m + p.alpha_f;
  p.beta = 0.25 * s * s;
  return p;
}

void Newmark::factorize(double dt)
{
  // S = (1 - am) M + (1 - af) (gamma dt Q + beta dt^2 K); the plate's
  // matrices share a pattern.
  const double cf = 1.0 - _p.alpha_f;
  Mat s;
  LCEFSI_PETSC_CHECK(MatDuplicate(_k, MAT_COPY_VALUES, &s));
  LCEFSI_PETSC_CHECK(MatScale(s, cf * _p.beta * dt * dt));
  LCEFSI_PETSC_CHECK(MatAXPY(s, 1.0 - _p.alpha_m, _m, SUBSET_NONZERO_PATTERN));
  if (_q)
    LCEFSI_PETSC_CHECK(
        MatAXPY(s, cf * _p.gamma * dt, _q, SUBSET_NONZERO_PATTERN));
  _s.emplace(s, false);
  MPI_Comm comm;
  LCEFSI_PETSC_CHECK(
      PetscObjectGetComm(reinterpret_cast<PetscObject>(s), &comm));
  _solver.emplace(comm);
  KSP ksp = _solver->ksp();
  petsc::make_direct(ksp, "newmark_");
  LCEFSI_PETSC_CHECK(KSPSetOperators(ksp, s, s));
  LCEFSI_PETSC_CHECK(KSPSetUp(ksp));
  _dt = dt;
}

void Newmark::initialize(Vec u0, Vec v0, Vec f0)
{
  LCEFSI_PETSC_CHECK(VecCopy(u0, _u.vec()));
  LCEFSI_PETSC_CHECK(VecCopy(v0, _v.vec()));
  // M a0 = f0 - Q v0 - K u0, by LU of M
  Vec rhs = _r.vec();
  LCEFSI_PETSC_CHECK(MatMult(_k, u0, rhs));
  LCEFSI_PETSC_CHECK(VecAYPX(rhs, -1.0, f0));
  if (_q)
  {
    LCEFSI_PETSC_CHECK(MatMult(_q, v0, _w.vec()));
    LCEFSI_PETSC_CHECK(VecAXPY(rhs, -1.0, _w.vec()));
  }
  MPI_Comm comm;
  LCEFSI_PETSC_CHECK(
      PetscObjectGetComm(reinterpret_cast<PetscObject>(_m), &comm));
  dolfinx::la::petsc::KrylovSolver lu(comm);
  petsc::make_direct(lu.ksp(), "newmark_mass_");
  LCEFSI_PETSC_CHECK(KSPSetOperators(lu.ksp(), _m, _m));
  petsc::solve_checked(lu.ksp(), rhs, _a.vec(),
                       "Newmark: initial acceleration M a0 = f0 - Q v0 - K u0");
  LCEFSI_PETSC_CHECK(VecCopy(f0, _f_n.vec()));
  LCEFSI_PETSC_CHECK(VecCopy(_u.vec(), _u_n.vec()));
  LCEFSI_PETSC_CHECK(VecCopy(_v.vec(), _v_n.vec()));
  LCEFSI_PETSC_CHECK(VecCopy(_a.vec(), _a_n.vec()));
  _steps = 0;
  _pending = false;
}

double Newmark::residual(Vec a, Vec u, Vec v, Vec f, Vec r, double scale)
{
  // r = M a + Q v + K u - f; returns the normwise backward error
  // |r| / (|M| |a| + |Q| |v| + |K| |u| + |f|), or |r| / scale if given
  Vec w = _w.vec();
  LCEFSI_PETSC_CHECK(MatMult(_m, a, r));
  LCEFSI_PETSC_CHECK(MatMult(_k, u, w));
  LCEFSI_PETSC_CHECK(VecAXPY(r, 1.0, w));
  if (_q)
  {
    LCEFSI_PETSC_CHECK(MatMult(_q, v, w));
    LCEFSI_PETSC_CHECK(VecAXPY(r, 1.0, w));
  }
  LCEFSI_PETSC_CHECK(VecAXPY(r, -1.0, f));
  if (scale <= 0.0)
    scale = _norm_m * norm(a) + _norm_q * norm(v) + _norm_k * norm(u) + norm(f);
  const double rn = norm(r);
  return scale > 0.0 ? rn / scale : rn;
}

int Newmark::step(double dt, Vec f_next)
{
  const int it = solve_step(dt, f_next);
  accept_step();
  return it;
}

void Newmark::accept_step()
{
  LCEFSI_CHECK(_pending, "Newmark: accept_step() without a solved step");
  LCEFSI_PETSC_CHECK(VecCopy(_u.vec(), _u_n.vec()));
  LCEFSI_PETSC_CHECK(VecCopy(_v.vec(), _v_n.vec()));
  LCEFSI_PETSC_CHECK(VecCopy(_a.vec(), _a_n.vec()));
  LCEFSI_PETSC_CHECK(VecCopy(_f_next.vec(), _f_n.vec()));
  ++_steps;
  _pending = false;
}

void Newmark::reject_step()
{
  LCEFSI_PETSC_CHECK(VecCopy(_u_n.vec(), _u.vec()));
  LCEFSI_PETSC_CHECK(VecCopy(_v_n.vec(), _v.vec()));
  LCEFSI_PETSC_CHECK(VecCopy(_a_n.vec(), _a.vec()));
  _pending = false;
}

NewmarkState Newmark::save() const
{
  LCEFSI_CHECK(!_pending, "Newmark: save() with a step solved but neither "
                          "accepted nor rejected");
  auto local = [](Vec x)
  {
    const PetscScalar* p;
    PetscInt n;
    LCEFSI_PETSC_CHECK(VecGetLocalSize(x, &n));
    LCEFSI_PETSC_CHECK(VecGetArrayRead(x, &p));
    std::vector<double> out(p, p + n);
    LCEFSI_PETSC_CHECK(VecRestoreArrayRead(x, &p));
    return out;
  };
  return {local(_u_n.vec()), local(_v_n.vec()), local(_a_n.vec()),
          local(_f_n.vec()), _steps};
}

void Newmark::restore(const NewmarkState& state)
{
  auto set = [](Vec x, const std::vector<double>& values)
  {
    PetscInt n;
    LCEFSI_PETSC_CHECK(VecGetLocalSize(x, &n));
    LCEFSI_CHECK(static_cast<std::size_t>(n) == values.size(),
                 "Newmark: restore() of a state with {} local unknowns into "
                 "one with {}",
                 values.size(), n);
    PetscScalar* p;
    LCEFSI_PETSC_CHECK(VecGetArray(x, &p));
    std::copy(values.begin(), values.end(), p);
    LCEFSI_PETSC_CHECK(VecRestoreArray(x, &p));
  };
  set(_u_n.vec(), state.u);
  set(_v_n.vec(), state.v);
  set(_a_n.vec(), state.a);
  set(_f_n.vec(), state.f);
  _steps = state.steps;
  reject_step(); // the current vectors show the restored level
}

int Newmark::solve_step(double dt, Vec f_next)
{
  LCEFSI_CHECK(dt > 0.0, "Newmark: time step {} s must be > 0", dt);
  if (!_solver || dt != _dt)
    factorize(dt);
  const double b = _p.beta * dt * dt, g = _p.gamma * dt;
  Vec u = _u.vec(), v = _v.vec(), a = _a.vec();
  // every trial starts from the accepted level n
  LCEFSI_PETSC_CHECK(VecCopy(_u_n.vec(), u));
  LCEFSI_PETSC_CHECK(VecCopy(_v_n.vec(), v));
  LCEFSI_PETSC_CHECK(VecCopy(_a_n.vec(), a));
  LCEFSI_PETSC_CHECK(VecCopy(f_next, _f_next.vec()));
  Vec up = _u_pred.vec(), vp = _v_pred.vec(), r = _r.vec();
  // Predictors: up = u + dt v + dt^2 (1/2 - beta) a, vp = v + dt (1 - gamma) a
  LCEFSI_PETSC_CHECK(VecCopy(u, up));
  LCEFSI_PETSC_CHECK(VecAXPBYPCZ(up, dt, dt * dt * (0.5 - _p.beta), 1.0, v, a));
  LCEFSI_PETSC_CHECK(VecCopy(v, vp));
  LCEFSI_PETSC_CHECK(VecAXPY(vp, dt * (1.0 - _p.gamma), a));
  // Newton on a_{n+1}, starting from a_n: a <- a - S^{-1} R(a). For the
  // linear plate the first iteration is exact up to round-off.
  const bool alpha = _p.alpha_m != 0.0 || _p.alpha_f != 0.0;
  double a_n_norm = 0.0, u_n_norm = 0.0, v_n_norm = 0.0, f_n_norm = 0.0;
  if (alpha)
  {
    // f at the balance level, fixed for the step
    LCEFSI_PETSC_CHECK(VecAXPBYPCZ(_f_i.vec(), 1.0 - _p.alpha_f, _p.alpha_f,
                                   0.0, f_next, _f_n.vec()));
    a_n_norm = norm(a);
    u_n_norm = norm(u);
    v_n_norm = norm(v);
    f_n_norm = norm(_f_n.vec());
  }
  // x_i = (1 - alpha) x_{n+1} + alpha x_n
  auto level = [](Vec out, double al, Vec next, Vec old)
  { LCEFSI_PETSC_CHECK(VecAXPBYPCZ(out, 1.0 - al, al, 0.0, next, old)); };
  auto update = [&]()
  {
    LCEFSI_PETSC_CHECK(VecWAXPY(u, b, a, up));
    LCEFSI_PETSC_CHECK(VecWAXPY(v, g, a, vp));
    // u = up + b a and v = vp + g a are rounded against the sizes of their
    // terms, which at steps far beyond a mode's period (b omega^2 >> 1) can
    // exceed |u| by far: the backward error is measured against those
    const double na = norm(a);
    const double nu = norm(up) + b * na, nv = norm(vp) + g * na;
    if (!alpha)
      return residual(a, u, v, f_next, r,
                      _norm_m * na + _norm_q * nv + _norm_k * nu
                          + norm(f_next));
    level(_a_i.vec(), _p.alpha_m, a, _a_n.vec());
    level(_u_i.vec(), _p.alpha_f, u, _u_n.vec());
    level(_v_i.vec(), _p.alpha_f, v, _v_n.vec());
    // the backward error against the terms of both levels: the balance
    // level of an alternating stiff mode can be near zero
    const double am = _p.alpha_m, af = _p.alpha_f;
    const double scale
        = _norm_m * (std::abs(1 - am) * na + std::abs(am) * a_n_norm)
          + _norm_q * ((1 - af) * nv + af * v_n_norm)
          + _norm_k * ((1 - af) * nu + af * u_n_norm) + (1 - af) * norm(f_next)
          + af * f_n_norm;
    return residual(_a_i.vec(), _u_i.vec(), _v_i.vec(), _f_i.vec(), r, scale);
  };
  double rel = update();
  int it = 0;
  while (true)
  {
    if (!std::isfinite(rel))
      throw Divergence(
          fmt::format("Newmark: non-finite residual at step {} (dt = {} s)",
                      _steps + 1, dt));
    if (it > 0 && rel <= _p.rtol)
      break;
    if (it == _p.max_iterations)
      throw Divergence(fmt::format(
          "Newmark: Newton-Raphson did not converge at step {}: backward "
          "error {:.3e} > {:.1e} after {} iterations",
          _steps + 1, rel, _p.rtol, it));
    petsc::solve_checked(_solver->ksp(), r, _w.vec(),
                         fmt::format("Newmark step {}", _steps + 1));
    LCEFSI_PETSC_CHECK(VecAXPY(a, -1.0, _w.vec()));
    rel = update();
    ++it;
  }
  _last_residual = rel;
  _pending = true;
  return it;
}

} // namespace lcefsi::time

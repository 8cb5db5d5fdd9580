// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// Jacobian-free Newton-Krylov around the AF-ADI scheme (docs/theory.md,
// "Newton-Krylov"): each pseudo-iteration solves
//   (V / dtau + dR/dQ) dQ = -R
// by GMRES (PETSc KSP), with the Jacobian-vector products a finite
// difference of the residual and the AF-ADI factored operator as the right
// preconditioner; the pseudo-time CFL grows as the residual falls
// (switched evolution relaxation), so the iteration becomes Newton's.
#include "common/error.h"
#include "common/petsc.h"
#include "fluid/FluidSolver.h"
#include "fluid/detail.h"

#include <petscksp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

namespace lcefsi::fluid
{
using namespace detail;

struct FluidSolver::KrylovWork
{
  petsc::OwnedMat a;
  petsc::OwnedKsp ksp;
  petsc::OwnedVec b, x;
  /// the state of the Newton step, kept while a product perturbs it
  petsc::OwnedVec q_save;
  /// the perturbed state's local (ghosted) copy; Q's stays in _q_local
  petsc::OwnedVec q_local;
  /// R(Q) and V / dtau per owned cell and equation
  std::vector<double> r_base, pseudo;
  double q_norm = 0.0;
  /// the first exception a callback caught, rethrown after KSPSolve
  std::exception_ptr failure;
  FluidSolver* solver = nullptr;

  static PetscErrorCode mult(Mat a, Vec v, Vec y)
  {
    KrylovWork* w = nullptr;
    PetscCall(MatShellGetContext(a, &w));
    try
    {
      w->solver->jacobian_times(*w, v, y);
    }
    catch (...)
    {
      if (!w->failure)
        w->failure = std::current_exception();
      return PETSC_ERR_LIB;
    }
    return 0;
  }

  static PetscErrorCode apply(PC pc, Vec v, Vec y)
  {
    KrylovWork* w = nullptr;
    PetscCall(PCShellGetContext(pc, &w));
    try
    {
      w->solver->precondition(v, y);
    }
    catch (...)
    {
      if (!w->failure)
        w->failure = std::current_exception();
      return PETSC_ERR_LIB;
    }
    return 0;
  }
};

void FluidSolver::KrylovWorkDeleter::operator()(KrylovWork* w) const
{
  delete w; // its handles destroy the PETSc objects
}

void FluidSolver::jacobian_times(KrylovWork& w, Vec v, Vec y)
{
  // (R(Q + h v) - R(Q)) / h + (V / dtau) v, h = sqrt(eps) (1 + |Q|) / |v|
  // (the usual scaling: the perturbation a square root of the round-off
  // relative to the state)
  PetscReal vn = 0.0;
  LCEFSI_PETSC_CHECK(VecNorm(v, NORM_2, &vn));
  if (vn == 0.0)
  {
    LCEFSI_PETSC_CHECK(VecSet(y, 0.0));
    return;
  }
  const double h = std::sqrt(std::numeric_limits<double>::epsilon())
                   * (1.0 + w.q_norm) / vn;
  LCEFSI_PETSC_CHECK(VecCopy(_q, w.q_save));
  LCEFSI_PETSC_CHECK(VecAXPY(_q, h, v));
  // the residual of the perturbed state from its own ghosted copy: the
  // preconditioner's sweeps read Q's through _ql
  const PetscScalar* ql = _ql;
  std::swap(_q_local, w.q_local);
  _ql = nullptr;
  update_ghosts();
  LCEFSI_PETSC_CHECK(VecGetArrayRead(_q_local, &_ql));
  compute_residual();
  LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
  std::swap(_q_local, w.q_local);
  _ql = ql;
  LCEFSI_PETSC_CHECK(VecCopy(w.q_save, _q));
  const PetscScalar* va;
  PetscScalar* ya;
  LCEFSI_PETSC_CHECK(VecGetArrayRead(v, &va));
  LCEFSI_PETSC_CHECK(VecGetArray(y, &ya));
  for (std::size_t m = 0; m < _r.size(); ++m)
    ya[m] = (_r[m] - w.r_base[m]) / h + w.pseudo[m] * va[m];
  LCEFSI_PETSC_CHECK(VecRestoreArray(y, &ya));
  LCEFSI_PETSC_CHECK(VecRestoreArrayRead(v, &va));
}

void FluidSolver::precondition(Vec v, Vec y)
{
  const PetscScalar* va;
  LCEFSI_PETSC_CHECK(VecGetArrayRead(v, &va));
  std::copy(va, va + _x2.size(), _x2.begin());
  LCEFSI_PETSC_CHECK(VecRestoreArrayRead(v, &va));
  factored_solve();
  PetscScalar* ya;
  LCEFSI_PETSC_CHECK(VecGetArray(y, &ya));
  std::copy(_x1.begin(), _x1.end(), ya);
  LCEFSI_PETSC_CHECK(VecRestoreArray(y, &ya));
}

double FluidSolver::newton_krylov_update(double growth)
{
  const NewtonKrylovParameters& nk = _p.newton_krylov;
  if (!_krylov)
  {
    _krylov.reset(new KrylovWork);
    KrylovWork& w = *_krylov;
    w.solver = this;
    const MPI_Comm comm = _grid->comm();
    const auto n = static_cast<PetscInt>(_r.size());
    LCEFSI_PETSC_CHECK(VecDuplicate(_q, w.b.out()));
    LCEFSI_PETSC_CHECK(VecDuplicate(_q, w.x.out()));
    LCEFSI_PETSC_CHECK(VecDuplicate(_q, w.q_save.out()));
    LCEFSI_PETSC_CHECK(VecDuplicate(_q_local, w.q_local.out()));
    // ghosts that nothing fills must fail loudly, as in _q_local
    LCEFSI_PETSC_CHECK(
        VecSet(w.q_local, std::numeric_limits<double>::quiet_NaN()));
    LCEFSI_PETSC_CHECK(MatCreateShell(comm, n, n, PETSC_DETERMINE,
                                      PETSC_DETERMINE, &w, w.a.out()));
    LCEFSI_PETSC_CHECK(MatShellSetOperation(
        w.a, MATOP_MULT, reinterpret_cast<void (*)(void)>(&KrylovWork::mult)));
    LCEFSI_PETSC_CHECK(KSPCreate(comm, w.ksp.out()));
    LCEFSI_PETSC_CHECK(KSPSetOptionsPrefix(w.ksp, "fluid_nk_"));
    LCEFSI_PETSC_CHECK(KSPSetType(w.ksp, KSPGMRES));
    LCEFSI_PETSC_CHECK(KSPSetOperators(w.ksp, w.a, w.a));
    LCEFSI_PETSC_CHECK(KSPGMRESSetRestart(w.ksp, nk.krylov_iterations));
    LCEFSI_PETSC_CHECK(KSPSetTolerances(w.ksp, nk.linear_tolerance, 0.0,
                                        PETSC_DEFAULT, nk.krylov_iterations));
    // right preconditioning: GMRES minimises the true linear residual
    LCEFSI_PETSC_CHECK(KSPSetPCSide(w.ksp, PC_RIGHT));
    PC pc;
    LCEFSI_PETSC_CHECK(KSPGetPC(w.ksp, &pc));
    LCEFSI_PETSC_CHECK(PCSetType(pc, PCSHELL));
    LCEFSI_PETSC_CHECK(PCShellSetContext(pc, &w));
    LCEFSI_PETSC_CHECK(PCShellSetApply(pc, &KrylovWork::apply));
    LCEFSI_PETSC_CHECK(KSPSetFromOptions(w.ksp));
  }
  KrylovWork& w = *_krylov;
  // pseudo-time steps at the continuation's CFL
  const double cfl = _p.cfl;
  _p.cfl = std::min(nk.cfl_max, cfl * std::max(1.0, growth));
  compute_pseudo_time_steps();
  _p.cfl = cfl;
  const Box& o = _grid->owned();
  w.pseudo.resize(_r.size());
  for (std::int32_t k = o.lo[2]; k < o.lo[2] + o.n[2]; ++k)
    for (std::int32_t j = o.lo[1]; j < o.lo[1] + o.n[1]; ++j)
      for (std::int32_t i = o.lo[0]; i < o.lo[0] + o.n[0]; ++i)
      {
        const auto id = o(i, j, k);
        const double d = _grid->volume(i, j, k) / _dtau[id];
        for (int c = 0; c < 4; ++c)
          w.pseudo[4 * id + c] = d;
      }
  w.r_base = _r;
  LCEFSI_PETSC_CHECK(VecNorm(_q, NORM_2, &w.q_norm));
  PetscScalar* b;
  LCEFSI_PETSC_CHECK(VecGetArray(w.b, &b));
  for (std::size_t m = 0; m < _r.size(); ++m)
    b[m] = -_r[m];
  LCEFSI_PETSC_CHECK(VecRestoreArray(w.b, &b));
  LCEFSI_PETSC_CHECK(VecSet(w.x, 0.0));
  w.failure = nullptr;
  const PetscErrorCode ierr = KSPSolve(w.ksp, w.b, w.x);
  if (w.failure)
    std::rethrow_exception(w.failure);
  LCEFSI_PETSC_CHECK(ierr);
  KSPConvergedReason reason;
  LCEFSI_PETSC_CHECK(KSPGetConvergedReason(w.ksp, &reason));
  PetscInt its = 0;
  LCEFSI_PETSC_CHECK(KSPGetIterationNumber(w.ksp, &its));
  // the residual of Q again (the products left the last perturbed one)
  _r = w.r_base;
  LCEFSI_PETSC_CHECK(VecRestoreArrayRead(_q_local, &_ql));
  _ql = nullptr;
  // a GMRES that ran out of iterations still lowered the linear residual:
  // its update is used; a breakdown to non-finite values is not
  if (reason == KSP_DIVERGED_NANORINF || reason == KSP_DIVERGED_BREAKDOWN)
    throw Divergence(fmt::format(
        "fluid: the Newton-Krylov linear solve failed (PETSc reason {}) at "
        "pseudo-time CFL {:.3g}",
        static_cast<int>(reason), std::min(nk.cfl_max, cfl * growth)));
  LCEFSI_PETSC_CHECK(VecAXPY(_q, 1.0, w.x));
  // a product and a sweep a Krylov iteration, about one AF-ADI iteration,
  // and the Newton step's own residual
  return static_cast<double>(its) + 1.0;
}

} // namespace lcefsi::fluid

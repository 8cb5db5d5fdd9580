// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "plate/modes.h"
#include "common/error.h"
#include "common/petsc_handle.h"
#include "common/solver.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <slepceps.h>

namespace lcefsi::plate
{

namespace
{
using OwnedEps = petsc::Handle<EPS, EPSDestroy>;

/// SLEPc for the n lowest eigenpairs of K x = lambda M x (M semi-definite):
/// shift-and-invert about 0 with a direct factorisation, MUMPS (pivoting)
/// for a saddle-point K.
/// @throws lcefsi::Divergence when fewer than n converge
OwnedEps solve_lowest(Mat K, Mat M, int n, bool saddle_point,
                      const std::string& prefix)
{
  MPI_Comm comm;
  LCEFSI_PETSC_CHECK(
      PetscObjectGetComm(reinterpret_cast<PetscObject>(K), &comm));
  OwnedEps eps;
  LCEFSI_PETSC_CHECK(EPSCreate(comm, eps.out()));
  LCEFSI_PETSC_CHECK(EPSSetOperators(eps, K, M));
  LCEFSI_PETSC_CHECK(EPSSetProblemType(eps, EPS_GHEP));
  LCEFSI_PETSC_CHECK(EPSSetDimensions(eps, n, PETSC_DEFAULT, PETSC_DEFAULT));
  LCEFSI_PETSC_CHECK(EPSSetWhichEigenpairs(eps, EPS_TARGET_MAGNITUDE));
  LCEFSI_PETSC_CHECK(EPSSetTarget(eps, 0.0));
  // Relative eigenvalue tolerance: far below any discretisation error.
  constexpr PetscReal eigen_rtol = 1e-12;
  LCEFSI_PETSC_CHECK(EPSSetTolerances(eps, eigen_rtol, 1000));
  ST st;
  LCEFSI_PETSC_CHECK(EPSGetST(eps, &st));
  LCEFSI_PETSC_CHECK(STSetType(st, STSINVERT));
  KSP ksp;
  LCEFSI_PETSC_CHECK(STGetKSP(st, &ksp));
  petsc::make_direct(ksp, "");
  if (saddle_point)
  {
    PC pc;
    LCEFSI_PETSC_CHECK(KSPGetPC(ksp, &pc));
    LCEFSI_PETSC_CHECK(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  }
  LCEFSI_PETSC_CHECK(EPSSetOptionsPrefix(eps, prefix.c_str()));
  LCEFSI_PETSC_CHECK(EPSSetFromOptions(eps));
  LCEFSI_PETSC_CHECK(EPSSolve(eps));
  PetscInt n_conv = 0;
  LCEFSI_PETSC_CHECK(EPSGetConverged(eps, &n_conv));
  if (n_conv < n)
    throw Divergence(fmt::format("eigenmodes: SLEPc (options prefix {}) "
                                 "converged {} of {} modes",
                                 prefix, n_conv, n));
  return eps;
}
} // namespace

double angular_frequency(double lambda, int index, const std::string& what)
{
  // K and M of a clamped film are positive definite: every eigenvalue of
  // K x = lambda M x is > 0. A zero or negative one is a defect of the
  // operators (a free rigid-body motion, an indefinite stiffness), never
  // round-off to hide behind sqrt(max(lambda, 0)).
  if (!(lambda > 0.0))
    throw Divergence(fmt::format(
        "{}: eigenvalue {} of K x = lambda M x is {:.6e} (1/s^2); a clamped "
        "film has only positive ones: the stiffness is singular or "
        "indefinite (an unclamped film, a negative modulus or a defective "
        "assembly)",
        what, index + 1, lambda));
  return std::sqrt(lambda);
}

std::vector<double> lowest_eigenvalues(Mat K, Mat M, int n, bool saddle_point)
{
  const OwnedEps eps
      = solve_lowest(K, M, n, saddle_point, "plate_eigenvalues_");
  PetscInt n_conv = 0;
  EPSGetConverged(eps, &n_conv);
  std::vector<double> lambda;
  for (PetscInt i = 0; i < n_conv; ++i)
  {
    PetscScalar kr, ki;
    LCEFSI_PETSC_CHECK(EPSGetEigenvalue(eps, i, &kr, &ki));
    lambda.push_back(PetscRealPart(kr));
  }
  std::sort(lambda.begin(), lambda.end());
  lambda.resize(n);
  return lambda;
}

std::vector<Mode> natural_modes(const Plate& plate, int n_modes)
{
  LCEFSI_CHECK(n_modes >= 1 && n_modes <= plate.size(),
               "natural_modes: asked for {} modes of a plate with {} unknowns",
               n_modes, plate.size());
  const OwnedEps eps = solve_lowest(plate.stiffness(), plate.mass(), n_modes,
                                    false, "plate_modes_");
  PetscInt n_conv = 0;
  LCEFSI_PETSC_CHECK(EPSGetConverged(eps, &n_conv));

  // Free-edge points used to fix the sign of each shape.
  const std::vector<Point> edge = plate.tip_points();

  std::vector<Mode> modes;
  Mat mass = plate.mass();
  for (PetscInt i = 0; i < n_conv; ++i)
  {
    PetscScalar kr, ki;
    petsc::OwnedVec x = plate.create_vector();
    LCEFSI_PETSC_CHECK(EPSGetEigenpair(eps, i, &kr, &ki, x, nullptr));
    // x^T M x = 1
    petsc::OwnedVec mx;
    LCEFSI_PETSC_CHECK(VecDuplicate(x, mx.out()));
    LCEFSI_PETSC_CHECK(MatMult(mass, x, mx));
    PetscScalar xmx;
    LCEFSI_PETSC_CHECK(VecDot(x, mx, &xmx));
    if (!(PetscRealPart(xmx) > 0.0))
      throw Divergence(fmt::format(
          "eigenmodes: mode {} has x^T M x = {:.6e}: the mass matrix is not "
          "positive on it",
          i + 1, PetscRealPart(xmx)));
    LCEFSI_PETSC_CHECK(VecScale(x, 1.0 / std::sqrt(xmx)));
    double big = 0.0;
    for (const Point& p : edge)
    {
      const double w = plate.evaluate(x, p);
      if (std::abs(w) > std::abs(big))
        big = w;
    }
    if (big < 0.0)
      LCEFSI_PETSC_CHECK(VecScale(x, -1.0));
    const double omega
        = angular_frequency(PetscRealPart(kr), i, "eigenmodes of the plate");
    modes.push_back({omega, omega / (2.0 * std::numbers::pi),
                     dolfinx::la::petsc::Vector(x.release(), false)});
  }
  std::sort(modes.begin(), modes.end(),
            [](const Mode& a, const Mode& b) { return a.omega < b.omega; });
  modes.erase(modes.begin() + n_modes, modes.end());
  return modes;
}

} // namespace lcefsi::plate

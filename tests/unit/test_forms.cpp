// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [plate] The UFL -> FFCx -> DOLFINx chain: the plate mass form of
// forms/plate.py.in (P2 variant), assembled on a P2 triangle mesh of an L x W
// film, must give the exact moments of the areal density (P2 holds 1, x and x^2
// exactly, and FFCx integrates the degree-4 products exactly):
//   1^T M 1 = rho h L W,   x^T M 1 = rho h L^2 W / 2,   x^T M x = rho h L^3 W
//   / 3.
#include "hermite_beam.h"
#include "plate_P2.h"

#include <Eigen/Dense>
#include <algorithm>
#include <dolfinx.h>
#include <dolfinx/fem/petsc.h>
#include <gtest/gtest.h>
#include <xtensor/xview.hpp>

using namespace dolfinx;
using T = PetscScalar;

TEST(PlateForms, MassFormHasExactMoments)
{
  const double L = 5e-3, W = 1e-3, rho_h = 1000.0 * 50e-6;
  auto mesh = std::make_shared<mesh::Mesh>(
      mesh::create_rectangle(MPI_COMM_WORLD, {{{0.0, 0.0}, {L, W}}}, {10, 4},
                             mesh::CellType::triangle, mesh::GhostMode::none));
  auto V = std::make_shared<fem::FunctionSpace>(
      fem::create_functionspace(functionspace_form_plate_P2_m, "w", mesh));
  auto c = std::make_shared<fem::Constant<T>>(rho_h);
  auto M
      = fem::create_form<T>(*form_plate_P2_m, {V, V}, {}, {{"rho_h", c}}, {});

  la::petsc::Matrix A(fem::petsc::create_matrix(M), false);
  MatZeroEntries(A.mat());
  fem::assemble_matrix(la::petsc::Matrix::set_block_fn(A.mat(), ADD_VALUES), M,
                       {});
  MatAssemblyBegin(A.mat(), MAT_FINAL_ASSEMBLY);
  MatAssemblyEnd(A.mat(), MAT_FINAL_ASSEMBLY);

  fem::Function<T> one(V), x(V);
  one.interpolate([](auto&& p) -> xt::xarray<T>
                  { return xt::ones_like(xt::row(p, 0)); });
  x.interpolate([](auto&& p) -> xt::xarray<T> { return xt::row(p, 0); });
  la::petsc::Vector v1(la::petsc::create_vector_wrap(*one.x()), false);
  la::petsc::Vector vx(la::petsc::create_vector_wrap(*x.x()), false);
  Vec y;
  VecDuplicate(v1.vec(), &y);

  auto quad = [&](Vec a, Vec b)
  {
    MatMult(A.mat(), b, y);
    T r = 0;
    VecDot(a, y, &r);
    return r;
  };
  EXPECT_NEAR(quad(v1.vec(), v1.vec()) / (rho_h * L * W), 1.0, 1e-13);
  EXPECT_NEAR(quad(vx.vec(), v1.vec()) / (rho_h * L * L * W / 2), 1.0, 1e-13);
  EXPECT_NEAR(quad(vx.vec(), vx.vec()) / (rho_h * L * L * L * W / 3), 1.0,
              1e-13);
  VecDestroy(&y);
}

// Why Basix's Hermite element is not the plate element: DOLFINx 0.5.2 never
// maps its derivative degrees of freedom from the reference cell to the
// physical one. A cantilever beam (EI = rho A = L = 1, clamped at x = 0) on
// cubic Hermite elements: on a uniform mesh (every cell of the same length,
// consistently oriented) the reference and physical derivatives differ by
// one common factor that the eigenproblem absorbs, and omega_1 is right; on
// a graded mesh it is not. If a DOLFINx upgrade maps the dofs, the graded
// case turns right and this test fails: then Hermite can be reconsidered.
namespace
{
double hermite_beam_omega1(bool graded)
{
  const int n = 8;
  auto mesh = std::make_shared<mesh::Mesh>(mesh::create_interval(
      MPI_COMM_SELF, n, {0.0, 1.0}, mesh::GhostMode::none));
  if (graded)
    for (std::size_t i = 0; i < mesh->geometry().x().size(); i += 3)
    {
      double& x = mesh->geometry().x()[i];
      x = x * x; // cells from 1/64 to 15/64 long
    }
  auto V = std::make_shared<fem::FunctionSpace>(
      fem::create_functionspace(functionspace_form_hermite_beam_a, "u", mesh));
  const std::map<std::string, std::shared_ptr<const fem::Constant<T>>> c
      = {{"EI", std::make_shared<fem::Constant<T>>(1.0)},
         {"rho_a", std::make_shared<fem::Constant<T>>(1.0)}};
  auto dense = [&](const ufcx_form* f)
  {
    auto form = fem::create_form<T>(*f, {V, V}, {}, c, {});
    la::petsc::Matrix A(fem::petsc::create_matrix(form), false);
    MatZeroEntries(A.mat());
    fem::assemble_matrix(la::petsc::Matrix::set_block_fn(A.mat(), ADD_VALUES),
                         form, {});
    MatAssemblyBegin(A.mat(), MAT_FINAL_ASSEMBLY);
    MatAssemblyEnd(A.mat(), MAT_FINAL_ASSEMBLY);
    PetscInt m;
    MatGetSize(A.mat(), &m, nullptr);
    Eigen::MatrixXd d(m, m);
    for (PetscInt i = 0; i < m; ++i)
      for (PetscInt j = 0; j < m; ++j)
        MatGetValue(A.mat(), i, j, &d(i, j));
    return d;
  };
  const Eigen::MatrixXd K = dense(form_hermite_beam_a),
                        M = dense(form_hermite_beam_m);
  // the clamp: both dofs (value, slope) of the vertex at x = 0, removed
  const auto clamp
      = mesh::locate_entities_boundary(*mesh, 0,
                                       [](auto&& x) -> xt::xtensor<bool, 1> {
                                         return xt::abs(xt::row(x, 0)) < 1e-12;
                                       });
  const auto fixed = fem::locate_dofs_topological(*V, 0, clamp);
  std::vector<int> keep;
  for (int i = 0; i < K.rows(); ++i)
    if (std::find(fixed.begin(), fixed.end(), i) == fixed.end())
      keep.push_back(i);
  Eigen::MatrixXd k(keep.size(), keep.size()), m(keep.size(), keep.size());
  for (std::size_t i = 0; i < keep.size(); ++i)
    for (std::size_t j = 0; j < keep.size(); ++j)
    {
      k(i, j) = K(keep[i], keep[j]);
      m(i, j) = M(keep[i], keep[j]);
    }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(k, m);
  return std::sqrt(eig.eigenvalues()(0));
}
} // namespace

TEST(PlateForms, BasixHermiteIsWrongOffAUniformMesh)
{
  // omega_1 = (beta_1 L)^2 sqrt(EI / (rho A L^4)), beta_1 L = 1.8751041
  // (tests/data/cantilever_beam_eigenvalues.csv)
  const double exact = 1.875104068711961 * 1.875104068711961;
  const double uniform = hermite_beam_omega1(false),
               graded = hermite_beam_omega1(true);
  std::printf("Basix Hermite beam, omega_1 / exact: uniform mesh %.6f, "
              "graded mesh %.6f\n",
              uniform / exact, graded / exact);
  EXPECT_NEAR(uniform / exact, 1.0, 1e-4);
  EXPECT_GT(std::abs(graded / exact - 1.0), 0.1);
}

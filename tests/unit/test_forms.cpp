// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [plate] The UFL -> FFCx -> DOLFINx chain: the plate mass form of
// forms/plate.py, assembled on a P2 triangle mesh of an L x W film, must give
// the exact moments of the areal density (P2 holds 1, x and x^2 exactly, and
// FFCx integrates the degree-4 products exactly):
//   1^T M 1 = rho h L W,   x^T M 1 = rho h L^2 W / 2,   x^T M x = rho h L^3 W
//   / 3.
#include "plate.h"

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
      fem::create_functionspace(functionspace_form_plate_M, "w", mesh));
  auto c = std::make_shared<fem::Constant<T>>(rho_h);
  auto M = fem::create_form<T>(*form_plate_M, {V, V}, {}, {{"rho_h", c}}, {});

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

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Dense>
#include <vector>

/// 4 x 4 block-tridiagonal line solves of the AF-ADI sweeps (docs/theory.md
/// Eqs. F19-F21).
namespace lcefsi::fluid::impl
{

using Block = Eigen::Matrix4d;

/// @brief Block Thomas algorithm for a_t x_{t-1} + b_t x_t + c_t x_{t+1} =
/// r_t (a_0 and c_{n-1} ignored), for any number of right-hand-side columns.
/// b and c are overwritten; r holds the solution on return.
template <typename Rhs>
void block_thomas(const std::vector<Block>& a, std::vector<Block>& b,
                  std::vector<Block>& c, std::vector<Rhs>& r, std::size_t n)
{
  // Closed-form 4 x 4 inverses (Eigen's cofactor kernel): the blocks carry
  // the pseudo-time diagonal V / dtau and are well conditioned; a pivoted
  // LU per block cost 3x more (profile in docs/flow_solver.md, "Throughput
  // and where the time goes").
  Block inv = b[0].inverse();
  c[0] = inv * c[0];
  r[0] = inv * r[0];
  for (std::size_t t = 1; t < n; ++t)
  {
    inv = (b[t] - a[t] * c[t - 1]).inverse();
    c[t] = inv * c[t];
    r[t] = inv * Rhs(r[t] - a[t] * r[t - 1]);
  }
  for (std::size_t t = n - 1; t-- > 0;)
    r[t] -= c[t] * r[t + 1];
}

/// @brief Periodic (cyclic) block-tridiagonal solve: row 0 couples to
/// x_{n-1} through a_0 and row n-1 to x_0 through c_{n-1}. Bordered
/// elimination (docs/theory.md Eq. F21): x_i = y_i + Z_i x_{n-1} with
/// T y = r and T Z = -(a_0 e_0 + c_{n-2} e_{n-2}) on the open line 0 .. n-2.
/// @pre n >= 2. b and c are overwritten; r holds the solution on return.
inline void cyclic_block_thomas(const std::vector<Block>& a,
                                std::vector<Block>& b, std::vector<Block>& c,
                                std::vector<Eigen::Vector4d>& r)
{
  const std::size_t n = b.size();
  using Rhs = Eigen::Matrix<double, 4, 5>; // column 0: y, columns 1-4: Z
  std::vector<Rhs> yz(n - 1, Rhs::Zero());
  for (std::size_t t = 0; t + 1 < n; ++t)
    yz[t].col(0) = r[t];
  yz[0].rightCols<4>() -= a[0];
  yz[n - 2].rightCols<4>() -= c[n - 2];
  const Block a_last = a[n - 1], b_last = b[n - 1], c_last = c[n - 1];
  const Eigen::Vector4d r_last = r[n - 1];
  std::vector<Block> cc(c.begin(), c.end() - 1);
  cc.back().setZero(); // c_{n-2} moved to the right-hand side
  std::vector<Block> bb(b.begin(), b.end() - 1);
  block_thomas(a, bb, cc, yz, n - 1);
  const Block z0 = yz[0].rightCols<4>(), zl = yz[n - 2].rightCols<4>();
  const Eigen::Vector4d y0 = yz[0].col(0), yl = yz[n - 2].col(0);
  const Eigen::Vector4d xl = (b_last + a_last * zl + c_last * z0)
                                 .partialPivLu()
                                 .solve(r_last - a_last * yl - c_last * y0);
  for (std::size_t t = 0; t + 1 < n; ++t)
    r[t] = yz[t].col(0) + yz[t].rightCols<4>() * xl;
  r[n - 1] = xl;
}

} // namespace lcefsi::fluid::impl

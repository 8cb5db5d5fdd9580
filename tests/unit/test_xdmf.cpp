// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [io] The XDMF/HDF5 flow field: what is written reads back unchanged, and
// the XDMF names the grid's node dimensions.
#include "fluid/Grid.h"
#include "fluid/generators.h"
#include "io/xdmf.h"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sstream>
#include <unistd.h>

using namespace lcefsi;

namespace
{
std::vector<double> read(hid_t file, const char* name, std::size_t n)
{
  std::vector<double> v(n, -1.0);
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  EXPECT_GE(set, 0) << name;
  EXPECT_GE(
      H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()),
      0);
  H5Dclose(set);
  return v;
}
} // namespace

TEST(IoXdmf, FieldRoundTrip)
{
  fluid::BoxGridParameters g;
  g.cells = {3, 2, 4};
  g.length = {1.0, 2.0, 3.0};
  const fluid::Grid grid(MPI_COMM_SELF, g.cells, {false, false, false},
                         fluid::box_nodes(g));
  std::vector<double> cells(4 * grid.size());
  for (std::size_t i = 0; i < cells.size(); ++i)
    cells[i] = 0.5 * i - 3.0;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const auto dir = std::filesystem::temp_directory_path()
                   / fmt::format("lcefsi_xdmf_{}_{}", ::getpid(), rank);
  std::filesystem::create_directories(dir);
  io::write_xdmf(dir, "f", grid, cells);

  const hid_t file
      = H5Fopen((dir / "f.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const auto p = read(file, "/p", 24), u = read(file, "/u", 72),
             x = read(file, "/geometry", 3 * 4 * 3 * 5);
  H5Fclose(file);
  for (std::size_t c = 0; c < 24; ++c)
  {
    EXPECT_EQ(p[c], cells[4 * c]);
    for (int q = 0; q < 3; ++q)
      EXPECT_EQ(u[3 * c + q], cells[4 * c + 1 + q]);
  }
  // last node is the far corner of the box
  EXPECT_DOUBLE_EQ(x[x.size() - 3], 1.0);
  EXPECT_DOUBLE_EQ(x[x.size() - 2], 2.0);
  EXPECT_DOUBLE_EQ(x[x.size() - 1], 3.0);
  std::ifstream in(dir / "f.xdmf");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("Dimensions=\"5 3 4\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

// The vorticity of a linear velocity field u = A x is exact on any grid,
// skewed or not: the index-space differences of u are A times those of the
// cell centres, so the chain rule returns A. curl(A x) = (A32 - A23, A13 -
// A31, A21 - A12); in a 2-D span (one cell along y) the y-derivatives
// drop out, so a field that varies in x and z alone keeps its vorticity.
TEST(IoXdmf, VorticityOfALinearFieldIsExact)
{
  for (const bool span : {false, true})
  {
    const std::array<std::int64_t, 3> n{6, span ? 1 : 5, 7};
    std::vector<double> nodes;
    for (std::int64_t k = 0; k <= n[2]; ++k)
      for (std::int64_t j = 0; j <= n[1]; ++j)
        for (std::int64_t i = 0; i <= n[0]; ++i)
        {
          // a smooth, skewed, non-uniform map of the unit cube
          const double a = double(i) / n[0], b = double(j) / n[1],
                       c = double(k) / n[2];
          nodes.push_back(a + 0.1 * std::sin(3.0 * c) + 0.2 * a * a);
          nodes.push_back(0.5 * b + (span ? 0.0 : 0.05 * a * c));
          nodes.push_back(c + 0.15 * std::sin(2.0 * a) + 0.1 * c * c);
        }
    const double A[3][3] = {{0.3, span ? 0.0 : -1.2, 2.0},
                            {span ? 0.0 : 0.7, -0.4, span ? 0.0 : 1.1},
                            {-0.5, span ? 0.0 : 0.9, 0.1}};
    std::vector<double> cells;
    for (std::int64_t k = 0; k < n[2]; ++k)
      for (std::int64_t j = 0; j < n[1]; ++j)
        for (std::int64_t i = 0; i < n[0]; ++i)
        {
          double x[3] = {0, 0, 0};
          for (int c = 0; c < 8; ++c)
          {
            const std::int64_t ii = i + (c & 1), jj = j + ((c >> 1) & 1),
                               kk = k + (c >> 2);
            const double* p
                = &nodes[3 * (ii + (n[0] + 1) * (jj + (n[1] + 1) * kk))];
            for (int q = 0; q < 3; ++q)
              x[q] += 0.125 * p[q];
          }
          cells.push_back(0.0);
          for (int m = 0; m < 3; ++m)
            cells.push_back(A[m][0] * x[0] + A[m][1] * x[1] + A[m][2] * x[2]);
        }
    const auto w = io::cell_vorticity(n, nodes, cells);
    const double expect[3]
        = {A[2][1] - A[1][2], A[0][2] - A[2][0], A[1][0] - A[0][1]};
    for (std::size_t c = 0; c < w.size() / 3; ++c)
      for (int q = 0; q < 3; ++q)
        ASSERT_NEAR(w[3 * c + q], expect[q], 1e-12)
            << "cell " << c << " component " << q << (span ? " (span)" : "");
  }
}

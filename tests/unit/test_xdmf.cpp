// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// [io] The XDMF/HDF5 flow field: what is written reads back unchanged, and
// the XDMF names the grid's node dimensions.
#include "fluid/Grid.h"
#include "fluid/generators.h"
#include "io/xdmf.h"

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

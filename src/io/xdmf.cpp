// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "io/xdmf.h"
#include "common/error.h"

#include <fmt/format.h>
#include <fmt/os.h>
#include <hdf5.h>

namespace lcefsi::io
{
namespace
{
void write_dataset(hid_t file, const char* name, const std::vector<double>& v,
                   std::vector<hsize_t> dims)
{
  const hid_t space
      = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t set = H5Dcreate2(file, name, H5T_NATIVE_DOUBLE, space,
                               H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  LCEFSI_CHECK(set >= 0, "HDF5: cannot create dataset {}", name);
  const herr_t err = H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL,
                              H5P_DEFAULT, v.data());
  H5Dclose(set);
  H5Sclose(space);
  LCEFSI_CHECK(err >= 0, "HDF5: cannot write dataset {}", name);
}
} // namespace

void write_xdmf(const std::filesystem::path& dir, const std::string& name,
                const fluid::Grid& grid, const std::vector<double>& cells)
{
  const auto& n = grid.n_cells();
  const std::size_t nc = static_cast<std::size_t>(grid.size());
  LCEFSI_CHECK(cells.size() == 4 * nc, "write_xdmf: {} values for {} cells",
               cells.size(), nc);
  std::vector<double> xyz;
  xyz.reserve(3 * (n[0] + 1) * (n[1] + 1) * (n[2] + 1));
  for (std::int64_t k = 0; k <= n[2]; ++k)
    for (std::int64_t j = 0; j <= n[1]; ++j)
      for (std::int64_t i = 0; i <= n[0]; ++i)
        for (double c : grid.node(i, j, k))
          xyz.push_back(c);
  std::vector<double> p(nc), u(3 * nc);
  for (std::size_t c = 0; c < nc; ++c)
  {
    p[c] = cells[4 * c];
    for (int q = 0; q < 3; ++q)
      u[3 * c + q] = cells[4 * c + 1 + q];
  }
  const auto h5 = (dir / (name + ".h5")).string();
  const hid_t file
      = H5Fcreate(h5.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  LCEFSI_CHECK(file >= 0, "HDF5: cannot create {}", h5);
  const hsize_t nn = xyz.size() / 3;
  write_dataset(file, "/geometry", xyz, {nn, 3});
  write_dataset(file, "/p", p, {nc});
  write_dataset(file, "/u", u, {nc, 3});
  H5Fclose(file);

  auto x = fmt::output_file((dir / (name + ".xdmf")).string());
  const std::string h5name = name + ".h5";
  x.print(R"(<?xml version="1.0"?>
<Xdmf Version="3.0">
  <Domain>
    <Grid Name="fluid" GridType="Uniform">
      <Topology TopologyType="3DSMesh" Dimensions="{0} {1} {2}"/>
      <Geometry GeometryType="XYZ">
        <DataItem Dimensions="{3} 3" NumberType="Float" Precision="8" Format="HDF">{4}:/geometry</DataItem>
      </Geometry>
      <Attribute Name="p [Pa]" AttributeType="Scalar" Center="Cell">
        <DataItem Dimensions="{5} {6} {7}" NumberType="Float" Precision="8" Format="HDF">{4}:/p</DataItem>
      </Attribute>
      <Attribute Name="u [m/s]" AttributeType="Vector" Center="Cell">
        <DataItem Dimensions="{5} {6} {7} 3" NumberType="Float" Precision="8" Format="HDF">{4}:/u</DataItem>
      </Attribute>
    </Grid>
  </Domain>
</Xdmf>
)",
          n[2] + 1, n[1] + 1, n[0] + 1, nn, h5name, n[2], n[1], n[0]);
}

} // namespace lcefsi::io

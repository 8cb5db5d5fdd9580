// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "io/xdmf.h"
#include "common/error.h"

#include <algorithm>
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

std::vector<double> cell_vorticity(const std::array<std::int64_t, 3>& n,
                                   const std::vector<double>& nodes,
                                   const std::vector<double>& cells)
{
  using Mat3 = std::array<std::array<double, 3>, 3>;
  const std::int64_t nc = n[0] * n[1] * n[2];
  auto node = [&](std::int64_t i, std::int64_t j, std::int64_t k)
  { return &nodes[3 * (i + (n[0] + 1) * (j + (n[1] + 1) * k))]; };
  auto cell = [&](std::int64_t i, std::int64_t j, std::int64_t k)
  { return i + n[0] * (j + n[1] * k); };
  // cell centres
  std::vector<double> xc(3 * nc, 0.0);
  for (std::int64_t k = 0; k < n[2]; ++k)
    for (std::int64_t j = 0; j < n[1]; ++j)
      for (std::int64_t i = 0; i < n[0]; ++i)
        for (int c = 0; c < 8; ++c)
        {
          const double* x = node(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2));
          for (int q = 0; q < 3; ++q)
            xc[3 * cell(i, j, k) + q] += 0.125 * x[q];
        }
  std::vector<double> w(3 * nc, 0.0);
  for (std::int64_t k = 0; k < n[2]; ++k)
    for (std::int64_t j = 0; j < n[1]; ++j)
      for (std::int64_t i = 0; i < n[0]; ++i)
      {
        const std::array<std::int64_t, 3> c{i, j, k};
        // J[q][d] = dx_q / dxi_d, G[m][d] = du_m / dxi_d
        Mat3 jac{}, g{};
        for (int d = 0; d < 3; ++d)
        {
          if (n[d] == 1)
          {
            // a span of one cell: the node spacing along it, no change
            const double* a = node(i, j, k);
            std::array<std::int64_t, 3> e = c;
            e[d] += 1;
            const double* b = node(e[0], e[1], e[2]);
            for (int q = 0; q < 3; ++q)
              jac[q][d] = b[q] - a[q];
            continue;
          }
          std::array<std::int64_t, 3> lo = c, hi = c;
          lo[d] = std::max<std::int64_t>(c[d] - 1, 0);
          hi[d] = std::min<std::int64_t>(c[d] + 1, n[d] - 1);
          const std::int64_t a = cell(lo[0], lo[1], lo[2]),
                             b = cell(hi[0], hi[1], hi[2]);
          const double steps = double(hi[d] - lo[d]);
          for (int q = 0; q < 3; ++q)
          {
            jac[q][d] = (xc[3 * b + q] - xc[3 * a + q]) / steps;
            g[q][d] = (cells[4 * b + 1 + q] - cells[4 * a + 1 + q]) / steps;
          }
        }
        // grad u = G J^-1
        const double det
            = jac[0][0] * (jac[1][1] * jac[2][2] - jac[1][2] * jac[2][1])
              - jac[0][1] * (jac[1][0] * jac[2][2] - jac[1][2] * jac[2][0])
              + jac[0][2] * (jac[1][0] * jac[2][1] - jac[1][1] * jac[2][0]);
        if (det == 0.0)
          continue;
        Mat3 inv{};
        for (int r = 0; r < 3; ++r)
          for (int q = 0; q < 3; ++q)
          {
            const int r1 = (q + 1) % 3, r2 = (q + 2) % 3, c1 = (r + 1) % 3,
                      c2 = (r + 2) % 3;
            inv[r][q]
                = (jac[r1][c1] * jac[r2][c2] - jac[r1][c2] * jac[r2][c1]) / det;
          }
        Mat3 grad{}; // grad[m][q] = du_m / dx_q
        for (int m = 0; m < 3; ++m)
          for (int q = 0; q < 3; ++q)
            for (int d = 0; d < 3; ++d)
              grad[m][q] += g[m][d] * inv[d][q];
        const std::int64_t id = cell(i, j, k);
        w[3 * id + 0] = grad[2][1] - grad[1][2];
        w[3 * id + 1] = grad[0][2] - grad[2][0];
        w[3 * id + 2] = grad[1][0] - grad[0][1];
      }
  return w;
}

void write_xdmf_series(const std::filesystem::path& dir,
                       const std::string& name,
                       const std::array<std::int64_t, 3>& n,
                       const std::vector<FieldSnapshot>& snapshots)
{
  const auto h5 = (dir / (name + ".h5")).string();
  const hid_t file
      = H5Fcreate(h5.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  LCEFSI_CHECK(file >= 0, "HDF5: cannot create {}", h5);
  const std::string h5name = name + ".h5";
  const hsize_t nc = static_cast<hsize_t>(n[0] * n[1] * n[2]);
  const hsize_t nn = static_cast<hsize_t>((n[0] + 1) * (n[1] + 1) * (n[2] + 1));
  std::string grids;
  for (std::size_t s = 0; s < snapshots.size(); ++s)
  {
    const lcefsi::FieldSnapshot& f = snapshots[s];
    LCEFSI_CHECK(f.cells.size() == 4 * nc && f.nodes.size() == 3 * nn,
                 "write_xdmf_series: snapshot {} holds {} cell and {} node "
                 "values for {} cells",
                 s, f.cells.size(), f.nodes.size(), nc);
    const std::string g = fmt::format("/s{}", s);
    const hid_t group
        = H5Gcreate2(file, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    LCEFSI_CHECK(group >= 0, "HDF5: cannot create group {}", g);
    H5Gclose(group);
    std::vector<double> p(nc), u(3 * nc);
    for (hsize_t c = 0; c < nc; ++c)
    {
      p[c] = f.cells[4 * c];
      for (int q = 0; q < 3; ++q)
        u[3 * c + q] = f.cells[4 * c + 1 + q];
    }
    write_dataset(file, (g + "/geometry").c_str(), f.nodes, {nn, 3});
    write_dataset(file, (g + "/p").c_str(), p, {nc});
    write_dataset(file, (g + "/u").c_str(), u, {nc, 3});
    write_dataset(file, (g + "/vorticity").c_str(),
                  cell_vorticity(n, f.nodes, f.cells), {nc, 3});
    const hsize_t fn = static_cast<hsize_t>(f.film_n[0] * f.film_n[1]);
    if (fn > 0)
    {
      write_dataset(file, (g + "/film_geometry").c_str(), f.film_xyz, {fn, 3});
      write_dataset(file, (g + "/film_w").c_str(), f.film_w, {fn});
    }
    grids += fmt::format(
        R"(      <Grid Name="s{0}" GridType="Collection" CollectionType="Spatial">
        <Time Value="{1:.12g}"/>
        <Grid Name="fluid" GridType="Uniform">
          <Topology TopologyType="3DSMesh" Dimensions="{2} {3} {4}"/>
          <Geometry GeometryType="XYZ">
            <DataItem Dimensions="{5} 3" NumberType="Float" Precision="8" Format="HDF">{6}:/s{0}/geometry</DataItem>
          </Geometry>
          <Attribute Name="p [Pa]" AttributeType="Scalar" Center="Cell">
            <DataItem Dimensions="{7} {8} {9}" NumberType="Float" Precision="8" Format="HDF">{6}:/s{0}/p</DataItem>
          </Attribute>
          <Attribute Name="u [m/s]" AttributeType="Vector" Center="Cell">
            <DataItem Dimensions="{7} {8} {9} 3" NumberType="Float" Precision="8" Format="HDF">{6}:/s{0}/u</DataItem>
          </Attribute>
          <Attribute Name="vorticity [1/s]" AttributeType="Vector" Center="Cell">
            <DataItem Dimensions="{7} {8} {9} 3" NumberType="Float" Precision="8" Format="HDF">{6}:/s{0}/vorticity</DataItem>
          </Attribute>
        </Grid>
)",
        s, f.time, n[2] + 1, n[1] + 1, n[0] + 1, nn, h5name, n[2], n[1], n[0]);
    if (fn > 0)
      grids += fmt::format(
          R"(        <Grid Name="film" GridType="Uniform">
          <Topology TopologyType="2DSMesh" Dimensions="{1} {2}"/>
          <Geometry GeometryType="XYZ">
            <DataItem Dimensions="{3} 3" NumberType="Float" Precision="8" Format="HDF">{4}:/s{0}/film_geometry</DataItem>
          </Geometry>
          <Attribute Name="w [m]" AttributeType="Scalar" Center="Node">
            <DataItem Dimensions="{1} {2}" NumberType="Float" Precision="8" Format="HDF">{4}:/s{0}/film_w</DataItem>
          </Attribute>
        </Grid>
)",
          s, f.film_n[1], f.film_n[0], fn, h5name);
    grids += "      </Grid>\n";
  }
  H5Fclose(file);
  auto x = fmt::output_file((dir / (name + ".xdmf")).string());
  x.print(R"(<?xml version="1.0"?>
<Xdmf Version="3.0">
  <Domain>
    <Grid Name="{}" GridType="Collection" CollectionType="Temporal">
{}    </Grid>
  </Domain>
</Xdmf>
)",
          name, grids);
}

} // namespace lcefsi::io

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// The only translation unit of the library that includes DOLFINx's
// assembly headers (they cost about 25 s to compile).
#include "plate/FePlate.h"
#include "common/error.h"
#include "common/petsc.h"
#include "common/solver.h"
#include "plate/modes.h"

#include "plate_P2.h"
#include "plate_P3.h"
#include "plate_Q2.h"
#include "plate_Q3.h"
#include "plate_hhj1.h"
#include "plate_hhj2.h"

#include <dolfinx.h>
#include <dolfinx/fem/petsc.h>
#include <dolfinx/geometry/utils.h>
#include <dolfinx/io/cells.h>
#include <xtensor/xview.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <numeric>

namespace lcefsi::plate
{
namespace
{
using T = PetscScalar;
namespace df = dolfinx;

/// The compiled forms of one element (all variants share their names).
struct CipForms
{
  df::mesh::CellType cell;
  int degree;
  ufcx_function_space* (*space)(const char*);
  ufcx_function_space* (*moment_space)(const char*);
  ufcx_form* a;
  ufcx_form* m;
  ufcx_form* L_moment;
  ufcx_form* L_pressure;
};

#define LCEFSI_CIP_FORMS(tag, cell, k)                                         \
  CipForms                                                                     \
  {                                                                            \
    cell, k, functionspace_form_plate_##tag##_a,                               \
        functionspace_form_plate_##tag##_L_moment, form_plate_##tag##_a,       \
        form_plate_##tag##_m, form_plate_##tag##_L_moment,                     \
        form_plate_##tag##_L_pressure                                          \
  }

CipForms cip_forms(CellShape cell, int degree)
{
  using df::mesh::CellType;
  if (cell == CellShape::Triangle)
    return degree == 2 ? LCEFSI_CIP_FORMS(P2, CellType::triangle, 2)
                       : LCEFSI_CIP_FORMS(P3, CellType::triangle, 3);
  return degree == 2 ? LCEFSI_CIP_FORMS(Q2, CellType::quadrilateral, 2)
                     : LCEFSI_CIP_FORMS(Q3, CellType::quadrilateral, 3);
}

int rank_of(MPI_Comm comm)
{
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}

/// What rank 0 knows of the film mesh, on every rank.
struct MeshFacts
{
  int quadrilateral = 0;
  std::array<double, 4> bounds{};
  std::vector<Point> tip;
};

MeshFacts share_facts(MPI_Comm comm, const FilmMesh& fm)
{
  MeshFacts f;
  std::vector<double> tip_flat;
  if (rank_of(comm) == 0)
  {
    f.quadrilateral = fm.cell == CellShape::Quadrilateral;
    f.bounds = fm.bounds();
    // nodes on the tip edge x = x_max: nine of them, evenly by their order
    // in y, sign the modes and read the tip deflection
    const double size
        = std::max(f.bounds[1] - f.bounds[0], f.bounds[3] - f.bounds[2]);
    std::vector<double> ys;
    for (std::size_t n = 0; n < fm.num_nodes(); ++n)
      if (fm.x[3 * n] >= f.bounds[1] - 1e-9 * size)
        ys.push_back(fm.x[3 * n + 1]);
    std::sort(ys.begin(), ys.end());
    const std::size_t picks = std::min<std::size_t>(9, ys.size());
    for (std::size_t i = 0; i < picks; ++i)
    {
      const std::size_t at = picks > 1 ? i * (ys.size() - 1) / (picks - 1) : 0;
      tip_flat.push_back(f.bounds[1]);
      tip_flat.push_back(ys[at]);
    }
  }
  MPI_Bcast(&f.quadrilateral, 1, MPI_INT, 0, comm);
  MPI_Bcast(f.bounds.data(), 4, MPI_DOUBLE, 0, comm);
  int n_tip = static_cast<int>(tip_flat.size());
  MPI_Bcast(&n_tip, 1, MPI_INT, 0, comm);
  tip_flat.resize(n_tip);
  MPI_Bcast(tip_flat.data(), n_tip, MPI_DOUBLE, 0, comm);
  for (int i = 0; i < n_tip; i += 2)
    f.tip.push_back({tip_flat[i], tip_flat[i + 1]});
  return f;
}

/// The DOLFINx mesh of a film mesh held on rank 0, ghosted by shared facets
/// (interior-facet integrals in parallel need the cells on both sides).
std::shared_ptr<df::mesh::Mesh> make_mesh(MPI_Comm comm, const FilmMesh& fm,
                                          bool quadrilateral)
{
  const auto cell = quadrilateral ? df::mesh::CellType::quadrilateral
                                  : df::mesh::CellType::triangle;
  const int nv = quadrilateral ? 4 : 3;
  std::vector<double> x;
  std::vector<std::int64_t> cells;
  if (rank_of(comm) == 0)
  {
    x.reserve(2 * fm.num_nodes());
    for (std::size_t n = 0; n < fm.num_nodes(); ++n)
    {
      x.push_back(fm.x[3 * n]);
      x.push_back(fm.x[3 * n + 1]);
    }
    // gmsh's node order to DOLFINx's: dolfinx[j] = gmsh[perm[j]]
    const std::vector<std::uint8_t> perm = df::io::cells::perm_gmsh(cell, nv);
    cells.resize(fm.cells.size());
    for (std::size_t c = 0; c < fm.num_cells(); ++c)
      for (int j = 0; j < nv; ++j)
        cells[c * nv + j] = fm.cells[c * nv + perm[j]];
  }
  const std::size_t n_nodes = x.size() / 2;
  auto adjacency = df::graph::regular_adjacency_list(std::move(cells), nv);
  const df::fem::CoordinateElement cmap(cell, 1);
  auto mesh = std::make_shared<df::mesh::Mesh>(
      df::mesh::create_mesh(comm, adjacency, cmap, x, {n_nodes, 2},
                            df::mesh::GhostMode::shared_facet));
  mesh->topology_mutable().create_entities(1);
  mesh->topology_mutable().create_connectivity(1, 2);
  return mesh;
}

/// Boundary facets on x = 0 (local indices, sorted).
std::vector<std::int32_t> clamp_facets(const df::mesh::Mesh& mesh,
                                       double tolerance)
{
  return df::mesh::locate_entities_boundary(
      mesh, 1,
      [tolerance](auto&& x) -> xt::xtensor<bool, 1>
      { return xt::abs(xt::row(x, 0)) <= tolerance; });
}

/// Boundary facets off the clamp (free edges). A marker of "not on x = 0"
/// would miss the free facets that touch the clamp's end points (a facet is
/// taken only if all its vertices pass), hence the complement.
std::vector<std::int32_t> free_facets(const df::mesh::Mesh& mesh,
                                      const std::vector<std::int32_t>& clamp)
{
  const auto all = df::mesh::locate_entities_boundary(
      mesh, 1,
      [](auto&& x) -> xt::xtensor<bool, 1>
      { return xt::ones<bool>({x.shape(1)}); });
  std::vector<std::int32_t> out;
  std::set_difference(all.begin(), all.end(), clamp.begin(), clamp.end(),
                      std::back_inserter(out));
  return out;
}

petsc::OwnedMat
assemble(const df::fem::Form<T>& a,
         const std::vector<std::shared_ptr<const df::fem::DirichletBC<T>>>& bcs,
         T diagonal)
{
  petsc::OwnedMat A(df::fem::petsc::create_matrix(a));
  LCEFSI_PETSC_CHECK(MatZeroEntries(A));
  df::fem::assemble_matrix(df::la::petsc::Matrix::set_block_fn(A, ADD_VALUES),
                           a, bcs);
  LCEFSI_PETSC_CHECK(MatAssemblyBegin(A, MAT_FLUSH_ASSEMBLY));
  LCEFSI_PETSC_CHECK(MatAssemblyEnd(A, MAT_FLUSH_ASSEMBLY));
  df::fem::set_diagonal<T>(df::la::petsc::Matrix::set_fn(A, INSERT_VALUES),
                           *a.function_spaces()[0], bcs, diagonal);
  LCEFSI_PETSC_CHECK(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
  LCEFSI_PETSC_CHECK(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  return A;
}

} // namespace

// ---------------------------------------------------------------------------
struct FePlate::Impl
{
  MPI_Comm comm;
  PlateGeometry geometry;
  FePlateOptions options;
  std::string source;
  CipForms forms;
  MeshFacts facts;
  std::shared_ptr<df::mesh::Mesh> mesh;
  std::shared_ptr<df::fem::FunctionSpace> V, Qspace;
  std::shared_ptr<df::fem::Constant<T>> D, nu, alpha, rho_h;
  std::shared_ptr<df::fem::Function<T>> m_ph, p, unit, work;
  std::shared_ptr<df::mesh::MeshTags<int>> tags;
  std::shared_ptr<df::fem::DirichletBC<T>> bc;
  std::shared_ptr<df::fem::Form<T>> a, m, L_moment, L_pressure;
  petsc::OwnedMat K, M, Q;
  std::unique_ptr<df::geometry::BoundingBoxTree> tree;

  std::shared_ptr<df::fem::Form<T>> form(const ufcx_form* f, int arity) const
  {
    const std::vector<std::shared_ptr<const df::fem::FunctionSpace>> spaces(
        arity, V);
    const std::map<std::string, std::shared_ptr<const df::fem::Function<T>>>
        coefficients = {{"m_ph", m_ph}, {"p", p}};
    const std::map<std::string, std::shared_ptr<const df::fem::Constant<T>>>
        constants = {{"D", D}, {"nu", nu}, {"alpha", alpha}, {"rho_h", rho_h}};
    return std::make_shared<df::fem::Form<T>>(df::fem::create_form<T>(
        *f, spaces, coefficients, constants,
        {{df::fem::IntegralType::exterior_facet, tags.get()}}, mesh));
  }

  std::int32_t owned() const { return V->dofmap()->index_map->size_local(); }

  /// b = L assembled, the clamp rows zero, copied into f
  void load(const df::fem::Form<T>& L, Vec f) const
  {
    df::la::Vector<T> b(V->dofmap()->index_map, 1);
    b.set(0.0);
    df::fem::assemble_vector(b.mutable_array(), L);
    b.scatter_rev(std::plus<T>());
    df::fem::set_bc(b.mutable_array(), {bc});
    PetscScalar* out;
    LCEFSI_PETSC_CHECK(VecGetArray(f, &out));
    std::copy_n(b.array().begin(), owned(), out);
    LCEFSI_PETSC_CHECK(VecRestoreArray(f, &out));
  }

  /// For each point, the owned cell of the lowest rank holding it (-1 on
  /// the other ranks); throws naming the first point no rank holds.
  std::vector<std::int32_t> locate(std::span<const Point> points) const
  {
    const std::size_t n = points.size();
    std::vector<double> x(3 * n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
    {
      x[3 * i] = points[i][0];
      x[3 * i + 1] = points[i][1];
    }
    std::vector<std::int32_t> cell(n, -1);
    if (n == 0)
      return cell;
    const auto candidates = df::geometry::compute_collisions(*tree, x);
    const auto colliding
        = df::geometry::compute_colliding_cells(*mesh, candidates, x);
    const int me = rank_of(comm);
    std::vector<int> holder(n, INT_MAX), lowest(n);
    for (std::size_t i = 0; i < n; ++i)
      if (colliding.num_links(i) > 0)
      {
        holder[i] = me;
        cell[i] = colliding.links(i)[0];
      }
    MPI_Allreduce(holder.data(), lowest.data(), static_cast<int>(n), MPI_INT,
                  MPI_MIN, comm);
    for (std::size_t i = 0; i < n; ++i)
    {
      LCEFSI_CHECK(lowest[i] != INT_MAX,
                   "FE plate ({}): point ({}, {}) m is outside the film",
                   source, points[i][0], points[i][1]);
      if (lowest[i] != me)
        cell[i] = -1;
    }
    return cell;
  }
};

FePlate::FePlate(MPI_Comm comm, const PlateGeometry& g, const FilmMesh& fm,
                 FePlateOptions o, const std::string& source)
    : _impl(std::make_unique<Impl>())
{
  auto& I = *_impl;
  I.comm = comm;
  I.geometry = g;
  I.options = o;
  I.source = source;
  LCEFSI_CHECK(o.degree == 2 || o.degree == 3,
               "{}: plate.degree = {}; allowed: 2 or 3 (the C0 interior "
               "penalty method needs a degree >= 2; P3 has the cubic "
               "splines' degree)",
               source, o.degree);
  LCEFSI_CHECK(std::isfinite(o.penalty) && o.penalty >= 0.0,
               "{}: plate.penalty = {}; allowed: a number > 0, or 0 for the "
               "default 8 (degree - 1)",
               source, o.penalty);
  if (o.penalty == 0.0)
    o.penalty = FePlateOptions::default_penalty(o.degree);
  LCEFSI_CHECK(g.thickness > 0.0 && g.density > 0.0 && g.youngs_modulus > 0.0
                   && g.poisson_ratio > -1.0 && g.poisson_ratio < 0.5,
               "{}: film thickness {} m, density {} kg/m^3, Young's modulus "
               "{} Pa, Poisson ratio {}; allowed: positive, and -1 < nu < 0.5",
               source, g.thickness, g.density, g.youngs_modulus,
               g.poisson_ratio);
  I.facts = share_facts(comm, fm);
  const auto& b = I.facts.bounds;
  const double size = std::max(b[1] - b[0], b[3] - b[2]);
  const double tol = 1e-9 * size;
  LCEFSI_CHECK(b[0] >= -tol,
               "{}: the film reaches x = {} m; allowed: a film on x >= 0, "
               "clamped along x = 0",
               source, b[0]);
  I.mesh = make_mesh(comm, fm, I.facts.quadrilateral != 0);
  const auto clamp = clamp_facets(*I.mesh, tol);
  const std::int64_t n_local = static_cast<std::int64_t>(clamp.size());
  std::int64_t n_clamp = 0;
  MPI_Allreduce(&n_local, &n_clamp, 1, MPI_INT64_T, MPI_SUM, comm);
  LCEFSI_CHECK(n_clamp > 0,
               "{}: the mesh has no edge on x = 0 to clamp (its x runs from "
               "{} to {} m); allowed: a film mesh with a boundary edge on "
               "x = 0",
               source, b[0], b[1]);

  I.forms = cip_forms(I.facts.quadrilateral ? CellShape::Quadrilateral
                                            : CellShape::Triangle,
                      o.degree);
  I.V = std::make_shared<df::fem::FunctionSpace>(
      df::fem::create_functionspace(I.forms.space, "w", I.mesh));
  I.Qspace = std::make_shared<df::fem::FunctionSpace>(
      df::fem::create_functionspace(I.forms.moment_space, "m_ph", I.mesh));
  I.D = std::make_shared<df::fem::Constant<T>>(flexural_rigidity());
  I.nu = std::make_shared<df::fem::Constant<T>>(g.poisson_ratio);
  I.alpha = std::make_shared<df::fem::Constant<T>>(o.penalty);
  I.rho_h = std::make_shared<df::fem::Constant<T>>(g.density * g.thickness);
  I.m_ph = std::make_shared<df::fem::Function<T>>(I.Qspace);
  I.p = std::make_shared<df::fem::Function<T>>(I.V);
  I.unit = std::make_shared<df::fem::Function<T>>(I.V);
  I.work = std::make_shared<df::fem::Function<T>>(I.V);
  const std::vector<int> values(clamp.size(), 1); // ds(1) of the forms
  I.tags = std::make_shared<df::mesh::MeshTags<int>>(I.mesh, 1, clamp, values);
  auto dofs = df::fem::locate_dofs_topological(*I.V, 1, clamp);
  I.bc = std::make_shared<df::fem::DirichletBC<T>>(T(0), std::move(dofs), I.V);

  I.a = I.form(I.forms.a, 2);
  I.m = I.form(I.forms.m, 2);
  I.L_moment = I.form(I.forms.L_moment, 1);
  I.L_pressure = I.form(I.forms.L_pressure, 1);
  I.K = assemble(*I.a, {I.bc}, 1.0);
  I.M = assemble(*I.m, {I.bc}, 1.0);

  // clamped rows: M_bc = the largest M_ii, K_bc = 1e3 max(K_ii / M_ii) M_bc
  {
    petsc::OwnedVec dk, dm;
    LCEFSI_PETSC_CHECK(MatCreateVecs(I.K, dk.out(), nullptr));
    LCEFSI_PETSC_CHECK(VecDuplicate(dk, dm.out()));
    LCEFSI_PETSC_CHECK(MatGetDiagonal(I.K, dk));
    LCEFSI_PETSC_CHECK(MatGetDiagonal(I.M, dm));
    const auto [bc_dofs, bc_owned] = I.bc->dof_indices();
    std::vector<std::uint8_t> is_bc(I.owned(), 0);
    for (std::int32_t i = 0; i < bc_owned; ++i)
      is_bc[bc_dofs[i]] = 1;
    double local[2] = {0.0, 0.0};
    {
      const petsc::VecArrayRead k(dk), mm(dm);
      for (std::int32_t i = 0; i < I.owned(); ++i)
        if (!is_bc[i])
        {
          local[0] = std::max(local[0], k[i] / mm[i]);
          local[1] = std::max(local[1], mm[i]);
        }
    }
    double global[2];
    MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MAX, comm);
    const double m_bc = global[1], k_bc = 1e3 * global[0] * m_bc;
    const PetscInt first = I.V->dofmap()->index_map->local_range()[0];
    for (std::int32_t i = 0; i < bc_owned; ++i)
    {
      const PetscInt row = first + bc_dofs[i];
      LCEFSI_PETSC_CHECK(MatSetValue(I.K, row, row, k_bc, INSERT_VALUES));
      LCEFSI_PETSC_CHECK(MatSetValue(I.M, row, row, m_bc, INSERT_VALUES));
    }
    for (Mat A : {I.K.get(), I.M.get()})
    {
      LCEFSI_PETSC_CHECK(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
      LCEFSI_PETSC_CHECK(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
    }
  }
  if (g.damping > 0.0)
  {
    LCEFSI_PETSC_CHECK(MatDuplicate(I.K, MAT_COPY_VALUES, I.Q.out()));
    LCEFSI_PETSC_CHECK(MatScale(I.Q, g.damping));
  }
  const int tdim = I.mesh->topology().dim();
  std::vector<std::int32_t> cells(
      I.mesh->topology().index_map(tdim)->size_local());
  std::iota(cells.begin(), cells.end(), 0);
  I.tree = std::make_unique<df::geometry::BoundingBoxTree>(*I.mesh, tdim, cells,
                                                           1e-12 * size);
}

FePlate::~FePlate() = default;

MPI_Comm FePlate::comm() const
{
  return _impl->comm;
}

std::int64_t FePlate::size() const
{
  return _impl->V->dofmap()->index_map->size_global();
}

Mat FePlate::mass() const
{
  return _impl->M;
}
Mat FePlate::stiffness() const
{
  return _impl->K;
}
Mat FePlate::damping() const
{
  return _impl->Q;
}

petsc::OwnedVec FePlate::create_vector() const
{
  petsc::OwnedVec v;
  LCEFSI_PETSC_CHECK(MatCreateVecs(_impl->K, v.out(), nullptr));
  LCEFSI_PETSC_CHECK(VecSet(v, 0.0));
  return v;
}

void FePlate::photo_moment_load(std::array<double, 3> moment, Vec f) const
{
  auto values = _impl->m_ph->x()->mutable_array();
  for (std::size_t i = 0; i + 2 < values.size(); i += 3)
  {
    values[i] = moment[0];
    values[i + 1] = moment[1];
    values[i + 2] = moment[2];
  }
  _impl->load(*_impl->L_moment, f);
}

void FePlate::pressure_load(const std::function<double(Point)>& pressure,
                            Vec f) const
{
  _impl->p->interpolate(
      [&pressure](auto&& x) -> xt::xarray<T>
      {
        xt::xarray<T> v = xt::zeros<T>({x.shape(1)});
        for (std::size_t i = 0; i < x.shape(1); ++i)
          v(i) = pressure({x(0, i), x(1, i)});
        return v;
      });
  _impl->load(*_impl->L_pressure, f);
}

petsc::OwnedMat FePlate::evaluation_matrix(std::span<const Point> points) const
{
  auto& I = *_impl;
  const std::vector<std::int32_t> cell = I.locate(points);
  petsc::OwnedMat h;
  LCEFSI_PETSC_CHECK(MatCreate(I.comm, h.out()));
  LCEFSI_PETSC_CHECK(MatSetSizes(h, PETSC_DECIDE, I.owned(),
                                 static_cast<PetscInt>(points.size()), size()));
  LCEFSI_PETSC_CHECK(MatSetType(h, MATAIJ));
  const PetscInt per_cell = I.V->dofmap()->cell_dofs(0).size();
  LCEFSI_PETSC_CHECK(MatSeqAIJSetPreallocation(h, per_cell, nullptr));
  LCEFSI_PETSC_CHECK(
      MatMPIAIJSetPreallocation(h, per_cell, nullptr, per_cell, nullptr));
  // w(p) = sum_j phi_j(p) w_j over the cell's dofs: phi_j(p) by evaluating
  // the unit coefficient vector of each dof (DOLFINx's own pull-back and
  // dof transformations)
  auto u = I.unit->x()->mutable_array();
  const auto map = I.V->dofmap()->index_map;
  // the clamped dofs' columns stay zero: H w is unchanged for any clamped w,
  // and H^T F is a load vector with the clamp rows zero, as the others
  std::vector<std::uint8_t> clamped(u.size(), 0);
  for (const std::int32_t d : I.bc->dof_indices().first)
    clamped[d] = 1;
  std::vector<std::int64_t> columns;
  std::vector<PetscScalar> row_values;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (cell[i] < 0)
      continue;
    const std::array<double, 3> x = {points[i][0], points[i][1], 0.0};
    const auto dofs = I.V->dofmap()->cell_dofs(cell[i]);
    columns.resize(dofs.size());
    map->local_to_global(dofs, columns);
    row_values.assign(dofs.size(), 0.0);
    for (std::size_t j = 0; j < dofs.size(); ++j)
    {
      if (clamped[dofs[j]])
        continue;
      u[dofs[j]] = 1.0;
      T value = 0.0;
      I.unit->eval(x, {1, 3}, std::span(&cell[i], 1), std::span(&value, 1),
                   {1, 1});
      u[dofs[j]] = 0.0;
      row_values[j] = value;
    }
    const PetscInt row = static_cast<PetscInt>(i);
    std::vector<PetscInt> cols(columns.begin(), columns.end());
    LCEFSI_PETSC_CHECK(
        MatSetValues(h, 1, &row, static_cast<PetscInt>(cols.size()),
                     cols.data(), row_values.data(), INSERT_VALUES));
  }
  LCEFSI_PETSC_CHECK(MatAssemblyBegin(h, MAT_FINAL_ASSEMBLY));
  LCEFSI_PETSC_CHECK(MatAssemblyEnd(h, MAT_FINAL_ASSEMBLY));
  return h;
}

double FePlate::evaluate(Vec w, Point p) const
{
  auto& I = *_impl;
  const std::vector<std::int32_t> cell = I.locate(std::span(&p, 1));
  {
    const PetscScalar* in;
    LCEFSI_PETSC_CHECK(VecGetArrayRead(w, &in));
    auto x = I.work->x()->mutable_array();
    std::copy_n(in, I.owned(), x.begin());
    LCEFSI_PETSC_CHECK(VecRestoreArrayRead(w, &in));
    I.work->x()->scatter_fwd();
  }
  double value = 0.0, total = 0.0;
  if (cell[0] >= 0)
  {
    const std::array<double, 3> x = {p[0], p[1], 0.0};
    T v = 0.0;
    I.work->eval(x, {1, 3}, std::span(&cell[0], 1), std::span(&v, 1), {1, 1});
    value = v;
  }
  MPI_Allreduce(&value, &total, 1, MPI_DOUBLE, MPI_SUM, I.comm);
  return total;
}

std::array<double, 2> FePlate::extent() const
{
  const auto& b = _impl->facts.bounds;
  return {b[1], b[3] - b[2]};
}

std::vector<Point> FePlate::tip_points() const
{
  return _impl->facts.tip;
}

double FePlate::flexural_rigidity() const
{
  const auto& g = _impl->geometry;
  return g.youngs_modulus * g.thickness * g.thickness * g.thickness
         / (12.0 * (1.0 - g.poisson_ratio * g.poisson_ratio));
}

// ---------------------------------------------------------------------------
std::vector<double> hhj_frequencies(MPI_Comm comm, const PlateGeometry& g,
                                    const FilmMesh& fm, int degree, int n_modes)
{
  LCEFSI_CHECK(degree == 1 || degree == 2,
               "HHJ plate: degree {}; allowed: 1 or 2", degree);
  const MeshFacts facts = share_facts(comm, fm);
  LCEFSI_CHECK(!facts.quadrilateral,
               "HHJ plate: quadrilateral mesh; allowed: triangles");
  const auto& b = facts.bounds;
  const double tol = 1e-9 * std::max(b[1] - b[0], b[3] - b[2]);
  auto mesh = make_mesh(comm, fm, false);
  auto W
      = std::make_shared<df::fem::FunctionSpace>(df::fem::create_functionspace(
          degree == 1 ? functionspace_form_plate_hhj1_a
                      : functionspace_form_plate_hhj2_a,
          "v_0", mesh));
  auto W0 = W->sub({0}), W1 = W->sub({1});
  auto V0 = std::make_shared<df::fem::FunctionSpace>(W0->collapse().first);
  auto V1 = std::make_shared<df::fem::FunctionSpace>(W1->collapse().first);
  const auto clamp = clamp_facets(*mesh, tol);
  const auto free = free_facets(*mesh, clamp);
  // sigma_nn = 0 on the free edges, w = 0 on the clamp (Functions: DOLFINx
  // refuses a Constant on the HHJ space)
  auto zero0 = std::make_shared<df::fem::Function<T>>(V0);
  auto zero1 = std::make_shared<df::fem::Function<T>>(V1);
  auto d0 = df::fem::locate_dofs_topological({*W0, *V0}, 1, free);
  auto d1 = df::fem::locate_dofs_topological({*W1, *V1}, 1, clamp);
  const std::vector<std::shared_ptr<const df::fem::DirichletBC<T>>> bcs
      = {std::make_shared<df::fem::DirichletBC<T>>(zero0, std::move(d0), W0),
         std::make_shared<df::fem::DirichletBC<T>>(zero1, std::move(d1), W1)};
  const std::vector<int> values(clamp.size(), 1);
  const df::mesh::MeshTags<int> tags(mesh, 1, clamp, values);
  const double D = g.youngs_modulus * g.thickness * g.thickness * g.thickness
                   / (12.0 * (1.0 - g.poisson_ratio * g.poisson_ratio));
  const std::map<std::string, std::shared_ptr<const df::fem::Constant<T>>> c
      = {{"D", std::make_shared<df::fem::Constant<T>>(D)},
         {"nu", std::make_shared<df::fem::Constant<T>>(g.poisson_ratio)},
         {"rho_h",
          std::make_shared<df::fem::Constant<T>>(g.density * g.thickness)}};
  const std::map<std::string, std::shared_ptr<const df::fem::Function<T>>> none;
  const auto a = df::fem::create_form<T>(
      *(degree == 1 ? form_plate_hhj1_a : form_plate_hhj2_a), {W, W}, none, c,
      {{df::fem::IntegralType::exterior_facet, &tags}});
  const auto m = df::fem::create_form<T>(
      *(degree == 1 ? form_plate_hhj1_m : form_plate_hhj2_m), {W, W}, none, c,
      {});
  const petsc::OwnedMat K = assemble(a, bcs, 1.0), M = assemble(m, bcs, 0.0);
  const std::vector<double> lambda = lowest_eigenvalues(K, M, n_modes, true);
  std::vector<double> omega;
  for (std::size_t i = 0; i < lambda.size(); ++i)
    omega.push_back(angular_frequency(lambda[i], static_cast<int>(i),
                                      "HHJ plate frequencies"));
  return omega;
}

} // namespace lcefsi::plate

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "driver/run.h"
#include "common/Runtime.h"
#include "common/Timer.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "common/log.h"
#include "common/petsc.h"
#include "common/rank0.h"
#include "common/signal.h"
#include "common/solver.h"
#include "driver/checkpoint_state.h"
#include "driver/participants.h"
#include "driver/shared.h"
#include "fluid/FluidSolver.h"
#include "fluid/generators.h"
#include "photo/photostrain.h"
#include "plate/FePlate.h"
#include "plate/SplinePlate.h"
#include "plate/film_mesh.h"
#include "plate/modes.h"
#include "time/Newmark.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace lcefsi::driver
{
using namespace lcefsi::scene;
double dot(Vec a, Vec b)
{
  PetscScalar s;
  LCEFSI_PETSC_CHECK(VecDot(a, b, &s));
  return s;
}

std::array<double, 3> full_light_moment(const Scene& s)
{
  const auto& f = s.film;
  const auto& l = s.light;
  const auto m0 = photo::profile_moments(f.thickness, l.absorption_depth,
                                         l.surface_strain);
  return photo::resultants({f.youngs_modulus, f.poisson_ratio}, m0,
                           l.polarization_angle)
      .moment;
}

std::unique_ptr<mesh_motion::MeshMover>
make_mover(const Scene& s, const FluidSetup& setup,
           const mesh_motion::MovingSurface& surface)
{
  if (s.effects.mesh_motion != MeshMotion::Asmrm)
    return mesh_motion::make_algebraic_mover(setup.nodes, setup.cells,
                                             setup.periodic, surface);
  mesh_motion::AsmrmParameters ap;
  ap.tolerance = s.mesh_motion.tolerance;
  ap.max_iterations = s.mesh_motion.max_iterations;
  ap.wall_layers = s.mesh_motion.wall_layers;
  ap.slide = s.mesh_motion.slide;
  return mesh_motion::make_asmrm_mover(setup.nodes, setup.cells, setup.periodic,
                                       surface, ap);
}

time::NewmarkParameters newmark_parameters(const Scene& s)
{
  if (s.time.scheme == TimeScheme::GeneralizedAlpha)
    return time::NewmarkParameters::generalized_alpha(s.time.rho_infinity);
  time::NewmarkParameters np;
  np.beta = s.time.newmark_beta;
  np.gamma = s.time.newmark_gamma;
  return np;
}

namespace
{
/// A vector of a matrix's row layout (its product's), owned
dolfinx::la::petsc::Vector row_vector(Mat h)
{
  Vec v;
  LCEFSI_PETSC_CHECK(MatCreateVecs(h, nullptr, &v));
  return dolfinx::la::petsc::Vector(v, false);
}
} // namespace

PointProbe::PointProbe(const plate::Plate& plate, plate::Point point)
    : _h(plate.evaluation_matrix(std::array<plate::Point, 1>{point}).release(),
         false),
      _value(row_vector(_h.mat()))
{
}

double PointProbe::operator()(Vec w) const
{
  LCEFSI_PETSC_CHECK(MatMult(_h.mat(), w, _value.vec()));
  PetscScalar value;
  LCEFSI_PETSC_CHECK(VecSum(_value.vec(), &value)); // on every rank
  return static_cast<double>(value);
}

LinearRange::LinearRange(const plate::Plate& plate, double thickness)
    : _h(
        [&]
        {
          // the centre line, from the clamp to the middle of the free edge
          // (a tapered film's corners are not on the film)
          const auto tips = plate.tip_points();
          const double y = tips[tips.size() / 2][1];
          const double length = plate.extent()[0];
          std::vector<plate::Point> pts;
          for (int i = 0; i <= intervals; ++i)
            pts.push_back({length * i / intervals, y});
          return plate.evaluation_matrix(pts).release();
        }(),
        false),
      _values(row_vector(_h.mat())), _dx(plate.extent()[0] / intervals),
      _half_h(0.5 * thickness)
{
  LCEFSI_PETSC_CHECK(
      VecScatterCreateToAll(_values.vec(), _to_all.out(), _all.out()));
}

void LinearRange::update(Vec w)
{
  LCEFSI_PETSC_CHECK(MatMult(_h.mat(), w, _values.vec()));
  LCEFSI_PETSC_CHECK(VecScatterBegin(_to_all, _values.vec(), _all,
                                     INSERT_VALUES, SCATTER_FORWARD));
  LCEFSI_PETSC_CHECK(VecScatterEnd(_to_all, _values.vec(), _all, INSERT_VALUES,
                                   SCATTER_FORWARD));
  const std::vector<double> v = petsc::local_values(_all);
  const int n = intervals;
  {
    const double* x = v.data();
    for (int i = 1; i < n; ++i)
      _slope = std::max(_slope, std::abs(x[i + 1] - x[i - 1]) / (2.0 * _dx));
    _slope = std::max(_slope, std::abs(3.0 * x[n] - 4.0 * x[n - 1] + x[n - 2])
                                  / (2.0 * _dx));
    auto kappa = [&](int i)
    { return (x[i + 1] - 2.0 * x[i] + x[i - 1]) / (_dx * _dx); };
    for (int i = 1; i < n; ++i)
      _strain = std::max(_strain, _half_h * std::abs(kappa(i)));
    _strain = std::max(_strain, _half_h * std::abs(2.0 * kappa(1) - kappa(2)));
  }
}

double static_tip(const plate::Plate& p, Vec f, plate::Point tip)
{
  dolfinx::la::petsc::Vector u = wrap(p.create_vector());
  dolfinx::la::petsc::KrylovSolver lu(p.comm());
  petsc::make_direct(lu.ksp(), "plate_static_");
  LCEFSI_PETSC_CHECK(KSPSetOperators(lu.ksp(), p.stiffness(), p.stiffness()));
  petsc::solve_checked(lu.ksp(), f, u.vec(), "static photo-bending K u = f");
  return p.evaluate(u.vec(), tip);
}

namespace
{
using dolfinx::la::petsc::Vector;

/// Progress on rank 0, about every 10 % of the run and at most every 5 s.
class Progress
{
public:
  explicit Progress(long n) : _n(n), _t0(clock::now()), _last(_t0) {}
  void update(long step, double t, int newton, double residual)
  {
    const auto now = clock::now();
    const bool tenth = (step * 10) / _n != ((step - 1) * 10) / _n;
    if (!tenth && now - _last < std::chrono::seconds(5))
      return;
    _last = now;
    const double el = std::chrono::duration<double>(now - _t0).count();
    const double eta = step > 0 ? el * (_n - step) / step : 0.0;
    log::info("step {}/{}  t = {:.6g} s  newton {}  residual {:.1e}  "
              "elapsed {:.2f} s  ETA {:.2f} s",
              step, _n, t, newton, residual, el, eta);
  }

private:
  using clock = std::chrono::steady_clock;
  long _n;
  clock::time_point _t0, _last;
};

} // namespace

std::unique_ptr<plate::Plate> make_plate(const Scene& s)
{
  const auto& f = s.film;
  const plate::PlateGeometry g{f.length,
                               f.width,
                               f.thickness,
                               f.density,
                               f.youngs_modulus,
                               f.poisson_ratio,
                               s.effects.structural_damping ? f.damping : 0.0};
  if (s.plate.model == PlateModel::Spline)
    return std::make_unique<plate::SplinePlate>(g, s.plate.elements);
  // FE: the mesh is read or generated on rank 0, and a failure there stops
  // every rank with rank 0's message
  const MPI_Comm comm = MPI_COMM_WORLD;
  plate::FilmMesh mesh;
  const std::string source
      = s.plate.mesh.empty()
            ? fmt::format("{} (generated {} x {} rectangle)", s.file.string(),
                          s.plate.elements[0], s.plate.elements[1])
            : s.plate.mesh.string();
  const std::string failure
      = run_on_rank0(comm,
                     [&]
                     {
                       if (!s.plate.mesh.empty())
                         mesh = plate::read_film_mesh(s.plate.mesh);
                       else
                       {
                         plate::FilmShape shape;
                         shape.length = f.length;
                         shape.width = f.width;
                         plate::FilmMeshOptions o;
                         o.divisions = s.plate.elements;
                         o.cell = s.plate.quadrilaterals
                                      ? plate::CellShape::Quadrilateral
                                      : plate::CellShape::Triangle;
                         mesh = plate::generate_film_mesh(shape, o);
                       }
                     });
  if (!failure.empty())
    throw Error(failure);
  return std::make_unique<plate::FePlate>(
      comm, g, mesh, plate::FePlateOptions{s.plate.degree, s.plate.penalty},
      source);
}

std::vector<double> film_modes_hz(const Scene& scene)
{
  auto p = make_plate(scene);
  std::vector<double> hz;
  for (auto& m : plate::natural_modes(*p, scene.plate.modes))
    hz.push_back(m.frequency);
  return hz;
}

/// Append the force of the fluid on every named wall (per unit span in a
/// 2-D scene) and its drag and lift coefficients to r.walls.
void record_wall_forces(const Scene& s, fluid::FluidSolver& solver,
                        FluidRunResult& r)
{
  auto add = [&r](const std::string& name)
  {
    if (!name.empty()
        && std::none_of(r.walls.begin(), r.walls.end(),
                        [&](const WallSeries& w) { return w.name == name; }))
    {
      WallSeries w;
      w.name = name;
      r.walls.push_back(std::move(w));
    }
  };
  if (r.walls.empty())
  {
    for (const auto& b : s.fluid.boundary)
      add(b.name);
    for (const auto& b : s.fluid.bodies)
      add(b.name);
  }
  const bool two_d = solver.skipped(1);
  const double span = s.fluid.grid.length[1];
  // a symmetry plane through the film (coupling.symmetry_plane): the grid
  // is half the scene, the forces the whole's (their y parts cancel)
  const int copies = s.coupling.film_copies(); // 1 in 2-D (refused there)
  const double q_ref = 0.5 * r.density * r.velocity_scale * r.velocity_scale
                       * r.reference_length * (two_d ? 1.0 : copies * span);
  for (auto& w : r.walls)
  {
    const fluid::WallForce f = solver.wall_force(w.name);
    std::array<double, 3> ft = f.total();
    if (two_d)
      for (auto& c : ft)
        c /= span;
    if (copies == 2)
      ft = {2.0 * ft[0], 0.0, 2.0 * ft[2]};
    w.force.push_back(ft);
    w.q_ref = q_ref;
    w.cd.push_back(ft[0] / q_ref);
    w.cl.push_back(ft[2] / q_ref);
  }
}

void wall_statistics(FluidRunResult& r, double t0, double t1)
{
  for (auto& w : r.walls)
  {
    double sd = 0.0, sl = 0.0;
    int m = 0;
    for (std::size_t i = 0; i < r.time.size(); ++i)
      if (r.time[i] >= t0)
      {
        sd += w.cd[i];
        sl += w.cl[i];
        ++m;
      }
    w.drag_coefficient_mean = m > 0 ? sd / m : 0.0;
    w.lift_coefficient_mean = m > 0 ? sl / m : 0.0;
    const auto [lo, hi] = signal::range(r.time, w.cl, t0, t1);
    w.lift_coefficient_amplitude = 0.5 * (hi - lo);
    // the same in force units
    w.lift_mean = w.lift_coefficient_mean * w.q_ref;
    w.lift_amplitude = w.lift_coefficient_amplitude * w.q_ref;
    // a lift swing below 1e-6 of the dynamic pressure is no oscillation
    if (w.lift_coefficient_amplitude > 1e-6)
    {
      const auto period = signal::crossing_period(
          r.time, w.cl, w.lift_coefficient_mean, t0, t1);
      if (period)
      {
        w.frequency_hz = 1.0 / *period;
        w.strouhal = *w.frequency_hz * r.reference_length / r.velocity_scale;
      }
    }
  }
}

namespace
{
/// The bodies of a box-grid scene on the grid: corners snapped to the
/// nearest grid lines (reported in the log).
void place_bodies(const Scene& s, const fluid::NodeFunction& nodes,
                  fluid::FluidParameters& p)
{
  const auto& g = s.fluid.grid;
  auto at = [&](int c, std::int32_t m)
  { return nodes(c == 0 ? m : 0, c == 1 ? m : 0, c == 2 ? m : 0)[c]; };
  auto line = [&](int c, double x)
  {
    std::int32_t best = 0;
    double dist = std::numeric_limits<double>::max();
    for (std::int32_t m = 0; m <= g.cells[c]; ++m)
      if (std::abs(at(c, m) - x) < dist)
      {
        dist = std::abs(at(c, m) - x);
        best = m;
      }
    return best;
  };
  for (const FluidBody& b : s.fluid.bodies)
  {
    std::array<std::int32_t, 3> lo{}, hi{};
    for (int c = 0; c < 3; ++c)
    {
      if (c == 1 && g.cells[1] == 1)
      {
        lo[c] = 0;
        hi[c] = 1;
        continue;
      }
      lo[c] = line(c, b.min[c]);
      hi[c] = line(c, b.max[c]);
    }
    if (b.type == FluidBodyType::Block)
    {
      for (int c = 0; c < 3; ++c)
        LCEFSI_CHECK(hi[c] > lo[c],
                     "{}: body '{}' is thinner than a grid cell along "
                     "direction {}: min {} m and max {} m snap to the same "
                     "grid line; refine fluid.grid.cells",
                     s.file.string(), b.name, c, b.min[c], b.max[c]);
      fluid::BlankedBlock bb;
      bb.lo = {lo[0], lo[1], lo[2]};
      bb.hi = {hi[0], hi[1], hi[2]};
      bb.name = b.name;
      p.blanked.push_back(bb);
      log::info("fluid: body '{}' (block) on cells [{}, {}) x [{}, {}) x [{}, "
                "{}), x {:.6g}..{:.6g} m, z {:.6g}..{:.6g} m",
                b.name, lo[0], hi[0], lo[1], hi[1], lo[2], hi[2], at(0, lo[0]),
                at(0, hi[0]), at(2, lo[2]), at(2, hi[2]));
    }
    else
    {
      int d = 0;
      for (int c = 0; c < 3; ++c)
        if (!(c == 1 && g.cells[1] == 1) && b.min[c] == b.max[c])
          d = c;
      fluid::InternalWall w;
      w.direction = d;
      w.index = lo[d];
      LCEFSI_CHECK(w.index >= 1 && w.index < g.cells[d],
                   "{}: plate '{}' lies on the grid's boundary along "
                   "direction {} ({} m); allowed: inside the grid",
                   s.file.string(), b.name, d, b.min[d]);
      for (int t = 0; t < 2; ++t)
      {
        const int e = (d + 1 + t) % 3;
        LCEFSI_CHECK(hi[e] > lo[e],
                     "{}: plate '{}' is narrower than a grid cell along "
                     "direction {}: min {} m and max {} m snap to the same "
                     "grid line; refine fluid.grid.cells",
                     s.file.string(), b.name, e, b.min[e], b.max[e]);
        w.range[t] = {lo[e], hi[e]};
      }
      w.name = b.name;
      p.internal_walls.push_back(w);
      log::info("fluid: body '{}' (plate) on grid surface {} of direction {} "
                "at {:.6g} m, cells [{}, {}) x [{}, {})",
                b.name, w.index, d, at(d, w.index), w.range[0][0],
                w.range[0][1], w.range[1][0], w.range[1][1]);
    }
  }
}

/// Dual time stepping over [time] with the force history of every named
/// wall and, over the second half of the run, its statistics.
void run_unsteady(const Scene& s, FluidParticipant& fluid, FluidRunResult& r,
                  const std::function<fluid::NodeFunction(double)>& nodes_at,
                  mesh_motion::MeshMover* mover,
                  const checkpoint::Control* checkpoints)
{
  r.unsteady = true;
  fluid::FluidSolver& solver = fluid.solver();
  const double dt = s.time.dt;
  const long n_steps
      = static_cast<long>(std::ceil(s.time.end / dt - 1e-9 /* round-off */));
  fluid::DualTimeParameters dp;
  dp.rtol = s.fluid.subiteration_tolerance;
  dp.atol = s.fluid.absolute_tolerance;
  dp.max_subiterations = s.fluid.subiterations;
  dp.extrapolate = s.fluid.extrapolate;
  solver.start_unsteady(0.0);
  auto last_report = std::chrono::steady_clock::now();
  long unconverged = 0;
  if (nodes_at)
    r.grid_quality_worst = solver.grid().quality();
  // everything the next step needs, for checkpoints
  auto state = [&](auto& ar)
  {
    archive::state(ar, solver);
    ar(r, unconverged);
    if (mover)
      archive::state(ar, *mover);
  };
  const long first = resume_from(checkpoints, "fluid", state);
  for (long n = first; n <= n_steps; ++n)
  {
    // the grid at the end of the step
    if (nodes_at)
      fluid.move(nodes_at(n * dt));
    dp.max_subiterations = fluid_subiteration_limit(s, n);
    const fluid::StepResult st = fluid.advance(dt, dp);
    fluid.record(s, st.time, st, st.subiterations, st.work_units);
    if (!st.converged)
    {
      ++unconverged;
      fluid_step_short(s, st.step, st.time, st, dp, "");
    }
    if (std::chrono::steady_clock::now() - last_report
        > std::chrono::seconds(5))
    {
      last_report = std::chrono::steady_clock::now();
      std::string forces;
      for (auto& w : r.walls)
        forces += fmt::format(", {} cd {:.4f} cl {:.4f}", w.name, w.cd.back(),
                              w.cl.back());
      log::info("fluid: step {} of {}, t = {:.6g} s, {} sub-iterations, "
                "residual {:.2e}{}",
                n, n_steps, st.time, st.subiterations, st.residual_max, forces);
    }
    if (const int sig = end_of_step(checkpoints, "fluid", n, st.time, state))
    {
      mark_interrupted(r, sig, n, n_steps, st.time, checkpoints);
      break;
    }
  }
  r.converged = unconverged == 0;
  // statistics over the analysis window (the second half of the run
  // unless the scene starts it)
  const double t1 = r.time.back(),
               t0 = std::min(s.output.analysis_start.value_or(0.5 * t1), t1);
  r.analysis_window_s = {t0, t1};
  if (nodes_at)
  {
    // the moving wall's in-line force over the whole periods of the second
    // half: F = A cos(omega t - phi) = A sin(omega t + pi/2 - phi)
    const FluidMotion& mo = s.fluid.motion;
    const auto& e = r.motion_direction;
    for (const auto& w : r.walls)
      if (w.name == mo.wall)
        for (const auto& f : w.force)
          r.motion_force.push_back(f[0] * e[0] + f[1] * e[1] + f[2] * e[2]);
    const double period = 1.0 / mo.frequency;
    const double k = std::floor(0.5 * t1 / period + 1e-9);
    const bool resolved = s.time.dt <= 0.25 * period;
    if (k >= 1 && resolved && r.motion_force.size() == r.time.size())
    {
      const double omega = 2.0 * std::numbers::pi * mo.frequency;
      const auto h
          = signal::harmonic(r.time, r.motion_force, omega,
                             0.5 * std::numbers::pi, t1 - k * period, t1);
      r.motion_force_amplitude = h.amplitude;
      r.motion_force_phase = -h.phase;
      r.motion_force_fitted = true;
    }
    else
    {
      const std::string why
          = resolved
                ? fmt::format("the run ({:.4g} s) is shorter than two periods "
                              "of the wall motion ({:.4g} s)",
                              t1, 2.0 * period)
                : fmt::format("time.dt = {:.4g} s is longer than a quarter "
                              "of the wall motion's period ({:.4g} s): too "
                              "few samples a period for a harmonic fit",
                              s.time.dt, period);
      log::warn("fluid: {}: no force amplitude or phase (the force history "
                "is in forces.csv)",
                why);
      r.not_computed["force_amplitude_n_per_m"] = why;
      r.not_computed["force_phase_rad"] = why;
    }
  }
  wall_statistics(r, t0, t1);
}
} // namespace

FluidSetup fluid_setup(const Scene& s)
{
  FluidSetup fs;
  const auto& sg = s.fluid.grid;
  fluid::BoxGridParameters bp;
  bp.cells = {sg.cells[0], sg.cells[1], sg.cells[2]};
  bp.origin = sg.origin;
  bp.length = sg.length;
  bp.clustering = sg.clustering;
  bp.focus = sg.focus;
  bp.focus_clustering = sg.focus_clustering;
  bp.break_spacing = sg.break_spacing;
  for (int d = 0; d < 3; ++d)
  {
    bp.breaks[d] = sg.breaks[d];
    bp.segment_cells[d].assign(sg.segment_cells[d].begin(),
                               sg.segment_cells[d].end());
  }
  std::array<bool, 3> periodic{};
  for (int d = 0; d < 3; ++d)
    periodic[d] = s.fluid.boundary[2 * d].type == FluidBoundaryType::Periodic;
  fluid::NodeFunction nodes;
  switch (sg.type)
  {
  case FluidGridType::Box:
    nodes = fluid::box_nodes(bp);
    break;
  case FluidGridType::PerturbedBox:
    nodes = fluid::perturbed_box_nodes(bp, sg.perturbation);
    break;
  case FluidGridType::OGrid:
  {
    fluid::OGridParameters op;
    op.cells = bp.cells;
    op.radius = sg.radius;
    op.outer_radius = sg.outer_radius;
    op.first_spacing = sg.first_spacing;
    op.span = sg.length[1];
    nodes = fluid::o_grid_nodes(op);
    break;
  }
  }

  fluid::FluidParameters p;
  p.density = fluid_density(s);
  p.viscosity = fluid_viscosity(s);
  p.beta = fluid_beta(s);
  p.velocity_scale = fluid_velocity_scale(s);
  p.cfl = scene::fluid_cfl(s);
  p.rtol = s.fluid.tolerance;
  p.atol = s.fluid.absolute_tolerance;
  p.max_iterations = s.fluid.max_iterations;
  p.kappa = s.fluid.kappa;
  switch (s.fluid.solver)
  {
  case FluidSolverType::AfAdi:
    p.solver = fluid::PseudoSolver::AfAdi;
    break;
  case FluidSolverType::Multigrid:
    p.solver = fluid::PseudoSolver::Multigrid;
    break;
  case FluidSolverType::NewtonKrylov:
    p.solver = fluid::PseudoSolver::NewtonKrylov;
    break;
  }
  p.newton_krylov.krylov_iterations = s.fluid.newton_krylov.krylov_iterations;
  p.newton_krylov.linear_tolerance = s.fluid.newton_krylov.linear_tolerance;
  p.newton_krylov.cfl_max = s.fluid.newton_krylov.cfl_max;
  p.multigrid.levels = s.fluid.multigrid.levels;
  p.multigrid.cycle = s.fluid.multigrid.cycle;
  p.multigrid.pre_smoothing = s.fluid.multigrid.pre_smoothing;
  p.multigrid.post_smoothing = s.fluid.multigrid.post_smoothing;
  p.multigrid.coarsest_iterations = s.fluid.multigrid.coarsest_iterations;
  p.multigrid.coarse_first_order = s.fluid.multigrid.coarse_first_order;
  switch (scene::fluid_reconstruction(s))
  {
  case Reconstruction::VanAlbada:
    p.reconstruction = fluid::ac::Reconstruction::VanAlbada;
    break;
  case Reconstruction::Minmod:
    p.reconstruction = fluid::ac::Reconstruction::Minmod;
    break;
  case Reconstruction::Unlimited:
    p.reconstruction = fluid::ac::Reconstruction::Unlimited;
    break;
  case Reconstruction::FirstOrder:
    p.reconstruction = fluid::ac::Reconstruction::FirstOrder;
    break;
  case Reconstruction::Auto:
    throw std::logic_error("fluid_reconstruction left \"auto\" unresolved");
  }
  for (int f = 0; f < 6; ++f)
  {
    const FluidBoundary& b = s.fluid.boundary[f];
    p.boundary[f].type = static_cast<fluid::BoundaryType>(b.type);
    p.boundary[f].velocity = b.velocity;
    p.boundary[f].pressure = b.pressure;
    p.boundary[f].name = b.name;
  }
  p.initial_velocity = s.fluid.initial_velocity;
  place_bodies(s, nodes, p);
  for (const FluidPatch& fp : s.fluid.patches)
  {
    fluid::BoundaryPatch bp;
    bp.face = fp.face;
    bp.range = {
        {{fp.range[0][0], fp.range[0][1]}, {fp.range[1][0], fp.range[1][1]}}};
    bp.condition.type = static_cast<fluid::BoundaryType>(fp.condition.type);
    bp.condition.velocity = fp.condition.velocity;
    bp.condition.pressure = fp.condition.pressure;
    p.patches.push_back(bp);
  }
  fs.p = p;
  fs.nodes = nodes;
  fs.cells = bp.cells;
  fs.periodic = periodic;
  return fs;
}

FluidRunResult run_fluid(const Scene& s, const checkpoint::Control* checkpoints)
{
  LCEFSI_CHECK(s.effects.fluid && !s.effects.structure,
               "{}: run_fluid needs effects.fluid = true and "
               "effects.structure = false",
               s.file.string());
  FluidRunResult r;
  Timer total, t_grid, t_solve, t_probe;
  total.start();
  const auto& sg = s.fluid.grid;
  t_grid.start();
  FluidSetup setup = fluid_setup(s);
  fluid::FluidParameters& p = setup.p;
  const fluid::NodeFunction& nodes = setup.nodes;
  const std::array<bool, 3>& periodic = setup.periodic;
  r.density = p.density;
  r.viscosity = p.viscosity;
  r.beta = p.beta;
  r.velocity_scale = p.velocity_scale;
  t_grid.stop();
  // A prescribed wall motion: the moving surface, its walls marked moving,
  // and the grid built at its displaced position of t = 0
  std::function<fluid::NodeFunction(double)> nodes_at;
  std::shared_ptr<mesh_motion::MeshMover> mover;
  if (const FluidMotion& mo = s.fluid.motion; !mo.wall.empty())
  {
    mesh_motion::MovingSurface surface;
    bool found = false;
    for (int f = 0; f < 6 && !found; ++f)
      if (p.boundary[f].name == mo.wall)
      {
        const int d = f / 2;
        p.boundary[f].moving = found = true;
        surface.direction = d;
        surface.index = f % 2 == 0 ? 0 : setup.cells[d];
        for (int t = 0; t < 2; ++t)
          surface.range[t] = {0, setup.cells[(d + 1 + t) % 3]};
      }
    for (auto& w : p.internal_walls)
      if (!found && w.name == mo.wall)
      {
        w.moving = found = true;
        surface.direction = w.direction;
        surface.index = w.index;
        for (int t = 0; t < 2; ++t)
          surface.range[t] = {w.range[t][0], w.range[t][1]};
      }
    LCEFSI_CHECK(found,
                 "{}: fluid.motion.wall = \"{}\" names no wall face "
                 "or plate of the grid",
                 s.file.string(), mo.wall);
    mover = make_mover(s, setup, surface);
    const double norm
        = std::hypot(mo.direction[0], mo.direction[1], mo.direction[2]);
    const fluid::Vec3 e = {mo.direction[0] / norm, mo.direction[1] / norm,
                           mo.direction[2] / norm};
    r.motion_direction = e;
    const double omega = 2.0 * std::numbers::pi * mo.frequency;
    const double x = mo.amplitude;
    auto* rr = &r;
    const double dt = s.time.dt;
    nodes_at = [&s, mover, e, omega, x, rr, dt](double t)
    {
      const double a = x * std::cos(omega * t);
      const mesh_motion::SurfaceMotion m
          = [a, e](const fluid::Vec3&, std::int64_t, std::int64_t, std::int64_t)
      {
        return fluid::Vec3{a * e[0], a * e[1], a * e[2]};
      };
      mesh_motion::MoveResult res;
      fluid::NodeFunction f = mover->move(m, &res);
      mesh_move_outcome(s, *mover, res,
                        t == 0.0 ? std::string("of the initial grid (t = 0 s)")
                                 : fmt::format("at time step {} (t = {:.6g} s)",
                                               std::lround(t / dt), t),
                        *rr);
      return f;
    };
    r.moving = true;
  }
  t_grid.start();
  FluidParticipant fluid(s, setup, nodes_at ? nodes_at(0.0) : nodes, r);
  t_grid.stop();
  r.body_size = sg.type == FluidGridType::OGrid ? 2.0 * sg.radius
                                                : fluid_reference_length(s);
  const double l_ref = r.reference_length = fluid_reference_length(s);
  r.reynolds = r.velocity_scale * l_ref * r.density / r.viscosity;
  log::info("fluid: {} x {} x {} cells, rho {:.6g} kg/m^3, mu {:.6g} Pa s, "
            "Re {:.6g}, beta {:.6g} m^2/s^2, CFL {}",
            sg.cells[0], sg.cells[1], sg.cells[2], r.density, r.viscosity,
            r.reynolds, r.beta, p.cfl);
  fluid::FluidSolver& solver = fluid.solver();

  t_solve.start();
  if (s.fluid.mode == FluidMode::Unsteady)
    run_unsteady(s, fluid, r, nodes_at, mover.get(), checkpoints);
  else
  {
    const auto sr = solver.solve_steady();
    r.iterations = sr.iterations;
    r.work_units = sr.work_units;
    r.converged = sr.converged;
    r.residual = sr.residual;
    r.history = sr.history;
    if (sr.interrupted_by != 0)
    {
      r.completed = false;
      r.interrupted_by = sr.interrupted_by;
      r.failure = fmt::format(
          "interrupted by {} at pseudo-iteration {} (residual {:.3e}, drop "
          "asked {:.1e}); the current iterate and the residual history are "
          "written. A steady run has no checkpoint: run it again to go on",
          interrupt::name(sr.interrupted_by), sr.iterations,
          sr.history.back().second, p.rtol);
      log::warn("{}", r.failure);
    }
    else if (!sr.converged)
      log::warn("fluid: not converged after {} pseudo-iterations (residual "
                "{:.3e}, drop asked {:.1e})",
                sr.iterations, sr.history.back().second, p.rtol);
    record_wall_forces(s, solver, r);
    for (auto& w : r.walls)
    {
      w.drag_coefficient_mean = w.cd.back();
      w.lift_coefficient_mean = w.cl.back();
    }
  }
  t_solve.stop();

  t_probe.start();
  for (const LineProbe& lp : s.output.lines)
  {
    LineSamples ls;
    ls.name = lp.name;
    std::vector<fluid::Vec3> pts;
    for (int i = 0; i < lp.points; ++i)
    {
      const double t = static_cast<double>(i) / (lp.points - 1);
      fluid::Vec3 x;
      for (int c = 0; c < 3; ++c)
        x[c] = lp.from[c] + t * (lp.to[c] - lp.from[c]);
      // a 2-D scene is sampled at mid-span, whatever the line says
      if (solver.skipped(1))
        x[1] = sg.origin[1] + 0.5 * sg.length[1];
      pts.push_back(x);
    }
    ls.values = solver.sample(pts);
    for (auto& x : pts)
      ls.points.push_back(x);
    r.lines.push_back(std::move(ls));
  }
  t_probe.stop();
  r.grid = fluid.grid_ptr();
  r.field = solver.gather();
  total.stop();
  r.wall_time_s = {{"grid", t_grid.seconds()},
                   {"fluid", t_solve.seconds()},
                   {"probes", t_probe.seconds()},
                   {"total", total.seconds()}};
  return r;
}

namespace
{
/// The ring-down after a finite pulse train (RunResult::ring_down)
void ring_down_statistics(const Scene& s, const photo::LightSchedule& light,
                          const Probes& pr, RunResult& r)
{
  const double dark = s.effects.light ? light.dark_after() : -1.0;
  if (dark < 0.0)
  {
    r.not_computed["ring_down"] = "no ring-down: the light is not a finite "
                                  "pulse train (light.pulses = 0)";
    return;
  }
  const double t1 = pr.time.back();
  const double t0 = s.output.analysis_start.value_or(dark);
  r.ring_down_window_s = {t0, t1};
  if (t0 < dark - 1e-9 * dark)
  {
    r.not_computed["ring_down"] = fmt::format(
        "output.analysis_start = {:.6g} s is before the end of the last "
        "pulse at {:.6g} s: the film is not free",
        t0, dark);
    return;
  }
  if (t0 < t1)
    r.ring_down = signal::ring_down(pr.time, pr.tip_displacement, t0, t1);
  if (!r.ring_down)
    r.not_computed["ring_down"] = fmt::format(
        "no oscillation of the tip in the window [{:.6g}, {:.6g}] s (16 "
        "samples at least, 4 a period)",
        t0, t1);
  else
    log::info("ring-down in [{:.6g}, {:.6g}] s: {:.6g} Hz, Q {:.5g} "
              "({:.2f} periods, fit residual {:.2e})",
              t0, t1, r.ring_down->frequency_hz, r.ring_down->quality_factor,
              r.ring_down->periods, r.ring_down->residual);
}
} // namespace

void film_statistics(const Scene& s, const photo::LightSchedule& light,
                     const Probes& pr, RunResult& r)
{
  // Steady window: the whole light periods from output.analysis_start (the
  // second half of the run by default) to the end; with no periodic light,
  // all of that span.
  const double t_end = pr.time.back();
  const double t_start
      = std::min(s.output.analysis_start.value_or(0.5 * t_end), t_end);
  const double period = 1.0 / r.light_frequency_hz;
  const bool periodic = s.effects.light && light.periodic();
  ring_down_statistics(s, light, pr, r);
  double t0 = t_start;
  bool have_window = false;
  if (periodic)
  {
    const double k = std::floor((t_end - t_start) / period + 1e-9);
    // a harmonic fit needs four samples a period at least (a step of a
    // period or more aliases the light)
    const bool resolved = s.time.dt <= 0.25 * period;
    have_window = k >= 1 && resolved;
    if (have_window)
      t0 = t_end - k * period;
    else
    {
      const std::string why
          = resolved
                ? fmt::format("the window [{:.4g}, {:.4g}] s holds no whole "
                              "light period ({:.4g} s)",
                              t_start, t_end, period)
                : fmt::format("time.dt = {:.4g} s is longer than a "
                              "quarter of the light period ({:.4g} s): "
                              "too few samples a period for a harmonic "
                              "fit",
                              s.time.dt, period);
      log::warn("{}: no steady period, phase or work per cycle (the tip "
                "history is in probes.csv)",
                why);
      for (const char* k :
           {"period_s", "phase_lag_rad", "photo_work_per_cycle_j"})
        r.not_computed[k] = why;
    }
  }
  r.steady_window_s = {t0, t_end};
  const auto [lo, hi] = signal::range(pr.time, pr.tip_displacement, t0, t_end);
  r.tip_half_swing_m = 0.5 * (hi - lo);
  r.tip_amplitude_m = r.tip_half_swing_m;
  r.tip_mean_m = 0.5 * (hi + lo);
  if (!have_window)
  {
    if (!periodic)
    {
      // hysteresis of a fifth of the half swing: the shedding's ripple on
      // the flap's tip crossed the mid-range once more in a period of the
      // growing swing (0.238 s instead of the up-crossings' 0.298 s)
      if (hi > lo)
        r.period_s = signal::crossing_period(pr.time, pr.tip_displacement,
                                             r.tip_mean_m, t0, t_end,
                                             0.2 * (hi - lo) / 2);
      if (!r.period_s)
        r.not_computed["period_s"] = fmt::format(
            "the tip crosses its mean upwards fewer than twice in the window "
            "[{:.4g}, {:.4g}] s",
            t0, t_end);
      for (const char* k : {"phase_lag_rad", "photo_work_per_cycle_j"})
        r.not_computed[k] = "no periodic light";
    }
    return;
  }
  const double omega = 2 * std::numbers::pi * r.light_frequency_hz;
  const auto h = signal::harmonic(pr.time, pr.tip_displacement, omega,
                                  s.light.phase, t0, t_end);
  r.tip_mean_m = h.mean;
  if (light.kind == photo::ScheduleKind::Sine)
  {
    r.tip_amplitude_m = h.amplitude;
    // Response along the static bending direction, relative to the light.
    double phase = h.phase + (r.tip_static_m < 0.0 ? std::numbers::pi : 0.0);
    double lag = -phase;
    while (lag <= -std::numbers::pi)
      lag += 2 * std::numbers::pi;
    while (lag > std::numbers::pi)
      lag -= 2 * std::numbers::pi;
    r.phase_lag_rad = lag;
  }
  r.period_s = signal::crossing_period(pr.time, pr.tip_displacement, h.mean, t0,
                                       t_end);
  // Cumulative work at the window ends (sampled at the steps).
  auto work_at = [&](double t)
  {
    const auto i = static_cast<std::size_t>(std::llround(t / s.time.dt));
    return pr.photo_work[std::min(i, pr.photo_work.size() - 1)];
  };
  r.photo_work_per_cycle_j
      = (work_at(t_end) - work_at(t0)) / std::round((t_end - t0) / period);
}

namespace
{
/// The film run's time loop
void run_film(const Scene& s, const checkpoint::Control* checkpoints,
              FilmParticipant& film, RunResult& r)
{
  Timer t_time;
  t_time.start();
  const double dt = s.time.dt;
  const long n_steps
      = static_cast<long>(std::ceil(s.time.end / dt - 1e-9 /* round-off */));
  film.record(0.0);
  // everything the next step needs, for checkpoints
  auto state = [&](auto& ar)
  {
    film.state(ar);
    ar(r);
  };
  const long first = resume_from(checkpoints, "film", state);
  Progress progress(n_steps);
  for (long n = first; n <= n_steps; ++n)
  {
    const double t = n * dt;
    const int it = film.solve_step(t, dt, nullptr);
    film.accept_step(t, dt);
    film.record(t);
    progress.update(n, t, it, film.last_residual());
    if (const int sig = end_of_step(checkpoints, "film", n, t, state))
    {
      mark_interrupted(r, sig, n, n_steps, t, checkpoints);
      break;
    }
  }
  r.steps = static_cast<long>(r.probes.time.size()) - 1;
  t_time.stop();
  film_statistics(s, film.light(), r.probes, r);
  r.wall_time_s["time_integration"] = t_time.seconds();
}
} // namespace

RunResult run(const Scene& s, const checkpoint::Control* checkpoints)
{
  LCEFSI_CHECK(s.effects.structure && !s.effects.fluid,
               "{}: this version runs films in vacuum only "
               "(effects.structure = true, effects.fluid = false)",
               s.file.string());
  RunResult r;
  Timer total;
  total.start();
  const scene::KinematicsChoice kc = scene::kinematics_choice(s);
  log::info("film: {}", kc.reason);
  // the film from rest under its light
  FilmParticipant film(s, r);
  run_film(s, checkpoints, film, r);
  r.nonlinear = kc.nonlinear;
  r.kinematics_reason = kc.reason;
  total.stop();
  r.wall_time_s["total"] = total.seconds();
  return r;
}

} // namespace lcefsi::driver

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "driver/coupled.h"
#include "common/Timer.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "common/log.h"
#include "common/petsc.h"
#include "common/signal.h"
#include "coupling/InterfaceMap.h"
#include "coupling/interface_vector.h"
#include "coupling/iterate.h"
#include "driver/checkpoint_state.h"
#include "driver/shared.h"
#include "fluid/FluidSolver.h"
#include "mesh_motion/MeshMover.h"
#include "photo/photostrain.h"
#include "plate/Plate.h"
#include "plate/modes.h"
#include "time/Newmark.h"

#include <chrono>
#include <cmath>
#include <complex>
#include <deque>
#include <numbers>
#include <span>

namespace lcefsi::driver
{
using namespace lcefsi::scene;

namespace
{
using dolfinx::la::petsc::Vector;

/// x^T A y
double form(Mat a, Vec x, Vec y, Vec work)
{
  LCEFSI_PETSC_CHECK(MatMult(a, y, work));
  return dot(x, work);
}

/// The extrapolated interface displacement of the next step from the last
/// accepted ones (newest first), at order p or less when fewer are known:
/// 0: d_n; 1: 2 d_n - d_(n-1); 2: 3 d_n - 3 d_(n-1) + d_(n-2)
Eigen::VectorXd predict(const std::deque<Eigen::VectorXd>& d, int p)
{
  const int order = std::min<int>(p, static_cast<int>(d.size()) - 1);
  switch (order)
  {
  case 1:
    return 2.0 * d[0] - d[1];
  case 2:
    return 3.0 * d[0] - 3.0 * d[1] + d[2];
  default:
    return d[0];
  }
}

/// The film's plate body among the scene's fluid bodies, as snapped
fluid::InternalWall& film_wall(const Scene& s, fluid::FluidParameters& p)
{
  for (auto& w : p.internal_walls)
    for (const FluidBody& b : s.fluid.bodies)
      if (b.type == FluidBodyType::Plate && b.name == w.name
          && (s.coupling.wall.empty() || b.name == s.coupling.wall))
        return w;
  throw Error(fmt::format("{}: no plate body is the film", s.file.string()));
}
/// The clamp force's statistics and the gas load on the first mode over the
/// window's whole light periods (CoupledRunResult documents them). The
/// series hold one value a step; `time` has the initial sample first.
void gas_load_statistics(const Scene& s, const RunResult& film,
                         const plate::Mode& mode,
                         const std::vector<double>& time,
                         const std::vector<double>& modal_q,
                         const std::vector<double>& modal_g,
                         CoupledRunResult& res)
{
  const auto [t0, t1] = film.steady_window_s;
  const std::span<const double> t(time.data() + 1, modal_q.size());
  const double omega = 2.0 * std::numbers::pi * film.light_frequency_hz;
  for (int c = 0; c < 2; ++c)
  {
    std::vector<double> f(res.clamp_force.size());
    for (std::size_t i = 0; i < f.size(); ++i)
      f[i] = res.clamp_force[i][c];
    const double mean = signal::harmonic(t, f, omega, 0.0, t0, t1).mean;
    const auto [lo, hi] = signal::range(t, f, t0, t1);
    (c == 0 ? res.clamp_force_x_mean_n : res.clamp_force_z_mean_n) = mean;
    (c == 0 ? res.clamp_force_x_amplitude_n : res.clamp_force_z_amplitude_n)
        = 0.5 * (hi - lo);
  }
  // G / q = omega^2 m_a - i omega c_a, from the first harmonics (both
  // against the same sine, so their ratio is amplitude ratio and phase
  // difference)
  const auto hq = signal::harmonic(t, modal_q, omega, 0.0, t0, t1);
  const auto hg = signal::harmonic(t, modal_g, omega, 0.0, t0, t1);
  if (hq.amplitude <= 0.0)
    return;
  const std::complex<double> z
      = std::polar(hg.amplitude / hq.amplitude, hg.phase - hq.phase);
  const double m_a = z.real() / (omega * omega);
  const double c_a = -z.imag() / omega;
  res.added_mass_ratio = m_a;
  const double omega_r = mode.omega / std::sqrt(1.0 + m_a);
  res.fluid_resonance_hz = omega_r / (2.0 * std::numbers::pi);
  const double modal_mass = 1.0 + m_a; // phi^T M phi = 1
  res.gas_damping_ratio = c_a / (2.0 * omega_r * modal_mass);
  // Kelvin-Voigt C = damping K: phi^T C phi = damping omega_1^2
  const double c_s = s.effects.structural_damping
                         ? s.film.damping * mode.omega * mode.omega
                         : 0.0;
  if (c_a > 0.0)
    res.gas_quality_factor = omega_r * modal_mass / c_a;
  if (c_a + c_s > 0.0)
    res.quality_factor = omega_r * modal_mass / (c_a + c_s);
}

/// The gas load on the first mode from a ring-down: the fitted free
/// oscillation's omega_0 and Q are the fluid-loaded resonance and quality
/// factor; the added mass (omega_1 / omega_0)^2 - 1 of the modal mass; with
/// no structural damping all the damping is the gas's
void ring_down_load(const Scene& s, RunResult& film, const plate::Mode& mode,
                    CoupledRunResult& res)
{
  const signal::RingDown& rd = *film.ring_down;
  const double omega0 = 2.0 * std::numbers::pi * rd.frequency_hz;
  res.fluid_resonance_hz = rd.frequency_hz;
  res.quality_factor = rd.quality_factor;
  res.added_mass_ratio = (mode.omega / omega0) * (mode.omega / omega0) - 1.0;
  for (const char* k :
       {"fluid_resonance_hz", "quality_factor", "added_mass_ratio"})
    film.not_computed.erase(k);
  if (s.effects.structural_damping)
  {
    for (const char* k : {"gas_damping_ratio", "gas_quality_factor"})
      film.not_computed[k] = "a ring-down with structural damping: the fit "
                             "gives the film's whole damping, not the gas's "
                             "(set effects.structural_damping = false)";
    return;
  }
  res.gas_quality_factor = rd.quality_factor;
  res.gas_damping_ratio = rd.damping_ratio;
  for (const char* k : {"gas_damping_ratio", "gas_quality_factor"})
    film.not_computed.erase(k);
}
} // namespace

CoupledRunResult run_coupled(const Scene& s,
                             const checkpoint::Control* checkpoints)
{
  LCEFSI_CHECK(s.effects.fluid && s.effects.structure
                   && s.effects.coupling != Coupling::None,
               "{}: run_coupled needs a fluid, a flexible film and a "
               "coupling",
               s.file.string());
  if (s.light.fluid_resonance)
  {
    // the fluid-loaded resonance, measured at the vacuum resonance over
    // three light periods (the last two whole ones), then the run lit there
    const double f1 = film_modes_hz(s).at(0);
    Scene m = s;
    m.light.fluid_resonance = false;
    m.light.frequency.reset();
    m.time.end = std::ceil(3.0 / f1 / s.time.dt - 1e-9) * s.time.dt;
    m.output.analysis_start = m.time.end - 2.0 / f1;
    m.output.field_interval = 0;
    log::info("light.frequency = \"fluid_resonance\": measuring it over three "
              "periods at the vacuum resonance {:.6g} Hz ({} steps)",
              f1, std::llround(m.time.end / s.time.dt));
    Timer measure;
    measure.start();
    const CoupledRunResult pre = run_coupled(m);
    measure.stop();
    if (pre.interrupted_by != 0)
      return pre; // stopped by the user while measuring: what it has
    if (!pre.completed || !pre.fluid_resonance_hz)
      throw Error(fmt::format(
          "light.frequency = \"fluid_resonance\": the measuring run at {:.6g} "
          "Hz {}",
          f1,
          pre.completed ? "gave no gas load (no whole light period)"
                        : "failed: " + pre.failure));
    log::info("fluid-loaded resonance {:.6g} Hz (added mass {:.4g} of the "
              "modal mass); the run is lit there",
              *pre.fluid_resonance_hz, pre.added_mass_ratio.value_or(0.0));
    Scene r = s;
    r.light.fluid_resonance = false;
    r.light.frequency = *pre.fluid_resonance_hz;
    CoupledRunResult res = run_coupled(r, checkpoints);
    res.film.wall_time_s["fluid_resonance_measurement"] = measure.seconds();
    res.film.wall_time_s["total"] += measure.seconds();
    res.fluid.wall_time_s = res.film.wall_time_s;
    return res;
  }
  CoupledRunResult res;
  RunResult& film = res.film;
  FluidRunResult& fr = res.fluid;
  Timer total, t_setup, t_fluid, t_plate, t_mesh;
  total.start();
  t_setup.start();

  // the fluid, its film wall moving with the grid
  FluidSetup setup = fluid_setup(s);
  fluid::FluidParameters& p = setup.p;
  film_wall(s, p).moving = true;
  const fluid::InternalWall wall = film_wall(s, p);
  fr.unsteady = fr.moving = true;
  fr.density = p.density;
  fr.viscosity = p.viscosity;
  fr.beta = p.beta;
  fr.velocity_scale = p.velocity_scale;
  fr.reference_length = fluid_reference_length(s);
  fr.reynolds
      = fr.velocity_scale * fr.reference_length * fr.density / fr.viscosity;

  // the film
  auto plate = make_plate(s);
  film.plate_unknowns = plate->size();
  const auto tips = plate->tip_points();
  const plate::Point tip = tips[tips.size() / 2];

  // where the film lies on the grid: its clamp corner is the wall's first
  // node, as snapped
  coupling::InterfaceSurface surface;
  surface.direction = wall.direction;
  surface.index = wall.index;
  surface.range = wall.range;
  surface.span = setup.cells[1] == 1;
  {
    std::array<std::int64_t, 3> c{};
    c[wall.direction] = wall.index;
    c[(wall.direction + 1) % 3] = wall.range[0][0];
    c[(wall.direction + 2) % 3] = wall.range[1][0];
    surface.origin = setup.nodes(c[0], c[1], c[2]);
    // the snapped wall must be the film's length (and width in 3-D)
    std::array<std::int64_t, 3> e = c;
    e[(wall.direction + 1) % 3] = wall.range[0][1];
    e[(wall.direction + 2) % 3] = wall.range[1][1];
    const auto x0 = surface.origin, x1 = setup.nodes(e[0], e[1], e[2]);
    const auto [length, width] = plate->extent();
    const int a1 = (wall.direction + 1) % 3, a2 = (wall.direction + 2) % 3;
    LCEFSI_CHECK(std::abs(x1[a1] - x0[a1] - length) <= 1e-6 * length
                     && (surface.span
                         || std::abs(x1[a2] - x0[a2] - width) <= 1e-6 * width),
                 "{}: the film's plate body '{}' lies on the grid lines from "
                 "({:.6g}, {:.6g}) m to ({:.6g}, {:.6g}) m, not on the film's "
                 "{} m x {} m (film.length, film.width); allowed: a body on "
                 "grid lines (refine fluid.grid.cells or move the body)",
                 s.file.string(), wall.name, x0[a1], x0[a2], x1[a1], x1[a2],
                 length, width);
  }
  const coupling::InterfaceMap map(*plate, surface, setup.nodes);

  res.interface_nodes = map.nodes();
  res.interface_faces = map.faces();

  // the mover of the film's grid surface
  mesh_motion::MovingSurface ms;
  ms.direction = wall.direction;
  ms.index = wall.index;
  for (int t = 0; t < 2; ++t)
    ms.range[t] = {wall.range[t][0], wall.range[t][1]};
  const std::unique_ptr<mesh_motion::MeshMover> mover
      = make_mover(s, setup, ms);

  auto grid = std::make_shared<fluid::Grid>(MPI_COMM_WORLD, setup.cells,
                                            setup.periodic, setup.nodes);
  fr.cells = grid->size();
  fr.grid_quality_worst = grid->quality();
  fluid::FluidSolver solver(grid, p);
  log::info("coupled: {} x {} x {} cells, Re {:.6g}, film '{}' on {} node "
            "and {} face rows, {} plate unknowns, coupling {}",
            setup.cells[0], setup.cells[1], setup.cells[2], fr.reynolds,
            wall.name, map.nodes(), map.faces(), plate->size(),
            to_string(s.effects.coupling));

  // the light's photo-moment load and the film's modes
  Vector f_photo = wrap(plate->create_vector());
  const auto moment = full_light_moment(s);
  if (s.effects.light)
  {
    plate->photo_moment_load(moment, f_photo.vec());
    film.tip_static_m = static_tip(*plate, f_photo.vec(), tip);
  }
  const auto modes = plate::natural_modes(*plate, s.plate.modes);
  for (const auto& m : modes)
    film.modes_hz.push_back(m.frequency);
  if (!surface.span)
    res.sader = fluid::stokes::sader_cantilever(
        p.density, p.viscosity, s.film.width,
        s.film.density * s.film.thickness * s.film.width, modes[0].frequency);
  film.damping_ratio_mode1 = s.effects.structural_damping
                                 ? 0.5 * s.film.damping * modes[0].omega
                                 : 0.0;
  // the first mode's modal mass weights M phi, and int rho h N_i dA: the
  // film's inertia force int rho h w'' dA = r^T a
  Vector m_phi = wrap(plate->create_vector()),
         inertia_weights = wrap(plate->create_vector());
  LCEFSI_PETSC_CHECK(MatMult(plate->mass(), modes[0].shape.vec(), m_phi.vec()));
  plate->pressure_load([](plate::Point) { return 1.0; }, inertia_weights.vec());
  LCEFSI_PETSC_CHECK(
      VecScale(inertia_weights.vec(), s.film.density * s.film.thickness));
  std::vector<double> modal_q, modal_g;
  film.light_frequency_hz = s.light.frequency.value_or(modes[0].frequency);
  const photo::LightSchedule light = light_schedule(s, film.light_frequency_hz);
  auto light_at
      = [&](double t) { return s.effects.light ? light.value(t) : 0.0; };

  // the film's integrator, from rest under the light of t = 0
  time::Newmark integrator(plate->mass(), plate->damping(), plate->stiffness(),
                           newmark_parameters(s));
  Vector u0 = wrap(plate->create_vector()), v0 = wrap(plate->create_vector());
  Vector f = wrap(plate->create_vector()),
         f_fluid = wrap(plate->create_vector());
  Vector f_fluid_prev = wrap(plate->create_vector());
  Vector u_prev = wrap(plate->create_vector()),
         work = wrap(plate->create_vector());
  LCEFSI_PETSC_CHECK(VecCopy(f_photo.vec(), f.vec()));
  LCEFSI_PETSC_CHECK(VecScale(f.vec(), light_at(0.0)));
  integrator.initialize(u0.vec(), v0.vec(), f.vec());

  const PointProbe at_tip(*plate, tip);
  LinearRange range(*plate, s.film.thickness);
  auto energy = [&]
  {
    return 0.5 * form(plate->mass(), integrator.v(), integrator.v(), work.vec())
           + 0.5
                 * form(plate->stiffness(), integrator.u(), integrator.u(),
                        work.vec());
  };
  const double energy0 = energy();
  Probes& pr = film.probes;
  double photo_work = 0.0, fluid_work = 0.0, dissipation = 0.0;
  double gas_side_work = 0.0;
  auto record = [&](double t)
  {
    pr.time.push_back(t);
    pr.tip_displacement.push_back(at_tip(integrator.u()));
    pr.tip_velocity.push_back(at_tip(integrator.v()));
    pr.light.push_back(light_at(t));
    pr.photo_moment_x.push_back(light_at(t) * moment[0]);
    pr.photo_work.push_back(photo_work);
  };
  // snapshots for the XDMF series (output.field_interval)
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  auto snapshot = [&](double t)
  {
    std::vector<double> cells = solver.gather();
    const Eigen::VectorXd d = map.node_displacements(integrator.u());
    if (rank != 0)
      return;
    FieldSnapshot f;
    f.time = t;
    f.cells = std::move(cells);
    const fluid::Grid& g = solver.grid();
    const auto& n = g.n_cells();
    f.nodes.reserve(3 * std::size_t(n[0] + 1) * (n[1] + 1) * (n[2] + 1));
    for (std::int64_t k = 0; k <= n[2]; ++k)
      for (std::int64_t j = 0; j <= n[1]; ++j)
        for (std::int64_t i = 0; i <= n[0]; ++i)
          for (double x : g.node(i, j, k))
            f.nodes.push_back(x);
    // the film's surface: the grid nodes the mover put on it
    const int dir = wall.direction, a1 = (dir + 1) % 3, a2 = (dir + 2) % 3;
    f.film_n = {wall.range[0][1] - wall.range[0][0] + 1,
                wall.range[1][1] - wall.range[1][0] + 1};
    for (std::int64_t q = 0; q < f.film_n[1]; ++q)
      for (std::int64_t p = 0; p < f.film_n[0]; ++p)
      {
        std::array<std::int64_t, 3> c{};
        c[dir] = wall.index;
        c[a1] = wall.range[0][0] + p;
        c[a2] = wall.range[1][0] + q;
        for (double x : g.node(c[0], c[1], c[2]))
          f.film_xyz.push_back(x);
        f.film_w.push_back(d[map.node_row(c[0], c[1], c[2])]);
      }
    res.snapshots.push_back(std::move(f));
  };
  const int field_interval = s.output.field_interval;
  if (field_interval > 0)
    snapshot(0.0);
  record(0.0);
  t_setup.stop();

  // one coupling iteration: the grid to the interface displacement x, the
  // fluid's step on it, its face loads to the film, the film's step: the
  // film's interface displacement x~ (C1)
  const double dt = s.time.dt;
  const long n_steps
      = static_cast<long>(std::ceil(s.time.end / dt - 1e-9 /* round-off */));
  fluid::DualTimeParameters dp;
  dp.rtol = s.fluid.subiteration_tolerance;
  dp.atol = s.fluid.absolute_tolerance;
  dp.extrapolate = s.fluid.extrapolate;
  long n = 1; // the step being solved
  const bool interleaved
      = s.effects.coupling == Coupling::Strong && s.coupling.interleaved;
  int evaluations = 0, subiterations = 0;
  fluid::StepResult last_fluid;
  double t_next = 0.0;
  auto move_and_solve_fluid = [&](const Eigen::VectorXd& x)
  {
    t_mesh.start();
    mesh_motion::MoveResult mr;
    const fluid::NodeFunction nodes = mover->move(map.motion(x), &mr);
    if (mover->name() == "asmrm")
    {
      fr.mesh_iterations.push_back(mr.iterations);
      if (!mr.converged)
      {
        ++fr.mesh_unconverged;
        const std::string msg = fmt::format(
            "mesh motion at time step {} (t = {:.6g} s), coupling iteration "
            "{}: ASMRM did not converge in {} iterations, last node update "
            "{:.3e} of the local spacing (mesh_motion.tolerance {:.1e})",
            n, t_next, evaluations + 1, mr.iterations, mr.change,
            s.mesh_motion.tolerance);
        if (s.mesh_motion.on_unconverged == UnconvergedStep::Stop)
          throw Divergence(msg
                           + "; raise mesh_motion.max_iterations or "
                             "mesh_motion.tolerance, or set "
                             "mesh_motion.on_unconverged = \"warn\"");
        log::warn("{}", msg);
      }
    }
    solver.move_grid(nodes);
    t_mesh.stop();
    t_fluid.start();
    dp.warm_start = evaluations > 0;
    fluid::DualTimeParameters dq = dp;
    if (interleaved)
      dq.max_subiterations = s.coupling.interleaved_subiterations;
    last_fluid = solver.solve_step(dt, dq);
    t_fluid.stop();
    ++evaluations;
    subiterations += last_fluid.subiterations;
  };
  // the last fluid solve's face forces and wall velocities
  std::vector<fluid::FaceForce> faces;
  auto fluid_load = [&]
  {
    faces = solver.wall_face_forces(wall.name);
    map.plate_load(map.face_normal_forces(faces, MPI_COMM_WORLD),
                   f_fluid.vec());
  };
  auto solve_plate = [&](bool with_fluid)
  {
    t_plate.start();
    LCEFSI_PETSC_CHECK(VecCopy(f_photo.vec(), f.vec()));
    LCEFSI_PETSC_CHECK(VecScale(f.vec(), light_at(t_next)));
    if (with_fluid)
      LCEFSI_PETSC_CHECK(VecAXPY(f.vec(), 1.0, f_fluid.vec()));
    const int it = integrator.solve_step(dt, f.vec());
    film.newton_iterations_max = std::max(film.newton_iterations_max, it);
    film.newton_residual_max
        = std::max(film.newton_residual_max, integrator.last_residual());
    t_plate.stop();
    return map.node_displacements(integrator.u());
  };
  const coupling::FixedPointMap fluid_then_film = [&](const Eigen::VectorXd& x)
  {
    move_and_solve_fluid(x);
    fluid_load();
    return solve_plate(true);
  };

  std::unique_ptr<coupling::Acceleration> acceleration;
  if (s.effects.coupling == Coupling::Strong)
    acceleration
        = coupling::make_acceleration(s.coupling.iteration, MPI_COMM_SELF);
  std::deque<Eigen::VectorXd> history = {Eigen::VectorXd::Zero(map.nodes())};
  auto last_report = std::chrono::steady_clock::now();
  const auto loop_start = last_report;
  solver.start_unsteady(0.0);
  // everything the next step needs, for checkpoints: the film's levels, the
  // fluid's time levels and grids, the mover's last grid, the acceleration's
  // kept secant pairs, the predictor's history, the fluid load of the last
  // step (the work's trapezoid) and the histories so far
  auto state = [&](auto& ar)
  {
    constexpr bool reading = std::decay_t<decltype(ar)>::reading;
    time::NewmarkState st;
    std::vector<double> load;
    if constexpr (!reading)
    {
      st = integrator.save();
      load = petsc::local_values(f_fluid.vec());
    }
    ar(st, load);
    archive::state(ar, solver);
    archive::state(ar, *mover);
    if (acceleration)
      archive::state(ar, *acceleration);
    ar(history, photo_work, fluid_work, dissipation, gas_side_work, modal_q,
       modal_g, res);
    if constexpr (reading)
    {
      integrator.restore(st);
      petsc::set_local_values(f_fluid.vec(), load, "the fluid load");
    }
  };
  n = resume_from(checkpoints, "coupled", state);
  try
  {
    for (; n <= n_steps; ++n)
    {
      t_next = n * dt;
      evaluations = subiterations = 0;
      dp.max_subiterations
          = n <= s.fluid.startup_steps
                ? std::max(s.fluid.subiterations, s.fluid.startup_subiterations)
                : s.fluid.subiterations;
      LCEFSI_PETSC_CHECK(VecCopy(integrator.u(), u_prev.vec()));
      LCEFSI_PETSC_CHECK(VecCopy(f_fluid.vec(), f_fluid_prev.vec()));
      const double photo_before = dot(f_photo.vec(), integrator.u());
      CouplingStep cs;
      cs.time = t_next;
      Eigen::VectorXd x;
      const Eigen::VectorXd x0 = predict(history, s.coupling.predictor_order);
      switch (s.effects.coupling)
      {
      case Coupling::OneWay:
      {
        // the film alone, then the gas it moves
        x = solve_plate(false);
        move_and_solve_fluid(x);
        fluid_load(); // reported, not applied
        cs.iterations = 1;
        break;
      }
      case Coupling::Weak:
      {
        x = fluid_then_film(x0);
        cs.iterations = 1;
        cs.residual = coupling::norm(x - x0, MPI_COMM_SELF);
        break;
      }
      case Coupling::Strong:
      default:
      {
        coupling::IterationResult it;
        try
        {
          if (!interleaved)
            it = coupling::iterate(fluid_then_film, x0, *acceleration,
                                   s.coupling.iteration, MPI_COMM_SELF);
          else
          {
            // the fluid's sub-iteration budget of the step over the chunk,
            // and then the coupling's own limit
            coupling::CouplingParameters cp = s.coupling.iteration;
            const int chunk = s.coupling.interleaved_subiterations;
            cp.max_iterations += (dp.max_subiterations + chunk - 1) / chunk;
            it = coupling::iterate(fluid_then_film, x0, *acceleration, cp,
                                   MPI_COMM_SELF,
                                   [&] { return last_fluid.converged; });
          }
        }
        catch (const Divergence& e)
        {
          throw Divergence(fmt::format("coupling: time step {} (t = {:.6g} "
                                       "s): {}",
                                       n, t_next, e.what()));
        }
        x = it.x;
        cs.iterations = it.iterations;
        cs.residual = it.residuals.back();
        cs.converged = it.converged;
        // interleaved: an interface that met (C8) while the fluid used up its
        // budget is the fluid's miss (its own on_unconverged_step decides)
        if (interleaved && !it.converged && !last_fluid.converged)
        {
          const double xt = coupling::norm(it.x, MPI_COMM_SELF);
          cs.converged = cs.residual <= s.coupling.iteration.rtol * xt
                         || cs.residual <= s.coupling.iteration.atol;
        }
        break;
      }
      }
      const double xn = coupling::norm(x, MPI_COMM_SELF);
      cs.relative_residual = xn > 0.0 ? cs.residual / xn : 0.0;
      cs.fluid_subiterations = subiterations;
      cs.fluid_converged = last_fluid.converged;
      if (!cs.converged)
      {
        ++res.coupling_unconverged_steps;
        const std::string msg = fmt::format(
            "coupling: time step {} (t = {:.6g} s) missed its tolerance after "
            "{} iterations: residual {:.3e} m, {:.3e} of |x~| (coupling."
            "tolerance {:.1e}, absolute {:.1e} m)",
            n, t_next, cs.iterations, cs.residual, cs.relative_residual,
            s.coupling.iteration.rtol, s.coupling.iteration.atol);
        if (s.coupling.on_unconverged_step == UnconvergedStep::Stop)
          throw Divergence(msg
                           + "; raise coupling.max_iterations or "
                             "coupling.tolerance, or set "
                             "coupling.on_unconverged_step = \"warn\"");
        log::warn("{}", msg);
      }
      if (!last_fluid.converged)
      {
        ++res.fluid_unconverged_steps;
        const std::string msg = fmt::format(
            "fluid: time step {} (t = {:.6g} s) missed its tolerance after {} "
            "sub-iterations (last coupling iteration): residual {:.3e} m/s^2, "
            "drop {:.2e} of {:.1e} asked, worst cell ({}, {}, {})",
            n, t_next, last_fluid.subiterations, last_fluid.residual_max,
            last_fluid.residual_drop, dp.rtol, last_fluid.worst_cell[0],
            last_fluid.worst_cell[1], last_fluid.worst_cell[2]);
        if (s.fluid.on_unconverged_step == UnconvergedStep::Stop)
          throw Divergence(msg
                           + "; raise fluid.subiterations (or, in the "
                             "first fluid.startup_steps steps, "
                             "fluid.startup_subiterations) or "
                             "fluid.subiteration_tolerance, or set "
                             "fluid.on_unconverged_step = \"warn\"");
        log::warn("{}", msg);
      }
      // keep the step
      solver.accept_step();
      integrator.accept_step();
      history.push_front(x);
      if (history.size() > 3)
        history.pop_back();
      // work of the loads on the film over the step (trapezoid in time):
      // Newmark's average acceleration makes the energy change equal it
      LCEFSI_PETSC_CHECK(VecAYPX(u_prev.vec(), -1.0, integrator.u()));
      if (s.effects.coupling != Coupling::OneWay)
        fluid_work += 0.5
                      * (dot(f_fluid_prev.vec(), u_prev.vec())
                         + dot(f_fluid.vec(), u_prev.vec()));
      const double photo_after = dot(f_photo.vec(), integrator.u());
      photo_work += 0.5 * (light_at(t_next - dt) + light_at(t_next))
                    * (photo_after - photo_before);
      // the damping's dissipation, dt v_(n+1/2) . C v_(n+1/2) with
      // v_(n+1/2) = (u_(n+1) - u_n) / dt (average acceleration)
      if (s.effects.structural_damping)
        dissipation
            += form(plate->damping(), u_prev.vec(), u_prev.vec(), work.vec())
               / dt;
      // the same work on the gas's side: dt F . v of the accepted fluid
      // solve, its face forces and the wall velocities they used
      {
        double power = 0.0;
        for (const auto& ff : faces)
          for (int c = 0; c < 3; ++c)
            power += ff.force[c] * ff.velocity[c];
        MPI_Allreduce(MPI_IN_PLACE, &power, 1, MPI_DOUBLE, MPI_SUM,
                      MPI_COMM_WORLD);
        gas_side_work += dt * power;
        const Eigen::VectorXd v_film = map.face_values(integrator.v());
        const Eigen::VectorXd v_gas
            = map.face_normal_velocities(faces, MPI_COMM_WORLD);
        cs.interface_velocity_mismatch = (v_gas - v_film).cwiseAbs().maxCoeff();
        cs.film_face_velocity_max = v_film.cwiseAbs().maxCoeff();
      }
      cs.gas_side_work = gas_side_work;
      range.update(integrator.u());
      film.max_slope_rad = std::max(film.max_slope_rad, range.max_slope_rad());
      film.max_surface_strain
          = std::max(film.max_surface_strain, range.max_surface_strain());
      cs.fluid_work = fluid_work;
      cs.film_energy = energy();
      cs.dissipation = dissipation;
      res.steps.push_back(cs);
      record(t_next);
      if (field_interval > 0 && n % field_interval == 0)
        snapshot(t_next);
      fr.time.push_back(t_next);
      fr.subiterations.push_back(subiterations);
      fr.step_residual.push_back(last_fluid.residual_max);
      fr.step_converged.push_back(last_fluid.converged);
      fr.iterations += subiterations;
      fr.residual = last_fluid.residual;
      record_wall_forces(s, solver, fr);
      {
        const auto gas = solver.wall_force(wall.name).total();
        const double inertia = dot(inertia_weights.vec(), integrator.a());
        res.clamp_force.push_back({gas[0], gas[2] - inertia});
        modal_q.push_back(dot(m_phi.vec(), integrator.u()));
        modal_g.push_back(dot(modes[0].shape.vec(), f_fluid.vec()));
      }
      const fluid::GridQuality q = solver.grid().quality();
      auto& w = fr.grid_quality_worst;
      w.min_volume = std::min(w.min_volume, q.min_volume);
      w.max_skewness = std::max(w.max_skewness, q.max_skewness);
      w.max_aspect_change = std::max(w.max_aspect_change, q.max_aspect_change);
      // a checkpoint when due; a user's SIGINT or SIGTERM (lcefsi run
      // catches them): every rank stops after this step, which is kept
      if (const int sig = end_of_step(checkpoints, "coupled", n, t_next, state))
      {
        mark_interrupted(res, sig, n, n_steps, t_next, checkpoints);
        break;
      }
      if (std::chrono::steady_clock::now() - last_report
          > std::chrono::seconds(5))
      {
        last_report = std::chrono::steady_clock::now();
        // the time left at the mean cost of the steps so far
        const double elapsed
            = std::chrono::duration<double>(last_report - loop_start).count();
        const double left = elapsed / n * (n_steps - n);
        log::info("coupled: step {} of {}, t = {:.6g} s, {} coupling "
                  "iterations (residual {:.2e}), {} fluid sub-iterations, tip "
                  "{:.4e} m; {:.0f} s so far, about {:.0f} s left",
                  n, n_steps, t_next, cs.iterations, cs.relative_residual,
                  subiterations, pr.tip_displacement.back(), elapsed, left);
      }
    }
  }
  catch (const Divergence& e)
  {
    // keep the histories so far; the caller writes them and says
    // completed: false
    res.completed = false;
    res.failure = e.what();
    log::error("{}", e.what());
    // back to the last accepted step: its fields are finite, the failed
    // trial's need not be
    solver.reject_step();
    integrator.reject_step();
  }
  film.steps = static_cast<long>(res.steps.size());
  fr.converged = res.fluid_unconverged_steps == 0;
  res.fluid_work_j = fluid_work;
  res.fluid_work_gas_side_j = gas_side_work;
  res.photo_work_j = photo_work;
  res.structural_dissipation_j = dissipation;
  res.film_energy_change_j
      = res.steps.empty() ? 0.0 : res.steps.back().film_energy - energy0;

  // statistics over the analysis window (the second half of the run
  // unless the scene starts it)
  if (!res.steps.empty())
  {
    double sum_it = 0.0, sum_sub = 0.0;
    for (const auto& c : res.steps)
    {
      sum_it += c.iterations;
      sum_sub += c.fluid_subiterations;
      res.coupling_iterations_max
          = std::max(res.coupling_iterations_max, c.iterations);
    }
    res.coupling_iterations_mean = sum_it / res.steps.size();
    res.fluid_subiterations_mean = sum_sub / res.steps.size();
    film_statistics(s, light, pr, film);
    const auto [t0, t1] = film.steady_window_s;
    fr.analysis_window_s = {t0, t1};
    {
      // the velocity mismatch over the window, against the film's largest
      // face velocity there
      double mismatch = 0.0, scale = 0.0;
      for (const auto& c : res.steps)
        if (c.time >= t0 - 1e-9 * dt && c.time <= t1 + 1e-9 * dt)
        {
          mismatch = std::max(mismatch, c.interface_velocity_mismatch);
          scale = std::max(scale, c.film_face_velocity_max);
        }
      if (scale > 0.0)
        res.interface_velocity_mismatch = mismatch / scale;
      else
        film.not_computed["interface_velocity_mismatch"]
            = "the film did not move in the window";
    }
    // where the photo work of the window's whole light periods went
    if (film.photo_work_per_cycle_j)
    {
      const double cycles = std::round((t1 - t0) * film.light_frequency_hz);
      const auto i0 = static_cast<std::size_t>(std::llround(t0 / dt));
      auto at = [&](std::size_t i, auto member, double initial)
      { return i == 0 ? initial : res.steps[i - 1].*member; };
      const std::size_t i1 = res.steps.size();
      const double on_gas = -(at(i1, &CouplingStep::fluid_work, 0.0)
                              - at(i0, &CouplingStep::fluid_work, 0.0));
      const double damped = at(i1, &CouplingStep::dissipation, 0.0)
                            - at(i0, &CouplingStep::dissipation, 0.0);
      const double change = at(i1, &CouplingStep::film_energy, energy0)
                            - at(i0, &CouplingStep::film_energy, energy0);
      const double on_gas_gas_side
          = -(at(i1, &CouplingStep::gas_side_work, 0.0)
              - at(i0, &CouplingStep::gas_side_work, 0.0));
      const double photo = *film.photo_work_per_cycle_j * cycles;
      res.fluid_work_per_cycle_j = on_gas / cycles;
      res.fluid_work_gas_side_per_cycle_j = on_gas_gas_side / cycles;
      if (s.effects.coupling != Coupling::OneWay)
        res.interface_energy_error = (on_gas - on_gas_gas_side) / photo;
      else
        film.not_computed["interface_energy_error"]
            = "one-way coupling: the film does not feel the gas";
      res.structural_dissipation_per_cycle_j = damped / cycles;
      res.efficiency = on_gas / photo;
      res.energy_balance_error = (change - (photo - on_gas - damped)) / photo;
      gas_load_statistics(s, film, modes[0], pr.time, modal_q, modal_g, res);
    }
    else
    {
      for (const char* k :
           {"fluid_work_per_cycle_j", "structural_dissipation_per_cycle_j",
            "efficiency", "energy_balance_error",
            "fluid_work_gas_side_per_cycle_j", "interface_energy_error",
            "clamp_force_x_mean_n", "clamp_force_x_amplitude_n",
            "clamp_force_z_mean_n", "clamp_force_z_amplitude_n",
            "added_mass_ratio", "gas_damping_ratio", "fluid_resonance_hz",
            "quality_factor", "gas_quality_factor"})
        film.not_computed[k] = film.not_computed.count("photo_work_per_cycle_j")
                                   ? film.not_computed["photo_work_per_cycle_j"]
                                   : "no photo work in the window";
      if (film.ring_down)
        ring_down_load(s, film, modes[0], res);
    }
    wall_statistics(fr, t0, t1);
  }
  fr.grid = grid;
  fr.field = solver.gather();
  total.stop();
  film.wall_time_s = {{"setup", t_setup.seconds()},
                      {"fluid", t_fluid.seconds()},
                      {"plate", t_plate.seconds()},
                      {"mesh_motion", t_mesh.seconds()},
                      {"total", total.seconds()}};
  fr.wall_time_s = film.wall_time_s;
  return res;
}

} // namespace lcefsi::driver

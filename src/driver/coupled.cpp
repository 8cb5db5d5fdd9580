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
#include "driver/checkpoint_state.h"
#include "driver/ledger.h"
#include "driver/participants.h"
#include "driver/scheme.h"
#include "driver/shared.h"
#include "fluid/FluidSolver.h"
#include "mesh_motion/MeshMover.h"
#include "plate/Plate.h"
#include "plate/modes.h"

#include <chrono>
#include <cmath>
#include <complex>
#include <numbers>
#include <span>

namespace lcefsi::driver
{
using namespace lcefsi::scene;

namespace
{
using dolfinx::la::petsc::Vector;

/// Where the film lies on the fluid grid: its plate body as snapped (the
/// internal wall that moves with the grid), the interface surface of the
/// map (its clamp corner the wall's first node) and the mover's surface
/// @throws lcefsi::Error when the snapped wall is not the film's size
struct FilmOnGrid
{
  fluid::InternalWall wall;
  coupling::InterfaceSurface surface;
  mesh_motion::MovingSurface moving;

  FilmOnGrid(const Scene& s, FluidSetup& setup, const plate::Plate& plate)
  {
    const FluidBody& body = *film_bodies(s).at(0);
    fluid::InternalWall* w = nullptr;
    for (auto& iw : setup.p.internal_walls)
      if (iw.name == body.name)
        w = &iw;
    LCEFSI_CHECK(w, "{}: no plate body is the film", s.file.string());
    w->moving = true;
    wall = *w;
    surface.direction = wall.direction;
    surface.index = wall.index;
    surface.range = wall.range;
    surface.span = setup.cells[1] == 1;
    surface.mirror = s.coupling.film_copies() == 2;
    auto node = [&](std::int64_t p, std::int64_t q)
    {
      const auto c = coupling::surface_node(surface, p, q);
      return setup.nodes(c[0], c[1], c[2]);
    };
    surface.origin = node(0, 0);
    // the snapped wall must be the film's length (and width in 3-D; half
    // of it with a symmetry plane)
    const int a1 = (wall.direction + 1) % 3, a2 = (wall.direction + 2) % 3;
    const auto x0 = surface.origin;
    const auto x1 = node(wall.range[0][1] - wall.range[0][0],
                         wall.range[1][1] - wall.range[1][0]);
    const auto [length, width] = plate.extent();
    const double on_grid = surface.mirror ? 0.5 * width : width;
    // the half beyond ymin's plane: the film frame's corner (0, 0) is the
    // mirror image's, half a width below the plane
    if (s.coupling.symmetry_face == 2)
      surface.origin[a2] -= 0.5 * width;
    LCEFSI_CHECK(
        std::abs(x1[a1] - x0[a1] - length) <= 1e-6 * length
            && (surface.span
                || std::abs(x1[a2] - x0[a2] - on_grid) <= 1e-6 * width),
        "{}: the film's plate body '{}' lies on the grid lines from "
        "({:.6g}, {:.6g}) m to ({:.6g}, {:.6g}) m, not on the film's "
        "{} m x {} m (film.length, film.width, half of it with a "
        "symmetry plane); allowed: a body on "
        "grid lines (refine fluid.grid.cells or move the body)",
        s.file.string(), wall.name, x0[a1], x0[a2], x1[a1], x1[a2], length,
        on_grid);
    moving.direction = wall.direction;
    moving.index = wall.index;
    for (int t = 0; t < 2; ++t)
      moving.range[t] = {wall.range[t][0], wall.range[t][1]};
  }
};

/// The fluid participant of the coupled run: the fluid on its grid, the
/// mover that carries the grid with the film's interface displacement, and
/// the film wall's face loads handed to the film through the map.
class GasSide
{
public:
  GasSide(const Scene& s, FluidParticipant& fluid,
          mesh_motion::MeshMover& mover, const coupling::InterfaceMap& map,
          const std::string& wall, FluidRunResult& r, Vector load,
          Vector load_n)
      : _s(s), _fluid(fluid), _mover(mover), _map(map), _wall(wall), _r(r),
        _load(std::move(load)), _load_n(std::move(load_n))
  {
    _dp.rtol = s.fluid.subiteration_tolerance;
    _dp.atol = s.fluid.absolute_tolerance;
    _dp.extrapolate = s.fluid.extrapolate;
  }

  /// @brief A new time step n: no solve yet, its sub-iteration limit, the
  /// load of the accepted level kept (the work's trapezoid)
  void begin_step(long n)
  {
    _evaluations = _subiterations = 0;
    _work_units = 0.0;
    _dp.max_subiterations = fluid_subiteration_limit(_s, n);
    LCEFSI_PETSC_CHECK(VecCopy(_load.vec(), _load_n.vec()));
  }
  /// @brief The grid to the interface displacement x and the fluid's step
  /// on it (at most `chunk` sub-iterations if > 0: the interleaved loop)
  void move_and_solve(const Eigen::VectorXd& x, long n, double t, int chunk)
  {
    t_mesh.start();
    mesh_motion::MoveResult mr;
    const fluid::NodeFunction nodes = _mover.move(_map.motion(x), &mr);
    mesh_move_outcome(_s, _mover, mr,
                      fmt::format("at time step {} (t = {:.6g} s), coupling "
                                  "iteration {}",
                                  n, t, _evaluations + 1),
                      _r);
    _fluid.move(nodes);
    t_mesh.stop();
    t_fluid.start();
    _dp.warm_start = _evaluations > 0;
    fluid::DualTimeParameters dq = _dp;
    if (chunk > 0)
      dq.max_subiterations = chunk;
    _last = _fluid.solve_step(_s.time.dt, dq);
    t_fluid.stop();
    ++_evaluations;
    _subiterations += _last.subiterations;
    _work_units += _last.work_units;
  }
  /// @brief The film wall's face loads of the last solve, to the film
  void hand_loads()
  {
    _faces = _fluid.solver().wall_face_forces(_wall);
    _map.plate_load(_map.face_forces(_faces, MPI_COMM_WORLD), _load.vec());
  }
  /// @brief Keep the step: the fluid's level and its histories
  void accept_step(double t)
  {
    _fluid.accept_step();
    _fluid.record(_s, t, _last, _subiterations, _work_units);
  }
  /// @return The power of the gas's forces on the film wall as it moves,
  /// sum F . v over the last solve's faces and wall velocities [W]
  /// @note Collective
  double power() const
  {
    double p = 0.0;
    for (const auto& f : _faces)
      for (int c = 0; c < 3; ++c)
        p += f.force[c] * f.velocity[c];
    MPI_Allreduce(MPI_IN_PLACE, &p, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return _map.copies() * p; // the whole film's, with a symmetry plane
  }
  /// @return The wall velocities the last solve used along the film's
  /// normal, by face row [m/s]
  /// @note Collective
  Eigen::VectorXd wall_velocities() const
  {
    return _map.face_normal_velocities(_faces, MPI_COMM_WORLD);
  }

  /// The gas's load on the film [N], of the last solve and of the accepted
  /// level
  Vec load() const { return _load.vec(); }
  Vec load_n() const { return _load_n.vec(); }
  const fluid::StepResult& last() const { return _last; }
  int subiterations() const { return _subiterations; }
  const fluid::DualTimeParameters& parameters() const { return _dp; }
  FluidParticipant& fluid() { return _fluid; }
  Timer t_fluid, t_mesh;

private:
  const Scene& _s;
  FluidParticipant& _fluid;
  mesh_motion::MeshMover& _mover;
  const coupling::InterfaceMap& _map;
  std::string _wall;
  FluidRunResult& _r;
  Vector _load, _load_n;
  fluid::DualTimeParameters _dp;
  int _evaluations = 0, _subiterations = 0;
  double _work_units = 0.0;
  fluid::StepResult _last;
  std::vector<fluid::FaceForce> _faces;
};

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
/// What a coupled run records beside the participants' own histories: the
/// interface's velocity mismatch, the clamp force, the gas load on the
/// first mode and the field snapshots.
class Diagnostics
{
public:
  Diagnostics(const Scene& s, const FilmParticipant& film,
              const coupling::InterfaceMap& map,
              const fluid::InternalWall& wall, CoupledRunResult& res)
      : _film(film), _map(map), _wall(wall), _res(res),
        _m_phi(wrap(film.plate().create_vector())),
        _inertia_weights(wrap(film.plate().create_vector())),
        _inertia_weights_x(wrap(film.plate().create_vector()))
  {
    // the first mode's modal mass weights M phi, and int rho h N_i dA: the
    // film's inertia force int rho h w'' dA = r^T a
    const plate::Plate& plate = film.plate();
    LCEFSI_PETSC_CHECK(
        MatMult(plate.mass(), film.modes()[0].shape.vec(), _m_phi.vec()));
    plate.pressure_load([](plate::Point) { return 1.0; },
                        _inertia_weights.vec());
    LCEFSI_PETSC_CHECK(
        VecScale(_inertia_weights.vec(), s.film.density * s.film.thickness));
    // and along x, for a film that moves in its plane (else zero)
    LCEFSI_PETSC_CHECK(VecSet(_inertia_weights_x.vec(), 0.0));
    plate.in_plane_load(s.film.density * s.film.thickness,
                        _inertia_weights_x.vec());
    MPI_Comm_rank(MPI_COMM_WORLD, &_rank);
  }

  /// @brief After an accepted step: the wall velocity the fluid used
  /// against the film's (H_f v), the clamp force and the modal load
  /// @note Collective
  void step(CouplingStep& cs, const GasSide& gas, FluidParticipant& fluid)
  {
    // the normal components (a film moving in its plane has its in-plane
    // ones after them)
    const Eigen::VectorXd v_film
        = _map.face_values(_film.v()).head(_map.faces());
    const Eigen::VectorXd v_gas = gas.wall_velocities();
    cs.interface_velocity_mismatch = (v_gas - v_film).cwiseAbs().maxCoeff();
    cs.film_face_velocity_max = v_film.cwiseAbs().maxCoeff();
    // the whole film's (the grid's half twice; the plane's normal
    // components cancel) with a symmetry plane
    const auto force = fluid.solver().wall_force(_wall.name).total();
    const double copies = _map.copies();
    const double inertia = dot(_inertia_weights.vec(), _film.a());
    const double inertia_x = dot(_inertia_weights_x.vec(), _film.a());
    _res.clamp_force.push_back(
        {copies * force[0] - inertia_x, copies * force[2] - inertia});
    modal_q.push_back(dot(_m_phi.vec(), _film.u()));
    modal_g.push_back(dot(_film.modes()[0].shape.vec(), gas.load()));
  }

  /// @brief The fluid and the film at time t for the XDMF series
  /// (output.field_interval; rank 0 keeps them)
  /// @note Collective
  void snapshot(double t, FluidParticipant& fluid)
  {
    std::vector<double> cells = fluid.solver().gather();
    const Eigen::VectorXd d = _map.node_displacements(_film.u());
    if (_rank != 0)
      return;
    FieldSnapshot f;
    f.time = t;
    f.cells = std::move(cells);
    const fluid::Grid& g = fluid.grid();
    const auto& n = g.n_cells();
    f.nodes.reserve(3 * std::size_t(n[0] + 1) * (n[1] + 1) * (n[2] + 1));
    for (std::int64_t k = 0; k <= n[2]; ++k)
      for (std::int64_t j = 0; j <= n[1]; ++j)
        for (std::int64_t i = 0; i <= n[0]; ++i)
          for (double x : g.node(i, j, k))
            f.nodes.push_back(x);
    // the film's surface: the grid nodes the mover put on it
    const auto& sf = _map.surface();
    f.film_n = {sf.range[0][1] - sf.range[0][0] + 1,
                sf.range[1][1] - sf.range[1][0] + 1};
    for (std::int64_t q = 0; q < f.film_n[1]; ++q)
      for (std::int64_t p = 0; p < f.film_n[0]; ++p)
      {
        const auto c = coupling::surface_node(sf, p, q);
        for (double x : g.node(c[0], c[1], c[2]))
          f.film_xyz.push_back(x);
        f.film_w.push_back(d[_map.node_row(c[0], c[1], c[2])]);
      }
    _res.snapshots.push_back(std::move(f));
  }

  /// The modal displacement phi^T M u and gas force phi^T f_gas, a step each
  std::vector<double> modal_q, modal_g;

private:
  const FilmParticipant& _film;
  const coupling::InterfaceMap& _map;
  const fluid::InternalWall& _wall;
  CoupledRunResult& _res;
  Vector _m_phi, _inertia_weights, _inertia_weights_x;
  int _rank = 0;
};

/// light.frequency = "fluid_resonance": the fluid-loaded resonance measured
/// at the vacuum resonance over three light periods (the last two whole
/// ones), then the run lit there
CoupledRunResult fluid_resonance_study(const Scene& s,
                                       const checkpoint::Control* checkpoints)
{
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

/// The fluid's properties in the run's result: density, viscosity, beta,
/// the velocity scale and reference length, the Reynolds number
void fluid_properties(const Scene& s, const FluidSetup& setup,
                      FluidRunResult& fr)
{
  fr.unsteady = fr.moving = true;
  fr.density = setup.p.density;
  fr.viscosity = setup.p.viscosity;
  fr.beta = setup.p.beta;
  fr.velocity_scale = setup.p.velocity_scale;
  fr.reference_length = fluid_reference_length(s);
  fr.reynolds
      = fr.velocity_scale * fr.reference_length * fr.density / fr.viscosity;
}

/// @return The accepted step's record: the scheme's iterations and
/// residual, the fluid's sub-iterations, the works on both sides of the
/// interface so far, the film's energy and the damping's dissipation
CouplingStep coupling_step(double t, const SchemeStep& st, const GasSide& gas,
                           const FilmParticipant& film,
                           const EnergyLedger& ledger)
{
  CouplingStep cs;
  cs.time = t;
  cs.iterations = st.iterations;
  cs.residual = st.residual;
  cs.relative_residual = st.relative_residual;
  cs.converged = st.converged;
  cs.fluid_subiterations = gas.subiterations();
  cs.fluid_converged = gas.last().converged;
  cs.fluid_work = ledger.film_side;
  cs.gas_side_work = ledger.gas_side;
  cs.film_energy = film.energy();
  cs.dissipation = film.dissipation();
  return cs;
}

/// A coupled run's progress line every 5 s on rank 0: the step, the
/// iterations, the tip and the time left at the mean cost so far
class CoupledProgress
{
public:
  explicit CoupledProgress(long n_steps)
      : _n_steps(n_steps), _start(std::chrono::steady_clock::now()),
        _last(_start)
  {
  }
  void report(long n, double t, const CouplingStep& cs, double tip)
  {
    const auto now = std::chrono::steady_clock::now();
    if (now - _last <= std::chrono::seconds(5))
      return;
    _last = now;
    const double elapsed = std::chrono::duration<double>(now - _start).count();
    log::info("coupled: step {} of {}, t = {:.6g} s, {} coupling iterations "
              "(residual {:.2e}), {} fluid sub-iterations, tip {:.4e} m; "
              "{:.0f} s so far, about {:.0f} s left",
              n, _n_steps, t, cs.iterations, cs.relative_residual,
              cs.fluid_subiterations, tip, elapsed,
              elapsed / n * (_n_steps - n));
  }

private:
  long _n_steps;
  std::chrono::steady_clock::time_point _start, _last;
};

/// @brief The policies of a step short of a tolerance: the coupling's and
/// the fluid's (last coupling iteration)
void step_misses(const Scene& s, long n, double t, const SchemeStep& st,
                 const GasSide& gas, CoupledRunResult& res)
{
  if (!st.converged)
  {
    ++res.coupling_unconverged_steps;
    step_short_of_tolerance(
        s.coupling.on_unconverged_step,
        fmt::format("coupling: time step {} (t = {:.6g} s) missed its "
                    "tolerance after {} iterations: residual {:.3e} m, {:.3e} "
                    "of |x~| (coupling.tolerance {:.1e}, absolute {:.1e} m)",
                    n, t, st.iterations, st.residual, st.relative_residual,
                    s.coupling.iteration.rtol, s.coupling.iteration.atol),
        "raise coupling.max_iterations or coupling.tolerance, or set "
        "coupling.on_unconverged_step = \"warn\"");
  }
  if (!gas.last().converged)
  {
    ++res.fluid_unconverged_steps;
    fluid_step_short(s, n, t, gas.last(), gas.parameters(),
                     " (last coupling iteration)");
  }
}

/// @brief The run's numbers over its analysis window (the second half
/// unless the scene starts it): iteration means, the film's statistics,
/// where the photo work went on both sides of the interface, the gas load
/// on the first mode and the velocity mismatch
void window_statistics(const Scene& s, const FilmParticipant& film,
                       const Diagnostics& diag, double energy0,
                       CoupledRunResult& res)
{
  RunResult& fr = res.film;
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
  film_statistics(s, film.light(), fr.probes, fr);
  const auto [t0, t1] = fr.steady_window_s;
  const double dt = s.time.dt;
  res.fluid.analysis_window_s = {t0, t1};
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
      fr.not_computed["interface_velocity_mismatch"]
          = "the film did not move in the window";
  }
  const auto i0 = static_cast<std::size_t>(std::llround(t0 / dt));
  const WindowEnergy w
      = window_energy(res.steps, i0, res.steps.size(), energy0);
  res.interface_energy_error_j = w.on_gas - w.on_gas_gas_side;
  if (fr.photo_work_per_cycle_j)
  {
    // where the photo work of the window's whole light periods went
    const double cycles = std::round((t1 - t0) * fr.light_frequency_hz);
    const double photo = *fr.photo_work_per_cycle_j * cycles;
    res.fluid_work_per_cycle_j = w.on_gas / cycles;
    res.fluid_work_gas_side_per_cycle_j = w.on_gas_gas_side / cycles;
    if (s.effects.coupling != Coupling::OneWay)
      res.interface_energy_error = (w.on_gas - w.on_gas_gas_side) / photo;
    else
      fr.not_computed["interface_energy_error"]
          = "one-way coupling: the film does not feel the gas";
    res.structural_dissipation_per_cycle_j = w.damped / cycles;
    res.efficiency = w.on_gas / photo;
    res.energy_balance_error
        = (w.change - (photo - w.on_gas - w.damped)) / photo;
    gas_load_statistics(s, fr, film.modes()[0], fr.probes.time, diag.modal_q,
                        diag.modal_g, res);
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
      fr.not_computed[k] = fr.not_computed.count("photo_work_per_cycle_j")
                               ? fr.not_computed["photo_work_per_cycle_j"]
                               : "no photo work in the window";
    if (fr.ring_down)
      ring_down_load(s, fr, film.modes()[0], res);
  }
  wall_statistics(res.fluid, t0, t1);
}
/// @brief The run's totals and its window's statistics, the final field
void finish(const Scene& s, const FilmParticipant& film,
            const Diagnostics& diag, FluidParticipant& fluid,
            const EnergyLedger& ledger, double energy0, CoupledRunResult& res)
{
  res.film.steps = static_cast<long>(res.steps.size());
  res.fluid.converged = res.fluid_unconverged_steps == 0;
  res.fluid_work_j = ledger.film_side;
  res.fluid_work_gas_side_j = ledger.gas_side;
  res.photo_work_j = film.photo_work();
  res.structural_dissipation_j = film.dissipation();
  res.film_energy_change_j
      = res.steps.empty() ? 0.0 : res.steps.back().film_energy - energy0;
  if (!res.steps.empty())
    window_statistics(s, film, diag, energy0, res);
  res.fluid.grid = fluid.grid_ptr();
  res.fluid.field = fluid.solver().gather();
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
    return fluid_resonance_study(s, checkpoints);
  CoupledRunResult res;
  FluidRunResult& fr = res.fluid;
  Timer total, t_setup, t_plate;
  total.start();
  t_setup.start();

  // the participants: the film, and the fluid whose film wall moves with
  // the grid, between them the interface map
  FluidSetup setup = fluid_setup(s);
  FilmParticipant film(s, res.film);
  // the linear plate or, in a 2-D section, the geometrically exact strip
  res.film.kinematics_reason = scene::kinematics_choice(s).reason;
  res.film.nonlinear = film.nonlinear();
  log::info("film: {}", res.film.kinematics_reason);
  const FilmOnGrid on_grid(s, setup, film.plate());
  const coupling::InterfaceMap map(film.plate(), on_grid.surface, setup.nodes);
  res.interface_nodes = map.nodes();
  res.interface_faces = map.faces();
  const auto mover = make_mover(s, setup, on_grid.moving);
  FluidParticipant fluid(s, setup, setup.nodes, fr);
  fluid_properties(s, setup, fr);
  fr.grid_quality_worst = fluid.grid().quality();
  log::info("coupled: {} x {} x {} cells, Re {:.6g}, film '{}' on {} node "
            "and {} face rows, {} plate unknowns, coupling {}",
            setup.cells[0], setup.cells[1], setup.cells[2], fr.reynolds,
            on_grid.wall.name, map.nodes(), map.faces(), film.plate().size(),
            to_string(s.effects.coupling));
  if (!on_grid.surface.span)
    res.sader = fluid::stokes::sader_cantilever(
        fr.density, fr.viscosity, s.film.width,
        s.film.density * s.film.thickness * s.film.width,
        film.modes()[0].frequency);
  GasSide gas(s, fluid, *mover, map, on_grid.wall.name, fr,
              wrap(film.plate().create_vector()),
              wrap(film.plate().create_vector()));
  Diagnostics diag(s, film, map, on_grid.wall, res);
  CouplingScheme scheme(s, map.unknowns());
  EnergyLedger ledger;
  const double energy0 = film.energy();
  const int field_interval = s.output.field_interval;
  if (field_interval > 0)
    diag.snapshot(0.0, fluid);
  film.record(0.0);
  t_setup.stop();

  const double dt = s.time.dt;
  const long n_steps
      = static_cast<long>(std::ceil(s.time.end / dt - 1e-9 /* round-off */));
  long n = 1; // the step being solved
  double t = 0.0;
  auto solve_film = [&](Vec load)
  {
    t_plate.start();
    film.solve_step(t, dt, load);
    t_plate.stop();
    return map.node_displacements(film.u());
  };
  const int chunk
      = s.effects.coupling == Coupling::Strong && s.coupling.interleaved
            ? s.coupling.interleaved_subiterations
            : 0;
  // one coupling iteration: the grid to the interface displacement x, the
  // fluid's step on it, its face loads to the film, the film's step: the
  // film's interface displacement x~ (C1)
  const CouplingMaps maps{[&](const Eigen::VectorXd& x)
                          {
                            gas.move_and_solve(x, n, t, chunk);
                            gas.hand_loads();
                            return solve_film(gas.load());
                          },
                          [&] { return solve_film(nullptr); },
                          [&](const Eigen::VectorXd& x)
                          {
                            gas.move_and_solve(x, n, t, 0);
                            gas.hand_loads(); // reported, not applied
                          },
                          [&] { return gas.last().converged; }};

  fluid.solver().start_unsteady(0.0);
  // everything the next step needs, for checkpoints: the film's levels, the
  // fluid's time levels and grids, the mover's last grid, the scheme's
  // secant pairs and predictor history, the gas's load of the last step
  // (the work's trapezoid) and the histories so far
  auto state = [&](auto& ar)
  {
    constexpr bool reading = std::decay_t<decltype(ar)>::reading;
    std::vector<double> load;
    if constexpr (!reading)
      load = petsc::local_values(gas.load());
    film.state(ar);
    ar(load);
    archive::state(ar, fluid.solver());
    archive::state(ar, *mover);
    scheme.state(ar);
    ar(ledger.film_side, ledger.gas_side, diag.modal_q, diag.modal_g, res);
    if constexpr (reading)
      petsc::set_local_values(gas.load(), load, "the fluid load");
  };
  n = resume_from(checkpoints, "coupled", state);
  CoupledProgress progress(n_steps);
  try
  {
    // the coupled time step (docs/theory.md, "Partitioned coupling")
    for (; n <= n_steps; ++n)
    {
      t = n * dt;
      gas.begin_step(n);
      // predict, solve the participants until the interface converges
      const SchemeStep st
          = scheme.solve(maps, n, t, gas.parameters().max_subiterations);
      step_misses(s, n, t, st, gas, res);
      // accept: both participants and the scheme keep the step
      gas.accept_step(t);
      film.accept_step(t, dt);
      scheme.accept(st.x);
      // the interface's energy on both sides
      ledger.add(s.effects.coupling == Coupling::OneWay
                     ? 0.0
                     : film.step_work(gas.load_n(), gas.load()),
                 dt * gas.power());
      CouplingStep cs = coupling_step(t, st, gas, film, ledger);
      diag.step(cs, gas, fluid);
      res.steps.push_back(cs);
      film.record(t);
      if (field_interval > 0 && n % field_interval == 0)
        diag.snapshot(t, fluid);
      // a checkpoint when due; a user's SIGINT or SIGTERM (lcefsi run
      // catches them): every rank stops after this step, which is kept
      if (const int sig = end_of_step(checkpoints, "coupled", n, t, state))
      {
        mark_interrupted(res, sig, n, n_steps, t, checkpoints);
        break;
      }
      progress.report(n, t, cs, res.film.probes.tip_displacement.back());
    }
  }
  catch (const Divergence& e)
  {
    // keep the histories so far; the caller writes them and says
    // completed: false; back to the last accepted step: its fields are
    // finite, the failed trial's need not be
    res.completed = false;
    res.failure = e.what();
    log::error("{}", e.what());
    fluid.reject_step();
    film.reject_step();
  }
  finish(s, film, diag, fluid, ledger, energy0, res);
  total.stop();
  res.film.wall_time_s = {{"setup", t_setup.seconds()},
                          {"fluid", gas.t_fluid.seconds()},
                          {"plate", t_plate.seconds()},
                          {"mesh_motion", gas.t_mesh.seconds()},
                          {"total", total.seconds()}};
  fr.wall_time_s = res.film.wall_time_s;
  return res;
}

} // namespace lcefsi::driver

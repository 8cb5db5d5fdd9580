// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "scene/run.h"
#include "common/Runtime.h"
#include "common/Timer.h"
#include "common/error.h"
#include "common/log.h"
#include "common/petsc.h"
#include "common/signal.h"
#include "common/solver.h"
#include "photo/photostrain.h"
#include "plate/SplinePlate.h"
#include "plate/modes.h"
#include "time/Newmark.h"

#include <chrono>
#include <cmath>
#include <numbers>

namespace lcefsi::scene
{
namespace
{
using dolfinx::la::petsc::Vector;

Vector wrap(Vec v)
{
  return Vector(v, false);
}

double dot(Vec a, Vec b)
{
  PetscScalar s;
  LCEFSI_PETSC_CHECK(VecDot(a, b, &s));
  return s;
}

/// Photo-moment resultant of the scene's film under full light [N].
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

/// Static tip deflection under the load f: K u = f.
double static_tip(const plate::Plate& p, Vec f, plate::Point tip)
{
  Vector u = wrap(p.create_vector());
  dolfinx::la::petsc::KrylovSolver lu(p.comm());
  petsc::make_direct(lu.ksp(), "plate_static_");
  LCEFSI_PETSC_CHECK(KSPSetOperators(lu.ksp(), p.stiffness(), p.stiffness()));
  petsc::solve_checked(lu.ksp(), f, u.vec(), "static photo-bending K u = f");
  return p.evaluate(u.vec(), tip);
}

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
  LCEFSI_CHECK(s.plate.model == PlateModel::Spline,
               "{}: plate.model = \"{}\" is not available in this version",
               s.file.string(), to_string(s.plate.model));
  return std::make_unique<plate::SplinePlate>(g, s.plate.elements);
}

std::vector<double> film_modes_hz(const Scene& scene)
{
  auto p = make_plate(scene);
  std::vector<double> hz;
  for (auto& m : plate::natural_modes(*p, scene.plate.modes))
    hz.push_back(m.frequency);
  return hz;
}

RunResult run(const Scene& s)
{
  LCEFSI_CHECK(s.effects.structure && !s.effects.fluid,
               "{}: this version runs films in vacuum only "
               "(effects.structure = true, effects.fluid = false)",
               s.file.string());
  RunResult r;
  Timer total, t_assembly, t_modes, t_time;
  total.start();

  t_assembly.start();
  auto plate = make_plate(s);
  r.plate_unknowns = plate->size();
  const plate::Point tip = {s.film.length, 0.5 * s.film.width};
  Vector f_photo = wrap(plate->create_vector());
  const auto moment = full_light_moment(s);
  if (s.effects.light)
    plate->photo_moment_load(moment, f_photo.vec());
  t_assembly.stop();

  t_modes.start();
  const auto modes = plate::natural_modes(*plate, s.plate.modes);
  for (auto& m : modes)
    r.modes_hz.push_back(m.frequency);
  t_modes.stop();
  r.damping_ratio_mode1 = s.effects.structural_damping
                              ? 0.5 * s.film.damping * modes[0].omega
                              : 0.0;

  r.light_frequency_hz = s.light.frequency.value_or(modes[0].frequency);
  const photo::LightSchedule light = light_schedule(s, r.light_frequency_hz);
  if (s.effects.light)
    r.tip_static_m = static_tip(*plate, f_photo.vec(), tip);

  // Newmark from rest.
  t_time.start();
  time::NewmarkParameters np;
  np.beta = s.time.newmark_beta;
  np.gamma = s.time.newmark_gamma;
  time::Newmark integrator(plate->mass(), plate->damping(), plate->stiffness(),
                           np);
  Vector u0 = wrap(plate->create_vector()), v0 = wrap(plate->create_vector());
  Vector f = wrap(plate->create_vector());
  const double dt = s.time.dt;
  const long n_steps
      = static_cast<long>(std::ceil(s.time.end / dt - 1e-9 /* round-off */));
  auto load_at = [&](double t)
  {
    LCEFSI_PETSC_CHECK(VecCopy(f_photo.vec(), f.vec()));
    LCEFSI_PETSC_CHECK(VecScale(f.vec(), light.value(t)));
  };
  load_at(0.0);
  integrator.initialize(u0.vec(), v0.vec(), f.vec());

  Probes& pr = r.probes;
  double work = 0.0;
  double fu_prev = dot(f_photo.vec(), integrator.u());
  auto record = [&](double t)
  {
    pr.time.push_back(t);
    pr.tip_displacement.push_back(plate->evaluate(integrator.u(), tip));
    pr.tip_velocity.push_back(plate->evaluate(integrator.v(), tip));
    pr.light.push_back(light.value(t));
    pr.photo_moment_x.push_back(light.value(t) * moment[0]);
    pr.photo_work.push_back(work);
  };
  record(0.0);
  Progress progress(n_steps);
  for (long n = 1; n <= n_steps; ++n)
  {
    const double t = n * dt;
    load_at(t);
    const int it = integrator.step(dt, f.vec());
    // Work of the photo load, trapezoid in time: f(t) = s(t) F_ph.
    const double fu = dot(f_photo.vec(), integrator.u());
    work += 0.5 * (light.value(t - dt) + light.value(t)) * (fu - fu_prev);
    fu_prev = fu;
    r.newton_iterations_max = std::max(r.newton_iterations_max, it);
    r.newton_residual_max
        = std::max(r.newton_residual_max, integrator.last_residual());
    record(t);
    progress.update(n, t, it, integrator.last_residual());
  }
  r.steps = n_steps;
  t_time.stop();

  // Steady window: the whole light periods in the second half of the run.
  const double t_end = pr.time.back();
  const double period = 1.0 / r.light_frequency_hz;
  const bool periodic = s.effects.light
                        && (light.kind == photo::ScheduleKind::Sine
                            || light.kind == photo::ScheduleKind::Pulse);
  double t0 = 0.5 * t_end;
  bool have_window = false;
  if (periodic)
  {
    const double k = std::floor(0.5 * t_end / period + 1e-9);
    have_window = k >= 1;
    if (have_window)
      t0 = t_end - k * period;
    else
      log::warn("the run ({:.4g} s) is shorter than two light periods "
                "({:.4g} s): no steady period, phase or work per cycle",
                t_end, 2 * period);
  }
  r.steady_window_s = {t0, t_end};
  const auto [lo, hi] = signal::range(pr.time, pr.tip_displacement, t0, t_end);
  r.tip_half_swing_m = 0.5 * (hi - lo);
  r.tip_amplitude_m = r.tip_half_swing_m;
  r.tip_mean_m = 0.5 * (hi + lo);
  if (have_window)
  {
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
    r.period_s = signal::crossing_period(pr.time, pr.tip_displacement, h.mean,
                                         t0, t_end);
    // Cumulative work at the window ends (sampled at the steps).
    auto work_at = [&](double t)
    {
      const auto i = static_cast<std::size_t>(std::llround(t / dt));
      return pr.photo_work[std::min(i, pr.photo_work.size() - 1)];
    };
    r.photo_work_per_cycle_j
        = (work_at(t_end) - work_at(t0)) / std::round((t_end - t0) / period);
  }
  total.stop();
  r.wall_time_s = {{"assembly", t_assembly.seconds()},
                   {"modes", t_modes.seconds()},
                   {"time_integration", t_time.seconds()},
                   {"total", total.seconds()}};
  return r;
}

} // namespace lcefsi::scene

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <vector>

/// The energy ledger of a coupled run (driver-internal).
namespace lcefsi::driver
{

/// @brief The works at the film-gas interface, summed step by step on both
/// sides [J]: the gas's work on the film as the film receives it (the
/// trapezoid (f_n + f_(n+1)) / 2 . du of the film's gas load over its
/// displacement increment) and as the gas does it (dt F . v of the fluid's
/// wall-face forces and the wall velocities its residual used). Their
/// difference is the energy the partitioned coupling creates or destroys
/// (Piperno & Farhat, Comput. Methods Appl. Mech. Engrg. 190, 2001): the
/// interface residual's, and the two time integrators'. It is zero by no
/// construction: each side is summed from its own solver's quantities.
struct EnergyLedger
{
  double film_side = 0.0;
  double gas_side = 0.0;
  /// @brief One accepted step's works on the two sides [J]
  void add(double film_side_step, double gas_side_step)
  {
    film_side += film_side_step;
    gas_side += gas_side_step;
  }
};

/// The energy over a window of a run's steps [J] (differences of the
/// cumulative values at its ends): the photo work is the caller's.
struct WindowEnergy
{
  /// The work the film does on the gas, on the film's side and on the
  /// gas's: the gas's as the trapezoid of its power P = F . v over the
  /// window's steps, the film side's quadrature. (The step sums dt P_(n+1)
  /// of gas_side_work differ from it by (dt / 2) (P(t1) - P(t0)), an end
  /// term of the quadrature, first order in dt where the window is not a
  /// whole period: on Wall's flap 4.3e-2 of its energy at dt = 5e-3 s,
  /// which it was, and not an interface error: docs/interface_energy.md.)
  double on_gas = 0.0, on_gas_gas_side = 0.0;
  /// The structural damping's dissipation and the film's energy change
  double damped = 0.0, change = 0.0;
};

/// @return The window's energy from steps i0 to i1 (indices into the
/// cumulative series, 0 the initial state): `Step` has time (at its end),
/// fluid_work, gas_side_work, dissipation and film_energy (cumulative, the
/// work of the gas on the film); energy0 is the film's initial energy. The
/// initial state is at rest (no power)
template <class Step>
WindowEnergy window_energy(const std::vector<Step>& steps, std::size_t i0,
                           std::size_t i1, double energy0)
{
  auto at = [&](std::size_t i, auto member, double initial)
  { return i == 0 ? initial : steps[i - 1].*member; };
  WindowEnergy w;
  w.on_gas = -(at(i1, &Step::fluid_work, 0.0) - at(i0, &Step::fluid_work, 0.0));
  // the gas's power at the end of step k (k = 0: the initial state)
  auto power = [&](std::size_t k)
  {
    if (k == 0)
      return 0.0;
    const double dt = steps[k - 1].time - (k == 1 ? 0.0 : steps[k - 2].time);
    return (at(k, &Step::gas_side_work, 0.0)
            - at(k - 1, &Step::gas_side_work, 0.0))
           / dt;
  };
  for (std::size_t k = i0 + 1; k <= i1; ++k)
  {
    const double dt = steps[k - 1].time - (k == 1 ? 0.0 : steps[k - 2].time);
    w.on_gas_gas_side -= 0.5 * dt * (power(k - 1) + power(k));
  }
  w.damped = at(i1, &Step::dissipation, 0.0) - at(i0, &Step::dissipation, 0.0);
  w.change = at(i1, &Step::film_energy, energy0)
             - at(i0, &Step::film_energy, energy0);
  return w;
}

} // namespace lcefsi::driver

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "driver/scheme.h"
#include "common/error.h"
#include "coupling/interface_vector.h"

#include <fmt/format.h>

namespace lcefsi::driver
{

CouplingScheme::CouplingScheme(const scene::Scene& s, std::int64_t n_interface)
    : _kind(s.effects.coupling), _p(s.coupling.iteration),
      _interleaved(s.effects.coupling == scene::Coupling::Strong
                   && s.coupling.interleaved),
      _chunk(s.coupling.interleaved_subiterations),
      _order(s.coupling.predictor_order), _history{Eigen::VectorXd::Zero(
                                              n_interface)}
{
  if (_kind == scene::Coupling::Strong)
    _acceleration = coupling::make_acceleration(_p, MPI_COMM_SELF);
}

Eigen::VectorXd CouplingScheme::predict() const
{
  // the extrapolated interface displacement of the next step from the last
  // accepted ones, at order p or less when fewer are known: 0: d_n; 1:
  // 2 d_n - d_(n-1); 2: 3 d_n - 3 d_(n-1) + d_(n-2)
  const auto& d = _history;
  switch (std::min<int>(_order, static_cast<int>(d.size()) - 1))
  {
  case 1:
    return 2.0 * d[0] - d[1];
  case 2:
    return 3.0 * d[0] - 3.0 * d[1] + d[2];
  default:
    return d[0];
  }
}

SchemeStep CouplingScheme::solve(const CouplingMaps& maps, long n, double t,
                                 int fluid_budget)
{
  SchemeStep st;
  const Eigen::VectorXd x0 = predict();
  switch (_kind)
  {
  case scene::Coupling::OneWay:
    // the film alone, then the gas it moves
    st.x = maps.film_alone();
    maps.fluid_alone(st.x);
    st.iterations = 1;
    break;
  case scene::Coupling::Weak:
    st.x = maps.fluid_then_film(x0);
    st.iterations = 1;
    st.residual = coupling::norm(st.x - x0, MPI_COMM_SELF);
    break;
  case scene::Coupling::Strong:
  default:
  {
    coupling::IterationResult it;
    try
    {
      if (!_interleaved)
        it = coupling::iterate(maps.fluid_then_film, x0, *_acceleration, _p,
                               MPI_COMM_SELF, {}, &_history.front());
      else
      {
        // the fluid's sub-iteration budget of the step over the chunk,
        // and then the coupling's own limit
        coupling::CouplingParameters cp = _p;
        cp.max_iterations += (fluid_budget + _chunk - 1) / _chunk;
        it = coupling::iterate(maps.fluid_then_film, x0, *_acceleration, cp,
                               MPI_COMM_SELF, maps.fluid_converged,
                               &_history.front());
      }
    }
    catch (const Divergence& e)
    {
      throw Divergence(fmt::format("coupling: time step {} (t = {:.6g} s): {}",
                                   n, t, e.what()));
    }
    st.x = it.x;
    st.iterations = it.iterations;
    st.residual = it.residuals.back();
    // interleaved: an interface that met (C8) while the fluid used up its
    // budget is the fluid's miss (its own on_unconverged_step decides)
    st.converged
        = it.converged
          || (_interleaved && !maps.fluid_converged() && it.interface_met);
    break;
  }
  }
  // relative to what the tolerance measures against
  const double xn
      = coupling::norm(_p.reference == coupling::ToleranceReference::Increment
                           ? Eigen::VectorXd(st.x - _history.front())
                           : st.x,
                       MPI_COMM_SELF);
  st.relative_residual = xn > 0.0 ? st.residual / xn : 0.0;
  return st;
}

void CouplingScheme::accept(const Eigen::VectorXd& x)
{
  _history.push_front(x);
  if (_history.size() > 3)
    _history.pop_back();
}

} // namespace lcefsi::driver

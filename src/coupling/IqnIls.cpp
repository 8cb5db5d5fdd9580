// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "coupling/IqnIls.h"
#include "common/archive.h"
#include "common/error.h"
#include "coupling/interface_vector.h"

#include <Eigen/Dense>
#include <fmt/format.h>
#include <limits>
#include <utility>

namespace lcefsi::coupling
{
namespace
{
/// A column whose part orthogonal to the kept ones is below this fraction
/// of its norm is dependent within the round-off of CGS2, which leaves Q
/// orthogonal to a small multiple of the machine epsilon (Giraud et al.
/// 2005, Numer. Math. 101:87); dropped whatever the filter
constexpr double round_off_dependence
    = 100.0 * std::numeric_limits<double>::epsilon();

/// A column with the step it came from: 0 = this step, s = s-th past step
struct Tagged
{
  int step;
  Eigen::VectorXd v, w;
};
} // namespace

IqnIls::IqnIls(const CouplingParameters& p, MPI_Comm comm)
    : _omega(p.initial_relaxation), _max_columns(p.max_columns),
      _reuse_steps(p.reuse_steps), _filter(p.filter),
      _epsilon(p.filter_epsilon), _comm(comm)
{
  validate(p);
}

std::string IqnIls::name() const
{
  return fmt::format("iqn-ils (reuse {}, {} {:g})", _reuse_steps,
                     to_string(_filter), _epsilon);
}

void IqnIls::factorize(Eigen::MatrixXd& q, Eigen::MatrixXd& r,
                       Eigen::MatrixXd& w)
{
  // Flatten storage, newest first, cut to the column limit (the oldest go).
  std::vector<Tagged> flat;
  for (auto& c : _current)
    flat.push_back({0, std::move(c.v), std::move(c.w)});
  for (std::size_t s = 0; s < _past.size(); ++s)
    for (auto& c : _past[s])
      flat.push_back({static_cast<int>(s) + 1, std::move(c.v), std::move(c.w)});
  if (flat.size() > static_cast<std::size_t>(_max_columns))
    flat.resize(_max_columns);

  const Eigen::Index n_local = flat.empty() ? 0 : flat.front().v.size();
  bool rebuild = true;
  while (rebuild)
  {
    rebuild = false;
    q.resize(n_local, static_cast<Eigen::Index>(flat.size()));
    r.setZero(static_cast<Eigen::Index>(flat.size()),
              static_cast<Eigen::Index>(flat.size()));
    std::vector<Tagged> kept;
    for (auto& c : flat)
    {
      const Eigen::Index m = static_cast<Eigen::Index>(kept.size());
      Eigen::VectorXd v = c.v;
      const double norm_v = norm(v, _comm);
      Eigen::VectorXd h = Eigen::VectorXd::Zero(m);
      if (m > 0)
      {
        // CGS2: project out the kept directions twice
        for (int pass = 0; pass < 2; ++pass)
        {
          const Eigen::VectorXd hp = transpose_product(q.leftCols(m), v, _comm);
          v -= q.leftCols(m) * hp;
          h += hp;
        }
      }
      const double norm_orth = norm(v, _comm);
      bool drop = !(norm_orth > round_off_dependence * norm_v);
      if (_filter == QrFilter::Qr2 && m > 0)
        drop = drop || norm_orth < _epsilon * norm_v;
      if (drop)
      {
        ++_n_filtered;
        continue;
      }
      r.col(m).head(m) = h;
      r(m, m) = norm_orth;
      q.col(m) = v / norm_orth;
      kept.push_back(std::move(c));
    }
    const Eigen::Index m = static_cast<Eigen::Index>(kept.size());
    q.conservativeResize(n_local, m);
    r.conservativeResize(m, m);
    flat = std::move(kept);

    if (_filter == QrFilter::Qr1)
    {
      // drop the first column i > 0 with |R_ii| < epsilon ||R||_F, then
      // factorise again (the later R_jj change)
      const double limit = _epsilon * r.norm();
      for (Eigen::Index i = 1; i < m; ++i)
      {
        if (std::abs(r(i, i)) < limit)
        {
          flat.erase(flat.begin() + i);
          ++_n_filtered;
          rebuild = true;
          break;
        }
      }
    }
  }

  w.resize(n_local, static_cast<Eigen::Index>(flat.size()));
  for (std::size_t j = 0; j < flat.size(); ++j)
    w.col(static_cast<Eigen::Index>(j)) = flat[j].w;

  // Back to storage; a past step whose columns were all dropped stays as an
  // empty entry, so it still counts towards reuse_steps.
  for (auto& s : _past)
    s.clear();
  _current.clear();
  for (auto& c : flat)
  {
    Column col{std::move(c.v), std::move(c.w)};
    if (c.step == 0)
      _current.push_back(std::move(col));
    else
      _past[c.step - 1].push_back(std::move(col));
  }
}

Eigen::VectorXd IqnIls::accelerate(const Eigen::VectorXd& x,
                                   const Eigen::VectorXd& x_tilde)
{
  LCEFSI_ASSERT(x.size() == x_tilde.size(), "x has {} entries, x_tilde {}",
                x.size(), x_tilde.size());
  const Eigen::VectorXd res = x_tilde - x;
  if (!_r_prev)
  {
    // iteration 0: relaxation of the predictor's residual, never reused
    // columns (see the class comment)
    _r_prev = res;
    _x_tilde_prev = x_tilde;
    _n_columns_used = 0;
    return x + _omega * res;
  }
  _current.push_front({res - *_r_prev, x_tilde - *_x_tilde_prev});
  _r_prev = res;
  _x_tilde_prev = x_tilde;

  Eigen::MatrixXd q, r, w;
  factorize(q, r, w);
  _n_columns_used = static_cast<int>(r.cols());
  if (r.cols() == 0)
    // no usable secant information (r^k = r^{k-1}): relax instead
    return x + _omega * res;
  const Eigen::VectorXd rhs = -transpose_product(q, res, _comm);
  const Eigen::VectorXd c = r.triangularView<Eigen::Upper>().solve(rhs);
  return x_tilde + w * c;
}

void IqnIls::end_step(StepOutcome outcome)
{
  if (outcome == StepOutcome::Converged && _reuse_steps > 0)
  {
    _past.push_front(std::move(_current));
    while (_past.size() > static_cast<std::size_t>(_reuse_steps))
      _past.pop_back();
  }
  _current.clear();
  _r_prev.reset();
  _x_tilde_prev.reset();
}

void IqnIls::save(archive::Writer& w) const
{
  w(_n_columns_used, _n_filtered, _past.size());
  for (const auto& step : _past)
  {
    w(step.size());
    for (const Column& c : step)
      w(c.v, c.w);
  }
}

void IqnIls::load(archive::Reader& r)
{
  std::size_t steps = 0;
  r(_n_columns_used, _n_filtered, steps);
  _past.clear();
  _past.resize(steps);
  for (auto& step : _past)
  {
    std::size_t n = 0;
    r(n);
    step.resize(n);
    for (Column& c : step)
      r(c.v, c.w);
  }
  _current.clear();
  _r_prev.reset();
  _x_tilde_prev.reset();
}

} // namespace lcefsi::coupling

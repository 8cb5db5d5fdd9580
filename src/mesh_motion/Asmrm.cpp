// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "mesh_motion/Asmrm.h"
#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lcefsi::mesh_motion
{
namespace
{
Vec3 sub(const Vec3& a, const Vec3& b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 add(const Vec3& a, const Vec3& b)
{
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec3 scale(double s, const Vec3& a)
{
  return {s * a[0], s * a[1], s * a[2]};
}
Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
          a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double norm(const Vec3& a)
{
  return std::sqrt(dot(a, a));
}
} // namespace

Asmrm::Asmrm(NodeFunction initial, std::array<std::int32_t, 3> n_cells,
             std::array<bool, 3> periodic, MovingSurface surface,
             AsmrmParameters parameters)
    : _algebraic(initial, n_cells, periodic, surface, Blend::Index),
      _n(n_cells), _periodic(periodic), _p(parameters)
{
  LCEFSI_CHECK(_p.tolerance > 0.0,
               "mesh motion: ASMRM tolerance {} must be "
               "> 0",
               _p.tolerance);
  LCEFSI_CHECK(_p.max_iterations >= 1,
               "mesh motion: ASMRM iteration limit "
               "{} must be >= 1",
               _p.max_iterations);
  LCEFSI_CHECK(_p.relaxation > 0.0 && _p.relaxation <= 1.0,
               "mesh motion: ASMRM relaxation {}; allowed (0, 1]",
               _p.relaxation);
  const std::int64_t total
      = static_cast<std::int64_t>(_n[0] + 1) * (_n[1] + 1) * (_n[2] + 1);
  _x0.resize(total);
  for (std::int64_t k = 0; k <= _n[2]; ++k)
    for (std::int64_t j = 0; j <= _n[1]; ++j)
      for (std::int64_t i = 0; i <= _n[0]; ++i)
        _x0[id(i, j, k)] = initial(i, j, k);
  for (int d = 0; d < 3; ++d)
    if (_periodic[d])
    {
      C3 top = {0, 0, 0};
      top[d] = _n[d];
      _period[d] = sub(_x0[id(top[0], top[1], top[2])], _x0[id(0, 0, 0)]);
    }
  // nodes the iteration moves: not on a fixed face, not on the moving
  // surface, not a periodic copy, not an extruded plane
  _free.assign(total, 1);
  const int sd = surface.direction;
  // within the surface's transverse node ranges; on the surface itself
  auto in_range = [&](const C3& c)
  {
    bool in = true;
    for (int t = 0; t < 2; ++t)
    {
      const int e = (sd + 1 + t) % 3;
      if (!_periodic[e])
        in &= c[e] >= surface.range[t][0] && c[e] <= surface.range[t][1];
    }
    return in;
  };
  auto on_surface
      = [&](const C3& c) { return c[sd] == surface.index && in_range(c); };
  for (std::int64_t k = 0; k <= _n[2]; ++k)
    for (std::int64_t j = 0; j <= _n[1]; ++j)
      for (std::int64_t i = 0; i <= _n[0]; ++i)
      {
        const C3 c = {i, j, k};
        bool f = true;
        for (int d = 0; d < 3; ++d)
        {
          if (_n[d] == 1)
            f &= c[d] == 0;
          else if (_periodic[d])
            f &= c[d] < _n[d];
          else
            f &= c[d] > 0 && c[d] < _n[d];
        }
        _free[id(i, j, k)] = f && !on_surface(c);
      }
  _surface = surface;
  // a node is a copy if it is the image of another (periodic end, extruded
  // plane); on a domain face of direction d if it is at 0 or n along a
  // non-periodic direction with more than one cell
  auto is_copy = [&](const C3& c)
  {
    for (int d = 0; d < 3; ++d)
      if ((_periodic[d] && c[d] == _n[d]) || (_n[d] == 1 && c[d] == 1))
        return true;
    return false;
  };
  auto on_face = [&](const C3& c, int d)
  { return !_periodic[d] && _n[d] > 1 && (c[d] == 0 || c[d] == _n[d]); };
  // wall layers: the nodes within wall_layers index steps of the surface
  // along its direction, not on a domain face and less than half-way to
  // the face on that side; each follows the surface node it stands on.
  // (A rigid block beyond a film's free edge as well was tried: turning
  // with the edge it swings by its lever and folds the grid at a tip slope
  // of 0.5; translating only, it shears the cells off the edge more than
  // the iteration does.)
  LCEFSI_CHECK(_p.wall_layers >= 0,
               "mesh motion: ASMRM wall layers {} must be >= 0",
               _p.wall_layers);
  const std::int64_t nl = _p.wall_layers;
  for (std::int64_t k = 0; k <= _n[2] && nl > 0; ++k)
    for (std::int64_t j = 0; j <= _n[1]; ++j)
      for (std::int64_t i = 0; i <= _n[0]; ++i)
      {
        const C3 c = {i, j, k};
        const auto q = id(i, j, k);
        if (!_free[q])
          continue;
        const std::int64_t dn = std::abs(c[sd] - surface.index);
        const std::int64_t room
            = c[sd] < surface.index ? surface.index : _n[sd] - surface.index;
        if (dn > nl || 2 * dn >= room || !in_range(c))
          continue;
        C3 p = c;
        p[sd] = surface.index;
        _free[q] = 0;
        _layers.push_back({q, id(p[0], p[1], p[2])});
      }
  // sliding nodes: on planar fixed faces only
  std::array<std::array<Vec3, 2>, 3> normal{};
  std::array<std::array<bool, 2>, 3> planar{};
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2; ++side)
    {
      planar[d][side] = false;
      if (_periodic[d] || _n[d] == 1 || !_p.slide)
        continue;
      const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
      auto corner = [&](std::int64_t a, std::int64_t b)
      {
        C3 c;
        c[d] = side * _n[d];
        c[e1] = a * _n[e1];
        c[e2] = b * _n[e2];
        return _x0[id(c[0], c[1], c[2])];
      };
      const Vec3 nrm = cross(sub(corner(1, 1), corner(0, 0)),
                             sub(corner(0, 1), corner(1, 0)));
      const double size = norm(sub(corner(1, 1), corner(0, 0)));
      if (norm(nrm) <= 1e-12 * size * size)
        continue; // degenerate (a periodic face closes on itself)
      const Vec3 u = scale(1.0 / norm(nrm), nrm);
      const Vec3 origin = corner(0, 0);
      bool flat = true;
      for (std::int64_t b = 0; b <= _n[e2] && flat; ++b)
        for (std::int64_t a = 0; a <= _n[e1] && flat; ++a)
        {
          C3 c;
          c[d] = side * _n[d];
          c[e1] = a;
          c[e2] = b;
          flat = std::abs(dot(sub(_x0[id(c[0], c[1], c[2])], origin), u))
                 <= 1e-10 * size;
        }
      planar[d][side] = flat;
      normal[d][side] = u;
    }
  for (std::int64_t k = 0; k <= _n[2]; ++k)
    for (std::int64_t j = 0; j <= _n[1]; ++j)
      for (std::int64_t i = 0; i <= _n[0]; ++i)
      {
        const C3 c = {i, j, k};
        const auto q = id(i, j, k);
        if (_free[q] || is_copy(c))
          continue;
        if (on_surface(c))
          continue;
        Slider s{q, 0, {}};
        C3 in = c;
        bool all_planar = true, any = false;
        for (int d = 0; d < 3; ++d)
          if (on_face(c, d))
          {
            const int side = c[d] == 0 ? 0 : 1;
            any = true;
            all_planar &= planar[d][side];
            in[d] += side == 0 ? 1 : -1;
            Vec3 u = normal[d][side];
            for (const Vec3& v : s.normals)
              u = sub(u, scale(dot(u, v), v));
            if (norm(u) > 1e-12)
              s.normals.push_back(scale(1.0 / norm(u), u));
          }
        if (!any || !all_planar)
          continue;
        s.inside = id(in[0], in[1], in[2]);
        _sliders.push_back(std::move(s));
      }
  // nodes whose periodic or extruded copies follow them
  _follows = _free;
  for (const Layer& l : _layers)
    _follows[l.node] = 1;
  for (const Slider& sl : _sliders)
    _follows[sl.node] = 1;
  // monitor functions (Eqs. 19-21) of the initial grid at its nodes
  std::array<std::vector<double>, 3> h;
  std::vector<double> vol(total);
  for (int d = 0; d < 3; ++d)
    h[d].assign(total, 0.0);
  for (std::int64_t k = 0; k <= _n[2]; ++k)
    for (std::int64_t j = 0; j <= _n[1]; ++j)
      for (std::int64_t i = 0; i <= _n[0]; ++i)
      {
        std::array<Vec3, 3> a;
        for (int d = 0; d < 3; ++d)
        {
          a[d] = basis(_x0, {i, j, k}, d);
          h[d][id(i, j, k)] = norm(a[d]);
        }
        vol[id(i, j, k)] = dot(a[0], cross(a[1], a[2]));
      }
  for (int m = 0; m < 3; ++m)
  {
    _omega[m].assign(total, 1.0);
    if (_n[m] == 1)
      continue;
    const int m1 = (m + 1) % 3, m2 = (m + 2) % 3;
    for (std::int64_t b = 0; b <= _n[m2]; ++b)
      for (std::int64_t a = 0; a <= _n[m1]; ++a)
      {
        // rho'_m: inverse mean of h_m along this m-line (Eq. 21)
        double mean = 0.0;
        for (std::int64_t s = 0; s <= _n[m]; ++s)
        {
          C3 c;
          c[m] = s;
          c[m1] = a;
          c[m2] = b;
          mean += h[m][id(c[0], c[1], c[2])];
        }
        mean /= static_cast<double>(_n[m] + 1);
        for (std::int64_t s = 0; s <= _n[m]; ++s)
        {
          C3 c;
          c[m] = s;
          c[m1] = a;
          c[m2] = b;
          const auto q = id(c[0], c[1], c[2]);
          _omega[m][q] = (1.0 / mean) * h[m1][q] * h[m1][q] * h[m2][q]
                         * h[m2][q] / vol[q];
        }
      }
  }
  std::vector<double> diag;
  Nodes r0;
  std::vector<std::array<double, 3>> t0(total, {0.0, 0.0, 0.0});
  residual(_x0, r0, diag, &t0);
  _t0 = std::move(t0);
}

Vec3 Asmrm::wrap(C3& c) const
{
  Vec3 shift = {0, 0, 0};
  for (int d = 0; d < 3; ++d)
    if (_periodic[d])
    {
      if (c[d] < 0)
      {
        c[d] += _n[d];
        shift = sub(shift, _period[d]);
      }
      else if (c[d] > _n[d])
      {
        c[d] -= _n[d];
        shift = add(shift, _period[d]);
      }
    }
  return shift;
}

Vec3 Asmrm::node(const Nodes& x, C3 c) const
{
  const Vec3 shift = wrap(c);
  return add(x[id(c[0], c[1], c[2])], shift);
}

Vec3 Asmrm::basis(const Nodes& x, const C3& c, int d) const
{
  // central differences, one-sided on a non-periodic face, the plane
  // offset in an extruded direction
  C3 lo = c, hi = c;
  double w = 0.5;
  if (_n[d] == 1)
  {
    lo[d] = 0;
    hi[d] = 1;
    w = 1.0;
  }
  else if (!_periodic[d])
  {
    lo[d] = std::max<std::int64_t>(lo[d] - 1, 0);
    hi[d] = std::min<std::int64_t>(hi[d] + 1, _n[d]);
    w = 1.0 / static_cast<double>(hi[d] - lo[d]);
  }
  else
  {
    lo[d] -= 1;
    hi[d] += 1;
  }
  return scale(w, sub(node(x, hi), node(x, lo)));
}

void Asmrm::residual(const Nodes& x, Nodes& r, std::vector<double>& diag,
                     std::vector<std::array<double, 3>>* t_out) const
{
  auto at = [&](const C3& c) { return node(x, c); };
  auto omega = [&](int m, C3 c)
  {
    wrap(c);
    return _omega[m][id(c[0], c[1], c[2])];
  };
  auto basis = [&](const C3& c, int d) { return this->basis(x, c, d); };
  // F^mn = (b_m . b_n) / (V omega_m) at the half node between q and q + e_n,
  // b_m = a_(m+1) x a_(m+2) (J g^mn / omega_m of Eq. 18)
  auto flux = [&](const C3& q, int n, std::array<double, 3>& f)
  {
    C3 q1 = q;
    q1[n] += 1;
    std::array<Vec3, 3> a;
    for (int l = 0; l < 3; ++l)
      a[l] = l == n ? sub(at(q1), at(q))
                    : scale(0.5, add(basis(q, l), basis(q1, l)));
    const double v = dot(a[0], cross(a[1], a[2]));
    std::array<Vec3, 3> b;
    for (int l = 0; l < 3; ++l)
      b[l] = cross(a[(l + 1) % 3], a[(l + 2) % 3]);
    for (int m = 0; m < 3; ++m)
      f[m] = dot(b[m], b[n]) / (v * 0.5 * (omega(m, q) + omega(m, q1)));
  };
  r.assign(x.size(), Vec3{0, 0, 0});
  diag.assign(x.size(), 0.0);
  for (std::int64_t k = 0; k <= _n[2]; ++k)
    for (std::int64_t j = 0; j <= _n[1]; ++j)
      for (std::int64_t i = 0; i <= _n[0]; ++i)
      {
        const auto p = id(i, j, k);
        if (!_free[p])
          continue;
        const C3 c = {i, j, k};
        std::array<Vec3, 3> a;
        for (int l = 0; l < 3; ++l)
          a[l] = basis(c, l);
        const double v = dot(a[0], cross(a[1], a[2]));
        std::array<double, 3> t = {0, 0, 0};
        // pseudo-time step of the explicit update from the diffusion of
        // each xi^m (coefficient 1 / omega_m, Eq. 18 being d xi^m / d tau =
        // div(grad xi^m / omega_m)): 1 / max_m (2 / omega_m) sum_n g^nn
        double gsum = 0.0;
        for (int n = 0; n < 3; ++n)
          if (_n[n] > 1)
          {
            const Vec3 bn = cross(a[(n + 1) % 3], a[(n + 2) % 3]);
            gsum += dot(bn, bn) / (v * v);
          }
        double dg = 0.0;
        for (int m = 0; m < 3; ++m)
          if (_n[m] > 1)
            dg = std::max(dg, 2.0 * gsum / _omega[m][p]);
        for (int n = 0; n < 3; ++n)
        {
          if (_n[n] == 1)
            continue;
          C3 cm = c;
          cm[n] -= 1;
          std::array<double, 3> fp, fm;
          flux(c, n, fp);
          flux(cm, n, fm);
          for (int m = 0; m < 3; ++m)
            t[m] += (fp[m] - fm[m]) / v;
        }
        if (t_out)
          (*t_out)[p] = t;
        // x_(xi^m) (T^m - T0^m): the initial grid's own T0 subtracted in
        // its covariant components, which turn with the grid
        Vec3 res = {0, 0, 0};
        for (int m = 0; m < 3; ++m)
          if (_n[m] > 1)
            res = add(res, scale(t[m] - (_t0.empty() ? 0.0 : _t0[p][m]), a[m]));
        r[p] = res;
        diag[p] = dg;
      }
}

std::array<Vec3, 3> Asmrm::frame(const Nodes& x, const C3& c) const
{
  // tangents along the surface's two index directions (central inside the
  // surface's range, one-sided at its edges; the plane offset in an
  // extruded direction), orthonormalised, and their normal
  const int sd = _surface.direction;
  std::array<Vec3, 2> a;
  for (int t = 0; t < 2; ++t)
  {
    const int e = (sd + 1 + t) % 3;
    C3 lo = c, hi = c;
    if (_n[e] == 1)
    {
      lo[e] = 0;
      hi[e] = 1;
    }
    else if (_periodic[e])
    {
      lo[e] -= 1;
      hi[e] += 1;
    }
    else
    {
      const auto [r0, r1] = _surface.range[t];
      const std::int64_t b0 = r1 > r0 ? r0 : 0, b1 = r1 > r0 ? r1 : _n[e];
      lo[e] = std::max(lo[e] - 1, b0);
      hi[e] = std::min(hi[e] + 1, b1);
    }
    a[t] = sub(node(x, hi), node(x, lo));
  }
  std::array<Vec3, 3> q;
  q[0] = scale(1.0 / norm(a[0]), a[0]);
  const Vec3 b = sub(a[1], scale(dot(a[1], q[0]), q[0]));
  q[1] = scale(1.0 / norm(b), b);
  q[2] = cross(q[0], q[1]);
  return q;
}

void Asmrm::place_wall_layers(Nodes& x) const
{
  // x holds the displaced surface; a layer node keeps its initial offset
  // from its surface node in the surface's local frame
  auto coords = [&](std::int64_t p)
  {
    const std::int64_t i = p % (_n[0] + 1), j = (p / (_n[0] + 1)) % (_n[1] + 1),
                       k = p / ((_n[0] + 1) * (_n[1] + 1));
    return C3{i, j, k};
  };
  std::int64_t last = -1;
  std::array<Vec3, 3> f0{}, f1{};
  for (const Layer& l : _layers)
  {
    if (l.surface != last)
    {
      const C3 c = coords(l.surface);
      f0 = frame(_x0, c);
      f1 = frame(x, c);
      last = l.surface;
    }
    const Vec3 offset = sub(_x0[l.node], _x0[l.surface]);
    Vec3 p = x[l.surface];

    for (int m = 0; m < 3; ++m)
      p = add(p, scale(dot(f0[m], offset), f1[m]));
    x[l.node] = p;
  }
}

void Asmrm::slide(Nodes& x) const
{
  for (const Slider& s : _sliders)
  {
    Vec3 d = sub(x[s.inside], _x0[s.inside]);
    for (const Vec3& u : s.normals)
      d = sub(d, scale(dot(d, u), u));
    x[s.node] = add(_x0[s.node], d);
  }
}

NodeFunction Asmrm::nodes(const SurfaceMotion& motion, AsmrmResult* result,
                          const NodeFunction& start) const
{
  // start from the given grid or the algebraic mover's
  const NodeFunction guess = start ? start : _algebraic.nodes(motion);
  auto x = std::make_shared<Nodes>(_x0.size());
  for (std::int64_t k = 0; k <= _n[2]; ++k)
    for (std::int64_t j = 0; j <= _n[1]; ++j)
      for (std::int64_t i = 0; i <= _n[0]; ++i)
        (*x)[id(i, j, k)] = guess(i, j, k);
  place_wall_layers(*x);
  slide(*x);
  Nodes r, dx(_x0.size());
  std::vector<double> diag;
  AsmrmResult res;
  for (int it = 1; it <= _p.max_iterations; ++it)
  {
    residual(*x, r, diag);
    double change = 0.0;
    C3 worst = {0, 0, 0};
    for (std::int64_t k = 0; k <= _n[2]; ++k)
      for (std::int64_t j = 0; j <= _n[1]; ++j)
        for (std::int64_t i = 0; i <= _n[0]; ++i)
        {
          const auto p = id(i, j, k);
          if (!_free[p])
            continue;
          // point Jacobi in pseudo time: dx = -alpha (R - R0) / diag
          dx[p] = scale(-_p.relaxation / diag[p], r[p]);
          // local spacing: the shortest node distance to a neighbour
          double h = std::numeric_limits<double>::infinity();
          for (int d = 0; d < 3; ++d)
          {
            if (_n[d] == 1)
              continue;
            C3 c = {i, j, k};
            c[d] += 1;
            if (c[d] > _n[d])
              c[d] = _periodic[d] ? 1 : _n[d] - 1;
            h = std::min(h, norm(sub((*x)[id(c[0], c[1], c[2])], (*x)[p])));
          }
          const double cp = norm(dx[p]) / h;
          if (!(cp <= change))
          {
            change = cp;
            worst = {i, j, k};
          }
        }
    LCEFSI_CHECK(std::isfinite(change) && change < 1.0,
                 "mesh motion: ASMRM diverged at pseudo-time iteration {}: "
                 "node ({}, {}, {}) moved {} times its local spacing",
                 it, worst[0], worst[1], worst[2], change);
    for (std::size_t p = 0; p < x->size(); ++p)
      if (_free[p])
        (*x)[p] = add((*x)[p], dx[p]);
    slide(*x);
    // periodic copies and extruded planes follow
    for (std::int64_t k = 0; k <= _n[2]; ++k)
      for (std::int64_t j = 0; j <= _n[1]; ++j)
        for (std::int64_t i = 0; i <= _n[0]; ++i)
        {
          C3 c = {i, j, k}, src = c;
          bool copy = false;
          for (int d = 0; d < 3; ++d)
          {
            if (_periodic[d] && c[d] == _n[d])
            {
              src[d] = 0;
              copy = true;
            }
            if (_n[d] == 1 && c[d] == 1)
            {
              src[d] = 0;
              copy = true;
            }
          }
          if (!copy)
            continue;
          const auto q = id(src[0], src[1], src[2]);
          const auto p = id(i, j, k);
          if (!_follows[q])
            continue; // a fixed node's copy keeps its own given position
          // the copy keeps its initial offset from its source (the period)
          (*x)[p] = add((*x)[q], sub(_x0[p], _x0[q]));
        }
    res.iterations = it;
    res.change = change;
    if (change < _p.tolerance)
    {
      res.converged = true;
      break;
    }
  }
  if (result)
    *result = res;
  return [x, n = _n](std::int64_t i, std::int64_t j, std::int64_t k)
  { return (*x)[(k * (n[1] + 1) + j) * (n[0] + 1) + i]; };
}

} // namespace lcefsi::mesh_motion

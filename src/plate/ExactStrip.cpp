// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "plate/ExactStrip.h"
#include "common/error.h"

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <optional>

namespace lcefsi::plate
{
namespace
{

/// The local kinematic vector g = (u', w', u'', w'') at a point and the
/// strains it gives, with their gradients and Hessians in g.
struct Kinematics
{
  double stretch, curvature;
  Eigen::Vector4d d_stretch, d_curvature;
  Eigen::Matrix4d h_stretch, h_curvature;
};

/// eps = |r'| - 1 and kappa = (a d - b c) / (a^2 + b^2) of g = (u', w',
/// u'', w''), a = 1 + u', b = w', c = u'', d = w''; the stretch as
/// (2 u' + u'^2 + w'^2) / (|r'| + 1), free of cancellation at small strain.
Kinematics kinematics(const Eigen::Vector4d& g, bool second)
{
  const double a = 1.0 + g[0], b = g[1], c = g[2], d = g[3];
  const double m = a * a + b * b, s = std::sqrt(m), n = a * d - b * c;
  Kinematics k;
  k.stretch = (g[0] * (2.0 + g[0]) + b * b) / (s + 1.0);
  k.curvature = n / m;
  k.d_stretch = {a / s, b / s, 0.0, 0.0};
  const double m2 = m * m;
  k.d_curvature
      = {d / m - 2.0 * a * n / m2, -c / m - 2.0 * b * n / m2, -b / m, a / m};
  if (!second)
    return k;
  const double s3 = s * m, m3 = m2 * m;
  k.h_stretch.setZero();
  k.h_stretch(0, 0) = b * b / s3;
  k.h_stretch(0, 1) = k.h_stretch(1, 0) = -a * b / s3;
  k.h_stretch(1, 1) = a * a / s3;
  auto& h = k.h_curvature;
  h.setZero();
  h(0, 0) = -4.0 * a * d / m2 - 2.0 * n / m2 + 8.0 * a * a * n / m3;
  h(0, 1) = h(1, 0) = 2.0 * (a * c - b * d) / m2 + 8.0 * a * b * n / m3;
  h(1, 1) = 4.0 * b * c / m2 - 2.0 * n / m2 + 8.0 * b * b * n / m3;
  h(0, 2) = h(2, 0) = 2.0 * a * b / m2;
  h(0, 3) = h(3, 0) = 1.0 / m - 2.0 * a * a / m2;
  h(1, 2) = h(2, 1) = -1.0 / m + 2.0 * b * b / m2;
  h(1, 3) = h(3, 1) = -2.0 * a * b / m2;
  return k;
}

/// The beam's irradiance factor on the lit surface z = -h/2 at g: max(0,
/// -e . n_lit), n_lit = (z', -x') / |r'| its outward normal, e = (e_x,
/// e_z) the beam's direction; 1 and no gradient without a beam
struct Incidence
{
  double factor = 1.0;
  Eigen::Vector4d gradient = Eigen::Vector4d::Zero();
};
Incidence incidence(const Eigen::Vector4d& g,
                    const std::optional<std::array<double, 2>>& beam)
{
  Incidence r;
  if (!beam)
    return r;
  const double a = 1.0 + g[0], b = g[1], ex = (*beam)[0], ez = (*beam)[1];
  const double m = a * a + b * b, s = std::sqrt(m), c = ez * a - ex * b;
  r.factor = c / s;
  if (r.factor <= 0.0)
  {
    r.factor = 0.0;
    return r;
  }
  r.gradient[0] = ez / s - c * a / (s * m);
  r.gradient[1] = -ex / s - c * b / (s * m);
  return r;
}

double infinity_norm(const Eigen::VectorXd& v)
{
  return v.size() ? v.lpNorm<Eigen::Infinity>() : 0.0;
}
} // namespace

ExactStrip::ExactStrip(const StripSection& section, int n_intervals)
    : _section(section), _u(section.length > 0.0 ? section.length : 1.0,
                            std::max(n_intervals, 1), false),
      _w(section.length > 0.0 ? section.length : 1.0, std::max(n_intervals, 1),
         true),
      _nu(std::max(n_intervals, 1) + 2), _nw(std::max(n_intervals, 1) + 1)
{
  LCEFSI_CHECK(n_intervals >= 1, "strip: {} intervals; allowed: at least 1",
               n_intervals);
  LCEFSI_CHECK(section.length > 0.0 && std::isfinite(section.length),
               "strip: length {} m; allowed: > 0", section.length);
  LCEFSI_CHECK(section.bending_stiffness > 0.0
                   && std::isfinite(section.bending_stiffness),
               "strip: bending stiffness {} N m; allowed: > 0",
               section.bending_stiffness);
  LCEFSI_CHECK(
      section.axial_stiffness > 0.0 && std::isfinite(section.axial_stiffness),
      "strip: axial stiffness {} N/m; allowed: > 0", section.axial_stiffness);
  LCEFSI_CHECK(section.mass_per_length > 0.0
                   && std::isfinite(section.mass_per_length),
               "strip: mass per length {} kg/m^2; allowed: > 0",
               section.mass_per_length);
  // the basis at the Gauss points, the same for every state
  const double h = _w.spacing();
  for (int e = 0; e < _w.n_intervals(); ++e)
    for (int q = 0; q < 4; ++q)
    {
      _points.push_back(point((e + gauss_x[q]) * h));
      _weights.push_back(gauss_w[q] * h);
    }
  _mass = Matrix::Zero(size(), size());
  for_each_point(
      [&](const Point& p, double weight)
      {
        const double m = weight * _section.mass_per_length;
        for (int i = 0; i < p.nu; ++i)
          for (int j = 0; j < p.nu; ++j)
            _mass(p.iu[i], p.iu[j]) += m * p.u[0][i] * p.u[0][j];
        for (int i = 0; i < p.nw; ++i)
          for (int j = 0; j < p.nw; ++j)
            _mass(_nu + p.iw[i], _nu + p.iw[j]) += m * p.w[0][i] * p.w[0][j];
      });
}

ExactStrip::Point ExactStrip::point(double s) const
{
  Point p;
  for (int d = 0; d < 3; ++d)
  {
    // u: raw positions rho = 0 .. N + 2 (B_{rho - 1}); reduced index 0 is
    // B_0 - 4 B_{-1}, 1 is B_1 - B_{-1}, rho >= 3 is rho - 1
    const auto vu = _u.evaluate(s, d);
    std::array<double, 4> value{};
    std::array<int, 4> index{};
    int count = 0;
    auto add = [&](int i, double v)
    {
      for (int k = 0; k < count; ++k)
        if (index[k] == i)
        {
          value[k] += v;
          return;
        }
      index[count] = i;
      value[count++] = v;
    };
    for (int k = 0; k < vu.count; ++k)
    {
      const int rho = vu.index[k];
      if (rho == 0)
      {
        add(0, -4.0 * vu.value[k]);
        add(1, -1.0 * vu.value[k]);
      }
      else
        add(rho == 1 ? 0 : (rho == 2 ? 1 : rho - 1), vu.value[k]);
    }
    // the same index order for every derivative (the spans are equal)
    if (d == 0)
    {
      p.nu = count;
      p.iu = index;
    }
    for (int k = 0; k < count; ++k)
      p.u[d][k] = value[k];
    const auto vw = _w.evaluate(s, d);
    p.nw = vw.count;
    for (int k = 0; k < vw.count; ++k)
    {
      p.iw[k] = vw.index[k];
      p.w[d][k] = vw.value[k];
    }
  }
  return p;
}

template <class F>
void ExactStrip::for_each_point(F&& f) const
{
  for (std::size_t i = 0; i < _points.size(); ++i)
    f(_points[i], _weights[i]);
}

namespace
{
/// g = (u', w', u'', w'') of the state q at a point.
template <class P>
Eigen::Vector4d local(const P& p, const Eigen::VectorXd& q, int nu)
{
  Eigen::Vector4d g(0.0, 0.0, 0.0, 0.0);
  for (int k = 0; k < p.nu; ++k)
  {
    g[0] += p.u[1][k] * q[p.iu[k]];
    g[2] += p.u[2][k] * q[p.iu[k]];
  }
  for (int k = 0; k < p.nw; ++k)
  {
    g[1] += p.w[1][k] * q[nu + p.iw[k]];
    g[3] += p.w[2][k] * q[nu + p.iw[k]];
  }
  return g;
}
} // namespace

void ExactStrip::gather(const Point& p, Eigen::Matrix<double, 4, 8>& b,
                        std::array<int, 8>& global) const
{
  b.setZero();
  global.fill(0);
  for (int i = 0; i < p.nu; ++i)
  {
    b(0, i) = p.u[1][i];
    b(2, i) = p.u[2][i];
    global[i] = p.iu[i];
  }
  for (int i = 0; i < p.nw; ++i)
  {
    b(1, p.nu + i) = p.w[1][i];
    b(3, p.nu + i) = p.w[2][i];
    global[p.nu + i] = _nu + p.iw[i];
  }
}

double ExactStrip::energy(const Vector& q) const
{
  double u = 0.0;
  const double A = _section.axial_stiffness, D = _section.bending_stiffness;
  for_each_point(
      [&](const Point& p, double weight)
      {
        const Eigen::Vector4d g = local(p, q, _nu);
        const auto k = kinematics(g, false);
        const double phi = incidence(g, _beam).factor;
        const double de = k.stretch - phi * _spontaneous.stretch;
        const double dk = k.curvature - phi * _spontaneous.curvature;
        u += weight * 0.5 * (A * de * de + D * dk * dk);
      });
  return u;
}

double ExactStrip::elastic_energy(const Vector& q) const
{
  double u = 0.0;
  const double A = _section.axial_stiffness, D = _section.bending_stiffness;
  for_each_point(
      [&](const Point& p, double weight)
      {
        const auto k = kinematics(local(p, q, _nu), false);
        u += weight * 0.5
             * (A * k.stretch * k.stretch + D * k.curvature * k.curvature);
      });
  return u;
}

void ExactStrip::internal_force(const Vector& q, Vector& f, Matrix* tangent,
                                Vector* magnitude) const
{
  f = Vector::Zero(size());
  if (magnitude)
    *magnitude = Vector::Zero(size());
  if (tangent)
    *tangent = Matrix::Zero(size(), size());
  const double A = _section.axial_stiffness, D = _section.bending_stiffness;
  for_each_point(
      [&](const Point& p, double weight)
      {
        const Eigen::Vector4d g = local(p, q, _nu);
        const auto k = kinematics(g, tangent != nullptr);
        // the spontaneous strains, scaled by the beam's incidence
        const Incidence in = incidence(g, _beam);
        const double es = in.factor * _spontaneous.stretch,
                     ks = in.factor * _spontaneous.curvature;
        const double n = A * (k.stretch - es);
        const double m = D * (k.curvature - ks);
        // dW/dg and d^2W/dg^2
        const Eigen::Vector4d dw = n * k.d_stretch + m * k.d_curvature;
        const int nl = p.nu + p.nw;
        Eigen::Matrix<double, 4, 8> b;
        std::array<int, 8> global;
        gather(p, b, global);
        const Eigen::Matrix<double, 8, 1> fl = weight * b.transpose() * dw;
        for (int i = 0; i < nl; ++i)
          f[global[i]] += fl[i];
        if (magnitude)
        {
          // the size of the terms summed: A (|eps| + |eps_0|) |deps| +
          // D (|kappa| + |kappa_0|) |dkappa|
          const Eigen::Vector4d t = A * (std::abs(k.stretch) + std::abs(es))
                                        * k.d_stretch.cwiseAbs()
                                    + D * (std::abs(k.curvature) + std::abs(ks))
                                          * k.d_curvature.cwiseAbs();
          const Eigen::Matrix<double, 8, 1> ml
              = weight * b.cwiseAbs().transpose() * t;
          for (int i = 0; i < nl; ++i)
            (*magnitude)[global[i]] += ml[i];
        }
        if (!tangent)
          return;
        // the spontaneous strains are the light's, not varied: with a beam
        // their change with the surface's tilt enters the tangent (not
        // symmetric then)
        const Eigen::Matrix4d hw
            = A * k.d_stretch
                  * (k.d_stretch - _spontaneous.stretch * in.gradient)
                        .transpose()
              + n * k.h_stretch
              + D * k.d_curvature
                    * (k.d_curvature - _spontaneous.curvature * in.gradient)
                          .transpose()
              + m * k.h_curvature;
        const Eigen::Matrix<double, 8, 8> kl = weight * b.transpose() * hw * b;
        for (int i = 0; i < nl; ++i)
          for (int j = 0; j < nl; ++j)
            (*tangent)(global[i], global[j]) += kl(i, j);
      });
}

namespace
{
/// Gonzalez's discrete gradient of a scalar phi(g) over g0 -> g1 in the
/// metric G: dphi(g_mid) + [phi1 - phi0 - dphi(g_mid) . dg] / |dg|_G^2 G dg
/// (so that it dotted with dg is phi1 - phi0), and its derivative in g1.
struct DiscreteGradient
{
  Eigen::Vector4d grad;
  Eigen::Matrix4d dgrad;
};
DiscreteGradient discrete_gradient(double phi0, double phi1,
                                   const Eigen::Vector4d& d_mid,
                                   const Eigen::Matrix4d& h_mid,
                                   const Eigen::Vector4d& d1,
                                   const Eigen::Vector4d& dg,
                                   const Eigen::Vector4d& metric, bool tangent)
{
  DiscreteGradient r{d_mid, Eigen::Matrix4d::Zero()};
  if (tangent)
    r.dgrad = 0.5 * h_mid;
  const Eigen::Vector4d gdg = metric.cwiseProduct(dg);
  const double norm2 = dg.dot(gdg);
  // below |dg|_G ~ 1e-7 the correction is round-off
  if (norm2 <= 1e-14)
    return r;
  const double e = phi1 - phi0 - d_mid.dot(dg), c = e / norm2;
  r.grad += c * gdg;
  if (tangent)
  {
    const Eigen::Vector4d dc = (d1 - d_mid - 0.5 * h_mid * dg) / norm2
                               - 2.0 * e / (norm2 * norm2) * gdg;
    r.dgrad += gdg * dc.transpose();
    r.dgrad += c * metric.asDiagonal().toDenseMatrix();
  }
  return r;
}
} // namespace

void ExactStrip::mean_internal_force(const Vector& q0, const Vector& q1,
                                     Vector& f, Matrix* tangent,
                                     Vector* magnitude) const
{
  f = Vector::Zero(size());
  if (tangent)
    *tangent = Matrix::Zero(size(), size());
  if (magnitude)
    *magnitude = Vector::Zero(size());
  const double A = _section.axial_stiffness, D = _section.bending_stiffness;
  const double h = _w.spacing();
  const Eigen::Vector4d metric(1.0, 1.0, h * h, h * h);
  const bool t = tangent != nullptr;
  for_each_point(
      [&](const Point& p, double weight)
      {
        const Eigen::Vector4d g0 = local(p, q0, _nu), g1 = local(p, q1, _nu);
        const Eigen::Vector4d dg = g1 - g0;
        const auto k0 = kinematics(g0, false), k1 = kinematics(g1, false);
        const auto km = kinematics(0.5 * (g0 + g1), true);
        // the stress resultants averaged over the step (W is quadratic in
        // the strains) and the strains' discrete gradients; a beam's
        // incidence at the midpoint
        const Incidence in = incidence(0.5 * (g0 + g1), _beam);
        const double es = in.factor * _spontaneous.stretch,
                     ks = in.factor * _spontaneous.curvature;
        const double n = A * (0.5 * (k0.stretch + k1.stretch) - es);
        const double m = D * (0.5 * (k0.curvature + k1.curvature) - ks);
        const auto de
            = discrete_gradient(k0.stretch, k1.stretch, km.d_stretch,
                                km.h_stretch, k1.d_stretch, dg, metric, t);
        const auto dk
            = discrete_gradient(k0.curvature, k1.curvature, km.d_curvature,
                                km.h_curvature, k1.d_curvature, dg, metric, t);
        const Eigen::Vector4d grad = n * de.grad + m * dk.grad;
        Eigen::Matrix<double, 4, 8> b;
        std::array<int, 8> global;
        gather(p, b, global);
        const int nl = p.nu + p.nw;
        const Eigen::Matrix<double, 8, 1> fl = weight * b.transpose() * grad;
        for (int i = 0; i < nl; ++i)
          f[global[i]] += fl[i];
        if (magnitude)
        {
          const Eigen::Vector4d size
              = A
                    * (0.5 * (std::abs(k0.stretch) + std::abs(k1.stretch))
                       + std::abs(es))
                    * de.grad.cwiseAbs()
                + D
                      * (0.5 * (std::abs(k0.curvature) + std::abs(k1.curvature))
                         + std::abs(ks))
                      * dk.grad.cwiseAbs();
          const Eigen::Matrix<double, 8, 1> ml
              = weight * b.cwiseAbs().transpose() * size;
          for (int i = 0; i < nl; ++i)
            (*magnitude)[global[i]] += ml[i];
        }
        if (tangent)
        {
          const Eigen::Matrix4d dgrad
              = 0.5 * A * de.grad
                    * (k1.d_stretch - _spontaneous.stretch * in.gradient)
                          .transpose()
                + n * de.dgrad
                + 0.5 * D * dk.grad
                      * (k1.d_curvature - _spontaneous.curvature * in.gradient)
                            .transpose()
                + m * dk.dgrad;
          const Eigen::Matrix<double, 8, 8> kl
              = weight * b.transpose() * dgrad * b;
          for (int i = 0; i < nl; ++i)
            for (int j = 0; j < nl; ++j)
              (*tangent)(global[i], global[j]) += kl(i, j);
        }
      });
}

void ExactStrip::viscous_force(const Vector& q, const Vector& v, double c,
                               Vector& f, Matrix* tangent) const
{
  f = Vector::Zero(size());
  if (tangent)
    *tangent = Matrix::Zero(size(), size());
  const double A = _section.axial_stiffness, D = _section.bending_stiffness;
  for_each_point(
      [&](const Point& p, double weight)
      {
        const auto k = kinematics(local(p, q, _nu), false);
        Eigen::Matrix<double, 4, 8> b;
        std::array<int, 8> global;
        gather(p, b, global);
        const int nl = p.nu + p.nw;
        Eigen::Matrix<double, 8, 1> vl = Eigen::Matrix<double, 8, 1>::Zero();
        for (int i = 0; i < nl; ++i)
          vl[i] = v[global[i]];
        // the strain rates and the viscous resultants
        const Eigen::Vector4d gdot = b * vl;
        const double n = c * A * k.d_stretch.dot(gdot);
        const double m = c * D * k.d_curvature.dot(gdot);
        const Eigen::Matrix<double, 8, 1> fl
            = weight * b.transpose() * (n * k.d_stretch + m * k.d_curvature);
        for (int i = 0; i < nl; ++i)
          f[global[i]] += fl[i];
        if (!tangent)
          return;
        const Eigen::Matrix4d km
            = c
              * (A * k.d_stretch * k.d_stretch.transpose()
                 + D * k.d_curvature * k.d_curvature.transpose());
        const Eigen::Matrix<double, 8, 8> kl = weight * b.transpose() * km * b;
        for (int i = 0; i < nl; ++i)
          for (int j = 0; j < nl; ++j)
            (*tangent)(global[i], global[j]) += kl(i, j);
      });
}

double ExactStrip::photo_work(const Vector& q0, const Vector& q1,
                              SpontaneousStrain e) const
{
  double w = 0.0;
  const double A = _section.axial_stiffness, D = _section.bending_stiffness;
  for_each_point(
      [&](const Point& p, double weight)
      {
        const Eigen::Vector4d g0 = local(p, q0, _nu), g1 = local(p, q1, _nu);
        const auto k0 = kinematics(g0, false), k1 = kinematics(g1, false);
        const double phi = incidence(0.5 * (g0 + g1), _beam).factor;
        w += weight * phi
             * (A * e.stretch * (k1.stretch - k0.stretch)
                + D * e.curvature * (k1.curvature - k0.curvature));
      });
  return w;
}

std::array<double, 2>
ExactStrip::largest_rotation_and_strain(const Vector& q, double thickness) const
{
  // the rotation from the clamp by the curvature's quadrature, unwrapped
  // as rotation() does, at every Gauss point
  std::array<double, 2> r{0.0, 0.0};
  double integral = 0.0;
  const double two_pi = 2.0 * std::numbers::pi;
  for_each_point(
      [&](const Point& p, double weight)
      {
        const Eigen::Vector4d g = local(p, q, _nu);
        const auto k = kinematics(g, false);
        integral += weight * k.curvature;
        const double principal = std::atan2(g[1], 1.0 + g[0]);
        const double theta
            = principal + two_pi * std::round((integral - principal) / two_pi);
        r[0] = std::max(r[0], std::abs(theta));
        r[1] = std::max(r[1], std::abs(k.stretch)
                                  + 0.5 * thickness * std::abs(k.curvature));
      });
  return r;
}

std::array<double, 2> ExactStrip::position(const Vector& q, double s) const
{
  const Point p = point(s);
  std::array<double, 2> r{s, 0.0};
  for (int k = 0; k < p.nu; ++k)
    r[0] += p.u[0][k] * q[p.iu[k]];
  for (int k = 0; k < p.nw; ++k)
    r[1] += p.w[0][k] * q[_nu + p.iw[k]];
  return r;
}

std::array<double, 2> ExactStrip::strains(const Vector& q, double s) const
{
  const auto k = kinematics(local(point(s), q, _nu), false);
  return {k.stretch, k.curvature};
}

double ExactStrip::rotation(const Vector& q, double s) const
{
  // the tangent's angle, unwrapped by the integral of the curvature
  // from the clamp (theta(0) = 0)
  const Eigen::Vector4d g = local(point(s), q, _nu);
  const double principal = std::atan2(g[1], 1.0 + g[0]);
  double integral = 0.0;
  const double h = _w.spacing();
  const int last
      = std::min(static_cast<int>(std::floor(s / h)), _w.n_intervals() - 1);
  for (int e = 0; e <= last; ++e)
  {
    const double b = std::min(h, s - e * h);
    for (int k = 0; k < 4; ++k)
    {
      const double x = e * h + gauss_x[k] * b;
      integral += gauss_w[k] * b
                  * kinematics(local(point(x), q, _nu), false).curvature;
    }
  }
  const double two_pi = 2.0 * std::numbers::pi;
  return principal + two_pi * std::round((integral - principal) / two_pi);
}

ExactStrip::Vector ExactStrip::point_force(double s,
                                           std::array<double, 2> force) const
{
  const Point p = point(s);
  Vector f = Vector::Zero(size());
  for (int k = 0; k < p.nu; ++k)
    f[p.iu[k]] += p.u[0][k] * force[0];
  for (int k = 0; k < p.nw; ++k)
    f[_nu + p.iw[k]] += p.w[0][k] * force[1];
  return f;
}

ExactStrip::Vector
ExactStrip::distributed_force(std::array<double, 2> per_length) const
{
  Vector f = Vector::Zero(size());
  for_each_point(
      [&](const Point& p, double weight)
      {
        for (int k = 0; k < p.nu; ++k)
          f[p.iu[k]] += weight * p.u[0][k] * per_length[0];
        for (int k = 0; k < p.nw; ++k)
          f[_nu + p.iw[k]] += weight * p.w[0][k] * per_length[1];
      });
  return f;
}

void ExactStrip::end_moment(const Vector& q, double moment, Vector& f,
                            Matrix* tangent) const
{
  const Point p = point(_section.length);
  const Eigen::Vector4d g = local(p, q, _nu);
  const double a = 1.0 + g[0], b = g[1], m = a * a + b * b;
  // theta = atan2(b, a): dtheta/d(a, b) = (-b, a) / m
  const double ta = -b / m, tb = a / m;
  for (int k = 0; k < p.nu; ++k)
    f[p.iu[k]] += moment * ta * p.u[1][k];
  for (int k = 0; k < p.nw; ++k)
    f[_nu + p.iw[k]] += moment * tb * p.w[1][k];
  if (!tangent)
    return;
  const double m2 = m * m;
  const double haa = 2.0 * a * b / m2, hab = (b * b - a * a) / m2,
               hbb = -2.0 * a * b / m2;
  for (int i = 0; i < p.nu; ++i)
  {
    for (int j = 0; j < p.nu; ++j)
      (*tangent)(p.iu[i], p.iu[j]) -= moment * haa * p.u[1][i] * p.u[1][j];
    for (int j = 0; j < p.nw; ++j)
    {
      const double v = moment * hab * p.u[1][i] * p.w[1][j];
      (*tangent)(p.iu[i], _nu + p.iw[j]) -= v;
      (*tangent)(_nu + p.iw[j], p.iu[i]) -= v;
    }
  }
  for (int i = 0; i < p.nw; ++i)
    for (int j = 0; j < p.nw; ++j)
      (*tangent)(_nu + p.iw[i], _nu + p.iw[j])
          -= moment * hbb * p.w[1][i] * p.w[1][j];
}

void ExactStrip::pressure_force(const Vector& q,
                                const std::function<double(double)>& pressure,
                                Vector& f, Matrix* tangent) const
{
  const double h = _w.spacing();
  for (int e = 0; e < _w.n_intervals(); ++e)
    for (int k = 0; k < 4; ++k)
    {
      const double s = (e + gauss_x[k]) * h;
      const double pw = pressure(s) * gauss_w[k] * h;
      const Point p = point(s);
      const Eigen::Vector4d g = local(p, q, _nu);
      // (-z', x') . (dx/dq, dz/dq)
      for (int i = 0; i < p.nu; ++i)
        f[p.iu[i]] -= pw * g[1] * p.u[0][i];
      for (int i = 0; i < p.nw; ++i)
        f[_nu + p.iw[i]] += pw * (1.0 + g[0]) * p.w[0][i];
      if (!tangent)
        continue;
      // d/dq: -dz'/dq dx/dq_i + dx'/dq dz/dq_i, subtracted
      for (int i = 0; i < p.nu; ++i)
        for (int j = 0; j < p.nw; ++j)
          (*tangent)(p.iu[i], _nu + p.iw[j]) += pw * p.w[1][j] * p.u[0][i];
      for (int i = 0; i < p.nw; ++i)
        for (int j = 0; j < p.nu; ++j)
          (*tangent)(_nu + p.iw[i], p.iu[j]) -= pw * p.u[1][j] * p.w[0][i];
    }
}

StripStaticSolution solve_static(ExactStrip& strip, const StripLoad& load,
                                 const StripStaticOptions& options)
{
  LCEFSI_CHECK(options.increments >= 1 && options.max_iterations >= 1,
               "strip statics: {} increments, {} iterations; allowed: >= 1",
               options.increments, options.max_iterations);
  const double L = strip.section().length;
  StripStaticSolution sol;
  sol.q = ExactStrip::Vector::Zero(strip.size());
  ExactStrip::Vector fi, fe, r, size;
  ExactStrip::Matrix k;
  for (int inc = 1; inc <= options.increments; ++inc)
  {
    const double lambda = static_cast<double>(inc) / options.increments;
    strip.set_spontaneous({lambda * load.spontaneous.stretch,
                           lambda * load.spontaneous.curvature});
    const ExactStrip::Vector dead = strip.point_force(
        L, {lambda * load.tip_force[0], lambda * load.tip_force[1]});
    auto pressure = [&](double s) { return lambda * load.pressure(s); };
    for (int it = 1;; ++it)
    {
      strip.internal_force(sol.q, fi, &k, &size);
      fe = dead;
      if (load.end_moment != 0.0)
        strip.end_moment(sol.q, lambda * load.end_moment, fe, &k);
      if (load.pressure)
        strip.pressure_force(sol.q, pressure, fe, &k);
      r = fi - fe;
      const double scale = infinity_norm(size) + infinity_norm(fe);
      sol.residual = scale > 0.0 ? infinity_norm(r) / scale : 0.0;
      if (!std::isfinite(sol.residual))
        throw Divergence(fmt::format(
            "strip statics: increment {} of {}, Newton iteration {}: the "
            "residual is not finite",
            inc, options.increments, it));
      if (sol.residual <= options.rtol || infinity_norm(r) == 0.0)
        break;
      if (it > options.max_iterations)
        throw Divergence(fmt::format(
            "strip statics: increment {} of {} did not converge in {} "
            "Newton iterations: residual {:.3e} (backward error; tolerance "
            "{:.1e}); take more increments",
            inc, options.increments, options.max_iterations, sol.residual,
            options.rtol));
      sol.q -= k.partialPivLu().solve(r);
      ++sol.iterations;
    }
  }
  return sol;
}

} // namespace lcefsi::plate

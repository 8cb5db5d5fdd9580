// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

/// Artificial-compressibility kernels (docs/theory.md Sec. 3, Eqs. F1-F11):
/// the flux of paper Eqs. (14)-(16) through a face, its eigen-decomposition,
/// the upwind (Roe-type) face flux and MUSCL reconstruction. Pure inline
/// functions.
namespace lcefsi::fluid::ac
{

/// Q = (p, u1, u2, u3): p is pressure over density [m^2/s^2], u [m/s].
using State = Eigen::Vector4d;
/// A 4 x 4 flux Jacobian block.
using Block = Eigen::Matrix4d;
using Vec3d = Eigen::Vector3d;

/// @brief Inviscid flux E through a face with area vector S [m^2] and grid
/// term kt = (xi_t / J)_f [m^3/s] (0 on a fixed grid): with theta = S.u and
/// U = theta + kt, E = (beta theta, u U + p S)  [m^5/s^3, m^4/s^2].
inline State flux(const State& q, const Vec3d& s, double kt, double beta)
{
  const Vec3d u = q.tail<3>();
  const double theta = s.dot(u);
  const double big_u = theta + kt;
  State e;
  e[0] = beta * theta;
  e.tail<3>() = u * big_u + q[0] * s;
  return e;
}

/// @brief Flux Jacobian A = dE/dQ = [0, beta S^T; S, U I + u S^T], Eq. F2.
inline Block jacobian(const State& q, const Vec3d& s, double kt, double beta)
{
  const Vec3d u = q.tail<3>();
  Block a = Block::Zero();
  a.block<1, 3>(0, 1) = beta * s.transpose();
  a.block<3, 1>(1, 0) = s;
  a.block<3, 3>(1, 1)
      = (s.dot(u) + kt) * Eigen::Matrix3d::Identity() + u * s.transpose();
  return a;
}

/// Eigen-structure of A on a face, Eqs. F3-F5, in normalised variables:
/// the projectors are the rank-one P_+- = r_+- l_+- (kept as their vectors,
/// so that a product with a state costs two dot products, not three 4 x 4
/// matrices) and P_t = I - P_+ - P_-.
struct Spectrum
{
  double area;                    ///< |S|
  double u_hat;                   ///< U / |S|, the double eigenvalue
  double l_plus;                  ///< (m + c') / |S|
  double l_minus;                 ///< (m - c') / |S|
  State r_plus;                   ///< right eigenvector of l_plus
  State r_minus;                  ///< right eigenvector of l_minus
  Eigen::RowVector4d l_plus_row;  ///< its left eigenvector, l r = 1
  Eigen::RowVector4d l_minus_row; ///< likewise

  Block p_plus() const { return r_plus * l_plus_row; }
  Block p_minus() const { return r_minus * l_minus_row; }
  Block p_tangent() const { return Block::Identity() - p_plus() - p_minus(); }
  /// |S| (a I + b P_+ + c P_-)
  Block combination(double a, double b, double c) const
  {
    Block m = b * p_plus() + c * p_minus();
    m.diagonal().array() += a;
    return area * m;
  }
};

/// @brief Spectral projectors of A (Eq. F5): tangent-free, valid for
/// every face orientation. @pre |S| > 0, beta > 0
inline Spectrum spectrum(const State& q, const Vec3d& s, double kt, double beta)
{
  Spectrum r;
  r.area = s.norm();
  const Vec3d n = s / r.area;
  const Vec3d u = q.tail<3>();
  const double th = n.dot(u);
  const double dh = 0.5 * kt / r.area;
  r.u_hat = th + kt / r.area;
  const double mh = r.u_hat - dh;
  const double ch = std::sqrt(mh * mh + beta);
  r.l_plus = mh + ch;
  r.l_minus = mh - ch;
  // right vectors r_+- = (l_+- - Uh, n + (l_+- / beta) u)
  r.r_plus[0] = r.l_plus - r.u_hat;
  r.r_plus.tail<3>() = n + (r.l_plus / beta) * u;
  r.r_minus[0] = r.l_minus - r.u_hat;
  r.r_minus.tail<3>() = n + (r.l_minus / beta) * u;
  // left vectors l_+ = (-l_-, beta n) / (2 ch (ch - dh)), l_- likewise
  const double wp = 1.0 / (2.0 * ch * (ch - dh));
  const double wm = 1.0 / (2.0 * ch * (ch + dh));
  r.l_plus_row[0] = -r.l_minus * wp;
  r.l_plus_row.tail<3>() = (beta * wp) * n.transpose();
  r.l_minus_row[0] = -r.l_plus * wm;
  r.l_minus_row.tail<3>() = (beta * wm) * n.transpose();
  return r;
}

/// @return |A| = |S| (|Uh| P_t + l_+ P_+ - l_- P_-), Eq. F6
inline Block abs_jacobian(const Spectrum& sp)
{
  const double a = std::abs(sp.u_hat);
  return sp.combination(a, sp.l_plus - a, -sp.l_minus - a);
}

/// @return |A| dq without forming |A|: |S| (|Uh| dq + (l_+ - |Uh|) r_+ (l_+
/// dq) + (-l_- - |Uh|) r_- (l_- dq))
inline State abs_jacobian_times(const Spectrum& sp, const State& dq)
{
  const double a = std::abs(sp.u_hat);
  return sp.area
         * (a * dq + ((sp.l_plus - a) * sp.l_plus_row.dot(dq)) * sp.r_plus
            + ((-sp.l_minus - a) * sp.l_minus_row.dot(dq)) * sp.r_minus);
}

/// @brief Split Jacobians A+ and A- of Eq. F6, for the implicit operator:
/// A+ = |S| (max(Uh, 0) P_t + l_+ P_+), A- = |S| (min(Uh, 0) P_t + l_- P_-).
inline void split_jacobians(const Spectrum& sp, Block& a_plus, Block& a_minus)
{
  const double up = std::max(sp.u_hat, 0.0), um = std::min(sp.u_hat, 0.0);
  // the two projectors once for both (combination() forms them anew)
  const Block pp = sp.p_plus(), pm = sp.p_minus();
  a_plus = (sp.area * (sp.l_plus - up)) * pp - (sp.area * up) * pm;
  a_plus.diagonal().array() += sp.area * up;
  a_minus = (-sp.area * um) * pp + (sp.area * (sp.l_minus - um)) * pm;
  a_minus.diagonal().array() += sp.area * um;
}

/// @brief Upwind face flux, Eq. F7: (E(QL) + E(QR))/2 - |A(Qm)| (QR - QL)/2
/// with the exact Roe average Qm = (QL + QR)/2 (Eq. F8).
inline State roe_flux(const State& ql, const State& qr, const Vec3d& s,
                      double kt, double beta)
{
  const State qm = 0.5 * (ql + qr);
  const Spectrum sp = spectrum(qm, s, kt, beta);
  return 0.5 * (flux(ql, s, kt, beta) + flux(qr, s, kt, beta))
         - 0.5 * abs_jacobian_times(sp, qr - ql);
}

/// MUSCL reconstruction choices (docs/theory.md, "MUSCL reconstruction"):
/// Unlimited is its Eq. F9, Minmod Eq. F10 and VanAlbada Eq. F11.
enum class Reconstruction
{
  FirstOrder, ///< Q_L = Q_i
  VanAlbada,  ///< van Albada limiter (F11), differentiable
  Minmod,     ///< minmod-limited kappa scheme (F10)
  Unlimited   ///< the kappa scheme (F9)
};

inline double minmod(double a, double c)
{
  const double sgn = a >= 0.0 ? 1.0 : -1.0;
  return sgn * std::max(0.0, std::min(std::abs(a), sgn * c));
}

/// @brief Increment from a cell value to its face value: Q_face = Q_i +
/// increment(far, near), where near is the difference across the face
/// (Q_{i+1} - Q_i for the left state) and far the one behind it.
/// @param[in] eps van Albada's small number, (reference jump)^2 scale
inline double increment(Reconstruction r, double far, double near, double kappa,
                        double eps)
{
  switch (r)
  {
  case Reconstruction::FirstOrder:
    return 0.0;
  case Reconstruction::Unlimited:
    return 0.25 * ((1.0 - kappa) * far + (1.0 + kappa) * near);
  case Reconstruction::Minmod:
  {
    // kappa = 1 (central): the compression b = (3 - kappa) / (1 - kappa)
    // grows without bound, and the limit of the expression is the central
    // increment near / 2 where far and near have one sign, else 0
    if (kappa == 1.0)
      return far * near > 0.0 ? 0.5 * near : 0.0;
    const double b = (3.0 - kappa) / (1.0 - kappa);
    return 0.25
           * ((1.0 - kappa) * minmod(far, b * near)
              + (1.0 + kappa) * minmod(near, b * far));
  }
  case Reconstruction::VanAlbada:
  {
    const double s = std::max(0.0, (2.0 * far * near + eps)
                                       / (far * far + near * near + eps));
    return 0.25 * s * ((1.0 - kappa * s) * far + (1.0 + kappa * s) * near);
  }
  }
  return 0.0;
}

} // namespace lcefsi::fluid::ac

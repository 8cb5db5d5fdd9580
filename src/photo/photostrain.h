// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <array>

/// Light absorption and azobenzene photostrain (paper Sec. 2, Eqs. 1-5).
///
/// Coordinates: z is the thickness coordinate of the plate, z = -h/2 the lit
/// (top) surface, z = +h/2 the dark surface. In-plane strain vectors are in
/// Voigt order (xx, yy, xy). Equation (2) gives the TENSOR shear component
/// eps_xy = (3/2) eps sin(theta) cos(theta) |cos(theta)| ... : it is the
/// rotation of a uniaxial strain eps along the polarisation direction with
/// -eps/2 across it, so the in-plane part plus eps_zz = -(eps_xx + eps_yy)
/// conserves volume. Engineering shear is gamma_xy = 2 eps_xy.
namespace lcefsi::photo
{

/// @brief Beer-Lambert relative intensity I(z)/I0 = exp(-(z + h/2)/d), Eq. (1)
/// @param[in] z Thickness coordinate [m], in [-h/2, h/2]
/// @param[in] thickness Film thickness h [m]
/// @param[in] depth Absorption depth d [m]
/// @return Relative intensity [-]
double attenuation(double z, double thickness, double depth);

/// @brief Photostrain magnitude eps_ph(z) = -eps_ps exp(-(z + h/2)/d)
/// @param[in] surface_strain eps_ps at the lit surface [-]
/// @return eps_ph(z) [-] (negative: contraction for eps_ps > 0)
double profile_strain(double z, double thickness, double depth,
                      double surface_strain);

/// @brief Polarisation factors of Eq. (2): eps_ij^ph = eps_ph * factor_ij
/// @param[in] theta Angle between polarisation and nematic axis [rad]
/// @return (|cos t|/4)(1 + 3 cos 2t, 1 - 3 cos 2t, 6 sin t cos t) [-],
///         tensor components (xx, yy, xy); (1, -1/2, 0) at theta = 0, Eq. (3)
std::array<double, 3> polarization_factors(double theta);

/// Dunn's equivalent bilayer, Eq. (5): a uniform strain -eps_pl in layer 1
/// (the lit layer, 0 <= z + h/2 <= h1), zero in layer 2.
struct Bilayer
{
  /// Equivalent uniform strain magnitude eps_pl [-]
  double strain;
  /// Thickness of the strained layer h1 [m]
  double h1;
};

/// @brief Equivalent bilayer of the exponential profile, Eq. (5), evaluated
/// in a form that neither overflows for d << h nor cancels for d >> h.
/// @pre thickness > 0, depth > 0
Bilayer dunn_bilayer(double thickness, double depth, double surface_strain);

/// @brief Zeroth and first moments of the exponential profile through the
/// thickness: (int eps_ph dz [m], int eps_ph z dz [m^2]), closed form.
std::array<double, 2> profile_moments(double thickness, double depth,
                                      double surface_strain);

/// @brief Same moments of the bilayer (layer 1 uniform, layer 2 zero).
std::array<double, 2> bilayer_moments(const Bilayer& b, double thickness);

/// Isotropic plane-stress film material.
struct Material
{
  /// Young's modulus E [Pa]
  double youngs_modulus;
  /// Poisson ratio nu [-]
  double poisson_ratio;
};

/// Photo-induced stress resultants per unit width, Voigt order (xx, yy, xy):
/// N_ph = int C eps_ph dz [N/m], M_ph = int C eps_ph z dz [N m/m = N], with
/// C the plane-stress stiffness acting on engineering strains. The film's
/// total moment is M = M_elastic(curvature) - M_ph.
struct Resultants
{
  /// In-plane force per unit width [N/m]
  std::array<double, 3> force;
  /// Bending moment per unit width [N]
  std::array<double, 3> moment;
};

/// @brief Resultants of a through-thickness strain with moments (m0, m1),
/// shaped by the polarisation factors at angle theta.
Resultants resultants(const Material& material, std::array<double, 2> moments,
                      double theta);

/// @brief Curvature w_xx [1/m] of a free film of thickness h under a
/// uniform photo-moment M_ph (no other load): D kappa = -M_ph with the
/// plate's bending stiffness, kappa_xx = -12 (M_xx - nu M_yy) / (E h^3)
/// (a film clamped along x = 0 bends so away from the clamp's edge layer).
double free_curvature_x(const Material& material, double thickness,
                        const std::array<double, 3>& moment);

/// @return The exact circular arc's tip deflection over the linear plate's
/// (kappa L^2 / 2) at the tip slope theta = kappa L [-]: 2 (1 - cos theta) /
/// theta^2 (a uniform photo-moment bends a film into an arc of length L)
double arc_over_linear_tip(double theta);

} // namespace lcefsi::photo

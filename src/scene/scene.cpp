// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "scene/Scene.h"
#include "common/error.h"
#include "common/text.h"
#include "photo/photostrain.h"
#include "plate/film_mesh.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <toml++/toml.h>
#include <unistd.h>

namespace lcefsi::scene
{
namespace
{

//----------------------------------------------------------------------------
// Key specifications: one entry per scene key, with unit, what is allowed,
// a one-line description, a reader (TOML node -> Scene field, or a problem)
// and a printer (Scene field -> TOML spelling).
//----------------------------------------------------------------------------

/// The effect switches as given; unset ones are derived from the scene.
struct GivenEffects
{
  std::optional<bool> light, fluid, structure, rarefaction, structural_damping;
  std::optional<MeshMotion> mesh_motion;
  std::optional<Coupling> coupling;
};

/// What the readers fill: the scene plus the raw effect switches.
struct Draft
{
  Scene scene;
  GivenEffects given;
};

/// A reader returns an empty string on success, else what went wrong.
using Reader = std::function<std::string(const toml::node&, Draft&)>;
using Printer = std::function<std::string(const Draft&)>;

struct KeySpec
{
  std::string key;
  std::string unit;
  std::string allowed;
  std::string doc;
  Reader read;
  Printer print;
};

std::string node_text(const toml::node& n)
{
  // Shortest round-trip spelling of reals, as the user would write them.
  if (n.is_floating_point())
    return fmt::format("{}", n.as_floating_point()->get());
  std::ostringstream os;
  n.visit([&os](auto&& v) { os << v; });
  std::string s = os.str();
  // Tables and arrays print across lines; keep messages on one line.
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

std::string real_text(double v)
{
  return fmt::format("{}", v);
}

/// Numeric bounds for a real key.
struct Bounds
{
  enum class Kind
  {
    Any,
    Positive,
    NonNegative,
    Open,     ///< lo < v < hi
    HalfOpen, ///< lo < v <= hi
    Closed    ///< lo <= v <= hi
  } kind
      = Kind::Any;
  double lo = 0.0, hi = 0.0;

  bool contains(double v) const
  {
    switch (kind)
    {
    case Kind::Any:
      return true;
    case Kind::Positive:
      return v > 0.0;
    case Kind::NonNegative:
      return v >= 0.0;
    case Kind::Open:
      return v > lo && v < hi;
    case Kind::HalfOpen:
      return v > lo && v <= hi;
    case Kind::Closed:
      return v >= lo && v <= hi;
    }
    return false;
  }

  std::string text() const
  {
    switch (kind)
    {
    case Kind::Any:
      return "a finite number";
    case Kind::Positive:
      return "a number > 0";
    case Kind::NonNegative:
      return "a number >= 0";
    case Kind::Open:
      return fmt::format("a number in ({}, {})", lo, hi);
    case Kind::HalfOpen:
      return fmt::format("a number in ({}, {}]", lo, hi);
    case Kind::Closed:
      return fmt::format("a number in [{}, {}]", lo, hi);
    }
    return {};
  }
};

constexpr Bounds positive{Bounds::Kind::Positive};
constexpr Bounds non_negative{Bounds::Kind::NonNegative};
constexpr Bounds any_real{Bounds::Kind::Any};

/// A finite number (nan and inf are refused like a string would be).
std::optional<double> as_real(const toml::node& n)
{
  if (n.is_floating_point())
  {
    const double v = n.as_floating_point()->get();
    if (!std::isfinite(v))
      return std::nullopt;
    return v;
  }
  if (n.is_integer())
    return static_cast<double>(n.as_integer()->get());
  return std::nullopt;
}

template <typename Ref>
KeySpec real_key(std::string key, Ref ref, std::string unit, Bounds b,
                 std::string doc)
{
  std::string allowed = b.text() + (unit.empty() ? "" : " [" + unit + "]");
  return {key,
          unit,
          allowed,
          doc,
          [ref, b, allowed](const toml::node& n, Draft& d) -> std::string
          {
            auto v = as_real(n);
            if (!v)
              return "expected " + allowed;
            if (!std::isfinite(*v) || !b.contains(*v))
              return "must be " + allowed;
            ref(d.scene) = *v;
            return {};
          },
          [ref](const Draft& d)
          { return real_text(ref(const_cast<Scene&>(d.scene))); }};
}

template <typename Ref>
KeySpec int_key(std::string key, Ref ref, int lo, int hi, std::string doc)
{
  std::string allowed = fmt::format("an integer in [{}, {}]", lo, hi);
  return {key,
          "",
          allowed,
          doc,
          [ref, lo, hi, allowed](const toml::node& n, Draft& d) -> std::string
          {
            if (!n.is_integer())
              return "expected " + allowed;
            const auto v = n.as_integer()->get();
            if (v < lo || v > hi)
              return "must be " + allowed;
            ref(d.scene) = static_cast<int>(v);
            return {};
          },
          [ref](const Draft& d)
          { return fmt::format("{}", ref(const_cast<Scene&>(d.scene))); }};
}

/// The TOML spelling [a, b, ...] of a numeric array.
template <typename T, std::size_t N>
std::string array_text(const std::array<T, N>& v)
{
  std::string t = "[";
  for (std::size_t i = 0; i < N; ++i)
    t += fmt::format("{}{}", i == 0 ? "" : ", ", v[i]);
  return t + "]";
}

/// An array of N integers, each in [lo, hi].
template <std::size_t N, typename Ref>
KeySpec int_array_key(std::string key, Ref ref, int lo, int hi, std::string doc)
{
  std::string allowed = fmt::format("an array of {} integers in [{}, {}]",
                                    N == 2 ? "two" : "three", lo, hi);
  return {key,
          "",
          allowed,
          doc,
          [ref, lo, hi, allowed](const toml::node& n, Draft& d) -> std::string
          {
            const auto* a = n.as_array();
            if (!a || a->size() != N)
              return "expected " + allowed;
            std::array<int, N> out{};
            for (std::size_t i = 0; i < N; ++i)
            {
              const auto* e = a->get(i);
              if (!e->is_integer())
                return "expected " + allowed;
              const auto v = e->as_integer()->get();
              if (v < lo || v > hi)
                return "must be " + allowed;
              out[i] = static_cast<int>(v);
            }
            ref(d.scene) = out;
            return {};
          },
          [ref](const Draft& d)
          { return array_text(ref(const_cast<Scene&>(d.scene))); }};
}

template <typename Ref>
KeySpec real3_key(std::string key, Ref ref, std::string unit, Bounds b,
                  std::string doc)
{
  std::string allowed = "an array of three numbers, each " + b.text()
                        + (unit.empty() ? "" : " [" + unit + "]");
  return {key,
          unit,
          allowed,
          doc,
          [ref, b, allowed](const toml::node& n, Draft& d) -> std::string
          {
            const auto* a = n.as_array();
            if (!a || a->size() != 3)
              return "expected " + allowed;
            std::array<double, 3> out{};
            for (std::size_t i = 0; i < 3; ++i)
            {
              auto v = as_real(*a->get(i));
              if (!v)
                return "expected " + allowed;
              if (!std::isfinite(*v) || !b.contains(*v))
                return "must be " + allowed;
              out[i] = *v;
            }
            ref(d.scene) = out;
            return {};
          },
          [ref](const Draft& d)
          { return array_text(ref(const_cast<Scene&>(d.scene))); }};
}

/// A number, or a word meaning "derive it" (stored as nullopt).
template <typename Ref>
KeySpec real_or_word_key(std::string key, Ref ref, std::string unit, Bounds b,
                         std::string word, std::string doc)
{
  std::string allowed = b.text() + (unit.empty() ? "" : " [" + unit + "]")
                        + " or \"" + word + "\"";
  return {key,
          unit,
          allowed,
          doc,
          [ref, b, word, allowed](const toml::node& n, Draft& d) -> std::string
          {
            if (n.is_string() && n.as_string()->get() == word)
            {
              ref(d.scene).reset();
              return {};
            }
            auto v = as_real(n);
            if (!v)
              return "expected " + allowed;
            if (!std::isfinite(*v) || !b.contains(*v))
              return "must be " + allowed;
            ref(d.scene) = *v;
            return {};
          },
          [ref, word](const Draft& d)
          {
            const auto& v = ref(const_cast<Scene&>(d.scene));
            return v ? real_text(*v) : "\"" + word + "\"";
          }};
}

template <typename E>
using Choices = std::vector<std::pair<std::string, E>>;

template <typename E>
std::string choices_text(const Choices<E>& c)
{
  std::string s = "one of";
  for (std::size_t i = 0; i < c.size(); ++i)
    s += fmt::format("{} \"{}\"", i == 0 ? "" : ",", c[i].first);
  return s;
}

template <typename E>
std::string choice_name(const Choices<E>& c, E e)
{
  for (auto& [name, value] : c)
    if (value == e)
      return name;
  return "?";
}

/// An enumerated string key. The setter receives the parsed value.
template <typename E, typename Set, typename Get>
KeySpec enum_key(std::string key, Choices<E> choices, Set set, Get get,
                 std::string doc)
{
  std::string allowed = choices_text(choices);
  return {key,
          "",
          allowed,
          doc,
          [choices, set, allowed](const toml::node& n, Draft& d) -> std::string
          {
            if (!n.is_string())
              return "expected " + allowed;
            const std::string& s = n.as_string()->get();
            for (auto& [name, value] : choices)
              if (name == s)
              {
                set(d, value);
                return {};
              }
            return "must be " + allowed;
          },
          [choices, get](const Draft& d)
          { return "\"" + choice_name(choices, get(d)) + "\""; }};
}

template <typename Set, typename Get>
KeySpec bool_key(std::string key, Set set, Get get, std::string doc)
{
  return {key,
          "",
          "true or false",
          doc,
          [set](const toml::node& n, Draft& d) -> std::string
          {
            if (!n.is_boolean())
              return "expected true or false";
            set(d, n.as_boolean()->get());
            return {};
          },
          [get](const Draft& d) { return get(d) ? "true" : "false"; }};
}

/// A name: letters, digits and '_' (empty = none).
template <typename Ref>
KeySpec name_key(std::string key, Ref ref, std::string doc)
{
  const std::string allowed = "a name of letters, digits and '_', or \"\"";
  return {key,
          "",
          allowed,
          doc,
          [ref, allowed](const toml::node& n, Draft& d) -> std::string
          {
            if (!n.is_string())
              return "expected " + allowed;
            const std::string& v = n.as_string()->get();
            for (char c : v)
              if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
                return "must be " + allowed;
            ref(d.scene) = v;
            return {};
          },
          [ref](const Draft& d)
          { return "\"" + ref(const_cast<Scene&>(d.scene)) + "\""; }};
}

const Choices<PlateModel> plate_models
    = {{"spline", PlateModel::Spline}, {"fe", PlateModel::Fe}};
const Choices<photo::ScheduleKind> schedules
    = {{"off", photo::ScheduleKind::Off},
       {"constant", photo::ScheduleKind::Constant},
       {"sine", photo::ScheduleKind::Sine},
       {"pulse", photo::ScheduleKind::Pulse}};
const Choices<MeshMotion> mesh_motions = {{"asmrm", MeshMotion::Asmrm},
                                          {"algebraic", MeshMotion::Algebraic},
                                          {"none", MeshMotion::None}};
const Choices<TimeScheme> time_schemes
    = {{"newmark", TimeScheme::Newmark},
       {"generalized_alpha", TimeScheme::GeneralizedAlpha}};
const Choices<Coupling> couplings = {{"strong", Coupling::Strong},
                                     {"weak", Coupling::Weak},
                                     {"one_way", Coupling::OneWay},
                                     {"none", Coupling::None}};

const Choices<coupling::AccelerationKind> accelerations
    = {{"iqn-ils", coupling::AccelerationKind::IqnIls},
       {"aitken", coupling::AccelerationKind::Aitken},
       {"constant", coupling::AccelerationKind::Constant}};
const Choices<coupling::QrFilter> qr_filters
    = {{"qr2", coupling::QrFilter::Qr2},
       {"qr1", coupling::QrFilter::Qr1},
       {"none", coupling::QrFilter::None}};

const Choices<bool> loops = {{"nested", false}, {"interleaved", true}};

const Choices<FluidGridType> grid_types
    = {{"box", FluidGridType::Box},
       {"perturbed_box", FluidGridType::PerturbedBox},
       {"o_grid", FluidGridType::OGrid}};
const Choices<FluidMode> fluid_modes
    = {{"steady", FluidMode::Steady}, {"unsteady", FluidMode::Unsteady}};
const Choices<UnconvergedStep> unconverged_steps
    = {{"stop", UnconvergedStep::Stop}, {"warn", UnconvergedStep::Warn}};
const Choices<FluidBoundaryType> boundary_types
    = {{"wall", FluidBoundaryType::Wall},
       {"inflow", FluidBoundaryType::Inflow},
       {"outflow", FluidBoundaryType::Outflow},
       {"extrapolation", FluidBoundaryType::Extrapolation},
       {"symmetry", FluidBoundaryType::Symmetry},
       {"periodic", FluidBoundaryType::Periodic},
       {"farfield", FluidBoundaryType::Farfield}};
const Choices<Reconstruction> reconstructions
    = {{"van_albada", Reconstruction::VanAlbada},
       {"minmod", Reconstruction::Minmod},
       {"unlimited", Reconstruction::Unlimited},
       {"first_order", Reconstruction::FirstOrder}};

#define LCEFSI_REF(member)                                                     \
  [](Scene & s) -> auto&                                                       \
  {                                                                            \
    return s.member;                                                           \
  }

std::vector<KeySpec> make_specs()
{
  std::vector<KeySpec> k;
  // [film]
  k.push_back(real_key("film.length", LCEFSI_REF(film.length), "m", positive,
                       "film length along x (clamped edge at x = 0)"));
  k.push_back(real_key("film.width", LCEFSI_REF(film.width), "m", positive,
                       "film width along y"));
  k.push_back(real_key("film.thickness", LCEFSI_REF(film.thickness), "m",
                       positive, "film thickness h"));
  k.push_back(real_key("film.density", LCEFSI_REF(film.density), "kg/m^3",
                       positive, "film density rho_s"));
  k.push_back(real_key("film.youngs_modulus", LCEFSI_REF(film.youngs_modulus),
                       "Pa", positive, "Young's modulus E"));
  k.push_back(real_key("film.poisson_ratio", LCEFSI_REF(film.poisson_ratio), "",
                       Bounds{Bounds::Kind::Open, -1.0, 0.5},
                       "Poisson ratio nu"));
  k.push_back(real_key("film.damping", LCEFSI_REF(film.damping), "s",
                       non_negative,
                       "Kelvin-Voigt time constant: c = damping * E, "
                       "Q = damping * K"));
  // [plate]
  k.push_back(enum_key<PlateModel>(
      "plate.model", plate_models,
      [](Draft& d, PlateModel m) { d.scene.plate.model = m; },
      [](const Draft& d) { return d.scene.plate.model; },
      "plate discretisation: cubic B-splines or finite elements"));
  k.push_back(int_array_key<2>("plate.elements", LCEFSI_REF(plate.elements), 1,
                               4096,
                               "spline: intervals (N_x, N_y); fe: mesh "
                               "divisions along x and y"));
  k.push_back(int_key("plate.degree", LCEFSI_REF(plate.degree), 2, 3,
                      "fe only: Lagrange degree (C0 interior penalty needs "
                      ">= 2; 3 = the splines' cubic degree)"));
  k.push_back(real_key("plate.penalty", LCEFSI_REF(plate.penalty), "",
                       non_negative,
                       "fe only: interior-penalty alpha; 0 = 8 (degree - 1), "
                       "<= 2 gives spurious modes"));
  k.push_back(bool_key(
      "plate.quadrilaterals",
      [](Draft& d, bool v) { d.scene.plate.quadrilaterals = v; },
      [](const Draft& d) { return d.scene.plate.quadrilaterals; },
      "fe only: quadrilaterals (Q2/Q3) instead of triangles in the generated "
      "rectangle"));
  k.push_back({"plate.mesh", "", "a path to an existing gmsh .msh file",
               "fe only: film mesh file instead of a generated rectangle",
               [](const toml::node& n, Draft& d) -> std::string
               {
                 if (!n.is_string())
                   return "expected a path to an existing gmsh .msh file";
                 d.scene.plate.mesh = n.as_string()->get();
                 return {};
               },
               [](const Draft& d)
               { return "\"" + d.scene.plate.mesh.string() + "\""; }});
  k.push_back(int_key("plate.modes", LCEFSI_REF(plate.modes), 1, 50,
                      "number of natural modes computed and reported"));
  // [light]
  k.push_back(enum_key<photo::ScheduleKind>(
      "light.schedule", schedules,
      [](Draft& d, photo::ScheduleKind s) { d.scene.light.schedule = s; },
      [](const Draft& d) { return d.scene.light.schedule; },
      "time dependence of the light intensity"));
  k.push_back({"light.frequency", "Hz", "a number > 0 [Hz] or \"resonance\"",
               "light frequency; \"resonance\" = first bending mode",
               [](const toml::node& n, Draft& d) -> std::string
               {
                 if (n.is_string() && n.as_string()->get() == "resonance")
                 {
                   d.scene.light.frequency.reset();
                   return {};
                 }
                 auto v = as_real(n);
                 if (!v)
                   return "expected a number > 0 [Hz] or \"resonance\"";
                 if (!std::isfinite(*v) || *v <= 0.0)
                   return "must be a number > 0 [Hz] or \"resonance\"";
                 d.scene.light.frequency = *v;
                 return {};
               },
               [](const Draft& d)
               {
                 const auto& f = d.scene.light.frequency;
                 return f ? real_text(*f) : std::string("\"resonance\"");
               }});
  k.push_back(real_key("light.phase", LCEFSI_REF(light.phase), "rad", any_real,
                       "phase of the sine or pulse"));
  k.push_back(real_key("light.mean", LCEFSI_REF(light.mean), "", non_negative,
                       "sine: mean relative intensity"));
  k.push_back(real_key("light.amplitude", LCEFSI_REF(light.amplitude), "",
                       non_negative,
                       "sine: amplitude; intensity = mean + amplitude sin(.)"));
  k.push_back(real_key("light.duty_cycle", LCEFSI_REF(light.duty_cycle), "",
                       Bounds{Bounds::Kind::HalfOpen, 0.0, 1.0},
                       "pulse: fraction of each period the light is on"));
  k.push_back(real_key("light.surface_strain", LCEFSI_REF(light.surface_strain),
                       "", Bounds{Bounds::Kind::Open, -1.0, 1.0},
                       "eps_ps: photostrain at the lit surface, full light"));
  k.push_back(real_key("light.absorption_depth",
                       LCEFSI_REF(light.absorption_depth), "m", positive,
                       "d: Beer-Lambert absorption depth"));
  k.push_back(real_key("light.polarization_angle",
                       LCEFSI_REF(light.polarization_angle), "rad", any_real,
                       "theta: polarisation angle to the nematic axis"));
  // [gas]
  k.push_back(real_key("gas.pressure", LCEFSI_REF(gas.pressure), "Pa", positive,
                       "ambient pressure p_e"));
  k.push_back(real_key("gas.temperature", LCEFSI_REF(gas.temperature), "K",
                       positive, "gas temperature T"));
  k.push_back(real_key("gas.viscosity", LCEFSI_REF(gas.viscosity), "Pa s",
                       positive,
                       "mu_f: dynamic viscosity at ambient pressure"));
  k.push_back(real_key("gas.mean_free_path", LCEFSI_REF(gas.mean_free_path),
                       "m", positive,
                       "lambda_amb: mean free path at 101325 Pa"));
  k.push_back(real_key("gas.gas_constant", LCEFSI_REF(gas.gas_constant),
                       "J/(kg K)", positive, "R: specific gas constant"));
  k.push_back(real_or_word_key("gas.knudsen_length",
                               LCEFSI_REF(gas.knudsen_length), "m", positive,
                               "film",
                               "Delta of Kn = (lambda / Delta) (p_amb / p_e); "
                               "\"film\" = film.length"));
  // [fluid]
  k.push_back(enum_key<FluidMode>(
      "fluid.mode", fluid_modes,
      [](Draft& d, FluidMode m) { d.scene.fluid.mode = m; },
      [](const Draft& d) { return d.scene.fluid.mode; },
      "steady: pseudo-time to a steady state; unsteady: dual time stepping "
      "over [time]"));
  k.push_back(real_or_word_key("fluid.density", LCEFSI_REF(fluid.density),
                               "kg/m^3", positive, "gas",
                               "fluid density; \"gas\" = p / (R T) of [gas]"));
  k.push_back(real_or_word_key("fluid.viscosity", LCEFSI_REF(fluid.viscosity),
                               "Pa s", positive, "gas",
                               "dynamic viscosity; \"gas\" = gas.viscosity"));
  k.push_back(real_or_word_key("fluid.beta", LCEFSI_REF(fluid.beta), "m^2/s^2",
                               positive, "auto",
                               "artificial compressibility; \"auto\" = 4 "
                               "velocity_scale^2"));
  k.push_back(real_or_word_key(
      "fluid.velocity_scale", LCEFSI_REF(fluid.velocity_scale), "m/s", positive,
      "auto",
      "velocity scale; \"auto\" = the largest boundary speed, wall motion "
      "speed 2 pi f X or lit film's tip speed 2 pi f_1 |w_static|"));
  k.push_back(real_key("fluid.cfl", LCEFSI_REF(fluid.cfl), "", positive,
                       "pseudo-time CFL number (AF-ADI)"));
  k.push_back(real_key("fluid.tolerance", LCEFSI_REF(fluid.tolerance), "",
                       Bounds{Bounds::Kind::Open, 0.0, 1.0},
                       "relative residual drop that ends the iterations"));
  k.push_back(real_key("fluid.absolute_tolerance",
                       LCEFSI_REF(fluid.absolute_tolerance), "m/s^2",
                       non_negative, "absolute residual floor"));
  k.push_back(int_key("fluid.max_iterations", LCEFSI_REF(fluid.max_iterations),
                      1, 100000000, "pseudo-iteration limit"));
  k.push_back(int_key("fluid.subiterations", LCEFSI_REF(fluid.subiterations), 1,
                      100000, "unsteady: sub-iteration limit per step"));
  k.push_back(int_key("fluid.startup_steps", LCEFSI_REF(fluid.startup_steps), 0,
                      1000000,
                      "unsteady: first steps allowed startup_subiterations "
                      "(an impulsive start's transient)"));
  k.push_back(int_key("fluid.startup_subiterations",
                      LCEFSI_REF(fluid.startup_subiterations), 1, 100000,
                      "unsteady: sub-iteration limit of the first "
                      "startup_steps steps (at least fluid.subiterations)"));
  k.push_back(real_key("fluid.subiteration_tolerance",
                       LCEFSI_REF(fluid.subiteration_tolerance), "",
                       Bounds{Bounds::Kind::Open, 0.0, 1.0},
                       "unsteady: relative residual drop that ends a step"));
  k.push_back(enum_key<UnconvergedStep>(
      "fluid.on_unconverged_step", unconverged_steps,
      [](Draft& d, UnconvergedStep u)
      { d.scene.fluid.on_unconverged_step = u; },
      [](const Draft& d) { return d.scene.fluid.on_unconverged_step; },
      "unsteady: a step short of its tolerance stops the run or warns"));
  k.push_back(bool_key(
      "fluid.extrapolate",
      [](Draft& d, bool v) { d.scene.fluid.extrapolate = v; },
      [](const Draft& d) { return d.scene.fluid.extrapolate; },
      "unsteady: velocity of the first sub-iterate extrapolated from the "
      "last two steps (the drop is measured from the residual of Q^n)"));
  k.push_back(real3_key("fluid.initial_velocity",
                        LCEFSI_REF(fluid.initial_velocity), "m/s", any_real,
                        "uniform initial velocity"));
  k.push_back(real_or_word_key(
      "fluid.reference_length", LCEFSI_REF(fluid.reference_length), "m",
      positive, "auto",
      "length of Re and force coefficients; \"auto\" = o_grid diameter or "
      "largest box edge"));
  k.push_back(enum_key<Reconstruction>(
      "fluid.reconstruction", reconstructions,
      [](Draft& d, Reconstruction r) { d.scene.fluid.reconstruction = r; },
      [](const Draft& d) { return d.scene.fluid.reconstruction; },
      "MUSCL reconstruction of the face states"));
  k.push_back(real_key("fluid.kappa", LCEFSI_REF(fluid.kappa), "",
                       Bounds{Bounds::Kind::Closed, -1.0, 1.0},
                       "MUSCL kappa (1/3: third order for smooth data)"));
  k.push_back(enum_key<FluidGridType>(
      "fluid.grid.type", grid_types,
      [](Draft& d, FluidGridType t) { d.scene.fluid.grid.type = t; },
      [](const Draft& d) { return d.scene.fluid.grid.type; },
      "grid generator"));
  k.push_back(int_array_key<3>("fluid.grid.cells", LCEFSI_REF(fluid.grid.cells),
                               1, 100000,
                               "cells along x, y, z (y = 1: a 2-D scene)"));
  k.push_back(real3_key("fluid.grid.origin", LCEFSI_REF(fluid.grid.origin), "m",
                        any_real, "lower corner of the box"));
  k.push_back(real3_key("fluid.grid.length", LCEFSI_REF(fluid.grid.length), "m",
                        positive, "edge lengths of the box"));
  k.push_back(real3_key("fluid.grid.clustering",
                        LCEFSI_REF(fluid.grid.clustering), "", non_negative,
                        "tanh clustering to both ends, 0 = uniform"));
  k.push_back(real_key("fluid.grid.perturbation",
                       LCEFSI_REF(fluid.grid.perturbation), "",
                       Bounds{Bounds::Kind::Closed, 0.0, 0.2},
                       "perturbed_box: amplitude / edge length"));
  k.push_back(real_key("fluid.grid.radius", LCEFSI_REF(fluid.grid.radius), "m",
                       positive, "o_grid: circle radius (centre at origin)"));
  k.push_back(real_key("fluid.grid.first_spacing",
                       LCEFSI_REF(fluid.grid.first_spacing), "m", non_negative,
                       "o_grid: radial size of the first cell, 0 = constant "
                       "growth ratio"));
  k.push_back(real_key("fluid.grid.outer_radius",
                       LCEFSI_REF(fluid.grid.outer_radius), "m", positive,
                       "o_grid: outer radius"));
  k.push_back(name_key("fluid.motion.wall", LCEFSI_REF(fluid.motion.wall),
                       "the wall that moves (a named wall face or plate)"));
  k.push_back(real_key("fluid.motion.amplitude",
                       LCEFSI_REF(fluid.motion.amplitude), "m", non_negative,
                       "displacement amplitude X of X cos(2 pi f t)"));
  k.push_back(real_key("fluid.motion.frequency",
                       LCEFSI_REF(fluid.motion.frequency), "Hz", non_negative,
                       "frequency f of the wall's oscillation"));
  k.push_back(real3_key("fluid.motion.direction",
                        LCEFSI_REF(fluid.motion.direction), "", any_real,
                        "direction of the displacement (normalised)"));
  for (int f = 0; f < 6; ++f)
  {
    const std::string base = std::string("fluid.boundary.") + face_names[f];
    k.push_back(enum_key<FluidBoundaryType>(
        base + ".type", boundary_types,
        [f](Draft& d, FluidBoundaryType t)
        { d.scene.fluid.boundary[f].type = t; },
        [f](const Draft& d) { return d.scene.fluid.boundary[f].type; },
        std::string("condition on the ") + face_names[f] + " face"));
    k.push_back(real3_key(
        base + ".velocity",
        [f](Scene & s) -> auto& { return s.fluid.boundary[f].velocity; }, "m/s",
        any_real, "wall or inflow velocity"));
    k.push_back(real_key(
        base + ".pressure",
        [f](Scene & s) -> auto& { return s.fluid.boundary[f].pressure; }, "Pa",
        any_real, "outflow or far-field pressure"));
    k.push_back(name_key(
        base + ".name",
        [f](Scene & s) -> auto& { return s.fluid.boundary[f].name; },
        "wall name: its force is reported"));
  }
  k.push_back(
      {"fluid.patch", "",
       "an array of tables {face, type, velocity, pressure, range = [[lo, "
       "hi], [lo, hi]]}",
       "conditions on parts of faces (cells lo <= i < hi along the face's "
       "other two directions, (d+1, d+2) mod 3)",
       [](const toml::node& n, Draft& d) -> std::string
       {
         const auto* a = n.as_array();
         if (!a)
           return "expected an array of tables [[fluid.patch]]";
         d.scene.fluid.patches.clear();
         for (std::size_t i = 0; i < a->size(); ++i)
         {
           const auto* t = a->get(i)->as_table();
           if (!t)
             return "expected an array of tables [[fluid.patch]]";
           FluidPatch fp;
           bool have_face = false, have_range = false;
           for (auto&& [key, v] : *t)
           {
             const std::string kk(key.str());
             if (kk == "face" && v.is_string())
             {
               for (int f = 0; f < 6; ++f)
                 if (v.as_string()->get() == face_names[f])
                 {
                   fp.face = f;
                   have_face = true;
                 }
               if (!have_face)
                 return fmt::format("patch {}: face = {}: allowed one of "
                                    "xmin, xmax, ymin, ymax, zmin, zmax",
                                    i + 1, node_text(v));
             }
             else if (kk == "type" && v.is_string())
             {
               bool ok = false;
               for (auto& [name, value] : boundary_types)
                 if (name == v.as_string()->get()
                     && value != FluidBoundaryType::Periodic)
                 {
                   fp.condition.type = value;
                   ok = true;
                 }
               if (!ok)
                 return fmt::format("patch {}: type = {}: allowed wall, "
                                    "inflow, outflow, extrapolation, symmetry",
                                    i + 1, node_text(v));
             }
             else if (kk == "velocity" && v.is_array()
                      && v.as_array()->size() == 3)
             {
               for (std::size_t c = 0; c < 3; ++c)
               {
                 auto r = as_real(*v.as_array()->get(c));
                 if (!r)
                   return fmt::format(
                       "patch {}: velocity must be three finite numbers [m/s]",
                       i + 1);
                 fp.condition.velocity[c] = *r;
               }
             }
             else if (kk == "pressure" && as_real(v))
               fp.condition.pressure = *as_real(v);
             else if (kk == "range" && v.is_array()
                      && v.as_array()->size() == 2)
             {
               for (std::size_t r = 0; r < 2; ++r)
               {
                 const auto* ra = v.as_array()->get(r)->as_array();
                 if (!ra || ra->size() != 2 || !ra->get(0)->is_integer()
                     || !ra->get(1)->is_integer())
                   return fmt::format("patch {}: range must be [[lo, hi], "
                                      "[lo, hi]] of integers",
                                      i + 1);
                 fp.range[r]
                     = {static_cast<int>(ra->get(0)->as_integer()->get()),
                        static_cast<int>(ra->get(1)->as_integer()->get())};
               }
               have_range = true;
             }
             else
               return fmt::format(
                   "patch {}: key '{}' = {} is not allowed; a patch has face, "
                   "type, velocity [m/s], pressure [Pa] and range",
                   i + 1, kk, node_text(v));
           }
           if (!have_face || !have_range)
             return fmt::format("patch {}: face and range are required", i + 1);
           d.scene.fluid.patches.push_back(fp);
         }
         return {};
       },
       [](const Draft& d)
       {
         std::string s = "[";
         for (auto& p : d.scene.fluid.patches)
           s += fmt::format(
               "{}{{ face = \"{}\", type = \"{}\", velocity = [{}, {}, {}], "
               "pressure = {}, range = [[{}, {}], [{}, {}]] }}",
               s.size() > 1 ? ", " : "", face_names[p.face],
               choice_name(boundary_types, p.condition.type),
               p.condition.velocity[0], p.condition.velocity[1],
               p.condition.velocity[2], p.condition.pressure, p.range[0][0],
               p.range[0][1], p.range[1][0], p.range[1][1]);
         return s + "]";
       }});
  k.push_back(
      {"fluid.body", "",
       "an array of tables {name, type = \"block\" or \"plate\", min = [x, "
       "y, z], max = [x, y, z]}",
       "rigid bodies inside a box grid, snapped to grid lines (a plate: zero "
       "extent along its normal); their forces are reported",
       [](const toml::node& n, Draft& d) -> std::string
       {
         const auto* a = n.as_array();
         if (!a)
           return "expected an array of tables [[fluid.body]]";
         d.scene.fluid.bodies.clear();
         for (std::size_t i = 0; i < a->size(); ++i)
         {
           const auto* t = a->get(i)->as_table();
           if (!t)
             return "expected an array of tables [[fluid.body]]";
           FluidBody b;
           bool have_min = false, have_max = false;
           for (auto&& [key, v] : *t)
           {
             const std::string kk(key.str());
             if (kk == "name" && v.is_string())
               b.name = v.as_string()->get();
             else if (kk == "type" && v.is_string()
                      && (v.as_string()->get() == "block"
                          || v.as_string()->get() == "plate"))
               b.type = v.as_string()->get() == "block" ? FluidBodyType::Block
                                                        : FluidBodyType::Plate;
             else if ((kk == "min" || kk == "max") && v.is_array()
                      && v.as_array()->size() == 3)
             {
               auto& x = kk == "min" ? b.min : b.max;
               for (std::size_t c = 0; c < 3; ++c)
               {
                 auto r = as_real(*v.as_array()->get(c));
                 if (!r || !std::isfinite(*r))
                   return fmt::format("body {}: '{}' must be three numbers [m]",
                                      i + 1, kk);
                 x[c] = *r;
               }
               (kk == "min" ? have_min : have_max) = true;
             }
             else
               return fmt::format(
                   "body {}: key '{}' = {} is not allowed; a body has name (a "
                   "word), type (\"block\" or \"plate\"), min and max (three "
                   "numbers [m])",
                   i + 1, kk, node_text(v));
           }
           bool ok_name = !b.name.empty();
           for (char c : b.name)
             ok_name &= std::isalnum(static_cast<unsigned char>(c)) || c == '_';
           if (!ok_name)
             return fmt::format("body {}: name '{}' must be a non-empty word "
                                "of letters, digits or '_'",
                                i + 1, b.name);
           if (!have_min || !have_max)
             return fmt::format("body {}: min and max are required", i + 1);
           for (auto& other : d.scene.fluid.bodies)
             if (other.name == b.name)
               return fmt::format("body name '{}' is used twice", b.name);
           d.scene.fluid.bodies.push_back(b);
         }
         return {};
       },
       [](const Draft& d)
       {
         std::string s = "[";
         for (auto& b : d.scene.fluid.bodies)
           s += fmt::format("{}{{ name = \"{}\", type = \"{}\", min = [{}, {}, "
                            "{}], max = [{}, {}, {}] }}",
                            s.size() > 1 ? ", " : "", b.name,
                            b.type == FluidBodyType::Block ? "block" : "plate",
                            b.min[0], b.min[1], b.min[2], b.max[0], b.max[1],
                            b.max[2]);
         return s + "]";
       }});
  // [effects]
  auto effect = [&k](const std::string& name, auto member, std::string doc)
  {
    k.push_back(bool_key(
        "effects." + name, [member](Draft& d, bool v) { d.given.*member = v; },
        [member](const Draft& d)
        {
          const auto& g = d.given.*member;
          return g.value_or(false);
        },
        doc));
  };
  effect("light", &GivenEffects::light, "photo-moment load from the light");
  effect("fluid", &GivenEffects::fluid,
         "surrounding gas (off: a structural run in vacuum)");
  effect("structure", &GivenEffects::structure,
         "flexible film (off: rigid walls, a pure flow run)");
  effect("rarefaction", &GivenEffects::rarefaction,
         "Veijola's Knudsen-number viscosity correction");
  effect("structural_damping", &GivenEffects::structural_damping,
         "Kelvin-Voigt damping Q = damping * K");
  k.push_back(enum_key<MeshMotion>(
      "effects.mesh_motion", mesh_motions,
      [](Draft& d, MeshMotion m) { d.given.mesh_motion = m; },
      [](const Draft& d)
      { return d.given.mesh_motion.value_or(MeshMotion::None); },
      "fluid grid motion"));
  k.push_back(enum_key<Coupling>(
      "effects.coupling", couplings,
      [](Draft& d, Coupling c) { d.given.coupling = c; },
      [](const Draft& d) { return d.given.coupling.value_or(Coupling::None); },
      "fluid-structure coupling"));
  // [coupling]
  k.push_back(
      name_key("coupling.wall", LCEFSI_REF(coupling.wall),
               "the plate body of [[fluid.body]] that is the film (\"\" "
               "= the only plate body)"));
  k.push_back(enum_key<coupling::AccelerationKind>(
      "coupling.acceleration", accelerations,
      [](Draft& d, coupling::AccelerationKind a)
      { d.scene.coupling.iteration.acceleration = a; },
      [](const Draft& d) { return d.scene.coupling.iteration.acceleration; },
      "strong: acceleration of the coupling iterations (Degroote et al. 2009; "
      "Kuettler and Wall 2008)"));
  k.push_back(real_key("coupling.relaxation",
                       LCEFSI_REF(coupling.iteration.initial_relaxation), "",
                       Bounds{Bounds::Kind::Open, 0.0, 2.0},
                       "strong: relaxation factor of every iteration "
                       "(constant) or of a step's first (iqn-ils)"));
  k.push_back(real_key("coupling.aitken_initial_relaxation",
                       LCEFSI_REF(coupling.iteration.aitken_initial_omega), "",
                       Bounds{Bounds::Kind::Open, 0.0, 2.0},
                       "aitken: the first step's first relaxation factor"));
  k.push_back(real_key("coupling.tolerance",
                       LCEFSI_REF(coupling.iteration.rtol), "",
                       Bounds{Bounds::Kind::Open, 0.0, 1.0},
                       "strong: a step converges when |x~ - x| <= tolerance "
                       "|x~| (interface displacements)"));
  k.push_back(real_key("coupling.absolute_tolerance",
                       LCEFSI_REF(coupling.iteration.atol), "m",
                       Bounds{Bounds::Kind::NonNegative, 0.0, 0.0},
                       "strong: ... or when |x~ - x| <= this (the floor of an "
                       "interface at rest)"));
  k.push_back(int_key("coupling.max_iterations",
                      LCEFSI_REF(coupling.iteration.max_iterations), 1, 10000,
                      "strong: coupling iterations per time step, at most"));
  k.push_back(int_key("coupling.max_columns",
                      LCEFSI_REF(coupling.iteration.max_columns), 1, 10000,
                      "iqn-ils: secant columns kept, at most"));
  k.push_back(int_key("coupling.reuse_steps",
                      LCEFSI_REF(coupling.iteration.reuse_steps), 0, 1000,
                      "iqn-ils: time steps whose secant columns are reused"));
  k.push_back(enum_key<coupling::QrFilter>(
      "coupling.filter", qr_filters,
      [](Draft& d, coupling::QrFilter f)
      { d.scene.coupling.iteration.filter = f; },
      [](const Draft& d) { return d.scene.coupling.iteration.filter; },
      "iqn-ils: filter of nearly dependent secant columns (preCICE's QR1, "
      "QR2)"));
  k.push_back(real_key("coupling.filter_epsilon",
                       LCEFSI_REF(coupling.iteration.filter_epsilon), "",
                       Bounds{Bounds::Kind::Open, 0.0, 1.0},
                       "iqn-ils: the filter's threshold"));
  k.push_back(enum_key<bool>(
      "coupling.loop", loops,
      [](Draft& d, bool interleaved) { d.scene.coupling.interleaved = interleaved; },
      [](const Draft& d) { return d.scene.coupling.interleaved; },
      "strong: nested (each coupling iteration solves the fluid's step) or "
      "interleaved (a few fluid sub-iterations per coupling iteration, the "
      "seed's single loop)"));
  k.push_back(int_key("coupling.interleaved_subiterations",
                      LCEFSI_REF(coupling.interleaved_subiterations), 1, 100000,
                      "interleaved: fluid sub-iterations per coupling "
                      "iteration"));
  k.push_back(int_key("coupling.predictor_order",
                      LCEFSI_REF(coupling.predictor_order), 0, 2,
                      "first iterate of a step: the interface displacement "
                      "extrapolated at this order (0 last, 1 linear, 2 "
                      "quadratic)"));
  k.push_back(enum_key<UnconvergedStep>(
      "coupling.on_unconverged_step", unconverged_steps,
      [](Draft& d, UnconvergedStep u)
      { d.scene.coupling.on_unconverged_step = u; },
      [](const Draft& d) { return d.scene.coupling.on_unconverged_step; },
      "strong: a step short of its coupling tolerance stops the run or "
      "warns"));
  // [time]
  k.push_back(real_key("mesh_motion.tolerance",
                       LCEFSI_REF(mesh_motion.tolerance), "", positive,
                       "asmrm: node update / local spacing that ends an "
                       "update"));
  k.push_back(int_key("mesh_motion.max_iterations",
                      LCEFSI_REF(mesh_motion.max_iterations), 1, 1000000,
                      "asmrm: pseudo-time iterations per grid update, at "
                      "most"));
  k.push_back(enum_key<UnconvergedStep>(
      "mesh_motion.on_unconverged", unconverged_steps,
      [](Draft& d, UnconvergedStep u)
      { d.scene.mesh_motion.on_unconverged = u; },
      [](const Draft& d) { return d.scene.mesh_motion.on_unconverged; },
      "asmrm: an update short of its tolerance stops the run or warns"));
  k.push_back(int_key("mesh_motion.wall_layers",
                      LCEFSI_REF(mesh_motion.wall_layers), 0, 1000,
                      "asmrm: node layers next to the moving wall that move "
                      "rigidly with it (its displacement and turn)"));
  k.push_back(bool_key(
      "mesh_motion.slide",
      [](Draft& d, bool v) { d.scene.mesh_motion.slide = v; },
      [](const Draft& d) { return d.scene.mesh_motion.slide; },
      "asmrm: nodes on planar fixed faces slide along them"));
  k.push_back(real_key("time.dt", LCEFSI_REF(time.dt), "s", positive,
                       "physical time step"));
  k.push_back(
      real_key("time.end", LCEFSI_REF(time.end), "s", positive, "end time"));
  k.push_back(real_key("time.newmark_beta", LCEFSI_REF(time.newmark_beta), "",
                       Bounds{Bounds::Kind::HalfOpen, 0.0, 0.5},
                       "Newmark beta (0.25: average acceleration)"));
  k.push_back(real_key("time.newmark_gamma", LCEFSI_REF(time.newmark_gamma), "",
                       Bounds{Bounds::Kind::Closed, 0.5, 1.0},
                       "Newmark gamma (0.5: no numerical damping)"));
  k.push_back(enum_key<TimeScheme>(
      "time.scheme", time_schemes,
      [](Draft& d, TimeScheme t) { d.scene.time.scheme = t; },
      [](const Draft& d) { return d.scene.time.scheme; },
      "structure: newmark, or generalized_alpha (second order, damps the "
      "modes above 1/dt to rho_infinity a step)"));
  k.push_back(real_key("time.rho_infinity", LCEFSI_REF(time.rho_infinity), "",
                       Bounds{Bounds::Kind::Closed, 0.0, 1.0},
                       "generalized_alpha: spectral radius at omega dt -> "
                       "infinity (1: none, 0: most)"));
  // [output]
  k.push_back({"output.dir", "", "a non-empty path",
               "output folder (--out overrides it)",
               [](const toml::node& n, Draft& d) -> std::string
               {
                 if (!n.is_string() || n.as_string()->get().empty())
                   return "expected a non-empty path";
                 d.scene.output.dir = n.as_string()->get();
                 return {};
               },
               [](const Draft& d)
               { return "\"" + d.scene.output.dir.string() + "\""; }});
  k.push_back(
      {"output.line", "",
       "an array of tables {name, from = [x, y, z], to = [x, y, z], points}",
       "line probes: p and u sampled along straight lines (line_<name>.csv)",
       [](const toml::node& n, Draft& d) -> std::string
       {
         const auto* a = n.as_array();
         if (!a)
           return "expected an array of tables [[output.line]]";
         d.scene.output.lines.clear();
         for (std::size_t i = 0; i < a->size(); ++i)
         {
           const auto* t = a->get(i)->as_table();
           if (!t)
             return "expected an array of tables [[output.line]]";
           LineProbe lp;
           for (auto&& [key, v] : *t)
           {
             const std::string kk(key.str());
             if (kk == "name" && v.is_string())
               lp.name = v.as_string()->get();
             else if ((kk == "from" || kk == "to") && v.is_array()
                      && v.as_array()->size() == 3)
             {
               auto& x = kk == "from" ? lp.from : lp.to;
               for (std::size_t c = 0; c < 3; ++c)
               {
                 auto r = as_real(*v.as_array()->get(c));
                 if (!r)
                   return fmt::format(
                       "line {}: '{}' must be three finite numbers [m]", i + 1,
                       kk);
                 x[c] = *r;
               }
             }
             else if (kk == "points" && v.is_integer()
                      && v.as_integer()->get() >= 2
                      && v.as_integer()->get() <= 1000000)
               lp.points = static_cast<int>(v.as_integer()->get());
             else
               return fmt::format(
                   "line {}: key '{}' = {} is not allowed; a line has name "
                   "(a word), from and to (three numbers [m]) and points (an "
                   "integer >= 2)",
                   i + 1, kk, node_text(v));
           }
           bool ok_name = !lp.name.empty();
           for (char c : lp.name)
             ok_name &= std::isalnum(static_cast<unsigned char>(c)) || c == '_'
                        || c == '-';
           if (!ok_name)
             return fmt::format("line {}: name '{}' must be a non-empty word "
                                "of letters, digits, '_' or '-'",
                                i + 1, lp.name);
           for (auto& other : d.scene.output.lines)
             if (other.name == lp.name)
               return fmt::format("line name '{}' is used twice", lp.name);
           d.scene.output.lines.push_back(lp);
         }
         return {};
       },
       [](const Draft& d)
       {
         std::string s = "[";
         for (auto& l : d.scene.output.lines)
           s += fmt::format("{}{{ name = \"{}\", from = [{}, {}, {}], to = "
                            "[{}, {}, {}], points = {} }}",
                            s.size() > 1 ? ", " : "", l.name, l.from[0],
                            l.from[1], l.from[2], l.to[0], l.to[1], l.to[2],
                            l.points);
         return s + "]";
       }});
  return k;
}

#undef LCEFSI_REF

const std::vector<KeySpec>& specs()
{
  static const std::vector<KeySpec> s = make_specs();
  return s;
}

const KeySpec* find_spec(const std::string& key)
{
  for (auto& s : specs())
    if (s.key == key)
      return &s;
  return nullptr;
}

std::string unknown_key_message(const std::string& where,
                                const std::string& key)
{
  std::string best;
  std::size_t best_d = 3; // suggest only close spellings
  for (auto& s : specs())
  {
    const std::size_t d = edit_distance(key, s.key);
    if (d < best_d)
    {
      best_d = d;
      best = s.key;
    }
  }
  const auto dot = key.rfind('.');
  const std::string table = dot == std::string::npos ? "" : key.substr(0, dot);
  std::string known;
  for (auto& s : specs())
    if (s.key.rfind(table + ".", 0) == 0)
      known += (known.empty() ? "" : ", ") + s.key;
  std::string msg = fmt::format("{}: unknown key '{}'", where, key);
  if (!best.empty())
    msg += fmt::format(" (did you mean '{}'?)", best);
  if (!known.empty())
    msg += fmt::format("; keys of [{}] are: {}", table, known);
  else
  {
    std::set<std::string> tables;
    for (auto& s : specs())
      tables.insert(s.key.substr(0, s.key.find('.')));
    std::string t;
    for (auto& n : tables)
      t += (t.empty() ? "[" : ", [") + n + "]";
    msg += "; scene tables are: " + t;
  }
  return msg;
}

std::string unknown_table_message(const std::string& where,
                                  const std::string& table)
{
  std::set<std::string> tables;
  for (auto& s : specs())
    for (auto dot = s.key.find('.'); dot != std::string::npos;
         dot = s.key.find('.', dot + 1))
      tables.insert(s.key.substr(0, dot));
  std::string best;
  std::size_t best_d = 3;
  for (auto& t : tables)
    if (const std::size_t d = edit_distance(table, t); d < best_d)
    {
      best_d = d;
      best = t;
    }
  std::string t;
  for (auto& n : tables)
    if (n.find('.') == std::string::npos)
      t += (t.empty() ? "[" : ", [") + n + "]";
  return fmt::format(
      "{}: unknown table [{}]{}; scene tables are: {}", where, table,
      best.empty() ? "" : fmt::format(" (did you mean [{}]?)", best), t);
}

/// Parse the value of a --set override: TOML syntax, else a bare string.
toml::table parse_override_value(const std::string& value)
{
  try
  {
    return toml::parse("v = " + value);
  }
  catch (const toml::parse_error&)
  {
  }
  std::string escaped;
  for (char c : value)
  {
    if (c == '"' || c == '\\')
      escaped += '\\';
    escaped += c;
  }
  return toml::parse("v = \"" + escaped + "\"");
}

/// Put a node at a dotted key, creating tables on the way.
/// @return empty on success, else the problem
std::string set_dotted(toml::table& root, const std::string& key,
                       const toml::node& value)
{
  toml::table* t = &root;
  std::size_t start = 0;
  for (std::size_t dot = key.find('.'); dot != std::string::npos;
       dot = key.find('.', start))
  {
    const std::string part = key.substr(start, dot - start);
    toml::node* n = t->get(part);
    if (!n)
      n = &t->insert_or_assign(part, toml::table{}).first->second;
    if (!n->is_table())
      return fmt::format("'{}' is not a table", key.substr(0, dot));
    t = n->as_table();
    start = dot + 1;
  }
  const std::string last = key.substr(start);
  value.visit([&](auto&& v) { t->insert_or_assign(last, v); });
  return {};
}

/// Collect the leaf keys of a table as dotted names, in document order.
void leaves(const toml::table& t, const std::string& prefix,
            std::vector<std::pair<std::string, const toml::node*>>& out)
{
  for (auto&& [k, v] : t)
  {
    const std::string name = prefix.empty()
                                 ? std::string(k.str())
                                 : prefix + "." + std::string(k.str());
    if (v.is_table() && !v.as_table()->empty())
      leaves(*v.as_table(), name, out);
    else
      out.emplace_back(name, &v);
  }
}

void film_in_fluid_checks(const Scene& s, const std::string& where,
                          std::vector<std::string>& errors);

/// Derive the effects from the given switches and the scene; report
/// contradictions.
void resolve_effects(Draft& d, const std::string& where,
                     const std::set<std::string>& given_keys,
                     std::vector<std::string>& errors)
{
  auto any_given = [&](const std::string& prefix)
  {
    for (auto& k : given_keys)
      if (k.rfind(prefix, 0) == 0)
        return true;
    return false;
  };
  Scene& s = d.scene;
  const GivenEffects& g = d.given;
  Effects& e = s.effects;

  // A [fluid] table implies the fluid; a scene with a fluid and no [film]
  // table is a pure flow run.
  const bool has_fluid = any_given("fluid.");
  const bool has_film = any_given("film.") || any_given("plate.");
  e.fluid = g.fluid.value_or(has_fluid);
  e.structure = g.structure.value_or(!(has_fluid && !has_film));
  const bool light_possible = s.light.schedule != photo::ScheduleKind::Off
                              && s.light.surface_strain != 0.0;
  e.light = g.light.value_or(light_possible && e.structure);
  if (e.light && !light_possible)
    errors.push_back(fmt::format(
        "{}: key 'effects.light' = true contradicts light.schedule = \"{}\" "
        "and light.surface_strain = {}: a light load needs a schedule other "
        "than \"off\" and a non-zero surface strain",
        where, to_string(s.light.schedule), s.light.surface_strain));
  if (e.light && !e.structure)
    errors.push_back(fmt::format(
        "{}: key 'effects.light' = true needs a film (effects.structure = "
        "true): light acts on the film only",
        where));
  if (!e.structure && !e.fluid)
    errors.push_back(fmt::format(
        "{}: key 'effects.structure' = false with no fluid leaves nothing to "
        "simulate; allowed: true, or false together with effects.fluid = true",
        where));

  // Veijola's correction applies to a gas viscosity, not to a given one.
  e.rarefaction = g.rarefaction.value_or(e.fluid && !s.fluid.viscosity);
  if (e.rarefaction && !e.fluid)
    errors.push_back(fmt::format(
        "{}: key 'effects.rarefaction' = true needs effects.fluid = true",
        where));

  const bool damping_possible = s.film.damping > 0.0;
  e.structural_damping
      = g.structural_damping.value_or(damping_possible && e.structure);
  if (e.structural_damping && !damping_possible)
    errors.push_back(
        fmt::format("{}: key 'effects.structural_damping' = true contradicts "
                    "film.damping = 0: set film.damping > 0 [s]",
                    where));

  const bool fsi = e.fluid && e.structure;
  const bool prescribed = e.fluid && !s.fluid.motion.wall.empty();
  e.mesh_motion = g.mesh_motion.value_or(
      fsi ? MeshMotion::Asmrm
          : (prescribed ? MeshMotion::Algebraic : MeshMotion::None));
  if (e.mesh_motion != MeshMotion::None && !fsi && !prescribed)
    errors.push_back(fmt::format(
        "{}: key 'effects.mesh_motion' = \"{}\" needs a moving wall (a "
        "flexible structure, or fluid.motion); allowed here: \"none\"",
        where, to_string(e.mesh_motion)));
  if (prescribed && e.mesh_motion == MeshMotion::None)
    errors.push_back(fmt::format(
        "{}: key 'effects.mesh_motion' = \"none\" but fluid.motion moves "
        "wall '{}': the grid must follow it; allowed: \"algebraic\", "
        "\"asmrm\"",
        where, s.fluid.motion.wall));

  e.coupling = g.coupling.value_or(fsi ? Coupling::Strong : Coupling::None);
  if (e.coupling != Coupling::None && !fsi)
    errors.push_back(fmt::format(
        "{}: key 'effects.coupling' = \"{}\" needs a fluid and a flexible "
        "structure; allowed here: \"none\"",
        where, to_string(e.coupling)));
  if (e.fluid && !s.fluid.velocity_scale && fluid_velocity_scale(s) <= 0.0)
    errors.push_back(fmt::format(
        "{}: key 'fluid.velocity_scale' = \"auto\" finds no moving wall, "
        "inflow or lit film to derive it from; allowed: a number > 0 [m/s]",
        where));
  if (e.coupling == Coupling::None && fsi)
    errors.push_back(fmt::format(
        "{}: key 'effects.coupling' = \"none\" with a fluid and a flexible "
        "structure; allowed: \"strong\", \"weak\", \"one_way\"",
        where));
  if (fsi)
    film_in_fluid_checks(s, where, errors);
}

/// The largest step count a scene may ask for: beyond it a run would take
/// years at the cheapest measured step (0.03 ms, bench_plate), and step
/// counters near 2^31 would overflow.
constexpr double max_time_steps = 1e9;

/// Memory of the solvers a scene builds [bytes]: base + c n^exponent over
/// the cells or unknowns n, fitted to the peak resident set measured with
/// /usr/bin/time -f %M on one rank (bash bench/memory_estimate.sh; release
/// build, 2026-12):
///   fluid, steady cavity: 192 / 501 MB at 256^2 / 512^2 cells (1.6 kB a
///     cell); unsteady o_grid with a moving wall: 367 / 1189 MB (4.2 kB);
///   spline plate, run: 126 / 249 / 513 MB at 4355 / 16899 / 37635 unknowns
///     (the direct factorisation grows faster than n: exponent 1.25 fits
///     all three to 6 %);
///   FE plate P3, run: 143 / 322 MB at 9409 / 37249 unknowns.
struct MemoryModel
{
  double base;     ///< [bytes]
  double c;        ///< [bytes]
  double exponent; ///< [-]
  double operator()(double n) const { return base + c * std::pow(n, exponent); }
  /// The largest n within the memory m
  double limit(double m) const
  {
    return m > base ? std::pow((m - base) / c, 1.0 / exponent) : 0.0;
  }
};
constexpr MemoryModel fluid_steady_memory{90e6, 1650.0, 1.0};
constexpr MemoryModel fluid_unsteady_memory{95e6, 4300.0, 1.0};
constexpr MemoryModel spline_memory{90e6, 806.0, 1.25};
constexpr MemoryModel fe_memory{104e6, 422.0, 1.25};

/// Physical memory of this machine [bytes] (0 if unknown).
double machine_memory()
{
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * size : 0.0;
}

/// Refuse what cannot be built: indices beyond PETSc's 32-bit PetscInt, and
/// solvers whose estimated memory exceeds the machine's.
void size_checks(const Scene& s, const std::string& where,
                 std::vector<std::string>& errors)
{
  constexpr double index_limit = 2147483647.0; // 2^31 - 1, PetscInt
  const double memory = machine_memory();
  auto gib = [](double b) { return b / (1024.0 * 1024.0 * 1024.0); };
  const auto& c = s.fluid.grid.cells;
  const double cells = static_cast<double>(c[0]) * c[1] * c[2];
  // four unknowns a cell in the DMDA vectors, and the nodes of every rank
  const double fluid_index = std::max(
      4.0 * cells, static_cast<double>(c[0] + 1) * (c[1] + 1) * (c[2] + 1));
  if (fluid_index > index_limit)
    errors.push_back(fmt::format(
        "{}: key 'fluid.grid.cells' = [{}, {}, {}]: {:.3g} cells need {:.3g} "
        "indices, beyond the limit of {:.0f} of 32-bit PETSc indices; "
        "allowed: at most {:.3g} cells",
        where, c[0], c[1], c[2], cells, fluid_index, index_limit,
        index_limit / 4.0));
  else if (const MemoryModel& fm = s.fluid.mode == FluidMode::Unsteady
                                       ? fluid_unsteady_memory
                                       : fluid_steady_memory;
           memory > 0.0 && fm(cells) > memory)
    errors.push_back(fmt::format(
        "{}: key 'fluid.grid.cells' = [{}, {}, {}]: {:.3g} cells need about "
        "{:.1f} GiB, more than this machine's {:.1f} GiB; allowed: at most "
        "about {:.3g} cells here",
        where, c[0], c[1], c[2], cells, gib(fm(cells)), gib(memory),
        fm.limit(memory)));
  if (s.plate.mesh.empty())
  {
    const auto& n = s.plate.elements;
    const int k = s.plate.degree;
    const bool spline = s.plate.model == PlateModel::Spline;
    // unknowns, and the nonzeros of a stiffness row: 7 x 7 B-splines, or
    // the CIP stencil of degree k (the cell's and its facet neighbours')
    const double unknowns
        = spline ? static_cast<double>(n[0] + 1) * (n[1] + 3)
                 : static_cast<double>(k * n[0] + 1) * (k * n[1] + 1);
    const double row = spline ? 49.0 : 4.0 * (k + 1) * (k + 2);
    const MemoryModel& m = spline ? spline_memory : fe_memory;
    if (unknowns * row > index_limit)
      errors.push_back(fmt::format(
          "{}: key 'plate.elements' = [{}, {}]: {:.3g} unknowns with about "
          "{:.3g} matrix entries, beyond the limit of {:.0f} of 32-bit PETSc "
          "indices",
          where, n[0], n[1], unknowns, unknowns * row, index_limit));
    else if (memory > 0.0 && m(unknowns) > memory)
      errors.push_back(fmt::format(
          "{}: key 'plate.elements' = [{}, {}]: {:.3g} plate unknowns need "
          "about {:.1f} GiB, more than this machine's {:.1f} GiB; allowed: at "
          "most about {:.3g} unknowns here",
          where, n[0], n[1], unknowns, gib(m(unknowns)), gib(memory),
          m.limit(memory)));
  }
}

/// Checks between keys, after every key has been read.
/// A film in a fluid: a time-dependent flow, the film one plate body of the
/// grid with the film's size, its normal along z and its clamp at min x.
void film_in_fluid_checks(const Scene& s, const std::string& where,
                          std::vector<std::string>& errors)
{
  if (s.fluid.mode != FluidMode::Unsteady)
    errors.push_back(fmt::format(
        "{}: key 'fluid.mode' = \"steady\" with a flexible film: a coupled "
        "run steps in time; allowed: \"unsteady\"",
        where));
  if (!s.fluid.motion.wall.empty())
    errors.push_back(fmt::format(
        "{}: key 'fluid.motion.wall' = \"{}\": a prescribed wall motion and a "
        "flexible film cannot share the grid's mover; allowed: no "
        "[fluid.motion] with a film",
        where, s.fluid.motion.wall));
  std::vector<const FluidBody*> plates;
  for (const FluidBody& b : s.fluid.bodies)
    if (b.type == FluidBodyType::Plate
        && (s.coupling.wall.empty() || b.name == s.coupling.wall))
      plates.push_back(&b);
  if (plates.size() != 1)
  {
    std::string names;
    for (const FluidBody& b : s.fluid.bodies)
      if (b.type == FluidBodyType::Plate)
        names += (names.empty() ? "'" : ", '") + b.name + "'";
    errors.push_back(
        s.coupling.wall.empty()
            ? fmt::format("{}: a flexible film in a fluid is a [[fluid.body]] "
                          "of type \"plate\": found {} plate bodies ({}); "
                          "allowed: one, or name the film's with coupling.wall",
                          where, plates.size(), names.empty() ? "none" : names)
            : fmt::format("{}: key 'coupling.wall' = \"{}\" names no plate "
                          "body; allowed: {}",
                          where, s.coupling.wall,
                          names.empty() ? "none here" : names));
    return;
  }
  const FluidBody& b = *plates.front();
  const bool two_d = s.fluid.grid.cells[1] == 1;
  if (b.min[2] != b.max[2])
    errors.push_back(fmt::format(
        "{}: key 'fluid.body' (body '{}'): the film's plate must be normal to "
        "z (min[2] = max[2]), its length along x from its clamp at min[0] "
        "and its width along y; found min {} m, max {} m",
        where, b.name, array_text(b.min), array_text(b.max)));
  const double length = b.max[0] - b.min[0];
  if (std::abs(length - s.film.length) > 1e-9 * s.film.length)
    errors.push_back(fmt::format(
        "{}: key 'film.length' = {} m but the film's plate body '{}' is {} m "
        "long along x (max[0] - min[0]); allowed: the same length",
        where, s.film.length, b.name, length));
  const double width = two_d ? s.fluid.grid.length[1] : b.max[1] - b.min[1];
  if (std::abs(width - s.film.width) > 1e-9 * s.film.width)
    errors.push_back(fmt::format(
        fmt::runtime(
            two_d
                ? "{}: key 'film.width' = {} m but a 2-D scene's film spans "
                  "the "
                  "grid: fluid.grid.length[1] = {} m; allowed: the same width"
                : "{}: key 'film.width' = {} m but the film's plate body is {} "
                  "m wide along y (max[1] - min[1]); allowed: the same width"),
        where, s.film.width, width));
}

void cross_checks(Draft& d, const std::string& where,
                  const std::set<std::string>& given,
                  const std::filesystem::path& base,
                  std::vector<std::string>& errors)
{
  Scene& s = d.scene;
  if (s.light.mean - s.light.amplitude < 0.0)
    errors.push_back(fmt::format(
        "{}: keys 'light.mean' = {} and 'light.amplitude' = {} make the light "
        "intensity negative; allowed: amplitude <= mean",
        where, s.light.mean, s.light.amplitude));
  if (s.time.scheme == TimeScheme::GeneralizedAlpha)
    for (const char* key : {"time.newmark_beta", "time.newmark_gamma"})
      if (given.count(key))
        errors.push_back(fmt::format(
            "{}: key '{}' is set with time.scheme = \"generalized_alpha\", "
            "which derives beta and gamma from time.rho_infinity; allowed: "
            "one of the two",
            where, key));
  if (s.time.dt > s.time.end)
    errors.push_back(fmt::format(
        "{}: key 'time.dt' = {} exceeds 'time.end' = {}; allowed: dt <= end",
        where, s.time.dt, s.time.end));
  if (!s.plate.mesh.empty())
  {
    if (s.plate.model != PlateModel::Fe)
      errors.push_back(fmt::format(
          "{}: key 'plate.mesh' = \"{}\" is used only with plate.model = "
          "\"fe\" (plate.model is \"{}\")",
          where, s.plate.mesh.string(), to_string(s.plate.model)));
    std::filesystem::path p = s.plate.mesh;
    if (p.is_relative())
      p = base / p;
    if (!std::filesystem::is_regular_file(p))
      errors.push_back(fmt::format(
          "{}: key 'plate.mesh' = \"{}\": no such file ({}); allowed: a path "
          "to an existing gmsh .msh file, relative to the scene file",
          where, s.plate.mesh.string(), p.string()));
    else
    {
      s.plate.mesh = std::filesystem::absolute(p);
      // read it now: an unreadable mesh or one without a clamp is refused
      // before any work is done
      try
      {
        const auto m = plate::read_film_mesh(s.plate.mesh);
        if (m.clamp_edges() == 0)
        {
          const auto b = m.bounds();
          errors.push_back(fmt::format(
              "{}: key 'plate.mesh' = \"{}\": the mesh has no edge on x = 0 "
              "to clamp (its x runs from {} to {} m); allowed: a film mesh "
              "with a boundary edge on x = 0",
              where, s.plate.mesh.string(), b[0], b[1]));
        }
      }
      catch (const Error& e)
      {
        errors.push_back(
            fmt::format("{}: key 'plate.mesh': {}", where, e.what()));
      }
    }
  }
  const auto& fb = s.fluid.boundary;
  for (int dd = 0; dd < 3; ++dd)
  {
    const bool p0 = fb[2 * dd].type == FluidBoundaryType::Periodic;
    const bool p1 = fb[2 * dd + 1].type == FluidBoundaryType::Periodic;
    if (p0 != p1)
      errors.push_back(fmt::format(
          "{}: keys 'fluid.boundary.{}.type' and 'fluid.boundary.{}.type': "
          "periodic faces come in pairs; allowed: both \"periodic\" or "
          "neither",
          where, face_names[2 * dd], face_names[2 * dd + 1]));
    if (p0 && p1 && s.fluid.grid.cells[dd] < 2)
      errors.push_back(fmt::format(
          "{}: key 'fluid.grid.cells' = [{}, {}, {}]: a periodic direction "
          "needs at least 2 cells",
          where, s.fluid.grid.cells[0], s.fluid.grid.cells[1],
          s.fluid.grid.cells[2]));
  }
  if (s.fluid.grid.type == FluidGridType::OGrid)
  {
    const auto& g = s.fluid.grid;
    if (!(g.outer_radius > g.radius))
      errors.push_back(fmt::format(
          "{}: keys 'fluid.grid.radius' = {} and 'fluid.grid.outer_radius' = "
          "{}: allowed outer_radius > radius",
          where, g.radius, g.outer_radius));
    if (fb[0].type != FluidBoundaryType::Periodic)
      errors.push_back(fmt::format(
          "{}: key 'fluid.grid.type' = \"o_grid\" runs around the circle "
          "along x (i): fluid.boundary.xmin.type and xmax.type must be "
          "\"periodic\" (zmin is the circle, zmax the outer boundary)",
          where));
  }
  for (std::size_t m = 0; m < s.fluid.bodies.size(); ++m)
  {
    const FluidBody& b = s.fluid.bodies[m];
    const auto& g = s.fluid.grid;
    if (g.type != FluidGridType::Box)
    {
      errors.push_back(fmt::format(
          "{}: key 'fluid.body' (body '{}'): bodies need fluid.grid.type = "
          "\"box\"",
          where, b.name));
      continue;
    }
    int zero = 0, normal = -1;
    for (int c = 0; c < 3; ++c)
    {
      if (c == 1 && g.cells[1] == 1)
        continue; // the span of a 2-D scene
      const double lo = g.origin[c], hi = g.origin[c] + g.length[c];
      if (b.min[c] < lo || b.max[c] > hi || b.min[c] > b.max[c])
        errors.push_back(fmt::format(
            "{}: key 'fluid.body' (body '{}'): min[{}] = {}, max[{}] = {} m "
            "lie outside the grid's [{}, {}] m or are reversed; allowed: {} "
            "<= min <= max <= {}",
            where, b.name, c, b.min[c], c, b.max[c], lo, hi, lo, hi));
      if (b.max[c] == b.min[c])
      {
        ++zero;
        normal = c;
      }
    }
    (void)normal;
    if (b.type == FluidBodyType::Plate && zero != 1)
      errors.push_back(fmt::format(
          "{}: key 'fluid.body' (body '{}'): a plate has zero extent along "
          "exactly one direction (its normal), found {}",
          where, b.name, zero));
    if (b.type == FluidBodyType::Block && zero != 0)
      errors.push_back(fmt::format(
          "{}: key 'fluid.body' (body '{}'): a block needs min < max along "
          "every direction; use type = \"plate\" for a zero-thickness wall",
          where, b.name));
  }
  for (int f = 0; f < 6; ++f)
    if (!fb[f].name.empty() && fb[f].type != FluidBoundaryType::Wall)
      errors.push_back(fmt::format(
          "{}: key 'fluid.boundary.{}.name' = \"{}\" names a {} face; only "
          "walls have forces (allowed: type = \"wall\", or no name)",
          where, face_names[f], fb[f].name, to_string(fb[f].type)));
  if (const FluidMotion& mo = s.fluid.motion; !mo.wall.empty())
  {
    bool found = false;
    for (int f = 0; f < 6; ++f)
      found |= fb[f].name == mo.wall && fb[f].type == FluidBoundaryType::Wall;
    for (const FluidBody& b : s.fluid.bodies)
    {
      if (b.name != mo.wall)
        continue;
      if (b.type == FluidBodyType::Block)
        errors.push_back(fmt::format(
            "{}: key 'fluid.motion.wall' = \"{}\" names a block body; a "
            "prescribed motion moves a wall face or a plate body",
            where, mo.wall));
      found = true;
    }
    if (!found)
      errors.push_back(fmt::format(
          "{}: key 'fluid.motion.wall' = \"{}\" names no wall; allowed: the "
          "name of a wall face (fluid.boundary.<face>.name) or of a plate "
          "body",
          where, mo.wall));
    if (s.fluid.mode != FluidMode::Unsteady)
      errors.push_back(fmt::format(
          "{}: key 'fluid.motion.wall' = \"{}\": a moving wall needs "
          "fluid.mode = \"unsteady\"",
          where, mo.wall));
    if (!(mo.frequency > 0.0))
      errors.push_back(fmt::format(
          "{}: key 'fluid.motion.frequency' = {}: a moving wall needs a "
          "frequency > 0 [Hz]",
          where, mo.frequency));
    const auto& dir = mo.direction;
    if (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2] == 0.0)
      errors.push_back(fmt::format(
          "{}: key 'fluid.motion.direction' = [0, 0, 0]; allowed: a nonzero "
          "vector",
          where));
  }
  else if (s.fluid.motion.amplitude != 0.0)
    errors.push_back(fmt::format(
        "{}: key 'fluid.motion.amplitude' = {} without 'fluid.motion.wall'; "
        "name the wall that moves",
        where, s.fluid.motion.amplitude));
  for (std::size_t m = 0; m < s.fluid.patches.size(); ++m)
  {
    const auto& fp = s.fluid.patches[m];
    const int dd = fp.face / 2;
    for (int t = 0; t < 2; ++t)
    {
      const int e = (dd + 1 + t) % 3;
      const int ncell = s.fluid.grid.cells[e];
      if (!(0 <= fp.range[t][0] && fp.range[t][0] < fp.range[t][1]
            && fp.range[t][1] <= ncell))
        errors.push_back(fmt::format(
            "{}: key 'fluid.patch' (patch {} on {}): range [{}, {}) along "
            "{} lies outside the grid of {} cells there; allowed: 0 <= lo < "
            "hi <= {}",
            where, m + 1, face_names[fp.face], fp.range[t][0], fp.range[t][1],
            "xyz"[e], ncell, ncell));
    }
  }
  // the step count: an absurd one is refused before it overflows a counter
  // or runs for years (every run kind with a [time] loop)
  if (const double steps = s.time.end / s.time.dt;
      s.time.dt <= s.time.end && steps > max_time_steps)
    errors.push_back(fmt::format(
        "{}: keys 'time.end' = {} and 'time.dt' = {} make {:.3g} time steps; "
        "allowed: at most {:.0e} steps (raise time.dt or lower time.end)",
        where, s.time.end, s.time.dt, steps, max_time_steps));
  // a direction of one cell is a 2-D span: symmetry faces on both sides
  const bool has_fluid = std::any_of(given.begin(), given.end(),
                                     [](const std::string& k)
                                     { return k.rfind("fluid.", 0) == 0; });
  for (int dd = 0; dd < 3; ++dd)
    if (s.fluid.grid.cells[dd] == 1
        && (fb[2 * dd].type != FluidBoundaryType::Symmetry
            || fb[2 * dd + 1].type != FluidBoundaryType::Symmetry)
        && has_fluid)
      errors.push_back(fmt::format(
          "{}: key 'fluid.grid.cells' = [{}, {}, {}] has one cell along {}, "
          "which is a 2-D span, but fluid.boundary.{}.type = \"{}\" and "
          "fluid.boundary.{}.type = \"{}\"; allowed: \"symmetry\" on both "
          "faces of a one-cell direction, or at least 2 cells there",
          where, s.fluid.grid.cells[0], s.fluid.grid.cells[1],
          s.fluid.grid.cells[2], "xyz"[dd], face_names[2 * dd],
          to_string(fb[2 * dd].type), face_names[2 * dd + 1],
          to_string(fb[2 * dd + 1].type)));
  // line probes inside the fluid (the grid's outline: a box, or the annulus
  // of an o_grid around the origin), and not inside a block body
  for (const LineProbe& lp : s.output.lines)
    for (const auto* end : {&lp.from, &lp.to})
    {
      const auto& x = *end;
      const auto& g = s.fluid.grid;
      const bool two_d = g.cells[1] == 1;
      const char* which = end == &lp.from ? "from" : "to";
      std::string problem;
      if (g.type == FluidGridType::OGrid)
      {
        // the straight line between two points of the annulus may still cut
        // the circle: check the distance of the segment from the centre
        const double r = std::hypot(x[0], x[2]);
        if (r < g.radius * (1.0 - 1e-12) || r > g.outer_radius * (1.0 + 1e-12))
          problem = fmt::format("lies {} m from the o_grid's centre; allowed: "
                                "between fluid.grid.radius = {} and "
                                "fluid.grid.outer_radius = {} m",
                                r, g.radius, g.outer_radius);
      }
      else
        for (int c = 0; c < 3 && problem.empty(); ++c)
        {
          if (c == 1 && two_d)
            continue; // a 2-D scene is sampled at mid-span
          const double lo = g.origin[c], hi = g.origin[c] + g.length[c];
          const double tol = 1e-12 * g.length[c];
          if (x[c] < lo - tol || x[c] > hi + tol)
            problem = fmt::format("has {} = {} m outside the grid's [{}, {}] m",
                                  "xyz"[c], x[c], lo, hi);
        }
      if (!problem.empty())
        errors.push_back(fmt::format(
            "{}: key 'output.line' (line '{}'): {} = [{}, {}, {}] {}", where,
            lp.name, which, x[0], x[1], x[2], problem));
    }
  // no sample point inside a block body (its cells are blanked)
  for (const LineProbe& lp : s.output.lines)
    for (const FluidBody& b : s.fluid.bodies)
    {
      if (b.type != FluidBodyType::Block)
        continue;
      const bool two_d = s.fluid.grid.cells[1] == 1;
      for (int i = 0; i < lp.points; ++i)
      {
        const double t = static_cast<double>(i) / (lp.points - 1);
        bool in = true;
        for (int c = 0; c < 3; ++c)
        {
          const double x = lp.from[c] + t * (lp.to[c] - lp.from[c]);
          if (!(c == 1 && two_d))
            in &= x > b.min[c] && x < b.max[c];
        }
        if (in)
        {
          errors.push_back(fmt::format(
              "{}: key 'output.line' (line '{}'): point {} of {} lies inside "
              "the block body '{}', where there is no fluid; allowed: a line "
              "in the fluid",
              where, lp.name, i + 1, lp.points, b.name));
          break;
        }
      }
    }
  if (s.fluid.grid.type == FluidGridType::OGrid)
    for (const LineProbe& lp : s.output.lines)
    {
      // the segment's nearest approach to the centre in the x-z plane
      const double ax = lp.from[0], az = lp.from[2];
      const double dx = lp.to[0] - ax, dz = lp.to[2] - az;
      const double l2 = dx * dx + dz * dz;
      const double t
          = l2 > 0.0 ? std::clamp(-(ax * dx + az * dz) / l2, 0.0, 1.0) : 0.0;
      const double r = std::hypot(ax + t * dx, az + t * dz);
      const double r_ends
          = std::min(std::hypot(ax, az), std::hypot(lp.to[0], lp.to[2]));
      if (r < s.fluid.grid.radius * (1.0 - 1e-12)
          && r_ends >= s.fluid.grid.radius * (1.0 - 1e-12))
        errors.push_back(fmt::format(
            "{}: key 'output.line' (line '{}'): the line from [{}, {}, {}] to "
            "[{}, {}, {}] passes through the circle of fluid.grid.radius = {} "
            "m (nearest approach {} m); allowed: a line in the fluid",
            where, lp.name, lp.from[0], lp.from[1], lp.from[2], lp.to[0],
            lp.to[1], lp.to[2], s.fluid.grid.radius, r));
    }
  size_checks(s, where, errors);
}

Scene load_table(toml::table root, const std::string& name,
                 const std::filesystem::path& base,
                 const std::vector<std::string>& overrides)
{
  std::vector<std::string> errors;
  std::map<std::string, Source> source;

  // Keys given in the file.
  std::vector<std::pair<std::string, const toml::node*>> file_leaves;
  leaves(root, "", file_leaves);
  for (auto& [key, node] : file_leaves)
  {
    if (node->is_table())
    {
      // an empty table: a known one (say [light]) gives nothing, an unknown
      // one is a misspelling
      const bool known = std::any_of(
          specs().begin(), specs().end(),
          [&](const KeySpec& k) { return k.key.rfind(key + ".", 0) == 0; });
      if (!known)
        errors.push_back(unknown_table_message(name, key));
      continue;
    }
    if (!find_spec(key))
      errors.push_back(unknown_key_message(name, key));
    source[key] = Source::File;
  }
  if (file_leaves.empty() && overrides.empty())
    errors.push_back(fmt::format(
        "{}: the scene gives no keys; allowed: a scene with a [film] table (a "
        "film in vacuum) or a [fluid] table (a flow), for example "
        "scenes/film_default.toml",
        name));

  // --set overrides.
  for (const std::string& o : overrides)
  {
    const auto eq = o.find('=');
    const std::string where = fmt::format("--set {}", o);
    if (eq == std::string::npos || eq == 0)
    {
      errors.push_back(fmt::format(
          "{}: expected KEY=VALUE, for example film.thickness=25e-6", where));
      continue;
    }
    const std::string key = o.substr(0, eq);
    if (!find_spec(key))
    {
      errors.push_back(unknown_key_message(where, key));
      continue;
    }
    const toml::table v = parse_override_value(o.substr(eq + 1));
    if (auto problem = set_dotted(root, key, *v.get("v")); !problem.empty())
    {
      errors.push_back(fmt::format("{}: {}", where, problem));
      continue;
    }
    source[key] = Source::CommandLine;
  }

  // Read every known key.
  Draft d;
  d.scene.file = name;
  for (auto& spec : specs())
  {
    const toml::node* n = root.at_path(spec.key).node();
    if (!n)
      continue;
    if (std::string problem = spec.read(*n, d); !problem.empty())
    {
      const std::string where = source[spec.key] == Source::CommandLine
                                    ? fmt::format("--set {}", spec.key)
                                    : name;
      errors.push_back(fmt::format("{}: key '{}' = {}: {}", where, spec.key,
                                   node_text(*n), problem));
    }
  }

  std::set<std::string> given;
  for (auto& [k, src] : source)
    given.insert(k);
  cross_checks(d, name, given, base, errors);
  resolve_effects(d, name, given, errors);

  if (!errors.empty())
  {
    std::string msg = fmt::format("invalid scene {} ({} problem{}):", name,
                                  errors.size(), errors.size() == 1 ? "" : "s");
    for (auto& e : errors)
      msg += "\n  " + e;
    throw Error(msg);
  }

  // The resolved view: effects print their derived values.
  d.given.light = d.scene.effects.light;
  d.given.fluid = d.scene.effects.fluid;
  d.given.structure = d.scene.effects.structure;
  d.given.rarefaction = d.scene.effects.rarefaction;
  d.given.structural_damping = d.scene.effects.structural_damping;
  d.given.mesh_motion = d.scene.effects.mesh_motion;
  d.given.coupling = d.scene.effects.coupling;
  for (auto& spec : specs())
  {
    Source src = Source::Default;
    if (auto it = source.find(spec.key); it != source.end())
      src = it->second;
    else if (spec.key.rfind("effects.", 0) == 0)
      src = Source::Derived;
    d.scene.resolved.push_back(
        {spec.key, spec.print(d), spec.unit, spec.allowed, spec.doc, src});
  }
  return d.scene;
}

} // namespace

Scene load(const std::filesystem::path& file,
           const std::vector<std::string>& overrides)
{
  const std::string name = file.string();
  if (!std::filesystem::exists(file))
    throw Error(fmt::format("scene file '{}' not found", name));
  if (!std::filesystem::is_regular_file(file))
    throw Error(fmt::format("scene file '{}' is not a regular file", name));
  toml::table root;
  try
  {
    root = toml::parse_file(name);
  }
  catch (const toml::parse_error& e)
  {
    throw Error(fmt::format("{}:{}:{}: TOML syntax error: {}", name,
                            e.source().begin.line, e.source().begin.column,
                            e.description()));
  }
  return load_table(std::move(root), name,
                    std::filesystem::absolute(file).parent_path(), overrides);
}

Scene load_from_string(const std::string& toml_text, const std::string& name,
                       const std::vector<std::string>& overrides)
{
  toml::table root;
  try
  {
    root = toml::parse(toml_text, name);
  }
  catch (const toml::parse_error& e)
  {
    throw Error(fmt::format("{}:{}:{}: TOML syntax error: {}", name,
                            e.source().begin.line, e.source().begin.column,
                            e.description()));
  }
  return load_table(std::move(root), name, std::filesystem::current_path(),
                    overrides);
}

std::string to_toml(const Scene& scene)
{
  std::string out
      = fmt::format("# Resolved scene of {}\n", scene.file.string());
  std::string table;
  for (const ResolvedKey& k : scene.resolved)
  {
    const std::string t = k.key.substr(0, k.key.find('.'));
    if (t != table)
    {
      out += fmt::format("\n[{}]\n", t);
      table = t;
    }
    out += fmt::format("{} = {}  # {}{}{}\n", k.key.substr(t.size() + 1),
                       k.value, k.unit.empty() ? "" : "[" + k.unit + "] ",
                       to_string(k.source), ": " + k.doc);
  }
  return out;
}

std::string to_string(PlateModel m)
{
  return choice_name(plate_models, m);
}

std::string to_string(FluidBoundaryType t)
{
  return choice_name(boundary_types, t);
}

GasState gas_state(const Scene& s)
{
  // Veijola, Kuisma, Lahdenpera & Ryhanen (1995), Sensors and Actuators A
  // 48, 239-248: mu_e = mu / (1 + 9.638 Kn^1.159), a fit valid for
  // 0 <= Kn <= 880; lambda_amb is the mean free path at p_amb.
  constexpr double veijola_a = 9.638; // [-]
  constexpr double veijola_b = 1.159; // [-]
  constexpr double p_amb = 101325.0;  // [Pa], standard atmosphere
  const GasParameters& g = s.gas;
  GasState st;
  st.density = g.pressure / (g.gas_constant * g.temperature);
  st.length = g.knudsen_length.value_or(s.film.length);
  st.knudsen = (g.mean_free_path / st.length) * (p_amb / g.pressure);
  st.viscosity
      = s.effects.rarefaction
            ? g.viscosity / (1.0 + veijola_a * std::pow(st.knudsen, veijola_b))
            : g.viscosity;
  return st;
}

double fluid_density(const Scene& s)
{
  return s.fluid.density.value_or(gas_state(s).density);
}

double fluid_viscosity(const Scene& s)
{
  return s.fluid.viscosity.value_or(gas_state(s).viscosity);
}

double fluid_reference_length(const Scene& s)
{
  const auto& g = s.fluid.grid;
  if (s.fluid.reference_length)
    return *s.fluid.reference_length;
  if (g.type == FluidGridType::OGrid)
    return 2.0 * g.radius;
  return std::max(
      {g.length[0], g.cells[1] > 1 ? g.length[1] : 0.0, g.length[2]});
}

double fluid_velocity_scale(const Scene& s)
{
  if (s.fluid.velocity_scale)
    return *s.fluid.velocity_scale;
  double u = 0.0;
  for (auto& b : s.fluid.boundary)
    if (b.type == FluidBoundaryType::Wall || b.type == FluidBoundaryType::Inflow
        || b.type == FluidBoundaryType::Farfield)
      u = std::max(u, std::hypot(b.velocity[0], b.velocity[1], b.velocity[2]));
  // a prescribed oscillation: its largest wall speed 2 pi f X
  if (!s.fluid.motion.wall.empty())
    u = std::max(u, 2.0 * std::numbers::pi * s.fluid.motion.frequency
                        * s.fluid.motion.amplitude);
  // a lit film in a still gas: its expected tip speed
  return std::max(u, film_tip_speed(s));
}

double film_tip_speed(const Scene& s)
{
  if (!(s.effects.structure && s.effects.light))
    return 0.0;
  // the film as a narrow strip (free long edges): the beam's rigidity per
  // width E h^3 / 12, and the curvature of the photo-moment with the
  // strip's transverse moment free, kappa = (M_x - nu M_y) / (E h^3 / 12)
  constexpr double beta1_l = 1.87510407; // 1 + cos(x) cosh(x) = 0
  const auto& f = s.film;
  const double nu = f.poisson_ratio;
  const double ei = f.youngs_modulus * std::pow(f.thickness, 3) / 12.0;
  const double f1 = beta1_l * beta1_l
                    / (2.0 * std::numbers::pi * f.length * f.length)
                    * std::sqrt(ei / (f.density * f.thickness));
  const auto& l = s.light;
  const auto m = photo::resultants({f.youngs_modulus, nu},
                                   photo::profile_moments(f.thickness,
                                                          l.absorption_depth,
                                                          l.surface_strain),
                                   l.polarization_angle)
                     .moment;
  const double w
      = std::abs(m[0] - nu * m[1]) * f.length * f.length / (2.0 * ei);
  return 2.0 * std::numbers::pi * f1 * w;
}

std::string velocity_scale_source(const Scene& s)
{
  if (s.fluid.velocity_scale)
    return "given";
  double boundary = 0.0;
  for (auto& b : s.fluid.boundary)
    if (b.type == FluidBoundaryType::Wall || b.type == FluidBoundaryType::Inflow
        || b.type == FluidBoundaryType::Farfield)
      boundary = std::max(
          boundary, std::hypot(b.velocity[0], b.velocity[1], b.velocity[2]));
  const double motion = s.fluid.motion.wall.empty()
                            ? 0.0
                            : 2.0 * std::numbers::pi * s.fluid.motion.frequency
                                  * s.fluid.motion.amplitude;
  const double film = film_tip_speed(s);
  if (film >= boundary && film >= motion && film > 0.0)
    return "auto: the film's tip speed 2 pi f_1 |w_static| (Euler-Bernoulli "
           "estimate)";
  if (motion >= boundary && motion > 0.0)
    return "auto: the wall motion's speed 2 pi f X";
  return "auto: the largest boundary speed";
}

double fluid_beta(const Scene& s)
{
  // 4 U_ref^2: inside the working range 1-10 U_ref^2 where the pseudo-time
  // waves neither stiffen the iteration nor decouple p and u
  // (docs/theory.md, "Dual time stepping")
  constexpr double beta_factor = 4.0;
  const double u = fluid_velocity_scale(s);
  return s.fluid.beta.value_or(beta_factor * u * u);
}
std::string to_string(MeshMotion m)
{
  return choice_name(mesh_motions, m);
}
std::string to_string(Coupling c)
{
  return choice_name(couplings, c);
}
std::string to_string(photo::ScheduleKind k)
{
  return choice_name(schedules, k);
}
std::string to_string(Source s)
{
  switch (s)
  {
  case Source::Default:
    return "default";
  case Source::File:
    return "given";
  case Source::CommandLine:
    return "--set";
  case Source::Derived:
    return "derived";
  }
  return "?";
}

photo::LightSchedule light_schedule(const Scene& scene, double frequency)
{
  const LightParameters& l = scene.light;
  photo::LightSchedule s;
  s.kind = scene.effects.light ? l.schedule : photo::ScheduleKind::Off;
  s.frequency = frequency;
  s.phase = l.phase;
  s.mean = l.mean;
  s.amplitude = l.amplitude;
  s.duty_cycle = l.duty_cycle;
  return s;
}

/// The coupling lines of `lcefsi check`: scheme, acceleration, tolerances,
/// interface size and estimated cost.
std::string describe_coupling(const Scene& scene)
{
  const auto& c = scene.coupling;
  const auto& it = c.iteration;
  const auto& g = scene.fluid.grid;
  std::string out;
  const char* scheme = "";
  switch (scene.effects.coupling)
  {
  case Coupling::Strong:
    scheme = "strong: block Gauss-Seidel iterations of each step (fluid, "
             "then film) to the tolerance";
    break;
  case Coupling::Weak:
    scheme = "weak: one exchange a step (staggered, explicit)";
    break;
  case Coupling::OneWay:
    scheme = "one_way: the gas follows the film, the film feels no gas";
    break;
  case Coupling::None:
    scheme = "none";
    break;
  }
  out += fmt::format("  coupling               {}\n", scheme);
  if (scene.effects.coupling == Coupling::Strong)
  {
    std::string acc = to_string(it.acceleration);
    if (it.acceleration == coupling::AccelerationKind::Constant)
      acc += fmt::format(", relaxation {}", it.initial_relaxation);
    else if (it.acceleration == coupling::AccelerationKind::Aitken)
      acc += fmt::format(", first relaxation {}", it.aitken_initial_omega);
    else
      acc += fmt::format(", first relaxation {}, at most {} columns, "
                         "reuse of {} steps, filter {} ({})",
                         it.initial_relaxation, it.max_columns, it.reuse_steps,
                         to_string(it.filter), it.filter_epsilon);
    out += fmt::format(
        "                         acceleration {}\n"
        "                         tolerance |x~ - x| <= {} |x~| or <= {} m, "
        "at most {} iterations a step ({} when short)\n",
        acc, it.rtol, it.atol, it.max_iterations,
        c.on_unconverged_step == UnconvergedStep::Stop ? "stop" : "warn");
    out += c.interleaved
               ? fmt::format("                         loop: interleaved, {} "
                             "fluid sub-iterations per coupling iteration "
                             "until fluid and interface both converge\n",
                             c.interleaved_subiterations)
               : std::string("                         loop: nested, every "
                             "coupling iteration solves the fluid's step to "
                             "its tolerance\n");
  }
  static constexpr std::array<const char*, 3> predictors
      = {"the last step's", "linear extrapolation", "quadratic extrapolation"};
  out += fmt::format("                         predictor: {} interface "
                     "displacement\n",
                     predictors[c.predictor_order]);
  // the interface on a uniform grid (the body is snapped to grid lines)
  for (const FluidBody& b : scene.fluid.bodies)
  {
    if (b.type != FluidBodyType::Plate || !(c.wall.empty() || b.name == c.wall))
      continue;
    const bool two_d = g.cells[1] == 1;
    const long nx
        = std::lround((b.max[0] - b.min[0]) * g.cells[0] / g.length[0]);
    const long ny
        = two_d ? 1
                : std::lround((b.max[1] - b.min[1]) * g.cells[1] / g.length[1]);
    const auto& n = scene.plate.elements;
    const long unknowns = scene.plate.model == PlateModel::Spline
                              ? static_cast<long>(n[0] + 1) * (n[1] + 3)
                              : static_cast<long>(scene.plate.degree * n[0] + 1)
                                    * (scene.plate.degree * n[1] + 1);
    out += fmt::format(
        "  interface              the film is plate body '{}': {} {} and {} "
        "faces{}, {} plate unknowns{}\n",
        b.name, two_d ? nx + 1 : (nx + 1) * (ny + 1),
        two_d ? "stations along its length (2-D: width means)" : "nodes",
        nx * ny,
        g.clustering == std::array<double, 3>{0.0, 0.0, 0.0}
            ? ""
            : " (uniform-grid estimate)",
        unknowns,
        scene.plate.model == PlateModel::Fe && !scene.plate.mesh.empty()
            ? " (rectangle estimate)"
            : "");
    break;
  }
  // measured 1.8 (2-D) to 2.3 (3-D) us per cell and pseudo-iteration
  const double us = g.cells[1] == 1 ? 1.8 : 2.3;
  const double cells
      = static_cast<double>(g.cells[0]) * g.cells[1] * g.cells[2];
  const long steps
      = static_cast<long>(std::ceil(scene.time.end / scene.time.dt - 1e-9));
  const int iterations = scene.effects.coupling == Coupling::Strong ? 5 : 1;
  out += fmt::format(
      "  estimated cost         {:.3g} s: {} steps x {} coupling iterations "
      "(an assumed mean) x {} fluid sub-iterations at most x {:.3g} ms a "
      "sub-iteration\n",
      1e-6 * us * cells * steps * iterations * scene.fluid.subiterations, steps,
      iterations, scene.fluid.subiterations, 1e-3 * us * cells);
  return out;
}

std::string describe(const Scene& scene)
{
  std::string out = fmt::format("scene {}\n", scene.file.string());
  // Only the tables that the scene's effects use (simulate what is called
  // for); the others are listed by name.
  const Effects& fx = scene.effects;
  auto used = [&](const std::string& t)
  {
    if (t == "time")
      return fx.structure
             || (fx.fluid && scene.fluid.mode == FluidMode::Unsteady);
    if (t == "film" || t == "plate" || t == "light")
      return fx.structure;
    if (t == "fluid" || t == "gas")
      return fx.fluid;
    return true;
  };
  std::set<std::string> unused;
  std::string table;
  for (const ResolvedKey& k : scene.resolved)
  {
    const std::string t = k.key.substr(0, k.key.find('.'));
    if (!used(t) && k.source == Source::Default)
    {
      unused.insert(t);
      continue;
    }
    if (t != table)
    {
      out += fmt::format("[{}]\n", t);
      table = t;
    }
    out += fmt::format("  {:<22} = {:<14} {:<9} {:<8} {}\n",
                       k.key.substr(t.size() + 1), k.value, k.unit,
                       to_string(k.source), k.doc);
  }

  if (!unused.empty())
  {
    std::string names;
    for (auto& t : unused)
      names += (names.empty() ? "[" : ", [") + t + "]";
    out += fmt::format("not used by this scene (defaults not shown): {}\n",
                       names);
  }
  const Effects& e = scene.effects;
  auto on = [](bool b) { return b ? "on" : "off"; };
  out += "effects\n";
  out += fmt::format("  light                  {}\n", on(e.light));
  out += fmt::format("  fluid                  {}{}\n", on(e.fluid),
                     e.fluid ? "" : " (a structural run in vacuum)");
  out += fmt::format("  structure              {}\n", on(e.structure));
  out += fmt::format("  rarefaction            {}\n", on(e.rarefaction));
  out += fmt::format("  structural_damping     {}\n", on(e.structural_damping));
  out += fmt::format("  mesh_motion            {}\n", to_string(e.mesh_motion));
  out += fmt::format("  coupling               {}\n", to_string(e.coupling));

  // Derived film quantities.
  const FilmParameters& f = scene.film;
  if (e.structure)
  {
    const double nu = f.poisson_ratio;
    const double D = f.youngs_modulus * std::pow(f.thickness, 3)
                     / (12.0 * (1.0 - nu * nu));
    out += "derived\n";
    out += fmt::format("  flexural rigidity D    = {:.6g} N m\n", D);
    out += fmt::format("  areal density rho h    = {:.6g} kg/m^2\n",
                       f.density * f.thickness);
    if (e.light)
    {
      const LightParameters& l = scene.light;
      const auto b = photo::dunn_bilayer(f.thickness, l.absorption_depth,
                                         l.surface_strain);
      const auto m = photo::resultants(
          {f.youngs_modulus, nu},
          photo::profile_moments(f.thickness, l.absorption_depth,
                                 l.surface_strain),
          l.polarization_angle);
      out += fmt::format("  bilayer eps_pl, h1     = {:.6g}, {:.6g} m\n",
                         b.strain, b.h1);
      out += fmt::format("  photo-moment M_ph      = ({:.6g}, {:.6g}, {:.6g}) "
                         "N at full light\n",
                         m.moment[0], m.moment[1], m.moment[2]);
    }
    if (f.thickness > 0.1 * std::min(f.length, f.width))
      out += fmt::format("  note: h / min(length, width) = {:.3g} > 0.1; the "
                         "Kirchhoff plate model assumes a thin film\n",
                         f.thickness / std::min(f.length, f.width));
  }

  out += "solvers\n";
  if (e.fluid)
  {
    const auto& g = scene.fluid.grid;
    const double u = fluid_velocity_scale(scene);
    const double l = fluid_reference_length(scene);
    const GasState gs = gas_state(scene);
    out += fmt::format(
        "  gas                    rho_e {:.6g} kg/m^3 (ideal gas{}), mu_e "
        "{:.6g} Pa s, Kn {:.4g} (Delta {:.4g} m), rarefaction {}\n",
        gs.density,
        scene.fluid.density ? ", not used: fluid.density given" : "",
        gs.viscosity, gs.knudsen, gs.length,
        scene.effects.rarefaction ? "on" : "off");
    out += fmt::format(
        "  fluid                  artificial-compressibility finite volumes, "
        "{} x {} x {} cells ({}), AF-ADI\n"
        "                         rho {:.6g} kg/m^3, mu {:.6g} Pa s, Re "
        "{:.6g}, "
        "beta {:.6g} m^2/s^2, CFL {}\n"
        "                         velocity scale {:.6g} m/s ({})\n",
        g.cells[0], g.cells[1], g.cells[2],
        g.cells[1] == 1 ? "2-D, span y" : "3-D", fluid_density(scene),
        fluid_viscosity(scene),
        u * l * fluid_density(scene) / fluid_viscosity(scene),
        fluid_beta(scene), scene.fluid.cfl, u, velocity_scale_source(scene));
    if (const FluidMotion& mo = scene.fluid.motion; !mo.wall.empty())
    {
      const double rho = fluid_density(scene), mu = fluid_viscosity(scene);
      const double omega = 2.0 * std::numbers::pi * mo.frequency;
      out += fmt::format(
          "  wall motion            '{}' displaced by {:.6g} m cos(2 pi "
          "{:.6g} Hz t) along ({:.3g}, {:.3g}, {:.3g}); grid moved by the {} "
          "mover; oscillatory Re rho omega L^2 / (4 mu) = {:.6g}\n",
          mo.wall, mo.amplitude, mo.frequency, mo.direction[0], mo.direction[1],
          mo.direction[2], to_string(scene.effects.mesh_motion),
          rho * omega * l * l / (4.0 * mu));
    }
    // measured 1.8 (2-D) to 2.3 (3-D) us per cell and pseudo-iteration
    const double us = g.cells[1] == 1 ? 1.8 : 2.3;
    const double cells
        = static_cast<double>(g.cells[0]) * g.cells[1] * g.cells[2];
    out += fmt::format("  estimated cost         {:.3g} s per 1000 "
                       "pseudo-iterations ({} us per cell-iteration)\n",
                       1e-3 * us * cells, us);
    if (scene.fluid.mode == FluidMode::Unsteady)
    {
      const long steps
          = static_cast<long>(std::ceil(scene.time.end / scene.time.dt - 1e-9));
      out += fmt::format("  time                   dual time stepping (BDF2), "
                         "{} steps of {:.6g} s to {:.6g} s, at most {} "
                         "sub-iterations each: at most {:.3g} s\n",
                         steps, scene.time.dt, scene.time.end,
                         scene.fluid.subiterations,
                         1e-6 * us * cells * steps * scene.fluid.subiterations);
    }
  }
  if (e.fluid && e.structure)
    out += describe_coupling(scene);
  if (e.structure)
  {
    const auto& n = scene.plate.elements;
    if (scene.plate.model == PlateModel::Spline)
      out += fmt::format("  plate                  cubic B-spline, {} x {} "
                         "intervals, {} unknowns\n",
                         n[0], n[1], (n[0] + 1) * (n[1] + 3));
    else if (!scene.plate.mesh.empty())
      out += fmt::format(
          "  plate                  finite elements of degree {} "
          "(C0 interior penalty) on {}\n",
          scene.plate.degree, scene.plate.mesh.string());
    else
    {
      // a structured rectangle: (k n_x + 1)(k n_y + 1) Lagrange nodes
      const int k = scene.plate.degree;
      out += fmt::format("  plate                  finite elements {}{} (C0 "
                         "interior penalty), {} x {} rectangle, {} unknowns\n",
                         scene.plate.quadrilaterals ? "Q" : "P", k, n[0], n[1],
                         (k * n[0] + 1) * (k * n[1] + 1));
    }
    if (scene.time.scheme == TimeScheme::GeneralizedAlpha)
      out += fmt::format("  time                   generalised-alpha (Chung "
                         "and Hulbert), rho_infinity {}\n",
                         scene.time.rho_infinity);
    else if (scene.time.newmark_beta == 0.25 && scene.time.newmark_gamma == 0.5)
      out += "  time                   Newmark (average acceleration)\n";
    else
      out += fmt::format(
          "  time                   Newmark, beta {}, gamma {}\n",
          scene.time.newmark_beta, scene.time.newmark_gamma);
    const long steps
        = static_cast<long>(std::ceil(scene.time.end / scene.time.dt - 1e-9));
    out += fmt::format("  steps                  {} of {:.6g} s to {:.6g} s\n",
                       steps, scene.time.dt, scene.time.end);
    if (scene.plate.model == PlateModel::Spline)
    {
      // Newmark step time measured by bench/bench_plate (one core):
      // 0.031, 0.12, 0.80, 6.3 ms at 99, 323, 1155, 4355 unknowns;
      // interpolated log-log.
      constexpr std::array<double, 4> bn = {99, 323, 1155, 4355};
      constexpr std::array<double, 4> bt
          = {0.031e-3, 0.123e-3, 0.80e-3, 6.31e-3};
      const double un = static_cast<double>(n[0] + 1) * (n[1] + 3);
      int m = 0;
      while (m < 2 && un > bn[m + 1])
        ++m;
      const double slope
          = std::log(bt[m + 1] / bt[m]) / std::log(bn[m + 1] / bn[m]);
      const double t_step = bt[m] * std::pow(un / bn[m], slope);
      out += fmt::format("  estimated cost         {:.3g} s of time stepping "
                         "(bench_plate timings)\n",
                         steps * t_step);
    }
  }
  return out;
}

} // namespace lcefsi::scene

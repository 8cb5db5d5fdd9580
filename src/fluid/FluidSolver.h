// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "fluid/Grid.h"
#include "fluid/ac.h"

#include <array>
#include <functional>
#include <memory>
#include <petscvec.h>
#include <string>
#include <vector>

namespace lcefsi::fluid
{

/// Cell or face index (i, j, k).
using Idx3 = std::array<std::int32_t, 3>;

/// Boundary condition types of a grid face (docs/theory.md, "Boundary
/// faces").
enum class BoundaryType
{
  Wall,          ///< no slip, wall velocity given, p_w = 1.5 p_1 - 0.5 p_2
  Inflow,        ///< velocity given, pressure extrapolated
  Outflow,       ///< pressure given, velocity extrapolated
  Extrapolation, ///< zero gradient of p and u (simple radiation)
  Symmetry,      ///< slip plane: u.n = 0, zero tangential stress
  Periodic,      ///< set by the grid
  Farfield       ///< characteristic far field: incoming waves from the
                 ///< free stream (velocity, pressure), outgoing from inside
                 ///< (docs/theory.md Eq. F24)
};

/// A boundary condition on one of the six grid faces.
struct BoundaryCondition
{
  BoundaryType type = BoundaryType::Wall;
  /// Wall or inflow velocity [m/s]
  Vec3 velocity = {0.0, 0.0, 0.0};
  /// A wall that moves with the grid: its velocity is that of its faces
  /// (the time derivative of the face centres, by the step's BDF weights),
  /// not `velocity`
  bool moving = false;
  /// Optional inflow velocity profile u(x) [m/s] at boundary face centres
  std::function<Vec3(const Vec3&)> profile;
  /// Outflow pressure [Pa]
  double pressure = 0.0;
  /// Optional outflow pressure profile p(x) [Pa] at boundary face centres
  std::function<double(const Vec3&)> pressure_profile;
  /// Name of a wall for force reports (empty: not reported)
  std::string name;
};

/// Force of the fluid on a wall, SI units.
struct WallForce
{
  /// Pressure part and viscous part [N]
  Vec3 pressure{0.0, 0.0, 0.0}, viscous{0.0, 0.0, 0.0};
  /// Wetted area [m^2]
  double area = 0.0;
  /// Total force [N]
  Vec3 total() const
  {
    return {pressure[0] + viscous[0], pressure[1] + viscous[1],
            pressure[2] + viscous[2]};
  }
};

/// Force [N] of the fluid on one wall face: the face (f - 1/2) of direction
/// `direction`, f its index; both fluid sides of a wall inside the grid
/// summed (a face whose sides lie on two ranks is listed on both, each with
/// its side's part).
struct FaceForce
{
  int direction = 0;
  std::array<std::int32_t, 3> face{};
  Vec3 force{0.0, 0.0, 0.0};
  /// The wall's velocity on the face [m/s], the one its flux used: on a wall
  /// that moves with the grid the BDF derivative of the face centre
  Vec3 velocity{0.0, 0.0, 0.0};
};

/// A boundary condition on part of a grid face: the cells with transverse
/// indices lo <= index < hi in the face's two other directions (in the
/// order d+1, d+2 mod 3). Later patches override earlier ones and the face's
/// own condition.
struct BoundaryPatch
{
  /// Face 0..5: xi-, xi+, eta-, eta+, zeta-, zeta+
  int face = 0;
  /// Cell index ranges [lo, hi) along directions (d+1) % 3 and (d+2) % 3
  std::array<std::array<std::int32_t, 2>, 2> range{};
  BoundaryCondition condition;
};

/// A solid block inside the grid: the cells lo <= (i, j, k) < hi are
/// blanked (not solved), and the faces between them and fluid cells are
/// no-slip walls (a square cylinder in an H-grid).
struct BlankedBlock
{
  Idx3 lo{}, hi{};
  /// Wall velocity [m/s]
  Vec3 velocity = {0.0, 0.0, 0.0};
  /// Name for force reports ("" = not reported)
  std::string name;
  /// Moves with the grid (see BoundaryCondition::moving)
  bool moving = false;
};

/// A zero-thickness no-slip wall on the grid surface of direction d between
/// cells index - 1 and index, over the cells lo <= c < hi of the two other
/// directions (d+1, d+2) mod 3 (a flap or film). Each side sees its own
/// wall: fluxes, MUSCL stencils, viscous differences and ADI lines do not
/// reach across.
struct InternalWall
{
  int direction = 2;
  std::int32_t index = 1;
  std::array<std::array<std::int32_t, 2>, 2> range{};
  Vec3 velocity = {0.0, 0.0, 0.0};
  std::string name;
  /// Moves with the grid (see BoundaryCondition::moving)
  bool moving = false;
};

/// The pseudo-time iteration (docs/theory.md, "Multigrid").
enum class PseudoSolver
{
  AfAdi,       ///< the AF-ADI scheme alone, on the grid itself (the paper's)
  Multigrid,   ///< FAS multigrid cycles with AF-ADI smoothing on every level
  NewtonKrylov ///< Jacobian-free Newton-Krylov: GMRES preconditioned by an
               ///< AF-ADI sweep, pseudo-transient continuation
};

/// FAS multigrid cycle parameters.
struct MultigridParameters
{
  /// Grid levels, the given one included (0: as many as the grid and its
  /// decomposition allow, down to two cells a rank per direction)
  int levels = 0;
  /// Cycle index: 1 = V cycle, 2 = W cycle
  int cycle = 1;
  /// AF-ADI iterations before and after the coarse-grid correction
  int pre_smoothing = 1, post_smoothing = 1;
  /// AF-ADI iterations on the coarsest level per visit
  int coarsest_iterations = 4;
  /// First-order upwind fluxes on the coarse levels (more dissipative, the
  /// usual choice elsewhere; measured slower here, docs/theory.md); false:
  /// the given grid's reconstruction on every level
  bool coarse_first_order = false;
};

/// Jacobian-free Newton-Krylov parameters (docs/theory.md, "Newton-Krylov").
struct NewtonKrylovParameters
{
  /// GMRES iterations per Newton step at most (no restart)
  int krylov_iterations = 20;
  /// Relative drop of the linear residual that ends a Newton step [-]
  double linear_tolerance = 0.1;
  /// Largest pseudo-time CFL the continuation grows to [-]: the CFL is
  /// fluid.cfl times the drop of the nonlinear residual so far
  double cfl_max = 1e4;
};

/// Fluid solver parameters, SI units.
struct FluidParameters
{
  /// Pseudo-time iteration and its multigrid cycle
  PseudoSolver solver = PseudoSolver::AfAdi;
  MultigridParameters multigrid;
  NewtonKrylovParameters newton_krylov;
  /// Density rho [kg/m^3]
  double density = 1.0;
  /// Dynamic viscosity mu [Pa s]
  double viscosity = 1e-2;
  /// Artificial-compressibility parameter beta [m^2/s^2]
  double beta = 4.0;
  /// Pseudo-time CFL number [-]
  double cfl = 3.0;
  /// Stop when every equation's residual fell by this factor [-]
  double rtol = 1e-10;
  /// ... or when every residual is below this [m^2/s^2 per m]
  double atol = 1e-14;
  /// Pseudo-iteration limit
  int max_iterations = 20000;
  /// MUSCL reconstruction and kappa
  ac::Reconstruction reconstruction = ac::Reconstruction::VanAlbada;
  double kappa = 1.0 / 3.0;
  /// Velocity scale [m/s] for the limiter's small number
  double velocity_scale = 1.0;
  /// Boundary conditions of the faces xi-, xi+, eta-, eta+, zeta-, zeta+
  std::array<BoundaryCondition, 6> boundary{};
  /// Conditions on parts of faces, over the face conditions
  std::vector<BoundaryPatch> patches;
  /// Solid blocks and zero-thickness walls inside the grid
  std::vector<BlankedBlock> blanked;
  std::vector<InternalWall> internal_walls;
  /// Optional volume source per unit mass: (continuity [1/s], momentum
  /// [m/s^2]) at a point, subtracted from the residual as V s (manufactured
  /// solutions)
  std::function<std::array<double, 4>(const Vec3&)> source;
  /// Initial velocity [m/s] and pressure [Pa]
  Vec3 initial_velocity = {0.0, 0.0, 0.0};
  double initial_pressure = 0.0;
};

/// Outcome of a steady solve.
struct SteadyResult
{
  int iterations = 0;
  bool converged = false;
  /// Final residual norms per equation (continuity, momentum x, y, z)
  std::array<double, 4> residual{};
  /// Residual history: iteration and max over equations of the norm
  std::vector<std::pair<int, double>> history;
  double wall_time_s = 0.0;
  /// Work in fine-grid AF-ADI iterations (a multigrid cycle counts its
  /// smoothing on every level by the level's share of the cells)
  double work_units = 0.0;
  /// The signal (SIGINT, SIGTERM) that stopped the iteration early, or 0
  int interrupted_by = 0;
};

/// Sub-iteration control of a physical time step (dual time stepping).
struct DualTimeParameters
{
  /// Stop when every equation's residual fell by this factor from the
  /// step's first sub-iteration [-]
  double rtol = 1e-3;
  /// ... or when every residual is below this floor [m/s^2]
  double atol = 1e-10;
  /// Sub-iteration limit per step
  int max_subiterations = 50;
  /// Start the sub-iterations from Q^n + w (Q^n - Q^(n-1)), w = dt_n /
  /// dt_(n-1), instead of Q^n
  bool extrapolate = false;
  /// A repeated trial of the same step (a coupled step's next iteration):
  /// start from the last trial's state, not from Q^n; the drop is still
  /// measured from the residual of Q^n at the new grid position, so every
  /// trial of the step meets the same residual
  bool warm_start = false;
};

/// Outcome of one physical time step.
struct StepResult
{
  /// Step number (1 = the first step from the initial state)
  int step = 0;
  /// Time at the end of the step [s]
  double time = 0.0;
  /// Sub-iterations taken (multigrid: cycles)
  int subiterations = 0;
  /// Their work in fine-grid AF-ADI iterations (SteadyResult::work_units)
  double work_units = 0.0;
  bool converged = false;
  /// Final residual norms per equation (continuity, momentum x, y, z)
  std::array<double, 4> residual{};
  /// Largest of them, and its drop relative to the first sub-iteration
  double residual_max = 0.0, residual_drop = 0.0;
  /// Cell with the largest |R| / V at the end of the step
  Idx3 worst_cell{};
};

/// @brief Artificial-compressibility finite-volume solver for incompressible
/// Navier-Stokes on a curvilinear structured grid (paper Eqs. 14-17; the
/// scheme of docs/theory.md Sec. 3, whose Eqs. F1-F27 are cited here).
///
/// Per pseudo-iteration (steady): (1) ghost exchange and boundary ghosts;
/// (2) residual R = sum over faces of (upwind AC flux with MUSCL states,
/// Eq. F7, minus the viscous flux with the full metric tensor, Eq. F12);
/// (3) local pseudo-time steps from the CFL number (Eq. F18); (4) Beam-Warming
/// approximate factorisation, three sweeps of 4x4 block-tridiagonal line
/// solves (Eqs. F19-F20) with first-order split Jacobians and the viscous
/// diagonal in the factors; lines end at physical boundaries (with implicit
/// closure) and at subdomain boundaries (neighbour correction lagged to 0),
/// so the converged state does not depend on the decomposition.
///
/// A direction with one cell whose two faces are symmetry planes is a 2-D
/// span: its fluxes cancel identically and it is skipped.
///
/// @note Collective on the grid's communicator.
class FluidSolver
{
public:
  FluidSolver(std::shared_ptr<Grid> grid, const FluidParameters& p);
  ~FluidSolver();
  FluidSolver(const FluidSolver&) = delete;
  FluidSolver& operator=(const FluidSolver&) = delete;
  FluidSolver(FluidSolver&&) = delete;
  FluidSolver& operator=(FluidSolver&&) = delete;

  /// @brief Set Q = (p / rho, u) everywhere.
  /// @param[in] pressure Pressure [Pa]
  /// @param[in] velocity Velocity [m/s]
  void set_uniform(double pressure, const Vec3& velocity);

  /// @brief Set Q from a function of the cell centre: returns (p [Pa], u).
  void set(const std::function<std::array<double, 4>(const Vec3&)>& f);

  /// @brief Residual R (flux balance per cell, [m^5/s^3] and [m^4/s^2]) of
  /// the current state for owned cells, ordered as grid().owned().
  /// @note Collective
  const std::vector<double>& residual();

  /// @brief Iterate in pseudo-time to a steady state. With no outflow
  /// boundary the pressure level is set to a zero volume-weighted mean.
  /// @throws lcefsi::Divergence naming iteration, cell and residual on NaN
  SteadyResult solve_steady();

  /// @brief Start physical time stepping at time t0 from the current state.
  void start_unsteady(double t0);

  /// @brief Advance one physical step of size dt (Eqs. F22-F23): BDF2 on
  /// the momentum rows (BDF1 on the first step after start_unsteady, and
  /// variable-step BDF2 weights when dt changes), pseudo-time
  /// sub-iterations of the AF-ADI scheme until the residual dropped by
  /// p.rtol or fell below p.atol, or p.max_subiterations. A step that ends
  /// unconverged is returned as such (the caller decides).
  /// @throws lcefsi::Divergence naming step, sub-iteration, cell and
  /// residual on a non-finite residual
  StepResult advance(double dt, const DualTimeParameters& p);

  /// @brief Solve the step n -> n+1 as advance() does, from the accepted
  /// level n (its state, time levels and grid-velocity history) as often as
  /// asked, without keeping it: a coupled step is tried until its interface
  /// converges. Call move_grid() before each trial on a moving grid.
  /// @post state() is the trial level n+1
  StepResult solve_step(double dt, const DualTimeParameters& p);
  /// @brief Keep the last solved trial: shift the time levels, commit the
  /// grid and its face-velocity history, advance the time.
  void accept_step();
  /// @brief Drop the last solved trial: the state of level n again (the
  /// grid stays at the trial position until the next move_grid()).
  void reject_step();

  /// @brief Move the grid to its position at the end of the next step
  /// (before advance()): the step then uses the face sweeps from the last
  /// committed level (the BDF geometric conservation law, Eqs. F25-F26),
  /// and walls marked `moving` take the velocity of their faces. May be
  /// called again before advance() with a new trial position.
  /// @throws lcefsi::Error naming the step and cell on a non-positive
  /// volume
  /// @note Collective
  void move_grid(const NodeFunction& next);

  /// @brief Write the solver's state between time steps for a checkpoint:
  /// Q and its time levels, the time and step, every level's grid and face
  /// velocities.
  /// @pre No step is pending (after accept_step())
  void save(archive::Writer& w) const;
  /// @brief Restore what save() wrote, on the same decomposition and
  /// parameters: the next solve_step() is that of the uninterrupted run.
  void load(archive::Reader& r);

  /// @brief Force of the fluid on the wall faces named `name`: rho times
  /// the momentum flux the residual sends through those faces out of the
  /// fluid, computed by the same code (wall_flux), so the load handed to a
  /// structure is the momentum the fluid loses (docs/theory.md, "Far field,
  /// bodies and forces"). Pressure part: the inviscid flux
  /// p_w S_out + u_w (u_w . S_out + kt_out), the second term zero on a wall
  /// that moves with its faces; viscous part: -nu (grad u)^T S_out, grad u
  /// from the wall-face differences. Faces of blanked cells are not wetted.
  /// @note Collective
  WallForce wall_force(const std::string& name);

  /// @brief The force of wall_force() face by face: pressure and viscous
  /// traction times area, summed over the fluid sides of each face (the
  /// jump across a zero-thickness wall), for the faces of this rank.
  /// @note Collective (ghost exchange)
  std::vector<FaceForce> wall_face_forces(const std::string& name);

  /// @return Physical time [s] of the current state
  double time() const { return _time; }

  /// @return The grid
  const Grid& grid() const { return *_grid; }
  /// @return Parameters
  const FluidParameters& parameters() const { return _p; }
  /// @return Global state vector (dof 4: p / rho, u1, u2, u3)
  Vec state() const { return _q; }
  /// @return Kinematic viscosity nu [m^2/s]
  double kinematic_viscosity() const { return _nu; }
  /// @return Whether direction d is skipped (a 2-D span)
  bool skipped(int d) const { return _skip[d]; }
  /// @return Grid levels of the multigrid cycle (1 without multigrid)
  int levels() const { return 1 + static_cast<int>(_coarse.size()); }

  /// @return Q of an owned cell (p / rho, u)
  ac::State cell_state(std::int32_t i, std::int32_t j, std::int32_t k) const;

  /// @brief Sample p [Pa] and u [m/s] at points: trilinear interpolation
  /// between the eight cell centres around each point (solved on the
  /// curvilinear grid by Newton), with the boundary-face states imposed on
  /// the boundary (a wall point returns the wall velocity).
  /// @return (p, u1, u2, u3) per point, on every rank
  /// @throws lcefsi::Error naming a point outside the grid
  /// @note Collective
  std::vector<std::array<double, 4>> sample(const std::vector<Vec3>& points);

  /// @brief Gather (p [Pa], u1, u2, u3) of all cells to rank 0, cell
  /// (i, j, k) at index i + n0 (j + n1 k).
  /// @return The gathered values on rank 0, empty elsewhere
  /// @note Collective
  std::vector<double> gather() const;

  /// @brief Residual norms per equation: sqrt(mean over cells of (R/V)^2)
  /// @note Collective
  std::array<double, 4> residual_norms(const std::vector<double>& r) const;

private:
  /// Result of a run of pseudo-iterations
  struct PseudoRun
  {
    int iterations = 0;
    double work_units = 0.0;
    bool converged = false;
    std::array<double, 4> residual{};
    double worst = 0.0, drop = 1.0;
    /// residual of the first iterate [m/s^2]
    double first = 0.0;
    /// the signal that stopped a steady iteration (progress = true), or 0
    int interrupted_by = 0;
  };
  /// Pseudo-iterate until the residual dropped by rtol or fell below atol,
  /// or max_iterations; `history` (optional) receives every residual. The
  /// drop is measured from `reference` if > 0 [m/s^2], else from the first
  /// iterate's residual
  PseudoRun pseudo_iterate(double rtol, double atol, int max_iterations,
                           std::vector<std::pair<int, double>>* history,
                           bool progress, const std::string& where,
                           double reference = 0.0);
  /// One AF-ADI update of the state from the residual in _r (the local
  /// array _ql held; released on return)
  void af_adi_update();
  /// n AF-ADI iterations (residual, pseudo-time steps, sweeps, update)
  void smooth(int n);
  /// The factored sweeps of an AF-ADI iteration, x = P^-1 rhs with
  /// P = (D + L_xi) D^-1 (D + L_eta) D^-1 (D + L_zeta): rhs in _x2
  /// (overwritten), x into _x1; the local array _ql held
  void factored_solve();
  // Newton-Krylov (fluid/newton_krylov.cpp)
  /// One Newton step from the residual in _r (the local array _ql held;
  /// released on return): GMRES on (V / dtau + dR/dQ) dQ = -R at the
  /// pseudo-time CFL fluid.cfl times `growth` (at most cfl_max); returns its
  /// work units
  double newton_krylov_update(double growth);
  /// PETSc's Krylov solver, its shell operator and preconditioner and their
  /// vectors, made at the first Newton step
  struct KrylovWork;
  struct KrylovWorkDeleter
  {
    void operator()(KrylovWork* w) const;
  };
  std::unique_ptr<KrylovWork, KrylovWorkDeleter> _krylov;
  /// y = (V / dtau + dR/dQ) v, the Jacobian by a finite difference
  void jacobian_times(KrylovWork& w, Vec v, Vec y);
  /// y = P^-1 v (factored_solve)
  void precondition(Vec v, Vec y);
  // Multigrid (fluid/multigrid.cpp): the coarse levels, built once
  void build_levels();
  /// One FAS cycle from level l (0 = this grid) down, `done` of its
  /// pre-smoothing iterations already taken; adds its work
  void cycle(int l, double& work, int done = 0);
  /// Level l (0 = this solver)
  FluidSolver& level(int l) { return l == 0 ? *this : *_coarse[l - 1]; }
  /// Restrict the state and residual of level l to level l + 1 and set its
  /// FAS forcing; returns the restricted state (owned cells)
  std::vector<double> restrict_to(int l);
  /// Add the coarse correction of level l + 1 (its state minus q0) to
  /// level l, trilinearly interpolated between coarse cell centres
  void prolong_from(int l, const std::vector<double>& q0);
  /// Copy the physical-time weights and the grid's motion terms of this
  /// step to the coarse levels
  void sync_levels();
  /// Cell with the largest |R_c| / V over all ranks (non-finite first)
  std::pair<Idx3, double> worst_cell() const;
  /// Set the volume-mean pressure to zero when no outflow fixes it
  void fix_pressure_level();
  /// V Q of the owned cells at the current time level into vq
  void store_time_level(const PetscScalar* q, std::vector<double>& vq) const;
  /// Diagonal V / dtau + V a0 / dt I_p of cell (owned index id), row c
  double diagonal(std::int64_t id, double volume, int c) const
  {
    return volume / _dtau[id] + (c > 0 ? volume * _bdf[0] : 0.0);
  }
  void update_ghosts();
  void compute_residual();
  void compute_pseudo_time_steps();
  void sweep(int d, const std::vector<double>& rhs, std::vector<double>& x);
  const BoundaryCondition& bc(int d, int side) const
  {
    return _p.boundary[2 * d + side];
  }
  /// The condition on the boundary face of direction d, side, in the column
  /// of cell c (patches first)
  const BoundaryCondition& bc(int d, int side, const Idx3& c) const;
  ac::State local_state(std::int32_t i, std::int32_t j, std::int32_t k) const
  {
    const auto id = 4 * _grid->ghosted()(i, j, k);
    return {_ql[id], _ql[id + 1], _ql[id + 2], _ql[id + 3]};
  }
  ac::State face_viscous_flux(int d, std::int32_t i, std::int32_t j,
                              std::int32_t k) const;
  /// The momentum rows of face_viscous_flux on a grid without bodies: the
  /// face of N at ghosted index g, with its weights X^-T S
  ac::Vec3d viscous_momentum_flux(int d, std::int64_t g,
                                  const ac::Vec3d& w) const;
  /// The velocity differences dU of face (i-1/2, j, k) of direction d:
  /// row l across the face (l = d) or along direction l, grad u = X^-1 dU
  Eigen::Matrix3d face_velocity_differences(int d, std::int32_t i,
                                            std::int32_t j,
                                            std::int32_t k) const;
  /// The spacing matrix X of the face's gradient, grad u = X^-1 dU (rows: the
  /// centre differences across the face and along the two other directions,
  /// mirrored at walls)
  Eigen::Matrix3d face_spacing(int d, const Idx3& cn) const;
  /// X^-T S of every face of direction d that compute_residual visits (the
  /// owned cells' faces, Box _face_box[d]), built by compute_residual when
  /// the grid's metrics changed (Grid::revision): the viscous flux
  /// nu (X^-1 dU)^T S is nu dU^T (X^-T S), three weights of the velocity
  /// differences a face (a fifth of a residual's work was the 3 x 3 inverse
  /// and its centres, the same on every iterate; the product with X^-1 a
  /// further tenth)
  void update_face_spacing();
  std::array<Box, 3> _face_box{};
  std::array<std::vector<ac::Vec3d>, 3> _face_weight;
  std::uint64_t _face_revision = 0;
  // Bodies inside the grid (blanked blocks, internal walls)
  struct WallInfo
  {
    std::string name;
    ac::Vec3d velocity;
    bool moving = false;
  };
  /// Velocity [m/s] of face (f - 1/2) of direction d in the current (or
  /// last) step: the BDF derivative of its centre (zero on a fixed grid)
  ac::Vec3d face_velocity(int d, const Idx3& f) const;
  /// Acceleration [m/s^2] of face f of direction d in the current step (BDF
  /// of its velocities; zero on a fixed grid)
  ac::Vec3d face_acceleration(int d, const Idx3& f) const
  {
    return _af[d].empty() ? ac::Vec3d::Zero()
                          : _af[d][_grid->ghosted()(f[0], f[1], f[2])];
  }
  /// @brief Pressure over density on the wall face f of direction d from
  /// its fluid cell c (p_c) and the next cell away from the wall (p_2, if
  /// have2): the linear extrapolation 1.5 p_c - 0.5 p_2, second order, for
  /// fixed and moving walls alike (it carries the normal gradient the wall's
  /// acceleration and the viscous stress impose). Without a second cell:
  /// p_c, plus on a moving wall the normal gradient of its acceleration a,
  /// dp/dn = -a.n (viscous part neglected). docs/theory.md, "Far field,
  /// bodies and forces".
  double wall_pressure(int d, const Idx3& f, const Idx3& c, double p_c,
                       double p_2, bool have2, bool moving) const;
  /// dp_w / dp_c of wall_pressure with p_2 lagged
  static double wall_pressure_weight(bool have2) { return have2 ? 1.5 : 1.0; }
  /// @brief The cell c2 next to fluid cell c away from its wall face f of
  /// direction d, if it is fluid on the same side: inside the grid, with no
  /// wall face between c and c2.
  bool second_cell(int d, const Idx3& f, const Idx3& c, Idx3& c2) const;
  /// The flux through a wall face along the face's own S (from cell
  /// f - e_d to f): the inviscid flux E(p_w, u_w) and the viscous momentum
  /// flux nu (grad u)^T S it is reduced by.
  struct WallFlux
  {
    ac::State inviscid;
    ac::Vec3d viscous;
    /// The wall's velocity on the face [m/s] in these fluxes
    ac::Vec3d velocity = ac::Vec3d::Zero();
    ac::State total() const
    {
      ac::State t = inviscid;
      t.tail<3>() -= viscous;
      return t;
    }
  };
  /// @brief The flux through the wall face f of direction d seen from its
  /// fluid cell c: a domain wall (body < 0; c is f on the lower, f - e_d on
  /// the upper side) with its ghost-cell gradient, or the wall `body` inside
  /// the grid with the quadratic ghost of wall_gradient. The residual and
  /// wall_force both take the wall's flux from here.
  WallFlux wall_flux(int d, const Idx3& f, const Idx3& c, int body) const;
  using WallFaceVisitor = std::function<void(int d, const Idx3& f,
                                             const WallFlux& w, double sign)>;
  /// @brief Visit every fluid side of the wall faces named `name` on this
  /// rank with its wall_flux and sign (+1 when S of the face points out of
  /// the fluid)
  void for_each_wall_face(const std::string& name,
                          const WallFaceVisitor& visit);
  /// Velocity of the wall w of a body on face f of direction d
  ac::Vec3d body_velocity(int w, int d, const Idx3& f) const
  {
    return _wall_info[w].moving ? face_velocity(d, f) : _wall_info[w].velocity;
  }
  /// Velocity of a boundary wall or inflow on face f of direction d
  ac::Vec3d boundary_velocity(const BoundaryCondition& b, int d,
                              const Idx3& f) const;
  /// Grid term kt = (xi_t / J)_f = -G_f [m^3/s] of a face (Eq. F25)
  double grid_flux(int d, std::int32_t i, std::int32_t j, std::int32_t k) const
  {
    return _kt[d].empty() ? 0.0 : _kt[d][_grid->ghosted()(i, j, k)];
  }
  void compute_grid_fluxes();
  void build_bodies();
  /// Wall on face (c - 1/2) of direction d, c a ghosted cell: its index in
  /// _wall_info, or -1
  int wall_at(int d, const Idx3& c) const
  {
    return _bodies && _grid->ghosted().contains(c[0], c[1], c[2])
               ? _wall_face[d][_grid->ghosted()(c[0], c[1], c[2])]
               : -1;
  }
  bool blanked(const Idx3& c) const
  {
    return _bodies && _grid->ghosted().contains(c[0], c[1], c[2])
           && _blank[_grid->ghosted()(c[0], c[1], c[2])];
  }
  /// The velocity of neighbour(c, l, dir) alone (face_velocity_differences'
  /// inner loop: inline, no centre)
  ac::Vec3d neighbour_velocity(const Idx3& c, int l, int dir) const
  {
    Idx3 nb = c;
    nb[l] += dir;
    const Idx3& face = dir > 0 ? nb : c;
    const int w = wall_at(l, face);
    const Idx3& from = w < 0 ? nb : c;
    const auto id = 4 * _grid->ghosted()(from[0], from[1], from[2]);
    const ac::Vec3d u(_ql[id + 1], _ql[id + 2], _ql[id + 3]);
    return w < 0 ? u : ac::Vec3d(2.0 * body_velocity(w, l, face) - u);
  }
  /// Velocity and centre of the neighbour of cell c along l (dir = +-1),
  /// mirrored across a wall face in between (u_g = 2 u_w - u_c)
  /// The centre of neighbour(c, l, dir) alone (no state is read)
  ac::Vec3d neighbour_centre(const Idx3& c, int l, int dir) const;
  std::pair<ac::Vec3d, ac::Vec3d> neighbour(const Idx3& c, int l,
                                            int dir) const;
  /// grad u on a wall face (c_face - 1/2) of direction d from its fluid
  /// cell c (quadratic ghost, Eq. F13; the wall velocity uniform)
  Eigen::Matrix3d wall_gradient(int d, const Idx3& c_face, const Idx3& c,
                                const ac::Vec3d& uw) const;
  /// Far-field face state and its derivative P_out = dQ_b / dQ_1
  ac::State farfield_state(const BoundaryCondition& b, const ac::State& q1,
                           const ac::Vec3d& s_out, double kt_out,
                           ac::Block* p_out) const;
  ac::State boundary_state(int d, int side, const Idx3& interior,
                           const Idx3& second, const Idx3& face) const;
  ac::Block boundary_state_derivative(int d, int side, const Idx3& face) const;

  std::shared_ptr<Grid> _grid;
  // moving grids, per face of the last step: grid term kt and velocity
  std::array<std::vector<double>, 3> _kt;
  std::array<std::vector<ac::Vec3d>, 3> _uf;
  // face velocities of the two steps before, and the face accelerations
  std::array<std::vector<ac::Vec3d>, 3> _uf_n, _uf_nm1, _af;
  FluidParameters _p;
  double _nu;
  std::array<bool, 3> _skip{};
  petsc::OwnedVec _q, _q_local;
  const PetscScalar* _ql = nullptr; ///< local array during an iteration
  std::vector<double> _r, _dtau, _x1, _x2, _dq;
  std::vector<double> _source; ///< V s per owned cell, empty if none
  /// FAS forcing of a coarse level, added to its residual (empty on the
  /// given grid)
  std::vector<double> _forcing;
  /// Coarse levels (multigrid), finest first
  std::vector<std::unique_ptr<FluidSolver>> _coarse;
  bool _bodies = false;
  std::vector<WallInfo> _wall_info;
  std::array<std::vector<std::int16_t>, 3> _wall_face;
  /// Per direction, by the ghosted index of N: 1 where the residual's
  /// stencil of face (N - 1/2) holds no wall face and no blanked cell (its
  /// flux then as on a grid without bodies)
  std::array<std::vector<std::uint8_t>, 3> _plain_face;
  std::vector<std::uint8_t> _blank;
  // dual time stepping: BDF weights over dt (0 in steady runs), V Q at the
  // two previous time levels (owned cells), time, step and last dt
  std::array<double, 3> _bdf{0.0, 0.0, 0.0};
  std::vector<double> _qn, _qnm1;
  // Q itself (not V Q) at the levels n and n-1, for the extrapolated first
  // sub-iterate: on a moving grid V^(n-1) is not the volume of any level
  // the grid still holds
  std::vector<double> _q_level_n, _q_level_nm1;
  double _time = 0.0, _dt_last = 0.0;
  int _step = 0;
  bool _last_converged = false;
  // a solved step not yet accepted or rejected
  bool _pending = false, _pending_converged = false;
  double _pending_dt = 0.0;
  /// the residual of Q^n the pending step's trials drop from
  double _pending_reference = 0.0;
  /// On a fixed grid the next step's reference, the residual of Q^n at
  /// the new time level, is the spatial part of the residual that ended
  /// the last step (at the state that became Q^n) plus the new step's time
  /// terms: pseudo_iterate keeps that spatial part (_r_spatial, from
  /// compute_residual while _keep_spatial) with the state it belongs to
  /// (_q_spatial), and solve_step adds the time terms as compute_residual
  /// would, the same numbers without one of a step's four or five residual
  /// evaluations
  bool _keep_spatial = false;
  std::vector<double> _r_spatial, _q_spatial;
  /// The reference residual from _r_spatial where it belongs to Q^n (on
  /// every rank) and the grid is fixed, else a negative number
  double reference_from_last_step();
};

} // namespace lcefsi::fluid

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "coupling/CouplingParameters.h"

#include <Eigen/Core>
#include <memory>
#include <mpi.h>
#include <string>

namespace lcefsi::archive
{
class Writer;
class Reader;
} // namespace lcefsi::archive

namespace lcefsi::coupling
{

/// How a time step's coupling iterations ended, as the coupler accepted it.
enum class StepOutcome
{
  /// The convergence measure (C8) was met
  Converged,
  /// Accepted (or abandoned) without meeting it: the iteration limit was
  /// reached, or the step diverged and is redone
  Unconverged,
};

/// @brief An acceleration of the partitioned fixed-point iteration
/// x^{k+1} = accelerate(x^k, x̃^k), x̃^k = S(F(x^k)) the structure's answer
/// to the fluid's load for the interface state x^k (docs/theory.md,
/// "Partitioned coupling: accelerations", (C1)).
///
/// Vectors hold the rank's owned interface unknowns (no ghosts, possibly
/// none); every dot product and norm is reduced over the communicator, so
/// all ranks take the same decisions.
///
/// @note The communicator is not owned and must outlive the object; all
/// ranks of it call every method in the same order (collective).
class Acceleration
{
public:
  Acceleration() = default;
  virtual ~Acceleration() = default;
  // Owned through a pointer to the interface: not copyable or movable.
  Acceleration(const Acceleration&) = delete;
  Acceleration& operator=(const Acceleration&) = delete;
  Acceleration(Acceleration&&) = delete;
  Acceleration& operator=(Acceleration&&) = delete;

  /// @brief The next interface state from this iteration's pair.
  /// @param[in] x Interface state x^k the fluid was given [unit of x]
  /// @param[in] x_tilde The structure's answer x̃^k [unit of x]
  /// @return x^{k+1} [unit of x]
  /// @pre x and x_tilde have the same (local) size in every iteration
  /// @note Collective
  virtual Eigen::VectorXd accelerate(const Eigen::VectorXd& x,
                                     const Eigen::VectorXd& x_tilde)
      = 0;

  /// @brief Close the time step: the next accelerate() call is iteration 0
  /// of a new step. Secant information of an unconverged step is dropped.
  /// @note Collective
  virtual void end_step(StepOutcome outcome) = 0;

  /// @return A short name for tables and logs ("constant 0.5", "aitken",
  /// "iqn-ils (reuse 10, qr2 0.01)")
  virtual std::string name() const = 0;

  /// @brief Write what carries over to the next time step (secant pairs
  /// kept for reuse, the last relaxation factor) for a checkpoint.
  /// @pre Between time steps (after end_step())
  virtual void save(archive::Writer&) const {}
  /// @brief Restore what save() wrote.
  virtual void load(archive::Reader&) {}
};

/// @brief The acceleration the parameters select.
/// @throws lcefsi::Error if the parameters are invalid
/// @note The communicator must outlive the returned object
std::unique_ptr<Acceleration> make_acceleration(const CouplingParameters& p,
                                                MPI_Comm comm);

} // namespace lcefsi::coupling

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/error.h"

#include <algorithm>
#include <petscsys.h>
#include <petscvec.h>
#include <string>
#include <vector>

namespace lcefsi::petsc
{
/// @brief Throw lcefsi::Error with PETSc's text for a failed call.
[[noreturn]] inline void fail(PetscErrorCode ierr, const char* call,
                              const char* where)
{
  const char* text = nullptr;
  PetscErrorMessage(ierr, &text, nullptr);
  throw Error(fmt::format("PETSc call {} failed: {} (code {})", call,
                          text ? text : "?", static_cast<int>(ierr)),
              where);
}
} // namespace lcefsi::petsc

/// Check the error code of a PETSc call not wrapped by DOLFINx.
#define LCEFSI_PETSC_CHECK(call)                                               \
  do                                                                           \
  {                                                                            \
    const PetscErrorCode lcefsi_ierr_ = (call);                                \
    if (lcefsi_ierr_ != 0)                                                     \
      ::lcefsi::petsc::fail(lcefsi_ierr_, #call,                               \
                            __FILE__ ":" LCEFSI_STRINGIFY(__LINE__));          \
  } while (false)

namespace lcefsi::petsc
{
/// @return The values of x this rank owns
inline std::vector<double> local_values(Vec x)
{
  PetscInt n = 0;
  const PetscScalar* p = nullptr;
  LCEFSI_PETSC_CHECK(VecGetLocalSize(x, &n));
  LCEFSI_PETSC_CHECK(VecGetArrayRead(x, &p));
  std::vector<double> out(p, p + n);
  LCEFSI_PETSC_CHECK(VecRestoreArrayRead(x, &p));
  return out;
}

/// @brief Set the values of x this rank owns.
/// @param[in] what What x is, for the error on a size mismatch
inline void set_local_values(Vec x, const std::vector<double>& values,
                             const std::string& what)
{
  PetscInt n = 0;
  LCEFSI_PETSC_CHECK(VecGetLocalSize(x, &n));
  LCEFSI_CHECK(static_cast<std::size_t>(n) == values.size(),
               "{}: {} values for the {} this rank owns", what, values.size(),
               n);
  PetscScalar* p = nullptr;
  LCEFSI_PETSC_CHECK(VecGetArray(x, &p));
  std::copy(values.begin(), values.end(), p);
  LCEFSI_PETSC_CHECK(VecRestoreArray(x, &p));
}
} // namespace lcefsi::petsc

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/error.h"

#include <petscsys.h>
#include <string>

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

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/petsc.h"

#include <cstddef>
#include <petscdm.h>
#include <petscksp.h>
#include <utility>

/// Owning handles for PETSc objects and guards for their arrays: every
/// object is destroyed with its owner, also when an exception unwinds the
/// stack, and every VecGetArray is paired with its restore.
namespace lcefsi::petsc
{

/// The owner of one PETSc object (Vec, Mat, KSP, ...), destroyed with it.
/// It converts to the raw handle, so it is passed to PETSc calls as is.
template <class T, PetscErrorCode (*Destroy)(T*)>
class Handle
{
public:
  Handle() = default;
  /// Take ownership of h (may be null)
  explicit Handle(T h) : _h(h) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : _h(std::exchange(o._h, nullptr)) {}
  Handle& operator=(Handle&& o) noexcept
  {
    if (this != &o)
    {
      reset();
      _h = std::exchange(o._h, nullptr);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  /// The raw handle (still owned)
  T get() const& { return _h; }
  operator T() const& { return _h; }
  /// Not of a temporary: it would be destroyed at once (take release())
  T get() && = delete;
  operator T() && = delete;
  explicit operator bool() const { return _h != nullptr; }
  /// For a PETSc create call: the old object goes, the new one is owned,
  /// e.g. VecDuplicate(x, y.out())
  T* out()
  {
    reset();
    return &_h;
  }
  /// Give up ownership: the caller destroys the object
  [[nodiscard]] T release() { return std::exchange(_h, nullptr); }
  void reset()
  {
    if (_h)
      Destroy(&_h); // a destructor does not throw; PETSc nulls _h
    _h = nullptr;
  }

private:
  T _h = nullptr;
};

using OwnedVec = Handle<Vec, VecDestroy>;
using OwnedMat = Handle<Mat, MatDestroy>;
using OwnedKsp = Handle<KSP, KSPDestroy>;
using OwnedScatter = Handle<VecScatter, VecScatterDestroy>;
using OwnedDm = Handle<DM, DMDestroy>;

/// The local array of a Vec for writing, restored when the guard goes.
class VecArray
{
public:
  explicit VecArray(Vec v) : _v(v)
  {
    LCEFSI_PETSC_CHECK(VecGetLocalSize(v, &_n));
    LCEFSI_PETSC_CHECK(VecGetArray(v, &_p));
  }
  ~VecArray() { VecRestoreArray(_v, &_p); }
  VecArray(const VecArray&) = delete;
  VecArray& operator=(const VecArray&) = delete;
  PetscScalar* data() const { return _p; }
  std::size_t size() const { return static_cast<std::size_t>(_n); }
  PetscScalar& operator[](std::size_t i) const { return _p[i]; }
  PetscScalar* begin() const { return _p; }
  PetscScalar* end() const { return _p + _n; }

private:
  Vec _v;
  PetscScalar* _p = nullptr;
  PetscInt _n = 0;
};

/// The local array of a Vec for reading, restored when the guard goes.
class VecArrayRead
{
public:
  explicit VecArrayRead(Vec v) : _v(v)
  {
    LCEFSI_PETSC_CHECK(VecGetLocalSize(v, &_n));
    LCEFSI_PETSC_CHECK(VecGetArrayRead(v, &_p));
  }
  ~VecArrayRead() { VecRestoreArrayRead(_v, &_p); }
  VecArrayRead(const VecArrayRead&) = delete;
  VecArrayRead& operator=(const VecArrayRead&) = delete;
  const PetscScalar* data() const { return _p; }
  std::size_t size() const { return static_cast<std::size_t>(_n); }
  const PetscScalar& operator[](std::size_t i) const { return _p[i]; }
  const PetscScalar* begin() const { return _p; }
  const PetscScalar* end() const { return _p + _n; }

private:
  Vec _v;
  const PetscScalar* _p = nullptr;
  PetscInt _n = 0;
};

} // namespace lcefsi::petsc

// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "common/error.h"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <cstring>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

/// A binary archive of a run's state for checkpoints: the exact bytes of
/// every value (doubles bit for bit), in the order they are visited.
///
/// One function lists a type's members for both directions:
///
///     template <class Archive> void serialize(Archive& ar, Probes& p)
///     { ar(p.time, p.tip_displacement); }
///
/// Writer and Reader visit the same list, so what is read is what was
/// written. Supported: arithmetic types and enums, std::string, std::vector,
/// std::deque, std::array, std::optional, std::pair, std::map, Eigen
/// vectors and matrices, and any type with a serialize() found by
/// argument-dependent lookup.
namespace lcefsi::archive
{

template <class T>
struct is_vector : std::false_type
{
};
template <class T, class A>
struct is_vector<std::vector<T, A>> : std::true_type
{
};
/// A vector of numbers: stored as one block
template <class T>
struct is_number_vector : std::false_type
{
};
template <class T, class A>
struct is_number_vector<std::vector<T, A>>
    : std::bool_constant<std::is_arithmetic_v<T> && !std::is_same_v<T, bool>>
{
};
/// A vector of fixed-size Eigen vectors (face velocities): stored as one
/// block of their coefficients
template <class T>
struct is_fixed_eigen_vector : std::false_type
{
};
template <class S, int R, int C, int O, int MR, int MC, class A>
struct is_fixed_eigen_vector<std::vector<Eigen::Matrix<S, R, C, O, MR, MC>, A>>
    : std::bool_constant<R != Eigen::Dynamic && C != Eigen::Dynamic
                         && sizeof(Eigen::Matrix<S, R, C, O, MR, MC>)
                                == sizeof(S) * R * C>
{
};
template <class T>
struct is_deque : std::false_type
{
};
template <class T, class A>
struct is_deque<std::deque<T, A>> : std::true_type
{
};
template <class T>
struct is_array : std::false_type
{
};
template <class T, std::size_t N>
struct is_array<std::array<T, N>> : std::true_type
{
};
template <class T>
struct is_optional : std::false_type
{
};
template <class T>
struct is_optional<std::optional<T>> : std::true_type
{
};
template <class T>
struct is_pair : std::false_type
{
};
template <class A, class B>
struct is_pair<std::pair<A, B>> : std::true_type
{
};
template <class T>
struct is_map : std::false_type
{
};
template <class K, class V, class C, class A>
struct is_map<std::map<K, V, C, A>> : std::true_type
{
};
template <class T>
inline constexpr bool is_eigen
    = std::is_base_of_v<Eigen::PlainObjectBase<std::decay_t<T>>,
                        std::decay_t<T>>;

/// Collects the bytes of the values it visits.
class Writer
{
public:
  static constexpr bool reading = false;

  template <class... T>
  void operator()(const T&... v)
  {
    (item(const_cast<T&>(v)), ...);
  }
  const std::string& bytes() const { return _b; }

private:
  void raw(const void* p, std::size_t n)
  {
    _b.append(static_cast<const char*>(p), n);
  }
  void size(std::size_t n)
  {
    const std::uint64_t m = n;
    raw(&m, sizeof m);
  }
  template <class T>
  void item(T& v)
  {
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>)
      raw(&v, sizeof v);
    else if constexpr (std::is_same_v<T, std::string>)
    {
      size(v.size());
      raw(v.data(), v.size());
    }
    else if constexpr (std::is_same_v<T, std::vector<bool>>)
    {
      size(v.size());
      for (bool b : v)
      {
        const std::uint8_t c = b;
        raw(&c, 1);
      }
    }
    else if constexpr (is_number_vector<T>::value)
    {
      size(v.size());
      raw(v.data(), v.size() * sizeof(typename T::value_type));
    }
    else if constexpr (is_fixed_eigen_vector<T>::value)
    {
      size(v.size());
      raw(v.data(), v.size() * sizeof(typename T::value_type));
    }
    else if constexpr (is_vector<T>::value || is_deque<T>::value)
    {
      size(v.size());
      for (auto& e : v)
        item(e);
    }
    else if constexpr (is_array<T>::value)
      for (auto& e : v)
        item(e);
    else if constexpr (is_optional<T>::value)
    {
      const std::uint8_t has = v.has_value();
      raw(&has, 1);
      if (v)
        item(*v);
    }
    else if constexpr (is_pair<T>::value)
    {
      item(v.first);
      item(v.second);
    }
    else if constexpr (is_map<T>::value)
    {
      size(v.size());
      for (auto& [key, value] : v)
      {
        auto k = key;
        item(k);
        item(value);
      }
    }
    else if constexpr (is_eigen<T>)
    {
      size(static_cast<std::size_t>(v.rows()));
      size(static_cast<std::size_t>(v.cols()));
      raw(v.data(), sizeof(typename T::Scalar) * v.size());
    }
    else
      serialize(*this, v);
  }
  std::string _b;
};

/// Reads back what a Writer wrote, checking that the bytes are there.
class Reader
{
public:
  static constexpr bool reading = true;

  /// @param[in] bytes The archive
  /// @param[in] source Where the bytes came from, for error messages
  Reader(std::string bytes, std::string source)
      : _b(std::move(bytes)), _source(std::move(source))
  {
  }

  template <class... T>
  void operator()(T&... v)
  {
    (item(v), ...);
  }
  /// @return Whether every byte was read
  bool at_end() const { return _at == _b.size(); }
  const std::string& source() const { return _source; }

private:
  void raw(void* p, std::size_t n)
  {
    LCEFSI_CHECK(n <= _b.size() - _at,
                 "checkpoint {} ends {} bytes early (at byte {} of {}): the "
                 "file is truncated or was written by another version",
                 _source, n - (_b.size() - _at), _at, _b.size());
    std::memcpy(p, _b.data() + _at, n);
    _at += n;
  }
  std::size_t size()
  {
    std::uint64_t m = 0;
    raw(&m, sizeof m);
    LCEFSI_CHECK(m <= _b.size(),
                 "checkpoint {}: a length of {} at byte {} is larger than the "
                 "file: it is corrupt or was written by another version",
                 _source, m, _at);
    return static_cast<std::size_t>(m);
  }
  template <class T>
  void item(T& v)
  {
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>)
      raw(&v, sizeof v);
    else if constexpr (std::is_same_v<T, std::string>)
    {
      v.resize(size());
      raw(v.data(), v.size());
    }
    else if constexpr (std::is_same_v<T, std::vector<bool>>)
    {
      v.resize(size());
      for (std::size_t i = 0; i < v.size(); ++i)
      {
        std::uint8_t c = 0;
        raw(&c, 1);
        v[i] = c != 0;
      }
    }
    else if constexpr (is_number_vector<T>::value)
    {
      v.resize(size());
      raw(v.data(), v.size() * sizeof(typename T::value_type));
    }
    else if constexpr (is_fixed_eigen_vector<T>::value)
    {
      v.resize(size());
      raw(v.data(), v.size() * sizeof(typename T::value_type));
    }
    else if constexpr (is_vector<T>::value || is_deque<T>::value)
    {
      v.clear();
      v.resize(size());
      for (auto& e : v)
        item(e);
    }
    else if constexpr (is_array<T>::value)
      for (auto& e : v)
        item(e);
    else if constexpr (is_optional<T>::value)
    {
      std::uint8_t has = 0;
      raw(&has, 1);
      v.reset();
      if (has)
      {
        v.emplace();
        item(*v);
      }
    }
    else if constexpr (is_pair<T>::value)
    {
      item(v.first);
      item(v.second);
    }
    else if constexpr (is_map<T>::value)
    {
      v.clear();
      const std::size_t n = size();
      for (std::size_t i = 0; i < n; ++i)
      {
        typename T::key_type key{};
        typename T::mapped_type value{};
        item(key);
        item(value);
        v.emplace(std::move(key), std::move(value));
      }
    }
    else if constexpr (is_eigen<T>)
    {
      const auto rows = static_cast<Eigen::Index>(size());
      const auto cols = static_cast<Eigen::Index>(size());
      if constexpr (T::RowsAtCompileTime == Eigen::Dynamic
                    || T::ColsAtCompileTime == Eigen::Dynamic)
        v.resize(rows, cols);
      LCEFSI_CHECK(v.rows() == rows && v.cols() == cols,
                   "checkpoint {}: a {} x {} block where a {} x {} one was "
                   "expected",
                   _source, rows, cols, v.rows(), v.cols());
      raw(v.data(), sizeof(typename T::Scalar) * v.size());
    }
    else
      serialize(*this, v);
  }
  std::string _b;
  std::size_t _at = 0;
  std::string _source;
};

/// Visit an object with save(Writer&) const and load(Reader&) members.
template <class Archive, class T>
void state(Archive& ar, T& object)
{
  if constexpr (Archive::reading)
    object.load(ar);
  else
    object.save(ar);
}

} // namespace lcefsi::archive

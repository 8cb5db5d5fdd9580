// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <fmt/format.h>
#include <stdexcept>
#include <string>

namespace lcefsi
{

/// @brief A user, configuration or input error: bad scene key, missing file.
///
/// `what()` is the message for the user; `where()` is the source location
/// that raised it (for developers, logged at debug level).
class Error : public std::runtime_error
{
public:
  /// @param[in] message Text for the user (names file, key, value, allowed)
  /// @param[in] where Source location "file:line" that raised the error
  Error(const std::string& message, std::string where = {})
      : std::runtime_error(message), _where(std::move(where))
  {
  }

  /// @return Source location that raised the error, may be empty
  const std::string& where() const noexcept { return _where; }

private:
  std::string _where;
};

/// @brief A numerical failure: NaN, residual growth, non-convergence,
/// non-positive cell volume. Names the step, the place and the residual.
class Divergence : public Error
{
public:
  using Error::Error;
};

} // namespace lcefsi

#define LCEFSI_STRINGIFY_IMPL(x) #x
#define LCEFSI_STRINGIFY(x) LCEFSI_STRINGIFY_IMPL(x)

/// Check a user/input condition; always on. Throws lcefsi::Error.
#define LCEFSI_CHECK(cond, ...)                                                \
  do                                                                           \
  {                                                                            \
    if (!(cond))                                                               \
      throw ::lcefsi::Error(fmt::format(__VA_ARGS__),                          \
                            __FILE__ ":" LCEFSI_STRINGIFY(__LINE__));          \
  } while (false)

/// Check an internal invariant; on in Debug/Developer builds.
#ifdef LCEFSI_ENABLE_ASSERTIONS
#define LCEFSI_ASSERT(cond, ...)                                               \
  do                                                                           \
  {                                                                            \
    if (!(cond))                                                               \
      throw std::logic_error(fmt::format(                                      \
          "internal error at " __FILE__ ":" LCEFSI_STRINGIFY(__LINE__) ": {}", \
          fmt::format(__VA_ARGS__)));                                          \
  } while (false)
#else
#define LCEFSI_ASSERT(cond, ...)                                               \
  do                                                                           \
  {                                                                            \
  } while (false)
#endif

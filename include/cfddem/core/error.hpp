// SPDX-License-Identifier: MIT
/// @file error.hpp  The two exception types of cfddem and the internal assertion macro.
#pragma once

#include <stdexcept>
#include <string>

namespace cfddem {

/// Bad user input (a parameter out of range, an impossible request). Thrown at construction or at
/// the call that receives the input; the message names the parameter, its value, unit and range.
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Numerical breakdown during a run (NaN, a stability limit exceeded, a particle through a wall).
/// The message names the step, the time and the particle or cell involved.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
[[noreturn]] inline void assertion_failed(const char* expr, const char* file, int line) {
  throw std::logic_error(std::string("cfddem internal assertion failed: ") + expr + " at " + file + ":" +
                         std::to_string(line));
}
}  // namespace detail

}  // namespace cfddem

/// Internal invariant check: on in Debug builds and in the test build (CFDDEM_ENABLE_ASSERTS), free
/// otherwise. Never used for user input (that is InvalidArgument).
#if defined(CFDDEM_ENABLE_ASSERTS) || !defined(NDEBUG)
#define CFDDEM_ASSERT(expr) ((expr) ? void(0) : ::cfddem::detail::assertion_failed(#expr, __FILE__, __LINE__))
#else
#define CFDDEM_ASSERT(expr) void(0)
#endif

// SPDX-License-Identifier: MIT
/// @file arithmetic.hpp  The Arithmetic concept: a scalar result a kernel may return where the exact
/// type does not matter (a drag coefficient, an added mass, a density); the caller converts to double.
#pragma once

#include <concepts>
#include <type_traits>

namespace cfddem {

/// A built-in arithmetic type (float, double, int, ...) convertible to double. Concepts use it for
/// scalar returns so that a user's `float beta(...)` is accepted; vector returns stay exact (Vec3),
/// because an Eigen expression returned by value can refer to the callee's dead temporaries.
template <class T>
concept Arithmetic = std::is_arithmetic_v<std::remove_cvref_t<T>> && std::convertible_to<T, double>;

}  // namespace cfddem

// SPDX-License-Identifier: MIT
/// @file constants.hpp  Mathematical and physical constants (SI).
#pragma once

#include <numbers>

namespace cfddem {

inline constexpr double pi = std::numbers::pi;
/// Standard gravity [m/s^2] (magnitude; scenes choose the direction).
inline constexpr double standard_gravity = 9.81;

}  // namespace cfddem

// SPDX-License-Identifier: MIT
/// @file version.hpp  The library version (the project version of CMakeLists.txt; checked by a test).
#pragma once

#include <string_view>

namespace cfddem {
/// "major.minor.patch", as in the top-level CMakeLists.txt project() call; written into checkpoints.
inline constexpr std::string_view library_version = "0.1.0";
}  // namespace cfddem

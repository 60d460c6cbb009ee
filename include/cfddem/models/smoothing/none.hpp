// SPDX-License-Identifier: MIT
/// @file none.hpp  No smoothing (identity).
#pragma once

#include <cfddem/models/smoothing/concepts.hpp>

namespace cfddem::smoothing {

/// Identity (CFDEMcoupling noSmoothing). Declares is_noop so the coupler removes the pass.
struct None {
  static constexpr std::string_view name = "none";
  static constexpr bool is_noop = true;
  void smooth(const StructuredCells&, ScalarField&) noexcept {}
  void smooth(const StructuredCells&, Vec3Field&) noexcept {}
  void smooth_bounded(const StructuredCells&, ScalarField&, double, double) noexcept {}
};
static_assert(SmoothingModel<None>);

}  // namespace cfddem::smoothing

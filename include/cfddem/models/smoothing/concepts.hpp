// SPDX-License-Identifier: MIT
/// @file concepts.hpp  The SmoothingModel concept: filters cell fields of the coupling over a length.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/models/void_fraction/structured_cells.hpp>

#include <concepts>
#include <string_view>

namespace cfddem::smoothing {

using void_fraction::StructuredCells;

/// A smoothing model. Non-const calls: models may keep work storage (sized once) or state.
///
/// Requirements (one per line):
template <class M>
concept SmoothingModel = requires(M m, const StructuredCells& g, ScalarField& f, Vec3Field& v, double lo, double hi) {
  { M::name } -> std::convertible_to<std::string_view>;  // for logs and output headers
  { m.smooth(g, f) } -> std::same_as<void>;               // scalar cell field in place, conserves sum V_c f_c
  { m.smooth(g, v) } -> std::same_as<void>;               // vector cell field (3 x cells), per component
  { m.smooth_bounded(g, f, lo, hi) } -> std::same_as<void>;  // scalar kept in [lo, hi] (eps_f)
};

/// A smoothing model that does nothing declares is_noop; a coupler skips its pass at compile time.
template <class M> inline constexpr bool is_noop_v = requires { requires M::is_noop; };

}  // namespace cfddem::smoothing

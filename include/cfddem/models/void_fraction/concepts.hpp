// SPDX-License-Identifier: MIT
/// @file concepts.hpp  The VoidFractionModel concept: how one particle's volume (and, with the same
/// weights, its momentum source and its interpolated fluid values) is shared among cells.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/models/void_fraction/structured_cells.hpp>

#include <concepts>
#include <string_view>

namespace cfddem::void_fraction {

/// A void-fraction model computes one particle's stencil: the fluid cells it touches and weights.
///
/// Requirements (one per line):
template <class M>
concept VoidFractionModel = requires(const M m, const StructuredCells& g, const Vec3& x, double r, Index* cells,
                                     double* w) {
  { M::name } -> std::convertible_to<std::string_view>;  // for logs and output headers
  { m.max_cells(g, r) } noexcept -> std::same_as<Index>; // bound on the stencil size for radii <= r
  // Writes at most max_cells(g, r) (cell, weight) pairs for a particle of radius r at x and returns
  // their count. Cells are distinct fluid cells, weights are > 0 and sum to 1 (to round-off). Returns
  // 0 when the particle's centre is not in a fluid cell (the particle is then not coupled).
  { m.stencil(g, x, r, cells, w) } noexcept -> std::same_as<Index>;
};

namespace detail {
/// Adds (cell, w) to a stencil of count entries, merging with an equal cell. Returns the new count.
inline Index add_to_stencil(Index cell, double w, Index* cells, double* ws, Index count) noexcept {
  for (Index k = 0; k < count; ++k) {
    if (cells[k] == cell) {
      ws[k] += w;
      return count;
    }
  }
  cells[count] = cell;
  ws[count] = w;
  return count + 1;
}
}  // namespace detail

}  // namespace cfddem::void_fraction

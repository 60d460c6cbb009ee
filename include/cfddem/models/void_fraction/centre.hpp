// SPDX-License-Identifier: MIT
/// @file centre.hpp  Centre void fraction: the whole particle in the cell holding its centre.
#pragma once

#include <cfddem/models/void_fraction/concepts.hpp>

namespace cfddem::void_fraction {

/// CFDEMcoupling "centre" (docs/reference.md 5.2): weight 1 to the cell containing the centre. Suitable when
/// cells are much larger than particles (V_cell / V_p > ~10); otherwise eps_f jumps as particles cross
/// faces. Interpolation with these weights is the cell value.
struct Centre {
  static constexpr std::string_view name = "centre";
  [[nodiscard]] Index max_cells(const StructuredCells&, double) const noexcept { return 1; }
  [[nodiscard]] Index stencil(const StructuredCells& g, const Vec3& x, double, Index* cells, double* w) const noexcept {
    const Index c = g.locate(x);
    if (c < 0) return 0;
    cells[0] = c;
    w[0] = 1.0;
    return 1;
  }
};
static_assert(VoidFractionModel<Centre>);

}  // namespace cfddem::void_fraction

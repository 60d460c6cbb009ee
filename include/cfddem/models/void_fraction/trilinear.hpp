// SPDX-License-Identifier: MIT
/// @file trilinear.hpp  Trilinear void fraction: the volume split over the 8 nearest cell centres.
#pragma once

#include <cfddem/models/void_fraction/concepts.hpp>

#include <cmath>

namespace cfddem::void_fraction {

/// Trilinear (cloud-in-cell) weights to the 8 cell centres around x (docs/reference.md 5.4). Centres outside
/// the grid or in solid cells are dropped and the rest renormalised, so no volume is lost near walls.
/// Interpolation with these weights is exact for fields linear in x away from walls, and reproduces
/// constant fields everywhere.
struct Trilinear {
  static constexpr std::string_view name = "trilinear";
  [[nodiscard]] Index max_cells(const StructuredCells&, double) const noexcept { return 8; }
  [[nodiscard]] Index stencil(const StructuredCells& g, const Vec3& x, double, Index* cells, double* w) const noexcept {
    const Index c0 = g.locate(x);
    if (c0 < 0) return 0;
    Index base[3];
    double t[3];
    for (int a = 0; a < 3; ++a) {
      const double s = (x[a] - g.origin[a]) / g.h[a] - 0.5;  // in cell-centre coordinates
      base[a] = static_cast<Index>(std::floor(s));
      t[a] = s - static_cast<double>(base[a]);
    }
    Index count = 0;
    double sum = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
      const Index i = base[0] + (corner & 1), j = base[1] + ((corner >> 1) & 1), k = base[2] + ((corner >> 2) & 1);
      if (!g.inside(i, j, k)) continue;
      const Index c = g.flat(i, j, k);
      if (!g.is_fluid(c)) continue;
      const double wc = ((corner & 1) ? t[0] : 1.0 - t[0]) * (((corner >> 1) & 1) ? t[1] : 1.0 - t[1]) *
                        (((corner >> 2) & 1) ? t[2] : 1.0 - t[2]);
      if (!(wc > 0.0)) continue;
      cells[count] = c;
      w[count] = wc;
      sum += wc;
      ++count;
    }
    if (count == 0 || !(sum > 0.0)) {
      cells[0] = c0;
      w[0] = 1.0;
      return 1;
    }
    for (Index k = 0; k < count; ++k) w[k] /= sum;
    return count;
  }
};
static_assert(VoidFractionModel<Trilinear>);

}  // namespace cfddem::void_fraction

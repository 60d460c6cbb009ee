// SPDX-License-Identifier: MIT
/// @file padded_field.hpp  Cell-centred fields with one layer of ghost cells around the grid, as the
/// Cartesian solvers (fluid::Piso, fluid::CollocatedPiso) keep them for their point queries.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/fluid/grid.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace cfddem::fluid {

/// Column of cell (i, j, k) in a field padded by one ghost layer (i, j, k from -1 to count).
[[nodiscard]] inline Index padded_index(const Grid& g, Index i, Index j, Index k) noexcept {
  return (i + 1) + (g.count(0) + 2) * ((j + 1) + (g.count(1) + 2) * (k + 1));
}

/// Trilinear interpolation of a padded cell-centred field at x between the eight surrounding cell
/// centres (ghosts included, so linear fields are reproduced up to the boundary); x is clamped to
/// the outermost ghost centres.
[[nodiscard]] inline Vec3 trilinear_padded(const Grid& g, const Vec3Field& fld, const Vec3& x) noexcept {
  const auto n = g.counts();
  std::array<Index, 3> i0{};
  std::array<double, 3> t{};
  for (int a = 0; a < 3; ++a) {
    double s = (x[a] - g.origin()[a]) / g.cell_size() - 0.5;
    s = std::clamp(s, -0.5, double(n[static_cast<std::size_t>(a)]) - 0.5);
    Index b = static_cast<Index>(std::floor(s));
    b = std::clamp<Index>(b, -1, n[static_cast<std::size_t>(a)] - 1);
    i0[static_cast<std::size_t>(a)] = b;
    t[static_cast<std::size_t>(a)] = s - double(b);
  }
  Vec3 r = Vec3::Zero();
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double w = (di ? t[0] : 1.0 - t[0]) * (dj ? t[1] : 1.0 - t[1]) * (dk ? t[2] : 1.0 - t[2]);
    r += w * fld.col(padded_index(g, i0[0] + di, i0[1] + dj, i0[2] + dk));
  }
  return r;
}

}  // namespace cfddem::fluid

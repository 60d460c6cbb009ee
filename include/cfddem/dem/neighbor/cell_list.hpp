// SPDX-License-Identifier: MIT
/// @file cell_list.hpp  Uniform cell (bin) grid over the particles' bounding box, filled by a stable
/// counting sort, and the cell-order permutation used for periodic reordering.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace cfddem::dem {

/// A uniform grid of cubic cells of edge @c cell_size [m] starting at @c lo, @c dims cells per axis.
/// Points outside the grid are clamped into the border cells, so every point has a cell.
struct CellGrid {
  Vec3 lo = Vec3::Zero();
  double cell_size = 1.0;
  std::array<Index, 3> dims{1, 1, 1};

  [[nodiscard]] Index num_cells() const noexcept { return dims[0] * dims[1] * dims[2]; }
  /// Cell coordinate of p along axis k, clamped to [0, dims[k]).
  [[nodiscard]] Index coord(const Vec3& p, int k) const noexcept {
    const double s = (p[k] - lo[k]) / cell_size;
    if (!(s > 0.0)) return 0;  // also catches NaN
    const auto c = static_cast<Index>(s);
    return c < dims[k] ? c : dims[k] - 1;
  }
  /// Linear cell index, x fastest.
  [[nodiscard]] Index linear(Index cx, Index cy, Index cz) const noexcept { return cx + dims[0] * (cy + dims[1] * cz); }
  [[nodiscard]] Index cell_of(const Vec3& p) const noexcept { return linear(coord(p, 0), coord(p, 1), coord(p, 2)); }

  /// Grid covering the bounding box of @p x with cells of at least @p min_cell_size [m]. The edge is
  /// enlarged when the box would need more than @p max_cells_per_particle cells per particle
  /// (a few far-away particles must not make the grid huge). Throws NumericalError on a
  /// non-finite position, naming the particle index.
  static CellGrid covering(const Vec3Field& x, double min_cell_size, double max_cells_per_particle = 8.0) {
    require_positive("CellGrid", "min_cell_size", min_cell_size, "m");
    CellGrid g;
    const Index n = x.cols();
    if (n == 0) {
      g.cell_size = min_cell_size;
      return g;
    }
    Vec3 lo = x.col(0), hi = x.col(0);
    for (Index i = 0; i < n; ++i) {
      const Vec3 p = x.col(i);
      if (!p.allFinite())
        throw NumericalError("CellGrid: particle index " + std::to_string(i) + " has a non-finite position");
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Vec3 ext = hi - lo;
    double h = min_cell_size;
    const double max_cells = std::max(27.0, max_cells_per_particle * static_cast<double>(n));
    auto count = [&](double hh) {
      double c = 1.0;
      for (int k = 0; k < 3; ++k) c *= std::floor(ext[k] / hh) + 1.0;
      return c;
    };
    while (count(h) > max_cells) h *= 1.25;
    g.lo = lo;
    g.cell_size = h;
    for (int k = 0; k < 3; ++k) g.dims[k] = static_cast<Index>(std::floor(ext[k] / h)) + 1;
    return g;
  }
};

/// Particles binned by cell: the particles of cell c are order()[start()[c] .. start()[c+1]),
/// in increasing particle index (stable counting sort, so the result is deterministic).
class CellList {
 public:
  /// Bins @p x into @p grid. Allocates only when the particle or cell count grows.
  void build(const Vec3Field& x, const CellGrid& grid) {
    grid_ = grid;
    const Index n = x.cols();
    const Index nc = grid.num_cells();
    cell_.resize(static_cast<std::size_t>(n));
    start_.assign(static_cast<std::size_t>(nc) + 1, 0);
    for (Index i = 0; i < n; ++i) {
      const Index c = grid.cell_of(x.col(i));
      cell_[static_cast<std::size_t>(i)] = c;
      ++start_[static_cast<std::size_t>(c) + 1];
    }
    for (Index c = 0; c < nc; ++c) start_[static_cast<std::size_t>(c) + 1] += start_[static_cast<std::size_t>(c)];
    order_.resize(static_cast<std::size_t>(n));
    fill_.assign(start_.begin(), start_.end() - 1);
    for (Index i = 0; i < n; ++i) order_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(cell_[static_cast<std::size_t>(i)])]++)] = i;
  }

  [[nodiscard]] const CellGrid& grid() const noexcept { return grid_; }
  /// CSR offsets into order(), size num_cells() + 1.
  [[nodiscard]] const std::vector<Index>& start() const noexcept { return start_; }
  /// Particle indices sorted by cell (stable).
  [[nodiscard]] const std::vector<Index>& order() const noexcept { return order_; }
  /// Cell of particle i at the last build.
  [[nodiscard]] Index cell_of_particle(Index i) const noexcept { return cell_[static_cast<std::size_t>(i)]; }

 private:
  CellGrid grid_;
  std::vector<Index> cell_, start_, order_, fill_;
};

/// Permutation that sorts particles by cell (x fastest, then y, then z), stable within a cell, for
/// periodic reordering: apply as new index i = old index perm[i] (ParticleSet::apply_permutation).
/// @p cell_size [m] is typically the neighbour cell size (largest diameter + skin).
[[nodiscard]] inline std::vector<Index> cell_order_permutation(const Vec3Field& x, double cell_size) {
  CellList cl;
  cl.build(x, CellGrid::covering(x, cell_size));
  return cl.order();
}

}  // namespace cfddem::dem

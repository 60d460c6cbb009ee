// SPDX-License-Identifier: MIT
/// @file structured_cells.hpp  The small grid description the void-fraction, averaging and smoothing
/// models work on: any structured fluid grid hands itself to them through this plain struct.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>

#include <array>
#include <cmath>
#include <cstdint>

namespace cfddem::void_fraction {

/// A non-owning view of a uniform structured grid of box cells.
///
/// - cell (i, j, k), 0 <= i < n[0] etc., spans origin + (i, j, k) * h to origin + (i+1, j+1, k+1) * h;
/// - flat index c = i + n[0] (j + n[1] k) (x fastest), the order of every cell field here;
/// - fluid: optional mask, fluid[c] != 0 for a fluid cell, 0 for a solid one (nullptr: all fluid);
/// - volume: optional fluid volume per cell [m^3] (nullptr: h[0] h[1] h[2] for every cell), e.g. for
///   cut cells. It is the denominator of eps_f and of the per-volume coupling fields.
/// The arrays must outlive the view and hold size() entries. The fluid solver owns them.
struct StructuredCells {
  Vec3 origin = Vec3::Zero();            ///< lower corner of cell (0,0,0) [m]
  Vec3 h = Vec3::Ones();                 ///< cell size per axis [m]
  std::array<Index, 3> n{1, 1, 1};       ///< cell counts per axis
  const std::uint8_t* fluid = nullptr;   ///< cell-is-fluid mask or nullptr
  const double* volume = nullptr;        ///< fluid volume per cell [m^3] or nullptr

  /// Throws InvalidArgument for non-positive sizes or counts.
  void validate() const {
    for (int a = 0; a < 3; ++a) {
      require_positive("StructuredCells", "h", h[a], "m", "cell sizes must be positive");
      require(n[static_cast<std::size_t>(a)] > 0, "StructuredCells", "cell counts n must be positive");
    }
  }
  [[nodiscard]] Index size() const noexcept { return n[0] * n[1] * n[2]; }
  [[nodiscard]] Index flat(Index i, Index j, Index k) const noexcept { return i + n[0] * (j + n[1] * k); }
  [[nodiscard]] bool inside(Index i, Index j, Index k) const noexcept {
    return i >= 0 && j >= 0 && k >= 0 && i < n[0] && j < n[1] && k < n[2];
  }
  [[nodiscard]] bool is_fluid(Index c) const noexcept { return fluid == nullptr || fluid[c] != 0; }
  [[nodiscard]] double cell_volume(Index c) const noexcept { return volume ? volume[c] : h[0] * h[1] * h[2]; }
  [[nodiscard]] Vec3 centre(Index i, Index j, Index k) const noexcept {
    return origin + Vec3((static_cast<double>(i) + 0.5) * h[0], (static_cast<double>(j) + 0.5) * h[1],
                         (static_cast<double>(k) + 0.5) * h[2]);
  }
  /// Integer cell coordinates of x (may be outside the grid). A non-finite or huge coordinate maps
  /// to far_outside (the float-to-integer cast of NaN or of |q| >= 2^63 would be undefined), which
  /// stays outside the grid with any stencil offset added.
  [[nodiscard]] std::array<Index, 3> coords(const Vec3& x) const noexcept {
    return {to_cell((x[0] - origin[0]) / h[0]), to_cell((x[1] - origin[1]) / h[1]), to_cell((x[2] - origin[2]) / h[2])};
  }
  static constexpr Index far_outside = -(Index{1} << 40);
  [[nodiscard]] static Index to_cell(double q) noexcept {
    return std::abs(q) < 1e12 ? static_cast<Index>(std::floor(q)) : far_outside;  // false for NaN
  }
  /// The fluid cell containing x, or -1 when x is outside the grid or in a solid cell.
  [[nodiscard]] Index locate(const Vec3& x) const noexcept {
    const auto c = coords(x);
    if (!inside(c[0], c[1], c[2])) return -1;
    const Index f = flat(c[0], c[1], c[2]);
    return is_fluid(f) ? f : -1;
  }
};

}  // namespace cfddem::void_fraction

// SPDX-License-Identifier: MIT
/// @file grid.hpp  Uniform Cartesian grid of cubic cells over a scene, with cells blocked by solids.
///
/// Cell (i, j, k) has its centre at origin + h (i + 1/2, j + 1/2, k + 1/2) and the flat index
/// i + nx (j + ny k). A cell is fluid when its centre is open in the scene (not inside a solid box
/// or behind a plane): the same geometry the DEM uses for its walls.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/geometry/scene.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace cfddem::fluid {

/// Plain structured-cell description, for code that spreads particle data onto cells without
/// knowing the fluid solver (void fraction, averaging, smoothing). Views into the grid's storage:
/// valid as long as the grid lives.
struct CellGridView {
  Vec3 origin = Vec3::Zero();                 ///< lower corner of cell (0,0,0) [m]
  double cell_size = 0.0;                     ///< edge h of the cubic cells [m]
  std::array<Index, 3> counts{0, 0, 0};       ///< nx, ny, nz
  std::span<const std::uint8_t> fluid;        ///< 1 for fluid cells, 0 for blocked; size nx ny nz
  std::span<const double> volume;             ///< cell volume [m^3] (0 for blocked cells)
  /// Flat index of cell (i, j, k).
  [[nodiscard]] Index index(Index i, Index j, Index k) const noexcept { return i + counts[0] * (j + counts[1] * k); }
  [[nodiscard]] Index size() const noexcept { return counts[0] * counts[1] * counts[2]; }
};

class Grid {
 public:
  struct Params {
    double cell_size = 0.0;       ///< edge h of the cubic cells [m]; every domain extent must be a multiple
    double tolerance = 1e-6;      ///< allowed relative mismatch of extent / h from an integer
    void validate() const {
      require_positive("Grid::Params", "cell_size", cell_size, "m");
      require_in_range("Grid::Params", "tolerance", tolerance, "", 0.0, Bound::open, 0.1, Bound::open);
    }
  };

  /// Builds the grid over @p scene's domain. Throws InvalidArgument when an extent is not a whole
  /// number of cells (the cells would not be cubic).
  Grid(const geometry::Scene& scene, const Params& p) : scene_(scene), h_(p.cell_size) {
    p.validate();
    scene.validate();
    origin_ = scene.domain.lo;
    const Vec3 ext = scene.domain.size();
    for (int a = 0; a < 3; ++a) {
      const double c = ext[a] / h_;
      const double r = std::round(c);
      if (r < 1.0 || std::abs(c - r) > p.tolerance * std::max(1.0, c)) {
        throw InvalidArgument("Grid::Params: cell_size = " + cfddem::detail::format_value(h_) + " m gives " +
                              cfddem::detail::format_value(c) + " cells along axis " + std::to_string(a) +
                              " (extent " + cfddem::detail::format_value(ext[a]) +
                              " m), not a whole number: the cells would not be cubic; choose h = extent / n");
      }
      n_[a] = static_cast<Index>(r);
    }
    const Index nc = n_[0] * n_[1] * n_[2];
    fluid_.assign(static_cast<std::size_t>(nc), 0);
    volume_.assign(static_cast<std::size_t>(nc), 0.0);
    for (Index k = 0; k < n_[2]; ++k)
      for (Index j = 0; j < n_[1]; ++j)
        for (Index i = 0; i < n_[0]; ++i) {
          const Index c = index(i, j, k);
          if (!scene.is_solid(centre(i, j, k))) {
            fluid_[static_cast<std::size_t>(c)] = 1;
            volume_[static_cast<std::size_t>(c)] = h_ * h_ * h_;
            ++n_fluid_;
          }
        }
  }

  [[nodiscard]] const geometry::Scene& scene() const noexcept { return scene_; }
  [[nodiscard]] double cell_size() const noexcept { return h_; }
  [[nodiscard]] double cell_volume() const noexcept { return h_ * h_ * h_; }
  [[nodiscard]] const Vec3& origin() const noexcept { return origin_; }
  [[nodiscard]] Index count(int axis) const noexcept { return n_[static_cast<std::size_t>(axis)]; }
  [[nodiscard]] const std::array<Index, 3>& counts() const noexcept { return n_; }
  [[nodiscard]] Index size() const noexcept { return n_[0] * n_[1] * n_[2]; }
  [[nodiscard]] Index fluid_count() const noexcept { return n_fluid_; }
  [[nodiscard]] Index index(Index i, Index j, Index k) const noexcept { return i + n_[0] * (j + n_[1] * k); }
  [[nodiscard]] std::array<Index, 3> ijk(Index c) const noexcept {
    return {c % n_[0], (c / n_[0]) % n_[1], c / (n_[0] * n_[1])};
  }
  [[nodiscard]] bool is_fluid(Index c) const noexcept { return fluid_[static_cast<std::size_t>(c)] != 0; }
  [[nodiscard]] bool is_fluid(Index i, Index j, Index k) const noexcept {
    return i >= 0 && j >= 0 && k >= 0 && i < n_[0] && j < n_[1] && k < n_[2] && is_fluid(index(i, j, k));
  }
  [[nodiscard]] Vec3 centre(Index i, Index j, Index k) const {
    return origin_ + h_ * Vec3(double(i) + 0.5, double(j) + 0.5, double(k) + 0.5);
  }
  [[nodiscard]] Vec3 centre(Index c) const {
    const auto a = ijk(c);
    return centre(a[0], a[1], a[2]);
  }

  /// Flat index of the cell containing @p x, or -1 when x is outside the domain. Points on a cell
  /// face belong to the upper cell (the last cell for the upper domain face). Blocked cells are
  /// returned too: check is_fluid().
  [[nodiscard]] Index locate(const Vec3& x) const noexcept {
    std::array<Index, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const double s = (x[a] - origin_[a]) / h_;
      if (!(s >= 0.0) || s > double(n_[static_cast<std::size_t>(a)])) return -1;
      c[static_cast<std::size_t>(a)] = std::min(static_cast<Index>(s), n_[static_cast<std::size_t>(a)] - 1);
    }
    return index(c[0], c[1], c[2]);
  }

  /// The plain description for the particle-side spreading code.
  [[nodiscard]] CellGridView view() const noexcept {
    return CellGridView{origin_, h_, n_, std::span<const std::uint8_t>(fluid_), std::span<const double>(volume_)};
  }
  [[nodiscard]] std::span<const std::uint8_t> fluid_mask() const noexcept { return fluid_; }

 private:
  geometry::Scene scene_;
  double h_;
  Vec3 origin_ = Vec3::Zero();
  std::array<Index, 3> n_{0, 0, 0};
  Index n_fluid_ = 0;
  std::vector<std::uint8_t> fluid_;
  std::vector<double> volume_;
};

}  // namespace cfddem::fluid

// SPDX-License-Identifier: MIT
/// @file cell_gradient.hpp  The cell-centred gradients of the Cartesian solvers: the Gauss linear
/// gradient of a cell scalar and the point queries' face-difference gradient.
///
/// Cells are cubes of edge h; the six sides of a cell are numbered -x, +x, -y, +y, -z, +z (side s
/// lies on axis s / 2, on the upper side when s is odd), so x_f - x_P = (h/2) (+-1) e_(s/2).
#pragma once

#include <cfddem/core/types.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace cfddem::fluid {

/// What a cell side offers a cell-centred scalar such as the pressure.
enum class SideKind : std::uint8_t {
  interior,       ///< a face to a fluid neighbour: its cell value
  zero_gradient,  ///< a boundary face with value phi_P (walls and inlets for p)
  fixed_zero,     ///< a boundary face with value 0 (outlets for p)
};

/// The gradients of one cell-centred scalar over a solver's fluid cells: the Gauss linear gradient
/// (face values: the two-cell mean inside, phi_P on zero-gradient sides, 0 on fixed-zero sides) and
/// the queries' face-difference gradient. Cell q's six side kinds and neighbours are rows 6q to
/// 6q + 5 of the tables given to setup.
class CellGradients {
 public:
  /// @p kinds and @p nb: per cell side (6 per cell, in side order) its kind and the index (into
  /// the field the gradients read) of the neighbour, or of the cell itself where there is none.
  void setup(std::vector<SideKind> kinds, std::vector<std::int32_t> nb, double h) {
    kind_ = std::move(kinds);
    nb_ = std::move(nb);
    h_ = h;
    cs_.assign(kind_.size(), 1.0);
    cn_.assign(kind_.size(), 0.0);
    for (std::size_t s = 0; s < kind_.size(); ++s) {
      if (kind_[s] == SideKind::interior) cs_[s] = cn_[s] = 0.5;
      if (kind_[s] == SideKind::fixed_zero) cs_[s] = 0.0;
    }
  }

  /// Gauss linear gradient of @p p at cell q into g[3q, 3q + 3).
  void gauss(const double* p, std::size_t q, double* g) const noexcept {
    // branch-free face values p_f = cs p_P + cn p_N: (1/2, 1/2) inside, (1, 0) on zero-gradient
    // sides, (0, 0) on fixed-zero sides; 0.5 pp + 0.5 pn is 0.5 (pp + pn) exactly
    const double pp = p[q];
    const double* cs = &cs_[6 * q];
    const double* cn = &cn_[6 * q];
    const std::int32_t* nq = &nb_[6 * q];
    for (std::size_t ax = 0; ax < 3; ++ax) {
      const double pf0 = cs[2 * ax] * pp + cn[2 * ax] * p[nq[2 * ax]];
      const double pf1 = cs[2 * ax + 1] * pp + cn[2 * ax + 1] * p[nq[2 * ax + 1]];
      g[3 * q + ax] = (pf1 - pf0) / h_;
    }
  }

  /// The queries' gradient of @p p at cell q, whose own value is p[own]: per axis the mean of the
  /// face differences available, (p_N - p_P)/h across interior sides and (0 - p_P)/(h/2) across
  /// fixed-zero sides, none across zero-gradient sides (0 when neither side offers one). Linear p
  /// is reproduced up to walls.
  [[nodiscard]] Vec3 face_difference(const double* p, std::size_t q, std::size_t own) const noexcept {
    const double pp = p[own];
    Vec3 g;
    for (std::size_t ax = 0; ax < 3; ++ax) {
      double gsum = 0.0;
      int gn = 0;
      for (std::size_t up = 0; up < 2; ++up) {
        const std::size_t s = 6 * q + 2 * ax + up;
        const double sg = up ? 1.0 : -1.0;
        if (kind_[s] == SideKind::interior) {
          gsum += sg * (p[nb_[s]] - pp) / h_;
          ++gn;
        } else if (kind_[s] == SideKind::fixed_zero) {
          gsum += sg * (0.0 - pp) / (0.5 * h_);
          ++gn;
        }
      }
      g[static_cast<Index>(ax)] = gn > 0 ? gsum / gn : 0.0;
    }
    return g;
  }

 private:
  std::vector<SideKind> kind_;
  std::vector<std::int32_t> nb_;
  std::vector<double> cs_, cn_;  ///< Gauss face-value weights of p_P and p_N per side
  double h_ = 1.0;
};

}  // namespace cfddem::fluid

// SPDX-License-Identifier: MIT
/// @file padded_field.hpp  Cell-centred fields with one layer of ghost cells around the grid, as the
/// Cartesian solvers (fluid::Piso, fluid::CollocatedPiso) keep them for their point queries: the
/// padded index, trilinear interpolation, and the ghost layer's fill rules.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/fluid/grid.hpp>
#include <cfddem/geometry/scene.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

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

/// The ghost cells of a padded field (blocked cells and the layer outside the grid), with the rule
/// and the order in which they are filled: in order of their distance (in face steps) from the
/// fluid, up to three steps. For velocity, the mirror of the source neighbours (0 on walls), twice
/// the inlet value minus U across inlet faces, a copy across outlets; for other fields the copy
/// (zero gradient). A ghost averages over its sources, and edge and corner ghosts take theirs
/// from the ghosts filled before them, so constant and linear fields interpolate exactly up to
/// walls. Ghosts out of reach (fully enclosed solids) keep their value.
class GhostLayer {
 public:
  /// @p inlet_face(b, axis, upper): the solver's index of the inlet face on side `upper` (0 lower,
  /// 1 upper) along `axis` of fluid cell b = {i, j, k}, for the inlet value that fill() asks for.
  template <class InletFace>
  void build(const Grid& grid, InletFace&& inlet_face) {
    const auto n = grid.counts();
    const Index np = (n[0] + 2) * (n[1] + 2) * (n[2] + 2);
    std::vector<std::uint8_t> level(static_cast<std::size_t>(np), 255);
    for (Index c = 0; c < grid.size(); ++c)
      if (grid.is_fluid(c)) {
        const auto a = grid.ijk(c);
        level[static_cast<std::size_t>(padded_index(grid, a[0], a[1], a[2]))] = 0;
      }
    ghosts_.clear();
    src_.clear();
    begin_.assign(1, 0);
    for (std::uint8_t lv = 1; lv <= 3; ++lv) {
      std::vector<Index> now;
      for (Index k = -1; k <= n[2]; ++k)
        for (Index j = -1; j <= n[1]; ++j)
          for (Index i = -1; i <= n[0]; ++i) {
            const Index pc = padded_index(grid, i, j, k);
            if (level[static_cast<std::size_t>(pc)] != 255) continue;
            const std::array<Index, 3> a{i, j, k};
            const auto first = src_.size();
            for (int d = 0; d < 3; ++d)
              for (int side = -1; side <= 1; side += 2) {
                const auto sd = static_cast<std::size_t>(d);
                std::array<Index, 3> b = a;
                b[sd] += side;
                if (b[sd] < -1 || b[sd] > n[sd]) continue;
                const Index pb = padded_index(grid, b[0], b[1], b[2]);
                if (level[static_cast<std::size_t>(pb)] >= lv) continue;
                // the boundary crossed between ghost a and source b
                const bool outside = a[sd] < 0 || a[sd] >= n[sd];
                const bool b_inside = b[sd] >= 0 && b[sd] < n[sd];
                std::uint8_t kind = wall_mirror;
                Index face = -1;
                if (outside && b_inside) {
                  const int upper = side < 0 ? 1 : 0;  // the face of b that a lies behind
                  const auto fk = grid.scene().faces[static_cast<std::size_t>(2 * d + upper)];
                  if (fk == geometry::FaceKind::outlet) kind = outlet_copy;
                  if (fk == geometry::FaceKind::inlet && level[static_cast<std::size_t>(pb)] == 0) {
                    kind = inlet_reflect;
                    face = inlet_face(b, d, upper);
                  }
                }
                src_.push_back(Source{pb, face, d, kind});
              }
            if (src_.size() == first) continue;
            now.push_back(pc);
            ghosts_.push_back(pc);
            begin_.push_back(src_.size());
          }
      for (Index pc : now) level[static_cast<std::size_t>(pc)] = lv;
    }
  }

  /// Fills the ghosts of @p fld; @p velocity selects the velocity rules. @p inlet_value(face, axis)
  /// gives the inlet velocity vector on a face that build() took from its inlet_face.
  template <class InletValue>
  void fill(Vec3Field& fld, bool velocity, InletValue&& inlet_value) const {
    for (std::size_t g = 0; g < ghosts_.size(); ++g) {
      Vec3 s = Vec3::Zero();
      for (std::size_t q = begin_[g]; q < begin_[g + 1]; ++q) {
        const Source& src = src_[q];
        const Vec3 v = fld.col(src.cell);
        if (!velocity || src.kind == outlet_copy) s += v;
        else if (src.kind == inlet_reflect) s += 2.0 * inlet_value(src.face, src.axis) - v;
        else s -= v;
      }
      fld.col(ghosts_[g]) = s / double(begin_[g + 1] - begin_[g]);
    }
  }

 private:
  static constexpr std::uint8_t wall_mirror = 0, outlet_copy = 1, inlet_reflect = 2;
  struct Source {
    Index cell;         ///< padded index of the source
    Index face;         ///< the solver's inlet face (inlet_reflect), else -1
    int axis;           ///< axis crossed from the source to the ghost
    std::uint8_t kind;
  };
  std::vector<Index> ghosts_;        ///< padded indices, in fill order
  std::vector<std::size_t> begin_;   ///< sources of ghost g: src_[begin_[g], begin_[g + 1])
  std::vector<Source> src_;
};

}  // namespace cfddem::fluid

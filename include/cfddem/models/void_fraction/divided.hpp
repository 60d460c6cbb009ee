// SPDX-License-Identifier: MIT
/// @file divided.hpp  Divided void fraction: 29 equal-volume marker points (CFDEMcoupling "divided").
#pragma once

#include <cfddem/core/constants.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/models/void_fraction/concepts.hpp>

#include <array>
#include <cmath>

namespace cfddem::void_fraction {

/// CFDEMcoupling "divided" (docs/reference.md 5.3): the sphere of radius R = porosity^(1/3) r is cut into 29
/// equal volumes: a centre sphere of radius (1/29)^(1/3) R and two shells split at (15/29)^(1/3) R,
/// 14 points each at the shells' volume-centroid radii r_a = 0.6276065 R and r_b = 0.9085281 R: 8
/// points (+-r/2, +-r/2, +-r/sqrt 2) (zeta = pi/4 .. 7 pi/4 outer, theta = pi/4, 3 pi/4 inner) and the
/// 6 axis points -x, -y, -z, +x, +y, +z. Each point in a fluid cell gives that cell 1/29; the centre
/// cell takes the rest (points outside the grid or in solid cells fall back to it), so the particle's
/// whole volume is always deposited.
struct Divided {
  static constexpr std::string_view name = "divided";
  struct Params {
    double porosity = 1.0;  ///< representation-radius factor Pi >= 1 (r -> Pi^(1/3) r, same volume) [-]
    void validate() const {
      require_in_range("Divided::Params", "porosity", porosity, "", 1.0, Bound::closed, 100.0, Bound::closed,
                       "1 keeps the particle's own radius");
    }
  };
  Divided() : Divided(Params{}) {}
  explicit Divided(const Params& p) : p_(p) {
    p_.validate();
    const double r1 = std::cbrt(1.0 / 29.0), r2 = std::cbrt(15.0 / 29.0);
    const double ra = 0.75 * (std::pow(r2, 4) - std::pow(r1, 4)) / (r2 * r2 * r2 - r1 * r1 * r1);
    const double rb = 0.75 * (1.0 - std::pow(r2, 4)) / (1.0 - r2 * r2 * r2);
    Index m = 1;
    for (const double rs : {ra, rb}) {
      for (int iz = 0; iz < 4; ++iz) {
        const double zeta = pi / 4.0 + iz * pi / 2.0;
        for (int it = 0; it < 2; ++it) {
          const double theta = pi / 4.0 + it * pi / 2.0;
          points_[static_cast<std::size_t>(m++)] =
              rs * Vec3(std::sin(theta) * std::cos(zeta), std::sin(theta) * std::sin(zeta), std::cos(theta));
        }
      }
      for (const Vec3& a : {Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)})
        points_[static_cast<std::size_t>(m++)] = rs * a;
    }
    points_[0] = Vec3::Zero();
  }
  [[nodiscard]] const Params& params() const noexcept { return p_; }
  /// The 29 marker points for unit radius, in CFDEMcoupling's order (m = 0 centre, 1-14 shell a, 15-28 shell b).
  [[nodiscard]] const std::array<Vec3, 29>& unit_points() const noexcept { return points_; }

  [[nodiscard]] Index max_cells(const StructuredCells&, double) const noexcept { return 29; }
  [[nodiscard]] Index stencil(const StructuredCells& g, const Vec3& x, double r, Index* cells, double* w) const noexcept {
    const Index c0 = g.locate(x);
    // (x is finite here; a radius outside (0, 1e6 cells) would make the casts below undefined: such
    // a particle is left uncoupled, and VoidFractionField::update reports it before getting here)
    if (c0 < 0 || !(r > 0.0 && r < 1e6 * g.h.minCoeff())) return 0;
    const double big_r = std::cbrt(p_.porosity) * r;
    // Work in cell units: one division per axis per particle instead of per point.
    const Vec3 inv_h = g.h.cwiseInverse();
    const Vec3 s0 = (x - g.origin).cwiseProduct(inv_h);
    const Vec3 scale = big_r * inv_h;
    cells[0] = c0;
    // Fast path, same result: every marker point lies within R, so a sphere whose bounding box is
    // inside the centre cell puts all 29 points there.
    const auto lo = g.coords(x - Vec3::Constant(big_r)), hi = g.coords(x + Vec3::Constant(big_r));
    if (lo == hi) {
      w[0] = 1.0;
      return 1;
    }
    w[0] = 0.0;
    Index count = 1;
    Index found = 0;
    for (std::size_t m = 1; m < 29; ++m) {
      const Vec3 s = s0 + points_[m].cwiseProduct(scale);
      const Index i = static_cast<Index>(std::floor(s[0])), j = static_cast<Index>(std::floor(s[1])),
                  k = static_cast<Index>(std::floor(s[2]));
      if (!g.inside(i, j, k)) continue;
      const Index c = g.flat(i, j, k);
      if (!g.is_fluid(c)) continue;
      ++found;
      count = detail::add_to_stencil(c, 1.0 / 29.0, cells, w, count);
    }
    w[0] += static_cast<double>(29 - found) / 29.0;
    return count;
  }

 private:
  Params p_;
  std::array<Vec3, 29> points_{};
};
static_assert(VoidFractionModel<Divided>);

}  // namespace cfddem::void_fraction

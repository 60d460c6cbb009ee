// SPDX-License-Identifier: MIT
/// @file box.hpp  Axis-aligned box: the domain, solid obstacles, insertion and deletion regions.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>

#include <string_view>

namespace cfddem::geometry {

/// Axis-aligned box [lo, hi] [m].
struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();

  /// Throws InvalidArgument unless lo < hi componentwise.
  void validate(std::string_view owner = "Box") const {
    for (int k = 0; k < 3; ++k)
      require(lo[k] < hi[k], owner,
              std::string("lo[") + char('0' + k) + "] = " + detail::format_value(lo[k]) + " m must be below hi[" +
                  char('0' + k) + "] = " + detail::format_value(hi[k]) + " m");
  }
  [[nodiscard]] Vec3 size() const { return hi - lo; }
  [[nodiscard]] double volume() const { return (hi - lo).prod(); }
  /// Closed containment.
  [[nodiscard]] bool contains(const Vec3& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
  /// Closest point of the (solid) box to p; p itself when p is inside.
  [[nodiscard]] Vec3 closest_point(const Vec3& p) const { return p.cwiseMax(lo).cwiseMin(hi); }
  /// Whether the open interiors of two boxes overlap.
  [[nodiscard]] bool overlaps(const Box& o) const {
    return (lo.array() < o.hi.array()).all() && (o.lo.array() < hi.array()).all();
  }
};

}  // namespace cfddem::geometry

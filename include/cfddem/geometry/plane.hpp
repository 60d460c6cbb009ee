// SPDX-License-Identifier: MIT
/// @file plane.hpp  Infinite plane wall: the fluid side is where the normal points.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>

namespace cfddem::geometry {

/// Plane through @c point with unit @c normal pointing into the open (fluid, particle) side.
struct Plane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitY();

  /// Builds a plane, normalising the normal; throws on a zero normal.
  static Plane through(const Vec3& point, const Vec3& normal) {
    const double n = normal.norm();
    require(n > 0.0 && std::isfinite(n), "Plane", "normal must be a finite non-zero vector");
    return Plane{point, normal / n};
  }
  /// Signed distance of p from the plane [m]: positive on the open side.
  [[nodiscard]] double signed_distance(const Vec3& p) const { return normal.dot(p - point); }
};

}  // namespace cfddem::geometry

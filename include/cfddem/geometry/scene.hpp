// SPDX-License-Identifier: MIT
/// @file scene.hpp  One scene description shared by the fluid grid and the DEM walls.
///
/// A scene is a domain box whose six faces are each a wall, an inlet or an outlet, plus solid
/// axis-aligned boxes inside it (obstacles, the floor beside a cavity) and optional extra planes.
/// The fluid blocks every cell whose centre lies in a solid; the DEM makes every wall face, plane
/// and solid box a contact wall. Triangle-mesh walls are the next shape kind (not yet provided).
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/geometry/box.hpp>
#include <cfddem/geometry/plane.hpp>

#include <array>
#include <string>
#include <vector>

namespace cfddem::geometry {

/// What a face of the domain box is.
enum class FaceKind {
  wall,    ///< no-slip for the fluid, contact wall for particles
  inlet,   ///< fluid inflow; a contact wall for particles (they leave only through outlets)
  outlet,  ///< fluid outflow; particles that cross it are deleted
};

/// Face order: 0 = -x, 1 = +x, 2 = -y, 3 = +y, 4 = -z, 5 = +z.
inline constexpr int face_axis(int face) noexcept { return face / 2; }
inline constexpr bool face_is_upper(int face) noexcept { return face % 2 == 1; }

struct Scene {
  Box domain;
  std::array<FaceKind, 6> faces{FaceKind::wall, FaceKind::wall, FaceKind::wall,
                                FaceKind::wall, FaceKind::wall, FaceKind::wall};
  std::vector<Box> solids;    ///< solid obstacles (closed boxes; may extend past the domain)
  std::vector<Plane> planes;  ///< extra infinite walls (open side = normal direction)

  void validate() const {
    domain.validate("Scene::domain");
    for (std::size_t i = 0; i < solids.size(); ++i) solids[i].validate("Scene::solids[" + std::to_string(i) + "]");
  }

  /// Whether p lies inside any solid box or behind any extra plane.
  [[nodiscard]] bool is_solid(const Vec3& p) const {
    for (const auto& s : solids)
      if (s.contains(p)) return true;
    for (const auto& pl : planes)
      if (pl.signed_distance(p) < 0.0) return true;
    return false;
  }
  /// Whether p lies in the domain and not in a solid.
  [[nodiscard]] bool is_open(const Vec3& p) const { return domain.contains(p) && !is_solid(p); }

  /// Plane of domain face @p face with its normal pointing into the domain.
  [[nodiscard]] Plane face_plane(int face) const {
    const int ax = face_axis(face);
    Vec3 n = Vec3::Zero();
    n[ax] = face_is_upper(face) ? -1.0 : 1.0;
    return Plane{face_is_upper(face) ? domain.hi : domain.lo, n};
  }
};

}  // namespace cfddem::geometry

// SPDX-License-Identifier: MIT
/// @file wall_set.hpp  Contact walls built from the shared geometry::Scene: the domain's wall and
/// inlet faces and the scene's extra planes as infinite planes, solid boxes by closest point (faces,
/// edges and corners), and outlet faces that delete particles whose centre crosses them.
///
/// Seam for triangle-mesh walls (not implemented): a mesh would add a third kind next to planes
/// and boxes, with contact() returning the closest point over the triangles near the particle (a
/// per-mesh bounding-volume or cell lookup) and the same WallContact result; the engine, the wall
/// candidate list and the per-(particle, wall) history are indexed by wall number and need no change.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/geometry/scene.hpp>

#include <cmath>
#include <vector>

namespace cfddem::dem {

/// Geometry of a sphere-wall contact.
struct WallContact {
  Vec3 n;        ///< unit normal from the wall to the particle centre
  double gap;    ///< distance from the centre to the wall surface [m] (negative: centre inside)
};

class WallSet {
 public:
  WallSet() = default;
  explicit WallSet(const geometry::Scene& s) {
    s.validate();
    for (int f = 0; f < 6; ++f) {
      if (s.faces[static_cast<std::size_t>(f)] == geometry::FaceKind::outlet)
        outlets_.push_back(s.face_plane(f));
      else
        planes_.push_back(s.face_plane(f));
    }
    for (const auto& p : s.planes) planes_.push_back(p);
    boxes_ = s.solids;
  }

  /// Number of contact walls: planes first, then boxes.
  [[nodiscard]] int size() const noexcept { return static_cast<int>(planes_.size() + boxes_.size()); }
  [[nodiscard]] const std::vector<geometry::Plane>& planes() const noexcept { return planes_; }
  [[nodiscard]] const std::vector<geometry::Box>& boxes() const noexcept { return boxes_; }
  [[nodiscard]] const std::vector<geometry::Plane>& outlets() const noexcept { return outlets_; }

  /// Normal and centre gap of wall @p w for a particle centre @p p.
  [[nodiscard]] WallContact contact(int w, const Vec3& p) const noexcept {
    const auto np = static_cast<int>(planes_.size());
    if (w < np) {
      const auto& pl = planes_[static_cast<std::size_t>(w)];
      return {pl.normal, pl.signed_distance(p)};
    }
    const auto& b = boxes_[static_cast<std::size_t>(w - np)];
    const Vec3 q = b.closest_point(p);
    const Vec3 d = p - q;
    const double dist = d.norm();
    if (dist > 0.0) return {d / dist, dist};
    // Centre inside the solid: push out through the nearest face.
    double best = INFINITY;
    Vec3 n = Vec3::UnitY();
    for (int k = 0; k < 3; ++k) {
      const double to_lo = p[k] - b.lo[k], to_hi = b.hi[k] - p[k];
      if (to_lo < best) { best = to_lo; n = -Vec3::Unit(k); }
      if (to_hi < best) { best = to_hi; n = Vec3::Unit(k); }
    }
    return {n, -best};
  }
  /// Gap only (for the wall candidate list).
  [[nodiscard]] double gap(int w, const Vec3& p) const noexcept { return contact(w, p).gap; }

  /// Whether centre @p p has crossed an outlet face (the particle is then deleted).
  [[nodiscard]] bool past_outlet(const Vec3& p) const noexcept {
    for (const auto& o : outlets_)
      if (o.signed_distance(p) < 0.0) return true;
    return false;
  }

 private:
  std::vector<geometry::Plane> planes_, outlets_;
  std::vector<geometry::Box> boxes_;
};

}  // namespace cfddem::dem

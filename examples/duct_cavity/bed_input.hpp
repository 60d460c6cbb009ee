// SPDX-License-Identifier: MIT
// duct_cavity --bed FILE: a settled bed in the shared CSV format, checked before anything runs:
// every bead inside the fluid domain, not inside a solid, penetrating no wall or solid and
// overlapping no other bead by more than the accepted fraction of the smaller radius. The error
// names the file, the CSV line and the bead id.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/geometry/scene.hpp>
#include <cfddem/io/particles_csv.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

namespace duct_cavity {

using namespace cfddem;

/// Reads and checks @p path against @p scene; @p overlap_max is the largest accepted overlap as a
/// fraction of the smaller radius (for pairs) or of the radius (for walls and solids).
inline io::ParticleTable read_checked_bed(const std::string& path, const geometry::Scene& scene, double overlap_max) {
  io::ParticleTable t = io::read_particles_csv(path);  // throws naming the line and column of a malformed value
  if (t.size() == 0) throw InvalidArgument("duct_cavity: --bed " + path + " holds no bead");
  auto where = [&](Index i) {  // CSV line: the header is line 1
    return path + " line " + std::to_string(i + 2) + " (bead id " + std::to_string(t.id[static_cast<std::size_t>(i)]) + ")";
  };
  const geometry::Box& d = scene.domain;
  for (Index i = 0; i < t.size(); ++i) {
    const Vec3 x = t.x.col(i);
    const double r = t.radius[i];
    if (!(r > 0.0) || !std::isfinite(r))
      throw InvalidArgument("duct_cavity: " + where(i) + ": radius " + std::to_string(r) + " m is not positive");
    if (!d.contains(x)) throw InvalidArgument("duct_cavity: " + where(i) + ": centre outside the fluid domain");
    if (scene.is_solid(x)) throw InvalidArgument("duct_cavity: " + where(i) + ": centre inside a solid");
    for (int f = 0; f < 6; ++f) {
      if (scene.faces[static_cast<std::size_t>(f)] != geometry::FaceKind::wall) continue;
      const int a = geometry::face_axis(f);
      const double gap = geometry::face_is_upper(f) ? d.hi[a] - x[a] : x[a] - d.lo[a];
      if (r - gap > overlap_max * r)
        throw InvalidArgument("duct_cavity: " + where(i) + ": penetrates the wall of face " + std::to_string(f) + " by " +
                              std::to_string((r - gap) / r) + " of its radius (accepted: " +
                              std::to_string(overlap_max) + ", bed_overlap_max)");
    }
    for (const geometry::Box& s : scene.solids) {
      const double dist = (s.closest_point(x) - x).norm();
      if (r - dist > overlap_max * r)
        throw InvalidArgument("duct_cavity: " + where(i) + ": penetrates a solid box by " + std::to_string((r - dist) / r) +
                              " of its radius (accepted: " + std::to_string(overlap_max) + ", bed_overlap_max)");
    }
  }
  // Pair overlaps: sweep along z (sorted), testing only beads within the largest diameter.
  std::vector<Index> order(static_cast<std::size_t>(t.size()));
  std::iota(order.begin(), order.end(), Index{0});
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return t.x(2, a) < t.x(2, b); });
  const double reach = 2.0 * t.radius.maxCoeff();
  for (std::size_t a = 0; a < order.size(); ++a) {
    const Index i = order[a];
    for (std::size_t b = a + 1; b < order.size(); ++b) {
      const Index j = order[b];
      if (t.x(2, j) - t.x(2, i) > reach) break;
      const double overlap = t.radius[i] + t.radius[j] - (t.x.col(i) - t.x.col(j)).norm();
      if (overlap > overlap_max * std::min(t.radius[i], t.radius[j]))
        throw InvalidArgument("duct_cavity: " + where(i) + " and " + where(j) + " overlap by " +
                              std::to_string(overlap / std::min(t.radius[i], t.radius[j])) +
                              " of the smaller radius (accepted: " + std::to_string(overlap_max) + ", bed_overlap_max)");
    }
  }
  return t;
}

}  // namespace duct_cavity

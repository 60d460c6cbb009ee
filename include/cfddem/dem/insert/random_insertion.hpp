// SPDX-License-Identifier: MIT
/// @file random_insertion.hpp  Random non-overlapping insertion of spheres into a box region, seeded
/// and deterministic, checked against existing particles and the scene's walls and solids; insertion
/// in rounds with settling in between; deletion regions; counts of inserted and deleted particles.
///
/// Random sequential addition: candidate centres are drawn uniformly in the region shrunk by the
/// radius (so each sphere lies wholly inside it) and kept when the sphere overlaps no existing or
/// earlier-placed sphere (plus a clearance), no solid box, no extra plane and stays inside the
/// domain. A uniform cell grid makes each test O(1). The draw sequence depends only on the seed,
/// and the accept test only on geometry, so the same seed and the same prior state give the same
/// positions on every platform and thread count.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/insert/random.hpp>
#include <cfddem/geometry/box.hpp>
#include <cfddem/geometry/scene.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace cfddem::dem {

/// What to insert and where.
struct InsertParams {
  geometry::Box region;          ///< box the spheres must lie in (wholly) [m]
  Index count = 0;               ///< number of spheres N
  double radius = 0.0;           ///< sphere radius [m]
  int type = 0;                  ///< material type index of the new spheres
  Vec3 velocity = Vec3::Zero();  ///< initial velocity [m/s]
  std::uint64_t seed = 1;        ///< random seed (same seed + same state = same positions)
  double clearance = 0.0;        ///< extra gap kept to other spheres and walls [m], >= 0
  /// Candidate draws before giving up; 0 = 1000 per sphere + 10000.
  std::int64_t max_attempts = 0;
  /// Throw InvalidArgument (and insert nothing) when fewer than count fit; false = insert what fits.
  bool require_all = true;

  void validate() const {
    region.validate("InsertParams::region");
    require_in_range("InsertParams", "count", static_cast<double>(count), "", 0.0, Bound::closed, INFINITY,
                     Bound::open);
    require_positive("InsertParams", "radius", radius, "m");
    require_non_negative("InsertParams", "clearance", clearance, "m");
    require_non_negative("InsertParams", "max_attempts", static_cast<double>(max_attempts), "");
    require(velocity.allFinite(), "InsertParams", "velocity must be finite");
    for (int k = 0; k < 3; ++k)
      require(region.hi[k] - region.lo[k] > 2.0 * radius, "InsertParams",
              "region is " + cfddem::detail::format_value(region.hi[k] - region.lo[k]) + " m wide along axis " +
                  std::to_string(k) + ", less than one diameter " + cfddem::detail::format_value(2.0 * radius) +
                  " m; enlarge the region");
  }
  [[nodiscard]] std::int64_t attempt_limit() const noexcept {
    return max_attempts > 0 ? max_attempts : 1000 * static_cast<std::int64_t>(count) + 10000;
  }
};

/// Result of a position search.
struct InsertResult {
  std::vector<Vec3> positions;  ///< accepted centres, in acceptance order
  std::int64_t attempts = 0;    ///< candidate draws used
};

/// Whether a sphere (centre p, radius r + clearance) is clear of the scene: inside the domain box
/// (all six faces, whatever their kind), outside every solid box and on the open side of every plane.
[[nodiscard]] inline bool sphere_clear_of_scene(const geometry::Scene& scene, const Vec3& p, double r) {
  for (int k = 0; k < 3; ++k)
    if (p[k] - r < scene.domain.lo[k] || p[k] + r > scene.domain.hi[k]) return false;
  for (const auto& s : scene.solids)
    if ((s.closest_point(p) - p).squaredNorm() < r * r) return false;
  for (const auto& pl : scene.planes)
    if (pl.signed_distance(p) < r) return false;
  return true;
}

/// Finds positions for p.count spheres in p.region that overlap neither the scene nor the existing
/// spheres (x, radius). Pure: does not modify anything. Throws InvalidArgument when require_all is
/// set and fewer fit within the attempt limit, naming how many were placed.
[[nodiscard]] inline InsertResult find_insertion_positions(const InsertParams& p, const geometry::Scene& scene,
                                                          const Vec3Field& x, const ScalarField& radius) {
  p.validate();
  require(x.cols() == radius.size(), "find_insertion_positions", "x and radius must have the same length");
  InsertResult res;
  if (p.count == 0) return res;
  const double r = p.radius;
  const double reff = r + p.clearance;
  // Draw only where a sphere can lie: the region clipped to the domain, shrunk by the radius.
  const Vec3 lo = p.region.lo.cwiseMax(scene.domain.lo).array() + reff;
  const Vec3 hi = p.region.hi.cwiseMin(scene.domain.hi).array() - reff;
  require((lo.array() < hi.array()).all(), "find_insertion_positions",
          "the insertion region clipped to the domain leaves no room for a sphere of radius " +
              cfddem::detail::format_value(r) + " m; move or enlarge the region");

  // Grid over the region grown by the largest interaction reach. Cell edge >= the largest
  // (r_new + r_other + clearance), so only the 27 cells around a candidate need checking.
  double r_other = r;
  for (Index i = 0; i < radius.size(); ++i) r_other = std::max(r_other, radius[i]);
  double h = r + r_other + p.clearance;
  const Vec3 glo = p.region.lo.array() - h, ghi = p.region.hi.array() + h;
  // keep the grid to a few million cells at most
  while (((ghi - glo) / h).array().floor().prod() > 4.0e6) h *= 1.5;
  std::array<Index, 3> dims{};
  for (int k = 0; k < 3; ++k) dims[k] = static_cast<Index>(std::floor((ghi[k] - glo[k]) / h)) + 1;
  const auto ncell = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
  std::vector<std::int64_t> head(ncell, -1), next;
  std::vector<Vec3> pos;
  std::vector<double> rad;
  auto cell_coord = [&](const Vec3& q, int k) {
    const double s = std::floor((q[k] - glo[k]) / h);
    return static_cast<Index>(std::clamp(s, 0.0, static_cast<double>(dims[k] - 1)));
  };
  auto add = [&](const Vec3& q, double rq) {
    const Index c = cell_coord(q, 0) + dims[0] * (cell_coord(q, 1) + dims[1] * cell_coord(q, 2));
    next.push_back(head[static_cast<std::size_t>(c)]);
    head[static_cast<std::size_t>(c)] = static_cast<std::int64_t>(pos.size());
    pos.push_back(q);
    rad.push_back(rq);
  };
  for (Index i = 0; i < x.cols(); ++i) {
    const Vec3 q = x.col(i);
    if ((q.array() >= glo.array()).all() && (q.array() <= ghi.array()).all()) add(q, radius[i]);
  }

  Random rng(p.seed);
  const std::int64_t limit = p.attempt_limit();
  while (static_cast<Index>(res.positions.size()) < p.count && res.attempts < limit) {
    ++res.attempts;
    const Vec3 q = rng.uniform(lo, hi);
    if (!sphere_clear_of_scene(scene, q, reff)) continue;
    const Index cx = cell_coord(q, 0), cy = cell_coord(q, 1), cz = cell_coord(q, 2);
    bool ok = true;
    for (Index z = std::max<Index>(cz - 1, 0); ok && z <= std::min<Index>(cz + 1, dims[2] - 1); ++z)
      for (Index y = std::max<Index>(cy - 1, 0); ok && y <= std::min<Index>(cy + 1, dims[1] - 1); ++y)
        for (Index xx = std::max<Index>(cx - 1, 0); ok && xx <= std::min<Index>(cx + 1, dims[0] - 1); ++xx)
          for (std::int64_t s = head[static_cast<std::size_t>(xx + dims[0] * (y + dims[1] * z))]; s >= 0;
               s = next[static_cast<std::size_t>(s)]) {
            const double d = r + rad[static_cast<std::size_t>(s)] + p.clearance;
            if ((pos[static_cast<std::size_t>(s)] - q).squaredNorm() < d * d) {
              ok = false;
              break;
            }
          }
    if (!ok) continue;
    add(q, r);
    res.positions.push_back(q);
  }
  if (p.require_all && static_cast<Index>(res.positions.size()) < p.count) {
    std::ostringstream m;
    m.precision(6);
    m << "RandomInsertion: placed only " << res.positions.size() << " of " << p.count << " spheres of radius "
      << p.radius << " m in region [" << p.region.lo.transpose() << "] .. [" << p.region.hi.transpose()
      << "] m after " << res.attempts << " attempts (solid fraction requested of the region within the domain: "
      << static_cast<double>(p.count) * 4.0 / 3.0 * 3.141592653589793 * r * r * r /
             (hi - lo + Vec3::Constant(2.0 * reff)).prod()
      << "; random sequential insertion reaches about 0.3); enlarge the region, insert fewer per round, or set "
         "require_all = false";
    throw InvalidArgument(m.str());
  }
  return res;
}

/// Counts of what an Inserter added and removed.
struct InsertionCounts {
  Index inserted = 0;
  Index deleted = 0;
};

/// One insertion round of insert_in_rounds.
struct RoundReport {
  Index requested = 0;  ///< spheres still wanted at the start of the round
  Index placed = 0;     ///< spheres inserted in the round
  std::int64_t attempts = 0;
};

/// Inserts into and deletes from an engine, counting both. Engine requirements (dem::Engine models
/// them): particles() with x, radius, id, size(); add_particle(type, radius, x, v) -> id;
/// remove_particle(id); add_particles(type, radii, x, v) is used when present (batch insertion).
class Inserter {
 public:
  explicit Inserter(geometry::Scene scene) : scene_(std::move(scene)) { scene_.validate(); }

  /// Inserts p.count spheres (or as many as fit when require_all = false); returns how many.
  template <class Engine>
  Index insert(Engine& engine, const InsertParams& p) {
    const auto& ps = engine.particles();
    const InsertResult r = find_insertion_positions(p, scene_, ps.x, ps.radius);
    const auto n = static_cast<Index>(r.positions.size());
    if constexpr (requires(Vec3Field f, ScalarField s) { engine.add_particles(p.type, s, f, f); }) {
      // one resize for the whole batch (dem::Engine::add_particles) instead of one per sphere
      Vec3Field x(3, n), v(3, n);
      for (Index i = 0; i < n; ++i) {
        x.col(i) = r.positions[static_cast<std::size_t>(i)];
        v.col(i) = p.velocity;
      }
      if (n > 0) engine.add_particles(p.type, ScalarField::Constant(n, p.radius), x, v);
    } else {
      for (const Vec3& q : r.positions) engine.add_particle(p.type, p.radius, q, p.velocity);
    }
    counts_.inserted += static_cast<Index>(r.positions.size());
    last_attempts_ = r.attempts;
    return static_cast<Index>(r.positions.size());
  }

  /// Up to @p rounds rounds: each inserts as many of the still-missing p.count spheres as fit (seed
  /// p.seed + round), then calls settle(engine, round) (e.g. a fixed number of steps, or until the
  /// kinetic energy is small). Stops when all are in. Throws InvalidArgument naming the shortfall
  /// when p.require_all is set and the last round still leaves some out.
  template <class Engine, class Settle>
  std::vector<RoundReport> insert_in_rounds(Engine& engine, const InsertParams& p, int rounds, Settle&& settle) {
    require_in_range("Inserter::insert_in_rounds", "rounds", rounds, "", 1, Bound::closed, 1000, Bound::closed);
    std::vector<RoundReport> out;
    Index missing = p.count;
    for (int k = 0; k < rounds && missing > 0; ++k) {
      InsertParams pk = p;
      pk.count = missing;
      pk.seed = p.seed + static_cast<std::uint64_t>(k);
      pk.require_all = false;
      RoundReport rr;
      rr.requested = missing;
      rr.placed = insert(engine, pk);
      rr.attempts = last_attempts_;
      missing -= rr.placed;
      out.push_back(rr);
      settle(engine, k);
    }
    if (p.require_all && missing > 0)
      throw InvalidArgument("Inserter::insert_in_rounds: " + std::to_string(missing) + " of " +
                            std::to_string(p.count) + " spheres did not fit after " + std::to_string(out.size()) +
                            " rounds (" + std::to_string(p.count - missing) +
                            " placed); allow more rounds, settle longer or enlarge the region");
    return out;
  }

  /// Removes every particle whose centre lies in @p region (closed box); returns how many.
  template <class Engine>
  Index delete_in_region(Engine& engine, const geometry::Box& region) {
    std::vector<std::int64_t> doomed;
    const auto& ps = engine.particles();
    for (Index i = 0; i < ps.size(); ++i)
      if (region.contains(ps.x.col(i))) doomed.push_back(ps.id[static_cast<std::size_t>(i)]);
    for (std::int64_t id : doomed) engine.remove_particle(id);
    counts_.deleted += static_cast<Index>(doomed.size());
    return static_cast<Index>(doomed.size());
  }

  [[nodiscard]] const InsertionCounts& counts() const noexcept { return counts_; }
  [[nodiscard]] const geometry::Scene& scene() const noexcept { return scene_; }

 private:
  geometry::Scene scene_;
  InsertionCounts counts_;
  std::int64_t last_attempts_ = 0;
};

}  // namespace cfddem::dem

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
  double radius = 0.0;           ///< sphere radius [m] (every sphere, when `radii` is empty)
  /// Per-sphere radii [m], `count` entries in insertion order (sample_radii in size_distribution.hpp
  /// draws them from a diameter distribution); empty: every sphere has `radius`.
  std::vector<double> radii;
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
    if (radii.empty()) {
      require_positive("InsertParams", "radius", radius, "m");
    } else {
      require(static_cast<Index>(radii.size()) == count, "InsertParams",
              "radii has " + std::to_string(radii.size()) + " entries for count = " + std::to_string(count) +
                  "; give one radius per sphere or leave radii empty");
      for (std::size_t k = 0; k < radii.size(); ++k)
        require_positive("InsertParams", "radii[" + std::to_string(k) + "]", radii[k], "m");
    }
    const double r_big = max_radius();
    require_non_negative("InsertParams", "clearance", clearance, "m");
    require_non_negative("InsertParams", "max_attempts", static_cast<double>(max_attempts), "");
    require(velocity.allFinite(), "InsertParams", "velocity must be finite");
    for (int k = 0; k < 3; ++k)
      require(region.hi[k] - region.lo[k] > 2.0 * r_big, "InsertParams",
              "region is " + cfddem::detail::format_value(region.hi[k] - region.lo[k]) + " m wide along axis " +
                  std::to_string(k) + ", less than one diameter " + cfddem::detail::format_value(2.0 * r_big) +
                  " m; enlarge the region");
  }
  /// Radius of the k-th sphere inserted [m].
  [[nodiscard]] double radius_of(Index k) const noexcept {
    return radii.empty() ? radius : radii[static_cast<std::size_t>(k)];
  }
  /// Largest radius of the request [m].
  [[nodiscard]] double max_radius() const noexcept {
    return radii.empty() ? radius : *std::max_element(radii.begin(), radii.end());
  }
  /// The request without its first @p k spheres (the ones already placed).
  [[nodiscard]] InsertParams without_first(Index k) const {
    InsertParams q = *this;
    q.count = count - k;
    if (!radii.empty()) q.radii.assign(radii.begin() + k, radii.end());
    return q;
  }
  [[nodiscard]] std::int64_t attempt_limit() const noexcept {
    return max_attempts > 0 ? max_attempts : 1000 * static_cast<std::int64_t>(count) + 10000;
  }
};

/// Result of a position search.
struct InsertResult {
  std::vector<Vec3> positions;  ///< accepted centres, in acceptance order
  std::vector<double> radii;    ///< their radii [m] (the request's first positions.size() radii)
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
  const double r_big = p.max_radius();
  // Draw only where a sphere can lie: the region clipped to the domain, shrunk by the radius.
  const Vec3 clip_lo = p.region.lo.cwiseMax(scene.domain.lo), clip_hi = p.region.hi.cwiseMin(scene.domain.hi);
  require(((clip_lo.array() + r_big + p.clearance) < (clip_hi.array() - r_big - p.clearance)).all(),
          "find_insertion_positions",
          "the insertion region clipped to the domain leaves no room for a sphere of radius " +
              cfddem::detail::format_value(r_big) + " m; move or enlarge the region");

  // Grid over the region grown by the largest interaction reach. Cell edge >= the largest
  // (r_new + r_other + clearance), so only the 27 cells around a candidate need checking.
  double r_other = r_big;
  for (Index i = 0; i < radius.size(); ++i) r_other = std::max(r_other, radius[i]);
  double h = r_big + r_other + p.clearance;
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
    const double r = p.radius_of(static_cast<Index>(res.positions.size()));
    const double reff = r + p.clearance;
    const Vec3 q = rng.uniform(Vec3(clip_lo.array() + reff), Vec3(clip_hi.array() - reff));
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
    res.radii.push_back(r);
  }
  if (p.require_all && static_cast<Index>(res.positions.size()) < p.count) {
    std::ostringstream m;
    m.precision(6);
    double volume = 0.0;
    for (Index k = 0; k < p.count; ++k) volume += 4.0 / 3.0 * 3.141592653589793 * std::pow(p.radius_of(k), 3);
    m << "RandomInsertion: placed only " << res.positions.size() << " of " << p.count << " spheres of radius "
      << (p.radii.empty() ? "" : "up to ") << r_big << " m in region [" << p.region.lo.transpose() << "] .. ["
      << p.region.hi.transpose() << "] m after " << res.attempts
      << " attempts (solid fraction requested of the region within the domain: " << volume / (clip_hi - clip_lo).prod()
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
      ScalarField rad(n);
      for (Index i = 0; i < n; ++i) {
        x.col(i) = r.positions[static_cast<std::size_t>(i)];
        v.col(i) = p.velocity;
        rad[i] = r.radii[static_cast<std::size_t>(i)];
      }
      if (n > 0) engine.add_particles(p.type, rad, x, v);
    } else {
      for (Index i = 0; i < n; ++i)
        engine.add_particle(p.type, r.radii[static_cast<std::size_t>(i)], r.positions[static_cast<std::size_t>(i)],
                            p.velocity);
    }
    counts_.inserted += static_cast<Index>(r.positions.size());
    for (double q : r.radii) inserted_diameters_.push_back(2.0 * q);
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
      InsertParams pk = p.without_first(p.count - missing);  // the next radii of the list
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
  /// Diameters of every sphere inserted so far [m], in insertion order (size_stats() summarises them).
  [[nodiscard]] const std::vector<double>& inserted_diameters() const noexcept { return inserted_diameters_; }
  [[nodiscard]] const geometry::Scene& scene() const noexcept { return scene_; }

 private:
  geometry::Scene scene_;
  InsertionCounts counts_;
  std::vector<double> inserted_diameters_;
  std::int64_t last_attempts_ = 0;
};

}  // namespace cfddem::dem

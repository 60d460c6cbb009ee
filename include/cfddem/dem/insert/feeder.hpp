// SPDX-License-Identifier: MIT
/// @file feeder.hpp  Insertion during a run (docs/dem.md, "Feeding during a run"): beads appear in
/// a region at a given rate [beads/s], with diameters from a SizeDistribution, for feeding scenes
/// (a hopper, a particle-laden inlet).
///
/// The caller owns the loop and calls feed(engine) between steps (after each coupling step in a
/// coupled run: the coupler picks the new beads up by their ids at its next coupling). By time t
/// the beads due are N(t) = floor(rate (min(t, end) - start)) (none before start); each call
/// inserts those due and not yet placed, by random non-overlapping insertion (random_insertion.hpp)
/// against the beads present. Beads that find no room stay due and are tried again at the next
/// call (the backlog, reported), so a blocked region delays the feed instead of dropping it.
/// The k-th bead always gets the k-th diameter of one seeded stream, whatever the call pattern;
/// the positions depend on the seed, the call count and the beads present (deterministic for a
/// given run).
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/insert/random.hpp>
#include <cfddem/dem/insert/random_insertion.hpp>
#include <cfddem/dem/insert/size_distribution.hpp>
#include <cfddem/geometry/box.hpp>
#include <cfddem/geometry/scene.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <variant>
#include <vector>

namespace cfddem::dem {

/// What to feed, where and when.
struct FeedParams {
  geometry::Box region;                   ///< box the new beads lie in (wholly) [m]
  double rate = 0.0;                      ///< beads per second [1/s], > 0
  SizeDistribution diameters = FixedSize{};  ///< diameter distribution [m]
  int type = 0;                           ///< material type of the new beads
  Vec3 velocity = Vec3::Zero();           ///< their initial velocity [m/s]
  double start = 0.0;                     ///< feeding starts at this time [s]
  double end = INFINITY;                  ///< and stops at this one [s], > start
  std::uint64_t seed = 1;                 ///< diameters and positions
  double clearance = 0.0;                 ///< extra gap to other beads and walls [m], >= 0
  std::int64_t attempts_per_bead = 1000;  ///< candidate positions per due bead and call, >= 1

  void validate() const {
    constexpr std::string_view o = "FeedParams";
    region.validate("FeedParams::region");
    require_positive(o, "rate", rate, "1/s");
    dem::validate(diameters);
    require(std::isfinite(start), o, "start must be finite");
    require(end > start, o, "end = " + cfddem::detail::format_value(end) + " s must be after start = " +
                                cfddem::detail::format_value(start) + " s");
    require_non_negative(o, "clearance", clearance, "m");
    require_in_range(o, "attempts_per_bead", static_cast<double>(attempts_per_bead), "", 1.0, Bound::closed, 1e9,
                     Bound::closed);
  }
};

/// Counts of a feed so far.
struct FeedReport {
  Index due = 0;       ///< N(t) at the last call
  Index inserted = 0;  ///< beads placed
  Index backlog = 0;   ///< due but not placed yet (no room at the last call)
  long calls = 0;
};

/// Feeds beads into an engine at a rate (file comment). Engine requirements: time() [s], and those of
/// Inserter (particles(), add_particle or add_particles).
class Feeder {
 public:
  /// @p scene: the engine's scene (the new beads are kept clear of its walls and solids).
  Feeder(geometry::Scene scene, FeedParams p)
      : p_((p.validate(), std::move(p))), inserter_(std::move(scene)), sizes_(derived_seed(p_.seed, 1)) {}

  /// Inserts the beads due by engine.time() (file comment); returns how many were placed now.
  template <class Engine>
  Index feed(Engine& engine) {
    const double t = static_cast<double>(engine.time());
    ++report_.calls;
    if (t < p_.start) return 0;
    const double fed_for = std::min(t, p_.end) - p_.start;
    // + 1e-9: a time a few ulps below k / rate (summed steps) still makes bead k due
    report_.due = static_cast<Index>(std::floor(p_.rate * fed_for + 1e-9));
    const Index want = report_.due - report_.inserted;
    if (want <= 0) return 0;
    while (static_cast<Index>(pending_.size()) < want)
      pending_.push_back(0.5 * std::visit([&](const auto& d) { return d.sample(sizes_); }, p_.diameters));
    InsertParams ip;
    ip.region = p_.region;
    ip.count = want;
    ip.radii.assign(pending_.begin(), pending_.begin() + want);
    ip.type = p_.type;
    ip.velocity = p_.velocity;
    ip.seed = derived_seed(p_.seed, 2 + static_cast<std::uint64_t>(report_.calls));
    ip.clearance = p_.clearance;
    ip.max_attempts = p_.attempts_per_bead * want;
    ip.require_all = false;
    const Index placed = inserter_.insert(engine, ip);
    pending_.erase(pending_.begin(), pending_.begin() + placed);
    report_.inserted += placed;
    report_.backlog = report_.due - report_.inserted;
    return placed;
  }

  [[nodiscard]] const FeedReport& report() const noexcept { return report_; }
  [[nodiscard]] const FeedParams& params() const noexcept { return p_; }
  /// Diameters of the beads fed so far [m], in insertion order (size_stats() summarises them).
  [[nodiscard]] const std::vector<double>& inserted_diameters() const noexcept { return inserter_.inserted_diameters(); }

 private:
  FeedParams p_;
  Inserter inserter_;
  Random sizes_;
  std::vector<double> pending_;  // radii of the next beads [m], drawn in stream order
  FeedReport report_;
};

}  // namespace cfddem::dem

// SPDX-License-Identifier: MIT
/// @file bed_fill.hpp  Filling a bed the way the duct-cavity study did (docs/dem.md, "Filling a
/// bed"): random non-overlapping insertion over a region in up to `rounds` rounds, settling under
/// gravity after each round until the kinetic energy per particle falls below a threshold; then,
/// optionally, a solid that was left out of the fill (the block hanging into the bed) is put in:
/// the particles it overlaps are removed and the rest settle again in the full scene.
///
/// Filling without the late solid and adding it afterwards packs the region under it as densely
/// as the rest; with the solid present from the start, particles reach that region only sideways
/// and it stays loose.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/insert/random_insertion.hpp>
#include <cfddem/geometry/box.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace cfddem::dem {

/// Settling phase: run until KE / N < ke_per_particle, but at least min_time and at most max_time.
struct SettleParams {
  double min_time = 0.08;         ///< [s] (a fall from the channel ceiling into the cavity takes ~0.08 s)
  double max_time = 0.2;          ///< [s]
  double ke_per_particle = 1e-11; ///< [J] (1e-11 J is an rms speed of ~2.4 mm/s for a 1.4 mm glass bead)
  int chunk = 500;                ///< DEM steps between kinetic-energy checks
  void validate(std::string_view owner = "SettleParams") const {
    require_non_negative(owner, "min_time", min_time, "s");
    require_positive(owner, "max_time", max_time, "s");
    require(max_time >= min_time, owner, "max_time must be at least min_time");
    require_positive(owner, "ke_per_particle", ke_per_particle, "J");
    require_in_range(owner, "chunk", chunk, "steps", 1, Bound::closed, 1e9, Bound::closed);
  }
};

struct FillParams {
  InsertParams insert;         ///< region, count, radius or radii, type, seed, clearance (require_all is ignored)
  int rounds = 3;              ///< insertion rounds, >= 1
  SettleParams settle;         ///< after each round
  SettleParams final_settle{0.06, 0.06, 1e-11, 500};  ///< after the late solid was put in
  void validate() const {
    insert.validate();
    require_in_range("FillParams", "rounds", rounds, "", 1, Bound::closed, 1000, Bound::closed);
    settle.validate("FillParams::settle");
    final_settle.validate("FillParams::final_settle");
  }
};

/// What one settling phase did.
struct SettleReport {
  std::string label;
  long long steps = 0;
  double time = 0.0;            ///< simulated [s]
  double kinetic_energy = 0.0;  ///< at its end [J]
  bool settled = false;         ///< the KE criterion was met (false: max_time ran out)
};

struct FillReport {
  std::vector<RoundReport> rounds;
  std::vector<SettleReport> settles;
  Index requested = 0, inserted = 0;
  Index removed_for_solid = 0;   ///< particles the late solid overlapped
  std::vector<double> inserted_diameters;  ///< of every inserted sphere [m] (dem::size_stats summarises them)
  long long steps = 0;           ///< DEM steps over all phases
  double simulated_time = 0.0;   ///< [s], over all phases
};

/// Progress of a fill, passed to the caller's callback after every chunk of steps.
struct FillProgress {
  const std::string& phase;  ///< "round k/R" or "with solid"
  double phase_fraction;     ///< of the phase's max_time [0, 1]
  Index particles;
  double kinetic_energy;     ///< [J]
};

namespace detail {
template <class Engine, class OnProgress>
SettleReport settle(Engine& e, const SettleParams& p, const std::string& label, OnProgress& on) {
  SettleReport r;
  r.label = label;
  const auto max_steps = static_cast<long long>(std::ceil(p.max_time / e.dt()));
  const auto min_steps = static_cast<long long>(std::ceil(p.min_time / e.dt()));
  while (r.steps < max_steps) {
    const int k = static_cast<int>(std::min<long long>(p.chunk, max_steps - r.steps));
    e.step(k);
    r.steps += k;
    r.kinetic_energy = e.kinetic_energy();
    const double n = std::max<double>(1.0, static_cast<double>(e.particle_count()));
    on(FillProgress{label, static_cast<double>(r.steps) / static_cast<double>(max_steps), e.particle_count(),
                    r.kinetic_energy});
    if (r.steps >= min_steps && r.kinetic_energy / n < p.ke_per_particle) {
      r.settled = true;
      break;
    }
  }
  r.time = static_cast<double>(r.steps) * e.dt();
  return r;
}
}  // namespace detail

/// Fills @p fill (an engine over the scene without the late solid) in rounds. With @p late_solid,
/// the particles not overlapping it are then added to @p final (an empty engine over the full
/// scene, with the same materials and step), which settles again; without, @p final is unused.
/// @p on_progress(const FillProgress&) is called after every chunk; @p on_settled(const Engine&,
/// const SettleReport&) after every settling phase (for snapshots). Deterministic for a seed and a
/// thread count.
template <class Engine, class OnProgress, class OnSettled>
FillReport fill_bed(Engine& fill, Engine* final, const std::optional<geometry::Box>& late_solid, const FillParams& p,
                    OnProgress&& on_progress, OnSettled&& on_settled) {
  p.validate();
  require(!late_solid || final != nullptr, "fill_bed", "a late solid needs the engine of the full scene (final)");
  if (late_solid) late_solid->validate("fill_bed: late_solid");
  FillReport rep;
  rep.requested = p.insert.count;
  Inserter inserter(fill.scene());
  auto settle_round = [&](Engine& e, int k) {
    SettleReport s = detail::settle(e, p.settle, "round " + std::to_string(k + 1) + "/" + std::to_string(p.rounds),
                                    on_progress);
    on_settled(static_cast<const Engine&>(e), s);
    rep.settles.push_back(std::move(s));
  };
  rep.rounds = inserter.insert_in_rounds(fill, p.insert, p.rounds, settle_round);
  rep.inserted = inserter.counts().inserted;
  rep.inserted_diameters = inserter.inserted_diameters();
  rep.steps = fill.step_count();
  rep.simulated_time = fill.time();
  if (!late_solid) return rep;

  require(final->particle_count() == 0, "fill_bed", "the engine of the full scene must start empty");
  const auto& ps = fill.particles();
  const geometry::Box& b = *late_solid;
  for (Index i = 0; i < ps.size(); ++i) {
    const Vec3 x = ps.x.col(i);
    if ((b.closest_point(x) - x).squaredNorm() < ps.radius[i] * ps.radius[i]) {
      ++rep.removed_for_solid;
      continue;
    }
    final->add_particle(ps.type[static_cast<std::size_t>(i)], ps.radius[i], x, ps.v.col(i), ps.omega.col(i));
  }
  SettleReport s = detail::settle(*final, p.final_settle, "with solid", on_progress);
  on_settled(static_cast<const Engine&>(*final), s);
  rep.settles.push_back(std::move(s));
  rep.steps += final->step_count();
  rep.simulated_time += final->time();
  return rep;
}

}  // namespace cfddem::dem

// SPDX-License-Identifier: MIT
/// @file state_checks.hpp  The DEM's guards against silent breakdown (docs/stability.md):
///  - check_placement: a bead being added must have a finite state, its centre in the domain box
///    and outside every solid, and overlap no wall and no other bead by more than a stated fraction
///    of the smaller radius (InvalidArgument at the add call, naming the id and the value);
///  - throw_non_finite / check_positions: a non-finite or escaped position during a run
///    (NumericalError naming the step, the time, the particle id and the value);
///  - check_contact_depth: a contact deeper than the breakdown fraction of its depth scale.
/// The engine calls these only where it already touches the data (additions, the displacement
/// scan of the drift, neighbour rebuilds, the overlaps of the force loop), and only on the rare
/// path once a cheap test has failed.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/particle_set.hpp>
#include <cfddem/dem/walls/wall_set.hpp>
#include <cfddem/geometry/scene.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace cfddem::dem {

namespace detail {
using cfddem::detail::format_vec;
inline std::string step_time(std::int64_t step, double time) {
  return "DEM step " + std::to_string(step) + ", t = " + cfddem::detail::format_value(time) + " s";
}
}  // namespace detail

/// Calls f(i, j, delta) for every touching pair (j >= 0, i < j) and every touching wall contact
/// (j = -1, i = the particle) of @p p, delta > 0 the overlap [m]. Uses the neighbour list @p offsets
/// / @p neighbors when @p list_fresh, else all pairs (O(N^2): diagnostics and error paths only).
template <class Fn>
void for_each_touching(const ParticleSet& p, const WallSet& walls, bool list_fresh, const std::vector<Index>& offsets,
                       const std::vector<Index>& neighbors, Fn&& f) {
  const Index n = p.size();
  auto pair = [&](Index i, Index j) {
    const double delta = p.radius[i] + p.radius[j] - (p.x.col(i) - p.x.col(j)).norm();
    if (delta > 0.0) f(i, j, delta);
  };
  if (list_fresh) {
    for (Index i = 0; i < n; ++i)
      for (Index k = offsets[static_cast<std::size_t>(i)]; k < offsets[static_cast<std::size_t>(i) + 1]; ++k)
        pair(i, neighbors[static_cast<std::size_t>(k)]);
  } else {
    for (Index i = 0; i < n; ++i)
      for (Index j = i + 1; j < n; ++j) pair(i, j);
  }
  for (Index i = 0; i < n; ++i)
    for (int w = 0; w < walls.size(); ++w) {
      const double delta = p.radius[i] - walls.gap(w, p.x.col(i));
      if (delta > 0.0) f(i, Index{-1}, delta);
    }
}

/// Refuses new beads that would start the run broken (InvalidArgument naming the new bead's id,
/// the value and the bound): a non-finite position, velocity or spin; a centre outside the domain
/// box @p scene.domain or inside a solid (behind a wall plane or in a solid box); an overlap with a
/// wall or with another bead (existing in @p p or new) above @p max_overlap_fraction of the smaller
/// radius (the overlap delta = r_i + r_j - |x_i - x_j|, resp. r - gap for a wall). A few new beads
/// are compared with every existing one, a batch through a hash grid of cell 2 r_max (O(N)).
/// @p first_id is the id the first new bead will get; @p v and @p omega may be empty.
inline void check_placement(const geometry::Scene& scene, const WallSet& walls, const ParticleSet& p,
                            const ScalarField& r, const Vec3Field& x, const Vec3Field& v, const Vec3Field& omega,
                            double max_overlap_fraction, std::int64_t first_id, std::string_view who) {
  const Index k = r.size();
  auto refuse = [&](Index q, const std::string& what) {
    throw InvalidArgument(std::string(who) + ": new particle " + std::to_string(first_id + q) + " at x = " +
                          detail::format_vec(x.col(q)) + " m (radius " + cfddem::detail::format_value(r[q]) +
                          " m) " + what);
  };
  const std::string allowed =
      ", above EngineParams::max_placement_overlap = " + cfddem::detail::format_value(max_overlap_fraction);
  for (Index q = 0; q < k; ++q) {
    if (!x.col(q).allFinite()) refuse(q, "has a non-finite position");
    if (v.cols() > 0 && !v.col(q).allFinite())
      refuse(q, "has a non-finite velocity " + detail::format_vec(v.col(q)) + " m/s");
    if (omega.cols() > 0 && !omega.col(q).allFinite())
      refuse(q, "has a non-finite angular velocity " + detail::format_vec(omega.col(q)) + " rad/s");
    if (!scene.domain.contains(x.col(q)))
      refuse(q, "lies outside the domain box " + detail::format_vec(scene.domain.lo) + " to " +
                    detail::format_vec(scene.domain.hi) + " m");
    for (int w = 0; w < walls.size(); ++w) {
      const double gap = walls.gap(w, x.col(q));
      if (gap < 0.0)
        refuse(q, "has its centre inside a solid (wall " + std::to_string(w) + ", centre " +
                      cfddem::detail::format_value(-gap) + " m behind its surface)");
      const double frac = (r[q] - gap) / r[q];
      if (frac > max_overlap_fraction)
        refuse(q, "overlaps wall " + std::to_string(w) + " by " + cfddem::detail::format_value(frac) +
                      " of its radius" + allowed);
    }
  }
  // Pairs. Up to 8 new beads: a plain loop over the existing ones (O(k N); add_particle called N
  // times costs N^2 / 2 distance tests, about 0.1 s for 7,000 beads, and no allocation). A larger
  // batch: a hash grid of cell 2 r_max over old and new beads (O(N + k)).
  const Index n_old = p.size();
  // New bead q against bead a (a < n_old: existing index a, else new bead a - n_old).
  auto overlap_with = [&](Index q, Index a) {
    const Vec3 xb = a < n_old ? Vec3(p.x.col(a)) : Vec3(x.col(a - n_old));
    const double rb = a < n_old ? p.radius[a] : r[a - n_old];
    const double delta = r[q] + rb - (Vec3(x.col(q)) - xb).norm();
    const double rmin = std::min(r[q], rb);
    if (!(delta > max_overlap_fraction * rmin)) return;
    const std::string other = a < n_old ? "particle " + std::to_string(p.id[static_cast<std::size_t>(a)])
                                        : "new particle " + std::to_string(first_id + (a - n_old));
    refuse(q, "overlaps " + other + " at " + detail::format_vec(xb) + " m by " +
                  cfddem::detail::format_value(delta / rmin) + " of the smaller radius" + allowed);
  };
  if (k <= 8) {
    for (Index q = 0; q < k; ++q) {
      const double* xq = x.data() + 3 * q;
      const double rq = r[q];
      for (Index b = 0; b < n_old; ++b) {  // cheap test first (the message only on failure)
        const double dx = xq[0] - p.x(0, b), dy = xq[1] - p.x(1, b), dz = xq[2] - p.x(2, b);
        const double lim = rq + p.radius[b] - max_overlap_fraction * std::min(rq, p.radius[b]);
        if (dx * dx + dy * dy + dz * dz < lim * lim) overlap_with(q, b);
      }
      for (Index b = 0; b < q; ++b) overlap_with(q, n_old + b);
    }
    return;
  }
  double r_max = r.maxCoeff();
  if (n_old > 0) r_max = std::max(r_max, p.radius.maxCoeff());
  const double h = 2.0 * r_max;
  auto pos = [&](Index a) -> Vec3 { return a < n_old ? Vec3(p.x.col(a)) : Vec3(x.col(a - n_old)); };
  auto key = [&](std::int64_t i, std::int64_t j, std::int64_t l) {
    return (i * 73856093) ^ (j * 19349663) ^ (l * 83492791);  // spatial hash (Teschner et al. 2003)
  };
  auto cell = [&](const Vec3& c, int a) { return static_cast<std::int64_t>(std::floor(c[a] / h)); };
  std::unordered_map<std::int64_t, std::vector<Index>> grid;
  grid.reserve(static_cast<std::size_t>(n_old + k));
  for (Index a = 0; a < n_old + k; ++a) {
    const Vec3 c = pos(a);
    // (an existing bead outside the box is the run's error, reported by the next rebuild; skipping
    // it keeps the cell casts below in range)
    if (!scene.domain.contains(c)) continue;
    grid[key(cell(c, 0), cell(c, 1), cell(c, 2))].push_back(a);
  }
  for (Index q = 0; q < k; ++q) {
    const Index a = n_old + q;
    const Vec3 c = pos(a);
    const std::int64_t ci = cell(c, 0), cj = cell(c, 1), cl = cell(c, 2);
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj)
        for (std::int64_t dl = -1; dl <= 1; ++dl) {
          const auto it = grid.find(key(ci + di, cj + dj, cl + dl));
          if (it == grid.end()) continue;
          for (const Index b : it->second)
            if (b < a) overlap_with(q, b);
        }
  }
}

/// A non-finite position found by the drift's displacement scan or a rebuild: NumericalError naming
/// the first particle with a non-finite position, velocity or force.
[[noreturn]] inline void throw_non_finite(const ParticleSet& p, std::int64_t step, double time) {
  for (Index i = 0; i < p.size(); ++i) {
    const bool bad_x = !p.x.col(i).allFinite(), bad_v = !p.v.col(i).allFinite();
    if (!bad_x && !bad_v && p.force.col(i).allFinite()) continue;
    throw NumericalError(detail::step_time(step, time) + ": particle " + std::to_string(p.id[static_cast<std::size_t>(i)]) +
                         " has a non-finite state: x = " + detail::format_vec(p.x.col(i)) + " m, v = " +
                         detail::format_vec(p.v.col(i)) + " m/s, force = " + detail::format_vec(p.force.col(i)) +
                         " N (a non-finite coupling force, or an unstable step; see docs/stability.md)");
  }
  throw NumericalError(detail::step_time(step, time) + ": a non-finite displacement was found, but no particle state "
                       "is non-finite now");
}

/// At a neighbour rebuild (an O(N) pass over positions the rebuild reads anyway): every position is
/// finite and inside the domain box (beads leave only through outlets, deleted before the rebuild).
/// Throws NumericalError naming the particle otherwise.
inline void check_positions(const ParticleSet& p, const geometry::Box& domain, std::int64_t step, double time) {
  bool ok = true;
  for (Index i = 0; i < p.size(); ++i) ok &= domain.contains(p.x.col(i));  // false for NaN
  if (ok) return;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.x.col(i).allFinite()) throw_non_finite(p, step, time);
    if (!domain.contains(p.x.col(i)))
      throw NumericalError(detail::step_time(step, time) + ": particle " +
                           std::to_string(p.id[static_cast<std::size_t>(i)]) + " left the domain box through a wall: x = " +
                           detail::format_vec(p.x.col(i)) + " m, v = " + detail::format_vec(p.v.col(i)) +
                           " m/s (the DEM step is too large for its speed, or it was pushed out of a solid)");
  }
}

/// The depth scale of a contact: 2 R* = 2 r_i r_j / (r_i + r_j) for a pair (r for equal beads,
/// between the smaller radius and twice it otherwise; the force loop has R* at hand), r for a wall.
[[nodiscard]] inline double contact_depth_scale(double ri, double rj) noexcept { return 2.0 * ri * rj / (ri + rj); }

/// The exact depth test, run when the force loop's largest overlap exceeds the bound for the
/// smallest radius: a contact with overlap delta above @p max_fraction of its depth scale
/// (contact_depth_scale) is a breakdown: NumericalError naming the deepest contact's particles (or
/// wall), the step, the time and the overlap fraction.
inline void check_contact_depth(const ParticleSet& p, const WallSet& walls, bool list_fresh,
                                const std::vector<Index>& offsets, const std::vector<Index>& neighbors,
                                double max_fraction, std::int64_t step, double time) {
  double worst = -1.0, worst_delta = 0.0;
  Index wi = -1, wj = -1;
  for_each_touching(p, walls, list_fresh, offsets, neighbors, [&](Index i, Index j, double delta) {
    const double scale = j >= 0 ? contact_depth_scale(p.radius[i], p.radius[j]) : p.radius[i];
    if (delta / scale > worst) {
      worst = delta / scale;
      worst_delta = delta;
      wi = i;
      wj = j;
    }
  });
  if (worst <= max_fraction) return;
  const std::string a = wi >= 0 ? std::to_string(p.id[static_cast<std::size_t>(wi)]) : "?";
  const std::string b = wj >= 0 ? "particle " + std::to_string(p.id[static_cast<std::size_t>(wj)]) : "a wall";
  throw NumericalError(detail::step_time(step, time) + ": the contact of particle " + a + " with " + b +
                       " overlaps by " + cfddem::detail::format_value(worst_delta) + " m = " +
                       cfddem::detail::format_value(worst) + (wj >= 0 ? " of 2 r_i r_j / (r_i + r_j)" : " of its radius") +
                       ", above the breakdown bound " +
                       "EngineParams::max_contact_overlap = " + cfddem::detail::format_value(max_fraction) +
                       " (the DEM step is too large for the impact speed, or the contact is too soft)");
}

}  // namespace cfddem::dem

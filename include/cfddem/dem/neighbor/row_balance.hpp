// SPDX-License-Identifier: MIT
/// @file row_balance.hpp  The engine's split of the contact rows among threads by estimated work.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/dem/neighbor/verlet_list.hpp>
#include <cfddem/dem/neighbor/wall_list.hpp>
#include <cfddem/dem/particle_set.hpp>
#include <cfddem/dem/walls/wall_set.hpp>

#include <cstddef>
#include <vector>

namespace cfddem::dem {

/// Splits the contact rows of @p p into @p nt contiguous runs of about equal estimated work:
/// split[t] .. split[t + 1] for thread t (split has nt + 1 entries, the last is the count). Per row
/// the estimate is 1 + listed pairs + 10 x touching pairs + 10 x touching walls: from the profile of
/// the settled cavity bed, a listed pair costs about 0.026 and a touching pair or wall contact
/// about 0.25 in the same units (compaction vs kernel). Touching is judged at the last rebuild's
/// positions; the split changes only at rebuilds, so it is deterministic for a thread count. With
/// stale lists (@p list_valid false or sizes that differ) the split is uniform until the next
/// rebuild (a stale list makes the next step rebuild first). @p cost is scratch.
inline void balance_rows(const ParticleSet& p, const VerletList& list, const WallList& wall_list, const WallSet& walls,
                         bool list_valid, int nt, std::vector<double>& cost, std::vector<Index>& split) {
  const Index n = p.size();
  split.assign(static_cast<std::size_t>(nt) + 1, n);
  for (int t = 0; t < nt; ++t) split[static_cast<std::size_t>(t)] = n * t / nt;
  const auto& off = list.offsets();
  const auto& woff = wall_list.offsets();
  if (nt == 1 || !list_valid || static_cast<Index>(off.size()) != n + 1 || static_cast<Index>(woff.size()) != n + 1)
    return;
  const auto& nb = list.neighbors();
  const auto& wl = wall_list.walls();
  cost.resize(static_cast<std::size_t>(n) + 1);
  cost[0] = 0.0;
  for (Index i = 0; i < n; ++i) {
    const Vec3 xi = p.x.col(i);
    double c = 1.0;
    for (Index k = off[static_cast<std::size_t>(i)]; k < off[static_cast<std::size_t>(i) + 1]; ++k) {
      const Index j = nb[static_cast<std::size_t>(k)];
      const double rr = p.radius[i] + p.radius[j];
      c += (xi - p.x.col(j)).squaredNorm() < rr * rr ? 11.0 : 1.0;
    }
    for (Index k = woff[static_cast<std::size_t>(i)]; k < woff[static_cast<std::size_t>(i) + 1]; ++k)
      if (walls.gap(wl[static_cast<std::size_t>(k)], xi) < p.radius[i]) c += 10.0;
    cost[static_cast<std::size_t>(i) + 1] = cost[static_cast<std::size_t>(i)] + c;
  }
  Index i = 0;
  for (int t = 1; t < nt; ++t) {
    const double target = cost[static_cast<std::size_t>(n)] * t / nt;
    while (i < n && cost[static_cast<std::size_t>(i)] < target) ++i;
    split[static_cast<std::size_t>(t)] = i;
  }
}

}  // namespace cfddem::dem

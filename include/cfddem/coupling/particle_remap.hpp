// SPDX-License-Identifier: MIT
/// @file particle_remap.hpp  Following per-particle state across a DEM's index changes by stable ids.
///
/// A DEM engine may change particle indices between coupling steps (cell-order reordering, removal
/// at an outlet, insertion). State the coupler keeps per particle from one coupling step to the next
/// (Basset history, correction memory, previous velocity) must move with the particle. IdTracker
/// compares the ids of this step with those of the last and, when they differ, gives for every new
/// index the old index of the same particle (-1 for a particle that is new); cfddem::remap_blocks
/// (core/remap_blocks.hpp) moves a flat per-particle array accordingly. Both allocate only when the ids changed.
#pragma once

#include <cfddem/core/remap_blocks.hpp>
#include <cfddem/core/types.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace cfddem::coupling {

/// Remembers the ids of the last call and maps the indices of the next one onto them.
class IdTracker {
 public:
  /// Takes the ids of the current particles (index order). Returns true when the particle at some
  /// index is not the one that was there at the last call (then old_index_of_new() is valid), false
  /// when nothing changed. The first call maps every particle to -1 (no state yet).
  bool update(std::span<const std::int64_t> ids) {
    if (initialised_ && std::equal(ids.begin(), ids.end(), last_.begin(), last_.end())) return false;
    std::int64_t top = -1;
    for (const std::int64_t id : last_) top = std::max(top, id);
    slot_.assign(static_cast<std::size_t>(top + 1), -1);
    for (std::size_t i = 0; i < last_.size(); ++i) slot_[static_cast<std::size_t>(last_[i])] = static_cast<Index>(i);
    old_.resize(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const std::int64_t id = ids[i];
      old_[i] = (id >= 0 && id <= top) ? slot_[static_cast<std::size_t>(id)] : Index{-1};
    }
    last_.assign(ids.begin(), ids.end());
    initialised_ = true;
    return true;
  }
  /// For each current index, the index the same particle had at the previous update(), or -1.
  [[nodiscard]] std::span<const Index> old_index_of_new() const noexcept { return old_; }
  /// Whether update() was called, and the ids it saw last (what a checkpoint keeps).
  [[nodiscard]] bool initialised() const noexcept { return initialised_; }
  [[nodiscard]] const std::vector<std::int64_t>& last() const noexcept { return last_; }
  /// Restores the state of initialised() and last() (checkpoint load).
  void restore(bool initialised, std::vector<std::int64_t> last) {
    initialised_ = initialised;
    last_ = std::move(last);
  }

 private:
  bool initialised_ = false;
  std::vector<std::int64_t> last_;
  std::vector<Index> slot_, old_;
};

}  // namespace cfddem::coupling

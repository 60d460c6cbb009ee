// SPDX-License-Identifier: MIT
/// @file wall_list.hpp  Per-particle list of candidate walls (CSR), built with the Verlet list, so the
/// wall loop visits only walls within r + skin and a WallHistory can key its slots by (id, wall).
///
/// The walls themselves stay with the engine: build() takes a callable gap(wall, p) that returns
/// the distance [m] from point p to wall number @c wall (negative when p is behind or inside it).
/// Rebuild it whenever the Verlet list is rebuilt (the same skin / 2 displacement rule holds: a
/// wall within r of a particle after the build was within r + skin / 2 at build time).
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/neighbor/verlet_list.hpp>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace cfddem::dem {

class WallList {
 public:
  /// Lists, for each particle i, the walls w in [0, n_walls) with gap(w, x_i) < r_i + skin, in
  /// increasing w. Deterministic; serial (O(N * n_walls), cheap next to the pair build).
  template <class GapFn>
  void build(const Vec3Field& x, const ScalarField& radius, std::span<const std::int64_t> id, int n_walls,
             double skin, GapFn&& gap) {
    const Index n = x.cols();
    require(radius.size() == n && static_cast<Index>(id.size()) == n, "WallList::build",
            "x, radius and id must have the same length");
    require_non_negative("WallList::build", "skin", skin, "m");
    offsets_.resize(static_cast<std::size_t>(n) + 1);
    offsets_[0] = 0;
    walls_.clear();
    keys_.clear();
    for (Index i = 0; i < n; ++i) {
      const Vec3 p = x.col(i);
      const double cut = radius[i] + skin;
      for (int w = 0; w < n_walls; ++w) {
        if (gap(w, p) < cut) {
          walls_.push_back(w);
          keys_.push_back(ContactKey{id[static_cast<std::size_t>(i)], w});
        }
      }
      offsets_[static_cast<std::size_t>(i) + 1] = static_cast<Index>(walls_.size());
    }
    detail::sort_slots_by_key(keys_, sorted_slots_, sort_scratch_);
    ++build_count_;
  }

  /// CSR row offsets, size n + 1: particle i's candidate walls are walls()[offsets()[i] .. offsets()[i+1]).
  [[nodiscard]] const std::vector<Index>& offsets() const noexcept { return offsets_; }
  /// Wall indices; position k is the contact's WallHistory slot.
  [[nodiscard]] const std::vector<int>& walls() const noexcept { return walls_; }
  [[nodiscard]] Index num_contacts() const noexcept { return static_cast<Index>(walls_.size()); }
  /// Key of slot k: (particle id, wall index).
  [[nodiscard]] const std::vector<ContactKey>& keys() const noexcept { return keys_; }
  [[nodiscard]] const std::vector<Index>& sorted_slots() const noexcept { return sorted_slots_; }
  [[nodiscard]] std::uint64_t build_count() const noexcept { return build_count_; }

 private:
  std::uint64_t build_count_ = 0;
  std::vector<Index> offsets_, sorted_slots_;
  std::vector<int> walls_;
  std::vector<ContactKey> keys_;
  detail::SortScratch sort_scratch_;
};

}  // namespace cfddem::dem

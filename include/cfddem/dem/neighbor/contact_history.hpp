// SPDX-License-Identifier: MIT
/// @file contact_history.hpp  Per-contact history store (tangential spring xi, EPSD rolling torque M,
/// ...): one slot per listed contact, carried across list rebuilds and particle reordering by the
/// contact's key (pair of ids, or particle id and wall index).
///
/// The store is indexed by the list's slot k in the hot loop (no lookup per step). At a rebuild,
/// update(list) moves every value to the new slot of the same key with one sorted merge (O(P), no
/// hashing, no allocation once capacities have grown); keys new to the list start at the zero value.
/// A contact law resets the value to zero itself when the contact opens (as LIGGGHTS does).
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/dem/neighbor/verlet_list.hpp>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace cfddem::dem {

/// The zero of a history type: H::Zero() for Eigen vectors, H{} otherwise.
template <class H>
[[nodiscard]] H history_zero() {
  if constexpr (requires { H::Zero(); })
    return H::Zero();
  else
    return H{};
}

/// History store over any contact list that provides keys(), sorted_slots() and build_count()
/// (VerletList, WallList). @tparam H the per-contact value (copyable).
template <class H>
class ContactHistory {
 public:
  ContactHistory() : ContactHistory(history_zero<H>()) {}
  /// @p zero is the value of a new contact (pass it for aggregates whose H{} is not zero).
  explicit ContactHistory(H zero) : zero_(std::move(zero)) {}

  /// Re-keys the store to @p list after its build(): same key -> same value, new keys -> zero,
  /// keys no longer listed are dropped. Call once after every build (also after reordering).
  template <class List>
  void update(const List& list) {
    const auto& keys = list.keys();
    const auto& sorted = list.sorted_slots();
    const std::size_t np = keys.size();
    next_.assign(np, zero_);
    std::size_t o = 0;
    for (std::size_t s = 0; s < np; ++s) {
      const auto slot = static_cast<std::size_t>(sorted[s]);
      const ContactKey& k = keys[slot];
      while (o < old_keys_.size() && old_keys_[o] < k) ++o;
      if (o < old_keys_.size() && old_keys_[o] == k) next_[slot] = values_[static_cast<std::size_t>(old_slots_[o])];
    }
    values_.swap(next_);
    old_keys_.resize(np);
    old_slots_.resize(np);
    for (std::size_t s = 0; s < np; ++s) {
      old_slots_[s] = sorted[s];
      old_keys_[s] = keys[static_cast<std::size_t>(sorted[s])];
    }
    build_seen_ = list.build_count();
  }

  /// Whether update() has seen the list's latest build.
  template <class List>
  [[nodiscard]] bool up_to_date(const List& list) const noexcept {
    return build_seen_ == list.build_count() && values_.size() == list.keys().size();
  }

  [[nodiscard]] H& operator[](Index slot) noexcept {
    CFDDEM_ASSERT(slot >= 0 && static_cast<std::size_t>(slot) < values_.size());
    return values_[static_cast<std::size_t>(slot)];
  }
  [[nodiscard]] const H& operator[](Index slot) const noexcept {
    CFDDEM_ASSERT(slot >= 0 && static_cast<std::size_t>(slot) < values_.size());
    return values_[static_cast<std::size_t>(slot)];
  }
  [[nodiscard]] Index size() const noexcept { return static_cast<Index>(values_.size()); }
  [[nodiscard]] const H& zero() const noexcept { return zero_; }
  /// Sets every slot to zero (for example at a restart without history).
  void clear_values() { std::fill(values_.begin(), values_.end(), zero_); }

 private:
  H zero_;
  std::uint64_t build_seen_ = 0;
  std::vector<H> values_, next_;
  std::vector<ContactKey> old_keys_;
  std::vector<Index> old_slots_;
};

/// History of particle pairs, slot k = VerletList slot k, keyed by (smaller id, larger id).
template <class H>
using PairHistory = ContactHistory<H>;
/// History of particle-wall contacts, slot k = WallList slot k, keyed by (particle id, wall index).
template <class H>
using WallHistory = ContactHistory<H>;

}  // namespace cfddem::dem

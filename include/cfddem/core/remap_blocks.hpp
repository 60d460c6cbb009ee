// SPDX-License-Identifier: MIT
/// @file remap_blocks.hpp  Moving flat per-entity arrays (a fixed block of values per entity) to new
/// indices, e.g. per-particle state after a DEM reordered or removed particles.
#pragma once

#include <cfddem/core/types.hpp>

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace cfddem {

/// Moves a flat array of `block` values per particle to the new indices: block i of the result is
/// old block old_index_of_new[i], or `fill` where that is -1. Precondition: every old index
/// o >= 0 has its block in v. Allocates the result.
template <class T>
void remap_blocks(std::vector<T>& v, std::size_t block, std::span<const Index> old_index_of_new, const T& fill) {
  std::vector<T> out(old_index_of_new.size() * block, fill);
  for (std::size_t i = 0; i < old_index_of_new.size(); ++i) {
    const Index o = old_index_of_new[i];
    if (o < 0) continue;
    std::copy_n(v.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(o) * block), block,
                out.begin() + static_cast<std::ptrdiff_t>(i * block));
  }
  v = std::move(out);
}

}  // namespace cfddem

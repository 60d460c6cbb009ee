// SPDX-License-Identifier: MIT
/// @file lane_scratch.hpp  The per-thread scratch of the engine's lane (AVX2) contact path.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/dem/contact/pair_lanes.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace cfddem::dem::contact {

/// The compacted touching pairs of a run of rows and the kernel's per-pair outputs, plus the
/// touching wall contacts of a run of rows (capacity: the whole wall list). @p History is the
/// contact law's tangential history.
template <class History>
struct LaneScratch {
  std::vector<Index> i, j, k;
  std::vector<const PairCoefficients*> c;
  std::vector<History*> xi;
  std::vector<double> out;
  std::size_t stride = 0;
  std::vector<Index> wi;
  std::vector<double> wn, wd, wout;  // normals (x block, y block, z block), overlaps, outputs
  std::vector<const PairCoefficients*> wc;
  std::vector<History*> wxi;
  std::size_t wstride = 0;

  /// Grows the pair arrays to @p cap pairs (a multiple of 4) and the wall arrays to @p wcap
  /// contacts (rounded up to a multiple of 4, at least 4); never shrinks.
  void reserve(std::size_t cap, std::size_t wcap) {
    if (stride < cap) {
      for (auto* v : {&i, &j, &k}) v->resize(cap);
      c.resize(cap);
      xi.resize(cap);
      out.resize(out_components * cap);
      stride = cap;
    }
    wcap = (wcap + 3) / 4 * 4;
    if (wstride >= wcap && wstride > 0) return;
    const std::size_t w = std::max<std::size_t>(wcap, 4);
    wi.resize(w);
    wn.resize(3 * w);
    wd.resize(w);
    wc.resize(w);
    wxi.resize(w);
    wout.resize(out_components * w);
    wstride = w;
  }
};

}  // namespace cfddem::dem::contact

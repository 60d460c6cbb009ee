// SPDX-License-Identifier: MIT
/// @file validity_counts.hpp  Counts, per force model of a ForceSet, of the evaluations that fell
/// outside the model's stated validity range (models/validity.hpp): clamped inputs and
/// extrapolations. The coupler records one flag byte per particle and model in its parallel force
/// loop (no shared counter, no atomics) and tallies them in a serial pass once per coupling step;
/// Coupler::validity() and CouplingBalance report them (docs/stability.md "Counts").
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/coupling/fluid_sampling.hpp>
#include <cfddem/coupling/force_set.hpp>
#include <cfddem/models/validity.hpp>
#include <cfddem/models/void_fraction/cell_weights.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

namespace cfddem::coupling {

/// One model's counts, summed over the coupling steps so far (each coupled particle counts once per
/// coupling step).
struct ModelValidity {
  std::string_view name;        ///< the model's name
  bool stated = false;          ///< the model states a range (has validity()); otherwise nothing is counted
  long long evaluations = 0;    ///< evaluations checked (coupled particles x coupling steps)
  long long clamped = 0;        ///< ... with an input clamped to the model's bounds
  long long extrapolated = 0;   ///< ... evaluated as written outside the fitted range
};

namespace detail {
template <class M>
[[nodiscard]] unsigned validity_of(const M& m, const force::ForceInput& in) noexcept {
  if constexpr (drag::DragLaw<M> && models::HasValidity<M, drag::DragInput>)
    return m.validity(drag_input(in));
  else if constexpr (models::HasValidity<M, force::ForceInput>)
    return m.validity(in);
  else
    return models::within_range;
}
template <class M>
inline constexpr bool states_validity_v =
    models::HasValidity<M, drag::DragInput> || models::HasValidity<M, force::ForceInput>;
}  // namespace detail

template <class Forces>
class ValidityCounts;

/// The counters of a ForceSet<Ms...>.
template <class... Ms>
class ValidityCounts<ForceSet<Ms...>> {
 public:
  static constexpr std::size_t model_count = sizeof...(Ms);
  static constexpr bool any_stated = (detail::states_validity_v<Ms> || ... || false);

  ValidityCounts() {
    std::size_t i = 0;
    ((counts_[i].name = Ms::name, counts_[i].stated = detail::states_validity_v<Ms>, ++i), ...);
  }

  /// Sizes the per-particle flags for @p n particles (allocates only when n grows).
  void resize(Index n) {
    if constexpr (any_stated)
      if (flags_.size() < static_cast<std::size_t>(n) * model_count) flags_.resize(static_cast<std::size_t>(n) * model_count);
  }
  /// Records particle @p p's flags for every model (thread-safe for distinct p); @p in: one
  /// force::ForceInput for all models, or the per-model inputs (fluid_sampling.hpp).
  template <class In>
  void record(const ForceSet<Ms...>& fs, Index p, const In& in) noexcept {
    if constexpr (any_stated) {
      std::uint8_t* f = flags_.data() + static_cast<std::size_t>(p) * model_count;
      [&]<std::size_t... I>(std::index_sequence<I...>) {
        ((f[I] = static_cast<std::uint8_t>(detail::validity_of(fs.template get<I>(), detail::input_of<Ms>(in)))), ...);
      }(std::index_sequence_for<Ms...>{});
    } else {
      (void)fs, (void)p, (void)in;
    }
  }
  /// Adds the flags of the coupled particles of this coupling step; returns {clamped, extrapolated}
  /// evaluations of this step (all models).
  std::pair<Index, Index> tally(const void_fraction::CellWeights& w) {
    Index c = 0, e = 0;
    if constexpr (any_stated) {
      for (Index p = 0; p < w.size(); ++p) {
        if (!w.coupled(p)) continue;
        const std::uint8_t* f = flags_.data() + static_cast<std::size_t>(p) * model_count;
        for (std::size_t m = 0; m < model_count; ++m) {
          if (!counts_[m].stated) continue;
          ++counts_[m].evaluations;
          const bool cl = (f[m] & models::clamped) != 0, ex = (f[m] & models::extrapolated) != 0;
          counts_[m].clamped += cl;
          counts_[m].extrapolated += ex;
          c += cl;
          e += ex;
        }
      }
    } else {
      (void)w;
    }
    return {c, e};
  }
  [[nodiscard]] const std::array<ModelValidity, model_count>& counts() const noexcept { return counts_; }
  /// A table: model, evaluations, clamped, extrapolated (percentages of the evaluations).
  [[nodiscard]] std::string report() const {
    std::string s = "model                  evaluations      clamped   extrapolated\n";
    char line[160];
    for (const ModelValidity& m : counts_) {
      if (!m.stated) {
        std::snprintf(line, sizeof line, "%-22.*s (no stated range)\n", static_cast<int>(m.name.size()), m.name.data());
      } else {
        const double n = m.evaluations > 0 ? static_cast<double>(m.evaluations) : 1.0;
        std::snprintf(line, sizeof line, "%-22.*s %11lld %8lld (%4.1f%%) %8lld (%4.1f%%)\n",
                      static_cast<int>(m.name.size()), m.name.data(), m.evaluations, m.clamped,
                      100.0 * static_cast<double>(m.clamped) / n, m.extrapolated,
                      100.0 * static_cast<double>(m.extrapolated) / n);
      }
      s += line;
    }
    return s;
  }

 private:
  std::array<ModelValidity, model_count> counts_{};
  std::vector<std::uint8_t> flags_;
};

}  // namespace cfddem::coupling

// SPDX-License-Identifier: MIT
/// @file sum.hpp  drag::Sum<Laws...>: the sum of the coefficients of several drag laws, the one way to
/// put more than one drag law into a ForceSet.
#pragma once

#include <cfddem/models/drag/concepts.hpp>

#include <cstddef>
#include <string_view>
#include <tuple>

namespace cfddem::drag {

/// beta = sum_k beta_k of the listed laws [kg/s]. Each drag law of the library already gives the whole
/// drag of a particle, so a ForceSet refuses two of them side by side (2.67x the drag of one went
/// unnoticed in a user's first program); Sum states that the sum is meant: a law split into parts
/// (a Stokes part plus an inertial correction written as its own law), or a deliberate
/// superposition. Each law keeps its own parameters.
template <DragLaw... Laws>
  requires(sizeof...(Laws) >= 2)
class Sum {
 public:
  static constexpr std::string_view name = "sum";
  Sum() = default;
  explicit Sum(const Laws&... laws) : laws_(laws...) {}
  [[nodiscard]] double beta(const DragInput& in) const noexcept {
    return std::apply([&](const auto&... law) { return (0.0 + ... + static_cast<double>(law.beta(in))); }, laws_);
  }
  /// The I-th law.
  template <std::size_t I>
  [[nodiscard]] const auto& get() const noexcept { return std::get<I>(laws_); }

 private:
  std::tuple<Laws...> laws_;
};

namespace detail {
static_assert(DragLaw<Sum<DragPlaceholder, DragPlaceholder>>);
}  // namespace detail

}  // namespace cfddem::drag

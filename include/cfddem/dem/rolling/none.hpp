// SPDX-License-Identifier: MIT
/// @file none.hpp  No rolling resistance. The engine tests `enabled` with if constexpr, so this
/// policy removes the rolling code and its inputs entirely (no storage, no branch).
#pragma once

#include <cfddem/dem/rolling/rolling_input.hpp>

#include <string_view>

namespace cfddem::dem::rolling {

struct None {
  static constexpr std::string_view name = "none";
  static constexpr bool enabled = false;
  using History = NoHistory;
  struct Params {
    void validate() const {}
  };
  None() : None(Params{}) {}
  explicit None(const Params&) {}
  /// Never called by the engine (enabled == false); zero torque for completeness.
  template <bool Wall>
  [[nodiscard]] V3 torque(const RollingInput&, History&) const noexcept {
    return V3{};
  }
};

}  // namespace cfddem::dem::rolling

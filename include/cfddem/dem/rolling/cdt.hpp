// SPDX-License-Identifier: MIT
/// @file cdt.hpp  Constant directional torque rolling resistance (LIGGGHTS `rolling_friction cdt`,
/// docs/dem.md "Rolling resistance"): T_r = mu_r (k_n delta) R* omega_rel/|omega_rel|, twisting part
/// removed, -T_r on i and +T_r on j. The lever is R* for every contact, R* = r_i r_j / (r_i + r_j)
/// between particles and R* = r_i at a wall (the wall as a sphere of infinite radius), as LIGGGHTS 3.8
/// does; so a wall resists twice as hard as an equal sphere for the same mu_r. (An earlier version
/// used c_i = r_i - delta/2 at walls only: inconsistent with R* between particles, and not LIGGGHTS.)
/// Uses the elastic normal force only. No stick state: at rest the torque flips sign with omega at
/// full magnitude (a resting sphere chatters, as in LIGGGHTS).
#pragma once

#include <cfddem/dem/rolling/rolling_input.hpp>

#include <cmath>
#include <string_view>

namespace cfddem::dem::rolling {

struct Cdt {
  static constexpr std::string_view name = "cdt";
  static constexpr bool enabled = true;
  using History = NoHistory;
  struct Params {
    void validate() const {}
  };
  Cdt() : Cdt(Params{}) {}
  explicit Cdt(const Params&) {}

  /// Torque T_r: applied as -T_r on i and +T_r on j [N m].
  template <bool Wall>
  [[nodiscard]] CFDDEM_DEM_INLINE V3 torque(const RollingInput& in, History&) const noexcept {
    const double w2 = norm2(in.omega_rel);
    if (!(w2 > 0.0)) return V3{};
    V3 t = (in.mu_r * in.k_n * in.delta * in.r_eff / std::sqrt(w2)) * in.omega_rel;
    t -= dot(t, in.n) * in.n;
    return t;
  }
};

}  // namespace cfddem::dem::rolling

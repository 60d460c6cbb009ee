// SPDX-License-Identifier: MIT
/// @file cdt.hpp  Constant directional torque rolling resistance (LIGGGHTS `rolling_friction cdt`,
/// MODEL.md section 11): T_r = mu_r (k_n delta) L omega_rel/|omega_rel|, twisting part removed,
/// -T_r on i and +T_r on j, with lever L = R* between particles and L = c_i = r_i - delta/2 at a
/// wall (so a wall resists about twice as hard as a particle of the same size for the same mu_r).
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
    const double lever = Wall ? in.c_i : in.r_eff;
    V3 t = (in.mu_r * in.k_n * in.delta * lever / std::sqrt(w2)) * in.omega_rel;
    t -= dot(t, in.n) * in.n;
    return t;
  }
};

}  // namespace cfddem::dem::rolling

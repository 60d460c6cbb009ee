// SPDX-License-Identifier: MIT
/// @file epsd.hpp  Elastic-plastic spring-dashpot rolling resistance (LIGGGHTS `rolling_friction
/// epsd`, docs/reference.md section 11). omega_t = rolling part of omega_rel (at a wall (c_i/(r_i - delta))
/// omega_i); spring k_r = 2.25 k_n mu_r^2 R*^2 (R* = r_i at a wall); M = M_hist + k_r omega_t dt,
/// capped at M_max = mu_r |F_n| R* (stored capped, no dashpot); below the cap the dashpot
/// eta_r 2 sqrt(I_r k_r) omega_t is added, I_r = 1.4 (m_i r_i^2 m_j r_j^2)/(m_i r_i^2 + m_j r_j^2)
/// (1.4 m_i r_i^2 at a wall). -M on i, +M on j. The history M is not rotated into the new tangent
/// plane (as LIGGGHTS); it is zeroed when the contact opens.
#pragma once

#include <cfddem/dem/rolling/rolling_input.hpp>

#include <cmath>
#include <string_view>

namespace cfddem::dem::rolling {

struct Epsd {
  static constexpr std::string_view name = "epsd";
  static constexpr bool enabled = true;
  using History = V3;  ///< the spring torque M [N m]
  struct Params {
    void validate() const {}
  };
  Epsd() : Epsd(Params{}) {}
  explicit Epsd(const Params&) {}

  template <bool Wall>
  [[nodiscard]] CFDDEM_DEM_INLINE V3 torque(const RollingInput& in, History& m_hist) const noexcept {
    V3 w = in.omega_rel;
    if constexpr (Wall) w *= in.c_i / (in.r_i - in.delta);
    w -= dot(w, in.n) * in.n;
    const double k_r = 2.25 * in.k_n * in.mu_r * in.mu_r * in.r_eff * in.r_eff;
    V3 m = m_hist + k_r * in.dt * w;
    const double m_max = in.mu_r * std::abs(in.f_n) * in.r_eff;
    const double m2 = norm2(m);
    if (m2 > m_max * m_max) {
      m *= m_max / std::sqrt(m2);
      m_hist = m;
      return m;
    }
    m_hist = m;
    const double i_r = Wall ? 1.4 * in.mr2_i : 1.4 * in.mr2_i * in.mr2_j / (in.mr2_i + in.mr2_j);
    return m + (in.eta_r * 2.0 * std::sqrt(i_r * k_r)) * w;
  }
};

}  // namespace cfddem::dem::rolling

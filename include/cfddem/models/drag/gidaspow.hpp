// SPDX-License-Identifier: MIT
/// @file gidaspow.hpp  Gidaspow (1994) drag: Ergun in dense regions, Wen-Yu in dilute ones.
#pragma once

#include <cfddem/core/validate.hpp>
#include <cfddem/models/drag/concepts.hpp>
#include <cfddem/models/validity.hpp>

#include <algorithm>
#include <cmath>

namespace cfddem::drag {

/// Gidaspow (1994, Multiphase Flow and Fluidization, Eqs. 5.78-5.80 and 9.2), per particle
/// (two-fluid beta_mix times V_p / phi):
///   dense  eps_f <= eps_switch (0.8):  beta = V_p [150 phi mu / (eps_f (psi d)^2) + 1.75 rho_f |u_r| / (psi d)]
///   dilute eps_f >  eps_switch (Wen & Yu 1966):
///       Re_p = eps_f d |u_r| / nu        (superficial)
///       C_D  = 24/Re_p (1 + 0.15 Re_p^0.687) for Re_p < 1000, 0.44 above (cd_cap = true, the paper)
///       beta = V_p 0.75 C_D rho_f eps_f |u_r| eps_f^(-2.65) / d
/// cd_cap = false reproduces CFDEMcoupling's GidaspowDrag, which has no 0.44 cap. The switch at
/// eps_switch is a real jump of the published law (reported by the tests). psi is the sphericity.
/// Void fraction clamp: eps_f in [eps_min, 1] (default 0.1). Limits: Re_p -> 0, eps_f -> 1 gives
/// Stokes. |u_r| = 0 returns the Re -> 0 limit (CFDEMcoupling has no guard and gives the same).
/// Validity: Ergun's packed-bed equation and Wen-Yu's dilute law; validity() reports eps_f outside
/// [eps_min, 1] as clamped (no fit range beyond that is stated by the source).
struct Gidaspow {
  static constexpr std::string_view name = "gidaspow";
  struct Params {
    double eps_switch = 0.8;  ///< Ergun / Wen-Yu switch [-]
    double sphericity = 1.0;  ///< psi in (0, 1] [-]
    bool cd_cap = true;       ///< C_D = 0.44 for Re_p >= 1000 (Wen-Yu); false = CFDEMcoupling code
    double eps_min = 0.1;     ///< lower clamp of eps_f [-]
    void validate() const {
      require_in_range("Gidaspow::Params", "eps_switch", eps_switch, "", 0.0, Bound::open, 1.0, Bound::closed,
                       "the standard value is 0.8");
      require_in_range("Gidaspow::Params", "sphericity", sphericity, "", 0.0, Bound::open, 1.0, Bound::closed,
                       "1 for spheres");
      require_in_range("Gidaspow::Params", "eps_min", eps_min, "", 0.0, Bound::open, 1.0, Bound::open,
                       "use the void-fraction floor, e.g. 0.1");
    }
  };
  Gidaspow() : Gidaspow(Params{}) {}
  explicit Gidaspow(const Params& p) : p_(p) { p_.validate(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }

  [[nodiscard]] unsigned validity(const DragInput& in) const noexcept {
    return models::eps_clamp_flag(in.eps_f, p_.eps_min);
  }
  [[nodiscard]] double beta(const DragInput& in) const noexcept {
    const double eps = std::clamp(in.eps_f, p_.eps_min, 1.0);
    const double u = in.u_r.norm();
    const double mu = in.rho_f * in.nu;
    const double vp = sphere_volume(in.d);
    if (eps <= p_.eps_switch) {
      const double dpsi = in.d * p_.sphericity;
      return vp * (150.0 * (1.0 - eps) * mu / (eps * dpsi * dpsi) + 1.75 * in.rho_f * u / dpsi);
    }
    const double re = eps * in.d * u / in.nu;
    // C_D eps |u_r| written as 24 nu / d (1 + 0.15 Re^0.687) so that Re -> 0 stays finite.
    double cd_eps_u = 24.0 * in.nu / in.d * (1.0 + 0.15 * std::pow(re, 0.687));
    if (p_.cd_cap && re >= 1000.0) cd_eps_u = 0.44 * eps * u;
    return vp * 0.75 * cd_eps_u * in.rho_f * std::pow(eps, -2.65) / in.d;
  }

 private:
  Params p_;
};
static_assert(DragLaw<Gidaspow>);

}  // namespace cfddem::drag

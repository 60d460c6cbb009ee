// SPDX-License-Identifier: MIT
/// @file magnus.hpp  Magnus (spin) lift: Rubinow & Keller (1961) with Oesterle & Bui Dinh (1998).
#pragma once

#include <cfddem/models/lift/concepts.hpp>
#include <cfddem/models/validity.hpp>

#include <cmath>

namespace cfddem::lift {

/// Magnus lift (docs/reference.md 3.5):
///   Omega_r = omega / 2 - omega_p (relative spin), Re_R = d^2 |Omega_r| / nu, Re_p = d |u_r| / nu
///   C_LR = 0.45 + (Re_R / Re_p - 0.45) exp(-0.05684 Re_R^0.4 Re_p^0.3)   (Oesterle & Bui Dinh 1998, Re_p < 140)
///   F    = pi/8 rho_f d^2 |u_r| C_LR (Omega_r x u_r) / |Omega_r|
/// Small Re_R/Re_p gives Rubinow-Keller's pi/8 rho_f d^3 (Omega_r x u_r). A particle co-rotating with
/// the fluid (omega_p = omega/2) feels none. Zero slip or zero relative spin gives 0; a NaN slip,
/// vorticity or spin gives NaN (reported by the coupler), not 0.
/// Validity: the C_LR fit covers Re_p < 140; validity() reports larger Re_p as extrapolated.
struct Magnus {
  static constexpr std::string_view name = "magnus";
  static constexpr bool needs_vorticity = true;
  static constexpr bool needs_spin = true;
  [[nodiscard]] unsigned validity(const ForceInput& in) const noexcept {
    return in.d * in.u_r.norm() / in.nu >= 140.0 ? models::extrapolated : models::within_range;
  }
  [[nodiscard]] Vec3 force(const ForceInput& in) const noexcept {
    const Vec3 omega_r = 0.5 * in.vorticity - in.spin;
    const double w = omega_r.norm();
    const double u = in.u_r.norm();
    if (w == 0.0 || u == 0.0) return Vec3::Zero();
    const double re_r = in.d * in.d * w / in.nu;
    const double re_p = in.d * u / in.nu;
    const double c_lr = 0.45 + (re_r / re_p - 0.45) * std::exp(-0.05684 * std::pow(re_r, 0.4) * std::pow(re_p, 0.3));
    return (0.125 * pi * in.rho_f * in.d * in.d * u * c_lr / w) * cross(omega_r, in.u_r);
  }
};
static_assert(LiftLaw<Magnus>);

}  // namespace cfddem::lift

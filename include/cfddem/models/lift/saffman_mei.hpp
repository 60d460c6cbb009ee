// SPDX-License-Identifier: MIT
/// @file saffman_mei.hpp  Saffman shear lift with Mei's (1992) finite-Re correction.
#pragma once

#include <cfddem/models/lift/concepts.hpp>
#include <cfddem/models/validity.hpp>

#include <cmath>

namespace cfddem::lift {

/// Saffman (1965, corrigendum 1968) shear lift in vector form, Mei (1992) correction (docs/reference.md 3.4):
///   F = 1.615 mu d^2 (nu |omega|)^(-1/2) (u_r x omega) f(Re_p, beta)
///   Re_p = d |u_r| / nu (slip), beta = d |omega| / (2 |u_r|)
///   f = (1 - 0.3314 sqrt(beta)) exp(-Re_p/10) + 0.3314 sqrt(beta)   for Re_p <= 40
///     = 0.0524 sqrt(beta Re_p)                                       for Re_p >  40
/// (Mei's fit, 0.1 <= Re_p <= 100; mei_correction = false gives f = 1, Saffman's Re_p << Re_G^1/2 << 1).
/// A particle lagging the flow (u_r along the flow) moves toward the faster fluid. Zero slip or zero
/// vorticity gives 0; a NaN slip or vorticity gives NaN, not 0. No void-fraction dependence.
/// Validity: Mei's fit to Re_p <= 100, Saffman's own Re_p << 1; validity() reports Re_p above 100
/// (above 1 without the correction) as extrapolated.
template <bool MeiCorrection = true>
struct SaffmanMeiT {
  static constexpr std::string_view name = MeiCorrection ? "saffman_mei" : "saffman";
  static constexpr bool needs_vorticity = true;

  [[nodiscard]] static double mei_factor(double re_p, double beta) noexcept {
    if (!MeiCorrection) return 1.0;
    if (re_p <= 40.0) return (1.0 - 0.3314 * std::sqrt(beta)) * std::exp(-0.1 * re_p) + 0.3314 * std::sqrt(beta);
    return 0.0524 * std::sqrt(beta * re_p);
  }
  [[nodiscard]] unsigned validity(const ForceInput& in) const noexcept {
    return in.d * in.u_r.norm() / in.nu > (MeiCorrection ? 100.0 : 1.0) ? models::extrapolated : models::within_range;
  }
  [[nodiscard]] Vec3 force(const ForceInput& in) const noexcept {
    const double w = in.vorticity.norm();
    const double u = in.u_r.norm();
    if (w == 0.0 || u == 0.0) return Vec3::Zero();
    const double re_p = in.d * u / in.nu;
    const double beta = 0.5 * in.d * w / u;
    const double mu = in.rho_f * in.nu;
    return (1.615 * mu * in.d * in.d / std::sqrt(in.nu * w) * mei_factor(re_p, beta)) * cross(in.u_r, in.vorticity);
  }
};
using SaffmanMei = SaffmanMeiT<true>;
using Saffman = SaffmanMeiT<false>;
static_assert(LiftLaw<SaffmanMei>);

}  // namespace cfddem::lift

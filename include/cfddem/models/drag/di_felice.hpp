// SPDX-License-Identifier: MIT
/// @file di_felice.hpp  Di Felice (1994) drag with its voidage exponent, and Rong et al. (2013)'s.
#pragma once

#include <cfddem/core/validate.hpp>
#include <cfddem/models/drag/concepts.hpp>
#include <cfddem/models/validity.hpp>

#include <algorithm>
#include <cmath>

namespace cfddem::drag {

/// Which voidage exponent chi the Di Felice law uses.
enum class DiFeliceExponent {
  di_felice,  ///< Di Felice (1994) Eq. 11: chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2)
  rong,       ///< Rong, Dong & Yu (2013) Eq. 9: chi = 2.65 (eps+1) - (5.3 - 3.5 eps) eps^2 exp(-(1.5 - log10 Re)^2/2)
};

/// Di Felice (1994, Int. J. Multiphase Flow 20), with the Dallavalle single-sphere drag coefficient:
///   Re_p = eps_f d |u_r| / nu                 (superficial Reynolds number)
///   C_D  = (0.63 + 4.8 / sqrt(Re_p))^2
///   beta = C_D rho_f pi d^2 eps_f^(2 - chi) |u_r| / 8
/// i.e. F = C_D rho_f (pi d^2/4) (eps_f |u_r|)^2 eps_f^(-chi) / 2 along u_r. Same form as
/// CFDEMcoupling (PUBLIC and PFM) DiFeliceDrag. Void fraction clamp: eps_f -> max(eps_f, eps_min)
/// (default 0.1, the coupler's void-fraction floor, so the law is evaluated as written down to the
/// floor; set 0.3 for CFDEMcoupling's interpolation clamp of this law, which at eps_f = 0.1 gives
/// 16 x too little drag) and min(eps_f, 1); both clamps are counted (validity()).
/// Validity: fitted to data for Re_p <= 1e4 and 0.4 <= eps_f <= 1 (Di Felice 1994); outside it the
/// law is evaluated as written and validity() reports `extrapolated`.
/// Limits: eps_f -> 1 gives Dallavalle's single sphere; Re_p -> 0 gives 23.04/Re_p, i.e.
/// 0.96 x Stokes times eps_f^(1 - chi) (Dallavalle's constant 4.8^2 = 23.04 instead of 24).
/// |u_r| = 0 returns that Re -> 0 limit (chi = 3.7 resp. 2.65 (eps+1)).
struct DiFelice {
  static constexpr std::string_view name = "di_felice";
  struct Params {
    DiFeliceExponent exponent = DiFeliceExponent::di_felice;
    double eps_min = 0.1;  ///< lower clamp of eps_f [-] (the void-fraction floor)
    void validate() const {
      require_in_range("DiFelice::Params", "eps_min", eps_min, "", 0.0, Bound::open, 1.0, Bound::open,
                       "use the void-fraction floor, e.g. 0.1");
    }
  };
  DiFelice() : DiFelice(Params{}) {}
  explicit DiFelice(const Params& p) : p_(p) { p_.validate(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }

  /// Voidage exponent chi at (clamped) eps and Re_p (Re_p <= 0 gives the Re -> 0 value).
  [[nodiscard]] double chi(double eps, double re_p) const noexcept {
    const double g = re_p > 0.0 ? std::exp(-0.5 * (1.5 - std::log10(re_p)) * (1.5 - std::log10(re_p))) : 0.0;
    if (p_.exponent == DiFeliceExponent::rong) return 2.65 * (eps + 1.0) - (5.3 - 3.5 * eps) * eps * eps * g;
    return 3.7 - 0.65 * g;
  }
  /// models::clamped for eps_f outside [eps_min, 1]; models::extrapolated outside the fit (see above).
  [[nodiscard]] unsigned validity(const DragInput& in) const noexcept {
    const double re_p = std::clamp(in.eps_f, p_.eps_min, 1.0) * in.d * in.u_r.norm() / in.nu;
    return models::eps_clamp_flag(in.eps_f, p_.eps_min) | models::outside_flag(in.eps_f, 0.4, 1.0) |
           (re_p > 1e4 ? models::extrapolated : 0u);  // (Re_p -> 0 is the documented limit, not an extrapolation)
  }
  [[nodiscard]] double beta(const DragInput& in) const noexcept {
    const double eps = std::clamp(in.eps_f, p_.eps_min, 1.0);
    const double u = in.u_r.norm();
    const double re_p = eps * in.d * u / in.nu;
    const double x = chi(eps, re_p);
    if (re_p <= 0.0) {  // C_D |u_r| -> 23.04 nu / (eps d)
      return 0.125 * 23.04 * in.nu / eps * in.rho_f * pi * in.d * std::pow(eps, 2.0 - x);
    }
    const double c = 0.63 + 4.8 / std::sqrt(re_p);
    return 0.125 * c * c * in.rho_f * pi * in.d * in.d * std::pow(eps, 2.0 - x) * u;
  }

 private:
  Params p_;
};
static_assert(DragLaw<DiFelice>);

}  // namespace cfddem::drag

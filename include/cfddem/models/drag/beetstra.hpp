// SPDX-License-Identifier: MIT
/// @file beetstra.hpp  Beetstra, van der Hoef & Kuipers (2007) drag for monodisperse spheres.
#pragma once

#include <cfddem/core/validate.hpp>
#include <cfddem/models/drag/concepts.hpp>
#include <cfddem/models/validity.hpp>

#include <algorithm>
#include <cmath>

namespace cfddem::drag {

/// Beetstra et al. (2007, AIChE J. 53, Eq. 20 with phi = 1 - eps_f), monodisperse:
///   Re_p = eps_f d |u_r| / nu                      (superficial)
///   F    = 10 phi / eps^2 + eps^2 (1 + 1.5 sqrt(phi))
///          + 0.413 Re_p / (24 eps^2) (1/eps + 3 eps phi + 8.4 Re_p^-0.343) / (1 + 10^(3 phi) Re_p^-(1+4 phi)/2)
///   beta = 3 pi mu d eps F                           [kg/s]  (F normalised with the superficial Stokes drag)
/// Same value as CFDEMcoupling-PFM BeetstraDrag without the filtered corrections (G = P = 1; PUBLIC
/// has no Beetstra). Void fraction clamp: eps_f in [eps_min, 1] (default 0.1, PFM's minVoidfraction).
/// Limits: Re_p -> 0 and eps_f -> 1 give Stokes (F -> 1). |u_r| = 0 returns the Re -> 0 limit.
/// Validity: fitted to lattice-Boltzmann data for 0.1 <= phi <= 0.6 (0.4 <= eps_f <= 0.9) and
/// Re_p <= 1000 (Beetstra et al. 2007); outside it evaluated as written, reported by validity().
/// A NaN slip gives NaN (not the Re -> 0 value).
struct Beetstra {
  static constexpr std::string_view name = "beetstra";
  struct Params {
    double eps_min = 0.1;  ///< lower clamp of eps_f [-]
    void validate() const {
      require_in_range("Beetstra::Params", "eps_min", eps_min, "", 0.0, Bound::open, 1.0, Bound::open,
                       "use the void-fraction floor, e.g. 0.1");
    }
  };
  Beetstra() : Beetstra(Params{}) {}
  explicit Beetstra(const Params& p) : p_(p) { p_.validate(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }

  /// Dimensionless drag F(eps, Re_p).
  [[nodiscard]] static double f(double eps, double re) noexcept {
    const double phi = 1.0 - eps;
    const double e2 = eps * eps;
    double val = 10.0 * phi / e2 + e2 * (1.0 + 1.5 * std::sqrt(phi));
    if (!(re <= 0.0)) {  // (NaN enters the inertial term and stays NaN)
      val += 0.413 * re / (24.0 * e2) * (1.0 / eps + 3.0 * eps * phi + 8.4 * std::pow(re, -0.343)) /
             (1.0 + std::pow(10.0, 3.0 * phi) * std::pow(re, -0.5 * (1.0 + 4.0 * phi)));
    }
    return val;
  }
  /// models::clamped for eps_f outside [eps_min, 1]; models::extrapolated outside the fit (see above).
  [[nodiscard]] unsigned validity(const DragInput& in) const noexcept {
    const double re = std::clamp(in.eps_f, p_.eps_min, 1.0) * in.d * in.u_r.norm() / in.nu;
    return models::eps_clamp_flag(in.eps_f, p_.eps_min) | models::outside_flag(in.eps_f, 0.4, 0.9) |
           (re > 1000.0 ? models::extrapolated : 0u);
  }
  [[nodiscard]] double beta(const DragInput& in) const noexcept {
    const double eps = std::clamp(in.eps_f, p_.eps_min, 1.0);
    const double re = eps * in.d * in.u_r.norm() / in.nu;
    return 3.0 * pi * in.rho_f * in.nu * in.d * eps * f(eps, re);
  }

 private:
  Params p_;
};
static_assert(DragLaw<Beetstra>);

}  // namespace cfddem::drag

// SPDX-License-Identifier: MIT
/// @file schiller_naumann.hpp  Schiller-Naumann single-sphere drag with the Newton-regime cap.
#pragma once

#include <cfddem/core/validate.hpp>
#include <cfddem/models/drag/concepts.hpp>
#include <cfddem/models/validity.hpp>

#include <algorithm>
#include <cmath>

namespace cfddem::drag {

/// Schiller & Naumann (1933), as in Clift, Grace & Weber (1978) Table 5.2:
///   Re_p = d |u_r| / nu            (slip Reynolds number, no eps_f: a single-sphere law)
///   C_D  = max(cd_newton, 24/Re_p (1 + 0.15 Re_p^0.687))
///   beta = C_D rho_f pi d^2 |u_r| / 8        (so F = C_D rho_f (pi d^2/4) |u_r| u_r / 2)
/// The cap with max() is continuous (the two branches meet at Re_p = 988.9 for cd_newton = 0.44);
/// CFDEMcoupling writes the same max(). Void fraction: ignored, no clamp (there is no voidage
/// correction; pair it with a voidage-aware law for dense regions). |u_r| = 0 returns the Stokes limit
/// 3 pi mu d (the beta of the limit Re_p -> 0), not 0, so that an implicit coupling stays smooth.
/// Validity: Re_p <= 2e5 (below the drag crisis, Clift et al. 1978); validity() reports larger Re_p
/// as extrapolated. eps_f is not read, so nothing is clamped.
struct SchillerNaumann {
  static constexpr std::string_view name = "schiller_naumann";
  struct Params {
    double cd_newton = 0.44;  ///< Newton-regime drag coefficient, the lower cap of C_D [-]
    void validate() const {
      require_in_range("SchillerNaumann::Params", "cd_newton", cd_newton, "", 0.0, Bound::open, 2.0, Bound::closed,
                       "the standard value is 0.44");
    }
  };
  SchillerNaumann() : SchillerNaumann(Params{}) {}
  explicit SchillerNaumann(const Params& p) : p_(p) { p_.validate(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }

  /// Drag coefficient C_D at slip Reynolds number re_p > 0.
  [[nodiscard]] double cd(double re_p) const noexcept {
    return std::max(p_.cd_newton, 24.0 / re_p * (1.0 + 0.15 * std::pow(re_p, 0.687)));
  }
  [[nodiscard]] unsigned validity(const DragInput& in) const noexcept {
    return in.d * in.u_r.norm() / in.nu > 2e5 ? models::extrapolated : models::within_range;
  }
  [[nodiscard]] double beta(const DragInput& in) const noexcept {
    const double u = in.u_r.norm();
    const double re_p = in.d * u / in.nu;
    if (re_p <= 0.0) return stokes_beta(in.d, in.rho_f, in.nu);
    return 0.125 * cd(re_p) * in.rho_f * pi * in.d * in.d * u;
  }

 private:
  Params p_;
};
static_assert(DragLaw<SchillerNaumann>);

}  // namespace cfddem::drag

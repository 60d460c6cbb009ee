// SPDX-License-Identifier: MIT
/// @file koch_hill_ladd.hpp  Koch-Hill-Ladd drag in the form of van Buijtenen et al. (2011).
#pragma once

#include <cfddem/core/validate.hpp>
#include <cfddem/models/drag/concepts.hpp>
#include <cfddem/models/validity.hpp>

#include <algorithm>
#include <cmath>

namespace cfddem::drag {

/// How KochHillLadd evaluates the law.
enum class KochHillLaddForm {
  /// The published per-particle coefficient: beta = V_p beta_mix / phi with the two-fluid
  /// beta_mix = 18 mu eps^2 phi (F0 + F3 Re_p / 2) / d^2 (van Buijtenen et al. 2011, CES 66, Eqs.
  /// 12-14; Koch & Hill 2001 F0 and F3), written directly as 3 pi mu d eps^2 (F0 + F3 Re_p / 2).
  /// Zero slip returns the Re -> 0 limit.
  paper,
  /// CFDEMcoupling-PUBLIC 3.8.1 KochHillDrag as coded: the same value, evaluated through its two
  /// hidden eps factors (F = eps (F0 + F3 Re/2), beta_P = 18 nu rho eps F / d^2, K = V_p beta_P),
  /// with nu + 1e-15 in Re, phi clamped to [1e-15, 1 - 1e-15] and K = 0 when |u_r| = 0. Set
  /// eps_min = 0.4 as well to reproduce its clamp of interpolated void fractions (docs/reference.md 1.1).
  cfdem_public,
};

/// Koch-Hill-Ladd drag (Koch & Hill 2001, Annu. Rev. Fluid Mech. 33; Hill, Koch & Ladd 2001 JFM
/// 448; simplified to F = F0 + F3 Re_p / 2 at all Re by van Buijtenen et al. 2011):
///   Re_p = eps_f d |u_r| / nu                         (superficial, diameter based; the 1/2 turns
///                                                      Koch-Hill's radius-based Re into it)
///   phi  = 1 - eps_f
///   F0   = (1 + 3 sqrt(phi/2) + 135/64 phi ln phi + 16.14 phi) / (1 + 0.681 phi - 8.48 phi^2
///          + 8.16 phi^3)                            for phi < 0.4 (phi_switch)
///        = 10 phi / eps_f^3                          for phi >= 0.4
///   F3   = 0.0673 + 0.212 phi + 0.0232 / eps_f^5
///   beta = 3 pi mu d eps_f^2 (F0 + F3 Re_p / 2)       [kg/s]
/// The F0 branches do not quite join at phi = 0.4 (18.3275 vs 18.5185, a 1.04 % jump, in the paper).
/// Void fraction clamp: eps_f in [eps_min, 1 - 1e-15] (default eps_min = 0.1, the void-fraction
/// floor). Limits: Re_p -> 0 and eps_f -> 1 give Stokes; at eps_f = 1 and finite Re it is
/// 3 pi mu d (1 + 0.04525 Re_p), a dense-bed correlation that overpredicts single-sphere drag at
/// Re_p ~ 250 by about 50 % (docs/reference.md 13). Validity: validity() reports eps_f outside
/// [eps_min, 1] as clamped; no further fit range is stated here (the F0 branch switch at phi = 0.4 is
/// part of the published law).
struct KochHillLadd {
  static constexpr std::string_view name = "koch_hill_ladd";
  struct Params {
    KochHillLaddForm form = KochHillLaddForm::paper;
    double eps_min = 0.1;  ///< lower clamp of eps_f [-]
    void validate() const {
      require_in_range("KochHillLadd::Params", "eps_min", eps_min, "", 0.0, Bound::open, 1.0, Bound::open,
                       "use the void-fraction floor (0.1), or 0.4 to mimic CFDEMcoupling's interpolation clamp");
    }
  };
  KochHillLadd() : KochHillLadd(Params{}) {}
  explicit KochHillLadd(const Params& p) : p_(p) { p_.validate(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }

  static constexpr double phi_switch = 0.4;

  /// Zero-Re dimensionless drag F0(phi) (Koch & Hill 2001 Eq. 4.3 / dense Ergun-like branch).
  [[nodiscard]] static double f0(double phi) noexcept {
    const double eps = 1.0 - phi;
    if (phi >= phi_switch) return 10.0 * phi / (eps * eps * eps);
    return (1.0 + 3.0 * std::sqrt(0.5 * phi) + 135.0 / 64.0 * phi * std::log(phi) + 16.14 * phi) /
           (1.0 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi);
  }
  /// Inertial coefficient F3(phi).
  [[nodiscard]] static double f3(double phi) noexcept {
    const double eps = 1.0 - phi;
    const double e2 = eps * eps;
    return 0.0673 + 0.212 * phi + 0.0232 / (e2 * e2 * eps);
  }

  [[nodiscard]] unsigned validity(const DragInput& in) const noexcept {
    return models::eps_clamp_flag(in.eps_f, p_.eps_min, 1.0);
  }
  [[nodiscard]] double beta(const DragInput& in) const noexcept {
    constexpr double small = 1e-15;
    const double u = in.u_r.norm();
    if (p_.form == KochHillLaddForm::cfdem_public) {
      if (u == 0.0) return 0.0;  // (as coded there; a NaN slip stays NaN)
      const double eps = std::max(in.eps_f, p_.eps_min);
      const double re = eps * in.d * u / (in.nu + small);
      const double phi = std::max(small, std::min(1.0 - small, 1.0 - eps));
      const double f = eps * (f0(phi) + 0.5 * f3(phi) * re);
      const double beta_p = 18.0 * in.nu * in.rho_f / (in.d * in.d) * eps * f;
      return sphere_volume(in.d) * beta_p;
    }
    const double eps = std::clamp(in.eps_f, p_.eps_min, 1.0 - small);
    const double phi = 1.0 - eps;
    const double re = eps * in.d * u / in.nu;
    return 3.0 * pi * in.rho_f * in.nu * in.d * eps * eps * (f0(phi) + 0.5 * f3(phi) * re);
  }

  /// The two-fluid (per unit mixture volume) coefficient beta_mix = phi beta / V_p [kg/(m^3 s)] that
  /// papers tabulate. Porting "beta_mix V_p" as the particle coefficient underestimates drag by phi.
  [[nodiscard]] double two_fluid_beta(const DragInput& in) const noexcept {
    const double eps = std::clamp(in.eps_f, p_.eps_min, 1.0 - 1e-15);
    return (1.0 - eps) * beta(in) / sphere_volume(in.d);
  }

 private:
  Params p_;
};
static_assert(DragLaw<KochHillLadd>);

}  // namespace cfddem::drag

// SPDX-License-Identifier: MIT
/// @file mei.hpp  Mei lift in the form of Loth & Dorgan (2009), and CFDEMcoupling-PUBLIC's variant.
#pragma once

#include <cfddem/models/lift/concepts.hpp>
#include <cfddem/models/validity.hpp>

#include <cmath>

namespace cfddem::lift {

/// Which terms the Mei lift includes.
enum class MeiTerms {
  shear,           ///< shear lift only (first order; PFM useShearInduced)
  spin,            ///< spin lift only (PFM useSpinInduced alone)
  shear_and_spin,  ///< the two added (PFM useShearInduced + useSpinInduced)
  combined,        ///< second order: C_L = C_L,sh + C*_L,Omega Omega_eq (PFM combineShearSpin, PUBLIC useSecondOrderTerms)
};
/// Which formula set.
enum class MeiVariant {
  loth_dorgan,   ///< Loth & Dorgan (2009) as CFDEMcoupling-PFM codes it (default, the paper)
  cfdem_public,  ///< CFDEMcoupling-PUBLIC 3.8.1 MeiLift (docs/reference.md 3.1, 10.2), to reproduce the study
};

/// Mei lift, Loth & Dorgan (2009, Environ. Fluid Mech. 9) Eqs. 27, 31-34, 36, 38, 39 (docs/reference.md 3.2):
///   Re_p = d |u_r| / nu, Re_w = |omega| d^2 / nu, w* = |omega| d / |u_r|, e = sqrt(w* / Re_p)
///   J*(e) = -140 e^5 ln(1/e^2)                                         e < 0.1
///         = 0.3 [1 + tanh(2.5 (log10 e + 0.191))] [0.667 + tanh(6 (e - 0.32))]   0.1 <= e <= 20
///         = 1 - 0.287 / e^2                                             e > 20
///   shear: C_L = 4.11 J* e,  F = pi/8 rho_f C_L |u_r|^2 d^2 (u_r x omega)/|u_r x omega|
///   spin:  O* = |Omega| d / |u_r|, C* = 1 - [0.675 + 0.15 (1 + tanh(0.28 (O* - 2)))] tanh(0.18 sqrt(Re_p)),
///          F = pi/8 rho_f C* d^3 (u_r x Omega)
///   combined: Omega_eq = w*/2 (1 - 0.0075 Re_w)(1 - 0.062 sqrt(Re_p) - 0.001 Re_p), C_L += C* Omega_eq
///          along the shear direction.
/// The J* branches jump at e = 0.1 (-0.006447 vs -0.002063) and e = 20 in the paper itself.
/// MeiVariant::cfdem_public instead uses the particle spin Omega_p in place of omega everywhere (Re_w,
/// w*, e, Omega_eq and the direction), the tanh argument 2.5 log10 e + 0.191, the direction
/// Omega_p x u_r (the opposite of Saffman's for a spin equal to the vorticity, so a lagging particle is
/// pushed toward the slower fluid) and w*/2 in place of O* in C*; only shear and combined exist there.
/// No void-fraction dependence (model A). Zero slip or zero rotation gives 0; NaN slip, vorticity or
/// spin gives NaN (reported by the coupler), not 0.
/// Validity: the first-order terms have no stated Re_p bound (their J* branches are the paper's).
/// The second-order (combined) Omega_eq fit is used here up to Re_p = 100 and Re_w = 100: its factor
/// (1 - 0.062 sqrt(Re_p) - 0.001 Re_p) changes the lift's sign at Re_p = 176.4 and (1 - 0.0075 Re_w)
/// at Re_w = 133.3; validity() reports evaluations beyond those as extrapolated.
template <MeiTerms Terms = MeiTerms::shear, MeiVariant Variant = MeiVariant::loth_dorgan>
struct Mei {
  static_assert(Variant == MeiVariant::loth_dorgan || Terms == MeiTerms::shear || Terms == MeiTerms::combined,
                "Mei<..., MeiVariant::cfdem_public> exists only with MeiTerms::shear or MeiTerms::combined");
  static constexpr std::string_view name = Variant == MeiVariant::cfdem_public ? "mei_cfdem_public" : "mei_loth_dorgan";
  static constexpr bool needs_vorticity = Variant == MeiVariant::loth_dorgan && Terms != MeiTerms::spin;
  static constexpr bool needs_spin = Variant == MeiVariant::cfdem_public || Terms != MeiTerms::shear;

  /// J*(e) of the chosen variant.
  [[nodiscard]] static double j_star(double e) noexcept {
    constexpr double small = 1e-15;
    if (e < 0.1) return -140.0 * std::pow(e, 5) * std::log(1.0 / (e * e + small));
    if (e > 20.0) return 1.0 - 0.287 / (e * e + small);
    const double arg = Variant == MeiVariant::cfdem_public ? 2.5 * std::log10(e) + 0.191 : 2.5 * (std::log10(e) + 0.191);
    return 0.3 * (1.0 + std::tanh(arg)) * (0.667 + std::tanh(6.0 * (e - 0.32)));
  }
  /// Spin-lift coefficient C*_L,Omega at dimensionless spin o_star and Re_p.
  [[nodiscard]] static double c_spin(double o_star, double re_p) noexcept {
    return 1.0 - (0.675 + 0.15 * (1.0 + std::tanh(0.28 * (o_star - 2.0)))) * std::tanh(0.18 * std::sqrt(re_p));
  }

  [[nodiscard]] unsigned validity(const ForceInput& in) const noexcept {
    if constexpr (Terms != MeiTerms::combined) {
      (void)in;
      return models::within_range;
    } else {
      const double w = (Variant == MeiVariant::cfdem_public ? in.spin : in.vorticity).norm();
      return in.d * in.u_r.norm() / in.nu > 100.0 || w * in.d * in.d / in.nu > 100.0 ? models::extrapolated
                                                                                        : models::within_range;
    }
  }
  [[nodiscard]] Vec3 force(const ForceInput& in) const noexcept {
    constexpr double k = 0.125 * pi;
    const double u = in.u_r.norm();
    if (u == 0.0) return Vec3::Zero();
    const double re_p = in.d * u / in.nu;
    Vec3 f = Vec3::Zero();
    if constexpr (Terms == MeiTerms::spin || Terms == MeiTerms::shear_and_spin) {
      const double o_star = in.spin.norm() * in.d / u;
      f += (k * in.rho_f * c_spin(o_star, re_p) * in.d * in.d * in.d) * cross(in.u_r, in.spin);
    }
    if constexpr (Terms != MeiTerms::spin) {
      const Vec3& rot = Variant == MeiVariant::cfdem_public ? in.spin : in.vorticity;
      const double w = rot.norm();
      if (w == 0.0) return f;
      const Vec3 dir = Variant == MeiVariant::cfdem_public ? cross(rot, in.u_r) : cross(in.u_r, rot);
      const double dn = dir.norm();
      if (dn == 0.0) return f;
      const double w_star = w * in.d / u;
      const double e = std::sqrt(w_star / re_p);
      double c_l = 4.11 * j_star(e) * e;
      if constexpr (Terms == MeiTerms::combined) {
        const double re_w = w * in.d * in.d / in.nu;
        const double omega_eq = 0.5 * w_star * (1.0 - 0.0075 * re_w) * (1.0 - 0.062 * std::sqrt(re_p) - 0.001 * re_p);
        const double o_star = Variant == MeiVariant::cfdem_public ? 0.5 * w_star : in.spin.norm() * in.d / u;
        c_l += c_spin(o_star, re_p) * omega_eq;
      }
      f += (k * in.rho_f * c_l * u * u * in.d * in.d / dn) * dir;
    }
    return f;
  }
};
/// Loth-Dorgan shear lift (first order), the default Mei lift.
using LothDorgan = Mei<>;
/// Loth-Dorgan with the second-order (combined shear and spin) terms.
using LothDorganSecondOrder = Mei<MeiTerms::combined>;
/// CFDEMcoupling-PUBLIC MeiLift, first and second order.
using MeiCfdemPublic = Mei<MeiTerms::shear, MeiVariant::cfdem_public>;
using MeiCfdemPublicSecondOrder = Mei<MeiTerms::combined, MeiVariant::cfdem_public>;
static_assert(LiftLaw<LothDorgan>);
static_assert(LiftLaw<MeiCfdemPublic>);

}  // namespace cfddem::lift

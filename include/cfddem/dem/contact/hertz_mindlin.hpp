// SPDX-License-Identifier: MIT
/// @file hertz_mindlin.hpp  Hertz normal force with viscoelastic damping from the coefficient of
/// restitution, Mindlin tangential spring with history and Coulomb cap: the LIGGGHTS 3.8
/// `hertz tangential history` law (docs/dem.md, "Contact law", has the formulas), with three cfddem
/// defaults that differ from LIGGGHTS (all switchable, see Params):
///
/// 1. The normal force is clipped at zero (no pull at the end of a damped rebound). Clipping changes
///    the restitution the damping law returns (e = 0.69 requested gives 0.710, 0.05 gives 0.213),
///    so with clipping the damping coefficient is calibrated so that the continuous clipped law
///    returns the requested e exactly (detail::clipped_damping_coefficient). The law remains
///    velocity-independent (e does not depend on impact speed, masses or stiffness).
/// 2. The dashpot is evaluated pair-implicitly (NormalDamping::pair_implicit): the normal force
///    uses the end-of-step normal velocity that this contact alone would produce,
///    v* = (v_half + dt F_el / (2 m*)) / (1 + a) with a = dt gamma_n / (2 m*), which gives
///    F_n = (k_n delta - gamma_n v_n,half) / (1 + a). LIGGGHTS uses the half-step velocity
///    (NormalDamping::half_step), which loses accuracy at coarse dt for strong damping (e = 0.05
///    needs about t_c/650 for 1 %) and becomes unstable at a much smaller step (the engine's damping
///    limit, dem/time_step_limits.hpp). The pair-implicit form is the explicit force divided by
///    (1 + a) > 1, a function of delta only in its elastic part and dissipative in its damping part,
///    stable for one contact up to omega dt = 2 at any damping; for e = 1 it is identical to
///    LIGGGHTS. Its price: a resting contact is softer
///    by 1 + a (2-3 % for e = 0.69, up to 48 % for the clipped e = 0.05 law at dt = 4.3e-6 s); use
///    half_step where static stiffness matters more. docs/dem.md has the e-versus-dt table.
///
/// 3. The Coulomb cap applies to the whole tangential force (spring + dashpot), as LAMMPS does, so
///    |F_t| <= mu |F_n| holds at every step; LIGGGHTS tests the spring force only. When capped, the
///    spring is reset to carry the whole capped force, xi = -F_t / k_t (LIGGGHTS' reset), so that the
///    stored spring energy never exceeds (mu F_n)^2 / (2 k_t). An earlier reset, xi = -(F_t +
///    gamma_t v_t) / k_t, preloaded the spring against the dashpot: where the dashpot alone exceeded
///    mu F_n (the first steps of an oblique impact) the spring was set pointing along the slip, and as
///    k_t grew with sqrt(delta) it outgrew the dashpot, so friction pushed the contact along its slip
///    (an oblique impact spun the wrong way, a damped bed gained energy and erupted; docs/dem.md).
///
/// Params::liggghts() reproduces LIGGGHTS exactly (tensile end, standard beta, half-step dashpot,
/// spring-only Coulomb test).
#pragma once

#include <cfddem/core/material.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/contact/v3.hpp>
#include <cfddem/dem/material_table.hpp>

#include <algorithm>
#include <cmath>
#include <string_view>

namespace cfddem::dem::contact {

/// Constants of one type pair, precomputed by the engine (one small table entry per type pair).
struct PairCoefficients {
  double y_eff = 0.0;   ///< Y* [Pa]
  double g_eff = 0.0;   ///< G* [Pa]
  double damp_n = 0.0;  ///< gamma_n = damp_n sqrt(S_n m*) [-] (LIGGGHTS: -2 sqrt(5/6) beta)
  double damp_t = 0.0;  ///< gamma_t = damp_t sqrt(k_t m*) [-] (always -2 sqrt(5/6) beta, as LIGGGHTS)
  double gn_s = 0.0;    ///< damp_n sqrt(2 Y*): gamma_n = gn_s sqrt(sqrt(R* delta) m*)
  double gt_s = 0.0;    ///< damp_t sqrt(8 G*): gamma_t = gt_s sqrt(sqrt(R* delta) m*)
  double kn_s = 0.0;    ///< (4/3) Y*: k_n = kn_s sqrt(R* delta)
  double kt_s = 0.0;    ///< 8 G*: k_t = kt_s sqrt(R* delta)
  double mu = 0.0;      ///< sliding friction [-]
  double mu_r = 0.0;    ///< rolling friction [-]
  double eta_r = 0.0;   ///< rolling viscous damping [-]
};

/// Geometry and kinematics of one contact; body j is the other particle or the wall.
struct ContactInput {
  V3 n;            ///< unit normal from j to i
  double delta;    ///< overlap [m], > 0
  double r_eff;    ///< R* [m] (r_i for a wall)
  double m_eff;    ///< m* [kg] (m_i for a wall)
  double c_i;      ///< lever r_i - delta/2 [m]
  double c_j;      ///< lever r_j - delta/2 [m] (0 for a wall)
  V3 v_rel;        ///< v_i - v_j [m/s]
  V3 omega_sum;    ///< c_i omega_i + c_j omega_j [m rad/s] (c_i omega_i for a wall)
};

/// What a contact does to its two bodies.
struct ContactOutput {
  V3 force_i;       ///< on i [N]; -force_i on j
  V3 n_cross_ft;    ///< n x F_t [N]: torque on i is -c_i n x F_t, on j -c_j n x F_t
  double f_n;       ///< normal force (after clipping) [N]
  double k_n;       ///< normal stiffness (4/3) Y* sqrt(R* delta) [N/m] (divided by 1 + a when pair-implicit)
};

/// How the normal dashpot is evaluated in the time integration.
enum class NormalDamping {
  half_step,      ///< LIGGGHTS: with the half-step (drifted) normal velocity
  pair_implicit,  ///< with the pair-local implicit end-of-step velocity (cfddem default)
};

namespace detail {
/// Restitution of the continuous normal law with damping coefficient @p damp_n (gamma_n = damp_n
/// sqrt(S_n m*)), clipped or tensile, from a fine RK4 head-on integration in units m* = 1,
/// (4/3) Y* sqrt(R*) = 1, v = 1 (the law is scale-free, so this is the value for every pair).
[[nodiscard]] inline double continuous_restitution(double damp_n, bool clip) {
  const double c = damp_n * std::sqrt(1.5);  // gamma_n = c delta^(1/4) in these units
  auto acc = [&](double d, double w) {
    if (d <= 0.0) return 0.0;
    double f = d * std::sqrt(d) + c * std::sqrt(std::sqrt(d)) * w;
    if (clip) f = std::max(f, 0.0);
    return -f;
  };
  const double h = 3.22 / 4000.0;  // undamped contact time is 3.2 in these units
  double d = 0.0, w = 1.0;
  for (long n = 0; n < 4000L * 400; ++n) {
    const double k1d = w, k1w = acc(d, w);
    const double k2d = w + 0.5 * h * k1w, k2w = acc(d + 0.5 * h * k1d, w + 0.5 * h * k1w);
    const double k3d = w + 0.5 * h * k2w, k3w = acc(d + 0.5 * h * k2d, w + 0.5 * h * k2w);
    const double k4d = w + h * k3w, k4w = acc(d + h * k3d, w + h * k3w);
    const double dn = d + h / 6.0 * (k1d + 2 * k2d + 2 * k3d + k4d);
    const double wn = w + h / 6.0 * (k1w + 2 * k2w + 2 * k3w + k4w);
    if (dn <= 0.0 && n > 0) return -(w + d / (d - dn) * (wn - w));
    d = dn;
    w = wn;
    if (clip && w < 0.0 && acc(d, w) == 0.0) return -w;  // clipped and receding: they coast apart
  }
  return 0.0;  // creeping for 400 contact times: effectively e = 0
}

/// Damping coefficient for which the clipped continuous law returns restitution @p e (bisection;
/// e = 1 gives 0). Larger than the LIGGGHTS value -2 sqrt(5/6) beta(e) (3.55 versus 1.26 for e = 0.05).
[[nodiscard]] inline double clipped_damping_coefficient(double e) {
  if (e >= 1.0) return 0.0;
  double lo = 0.0, hi = 1.0;
  while (continuous_restitution(hi, true) > e) hi *= 2.0;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (continuous_restitution(mid, true) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace detail

struct HertzMindlin {
  static constexpr std::string_view name = "hertz_mindlin";
  /// Per-contact history: the tangential spring displacement xi [m].
  using History = V3;

  struct Params {
    /// Allow the tensile end of a damped contact (LIGGGHTS default, `limitForce off`); cfddem
    /// clips the normal force at zero by default.
    bool tensile = false;
    /// Dashpot evaluation (see the file comment).
    NormalDamping damping = NormalDamping::pair_implicit;
    /// With clipping: choose the normal damping so that the clipped law returns the requested e
    /// (true, default) or use LIGGGHTS' beta(e) unchanged (false; then e comes out higher).
    bool calibrate_clipped = true;
    /// Coulomb cap on the whole tangential force, spring plus dashpot (true, default: |F_t| <=
    /// mu |F_n| always), or LIGGGHTS' test on the spring force only (false: while sticking, the
    /// dashpot may push |F_t| above mu |F_n|).
    bool cap_total_tangential = true;

    void validate() const {}  // every combination is valid
    /// LIGGGHTS 3.8 exactly: tensile end, beta(e), half-step dashpot, spring-only Coulomb test.
    [[nodiscard]] static Params liggghts() { return Params{true, NormalDamping::half_step, false, false}; }
  };

  HertzMindlin() : HertzMindlin(Params{}) {}
  explicit HertzMindlin(const Params& p) : p_(p) { p_.validate(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }

  /// Pair constants for materials @p a, @p b with interaction @p in (validated; messages name the
  /// bad value).
  [[nodiscard]] PairCoefficients coefficients(const Material& a, const Material& b, const Interaction& in) const {
    a.validate("HertzMindlin: material i");
    b.validate("HertzMindlin: material j");
    in.validate("HertzMindlin: interaction");
    PairCoefficients c;
    c.y_eff = effective_youngs_modulus(a, b);
    c.g_eff = effective_shear_modulus(a, b);
    const double liggghts = -2.0 * std::sqrt(5.0 / 6.0) * restitution_damping_factor(in.restitution);
    c.damp_t = liggghts;
    c.damp_n = (!p_.tensile && p_.calibrate_clipped) ? detail::clipped_damping_coefficient(in.restitution) : liggghts;
    c.gn_s = c.damp_n * std::sqrt(2.0 * c.y_eff);
    c.gt_s = c.damp_t * std::sqrt(8.0 * c.g_eff);
    c.kn_s = (4.0 / 3.0) * c.y_eff;
    c.kt_s = 8.0 * c.g_eff;
    c.mu = in.friction;
    c.mu_r = in.rolling_friction;
    c.eta_r = in.rolling_damping;
    return c;
  }

  /// Force of one touching contact (delta > 0), updating its history @p xi (docs/dem.md, "Contact law").
  [[nodiscard]] CFDDEM_DEM_INLINE ContactOutput evaluate(const PairCoefficients& c, const ContactInput& in,
                                                         History& xi, double dt) const noexcept {
    const double sq = std::sqrt(in.r_eff * in.delta);
    const double k_n = c.kn_s * sq;
    const double sqm = std::sqrt(sq * in.m_eff);
    const double gamma_n = c.gn_s * sqm;
    const double v_n = dot(in.v_rel, in.n);
    double f_n = k_n * in.delta - gamma_n * v_n;
    double k_n_eff = k_n;
    if (p_.damping == NormalDamping::pair_implicit) {
      // The pair-implicit law is the explicit one with stiffness and damping both divided by 1 + a;
      // report that stiffness (rolling laws read k_n delta as the elastic normal force).
      const double s = in.m_eff / (in.m_eff + 0.5 * dt * gamma_n);
      f_n *= s;
      k_n_eff *= s;
    }
    if (!p_.tensile) f_n = std::max(f_n, 0.0);

    // Tangential spring with history and Coulomb cap.
    const double k_t = c.kt_s * sq;
    const V3 v_t = in.v_rel - v_n * in.n + cross(in.n, in.omega_sum);
    xi += dt * v_t;
    xi -= dot(xi, in.n) * in.n;
    V3 f_t = -k_t * xi;
    const double f_cap = c.mu * std::abs(f_n);
    const double ft2 = norm2(f_t);
    const double gamma_t = c.gt_s * sqm;
    if (p_.cap_total_tangential) {
      // Cap spring + dashpot together (LAMMPS-style), so |F_t| <= mu |F_n| always holds. The spring
      // carries the whole capped force: shortening it only by the dashpot's share would preload it
      // along the slip whenever the dashpot alone exceeds the cap (see the file comment).
      f_t -= gamma_t * v_t;
      const double f2 = norm2(f_t);
      if (f2 > f_cap * f_cap) {
        f_t *= f_cap / std::sqrt(f2);
        xi = (-1.0 / k_t) * f_t;
      }
    } else if (ft2 > f_cap * f_cap) {  // LIGGGHTS: spring-only cap test, no dashpot while sliding
      f_t *= f_cap / std::sqrt(ft2);
      xi = (-1.0 / k_t) * f_t;
    } else {
      f_t -= gamma_t * v_t;
    }
    return ContactOutput{f_n * in.n + f_t, cross(in.n, f_t), f_n, k_n_eff};
  }

 private:
  Params p_;
};

}  // namespace cfddem::dem::contact

// SPDX-License-Identifier: MIT
/// @file time_step_limits.hpp  The DEM time-step limits of a set of materials and particle sizes:
/// Rayleigh time, undamped Hertz contact time, damped contact time and the stability limit of the
/// damped normal contact under velocity Verlet (docs/dem.md, "Time-step limits", has the derivation
/// and worked values); and the check that refuses a step above max_dt_fraction of the smallest.
///
/// Why a damping limit: the Rayleigh and contact times say nothing about the dashpot, and the
/// explicit (half-step) dashpot of a strongly damped law is unstable well below them (clipped and
/// calibrated, e = 0.05: one contact at 1 m/s already at 0.48 of the Rayleigh time of 1.4 mm glass).
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/material.hpp>
#include <cfddem/core/time_step.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/concepts.hpp>
#include <cfddem/dem/contact/hertz_mindlin.hpp>
#include <cfddem/dem/material_table.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace cfddem::dem {

/// omega_max t_c of an undamped Hertz impact: the tangent stiffness S_n = 2 Y* sqrt(R* delta) peaks
/// at delta_max, where energy conservation gives omega_max = sqrt(S_n / m*) = sqrt(15/8) v / delta_max,
/// and t_c = 2 I delta_max / v with I = 1.47164 (hertz_contact_time); so sqrt(15/8) 2 I = 4.03025.
inline constexpr double hertz_peak_omega_contact_time = 4.0302455284995430;

/// Name of a dashpot form, for messages.
[[nodiscard]] inline std::string_view damping_form_name(contact::NormalDamping form) noexcept {
  return form == contact::NormalDamping::half_step ? "half_step" : "pair_implicit";
}

/// Largest h = omega dt (omega = sqrt(S_n / m*) of one contact) that the engine admits for the
/// damped normal contact under velocity Verlet, with damping ratio @p zeta = gamma_n / (2 sqrt(S_n m*)):
/// - pair_implicit (force divided by 1 + zeta h): 2, for every zeta (one contact's linear bound);
/// - half_step (dashpot on the half-step velocity): 2 (sqrt(zeta^2 + 1/2) - zeta), the bound of a line
///   of equal contacts (a force chain, a column hit from above), whose fastest mode has sqrt(2) omega
///   and sqrt(2) zeta. One contact alone allows 2 (sqrt(zeta^2 + 1) - zeta), but poured beds with the
///   LIGGGHTS law blew up from 0.77 of that (docs/dem.md has both derivations and the runs).
[[nodiscard]] inline double damping_stability_limit(double zeta, contact::NormalDamping form) noexcept {
  if (form == contact::NormalDamping::pair_implicit) return 2.0;
  return 2.0 * (std::sqrt(zeta * zeta + 0.5) - zeta);
}

/// Damping ratio of a contact with coefficient @p damp_n (gamma_n = damp_n sqrt(S_n m*)): damp_n / 2,
/// the same at every overlap.
[[nodiscard]] inline double damping_ratio(double damp_n) noexcept { return 0.5 * damp_n; }

/// Damping limit of one type pair [s]: damping_stability_limit / omega_max, with omega_max at the
/// peak overlap of an undamped impact at @p v_impact (damping only lowers that overlap, and omega
/// grows as v^(1/5)).
[[nodiscard]] inline double damping_time_limit(double m_eff, double r_eff, double y_eff, double damp_n,
                                               contact::NormalDamping form, double v_impact) {
  return damping_stability_limit(damping_ratio(damp_n), form) * hertz_contact_time(m_eff, r_eff, y_eff, v_impact) /
         hertz_peak_omega_contact_time;
}

/// The limits for the smallest radius of each particle type, @p min_radius[t] (INFINITY: no
/// particle of type t), with pair constants @p coeff (type_count^2, row-major), dashpot @p form and
/// impact speed @p v_impact; each contact limit is the minimum over the type pairs present and
/// over each type against the wall type. All zero ("none") without particles.
[[nodiscard]] inline TimeStepLimits compute_time_step_limits(const MaterialTable& materials,
                                                             const std::vector<contact::PairCoefficients>& coeff,
                                                             contact::NormalDamping form, double v_impact, int wall_type,
                                                             const std::vector<double>& min_radius) {
  TimeStepLimits L;
  L.rayleigh = L.hertz = L.collision = L.damping = INFINITY;
  const int nt = materials.type_count();
  const bool clip = false;  // the LIGGGHTS (tensile) law's contact time: the shorter, safer one
  auto mass_of = [&](int t, double r) { return materials.material(t).density * 4.0 / 3.0 * pi * r * r * r; };
  auto pair = [&](double m_eff, double r_eff, int a, int b) {
    const contact::PairCoefficients& c = coeff[static_cast<std::size_t>(a * nt + b)];
    const double e = materials.interaction(a, b).restitution;
    L.hertz = std::min(L.hertz, hertz_contact_time(m_eff, r_eff, c.y_eff, v_impact));
    L.collision = std::min(L.collision, integrate_hertz_collision(m_eff, r_eff, c.y_eff, e, v_impact, clip).duration);
    const double d = damping_time_limit(m_eff, r_eff, c.y_eff, c.damp_n, form, v_impact);
    if (d < L.damping) {
      L.damping = d;
      L.damping_ratio = damping_ratio(c.damp_n);
    }
  };
  bool any = false;
  for (int a = 0; a < nt; ++a) {
    const double ra = min_radius[static_cast<std::size_t>(a)];
    if (!std::isfinite(ra)) continue;
    any = true;
    const double ma = mass_of(a, ra);
    L.rayleigh = std::min(L.rayleigh, rayleigh_time(ra, materials.material(a)));
    pair(ma, ra, a, wall_type);  // against a wall: R* = r, m* = m
    for (int b = a; b < nt; ++b) {
      const double rb = min_radius[static_cast<std::size_t>(b)];
      if (!std::isfinite(rb)) continue;
      pair(effective_mass(ma, mass_of(b, rb)), effective_radius(ra, rb), a, b);
    }
  }
  if (!any) return TimeStepLimits{};
  L.smallest = std::min({L.rayleigh, L.hertz, L.collision, L.damping});
  L.smallest_name = L.smallest == L.rayleigh ? "rayleigh"
                    : L.smallest == L.hertz  ? "hertz"
                    : L.smallest == L.collision ? "collision"
                                                : "damping";
  return L;
}

/// Throws InvalidArgument when @p dt > @p max_dt_fraction x L.smallest, naming the limit, its value
/// and the remedy (for the damping limit also zeta, the dashpot @p form and the impact speed).
inline void check_time_step(double dt, double max_dt_fraction, const TimeStepLimits& L, contact::NormalDamping form,
                            double v_impact) {
  if (L.smallest <= 0.0) return;
  const double allowed = max_dt_fraction * L.smallest;
  if (dt <= allowed) return;
  using cfddem::detail::format_value;
  std::string msg = "Engine: dt = " + format_value(dt) + " s exceeds max_dt_fraction " + format_value(max_dt_fraction) +
                    " x " + L.smallest_name + (L.smallest_name == "damping" ? " limit " : " time ") + format_value(L.smallest) + " s = " + format_value(allowed) + " s";
  if (L.smallest_name == "damping") {
    msg += " (stability of the " + std::string(damping_form_name(form)) + " normal dashpot with damping ratio zeta = " +
           format_value(L.damping_ratio) + " at the peak overlap of a " + format_value(v_impact) +
           " m/s impact, EngineParams::expected_impact_speed; docs/dem.md); lower dt";
    if (form == contact::NormalDamping::half_step) msg += ", use NormalDamping::pair_implicit (admitted up to omega dt = 2)";
    if (max_dt_fraction < 1.0) msg += " or raise EngineParams::max_dt_fraction (at most 1)";
  } else {
    msg += "; lower dt or raise EngineParams::max_dt_fraction";
  }
  throw InvalidArgument(msg);
}

}  // namespace cfddem::dem

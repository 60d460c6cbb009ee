// SPDX-License-Identifier: MIT
/// @file time_step.hpp  Time-step limits: Rayleigh time, Hertz contact time (analytic and from a
/// two-body integration of the damped law), Courant number (docs/reference.md section 11).
#pragma once

#include <cfddem/core/constants.hpp>
#include <cfddem/core/material.hpp>
#include <cfddem/core/validate.hpp>

#include <algorithm>
#include <cmath>

namespace cfddem {

/// Rayleigh time T_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766) [s]: the transit time of a Rayleigh
/// surface wave across a sphere of radius r, the usual upper bound for the DEM step.
[[nodiscard]] inline double rayleigh_time(double radius, const Material& m) {
  require_positive("rayleigh_time", "radius", radius, "m");
  m.validate("rayleigh_time: material");
  return pi * radius * std::sqrt(m.density / m.shear_modulus()) / (0.1631 * m.poisson_ratio + 0.8766);
}

/// Largest overlap of an undamped Hertz impact, delta_max = (15 m* v^2 / (16 Y* sqrt(R*)))^(2/5) [m].
[[nodiscard]] inline double hertz_max_overlap(double m_eff, double r_eff, double y_eff, double v_impact) noexcept {
  return std::pow(15.0 * m_eff * v_impact * v_impact / (16.0 * y_eff * std::sqrt(r_eff)), 0.4);
}

/// Undamped Hertz contact duration [s]: t_c = 2 I delta_max / v with I = int_0^1 dx / sqrt(1 - x^(5/2))
/// = Gamma(7/5) Gamma(1/2) / Gamma(9/10) = 1.47164 (Johnson, Contact Mechanics, 11.2); equals 2.8683 (m*^2/(R* Y*^2 v))^(1/5).
[[nodiscard]] inline double hertz_contact_time(double m_eff, double r_eff, double y_eff, double v_impact) {
  require_positive("hertz_contact_time", "v_impact", v_impact, "m/s");
  constexpr double two_i = 2.0 * 1.4716375921623530;  // Gamma(7/5) Gamma(1/2) / Gamma(9/10)
  return two_i * hertz_max_overlap(m_eff, r_eff, y_eff, v_impact) / v_impact;
}

/// Result of integrating one head-on collision of the damped Hertz law.
struct CollisionResult {
  double duration = 0.0;     ///< time from first touch to separation [s]
  double restitution = 0.0;  ///< -v_out / v_in [-]
  double max_overlap = 0.0;  ///< [m]
};

/// Head-on collision of the damped Hertz normal law F = k_n delta - gamma_n v_n (docs/reference.md section 11:
/// k_n = 4/3 Y* sqrt(R* delta), gamma_n = -2 sqrt(5/6) beta sqrt(2 Y* sqrt(R* delta) m*)), integrated with
/// classical RK4 at @p steps_per_hertz_time steps per undamped contact time. This is the reference
/// that the engine's time integration is measured against, and it gives the damped contact time
/// used as a time-step limit. @p clip_tensile: the normal force is clipped at zero (cfddem's default)
/// instead of turning tensile near separation (LIGGGHTS's default).
[[nodiscard]] inline CollisionResult integrate_hertz_collision(double m_eff, double r_eff, double y_eff,
                                                               double restitution, double v_impact,
                                                               bool clip_tensile = false,
                                                               int steps_per_hertz_time = 20000) {
  require_positive("integrate_hertz_collision", "m_eff", m_eff, "kg");
  require_positive("integrate_hertz_collision", "r_eff", r_eff, "m");
  require_positive("integrate_hertz_collision", "y_eff", y_eff, "Pa");
  require_in_range("integrate_hertz_collision", "restitution", restitution, "", 0.0, Bound::open, 1.0, Bound::closed);
  require_positive("integrate_hertz_collision", "v_impact", v_impact, "m/s");
  const double beta = restitution_damping_factor(restitution);
  const double c_damp = -2.0 * std::sqrt(5.0 / 6.0) * beta;
  // State: overlap delta and its rate w = d(delta)/dt = -v_n (positive on approach).
  auto accel = [&](double delta, double w) {
    if (delta <= 0.0) return 0.0;
    const double sq = std::sqrt(r_eff * delta);
    const double k_n = 4.0 / 3.0 * y_eff * sq;
    const double gamma_n = c_damp * std::sqrt(2.0 * y_eff * sq * m_eff);
    double f = k_n * delta + gamma_n * w;  // repulsive force magnitude (v_n = -w)
    if (clip_tensile) f = std::max(f, 0.0);
    return -f / m_eff;
  };
  const double h = hertz_contact_time(m_eff, r_eff, y_eff, v_impact) / steps_per_hertz_time;
  double delta = 0.0, w = v_impact, t = 0.0, dmax = 0.0;
  const long max_steps = 1000L * steps_per_hertz_time;  // damped contacts last < ~3 t_c for e > 1e-3
  for (long n = 0; n < max_steps; ++n) {
    const double k1d = w, k1w = accel(delta, w);
    const double k2d = w + 0.5 * h * k1w, k2w = accel(delta + 0.5 * h * k1d, w + 0.5 * h * k1w);
    const double k3d = w + 0.5 * h * k2w, k3w = accel(delta + 0.5 * h * k2d, w + 0.5 * h * k2w);
    const double k4d = w + h * k3w, k4w = accel(delta + h * k3d, w + h * k3w);
    const double d_new = delta + h / 6.0 * (k1d + 2 * k2d + 2 * k3d + k4d);
    const double w_new = w + h / 6.0 * (k1w + 2 * k2w + 2 * k3w + k4w);
    if (d_new <= 0.0 && n > 0) {
      const double frac = delta / (delta - d_new);  // linear interpolation of the zero crossing
      t += frac * h;
      const double w_sep = w + frac * (w_new - w);
      return {t, -w_sep / v_impact, dmax};
    }
    delta = d_new;
    w = w_new;
    t += h;
    dmax = std::max(dmax, delta);
    if (clip_tensile && w < 0.0 && accel(delta, w) == 0.0) {
      // Force clipped to zero with the surfaces receding: they coast apart at constant speed.
      return {t + delta / (-w), -w / v_impact, dmax};
    }
  }
  throw NumericalError("integrate_hertz_collision: no separation within 1000 Hertz times (restitution " +
                       detail::format_value(restitution) + ")");
}

/// Cell Courant number C = |u| dt / dx [-].
[[nodiscard]] inline double courant_number(double speed, double dt, double dx) noexcept { return speed * dt / dx; }

/// Largest time step for Courant number @p courant_max at speed @p speed and spacing @p dx [s].
[[nodiscard]] inline double courant_time_step(double speed, double dx, double courant_max) {
  require_positive("courant_time_step", "dx", dx, "m");
  require_positive("courant_time_step", "courant_max", courant_max, "");
  if (speed <= 0.0) return INFINITY;
  return courant_max * dx / speed;
}

}  // namespace cfddem

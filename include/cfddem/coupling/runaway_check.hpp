// SPDX-License-Identifier: MIT
/// @file runaway_check.hpp  The coupler's per-coupling-step bound on particle speeds (docs/stability.md
/// "Runaway particles"): an unstable coupling can accelerate beads to speeds nothing in the scene
/// could give them while every number stays finite (a duct-cavity bed at a coupling interval of one
/// DEM step shot beads out at 7.5 m/s in a 0.06 m/s flow). A particle moved by the fluid, by its
/// weight and by contacts is bounded by
///
///   |v_p| <= factor (U_max + |m_p - rho_f V_p| |g| / beta_p + max(v0_max, v_impact)),
///
/// U_max the fastest fluid cell at the coupling instant, the second term the particle's terminal slip
/// under its net weight with its current drag coefficient beta_p (the speed at which drag balances
/// weight minus buoyancy; skipped where beta_p = 0: no drag, no bound), v0_max the fastest particle
/// when the coupler started and v_impact the impact speed the DEM's time step was sized for (dem::
/// EngineParams::expected_impact_speed, where the engine has one): the speeds the user said beads may
/// reach on their own. Contacts redistribute kinetic energy: head-on between equal beads a bead
/// leaves at most as fast as the fastest bead it meets, a light bead struck by a much heavier one at
/// up to twice its speed; `factor` = 3 (CouplerParams::runaway_speed_factor) covers that with a margin.
/// Approximation named: the bound holds for quasi-steady drag; an impulsive start or a pressure-gradient
/// or added-mass force accelerates a particle towards the fluid's velocity, which U_max covers.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/coupling/finiteness_check.hpp>

#include <cmath>
#include <cstdint>
#include <span>
#include <string>

namespace cfddem::coupling {

/// What the bound is made of (SI).
struct SpeedBound {
  double factor = 3.0;      ///< [-]; 0 disables the check
  double fluid_max = 0.0;   ///< U_max [m/s]
  double initial_max = 0.0; ///< v0_max [m/s]
  double impact_speed = 0.0; ///< v_impact [m/s] (0 when the DEM states none)
  double gravity = 0.0;     ///< |g| [m/s^2]
  double rho_f = 0.0;       ///< [kg/m^3]
  /// The bound for one particle of mass @p m [kg], volume @p vol [m^3] and drag coefficient @p beta
  /// [kg/s]; infinite where beta = 0.
  [[nodiscard]] double of(double m, double vol, double beta) const noexcept {
    if (!(beta > 0.0)) return INFINITY;
    return factor * (fluid_max + std::abs(m - rho_f * vol) * gravity / beta + own_speed());
  }
  /// max(v0_max, v_impact) [m/s]
  [[nodiscard]] double own_speed() const noexcept { return initial_max > impact_speed ? initial_max : impact_speed;
  }
};

/// Throws NumericalError for the first particle faster than its bound, naming the coupling step,
/// time, particle id, its speed and each part of the bound. One pass, no allocation unless it throws.
inline void check_particle_speeds(const Vec3Field& v, const ScalarField& m, const ScalarField& vol, const ScalarField& beta,
                                  std::span<const std::int64_t> ids, const SpeedBound& b, const CheckContext& c) {
  if (!(b.factor > 0.0)) return;
  for (Index p = 0; p < v.cols(); ++p) {
    const double s = v.col(p).norm(), bound = b.of(m[p], vol[p], beta[p]);
    if (s <= bound) continue;
    const double term = beta[p] > 0.0 ? std::abs(m[p] - b.rho_f * vol[p]) * b.gravity / beta[p] : 0.0;
    throw NumericalError(
        detail::where(c) + ": particle " + std::to_string(ids[static_cast<std::size_t>(p)]) + " moves at " +
        cfddem::detail::format_value(s) + " m/s, above the bound " + cfddem::detail::format_value(bound) + " m/s = " +
        cfddem::detail::format_value(b.factor) + " x (fastest fluid " + cfddem::detail::format_value(b.fluid_max) +
        " m/s + terminal slip under its net weight " + cfddem::detail::format_value(term) +
        " m/s + the larger of the fastest particle at the start, " + cfddem::detail::format_value(b.initial_max) +
        " m/s, and the DEM's expected impact speed, " + cfddem::detail::format_value(b.impact_speed) +
        " m/s): the coupling is unstable at these settings (docs/stability.md, \"Runaway particles\" and the "
        "stability map), or the scene moves beads faster than the DEM was told (raise its expected impact "
        "speed); Coupler::Params::runaway_speed_factor = 0 runs without the check");
  }
}

}  // namespace cfddem::coupling

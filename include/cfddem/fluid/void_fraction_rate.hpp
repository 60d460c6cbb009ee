// SPDX-License-Identifier: MIT
/// @file void_fraction_rate.hpp  Which d eps_f/dt a fluid's continuity equation uses (the choice; the
/// Cartesian solvers' particle-flux form is in fluid/cartesian/void_fraction_rate.hpp). A fluid that
/// offers the choice reports it with `VoidFractionRate void_fraction_rate() const`; the coupler's
/// time-step advice judges the finite difference at short coupling intervals (docs/stability.md).
#pragma once

#include <string_view>

namespace cfddem::fluid {

/// d eps_f/dt in d eps_f/dt + div(eps_f U) = 0 (docs/fluid.md "The void-fraction rate";
/// CFDEMcoupling's useDDTvoidfraction "a", "b", "off", docs/reference.md).
enum class VoidFractionRate {
  particle_flux,      ///< div((1 - eps_f) U_s): the solid phase's continuity, smooth in time
  finite_difference,  ///< (eps^{n+1} - eps^n) / dt: steps of the particle-to-cell map become spikes / dt
  none,               ///< 0: the fluid does not see the volume the particles displace
};

[[nodiscard]] constexpr std::string_view to_string(VoidFractionRate r) noexcept {
  return r == VoidFractionRate::finite_difference ? "finite_difference"
         : r == VoidFractionRate::particle_flux   ? "particle_flux"
                                                  : "none";
}

}  // namespace cfddem::fluid

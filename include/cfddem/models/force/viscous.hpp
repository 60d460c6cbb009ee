// SPDX-License-Identifier: MIT
/// @file viscous.hpp  Viscous (deviatoric) stress-divergence force F = V_p div(tau).
#pragma once

#include <cfddem/models/force/concepts.hpp>

namespace cfddem::force {

/// Viscous force of model A (CFDEMcoupling viscForce, docs/reference.md 4.2):
///   F = V_p (div tau)      with tau the laminar deviatoric stress, div tau in N/m^3
///                          (for incompressible flow div tau = mu lap u_f).
/// CFDEM's divTau field is minus this divergence; the sign here is the physical one (F along mu lap u).
struct Viscous {
  static constexpr std::string_view name = "viscous";
  static constexpr bool needs_viscous_stress = true;
  [[nodiscard]] Vec3 force(const ForceInput& in) const noexcept { return in.particle_volume() * in.div_tau; }
};
static_assert(ForceLaw<Viscous>);

}  // namespace cfddem::force

// SPDX-License-Identifier: MIT
/// @file pressure_gradient.hpp  Pressure-gradient force (model A): F = -V_p grad p.
#pragma once

#include <cfddem/models/force/concepts.hpp>

namespace cfddem::force {

/// Pressure-gradient force of model A (Zhou et al. 2010; CFDEMcoupling gradPForce without added mass):
///   F = -V_p grad p        [N], grad p the real (not kinematic) pressure gradient [Pa/m].
/// IncludesHydrostatic says whether the fluid pressure contains the hydrostatic head rho_f g.x (the
/// fluid carries gravity, fluid::Quiescent): then this force already holds Archimedes' buoyancy, and
/// a ForceSet that also lists Buoyancy fails to compile (buoyancy counted twice). With a dynamic
/// pressure (the fluid carries no gravity, fluid::Piso and fluid::CollocatedPiso), use
/// PressureGradient<false> together with Buoyancy. The coupler compares IncludesHydrostatic with the
/// fluid's own declaration (fluid::PressureMeaning) and does not compile a pairing that disagrees.
/// Model B does not use this force (docs/reference.md 4.5). The added-mass share (CFDEM's useAddedMass) is
/// VirtualMass's job here.
template <bool IncludesHydrostatic = true>
struct PressureGradient {
  static constexpr std::string_view name = "pressure_gradient";
  static constexpr bool needs_pressure_gradient = true;
  static constexpr bool provides_buoyancy = IncludesHydrostatic;
  static constexpr bool expects_hydrostatic_pressure = IncludesHydrostatic;
  [[nodiscard]] Vec3 force(const ForceInput& in) const noexcept { return -in.particle_volume() * in.grad_p; }
};
static_assert(ForceLaw<PressureGradient<true>>);
static_assert(ForceLaw<PressureGradient<false>>);

}  // namespace cfddem::force

// SPDX-License-Identifier: MIT
/// @file composition_checks.hpp  Compile-time checks of a Coupler's composition: the fluid has every
/// query the force models read, and the pressure a pressure-gradient model assumes is the one the
/// fluid has. Each failure is a static_assert sentence that says what to use instead.
#pragma once

#include <cfddem/coupling/force_set.hpp>
#include <cfddem/fluid/concepts.hpp>
#include <cfddem/models/force/concepts.hpp>

namespace cfddem::coupling::detail {

/// Model M's assumption about the pressure against the fluid's declaration (fluid::PressureMeaning).
template <class Fluid, class M>
constexpr bool pressure_meaning_matches() {
  if constexpr (force::needs_pressure_gradient_v<M>) {
    static_assert(fluid::PressureMeaning<Fluid>,
                  "Coupler: a force model reads the pressure gradient, but the fluid does not declare what its "
                  "pressure holds: give the fluid `static constexpr bool pressure_includes_hydrostatic` (true: p "
                  "contains the hydrostatic head; false: the dynamic pressure of a fluid without gravity); for "
                  "fluid::Prescribed, give it to the Field (fluid::PressureMeaning)");
    if constexpr (fluid::PressureMeaning<Fluid>) {
      constexpr bool fluid_hydrostatic = Fluid::pressure_includes_hydrostatic;
      constexpr bool model_hydrostatic = force::expects_hydrostatic_pressure_v<M>;
      static_assert(fluid_hydrostatic || !model_hydrostatic,
                    "Coupler: force::PressureGradient<true> (a pressure that includes the hydrostatic head) over a "
                    "fluid whose pressure is dynamic (pressure_includes_hydrostatic = false: fluid::Piso and "
                    "fluid::CollocatedPiso carry no gravity): the particles would get no buoyancy. Use "
                    "force::PressureGradient<false> together with force::Buoyancy");
      static_assert(!fluid_hydrostatic || model_hydrostatic,
                    "Coupler: force::PressureGradient<false> (a dynamic pressure) over a fluid whose pressure "
                    "includes the hydrostatic head (pressure_includes_hydrostatic = true: fluid::Quiescent): its "
                    "gradient already holds the buoyancy. Use force::PressureGradient<true> and no force::Buoyancy");
    }
  }
  return true;
}

template <class Fluid, class Forces>
struct CompositionCheck;

/// Instantiated by Coupler<Fluid, Dem, ForceSet<Ms...>, ...>; value is true when every check passes.
template <class Fluid, class... Ms>
struct CompositionCheck<Fluid, ForceSet<Ms...>> {
  using Forces = ForceSet<Ms...>;
  static_assert(!Forces::needs_pressure_gradient || fluid::PressureGradientQuery<Fluid>,
                "Coupler: a force model of the ForceSet reads the pressure gradient (needs_pressure_gradient: "
                "force::PressureGradient) but the fluid has no pressure_gradient_at(x) (fluid::PressureGradientQuery)");
  static_assert(!Forces::needs_vorticity || fluid::VorticityQuery<Fluid>,
                "Coupler: a force model of the ForceSet reads the vorticity (needs_vorticity: the shear lift laws) "
                "but the fluid has no vorticity_at(x) (fluid::VorticityQuery)");
  static_assert(!Forces::needs_fluid_acceleration || fluid::AccelerationQuery<Fluid>,
                "Coupler: a force model of the ForceSet reads the fluid acceleration (needs_fluid_acceleration: "
                "force::VirtualMass) but the fluid has no acceleration_at(x) (fluid::AccelerationQuery)");
  static_assert(!Forces::needs_viscous_stress || fluid::ViscousStressQuery<Fluid>,
                "Coupler: a force law of the ForceSet reads the viscous stress (force::Viscous) but the fluid "
                "solver has no viscous_stress_divergence_at(x) (fluid::ViscousStressQuery)");
  static constexpr bool value = (pressure_meaning_matches<Fluid, Ms>() && ...);
};

}  // namespace cfddem::coupling::detail

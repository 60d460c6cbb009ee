// SPDX-License-Identifier: MIT
/// @file concepts.hpp  The ForceLaw concept (explicit fluid forces on a particle) and its input.
#pragma once

#include <cfddem/core/arithmetic.hpp>
#include <cfddem/core/constants.hpp>
#include <cfddem/core/types.hpp>

#include <concepts>
#include <string_view>
#include <type_traits>

namespace cfddem::force {

/// Everything an explicit force law may read for one particle. A ForceSet fills only the fields
/// that one of its models asks for (the needs_* flags below); the others keep their defaults.
/// All SI; vectors in the global frame.
struct ForceInput {
  double d = 1e-3;                          ///< primary particle diameter [m]
  double volume = 0.0;                      ///< particle volume [m^3] (0: use pi d^3 / 6)
  Vec3 u_r = Vec3::Zero();                  ///< slip u_f - u_p [m/s]
  double eps_f = 1.0;                       ///< fluid volume fraction [-]
  double rho_f = 1000.0;                    ///< fluid density [kg/m^3]
  double nu = 1e-6;                         ///< kinematic viscosity [m^2/s]
  Vec3 vorticity = Vec3::Zero();            ///< fluid vorticity curl u_f at the particle [1/s]   (needs_vorticity)
  Vec3 spin = Vec3::Zero();                 ///< particle angular velocity [rad/s]                (needs_spin)
  Vec3 grad_p = Vec3::Zero();               ///< pressure gradient [Pa/m] (real, not kinematic)    (needs_pressure_gradient)
  Vec3 div_tau = Vec3::Zero();              ///< divergence of the viscous stress [N/m^3]         (needs_viscous_stress)
  Vec3 fluid_acceleration = Vec3::Zero();   ///< material derivative Du_f/Dt [m/s^2]               (needs_fluid_acceleration)

  /// The particle volume the forces use.
  [[nodiscard]] double particle_volume() const noexcept {
    return volume > 0.0 ? volume : pi * d * d * d / 6.0;
  }
};

/// An explicit force law. A model that reads the pressure gradient (needs_pressure_gradient) also
/// declares `static constexpr bool expects_hydrostatic_pressure`: whether the pressure it is given
/// must include the hydrostatic head; the coupler compares it with what the fluid's pressure holds
/// (fluid::PressureMeaning) at compile time. A ForceSet reports which requirement a candidate misses.
///
/// Requirements (one per line):
template <class M>
concept ForceLaw = requires(const M m, const ForceInput& in) {
  { M::name } -> std::convertible_to<std::string_view>;  // for logs and output headers
  { m.force(in) } noexcept -> std::same_as<Vec3>;         // force on the particle [N] (a Vec3, not an Eigen expression)
} && (!requires { requires M::needs_pressure_gradient; } || requires {
  { M::expects_hydrostatic_pressure } -> std::convertible_to<bool>;  // a grad p reader says which pressure it assumes
});

// Input flags. A model declares `static constexpr bool needs_vorticity = true;` (etc.) for each
// input it reads; a missing flag means false. The traits below read them for the ForceSet.
template <class M> inline constexpr bool needs_vorticity_v = requires { requires M::needs_vorticity; };
template <class M> inline constexpr bool needs_spin_v = requires { requires M::needs_spin; };
template <class M> inline constexpr bool needs_pressure_gradient_v = requires { requires M::needs_pressure_gradient; };
template <class M> inline constexpr bool needs_viscous_stress_v = requires { requires M::needs_viscous_stress; };
template <class M> inline constexpr bool needs_fluid_acceleration_v = requires { requires M::needs_fluid_acceleration; };
/// The model's force contains the Archimedes (hydrostatic) buoyancy.
template <class M> inline constexpr bool provides_buoyancy_v = requires { requires M::provides_buoyancy; };
/// A do-nothing model (odeint's null_observer idea): the ForceSet skips it at compile time.
template <class M> inline constexpr bool is_noop_v = requires { requires M::is_noop; };
/// The model adds a particle-inertia (added-mass) coefficient the DEM integrates as extra mass.
template <class M>
inline constexpr bool has_added_mass_v = requires(const M m, const ForceInput& in) {
  { m.added_mass(in) } noexcept -> Arithmetic;
};
/// The pressure a grad p reader assumes (see ForceLaw): true = with the hydrostatic head.
template <class M> inline constexpr bool expects_hydrostatic_pressure_v = requires { requires M::expects_hydrostatic_pressure; };

/// The do-nothing force model.
struct NoOp {
  static constexpr std::string_view name = "no_op";
  static constexpr bool is_noop = true;
  [[nodiscard]] Vec3 force(const ForceInput&) const noexcept { return Vec3::Zero(); }
};
static_assert(ForceLaw<NoOp>);
static_assert(std::is_empty_v<NoOp>);

}  // namespace cfddem::force

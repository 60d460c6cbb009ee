// SPDX-License-Identifier: MIT
/// @file virtual_mass.hpp  Virtual (added) mass: the fluid-acceleration part as a force, the
/// particle-inertia part as an effective mass for the DEM.
#pragma once

#include <cfddem/core/validate.hpp>
#include <cfddem/models/force/concepts.hpp>

namespace cfddem::force {

/// Added mass (Auton, Hunt & Prud'homme 1988; docs/reference.md 4.3, 9.3). The full force
///   C_add rho_f V_p (Du_f/Dt - dv_p/dt)
/// is split: force() returns the fluid-acceleration part C_add rho_f V_p Du_f/Dt, and added_mass()
/// returns m_add = C_add rho_f V_p [kg], which the coupler hands to the DEM so that it integrates
/// dv/dt = f / (m + m_add) (LIGGGHTS's CAddRhoFluid X = m_add / m = C_add rho_f / rho_p).
/// C_add = 0.5 for a sphere. CFDEMcoupling-PUBLIC's DU/Dt uses the superficial flux (docs/reference.md 4.3);
/// here Du_f/Dt is whatever the fluid supplies as the material derivative.
struct VirtualMass {
  static constexpr std::string_view name = "virtual_mass";
  static constexpr bool needs_fluid_acceleration = true;
  struct Params {
    double c_add = 0.5;  ///< added-mass coefficient [-]
    void validate() const {
      require_in_range("VirtualMass::Params", "c_add", c_add, "", 0.0, Bound::closed, 10.0, Bound::closed,
                       "0.5 for a sphere");
    }
  };
  VirtualMass() : VirtualMass(Params{}) {}
  explicit VirtualMass(const Params& p) : p_(p) { p_.validate(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }

  [[nodiscard]] Vec3 force(const ForceInput& in) const noexcept {
    return p_.c_add * in.rho_f * in.particle_volume() * in.fluid_acceleration;
  }
  /// Particle-inertia share: extra mass the DEM adds to the particle's own [kg].
  [[nodiscard]] double added_mass(const ForceInput& in) const noexcept {
    return p_.c_add * in.rho_f * in.particle_volume();
  }
  /// LIGGGHTS's CAddRhoFluid ratio X = C_add rho_f / rho_p [-].
  [[nodiscard]] double mass_ratio(double rho_f, double rho_p) const noexcept { return p_.c_add * rho_f / rho_p; }

 private:
  Params p_;
};
static_assert(ForceLaw<VirtualMass>);
static_assert(has_added_mass_v<VirtualMass>);

}  // namespace cfddem::force

// SPDX-License-Identifier: MIT
/// @file buoyancy.hpp  Archimedes buoyancy F = -rho_f V_p g.
#pragma once

#include <cfddem/core/gravity.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/models/force/concepts.hpp>

namespace cfddem::force {

/// Archimedes: F = -rho_f V_p g (CFDEMcoupling Archimedes without its scaleDrag quirk).
/// Use it when the fluid pressure is dynamic (no hydrostatic head). A ForceSet listing it together
/// with PressureGradient<true> (hydrostatic pressure) does not compile: buoyancy would count twice.
/// Its gravity defaults to cfddem::default_gravity(); the coupler refuses one that differs from the
/// DEM's or the fluid's (core/gravity.hpp).
struct Buoyancy {
  static constexpr std::string_view name = "buoyancy";
  static constexpr bool provides_buoyancy = true;
  struct Params {
    Vec3 gravity = default_gravity();  ///< gravitational acceleration [m/s^2]
    void validate() const {
      require(gravity.allFinite(), "Buoyancy::Params", "gravity must be finite");
    }
  };
  Buoyancy() : Buoyancy(Params{}) {}
  explicit Buoyancy(const Params& p) : p_(p) { p_.validate(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }
  [[nodiscard]] Vec3 force(const ForceInput& in) const noexcept {
    return -in.rho_f * in.particle_volume() * p_.gravity;
  }

 private:
  Params p_;
};
static_assert(ForceLaw<Buoyancy>);

}  // namespace cfddem::force

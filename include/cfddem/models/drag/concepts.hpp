// SPDX-License-Identifier: MIT
/// @file concepts.hpp  The DragLaw concept and its input: the implicit momentum-exchange coefficient
/// beta of one particle, with F = beta (u_f - u_p).
#pragma once

#include <cfddem/core/arithmetic.hpp>
#include <cfddem/core/constants.hpp>
#include <cfddem/core/types.hpp>

#include <concepts>
#include <string_view>

namespace cfddem::drag {

/// Local state of one particle as a drag law sees it. All SI.
///
/// Preconditions (not checked per call, the kernels are noexcept and branch-free where possible):
/// d > 0, rho_f > 0, nu > 0, eps_f in (0, 1]. Each law clamps eps_f to its own documented range.
struct DragInput {
  double d = 1e-3;                 ///< primary particle diameter [m]
  Vec3 u_r = Vec3::Zero();         ///< slip velocity u_f - u_p [m/s] (fluid minus particle, always)
  double eps_f = 1.0;              ///< fluid volume fraction at the particle [-]
  double rho_f = 1000.0;           ///< fluid density [kg/m^3]
  double nu = 1e-6;                ///< fluid kinematic viscosity [m^2/s]
};

/// A drag law: a plain struct with a static name and a const noexcept beta(). A ForceSet lists at
/// most one (two would be summed, each already being the whole drag): drag::Sum<A, B> says a sum is
/// meant. A ForceSet reports which requirement a candidate misses.
///
/// Requirements (one per line):
template <class M>
concept DragLaw = requires(const M m, const DragInput& in) {
  { M::name } -> std::convertible_to<std::string_view>;  // for logs and output headers
  { m.beta(in) } noexcept -> Arithmetic;                  // F = beta (u_f - u_p), beta >= 0 [kg/s]; noexcept: called in OpenMP loops
};

/// The force of a drag law on the particle, F = beta (u_f - u_p) [N]. Constrained on DragLaw so that
/// passing a type that is not a drag law fails with the concept's name in the diagnostic.
template <DragLaw D>
[[nodiscard]] inline Vec3 force(const D& law, const DragInput& in) noexcept {
  return static_cast<double>(law.beta(in)) * in.u_r;
}

/// Stokes drag of an isolated sphere, 3 pi mu d [kg/s]: the Re -> 0, eps_f -> 1 limit of every law.
[[nodiscard]] inline double stokes_beta(double d, double rho_f, double nu) noexcept {
  return 3.0 * pi * rho_f * nu * d;
}

/// Particle volume pi d^3 / 6 [m^3].
[[nodiscard]] inline double sphere_volume(double d) noexcept { return pi * d * d * d / 6.0; }

namespace detail {
/// Placeholder used to check the concept itself (OpenLB style): the smallest type that models it.
struct DragPlaceholder {
  static constexpr std::string_view name = "placeholder";
  double beta(const DragInput&) const noexcept { return 0.0; }
};
static_assert(DragLaw<DragPlaceholder>);
}  // namespace detail

}  // namespace cfddem::drag

// SPDX-License-Identifier: MIT
/// @file concepts.hpp  The FluidSolver concept: what the coupler needs from a fluid solver.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/fluid/grid.hpp>

#include <concepts>
#include <span>
#include <string_view>

namespace cfddem::fluid {

/// Requirements of a fluid solver seen by the coupler. Fields are interstitial velocity U [m/s],
/// kinematic pressure p [m^2/s^2]; coupling inputs are per cell (flat index i + nx (j + ny k)).
template <class F>
concept FluidSolver = requires(F f, const F cf, const Vec3& x, double dt) {
  { F::name } -> std::convertible_to<std::string_view>;       // for logs and output headers
  { cf.cells() } -> std::same_as<CellGridView>;               // plain grid description (origin, h, counts, mask, volumes)
  { cf.locate(x) } -> std::same_as<Index>;                    // flat cell index of x, -1 outside the domain
  { cf.velocity_at(x) } -> std::same_as<Vec3>;                // U at x [m/s], trilinear (linear fields exact)
  { cf.pressure_gradient_at(x) } -> std::same_as<Vec3>;       // grad p at x [m/s^2] (kinematic)
  { cf.vorticity_at(x) } -> std::same_as<Vec3>;               // curl U at x [1/s]
  { cf.acceleration_at(x) } -> std::same_as<Vec3>;            // DU/Dt = dU/dt + (U.grad)U at x [m/s^2]
  { cf.density() } -> std::same_as<double>;                   // rho [kg/m^3]
  { cf.viscosity() } -> std::same_as<double>;                 // nu [m^2/s]
  { f.void_fraction() } -> std::same_as<std::span<double>>;   // eps_f per cell, written by the coupler before step()
  { f.exchange_coefficient() } -> std::same_as<std::span<double>>;  // Ksl per cell [kg/(m^3 s)], implicit
  { f.particle_velocity() } -> std::same_as<Vec3Field&>;      // Us per cell [m/s]
  { f.force_density() } -> std::same_as<Vec3Field&>;          // explicit force on the fluid per cell [N/m^3]
  { f.step(dt) };                                             // advance one fluid step of dt [s]
  { cf.max_dt() } -> std::same_as<double>;                    // largest allowed dt now [s]
  { cf.time() } -> std::same_as<double>;                      // current time [s]
};

/// Optional query of a fluid solver, needed only by force laws that read the viscous stress
/// (force::Viscous, CFDEMcoupling's viscForce): (1/rho) div tau at x [m/s^2], which for an
/// incompressible Newtonian fluid is nu lap U (the dev((grad U)^T) part has zero divergence).
template <class F>
concept ViscousStressQuery = requires(const F cf, const Vec3& x) {
  { cf.viscous_stress_divergence_at(x) } -> std::same_as<Vec3>;
};

/// Optional: a fluid whose continuity has d eps/dt from the previous step's eps_f (fluid::Piso,
/// fluid::CollocatedPiso) takes the current eps_f as the previous level too. Coupler::initialize()
/// calls it after handing over the first eps_f, so a bed present at the start is not a change of
/// eps_f from 1 to the bed value over the first fluid step.
template <class F>
concept VoidFractionStart = requires(F f) { f.initialize_void_fraction(); };

}  // namespace cfddem::fluid

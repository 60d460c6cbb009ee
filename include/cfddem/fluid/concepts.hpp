// SPDX-License-Identifier: MIT
/// @file concepts.hpp  The FluidSolver concept (what every coupling step needs from a fluid solver),
/// the optional queries some force models need, and what the fluid's pressure holds.
///
/// A user's fluid models FluidSolver and adds only the queries its force models read: the coupler
/// refuses at compile time, naming the query, a force set that needs one the fluid lacks
/// (force::PressureGradient needs PressureGradientQuery and PressureMeaning; lift laws with
/// needs_vorticity VorticityQuery; force::VirtualMass AccelerationQuery; force::Viscous
/// ViscousStressQuery).
#pragma once

#include <cfddem/core/arithmetic.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/fluid/grid.hpp>

#include <concepts>
#include <span>
#include <string_view>

namespace cfddem::fluid {

/// Requirements of a fluid solver seen by the coupler in every step. Fields are interstitial velocity
/// U [m/s], kinematic pressure p [m^2/s^2]; coupling inputs are per cell (flat index i + nx (j + ny k)).
/// A fluid that carries gravity in its pressure says so with `Vec3 gravity() const` (core/gravity.hpp):
/// the coupler then checks it against the DEM's. A fluid whose pressure gradient a force model reads
/// also has PressureGradientQuery and declares what its pressure holds (PressureMeaning, below).
template <class F>
concept FluidSolver = requires(F f, const F cf, const Vec3& x, double dt) {
  { F::name } -> std::convertible_to<std::string_view>;       // for logs and output headers
  { cf.cells() } -> std::same_as<CellGridView>;               // plain grid description (origin, h, counts, mask, volumes)
  { cf.velocity_at(x) } -> std::same_as<Vec3>;                // U at x [m/s], trilinear (linear fields exact)
  { cf.density() } -> Arithmetic;                             // rho [kg/m^3]
  { cf.viscosity() } -> Arithmetic;                           // nu [m^2/s]
  { f.void_fraction() } -> std::same_as<std::span<double>>;   // eps_f per cell, written by the coupler before step()
  { f.exchange_coefficient() } -> std::same_as<std::span<double>>;  // Ksl per cell [kg/(m^3 s)], implicit
  { f.particle_velocity() } -> std::same_as<Vec3Field&>;      // Us per cell [m/s]
  { f.force_density() } -> std::same_as<Vec3Field&>;          // explicit force on the fluid per cell [N/m^3]
  { f.step(dt) };                                             // advance one fluid step of dt [s]
  { cf.max_dt() } -> Arithmetic;                              // largest allowed dt now [s]
  { cf.time() } -> Arithmetic;                                // current time [s]
};

/// Optional query: grad p at x [m/s^2] (kinematic), for force models with needs_pressure_gradient
/// (force::PressureGradient). Such a fluid also declares what its pressure holds (PressureMeaning).
template <class F>
concept PressureGradientQuery = requires(const F cf, const Vec3& x) {
  { cf.pressure_gradient_at(x) } -> std::same_as<Vec3>;
};

/// Optional query: curl U at x [1/s], for force models with needs_vorticity (shear lift).
template <class F>
concept VorticityQuery = requires(const F cf, const Vec3& x) {
  { cf.vorticity_at(x) } -> std::same_as<Vec3>;
};

/// Optional query: DU/Dt = dU/dt + (U.grad)U at x [m/s^2], for force models with
/// needs_fluid_acceleration (force::VirtualMass).
template <class F>
concept AccelerationQuery = requires(const F cf, const Vec3& x) {
  { cf.acceleration_at(x) } -> std::same_as<Vec3>;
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
/// Optional query: flat cell index of x, -1 outside the domain (not used by the coupler, which
/// locates particles on the grid of cells(); for output and analyses).
template <class F>
concept CellLocation = requires(const F cf, const Vec3& x) {
  { cf.locate(x) } -> std::same_as<Index>;
};

/// Which derived fields of the velocity a fluid keeps up to date for its optional queries
/// (vorticity_at, acceleration_at, viscous_stress_divergence_at). All on by default; the coupler
/// switches off those that no force model reads (DerivedQuerySelection), so a scene pays only for
/// what it uses. A query of a field switched off returns NaN (never a stale value), which the
/// coupler's finiteness checks would report.
struct DerivedQueries {
  bool vorticity = true;     ///< vorticity_at
  bool acceleration = true;  ///< acceleration_at (DU/Dt)
  bool laplacian = true;     ///< viscous_stress_divergence_at (nu lap U)
  [[nodiscard]] bool any() const noexcept { return vorticity || acceleration || laplacian; }
};
/// Optional: a fluid that can skip the derived fields nobody reads (fluid::Piso, fluid::CollocatedPiso).
template <class F>
concept DerivedQuerySelection = requires(F f, const DerivedQueries& q) { f.set_derived_queries(q); };

/// What the fluid's pressure holds, declared by the fluid as
///   static constexpr bool pressure_includes_hydrostatic = ...;
/// true: p contains the hydrostatic head (the fluid carries gravity, at rest grad p = g), so the
/// pressure-gradient force already holds Archimedes' buoyancy: use force::PressureGradient<true> and
/// no force::Buoyancy (fluid::Quiescent). false: p is the dynamic pressure (the fluid carries no
/// gravity, at rest grad p = 0): use force::PressureGradient<false> together with force::Buoyancy
/// (fluid::Piso, fluid::CollocatedPiso). The coupler requires the declaration, and checks it
/// against the force models, when a force model reads the pressure gradient.
template <class F>
concept PressureMeaning = requires {
  { F::pressure_includes_hydrostatic } -> std::convertible_to<bool>;
};

namespace concept_check {
/// The smallest fluid with exactly the core requirements (checks the concept itself).
struct PlaceholderFluid {
  static constexpr std::string_view name = "placeholder";
  Vec3Field f3;
  [[nodiscard]] CellGridView cells() const { return {}; }
  [[nodiscard]] Vec3 velocity_at(const Vec3&) const { return Vec3::Zero(); }
  [[nodiscard]] double density() const { return 1000.0; }
  [[nodiscard]] float viscosity() const { return 1e-6f; }  // any arithmetic type
  std::span<double> void_fraction() { return {}; }
  std::span<double> exchange_coefficient() { return {}; }
  Vec3Field& particle_velocity() { return f3; }
  Vec3Field& force_density() { return f3; }
  void step(double) {}
  [[nodiscard]] double max_dt() const { return 1.0; }
  [[nodiscard]] double time() const { return 0.0; }
};
static_assert(FluidSolver<PlaceholderFluid>);
static_assert(!PressureGradientQuery<PlaceholderFluid> && !VorticityQuery<PlaceholderFluid> &&
              !AccelerationQuery<PlaceholderFluid> && !ViscousStressQuery<PlaceholderFluid> &&
              !PressureMeaning<PlaceholderFluid>);
}  // namespace concept_check

}  // namespace cfddem::fluid

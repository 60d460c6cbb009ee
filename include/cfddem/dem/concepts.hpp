// SPDX-License-Identifier: MIT
/// @file concepts.hpp  The DemEngine concept: what the coupler needs from any DEM engine (cfddem's
/// dem::Engine, or an adapter around an external engine such as LIGGGHTS' library interface).
#pragma once

#include <cfddem/core/types.hpp>

#include <concepts>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace cfddem::dem {

/// The engine's time-step limits for its current particles and materials [s].
/// (docs/dem.md, "Time-step limits", has the formulas.)
struct TimeStepLimits {
  double rayleigh = 0.0;   ///< Rayleigh time of the smallest particle
  double hertz = 0.0;      ///< undamped Hertz contact time at the expected impact speed
  double collision = 0.0;  ///< damped contact time from integrate_hertz_collision at that speed
  double damping = 0.0;    ///< stability limit of the damped normal contact under the integrator at that speed
  double damping_ratio = 0.0;  ///< damping ratio zeta of the contact that sets `damping` [-]
  double smallest = 0.0;   ///< min of the four
  std::string smallest_name = "none";  ///< "rayleigh", "hertz", "collision" or "damping" ("none" without particles)
};

/// A DEM engine the coupler can drive. All fields are structure of arrays, one column/entry per
/// particle index i in [0, particle_count()); indices may change between calls of step() (removal,
/// reordering), so the coupler re-reads the views after each step() call and follows its
/// per-particle state (history force, correction memory) by the stable ids. An engine that applies
/// gravity says which with `Vec3 gravity() const` or `params().gravity` (dem::Engine): the coupler
/// checks it against the fluid's and the force models' (core/gravity.hpp).
template <class E>
concept DemEngine = requires(E e, const E ce, int n) {
  { ce.particle_count() } -> std::convertible_to<Index>;              // number of particles now
  { ce.positions() } -> std::same_as<const Vec3Field&>;               // x [m]
  { ce.velocities() } -> std::same_as<const Vec3Field&>;              // v [m/s]
  { ce.angular_velocities() } -> std::same_as<const Vec3Field&>;      // omega [rad/s]
  { ce.radii() } -> std::same_as<const ScalarField&>;                 // r [m]
  { ce.masses() } -> std::same_as<const ScalarField&>;                // m [kg]
  { ce.ids() } -> std::convertible_to<std::span<const std::int64_t>>; // stable id per index, never reused
  { e.coupling_beta() } -> std::same_as<ScalarField&>;                // implicit drag beta [kg/s], F += beta (u_f - v_now) every DEM step
  { e.coupling_fluid_velocity() } -> std::same_as<Vec3Field&>;        // u_f [m/s] used with beta
  { e.coupling_force() } -> std::same_as<Vec3Field&>;                 // explicit force [N], frozen over the interval
  { e.coupling_torque() } -> std::same_as<Vec3Field&>;                // explicit torque [N m], frozen over the interval
  { e.added_mass_coefficient() } -> std::same_as<ScalarField&>;       // X [-]: dv = dt F / (m (1 + X))
  { e.step(n) };                                                       // advance n DEM steps
  { ce.dt() } -> std::convertible_to<double>;                         // DEM step [s]
  { ce.time() } -> std::convertible_to<double>;                       // simulated time [s]
  { ce.limits() } -> std::convertible_to<TimeStepLimits>;             // time-step limits [s]
};

namespace concept_check {
/// Minimal type with exactly the DemEngine requirements (checks the concept itself compiles and
/// accepts what it should).
struct PlaceholderDemEngine {
  Vec3Field f3;
  ScalarField f1;
  std::vector<std::int64_t> id;
  [[nodiscard]] Index particle_count() const { return 0; }
  [[nodiscard]] const Vec3Field& positions() const { return f3; }
  [[nodiscard]] const Vec3Field& velocities() const { return f3; }
  [[nodiscard]] const Vec3Field& angular_velocities() const { return f3; }
  [[nodiscard]] const ScalarField& radii() const { return f1; }
  [[nodiscard]] const ScalarField& masses() const { return f1; }
  [[nodiscard]] std::span<const std::int64_t> ids() const { return id; }
  ScalarField& coupling_beta() { return f1; }
  Vec3Field& coupling_fluid_velocity() { return f3; }
  Vec3Field& coupling_force() { return f3; }
  Vec3Field& coupling_torque() { return f3; }
  ScalarField& added_mass_coefficient() { return f1; }
  void step(int) {}
  [[nodiscard]] double dt() const { return 1.0; }
  [[nodiscard]] double time() const { return 0.0; }
  [[nodiscard]] TimeStepLimits limits() const { return {}; }
};
}  // namespace concept_check
static_assert(DemEngine<concept_check::PlaceholderDemEngine>);

}  // namespace cfddem::dem

// SPDX-License-Identifier: MIT
/// @file quiescent.hpp  A fluid at rest with hydrostatic pressure: no solve at all.
///
/// U = 0, kinematic grad p = g (hydrostatic: p = p0 + g.x), vorticity and DU/Dt zero. The coupling
/// fields are accepted (and kept for output) but change nothing: one-way settling in still fluid.
#pragma once

#include <cfddem/core/gravity.hpp>
#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/fluid/concepts.hpp>
#include <cfddem/fluid/grid.hpp>
#include <cfddem/fluid/passive_state_io.hpp>

#include <algorithm>
#include <cmath>
#include <span>
#include <string_view>
#include <vector>

namespace cfddem::fluid {

class Quiescent {
 public:
  static constexpr std::string_view name = "quiescent";
  /// The pressure is the hydrostatic one (grad p = g): pair with force::PressureGradient<true>, or
  /// with force::Buoyancy and no pressure-gradient force (fluid::PressureMeaning).
  static constexpr bool pressure_includes_hydrostatic = true;
  struct Params {
    double cell_size = 0.0;                ///< cubic cell edge [m]
    double nu = 1.002e-6;                  ///< kinematic viscosity [m^2/s]
    double rho = 1000.0;                   ///< density [kg/m^3]
    Vec3 gravity = default_gravity();  ///< [m/s^2]; grad p = gravity (the coupler checks it against the DEM's)
    void validate() const {
      require_positive("Quiescent::Params", "cell_size", cell_size, "m");
      require_positive("Quiescent::Params", "nu", nu, "m^2/s");
      require_positive("Quiescent::Params", "rho", rho, "kg/m^3");
      require(gravity.allFinite(), "Quiescent::Params", "gravity must be finite");
    }
  };
  Quiescent(const geometry::Scene& scene, const Params& p)
      : prm_((p.validate(), p)), grid_(scene, Grid::Params{p.cell_size}),
        eps_(static_cast<std::size_t>(grid_.size()), 1.0), ksl_(static_cast<std::size_t>(grid_.size()), 0.0),
        us_(Vec3Field::Zero(3, grid_.size())), force_(Vec3Field::Zero(3, grid_.size())) {}

  [[nodiscard]] CellGridView cells() const noexcept { return grid_.view(); }
  [[nodiscard]] const Grid& grid() const noexcept { return grid_; }
  /// The gravity the hydrostatic pressure holds [m/s^2] (core/gravity.hpp: compared with the other parts').
  [[nodiscard]] Vec3 gravity() const noexcept { return prm_.gravity; }
  [[nodiscard]] Index locate(const Vec3& x) const noexcept { return grid_.locate(x); }
  [[nodiscard]] Vec3 velocity_at(const Vec3&) const noexcept { return Vec3::Zero(); }
  [[nodiscard]] Vec3 pressure_gradient_at(const Vec3&) const noexcept { return prm_.gravity; }
  [[nodiscard]] Vec3 vorticity_at(const Vec3&) const noexcept { return Vec3::Zero(); }
  [[nodiscard]] Vec3 acceleration_at(const Vec3&) const noexcept { return Vec3::Zero(); }
  [[nodiscard]] Vec3 viscous_stress_divergence_at(const Vec3&) const noexcept { return Vec3::Zero(); }
  /// Hydrostatic kinematic pressure relative to the domain origin [m^2/s^2].
  [[nodiscard]] double pressure_at(const Vec3& x) const noexcept { return prm_.gravity.dot(x - grid_.origin()); }
  [[nodiscard]] double density() const noexcept { return prm_.rho; }
  [[nodiscard]] double viscosity() const noexcept { return prm_.nu; }
  [[nodiscard]] std::span<double> void_fraction() noexcept { return eps_; }
  [[nodiscard]] std::span<double> exchange_coefficient() noexcept { return ksl_; }
  [[nodiscard]] Vec3Field& particle_velocity() noexcept { return us_; }
  [[nodiscard]] Vec3Field& force_density() noexcept { return force_; }
  /// Only advances the clock.
  void step(double dt) {
    require_positive("Quiescent::step", "dt", dt, "s");
    t_ += dt;
  }
  [[nodiscard]] double max_dt() const noexcept { return INFINITY; }
  [[nodiscard]] double time() const noexcept { return t_; }
  /// The clock and the coupling fields to / from checkpoint section "fluid" (docs/checkpoint.md).
  void save_state(checkpoint::Writer& w) const {
    passive_state::save_passive(w, "fluid::Quiescent", config_hash(), t_, eps_, ksl_, us_, force_);
  }
  void load_state(checkpoint::Reader& r) {
    passive_state::load_passive(r, "fluid::Quiescent", config_hash(), passive_state::PassiveState{t_, eps_, ksl_, us_, force_});
  }
  /// Grid, viscosity and density (what a saved state is valid with).
  [[nodiscard]] std::uint64_t config_hash() const { return passive_state::passive_config_hash(grid_, prm_.nu, prm_.rho); }

 private:
  Params prm_;
  Grid grid_;
  std::vector<double> eps_, ksl_;
  Vec3Field us_, force_;
  double t_ = 0.0;
};

static_assert(FluidSolver<Quiescent> && PressureGradientQuery<Quiescent> && VorticityQuery<Quiescent> &&
              AccelerationQuery<Quiescent> && ViscousStressQuery<Quiescent> && PressureMeaning<Quiescent>);

}  // namespace cfddem::fluid

// SPDX-License-Identifier: MIT
/// @file prescribed.hpp  A user-given analytic flow field (one-way coupling: particles feel it,
/// the fluid ignores them).
///
/// Field is any type with
///   Vec3 velocity(const Vec3& x, double t) const;           // U [m/s]
///   Vec3 pressure_gradient(const Vec3& x, double t) const;  // kinematic grad p [m/s^2]
/// The vorticity and DU/Dt = dU/dt + (U.grad)U are formed by central differences of velocity()
/// with step delta (exact for fields quadratic in space and time). The field is a template
/// parameter, so queries inline (nothing virtual per particle). A field used with a force model
/// that reads the pressure gradient also declares what its pressure holds (fluid::PressureMeaning):
///   static constexpr bool pressure_includes_hydrostatic = false;  // dynamic pressure, no gravity
#pragma once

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

namespace detail {
/// Prescribed<Field> declares pressure_includes_hydrostatic exactly when Field does.
template <class Field>
struct PrescribedPressureMeaning {};
template <PressureMeaning Field>
struct PrescribedPressureMeaning<Field> {
  static constexpr bool pressure_includes_hydrostatic = Field::pressure_includes_hydrostatic;
};
}  // namespace detail

template <class Field>
class Prescribed : public detail::PrescribedPressureMeaning<Field> {
 public:
  static constexpr std::string_view name = "prescribed";
  struct Params {
    double cell_size = 0.0;  ///< cubic cell edge of the coupling grid [m]
    double nu = 1.002e-6;    ///< [m^2/s]
    double rho = 1000.0;     ///< [kg/m^3]
    double delta = 0.0;      ///< finite-difference step [m]; 0 means 1e-4 cell_size
    void validate() const {
      require_positive("Prescribed::Params", "cell_size", cell_size, "m");
      require_positive("Prescribed::Params", "nu", nu, "m^2/s");
      require_positive("Prescribed::Params", "rho", rho, "kg/m^3");
      require_non_negative("Prescribed::Params", "delta", delta, "m");
    }
  };
  Prescribed(const geometry::Scene& scene, Field field, const Params& p)
      : prm_((p.validate(), p)), grid_(scene, Grid::Params{p.cell_size}), field_(std::move(field)),
        eps_(static_cast<std::size_t>(grid_.size()), 1.0), ksl_(static_cast<std::size_t>(grid_.size()), 0.0),
        us_(Vec3Field::Zero(3, grid_.size())), force_(Vec3Field::Zero(3, grid_.size())),
        delta_(p.delta > 0.0 ? p.delta : 1e-4 * p.cell_size) {}

  [[nodiscard]] CellGridView cells() const noexcept { return grid_.view(); }
  [[nodiscard]] const Grid& grid() const noexcept { return grid_; }
  [[nodiscard]] Index locate(const Vec3& x) const noexcept { return grid_.locate(x); }
  [[nodiscard]] Vec3 velocity_at(const Vec3& x) const { return field_.velocity(x, t_); }
  [[nodiscard]] Vec3 pressure_gradient_at(const Vec3& x) const { return field_.pressure_gradient(x, t_); }
  [[nodiscard]] Vec3 vorticity_at(const Vec3& x) const {
    const Eigen::Matrix3d g = gradient(x);
    return Vec3(g(2, 1) - g(1, 2), g(0, 2) - g(2, 0), g(1, 0) - g(0, 1));
  }
  [[nodiscard]] Vec3 acceleration_at(const Vec3& x) const {
    const double dt = delta_ / std::max(1e-12, field_.velocity(x, t_).norm() + 1.0);
    const Vec3 dudt = (field_.velocity(x, t_ + dt) - field_.velocity(x, t_ - dt)) / (2.0 * dt);
    return dudt + gradient(x) * field_.velocity(x, t_);
  }
  /// nu lap U at x [m/s^2] by central second differences of the field with step delta.
  [[nodiscard]] Vec3 viscous_stress_divergence_at(const Vec3& x) const {
    Vec3 lap = Vec3::Zero();
    const Vec3 u0 = field_.velocity(x, t_);
    for (int j = 0; j < 3; ++j) {
      Vec3 e = Vec3::Zero();
      e[j] = delta_;
      lap += (field_.velocity(x + e, t_) - 2.0 * u0 + field_.velocity(x - e, t_)) / (delta_ * delta_);
    }
    return prm_.nu * lap;
  }
  [[nodiscard]] double density() const noexcept { return prm_.rho; }
  [[nodiscard]] double viscosity() const noexcept { return prm_.nu; }
  [[nodiscard]] std::span<double> void_fraction() noexcept { return eps_; }
  [[nodiscard]] std::span<double> exchange_coefficient() noexcept { return ksl_; }
  [[nodiscard]] Vec3Field& particle_velocity() noexcept { return us_; }
  [[nodiscard]] Vec3Field& force_density() noexcept { return force_; }
  void step(double dt) {
    require_positive("Prescribed::step", "dt", dt, "s");
    t_ += dt;
  }
  [[nodiscard]] double max_dt() const noexcept { return INFINITY; }
  [[nodiscard]] double time() const noexcept { return t_; }
  [[nodiscard]] const Field& field() const noexcept { return field_; }
  /// The clock and the coupling fields to / from checkpoint section "fluid" (docs/checkpoint.md).
  void save_state(checkpoint::Writer& w) const {
    passive_state::save_passive(w, "fluid::Prescribed", config_hash(), t_, eps_, ksl_, us_, force_);
  }
  void load_state(checkpoint::Reader& r) {
    passive_state::load_passive(r, "fluid::Prescribed", config_hash(), passive_state::PassiveState{t_, eps_, ksl_, us_, force_});
  }
  /// Grid, viscosity and density (what a saved state is valid with).
  [[nodiscard]] std::uint64_t config_hash() const { return passive_state::passive_config_hash(grid_, prm_.nu, prm_.rho); }

 private:
  /// g(i, j) = dU_i/dx_j by central differences.
  [[nodiscard]] Eigen::Matrix3d gradient(const Vec3& x) const {
    Eigen::Matrix3d g;
    for (int j = 0; j < 3; ++j) {
      Vec3 e = Vec3::Zero();
      e[j] = delta_;
      g.col(j) = (field_.velocity(x + e, t_) - field_.velocity(x - e, t_)) / (2.0 * delta_);
    }
    return g;
  }
  Params prm_;
  Grid grid_;
  Field field_;
  std::vector<double> eps_, ksl_;
  Vec3Field us_, force_;
  double delta_;
  double t_ = 0.0;
};

namespace detail {
struct PlaceholderField {
  Vec3 velocity(const Vec3&, double) const { return Vec3::Zero(); }
  Vec3 pressure_gradient(const Vec3&, double) const { return Vec3::Zero(); }
};
struct PlaceholderDynamicField : PlaceholderField {
  static constexpr bool pressure_includes_hydrostatic = false;
};
using PlaceholderPrescribed = Prescribed<PlaceholderField>;
using PlaceholderDynamicPrescribed = Prescribed<PlaceholderDynamicField>;
static_assert(FluidSolver<PlaceholderPrescribed> && PressureGradientQuery<PlaceholderPrescribed> &&
              VorticityQuery<PlaceholderPrescribed> && AccelerationQuery<PlaceholderPrescribed> &&
              ViscousStressQuery<PlaceholderPrescribed>);
static_assert(!PressureMeaning<PlaceholderPrescribed>);  // the field did not say
static_assert(PressureMeaning<PlaceholderDynamicPrescribed> && !PlaceholderDynamicPrescribed::pressure_includes_hydrostatic);
}  // namespace detail

}  // namespace cfddem::fluid

// SPDX-License-Identifier: MIT
/// @file frozen_bed.hpp  dem::FrozenBed: a DemEngine whose particles never move (a fixed bed).
///
/// A fixed-bed experiment (Ergun's pressure drop, a bed held by a screen above it) needs the
/// coupling of a bed whose particles stay where they are whatever the fluid does. Rather than a
/// mode of dem::Engine (a flag in its step, contacts computed and thrown away), the bed is its own
/// engine: it holds positions, radii and masses, keeps the coupling data the coupler hands it and
/// reports the fluid's force on every particle from them, and its step only advances the clock. Nothing of
/// the contact machinery runs, and the coupler drives it through the same DemEngine concept.
///
/// The force it reports for particle i is what dem::Engine would add in its step with v = 0:
///   F_i = beta_i (u_f,i - 0) + F_explicit,i      [N]
/// (implicit drag plus the explicit forces: pressure gradient, buoyancy, lift, ...).
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/concepts.hpp>

#include <cstdint>
#include <numeric>
#include <span>
#include <utility>
#include <vector>

namespace cfddem::dem {

class FrozenBed {
 public:
  /// A bed of x.cols() particles at @p x [m] with radii @p radius [m] and masses @p mass [kg]
  /// (the masses only enter the coupler's time-step advice and added-mass ratio). @p dt [s] is the
  /// step the coupler divides its coupling time by (any positive value; one step per coupling is
  /// enough, nothing is integrated). Throws InvalidArgument on mismatched sizes or bad values.
  FrozenBed(Vec3Field x, ScalarField radius, ScalarField mass, double dt)
      : x_(std::move(x)), r_(std::move(radius)), m_(std::move(mass)), dt_(dt) {
    constexpr std::string_view o = "FrozenBed";
    require_positive(o, "dt", dt_, "s");
    require(r_.size() == x_.cols() && m_.size() == x_.cols(), o, "positions, radii and masses must have one entry per particle");
    require(x_.allFinite(), o, "positions must be finite");
    for (Index p = 0; p < r_.size(); ++p) {
      require_positive(o, "radius", r_[p], "m");
      require_positive(o, "mass", m_[p], "kg");
    }
    const Index n = x_.cols();
    v_.setZero(3, n);
    w_.setZero(3, n);
    id_.resize(static_cast<std::size_t>(n));
    std::iota(id_.begin(), id_.end(), std::int64_t{0});
    beta_.setZero(n);
    uf_.setZero(3, n);
    f_.setZero(3, n);
    t_.setZero(3, n);
    xa_.setZero(n);
  }

  // ---- DemEngine ----
  [[nodiscard]] Index particle_count() const noexcept { return x_.cols(); }
  [[nodiscard]] const Vec3Field& positions() const noexcept { return x_; }
  [[nodiscard]] const Vec3Field& velocities() const noexcept { return v_; }          ///< always 0
  [[nodiscard]] const Vec3Field& angular_velocities() const noexcept { return w_; }  ///< always 0
  [[nodiscard]] const ScalarField& radii() const noexcept { return r_; }
  [[nodiscard]] const ScalarField& masses() const noexcept { return m_; }
  [[nodiscard]] std::span<const std::int64_t> ids() const noexcept { return id_; }
  [[nodiscard]] ScalarField& coupling_beta() noexcept { return beta_; }
  [[nodiscard]] Vec3Field& coupling_fluid_velocity() noexcept { return uf_; }
  [[nodiscard]] Vec3Field& coupling_force() noexcept { return f_; }
  [[nodiscard]] Vec3Field& coupling_torque() noexcept { return t_; }
  [[nodiscard]] ScalarField& added_mass_coefficient() noexcept { return xa_; }
  /// Advances the clock by n steps (the particles stay where they are).
  void step(int n = 1) {
    require(n >= 0, "FrozenBed::step", "the step count must be non-negative");
    time_ += n * dt_;
    steps_ += n;
  }
  [[nodiscard]] double dt() const noexcept { return dt_; }
  [[nodiscard]] double time() const noexcept { return time_; }
  /// No contacts, no integration: no time-step limit ("none", all zero; the advice skips it).
  [[nodiscard]] TimeStepLimits limits() const { return {}; }

  // ---- the fixed bed's own outputs ----
  [[nodiscard]] std::int64_t step_count() const noexcept { return steps_; }
  /// The fluid's force on each particle from the coupling data held now [N] (after a coupler step
  /// with refresh_dem_data, those of the fluid after its step; zero before the first coupling).
  [[nodiscard]] Vec3Field fluid_force() const {
    Vec3Field f(3, x_.cols());
    for (Index p = 0; p < x_.cols(); ++p) f.col(p) = beta_[p] * uf_.col(p) + f_.col(p);
    return f;
  }
  /// Sum of fluid_force() over the bed [N].
  [[nodiscard]] Vec3 total_fluid_force() const { return fluid_force().rowwise().sum(); }
  /// Sum of the implicit drag beta u_f alone over the bed [N].
  [[nodiscard]] Vec3 total_drag() const {
    Vec3 s = Vec3::Zero();
    for (Index p = 0; p < x_.cols(); ++p) s += beta_[p] * uf_.col(p);
    return s;
  }

 private:
  Vec3Field x_;
  ScalarField r_, m_;
  double dt_ = 0.0, time_ = 0.0;
  std::int64_t steps_ = 0;
  Vec3Field v_, w_;
  std::vector<std::int64_t> id_;
  ScalarField beta_, xa_;
  Vec3Field uf_, f_, t_;
};
static_assert(DemEngine<FrozenBed>);

}  // namespace cfddem::dem

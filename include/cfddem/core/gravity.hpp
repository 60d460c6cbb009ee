// SPDX-License-Identifier: MIT
/// @file gravity.hpp  One gravity per simulation: the library's default vector, how a part declares
/// the gravity it uses, and the check that every part of a composition uses the same one.
///
/// Gravity enters a CFD-DEM run in several parts at once: the DEM's body force m g, the Archimedes
/// force -rho_f V_p g of force::Buoyancy, the hydrostatic pressure of a fluid that carries gravity
/// (fluid::Quiescent) and the settling reference (coupling::SettlingSetup). Each takes its default
/// from default_gravity(), and coupling::Coupler::initialize() (and coupling::settle_isolated())
/// refuses a composition whose parts disagree, naming both vectors: a mismatch (a different axis,
/// 9.81 against 9.80665) changes the settling speed without any other symptom.
#pragma once

#include <cfddem/core/constants.hpp>
#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>

#include <algorithm>
#include <concepts>
#include <optional>
#include <string>
#include <string_view>

namespace cfddem {

/// The default gravitational acceleration of every part that uses gravity [m/s^2]: standard_gravity
/// along -y (y up, the axes of the duct-cavity scene and of the examples).
[[nodiscard]] inline Vec3 default_gravity() noexcept { return Vec3(0.0, -standard_gravity, 0.0); }

/// A part that uses gravity says so with `Vec3 gravity() const` or with a `gravity` field in its
/// `params()` (dem::EngineParams, force::Buoyancy::Params). Parts without either have no gravity
/// of their own (fluid::Piso: its pressure is the dynamic one) and are not compared.
template <class T>
concept DeclaresGravity = requires(const T& t) {
  { t.gravity() } -> std::convertible_to<Vec3>;
} || requires(const T& t) {
  { t.params().gravity } -> std::convertible_to<Vec3>;
};

/// The gravity part @p t uses [m/s^2], or nothing if it declares none.
template <class T>
[[nodiscard]] std::optional<Vec3> gravity_of(const T& t) {
  if constexpr (requires { { t.gravity() } -> std::convertible_to<Vec3>; })
    return Vec3(t.gravity());
  else if constexpr (requires { { t.params().gravity } -> std::convertible_to<Vec3>; })
    return Vec3(t.params().gravity);
  else
    return std::nullopt;
}

namespace detail {
inline std::string format_vector(const Vec3& v) { return format_vec(v) + " m/s^2"; }
}  // namespace detail

/// Collects the gravity of each part of a composition and throws InvalidArgument at the first part
/// that disagrees with the first one seen. "The same" is equal to round-off (relative 1e-12 of the
/// larger magnitude): the parts are meant to be given one value, not two approximations of it.
class GravityCheck {
 public:
  /// @p owner heads the message ("Coupler", "settle_isolated").
  explicit GravityCheck(std::string_view owner) : owner_(owner) {}

  /// Adds the gravity of @p part, described as @p who ("the DEM engine"), if it declares one.
  template <class T>
  GravityCheck& add(std::string_view who, const T& part) {
    if (const std::optional<Vec3> g = gravity_of(part)) add_vector(who, *g);
    return *this;
  }

  /// Adds a gravity vector [m/s^2] given by @p who.
  GravityCheck& add_vector(std::string_view who, const Vec3& g) {
    if (!first_) {
      first_ = g;
      first_who_ = who;
      return *this;
    }
    const double scale = std::max(first_->norm(), g.norm());
    if ((*first_ - g).norm() <= 1e-12 * scale) return *this;
    throw InvalidArgument(owner_ + ": the parts disagree on gravity: " + first_who_ + " has gravity = " +
                          detail::format_vector(*first_) + " but " + std::string(who) +
                          " has gravity = " + detail::format_vector(g) +
                          "; give every part the same vector (each part's default is cfddem::default_gravity() = " +
                          detail::format_vector(default_gravity()) + ")");
  }

  /// The gravity the parts agree on, or nothing if none declared one.
  [[nodiscard]] const std::optional<Vec3>& common() const noexcept { return first_; }

 private:
  std::string owner_;
  std::optional<Vec3> first_;
  std::string first_who_;
};

}  // namespace cfddem

// SPDX-License-Identifier: MIT
/// @file material.hpp  Elastic materials and the effective pair properties of Hertz-Mindlin contact
/// (docs/reference.md section 11; the LIGGGHTS 3.8 definitions, so the two engines compare like for like).
#pragma once

#include <cfddem/core/constants.hpp>
#include <cfddem/core/validate.hpp>

#include <cmath>
#include <limits>
#include <string_view>

namespace cfddem {

/// An isotropic elastic material.
struct Material {
  double density = 2500.0;         ///< [kg/m^3], > 0 (unused for walls)
  double youngs_modulus = 6.3e10;  ///< Y [Pa], > 0
  double poisson_ratio = 0.23;     ///< nu [-], in (-1, 0.5)

  /// Throws InvalidArgument naming the bad field. @p owner prefixes the message.
  void validate(std::string_view owner = "Material") const {
    require_positive(owner, "density", density, "kg/m^3");
    require_positive(owner, "youngs_modulus", youngs_modulus, "Pa");
    require_in_range(owner, "poisson_ratio", poisson_ratio, "", -1.0, Bound::open, 0.5, Bound::open);
  }

  /// Shear modulus G = Y / (2 (1 + nu)) [Pa].
  [[nodiscard]] double shear_modulus() const noexcept { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

/// Effective Young's modulus Y* = 1 / [(1 - nu_i^2)/Y_i + (1 - nu_j^2)/Y_j]  [Pa].
[[nodiscard]] inline double effective_youngs_modulus(const Material& a, const Material& b) noexcept {
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

/// Effective shear modulus G* = 1 / [2(2 - nu_i)(1 + nu_i)/Y_i + 2(2 - nu_j)(1 + nu_j)/Y_j]  [Pa]
/// (the Mindlin combination LIGGGHTS uses).
[[nodiscard]] inline double effective_shear_modulus(const Material& a, const Material& b) noexcept {
  return 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
                2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
}

/// Effective radius R* = r_i r_j / (r_i + r_j) [m]; a wall is r_j = infinity, giving r_i.
[[nodiscard]] inline double effective_radius(double r_i, double r_j) noexcept {
  if (std::isinf(r_j)) return r_i;
  return r_i * r_j / (r_i + r_j);
}

/// Effective mass m* = m_i m_j / (m_i + m_j) [kg]; a wall is m_j = infinity, giving m_i.
[[nodiscard]] inline double effective_mass(double m_i, double m_j) noexcept {
  if (std::isinf(m_j)) return m_i;
  return m_i * m_j / (m_i + m_j);
}

/// Damping factor beta = ln e / sqrt(ln^2 e + pi^2) (negative for e < 1, zero for e = 1) of the
/// Hertz viscoelastic law; e in (0, 1].
[[nodiscard]] inline double restitution_damping_factor(double e) noexcept {
  const double l = std::log(e);
  return l / std::sqrt(l * l + pi * pi);
}

/// Young's modulus a material must have so that, paired with @p other, the effective modulus is
/// @p effective [Pa]; nu_self is this material's Poisson ratio. Used to turn the scene's effective
/// pair moduli (duct-cavity: E*pp = 3.3e8 Pa, E*pw = 2.9e7 Pa) into per-material moduli. Throws when
/// no positive modulus achieves it (the other material alone is already softer than requested).
[[nodiscard]] inline double youngs_modulus_for_effective(double effective, double nu_self, const Material& other) {
  require_positive("youngs_modulus_for_effective", "effective", effective, "Pa");
  const double rest = 1.0 / effective - (1.0 - other.poisson_ratio * other.poisson_ratio) / other.youngs_modulus;
  require(rest > 0.0, "youngs_modulus_for_effective",
          "the other material (Y = " + detail::format_value(other.youngs_modulus) +
              " Pa) is too soft to reach effective modulus " + detail::format_value(effective) +
              " Pa; stiffen it or lower the requested effective modulus");
  return (1.0 - nu_self * nu_self) / rest;
}

/// Young's modulus of a material whose pair with itself has effective modulus @p effective:
/// Y = 2 (1 - nu^2) Y* [Pa].
[[nodiscard]] inline double youngs_modulus_for_self_effective(double effective, double nu) noexcept {
  return 2.0 * (1.0 - nu * nu) * effective;
}

}  // namespace cfddem

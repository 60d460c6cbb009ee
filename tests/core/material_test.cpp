// SPDX-License-Identifier: MIT
// Reference values: docs/reference.md section 11 (the LIGGGHTS anchor's materials), recomputed by hand:
//   Y = 2 (1 - 0.23^2) 3.3e8 = 6.25086e8 Pa; Y*pp = Y / (2 (1 - 0.23^2)) = 3.3e8 Pa;
//   G*pp = 1 / (2 * 2 (2 - 0.23)(1 + 0.23) / Y) = Y / (4 * 1.77 * 1.23) = 7.17797e7 Pa;
//   wall nu = 0.37, same Y: Y*pw = 1 / ((1 - 0.0529 + 1 - 0.1369) / Y) = Y / 1.8102 = 3.45313e8 Pa;
//   G*pw = Y / (2 * 1.77 * 1.23 + 2 * 1.63 * 1.37) = Y / 8.8204 = 7.08682e7 Pa;
//   beta(e) = ln e / sqrt(ln^2 e + pi^2): beta(0.69) = -0.371064 / 3.163405 = -0.117299.
#include <cfddem/core/material.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using Catch::Matchers::WithinRel;
using Catch::Matchers::WithinAbs;

namespace {
const double y_glass = 2.0 * (1.0 - 0.23 * 0.23) * 3.3e8;
}

TEST_CASE("effective pair moduli of the LIGGGHTS anchor", "[core][material]") {
  const Material glass{2500.0, y_glass, 0.23};
  const Material wall{2500.0, y_glass, 0.37};
  CHECK_THAT(y_glass, WithinRel(6.25086e8, 1e-6));
  CHECK_THAT(effective_youngs_modulus(glass, glass), WithinRel(3.3e8, 1e-12));
  CHECK_THAT(effective_shear_modulus(glass, glass), WithinRel(7.17797e7, 1e-5));
  CHECK_THAT(effective_youngs_modulus(glass, wall), WithinRel(3.45313e8, 1e-5));
  CHECK_THAT(effective_shear_modulus(glass, wall), WithinRel(7.08682e7, 1e-5));
  CHECK_THAT(glass.shear_modulus(), WithinRel(y_glass / 2.46, 1e-12));
}

TEST_CASE("effective radius and mass, walls as infinite bodies", "[core][material]") {
  CHECK_THAT(effective_radius(7e-4, 7e-4), WithinRel(3.5e-4, 1e-14));
  CHECK_THAT(effective_radius(1.0, 3.0), WithinRel(0.75, 1e-14));
  CHECK(effective_radius(7e-4, INFINITY) == 7e-4);
  CHECK_THAT(effective_mass(3.59189e-6, 3.59189e-6), WithinRel(1.795945e-6, 1e-12));
  CHECK(effective_mass(2.0, INFINITY) == 2.0);
}

TEST_CASE("restitution damping factor", "[core][material]") {
  CHECK_THAT(restitution_damping_factor(0.69), WithinRel(-0.117298, 2e-5));
  CHECK_THAT(restitution_damping_factor(0.0501), WithinRel(-0.689866, 2e-6));
  CHECK(restitution_damping_factor(1.0) == 0.0);
}

TEST_CASE("per-material modulus from an effective pair modulus", "[core][material]") {
  // Scene: E*pp = 3.3e8 with nu = 0.23 for both; E*pw = 2.9e7 with the wall nu = 0.37.
  const double y_p = youngs_modulus_for_self_effective(3.3e8, 0.23);
  CHECK_THAT(y_p, WithinRel(y_glass, 1e-14));
  const Material glass{2500.0, y_p, 0.23};
  const double y_w = youngs_modulus_for_effective(2.9e7, 0.37, glass);
  const Material acrylic{1190.0, y_w, 0.37};
  CHECK_THAT(effective_youngs_modulus(glass, acrylic), WithinRel(2.9e7, 1e-12));
  // A requested effective modulus stiffer than the partner alone allows is impossible.
  CHECK_THROWS_AS(youngs_modulus_for_effective(1e9, 0.37, glass), InvalidArgument);
}

TEST_CASE("Material rejects bad input naming the value", "[core][material]") {
  CHECK_NOTHROW(Material{}.validate());
  CHECK_THROWS_WITH(Material({-1.0, 1e9, 0.3}).validate(), "Material: density = -1 kg/m^3 out of range (0, inf)");
  CHECK_THROWS_WITH(Material({2500.0, 0.0, 0.3}).validate(), "Material: youngs_modulus = 0 Pa out of range (0, inf)");
  CHECK_THROWS_WITH(Material({2500.0, 1e9, 0.5}).validate(), "Material: poisson_ratio = 0.5 out of range (-1, 0.5)");
  CHECK_THROWS_WITH(Material({2500.0, 1e9, -1.0}).validate(), "Material: poisson_ratio = -1 out of range (-1, 0.5)");
}

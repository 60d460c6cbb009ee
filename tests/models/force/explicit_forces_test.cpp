// SPDX-License-Identifier: MIT
// Pressure gradient, viscous, virtual mass and buoyancy forces. References (d = 1 mm, rho = 1000):
//  docs/reference.md 4.1: grad(p/rho) = (0,0,-9.81) -> F = (0,0,5.136504e-6) N (V_p = 5.235988e-10 m^3).
//  docs/reference.md 4.2: U_x = 100 y^2 -> mu lap U_x = 1e-3 * 200 = 0.2 N/m^3 -> F = (1.047198e-10, 0, 0) N.
//  docs/reference.md 4.3: DU/Dt = (1,0,0), C_add = 0.5 -> F = (2.617994e-7, 0, 0) N; added mass
//               0.5 * 1000 * 5.235988e-10 = 2.617994e-7 kg; CAddRhoFluid X = 0.5 * 1000 / 2500 = 0.2.
//  docs/reference.md 4.4: g = (0,0,-9.81) -> Archimedes (0,0,5.136504e-6) N, identical to the hydrostatic
//               pressure gradient (so only one of them may be used).
//  Own: d = 2 mm (V = 4.188790e-9), grad p = (100, -50, 0) Pa/m -> F = (-4.188790e-7, 2.094395e-7, 0).
#include <cfddem/models/force/buoyancy.hpp>
#include <cfddem/models/force/pressure_gradient.hpp>
#include <cfddem/models/force/virtual_mass.hpp>
#include <cfddem/models/force/viscous.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using namespace cfddem::force;
using Catch::Matchers::WithinRel;

TEST_CASE("pressure-gradient force", "[models][force][pressure_gradient]") {
  ForceInput in;
  in.grad_p = Vec3(0, 0, -9.81 * 1000.0);
  CHECK_THAT(PressureGradient<>{}.force(in).z(), WithinRel(5.136504e-6, 1e-6));
  in.d = 2e-3;
  in.grad_p = Vec3(100, -50, 0);
  const Vec3 f = PressureGradient<false>{}.force(in);
  CHECK_THAT(f.x(), WithinRel(-4.188790e-7, 1e-6));
  CHECK_THAT(f.y(), WithinRel(2.094395e-7, 1e-6));
  // A given volume (what the void-fraction model deposited) overrides pi d^3 / 6.
  in.volume = 1e-9;
  CHECK_THAT(PressureGradient<>{}.force(in).x(), WithinRel(-1e-7, 1e-12));
  STATIC_REQUIRE(provides_buoyancy_v<PressureGradient<true>>);
  STATIC_REQUIRE_FALSE(provides_buoyancy_v<PressureGradient<false>>);
}

TEST_CASE("viscous force", "[models][force][viscous]") {
  ForceInput in;
  in.div_tau = Vec3(1e-3 * 200.0, 0, 0);
  CHECK_THAT(Viscous{}.force(in).x(), WithinRel(1.047198e-10, 1e-6));
  in.d = 2e-3;
  in.div_tau = Vec3(0, 0, -3.0);
  CHECK_THAT(Viscous{}.force(in).z(), WithinRel(-3.0 * 4.188790e-9, 1e-6));
}

TEST_CASE("virtual mass: fluid-acceleration force and the DEM's added mass", "[models][force][virtual_mass]") {
  const VirtualMass vm;
  ForceInput in;
  in.fluid_acceleration = Vec3(1, 0, 0);
  CHECK_THAT(vm.force(in).x(), WithinRel(2.617994e-7, 1e-6));
  CHECK_THAT(vm.added_mass(in), WithinRel(2.617994e-7, 1e-6));
  CHECK_THAT(vm.mass_ratio(1000.0, 2500.0), WithinRel(0.2, 1e-15));
  REQUIRE_THROWS_WITH(VirtualMass(VirtualMass::Params{-0.5}), Catch::StartsWith("VirtualMass::Params: c_add = -0.5"));
}

TEST_CASE("buoyancy equals the hydrostatic pressure-gradient force", "[models][force][buoyancy]") {
  ForceInput in;
  const Buoyancy down_z(Buoyancy::Params{Vec3(0, 0, -9.81)});
  CHECK_THAT(down_z.force(in).z(), WithinRel(5.136504e-6, 1e-6));
  in.grad_p = Vec3(0, 0, -9.81 * 1000.0);  // hydrostatic: grad p = rho g
  CHECK_THAT(down_z.force(in).z(), WithinRel(PressureGradient<>{}.force(in).z(), 1e-15));
  // the default is the library's one gravity, (0, -9.81, 0): the same force along +y
  CHECK(Buoyancy{}.params().gravity == cfddem::default_gravity());
  CHECK_THAT(Buoyancy{}.force(in).y(), WithinRel(5.136504e-6, 1e-6));
  CHECK(Buoyancy{}.force(in).z() == 0.0);
  const Buoyancy b(Buoyancy::Params{Vec3(0, -1.62, 0)});  // Moon, y up
  CHECK_THAT(b.force(in).y(), WithinRel(1000.0 * 5.235988e-10 * 1.62, 1e-6));
  REQUIRE_THROWS_WITH(Buoyancy(Buoyancy::Params{Vec3(0, 0, NAN)}), Catch::Contains("gravity must be finite"));
}

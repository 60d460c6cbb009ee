// SPDX-License-Identifier: MIT
// What the coupler checks about its composition: one gravity for all parts (refused at initialize()
// when the DEM, the fluid and the force models disagree, accepted when they agree).
#include "coupler_settling.hpp"

#include <cfddem/fluid/cartesian/collocated_piso.hpp>

#include <catch2/catch.hpp>

#include <string>

using namespace cfddem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {
using SN = drag::SchillerNaumann;
using Forces = coupling::ForceSet<SN, force::Buoyancy>;

/// One sphere at rest in the middle of a closed 8 mm box of still water.
struct Still {
  geometry::Scene scene;
  fluid::Quiescent fluid;
  dem::Engine<> engine;
  Still(const Vec3& g_fluid, const Vec3& g_dem)
      : scene(box()), fluid(scene, quiescent(g_fluid)),
        engine(scene, dem::MaterialTable({Material{settling::rho_p, 5e6, 0.25}}), engine_params(g_dem)) {
    engine.add_particle(0, 0.5 * settling::d, Vec3(0.004, 0.004, 0.004));
  }
  static dem::EngineParams engine_params(const Vec3& g) {
    dem::EngineParams ep;
    ep.dt = 1e-5;
    ep.skin = 0.35e-3;
    ep.gravity = g;
    return ep;
  }
  static geometry::Scene box() {
    geometry::Scene s;
    s.domain = geometry::Box{Vec3::Zero(), Vec3::Constant(0.008)};
    return s;
  }
  static fluid::Quiescent::Params quiescent(const Vec3& g) {
    fluid::Quiescent::Params qp;
    qp.cell_size = 2e-3;
    qp.nu = settling::nu;
    qp.gravity = g;
    return qp;
  }
  static coupling::CouplerParams params() {
    coupling::CouplerParams cp;
    cp.dt_fluid = 1e-4;
    cp.override_advice = true;
    cp.print_advice = false;
    return cp;
  }
};
}  // namespace

TEST_CASE("the coupler refuses parts that disagree on gravity, naming both vectors", "[coupling][gravity]") {
  SECTION("buoyancy along -z against the DEM's -y (the first-program mistake: 31 % too fast, drifting)") {
    Still s(default_gravity(), default_gravity());
    const force::Buoyancy down_z(force::Buoyancy::Params{Vec3(0.0, 0.0, -9.81)});
    coupling::Coupler<fluid::Quiescent, dem::Engine<>, Forces> c(s.fluid, s.engine, Still::params(), Forces(SN{}, down_z));
    REQUIRE_THROWS_AS(c.initialize(), InvalidArgument);
    REQUIRE_THROWS_WITH(c.initialize(), Contains("Coupler: the parts disagree on gravity") &&
                                            Contains("the DEM engine has gravity = (0, -9.81, 0) m/s^2") &&
                                            Contains("the force model 'buoyancy' has gravity = (0, 0, -9.81) m/s^2"));
    CHECK_FALSE(c.initialized());
  }
  SECTION("a fluid with 9.80665 against the DEM's 9.81") {
    Still s(Vec3(0.0, -9.80665, 0.0), default_gravity());
    coupling::Coupler<fluid::Quiescent, dem::Engine<>, Forces> c(s.fluid, s.engine, Still::params());
    REQUIRE_THROWS_WITH(c.initialize(), Contains("the DEM engine has gravity = (0, -9.81, 0) m/s^2") &&
                                            Contains("the fluid 'quiescent' has gravity = (0, -9.80665, 0) m/s^2"));
  }
  SECTION("step() initialises and so refuses too") {
    Still s(default_gravity(), Vec3::Zero());
    coupling::Coupler<fluid::Quiescent, dem::Engine<>, Forces> c(s.fluid, s.engine, Still::params());
    REQUIRE_THROWS_WITH(c.step(), Contains("the DEM engine has gravity = (0, 0, 0) m/s^2"));
  }
  SECTION("the isolated-particle reference refuses a force model with another gravity") {
    coupling::SettlingSetup setup = settling::ode_setup(0.01);
    const force::Buoyancy down_z(force::Buoyancy::Params{Vec3(0.0, 0.0, -9.81)});
    REQUIRE_THROWS_WITH(coupling::settle_isolated(Forces(SN{}, down_z), setup),
                        Contains("settle_isolated: the parts disagree on gravity") &&
                            Contains("SettlingSetup has gravity = (0, -9.81, 0) m/s^2"));
  }
}

TEST_CASE("parts that agree on gravity couple; every default is the one gravity", "[coupling][gravity]") {
  CHECK(dem::EngineParams{}.gravity == default_gravity());
  CHECK(force::Buoyancy::Params{}.gravity == default_gravity());
  CHECK(fluid::Quiescent::Params{}.gravity == default_gravity());
  CHECK(coupling::SettlingSetup{}.gravity == default_gravity());
  CHECK(default_gravity() == Vec3(0.0, -9.81, 0.0));

  SECTION("all defaults") {
    Still s(default_gravity(), default_gravity());
    coupling::Coupler<fluid::Quiescent, dem::Engine<>, Forces> c(s.fluid, s.engine, Still::params());
    REQUIRE_NOTHROW(c.initialize());
    // at rest only the buoyancy acts: rho_f V_p g upwards, V_p = pi d^3 / 6 = 1.43676e-9 m^3,
    // 1000 * 1.43676e-9 * 9.81 = 1.40946e-5 N
    CHECK_THAT(c.explicit_force()(1, 0), WithinRel(1.40946e-5, 1e-5));
    CHECK(c.explicit_force()(2, 0) == 0.0);
  }
  SECTION("another gravity, given to every part (the Moon, x down)") {
    const Vec3 moon(-1.62, 0.0, 0.0);
    Still s(moon, moon);
    coupling::Coupler<fluid::Quiescent, dem::Engine<>, Forces> c(s.fluid, s.engine, Still::params(),
                                                                 Forces(SN{}, force::Buoyancy(force::Buoyancy::Params{moon})));
    REQUIRE_NOTHROW(c.initialize());
    CHECK_THAT(c.explicit_force()(0, 0), WithinRel(1000.0 * 1.43676e-9 * 1.62, 1e-5));
  }
  SECTION("a fluid without gravity of its own (fluid::Piso) is not compared") {
    STATIC_REQUIRE_FALSE(DeclaresGravity<fluid::Piso>);
    STATIC_REQUIRE(DeclaresGravity<fluid::Quiescent>);
    STATIC_REQUIRE(DeclaresGravity<dem::Engine<>>);
    STATIC_REQUIRE(DeclaresGravity<force::Buoyancy>);
    STATIC_REQUIRE_FALSE(DeclaresGravity<SN>);
  }
}

TEST_CASE("GravityCheck: equal to round-off passes, anything else names both parts", "[core][gravity]") {
  GravityCheck g("Owner");
  g.add_vector("a", Vec3(0.0, -9.81, 0.0)).add_vector("b", Vec3(0.0, -9.81 * (1.0 + 1e-14), 0.0));
  REQUIRE(g.common().has_value());
  CHECK(*g.common() == Vec3(0.0, -9.81, 0.0));
  REQUIRE_THROWS_WITH(g.add_vector("c", Vec3(0.0, -9.81 * (1.0 + 1e-9), 0.0)),
                      Contains("Owner: the parts disagree on gravity: a has gravity") && Contains("but c has gravity"));
  GravityCheck none("Owner");
  none.add("a drag law", SN{});
  CHECK_FALSE(none.common().has_value());
}

TEST_CASE("each fluid declares what its pressure holds; the force sets that fit it compose", "[coupling][pressure]") {
  STATIC_REQUIRE_FALSE(fluid::Piso::pressure_includes_hydrostatic);  // no gravity in the PISO fluids
  STATIC_REQUIRE_FALSE(fluid::CollocatedPiso::pressure_includes_hydrostatic);
  STATIC_REQUIRE(fluid::Quiescent::pressure_includes_hydrostatic);  // grad p = g
  using coupling::detail::CompositionCheck;
  // the duct-cavity set (dynamic pressure plus Archimedes) over both PISO solvers
  STATIC_REQUIRE(CompositionCheck<fluid::Piso, coupling::DuctCavityForces>::value);
  STATIC_REQUIRE(CompositionCheck<fluid::CollocatedPiso, coupling::DuctCavityForces>::value);
  // the hydrostatic pressure gradient alone over the quiescent fluid; the settling set over either
  STATIC_REQUIRE(CompositionCheck<fluid::Quiescent, coupling::ForceSet<SN, force::PressureGradient<true>>>::value);
  STATIC_REQUIRE(CompositionCheck<fluid::Quiescent, coupling::SettlingForces<>>::value);
  STATIC_REQUIRE(CompositionCheck<fluid::Piso, coupling::SettlingForces<>>::value);
  // the wrong pairings (PressureGradient<true> over Piso, <false> over Quiescent, a field that does
  // not say) do not compile: tests/compile_fail/pressure_gradient_*.cpp
}

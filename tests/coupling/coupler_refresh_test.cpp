// SPDX-License-Identifier: MIT
// The DEM's coupling data are refreshed after the fluid step (CouplerParams::refresh_dem_data):
// with a uniform flow whose velocity and pressure gradient grow linearly in time, U = (0, 0, a t)
// and grad p / rho = (0, 0, b t), the DEM interval after coupling step k (fluid time k T_c after
// the step) must get u_f = a k T_c and the pressure-gradient force -V rho b k T_c with the refresh,
// and the values of the fluid before its step, a (k - 1) T_c and -V rho b (k - 1) T_c, without
// (the order of CFDEMcoupling). Hand values: T_c = 1e-3 s, a = 2 m/s^2, b = 3 m/s^3, r = 0.5 mm,
// V = 4/3 pi r^3 = 5.23599e-10 m^3, rho = 1000 kg/m^3.
// The DEM-side added mass: with force::VirtualMass (C_add = 0.5) the DEM integrates with X = C_add
// rho_f / rho_p = 0.5 * 1000 / 2500 = 0.2 by default, and with X = 0.4 when
// CouplerParams::dem_added_mass_ratio = 0.4 (LIGGGHTS's CAddRhoFluid set apart from the force).
#include <cfddem/coupling.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/fluid/prescribed.hpp>
#include <cfddem/models.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <type_traits>

using namespace cfddem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double a = 2.0, b = 3.0, tc = 1e-3;
struct Ramp {
  static constexpr bool pressure_includes_hydrostatic = false;  // no gravity here: a dynamic pressure
  Vec3 velocity(const Vec3&, double t) const { return Vec3(0.0, 0.0, a * t); }
  Vec3 pressure_gradient(const Vec3&, double t) const { return Vec3(0.0, 0.0, b * t); }
};
using Fluid = fluid::Prescribed<Ramp>;
using Engine = dem::Engine<>;
using Forces = coupling::ForceSet<drag::Stokes, force::PressureGradient<false>>;

template <class F = Forces>
void run(bool refresh, double x_dem = -1.0, double expect_x = 0.0) {
  geometry::Scene scene;
  scene.domain = geometry::Box{Vec3(0, 0, 0), Vec3(0.01, 0.01, 0.01)};
  Fluid fl(scene, Ramp{}, Fluid::Params{2.5e-3});
  const Material glass{2500.0, 1e7, 0.3};
  dem::EngineParams ep;
  ep.dt = 1e-5;
  ep.gravity.setZero();
  ep.skin = 1e-4;
  Engine eng(scene, dem::MaterialTable({glass}, dem::Interaction{0.5, 0.3, 0.0, 0.0}), ep);
  const double r = 0.5e-3, vol = 4.0 / 3.0 * pi * r * r * r;
  eng.add_particle(0, r, Vec3(0.005, 0.005, 0.005));
  coupling::CouplerParams cp;
  cp.dt_fluid = tc;
  cp.refresh_dem_data = refresh;
  cp.dem_added_mass_ratio = x_dem;
  cp.print_advice = false;
  cp.override_advice = true;
  coupling::Coupler<Fluid, Engine, F> sim(fl, eng, cp);
  sim.initialize();
  if constexpr (!std::is_same_v<F, Forces>) {
    sim.step();
    CHECK_THAT(eng.added_mass_coefficient()[0], WithinRel(expect_x, 1e-12));
    return;
  }
  for (int k = 1; k <= 3; ++k) {
    sim.step();
    CAPTURE(refresh, k);
    const double t_seen = (refresh ? k : k - 1) * tc;
    CHECK_THAT(eng.coupling_fluid_velocity()(2, 0), WithinAbs(a * t_seen, 1e-12));
    CHECK_THAT(eng.coupling_force()(2, 0), WithinAbs(-vol * 1000.0 * b * t_seen, 1e-18));
  }
}
}  // namespace

TEST_CASE("the DEM gets the fluid data after the fluid step with refresh_dem_data", "[coupling][refresh]") {
  run(true);
  run(false);
}

TEST_CASE("the DEM's added mass: from the virtual-mass force, or a ratio set apart", "[coupling][added_mass]") {
  using WithVm = coupling::ForceSet<drag::Stokes, force::VirtualMass>;
  run<WithVm>(true, -1.0, 0.2);
  run<WithVm>(true, 0.4, 0.4);
  run<WithVm>(false, 0.0, 0.0);
  coupling::CouplerParams bad;
  bad.dem_added_mass_ratio = std::nan("");
  CHECK_THROWS_AS(bad.validate(), InvalidArgument);
}

// SPDX-License-Identifier: MIT
// The time-step advice (coupling/time_step_advice.hpp, docs/coupling.md "Time-step advice"): every
// row at, below and above its bounds with a remedy that names the bound; a fluid at rest gives a
// Courant ratio of 0 (not nan); rows without data print "n/a"; the library's own settings (the
// README's DEM step, an ordinary 1 ms coupling step, the duct-cavity study's values) warn nothing.
#include "coupler_settling.hpp"

#include <cfddem/coupling/time_step_advice.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace cfddem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {
/// Inside every bound: DEM at 0.1 of its limit, fluid dt half its max, T_c / tau_p = 0.01,
/// V_cell / V_p = 10, no smoothing.
coupling::AdviceInput calm() {
  coupling::AdviceInput in;
  in.dt_dem = 1e-6;
  in.dem_limit = 1e-5;
  in.dem_limit_name = "rayleigh";
  in.dt_fluid = 1e-4;
  in.fluid_max_dt = 2e-4;
  in.tau_p_min = 1e-2;
  in.cell_volume_min = 1e-8;
  in.particle_volume_max = 1e-9;
  in.d_mean = 1.2e-3;
  return in;
}
coupling::AdviceLevel level(const coupling::AdviceInput& in, std::size_t row) { return coupling::advise(in).rows[row].level; }
}  // namespace

TEST_CASE("advice rows: ok, warn and refuse at the documented bounds", "[coupling][advice]") {
  using L = coupling::AdviceLevel;
  REQUIRE_FALSE(coupling::advise(calm()).warned());
  coupling::AdviceInput in = calm();
  // DEM: warn above 0.6 (the engine's default max_dt_fraction), refuse above 1
  in.dt_dem = 0.59e-5;
  CHECK(level(in, 0) == L::ok);
  in.dt_dem = 0.7e-5;
  CHECK(level(in, 0) == L::warn);
  CHECK_THAT(coupling::advise(in).rows[0].remedy, Contains("at most 0.6 x 1e-05 s"));
  in.dt_dem = 1.1e-5;
  CHECK(level(in, 0) == L::refuse);
  in = calm();
  // Courant: the fluid's own limit
  in.dt_fluid = 2.1e-4;
  in.tau_p_min = 1.0;  // keep the acceleration row ok
  CHECK(level(in, 1) == L::refuse);
  CHECK_THAT(coupling::advise(in).rows[1].remedy, Contains("at most 0.0002 s"));
  in = calm();
  // acceleration number: warn above 0.2, refuse above 0.5; the remedy is 0.2 tau_p
  in.dt_fluid = 1.9e-3;
  in.fluid_max_dt = INFINITY;
  CHECK(level(in, 2) == L::ok);
  in.dt_fluid = 3e-3;
  CHECK(level(in, 2) == L::warn);
  CHECK_THAT(coupling::advise(in).rows[2].remedy, Contains("at most 0.002 s"));
  in.dt_fluid = 6e-3;
  CHECK(level(in, 2) == L::refuse);
  in = calm();
  // V_cell / V_p: warn below 3, refuse below 1
  in.cell_volume_min = 2.5e-9;
  CHECK(level(in, 3) == L::warn);
  in.cell_volume_min = 0.9e-9;
  CHECK(level(in, 3) == L::refuse);
  in = calm();
  // smoothing L / d: warn above 4, refuse above 10; the remedy is 4 d
  in.smoothing_length = 3.9 * in.d_mean;
  CHECK(level(in, 4) == L::ok);
  in.smoothing_length = 5.0 * in.d_mean;
  CHECK(level(in, 4) == L::warn);
  CHECK_THAT(coupling::advise(in).rows[4].remedy, Contains("at most 0.0048 m"));
  in.smoothing_length = 11.0 * in.d_mean;
  CHECK(level(in, 4) == L::refuse);
}

TEST_CASE("advice: a fluid at rest has Courant ratio 0, rows without data print n/a", "[coupling][advice]") {
  coupling::AdviceInput in = calm();
  in.fluid_max_dt = INFINITY;  // what fluid::Piso::max_dt() returns for a fluid at rest
  const coupling::TimeStepAdvice a = coupling::advise(in);
  CHECK(a.rows[1].value == 0.0);
  CHECK(a.rows[1].level == coupling::AdviceLevel::ok);
  CHECK_THAT(a.table(), !Contains("nan"));
  in.tau_p_min = INFINITY;  // no drag
  in.dem_limit = 0.0;       // no particles yet
  const coupling::TimeStepAdvice b = coupling::advise(in);
  CHECK(std::isnan(b.rows[0].value));
  CHECK(std::isnan(b.rows[2].value));
  CHECK_THAT(b.table(), Contains("n/a") && !Contains("nan"));
  CHECK_FALSE(b.warned());
}

TEST_CASE("advice: the duct-cavity study's own settings warn nothing", "[coupling][advice]") {
  // examples/duct_cavity defaults (docs/validation.md "The time-step advice at start"): DEM step
  // 4.3e-6 s = 0.57 of the Rayleigh time, T_c = 1000 x 4.3e-6 s against tau_p = 0.0244 s (0.176),
  // L = 0.005 m for d = 1.4 mm (3.6), cells at d / dx = 0.84 (V_cell / V_p = 1 / (0.84^3 pi / 6) = 3.21)
  coupling::AdviceInput in;
  in.dt_dem = 4.3e-6;
  in.dem_limit = 4.3e-6 / 0.57;
  in.dem_limit_name = "rayleigh";
  in.dt_fluid = 4.3e-3;
  in.fluid_max_dt = 4.3e-3 / 0.9;
  in.tau_p_min = 0.0244;
  const double d = 1.4e-3, h = d / 0.84;
  in.cell_volume_min = h * h * h;
  in.particle_volume_max = pi / 6.0 * d * d * d;
  in.d_mean = d;
  in.smoothing_length = 0.005;
  const coupling::TimeStepAdvice a = coupling::advise(in);
  INFO(a.table());
  CHECK_THAT(a.rows[3].value, WithinRel(3.21, 1e-2));
  CHECK_FALSE(a.warned());
}

TEST_CASE("advice through the Coupler: the README's DEM step and a 1 ms coupling step warn nothing", "[coupling][advice]") {
  // The README's engine (examples/minimal: glass with E* = 3.3e8 Pa, nu = 0.23, dt = 4.3e-6 s) with
  // beads in water at rest (fluid::Piso, 2.5 mm cells), coupled every 232 DEM steps (0.998 ms).
  // Rayleigh time by hand: E = 2 E* (1 - nu^2) = 6.251e8 Pa, G = E / (2 (1 + nu)) = 2.541e8 Pa,
  // t_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766) = pi 0.7e-3 3.1366e-3 / 0.91411 = 7.546e-6 s,
  // so dt / t_R = 0.570 (below the engine's default max_dt_fraction 0.6). tau_p at the 0.2 m/s slip
  // of a settling bead: about 0.033 s (m / beta, Schiller-Naumann), T_c / tau_p = 0.03.
  const double r = 0.7e-3;
  const Material glass{2500.0, youngs_modulus_for_self_effective(3.3e8, 0.23), 0.23};
  const Material acrylic{1190.0, youngs_modulus_for_effective(3e6, 0.37, glass), 0.37};
  dem::MaterialTable materials({glass, acrylic}, dem::Interaction{.restitution = 0.69, .friction = 0.4, .rolling_friction = 0.7});
  geometry::Scene box;
  box.domain = geometry::Box{Vec3(0, 0, 0), Vec3(0.01, 0.03, 0.01)};
  dem::EngineParams params;
  params.dt = 4.3e-6;
  params.skin = 0.5 * r;
  params.expected_impact_speed = 0.5;
  params.wall_type = 1;
  dem::Engine<dem::contact::HertzMindlin, dem::rolling::Cdt> engine(box, materials, params);
  for (int k = 0; k < 4; ++k) engine.add_particle(0, r, Vec3(0.0025 + 0.005 * (k % 2), 0.02, 0.0025 + 0.005 * (k / 2)));
  fluid::Piso::Params pp;
  pp.cell_size = 2.5e-3;
  fluid::Piso fl(box, fluid::Inlet{}, pp);
  coupling::CouplerParams cp;
  cp.dt_fluid = 232 * 4.3e-6;
  cp.expected_slip = 0.2;
  cp.print_advice = false;
  using FS = coupling::ForceSet<drag::SchillerNaumann, force::Buoyancy>;
  coupling::Coupler<fluid::Piso, decltype(engine), FS> c(fl, engine, cp, FS(drag::SchillerNaumann{}, force::Buoyancy{}));
  c.initialize();
  const coupling::TimeStepAdvice& a = c.advice();
  INFO(a.table());
  CHECK_THAT(a.rows[0].value, WithinRel(0.570, 0.002));
  CHECK(a.rows[1].value == 0.0);  // at rest
  CHECK_THAT(a.rows[2].value, WithinRel(0.998e-3 / 0.0335, 0.03));
  CHECK_FALSE(a.warned());
  CHECK_THAT(a.table(), !Contains("nan"));
}

TEST_CASE("advice: the finite-difference d eps/dt is judged at short coupling intervals only", "[coupling][advice]") {
  // The duct-cavity stability map (docs/stability.md): with the finite-difference rate beds of light
  // beads broke down at chi^2 T_c / tau_p = 1e-4 to 6e-4; refuse below 1e-3, warn below 3e-3.
  coupling::AdviceInput in;
  in.dt_fluid = 4.3e-6;  // one DEM step per fluid step
  in.tau_p_min = 0.048;  // T_c / tau_p = 8.958e-5
  in.density_ratio_min = 1.05;  // chi^2 T_c / tau_p = 1.1025 x 8.958e-5 = 9.877e-5
  const std::size_t row = 5;
  CHECK(std::isnan(coupling::advise(in).rows[row].value));  // particle flux (the default): not judged
  CHECK(coupling::advise(in).rows[row].level == coupling::AdviceLevel::ok);
  in.finite_difference_rate = true;
  const coupling::TimeStepAdvice a = coupling::advise(in);
  CHECK_THAT(a.rows[row].value, WithinRel(1.1025 * 4.3e-6 / 0.048, 1e-12));
  CHECK(a.rows[row].level == coupling::AdviceLevel::refuse);
  // the remedy: T_c >= 3e-3 tau_p / chi^2 = 3e-3 x 0.048 / 1.1025 = 1.306e-4 s
  CHECK_THAT(a.rows[row].remedy, Contains("particle_flux") && Contains("at least 0.000130612 s"));
  in.dt_fluid = 1.3e-4;  // 2.986e-3: warns
  CHECK(coupling::advise(in).rows[row].level == coupling::AdviceLevel::warn);
  in.dt_fluid = 4.3e-3;  // the study's interval: 0.0988, ok
  CHECK(coupling::advise(in).rows[row].level == coupling::AdviceLevel::ok);
  in.dt_fluid = 4.3e-6;
  in.density_ratio_min = 10.0;  // heavy beads at one DEM step: 100 x 8.958e-5 = 8.96e-3, ok
  CHECK(coupling::advise(in).rows[row].level == coupling::AdviceLevel::ok);
}

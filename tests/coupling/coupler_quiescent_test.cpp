// SPDX-License-Identifier: MIT
// The coupler on a quiescent fluid (one-way: no fluid solve) against the isolated-particle ODE for
// the same forces: this checks the loop, the DEM sub-cycling with the implicit drag recomputed every
// DEM step, and the added-mass effective mass.
//
// References: docs/reference.md section 13 (independent forward integration, dt = 1e-5 s, quoted to about 3
// digits): Schiller-Naumann fall time over 0.4 m 2.056 s, terminal 0.1970 m/s (C_M = 0 and 0.5:
// 2.061 s), Di Felice (C_M 0.5) 2.284 s / 0.1773 m/s, Koch-Hill-Ladd (C_M 0.5) 2.665 s / 0.1513 m/s.
// Hand check (python, RK4 at dt = 1e-5 s, g = 9.81): Schiller-Naumann C_M = 0 gives 2.05588 s and
// 0.197032 m/s; C_M = 0.5 gives 2.06103 s.
#include "coupler_settling.hpp"

#include <catch2/catch.hpp>

using namespace cfddem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using SN = drag::SchillerNaumann;

namespace {
/// Quiescent column coupled run: fall time over @p height.
template <class Forces>
coupling::FallMeasures quiescent_fall(const Forces& forces, double height, double dt_fluid, double dt_dem = 1e-5,
                                      coupling::DragUpdate du = coupling::DragUpdate::current_velocity) {
  const double h = 4.0 * settling::d;
  const geometry::Scene s = settling::column(h, 4, height);
  fluid::Quiescent::Params qp;
  qp.cell_size = h;
  qp.nu = settling::nu;
  qp.rho = settling::rho_f;
  fluid::Quiescent fl(s, qp);
  auto eng = settling::engine(s, dt_dem);
  eng.add_particle(0, 0.5 * settling::d, settling::release(s, h));
  coupling::CouplerParams cp;
  cp.dt_fluid = dt_fluid;
  cp.drag_update = du;
  cp.expected_slip = 0.2;
  cp.override_advice = true;  // the advice warns about T_c / tau_p; this test measures that effect
  coupling::Coupler<fluid::Quiescent, dem::Engine<>, Forces> c(fl, eng, cp, forces);
  return settling::fall(c, height);
}
}  // namespace

TEST_CASE("isolated-particle ODE reproduces docs/reference.md 13", "[coupling][coupler][ode]") {
  const auto s = settling::ode_setup(0.4);
  const auto sn = coupling::settle_isolated(coupling::ForceSet<SN, force::PressureGradient<true>>{}, s);
  CHECK_THAT(sn.fall_time, WithinAbs(2.056, 0.0006));
  CHECK_THAT(sn.terminal_velocity, WithinAbs(0.1970, 0.00006));
  CHECK_THAT(sn.fall_time, WithinRel(2.05588, 2e-5));  // hand RK4 (header comment)
  const auto vm = coupling::settle_isolated(coupling::ForceSet<SN, force::PressureGradient<true>, force::VirtualMass>{}, s);
  CHECK_THAT(vm.fall_time, WithinAbs(2.061, 0.0006));
  CHECK_THAT(vm.terminal_velocity, WithinAbs(0.1970, 0.00006));
  const auto df = coupling::settle_isolated(
      coupling::ForceSet<drag::DiFelice, force::PressureGradient<true>, force::VirtualMass>{}, s);
  CHECK_THAT(df.fall_time, WithinAbs(2.284, 0.0006));
  CHECK_THAT(df.terminal_velocity, WithinAbs(0.1773, 0.00006));
  const auto khl = coupling::settle_isolated(
      coupling::ForceSet<drag::KochHillLadd, force::PressureGradient<true>, force::VirtualMass>{}, s);
  CHECK_THAT(khl.fall_time, WithinAbs(2.665, 0.0006));
  CHECK_THAT(khl.terminal_velocity, WithinAbs(0.1513, 0.00006));
  // Buoyancy + dynamic pressure (zero gradient in still fluid) is the same physics.
  const auto bu = coupling::settle_isolated(
      coupling::ForceSet<SN, force::Buoyancy, force::PressureGradient<false>>(SN{}, force::Buoyancy{}, {}), s);
  CHECK_THAT(bu.fall_time, WithinRel(sn.fall_time, 1e-12));
  // Converged in dt: halving the step changes the fall time by far less than the 0.1 % tolerance.
  auto s2 = s;
  s2.dt = 5e-6;
  CHECK_THAT(coupling::settle_isolated(coupling::ForceSet<SN, force::PressureGradient<true>>{}, s2).fall_time,
             WithinRel(sn.fall_time, 1e-6));
  // time to 99 % of terminal (hand RK4: 0.1049 s)
  CHECK_THAT(sn.time_to_99pct, WithinAbs(0.1049, 0.0005));
}

TEST_CASE("quiescent coupled run matches the ODE to 0.1 % in fall time", "[coupling][coupler][quiescent]") {
  const double height = 0.15;
  const auto s = settling::ode_setup(height);
  SECTION("Schiller-Naumann, hydrostatic pressure gradient") {
    using FS = coupling::ForceSet<SN, force::PressureGradient<true>>;
    const auto ode = coupling::settle_isolated(FS{}, s);
    const auto run = quiescent_fall(FS{}, height, 5e-4);
    CHECK_THAT(run.fall_time, WithinRel(ode.fall_time, 1e-3));
    CHECK_THAT(run.terminal_velocity, WithinRel(ode.terminal_velocity, 1e-3));
  }
  SECTION("with virtual mass: the particle-inertia part as the DEM's effective mass") {
    using FS = coupling::ForceSet<SN, force::PressureGradient<true>, force::VirtualMass>;
    const auto ode = coupling::settle_isolated(FS{}, s);
    const auto run = quiescent_fall(FS{}, height, 5e-4);
    CHECK_THAT(run.fall_time, WithinRel(ode.fall_time, 1e-3));
    // the added mass slows the start: 99 % of terminal later than without it
    const auto ode0 = coupling::settle_isolated(coupling::ForceSet<SN, force::PressureGradient<true>>{}, s);
    CHECK(ode.time_to_99pct > ode0.time_to_99pct * 1.1);
    CHECK_THAT(run.time_to_99pct, WithinRel(ode.time_to_99pct, 0.02));
  }
  SECTION("Crank-Nicolson drag form") {
    using FS = coupling::ForceSet<SN, force::PressureGradient<true>>;
    const auto ode = coupling::settle_isolated(FS{}, s);
    const auto run = quiescent_fall(FS{}, height, 5e-4, 1e-5, coupling::DragUpdate::crank_nicolson);
    CHECK_THAT(run.fall_time, WithinRel(ode.fall_time, 1e-3));
  }
  SECTION("with the Basset history force") {
    using FS = coupling::ForceSet<SN, force::PressureGradient<true>>;
    auto sh = s;
    sh.history = true;
    const auto ode = coupling::settle_isolated(FS{}, sh);
    const auto ode0 = coupling::settle_isolated(FS{}, s);
    CHECK(ode.fall_time > ode0.fall_time);  // the history force resists the acceleration
    const double h = 4.0 * settling::d;
    const geometry::Scene sc = settling::column(h, 4, height);
    fluid::Quiescent::Params qp;
    qp.cell_size = h;
    fluid::Quiescent fl(sc, qp);
    auto eng = settling::engine(sc);
    eng.add_particle(0, 0.5 * settling::d, settling::release(sc, h));
    coupling::CouplerParams cp;
    cp.dt_fluid = 2e-4;
    cp.history = true;
    cp.override_advice = true;
    coupling::Coupler<fluid::Quiescent, dem::Engine<>, FS> c(fl, eng, cp);
    const auto run = settling::fall(c, height);
    CHECK_THAT(run.fall_time, WithinRel(ode.fall_time, 2e-3));
  }
}

TEST_CASE("coupling-interval independence once T_c resolves tau_p", "[coupling][coupler][interval]") {
  // tau_p at terminal ~ m / beta = 0.033 s; T_c / tau_p = 0.0075, 0.015, 0.03 for the three intervals.
  using FS = coupling::ForceSet<SN, force::PressureGradient<true>>;
  const double height = 0.1;
  const auto a = quiescent_fall(FS{}, height, 2.5e-4);
  const auto b = quiescent_fall(FS{}, height, 5e-4);
  const auto c = quiescent_fall(FS{}, height, 1e-3);
  // stated tolerance: 0.05 % in fall time between intervals 25, 50 and 100 DEM steps
  CHECK_THAT(b.fall_time, WithinRel(a.fall_time, 5e-4));
  CHECK_THAT(c.fall_time, WithinRel(a.fall_time, 5e-4));
  // and the error shrinks with the interval (first order in T_c)
  const auto ode = coupling::settle_isolated(FS{}, settling::ode_setup(height));
  CHECK(std::abs(a.fall_time - ode.fall_time) <= std::abs(c.fall_time - ode.fall_time) + 1e-6);
}

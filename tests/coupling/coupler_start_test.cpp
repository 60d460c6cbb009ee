// SPDX-License-Identifier: MIT
// Coupler::initialize() brings the parts to one consistent start: it hands the first void fraction
// to the fluid as its start state (no d eps/dt over the first fluid step, whether or not the user
// also calls initialize_void_fraction()), and it refuses what would leave particles uncoupled or the
// two clocks apart (coupling/start_checks.hpp). Also the smoothing accessor.
#include "coupler_settling.hpp"

#include <cfddem/models/smoothing/constant_diffusion.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace cfddem;
using Catch::Matchers::Contains;
using SN = drag::SchillerNaumann;
using FS = coupling::ForceSet<SN>;

namespace {
constexpr double h = 2e-3;

geometry::Scene closed_box() {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(6 * h, 6 * h, 6 * h)};
  return s;
}
/// An engine without gravity holding a 3 x 3 x 3 block of beads (d = 1.4 mm) at rest: nothing moves
/// unless the fluid does, so the fluid must stay at rest when it starts from the bed's eps_f.
dem::Engine<> bed_engine(const geometry::Scene& s) {
  dem::EngineParams ep;
  ep.dt = 1e-5;
  ep.gravity = Vec3::Zero();
  dem::Engine<> e(s, dem::MaterialTable({Material{2500.0, 5e6, 0.25}}), ep);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) e.add_particle(0, 0.7e-3, Vec3((1.6 + i) * h, (1.7 + j) * h, (1.8 + k) * h));
  return e;
}
coupling::CouplerParams quiet() {
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.print_advice = false;
  cp.override_advice = true;  // V_cell / V_p = 5.6 is fine; the test is not about the advice
  return cp;
}
double max_speed(const fluid::Piso& f) {
  const fluid::CellGridView c = f.cells();
  double m = 0.0;
  for (Index k = 0; k < c.counts[2]; ++k)
    for (Index j = 0; j < c.counts[1]; ++j)
      for (Index i = 0; i < c.counts[0]; ++i) m = std::max(m, f.velocity_at(c.origin + h * Vec3(i + 0.5, j + 0.5, k + 0.5)).norm());
  return m;
}
fluid::Piso::Params water() {
  fluid::Piso::Params p;
  p.cell_size = h;
  return p;
}
}  // namespace

TEST_CASE("initialize() hands the first void fraction to the fluid as its start state", "[coupling][start]") {
  const geometry::Scene s = closed_box();
  // 0: the coupler alone; 1: the user also calls initialize_void_fraction() after it (the old
  // examples did); both must give the same, resting fluid
  double speed[2];
  for (int user_call = 0; user_call < 2; ++user_call) {
    fluid::Piso fl(s, fluid::Inlet{}, water());
    auto eng = bed_engine(s);
    coupling::Coupler<fluid::Piso, dem::Engine<>, FS> c(fl, eng, quiet());
    c.initialize();
    if (user_call) fl.initialize_void_fraction();
    c.step();
    speed[user_call] = max_speed(fl);
  }
  CHECK(speed[0] == speed[1]);
  CHECK(speed[0] < 1e-12);
  // the control: the same bed's eps_f handed to a fluid without the start state is a volume change
  // over the first step (eps from 1 to the bed value), and the fluid moves
  fluid::Piso fl(s, fluid::Inlet{}, water());
  auto eng = bed_engine(s);
  coupling::CouplerParams cp = quiet();
  coupling::Coupler<fluid::Piso, dem::Engine<>, FS> c(fl, eng, cp);
  c.initialize();
  fluid::Piso::Params fp = water();  // a volume change over the step: the finite-difference rate
  fp.void_fraction_rate = fluid::VoidFractionRate::finite_difference;
  fluid::Piso fresh(s, fluid::Inlet{}, fp);
  std::copy(fl.void_fraction().begin(), fl.void_fraction().end(), fresh.void_fraction().begin());
  fresh.step(1e-3);
  CHECK(max_speed(fresh) > 1e-6);
}

TEST_CASE("initialize() refuses clocks that differ", "[coupling][start]") {
  const geometry::Scene s = closed_box();
  {
    fluid::Piso fl(s, fluid::Inlet{}, water());
    auto eng = bed_engine(s);
    eng.step(100);  // the DEM is 1e-3 s ahead
    coupling::Coupler<fluid::Piso, dem::Engine<>, FS> c(fl, eng, quiet());
    CHECK_THROWS_AS(c.initialize(), InvalidArgument);
    CHECK_THROWS_WITH(c.initialize(), Contains("DEM's time t = 0.001 s") && Contains("fluid's t = 0 s") &&
                                          Contains("ahead"));
  }
  {
    fluid::Piso fl(s, fluid::Inlet{}, water());
    fl.step(1e-3);  // the fluid is ahead
    auto eng = bed_engine(s);
    coupling::Coupler<fluid::Piso, dem::Engine<>, FS> c(fl, eng, quiet());
    CHECK_THROWS_WITH(c.initialize(), Contains("behind"));
  }
}

TEST_CASE("initialize() refuses a fluid grid that does not cover the DEM domain or the particles", "[coupling][start]") {
  const geometry::Scene dem_scene = closed_box();
  {
    geometry::Scene half = dem_scene;  // the fluid covers the lower half only
    half.domain.hi[1] = 3 * h;
    fluid::Piso fl(half, fluid::Inlet{}, water());
    auto eng = bed_engine(dem_scene);
    coupling::Coupler<fluid::Piso, dem::Engine<>, FS> c(fl, eng, quiet());
    CHECK_THROWS_AS(c.initialize(), InvalidArgument);
    CHECK_THROWS_WITH(c.initialize(), Contains("DEM domain [(0, 0, 0) m, (0.012, 0.012, 0.012) m]") &&
                                          Contains("fluid grid [(0, 0, 0) m, (0.012, 0.006, 0.012) m]"));
  }
  {
    geometry::Scene blocked = dem_scene;  // a solid block in the fluid over cells (3..5, 3..5, 3..5)
    blocked.solids.push_back(geometry::Box{Vec3(3 * h, 3 * h, 3 * h), Vec3(6 * h, 6 * h, 6 * h)});
    fluid::Piso fl(blocked, fluid::Inlet{}, water());
    auto eng = bed_engine(dem_scene);  // the bead at (3.6, 3.7, 3.8) h, id 26, lies in a blocked cell
    coupling::Coupler<fluid::Piso, dem::Engine<>, FS> c(fl, eng, quiet());
    CHECK_THROWS_WITH(c.initialize(), Contains("1 of 27 particles lie in no fluid cell") && Contains("id 26"));
  }
}

TEST_CASE("the coupler gives access to its smoothing model", "[coupling][start]") {
  const geometry::Scene s = closed_box();
  using Smoothed = coupling::Coupler<fluid::Piso, dem::Engine<>, FS, void_fraction::Divided, smoothing::ConstantDiffusion>;
  smoothing::ConstantDiffusion::Params sp;
  sp.length = 3e-3;
  // the bed's eps_f without smoothing, smoothed, and with the smoothing switched off through the accessor
  auto eps_of = [&](int variant) {
    fluid::Piso fl(s, fluid::Inlet{}, water());
    auto eng = bed_engine(s);
    if (variant == 0) {
      coupling::Coupler<fluid::Piso, dem::Engine<>, FS> c(fl, eng, quiet());
      c.initialize();
      return ScalarField(c.void_fraction());
    }
    Smoothed c(fl, eng, quiet(), FS{}, {}, smoothing::ConstantDiffusion(sp));
    CHECK(c.smoothing().params().length == 3e-3);
    if (variant == 2) c.smoothing() = smoothing::ConstantDiffusion(smoothing::ConstantDiffusion::Params{});
    c.initialize();
    return ScalarField(c.void_fraction());
  };
  const ScalarField plain = eps_of(0), smoothed = eps_of(1), off = eps_of(2);
  CHECK((smoothed - plain).cwiseAbs().maxCoeff() > 1e-3);  // the coupler's own instance smooths
  CHECK((off - plain).cwiseAbs().maxCoeff() == 0.0);       // and is the one the accessor changed
}

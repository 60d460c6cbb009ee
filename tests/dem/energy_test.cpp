// SPDX-License-Identifier: MIT
// Energy: a dilute gas of 1000 elastic (e = 1), frictionless spheres in a closed box conserves the
// total energy (kinetic + Hertz elastic (8/15) Y* sqrt(R*) delta^(5/2)) to < 1e-4 relative over 1e5
// steps; a damped gas (default pair-implicit treatment, e = 0.05, and e = 0.69 with friction) never
// gains energy.
#include "contact_setup.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace dem_test;

namespace {
template <class E>
void gas(E& eng, int n, double spacing, double speed) {
  std::mt19937_64 rng(7);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n))));
  for (int i = 0; i < n; ++i) {
    const int ix = i % side, iy = (i / side) % side, iz = i / (side * side);
    const Vec3 x = Vec3(ix, iy, iz) * spacing - Vec3::Constant(0.5 * spacing * (side - 1));
    eng.add_particle(0, r, x, Vec3(u() - 0.5, u() - 0.5, u() - 0.5) * (2.0 * speed));
  }
}
}  // namespace

TEST_CASE("elastic frictionless dilute gas: energy drift < 1e-4 over 1e5 steps", "[dem][energy]") {
  // 1000 spheres on a 10^3 lattice of spacing 3 mm in a 32 mm box: solid fraction 0.044.
  EngineParams p = params(2e-7, 0.2);
  p.skin = 3e-4;
  p.reorder_every = 10000;
  Engine<> eng(box_scene(0.016), table(Interaction{1.0, 0.0, 0.0, 0.0}), p);
  gas(eng, 1000, 3e-3, 0.1);
  const double e0 = eng.total_energy();
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    eng.step(1000);
    worst = std::max(worst, std::abs(eng.total_energy() - e0) / e0);
  }
  INFO("collisions happened: neighbour rebuilds = " << eng.rebuild_count());
  CHECK(eng.rebuild_count() > 10);
  CHECK(worst < 1e-4);
}

TEST_CASE("damped gas never gains energy (pair-implicit default and LIGGGHTS treatment)", "[dem][energy]") {
  for (int mode = 0; mode < 3; ++mode) {
    CAPTURE(mode);
    const contact::HertzMindlin::Params cp = mode == 0   ? contact::HertzMindlin::Params{}
                                             : mode == 1 ? contact::HertzMindlin::Params{true, contact::NormalDamping::pair_implicit, false}
                                                         : contact::HertzMindlin::Params::liggghts();
    EngineParams p = params(1e-6, 1.0);
    p.skin = 2e-4;
    // Dense: spacing 1.45 mm for d = 1.4 mm, speeds 1 m/s, so many simultaneous contacts.
    Engine<contact::HertzMindlin, rolling::Cdt> eng(box_scene(0.006), table(Interaction{0.05, 0.3, 0.2, 0.0}), p, cp);
    gas(eng, 512, 1.45e-3, 1.0);
    double prev = eng.total_energy();
    const double e0 = prev;
    for (int k = 0; k < 200; ++k) {
      eng.step(10);
      const double e = eng.total_energy();
      CHECK(e <= prev * (1.0 + 1e-3));  // no gain beyond the Verlet fluctuation
      prev = std::min(prev, e);
    }
    CHECK(eng.total_energy() < 0.5 * e0);
  }
}

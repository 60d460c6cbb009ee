// SPDX-License-Identifier: MIT
// Per-particle coupling state follows the particle, not its index: the DEM may reorder its particles
// (dem::Engine reorder_every > 0) or remove them, and the Basset history, the correction's memory and
// the previous velocity of the added-mass reaction must move with each particle.
#include "coupler_settling.hpp"

#include <cfddem/coupling/particle_remap.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <vector>

using namespace cfddem;

TEST_CASE("IdTracker maps new indices to old ones across reordering, removal and insertion",
          "[coupling][remap]") {
  coupling::IdTracker t;
  const std::vector<std::int64_t> a{0, 1, 2, 3};
  REQUIRE(t.update(a));  // first call: everything is new
  for (const Index o : t.old_index_of_new()) CHECK(o == -1);
  CHECK_FALSE(t.update(a));  // nothing changed
  // reordering: index 0 now holds id 2 (was at index 2), ...
  const std::vector<std::int64_t> b{2, 0, 3, 1};
  REQUIRE(t.update(b));
  CHECK(std::vector<Index>(t.old_index_of_new().begin(), t.old_index_of_new().end()) == std::vector<Index>{2, 0, 3, 1});
  // removal of id 0 (the last particle takes its index) and insertion of id 4
  const std::vector<std::int64_t> c{2, 1, 3, 4};
  REQUIRE(t.update(c));
  CHECK(std::vector<Index>(t.old_index_of_new().begin(), t.old_index_of_new().end()) == std::vector<Index>{0, 3, 2, -1});
}

TEST_CASE("remap_blocks moves fixed-size blocks and fills new ones", "[coupling][remap]") {
  std::vector<double> v{1, 2, 10, 20, 100, 200};  // three particles, two values each
  const std::vector<Index> old{2, -1, 0};
  remap_blocks(v, 2, old, -1.0);
  CHECK(v == std::vector<double>{100, 200, -1, -1, 1, 2});
}

namespace {
using SN = drag::SchillerNaumann;
using FS = coupling::ForceSet<SN, force::Buoyancy, force::PressureGradient<false>, force::VirtualMass>;

struct Track {
  std::vector<Vec3> x, v;  ///< by id
};

/// Four spheres of different sizes settling side by side (no contacts) in a two-way coupled column,
/// with history force, virtual mass and the self-induced velocity correction: all three keep state
/// per particle. Inserted in an order that is not the cell order, so the engine's first cell-order
/// reordering (after reorder_every DEM steps, when every history is well developed) permutes them.
Track settle(int reorder_every) {
  const double h = 1.5e-3;
  const geometry::Scene s = settling::column(h, 8, 0.02);
  fluid::Piso fl(s, fluid::Inlet{}, settling::water(h, 1e-11, 1e-10));
  dem::EngineParams ep;
  ep.dt = 1e-5;
  ep.skin = 0.35e-3;
  ep.reorder_every = reorder_every;
  dem::Engine<> eng(s, dem::MaterialTable({Material{settling::rho_p, 5e6, 0.25}}), ep);
  const std::array<double, 4> r{0.5e-3, 0.6e-3, 0.7e-3, 0.8e-3};
  const double w = 8 * h;
  for (int k = 0; k < 4; ++k)  // cell order (z, then y, then x): 1, 0, 3, 2
    eng.add_particle(0, r[k], Vec3((k % 2 ? 0.3 : 0.7) * w, s.domain.hi[1] - 0.004 - 0.0025 * k, (k < 2 ? 0.3 : 0.7) * w));
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.history = true;
  cp.override_advice = true;
  cp.print_advice = false;
  force::VirtualMass vm;
  coupling::Coupler<fluid::Piso, dem::Engine<>, FS, void_fraction::Divided, smoothing::None, coupling::ImplicitCoupling,
                    correction::RegularisedStokeslet>
      c(fl, eng, cp, FS(SN{}, force::Buoyancy{}, {}, vm));
  c.initialize();
  for (int k = 0; k < 40; ++k) c.step();
  Track t;
  for (std::int64_t id = 0; id < 4; ++id) {
    const Index i = eng.particles().index_of(id);
    t.x.push_back(eng.positions().col(i));
    t.v.push_back(eng.velocities().col(i));
  }
  return t;
}
}  // namespace

TEST_CASE("coupler state follows the particles when the DEM reorders them", "[coupling][coupler][remap]") {
  // never reordered / reordered after 20 of the 40 coupling steps (2,000 DEM steps)
  const Track fixed = settle(0), moving = settle(2000);
  for (std::size_t id = 0; id < 4; ++id) {
    INFO("id " << id);
    // The fluid's sources are summed in another particle order: differences at round-off level only.
    // (With state kept by index, the spheres' histories are exchanged at the reordering and the
    // velocities differ by 0.5 to 4 % here: checked by disabling the remap.)
    CHECK((moving.v[id] - fixed.v[id]).norm() < 1e-9 * fixed.v[id].norm());
    CHECK((moving.x[id] - fixed.x[id]).norm() < 1e-12);
  }
}

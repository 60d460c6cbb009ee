// SPDX-License-Identifier: MIT
// No silent breakdown in the DEM (docs/stability.md): placements that used to end in NaN or in beads
// shot out of the box are refused at the add call (InvalidArgument naming the new id and the value);
// a non-finite state, an escaped bead and a contact deeper than EngineParams::max_contact_overlap
// end the run in a NumericalError naming the step, the particle id and the value; a collision at
// the expected impact speed with the step near its accepted bound does not trip the checks.
#include "contact_setup.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace dem_test;
using Catch::Matchers::Contains;

namespace {
constexpr double h = 0.01;  // box_scene half width [m]
const Interaction inter{0.69, 0.4, 0.0, 0.0};
}  // namespace

TEST_CASE("two beads at the same point are refused", "[dem][breakdown]") {
  Engine<> eng(box_scene(), table(inter), params(1e-7));
  eng.add_particle(0, r, Vec3::Zero());
  // delta = 2 r - 0 = 2 r: twice the smaller radius.
  REQUIRE_THROWS_AS(eng.add_particle(0, r, Vec3::Zero()), InvalidArgument);
  REQUIRE_THROWS_WITH(eng.add_particle(0, r, Vec3::Zero()),
                      Contains("new particle 1") && Contains("overlaps particle 0") && Contains("by 2 of the smaller radius"));
  CHECK(eng.particle_count() == 1);
}

TEST_CASE("a 90 % overlap is refused, in one add and within a batch", "[dem][breakdown]") {
  Engine<> eng(box_scene(), table(inter), params(1e-7));
  // Centres 0.2 r apart: delta = 2 r - 0.2 r = 1.8 r.
  eng.add_particle(0, r, Vec3::Zero());
  REQUIRE_THROWS_WITH(eng.add_particle(0, r, Vec3(0.2 * r, 0, 0)), Contains("by 1.8 of the smaller radius"));
  Vec3Field x(3, 3);
  x.col(0) = Vec3(3e-3, 0, 0);
  x.col(1) = Vec3(-3e-3, 0, 0);
  x.col(2) = Vec3(-3e-3 + 0.2 * r, 0, 0);
  REQUIRE_THROWS_WITH(eng.add_particles(0, ScalarField::Constant(3, r), x),
                      Contains("new particle 3") && Contains("overlaps new particle 2"));
  CHECK(eng.particle_count() == 1);  // nothing of the batch was added
}

TEST_CASE("a large batch is checked against itself and the existing beads", "[dem][breakdown]") {
  // 5 x 5 lattice of 2.2 r spacing (no overlap) plus one existing bead under the lattice's bead 12:
  // more than 8 new beads take the hash-grid path.
  Engine<> eng(box_scene(), table(inter), params(1e-7));
  Vec3Field x(3, 25);
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 5; ++k) x.col(5 * i + k) = Vec3((i - 2) * 2.2 * r, 0, (k - 2) * 2.2 * r);
  REQUIRE_NOTHROW(eng.add_particles(0, ScalarField::Constant(25, r), x));
  Engine<> e2(box_scene(), table(inter), params(1e-7));
  e2.add_particle(0, r, Vec3(0, 0.5 * r, 0));  // 1.5 r overlap with the lattice's centre bead (index 12)
  REQUIRE_THROWS_WITH(e2.add_particles(0, ScalarField::Constant(25, r), x),
                      Contains("new particle 13") && Contains("overlaps particle 0") && Contains("by 1.5 of the smaller"));
  // A second layer 4 mm higher (clear of the first) with one overlap within the batch: ids 25..49.
  Vec3Field x2 = x;
  x2.row(1).array() += 4e-3;
  x2.col(24) = x2.col(23) + Vec3(0, 0, 0.5 * r);  // 1.5 r overlap of new beads 48 and 49
  REQUIRE_THROWS_WITH(eng.add_particles(0, ScalarField::Constant(25, r), x2),
                      Contains("new particle 49") && Contains("overlaps new particle 48"));
  CHECK(eng.particle_count() == 25);
}

TEST_CASE("the allowed placement overlap is the stated fraction", "[dem][breakdown]") {
  Engine<> eng(box_scene(), table(inter), params(1e-7));
  eng.add_particle(0, r, Vec3::Zero());
  // 0.08 r overlap (below max_placement_overlap = 0.1) is accepted, 0.12 r is not.
  REQUIRE_NOTHROW(eng.add_particle(0, r, Vec3(2.0 * r - 0.08 * r, 0, 0)));
  REQUIRE_THROWS_WITH(eng.add_particle(0, r, Vec3(-(2.0 * r - 0.12 * r), 0, 0)),
                      Contains("0.12 of the smaller radius") && Contains("max_placement_overlap = 0.1"));
  // Resting on the floor (gap = r) and pressed 0.08 r into a side wall are accepted.
  REQUIRE_NOTHROW(eng.add_particle(0, r, Vec3(0, -h + r, 0)));
  REQUIRE_NOTHROW(eng.add_particle(0, r, Vec3(h - 0.92 * r, 5e-3, 0)));
}

TEST_CASE("a bead outside the box, outside the -x face or half through a wall is refused", "[dem][breakdown]") {
  Engine<> eng(box_scene(), table(inter), params(1e-7));
  REQUIRE_THROWS_AS(eng.add_particle(0, r, Vec3(0, 2 * h, 0)), InvalidArgument);
  REQUIRE_THROWS_WITH(eng.add_particle(0, r, Vec3(0, 2 * h, 0)), Contains("new particle 0") && Contains("outside the domain box"));
  // Just outside the -x face (an inlet: still a contact wall for particles).
  geometry::Scene s = box_scene();
  s.faces[0] = geometry::FaceKind::inlet;
  Engine<> e2(s, table(inter), params(1e-7));
  REQUIRE_THROWS_WITH(e2.add_particle(0, r, Vec3(-h - 0.5 * r, 0, 0)), Contains("outside the domain box"));
  // Half through the -x wall: the centre on the face, overlap = r.
  REQUIRE_THROWS_WITH(e2.add_particle(0, r, Vec3(-h, 0, 0)), Contains("overlaps wall 0 by 1 of its radius"));
  // Centre inside a solid box.
  s.solids.push_back(geometry::Box{Vec3(-2e-3, -2e-3, -2e-3), Vec3(2e-3, 2e-3, 2e-3)});
  Engine<> e3(s, table(inter), params(1e-7));
  REQUIRE_THROWS_WITH(e3.add_particle(0, r, Vec3(1e-3, 0, 0)), Contains("inside a solid"));
  // Non-finite input.
  REQUIRE_THROWS_WITH(e3.add_particle(0, r, Vec3(NAN, 0, 0)), Contains("non-finite position"));
  REQUIRE_THROWS_WITH(e3.add_particle(0, r, Vec3(5e-3, 5e-3, 0), Vec3(INFINITY, 0, 0)), Contains("non-finite velocity"));
  CHECK(e3.particle_count() == 0);
}

TEST_CASE("a non-finite state during a run is a NumericalError naming the particle", "[dem][breakdown]") {
  for (const bool simd : {true, false}) {
    EngineParams p = params(1e-7);
    p.simd = simd;
    Engine<> eng(box_scene(), table(inter), p);
    eng.add_particle(0, r, Vec3(-3e-3, 0, 0));
    eng.add_particle(0, r, Vec3(3e-3, 0, 0));
    eng.step(3);                                  // lists built: the drift's displacement scan finds it
    eng.state().v(0, eng.particles().index_of(1)) = std::numeric_limits<double>::quiet_NaN();
    REQUIRE_THROWS_AS(eng.step(2), NumericalError);
    eng.state().v(0, eng.particles().index_of(1)) = std::numeric_limits<double>::quiet_NaN();
    REQUIRE_THROWS_WITH(eng.step(2), Contains("particle 1 has a non-finite state") && Contains("DEM step"));
  }
  // With stale lists (right after an addition) the rebuild's position check finds it.
  Engine<> eng(box_scene(), table(inter), params(1e-7));
  eng.add_particle(0, r, Vec3(-3e-3, 0, 0));
  eng.state().x(1, 0) = INFINITY;
  REQUIRE_THROWS_WITH(eng.step(), Contains("particle 0 has a non-finite state"));
}

TEST_CASE("a bead that left the box is a NumericalError", "[dem][breakdown]") {
  Engine<> eng(box_scene(), table(inter), params(1e-7));
  eng.add_particle(0, r, Vec3(-3e-3, 0, 0));
  eng.step(2);
  eng.state().x(0, 0) = -2 * h;  // as if tunnelled through the -x wall
  REQUIRE_THROWS_WITH(eng.step(), Contains("particle 0 left the domain box") && Contains("DEM step 2"));
}

TEST_CASE("a contact deeper than max_contact_overlap is a breakdown", "[dem][breakdown]") {
  // Head-on impact at 2 x 50 m/s with the step sized for 0.26 m/s. Hertz's largest overlap
  // delta_max = (15 m* v^2 / (16 Y* sqrt(R*)))^(2/5) with m* = m/2 = 1.796e-6 kg, R* = r/2 = 3.5e-4 m,
  // Y* = 3.3e8 Pa, v = 100 m/s: (15 * 1.796e-6 * 1e4 / (16 * 3.3e8 * 0.018708))^(0.4) = 3.75e-4 m = 0.54 r,
  // above the bound 0.25 (so the run must stop during the approach, before the rebound).
  for (const bool simd : {true, false}) {
    EngineParams p = params(1e-8);
    p.simd = simd;
    Engine<> eng(box_scene(), table(inter), p);
    eng.add_particle(0, r, Vec3(-r - 1e-5, 0, 0), Vec3(50, 0, 0));
    eng.add_particle(0, r, Vec3(r + 1e-5, 0, 0), Vec3(-50, 0, 0));
    try {
      eng.step(20000);
      FAIL("no NumericalError");
    } catch (const NumericalError& e) {
      const std::string m = e.what();
      CHECK_THAT(m, Contains("the contact of particle 0 with particle 1") || Contains("the contact of particle 1 with particle 0"));
      CHECK_THAT(m, Contains("of 2 r_i r_j / (r_i + r_j)") && Contains("max_contact_overlap = 0.25"));
      // Stopped as soon as the bound was passed: the overlap is just above 0.25 r.
      const double d = (eng.positions().col(0) - eng.positions().col(1)).norm();
      CHECK((2 * r - d) / r > 0.25);
      CHECK((2 * r - d) / r < 0.26);
    }
  }
  // A bead pressed into a wall at 100 m/s: Hertz with R* = r, m* = m gives 2^(0.6) x 0.54 r... also above.
  Engine<> eng(box_scene(), table(inter), params(1e-8));
  eng.add_particle(0, r, Vec3(0, -h + r + 1e-5, 0), Vec3(0, -100, 0));
  REQUIRE_THROWS_WITH(eng.step(20000), Contains("the contact of particle 0 with a wall"));
}

TEST_CASE("a collision at the expected speed with dt near its bound does not trip the checks", "[dem][breakdown]") {
  // dt = 0.57 of the Rayleigh time 7.546e-6 s (the duct-cavity study's step, accepted by the default
  // max_dt_fraction 0.6) at the expected impact speed 0.26 m/s: delta_max / r = 0.54 (0.26 / 100)^0.8
  // = 0.0046 (same Hertz estimate as above), far below 0.25.
  EngineParams p = params(4.3e-6);
  p.max_dt_fraction = 0.6;
  Engine<> eng(box_scene(), table(inter), p);
  eng.add_particle(0, r, Vec3(-r - 1e-5, 0, 0), Vec3(0.13, 0, 0));
  eng.add_particle(0, r, Vec3(r + 1e-5, 0, 0), Vec3(-0.13, 0, 0));
  REQUIRE_NOTHROW(eng.step(100));  // 430 us: the whole contact (38 us) and the rebound
  CHECK(eng.velocities()(0, 0) < 0.0);  // rebounded
}

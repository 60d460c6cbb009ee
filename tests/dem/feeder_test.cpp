// SPDX-License-Identifier: MIT
// Feeding during a run (dem/insert/feeder.hpp): the count due follows rate x time inside the
// window, beads that find no room wait (backlog) and are placed once room appears, the k-th bead's
// diameter does not depend on the call pattern, and the fed beads lie in the region without
// overlaps; bad parameters are refused.
#include <cfddem/dem/insert/feeder.hpp>
#include <cfddem/dem/particle_set.hpp>

#include <catch2/catch.hpp>

#include <vector>

using namespace cfddem;
using namespace cfddem::dem;
using Catch::Matchers::Contains;

namespace {
struct ClockEngine {  // what the Feeder uses of an engine, with a settable clock
  ParticleSet ps;
  double t = 0.0;
  double time() const { return t; }
  const ParticleSet& particles() const { return ps; }
  std::int64_t add_particle(int type, double r, const Vec3& x, const Vec3& v = Vec3::Zero()) {
    return ps.add(type, r, 2500.0, x, v);
  }
  void remove_particle(std::int64_t id) { ps.remove(id); }
};

geometry::Scene box() {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3(0, 0, 0), Vec3(0.02, 0.05, 0.02)};
  return s;
}

FeedParams hopper() {
  FeedParams p;
  p.region = geometry::Box{Vec3(0, 0.03, 0), Vec3(0.02, 0.05, 0.02)};
  p.rate = 2000.0;  // beads per second
  p.diameters = UniformSize{1.25e-3, 1.55e-3};
  p.start = 0.01;
  p.end = 0.06;
  p.seed = 4;
  return p;
}
}  // namespace

TEST_CASE("beads are fed at the rate inside the window", "[dem][insert][feed]") {
  ClockEngine e;
  Feeder f(box(), hopper());
  e.t = 0.005;  // before start
  CHECK(f.feed(e) == 0);
  CHECK(f.report().due == 0);
  // at t: floor(2000 (t - 0.01)) due
  for (double t : {0.0125, 0.02, 0.0301, 0.05}) {
    e.t = t;
    f.feed(e);
    const Index due = static_cast<Index>(std::floor(2000.0 * (t - 0.01) + 1e-9));
    CHECK(f.report().due == due);
    CHECK(f.report().inserted == due);
    CHECK(e.ps.size() == due);
  }
  e.t = 0.2;  // after end: 2000 x 0.05 = 100 in all
  f.feed(e);
  CHECK(f.report().due == 100);
  CHECK(e.ps.size() == 100);
  for (Index i = 0; i < e.ps.size(); ++i) {
    CHECK(e.ps.x(1, i) - e.ps.radius[i] >= 0.03);
    CHECK(e.ps.radius[i] >= 0.625e-3);
    CHECK(e.ps.radius[i] <= 0.775e-3);
    for (Index j = i + 1; j < e.ps.size(); ++j) REQUIRE((e.ps.x.col(i) - e.ps.x.col(j)).norm() >= e.ps.radius[i] + e.ps.radius[j]);
  }
  CHECK(f.inserted_diameters().size() == 100);
}

TEST_CASE("the k-th bead's diameter does not depend on the call pattern", "[dem][insert][feed]") {
  ClockEngine a, b;
  Feeder fa(box(), hopper()), fb(box(), hopper());
  a.t = 0.06;  // all 100 at once
  fa.feed(a);
  for (int k = 1; k <= 50; ++k) {  // 2 per call
    b.t = 0.01 + 0.001 * k;
    fb.feed(b);
  }
  REQUIRE(fb.report().inserted == 100);
  CHECK(fa.inserted_diameters() == fb.inserted_diameters());
  // and they are the stream of the distribution with the derived seed
  Random rng(derived_seed(4, 1));
  for (double d : fa.inserted_diameters()) CHECK(d == 2.0 * (0.5 * UniformSize{1.25e-3, 1.55e-3}.sample(rng)));
}

TEST_CASE("beads without room wait in the backlog", "[dem][insert][feed]") {
  ClockEngine e;
  FeedParams p = hopper();
  p.region = geometry::Box{Vec3(0.009, 0.04, 0.009), Vec3(0.011, 0.042, 0.011)};  // room for one bead
  p.diameters = FixedSize{1.4e-3};
  p.start = 0.0;
  Feeder f(box(), p);
  e.t = 0.0021;  // 4 due
  CHECK(f.feed(e) == 1);
  CHECK(f.report().due == 4);
  CHECK(f.report().backlog == 3);
  e.ps.x.col(0) = Vec3(0.01, 0.005, 0.01);  // the bead fell out of the region
  CHECK(f.feed(e) == 1);
  CHECK(f.report().backlog == 2);
  CHECK(f.report().calls == 2);
}

TEST_CASE("bad feed parameters are refused", "[dem][insert][feed]") {
  FeedParams p = hopper();
  p.rate = 0.0;
  REQUIRE_THROWS_WITH(Feeder(box(), p), Contains("FeedParams: rate = 0 1/s"));
  p = hopper();
  p.end = 0.0;
  REQUIRE_THROWS_WITH(Feeder(box(), p), Contains("must be after start"));
  p = hopper();
  p.diameters = UniformSize{2e-3, 1e-3};
  REQUIRE_THROWS_WITH(Feeder(box(), p), Contains("UniformSize: d_max"));
}

// SPDX-License-Identifier: MIT
// Random insertion: deterministic for a seed, non-overlapping (checked by brute force against each
// other, existing particles, the domain and a solid box), impossible requests rejected with the
// count placed, rounds with a settle callback, deletion region counts.
#include <cfddem/dem/insert/random_insertion.hpp>
#include <cfddem/dem/particle_set.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace cfddem;
using namespace cfddem::dem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

// The part of the Engine interface the Inserter uses, over a plain ParticleSet.
struct MockEngine {
  ParticleSet ps;
  const ParticleSet& particles() const { return ps; }
  std::int64_t add_particle(int type, double r, const Vec3& x, const Vec3& v = Vec3::Zero()) {
    return ps.add(type, r, 2500.0, x, v);
  }
  void remove_particle(std::int64_t id) { ps.remove(id); }
};

geometry::Scene box_scene() {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3(0, 0, 0), Vec3(0.02, 0.04, 0.02)};
  s.solids.push_back(geometry::Box{Vec3(0.005, 0.0, 0.005), Vec3(0.015, 0.01, 0.015)});  // a block on the floor
  return s;
}

InsertParams params(Index n, std::uint64_t seed) {
  InsertParams p;
  p.region = geometry::Box{Vec3(-0.01, 0.0, -0.01), Vec3(0.03, 0.02, 0.03)};  // extends past the domain
  p.count = n;
  p.radius = 0.7e-3;
  p.seed = seed;
  return p;
}

void check_clear(const std::vector<Vec3>& pos, double r, const geometry::Scene& s, const Vec3Field& ex,
                 const ScalarField& er) {
  for (std::size_t i = 0; i < pos.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      REQUIRE(pos[i][k] - r >= s.domain.lo[k]);
      REQUIRE(pos[i][k] + r <= s.domain.hi[k]);
    }
    REQUIRE((s.solids[0].closest_point(pos[i]) - pos[i]).norm() >= r);
    for (std::size_t j = i + 1; j < pos.size(); ++j) REQUIRE((pos[i] - pos[j]).norm() >= 2.0 * r);
    for (Index j = 0; j < ex.cols(); ++j) REQUIRE((pos[i] - ex.col(j)).norm() >= r + er[j]);
  }
}

}  // namespace

TEST_CASE("insertion is deterministic and non-overlapping", "[dem][insert]") {
  const geometry::Scene s = box_scene();
  const Vec3Field none(3, 0);
  const ScalarField no_r(0);
  // 1000 spheres of 0.7 mm: 1.44e-6 m^3 = 0.21 solid fraction of the open part of the region
  // (domain clip 0.02 x 0.02 x 0.02 m = 8e-6 m^3 minus the 1e-6 m^3 block)
  const InsertResult a = find_insertion_positions(params(1000, 7), s, none, no_r);
  const InsertResult b = find_insertion_positions(params(1000, 7), s, none, no_r);
  const InsertResult c = find_insertion_positions(params(1000, 8), s, none, no_r);
  REQUIRE(a.positions.size() == 1000);
  REQUIRE(c.positions.size() == 1000);
  for (std::size_t i = 0; i < a.positions.size(); ++i) REQUIRE(a.positions[i] == b.positions[i]);  // bitwise
  CHECK(a.positions[0] != c.positions[0]);
  check_clear(a.positions, 0.7e-3, s, none, no_r);
}

TEST_CASE("insertion avoids existing particles of other sizes", "[dem][insert]") {
  const geometry::Scene s = box_scene();
  const InsertResult first = find_insertion_positions(params(300, 1), s, Vec3Field(3, 0), ScalarField(0));
  Vec3Field ex(3, 300);
  ScalarField er(300);
  for (Index i = 0; i < 300; ++i) {
    ex.col(i) = first.positions[static_cast<std::size_t>(i)];
    er[i] = 1.5e-3;  // the existing spheres are bigger than they were placed for: overlap test uses er
  }
  // they may now overlap each other, which is the caller's business; new ones must clear them
  InsertParams p = params(500, 2);
  p.radius = 0.5e-3;
  const InsertResult r = find_insertion_positions(p, s, ex, er);
  REQUIRE(r.positions.size() == 500);
  check_clear(r.positions, 0.5e-3, s, ex, er);
}

TEST_CASE("impossible insertion is rejected with the count placed", "[dem][insert]") {
  const geometry::Scene s = box_scene();
  MockEngine e;
  Inserter ins(s);
  InsertParams p = params(20000, 3);  // 20000 spheres: 2.9e-5 m^3, 3.6x the region within the domain
  p.max_attempts = 200000;
  REQUIRE_THROWS_WITH(ins.insert(e, p), StartsWith("RandomInsertion: placed only ") &&
                                            Contains(" of 20000 spheres of radius 0.0007 m") &&
                                            Contains("after 200000 attempts"));
  CHECK(e.ps.size() == 0);  // nothing inserted
  CHECK(ins.counts().inserted == 0);
  p.require_all = false;
  const Index placed = ins.insert(e, p);
  CHECK(placed > 1000);
  CHECK(placed < 20000);
  CHECK(e.ps.size() == placed);
  CHECK(ins.counts().inserted == placed);
}

TEST_CASE("insertion parameters are validated", "[dem][insert]") {
  const geometry::Scene s = box_scene();
  InsertParams p = params(10, 1);
  p.radius = -1e-3;
  REQUIRE_THROWS_WITH(find_insertion_positions(p, s, Vec3Field(3, 0), ScalarField(0)),
                      StartsWith("InsertParams: radius = -0.001 m out of range (0, inf)"));
  p = params(10, 1);
  p.radius = 0.015;  // diameter 30 mm > region height 20 mm
  REQUIRE_THROWS_WITH(find_insertion_positions(p, s, Vec3Field(3, 0), ScalarField(0)),
                      Contains("less than one diameter"));
  p = params(10, 1);
  p.region.hi.x() = p.region.lo.x();
  REQUIRE_THROWS_AS(find_insertion_positions(p, s, Vec3Field(3, 0), ScalarField(0)), InvalidArgument);
}

TEST_CASE("rounds with settling between, and a deletion region", "[dem][insert]") {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3(0, 0, 0), Vec3(0.01, 0.01, 0.01)};
  MockEngine e;
  Inserter ins(s);
  InsertParams p;
  p.region = geometry::Box{Vec3(0, 0.005, 0), Vec3(0.01, 0.01, 0.01)};  // upper half
  p.count = 400;                                                        // more than fit at once
  p.radius = 0.5e-3;
  p.max_attempts = 50000;
  p.seed = 11;
  int settles = 0;
  // "settling": everything in the upper half drops by 5 mm, i.e. out of the insertion region
  auto settle = [&](MockEngine& eng, int round) {
    CHECK(round == settles);
    ++settles;
    for (Index i = 0; i < eng.ps.size(); ++i)
      if (eng.ps.x(1, i) > 0.005) eng.ps.x(1, i) -= 0.005;
  };
  const auto rep = ins.insert_in_rounds(e, p, 3, settle);
  REQUIRE(rep.size() >= 2);
  CHECK(rep[0].requested == 400);
  CHECK(rep[0].placed < 400);
  CHECK(rep[1].requested == 400 - rep[0].placed);
  Index total = 0;
  for (const auto& r : rep) total += r.placed;
  CHECK(total == e.ps.size());
  CHECK(ins.counts().inserted == total);
  CHECK(settles == static_cast<int>(rep.size()));
  // all rounds share the box: no two spheres overlap (rounds 2.. checked against settled ones)
  for (Index i = 0; i < e.ps.size(); ++i)
    for (Index j = i + 1; j < e.ps.size(); ++j)
      if (e.ps.x(1, i) > 0.005 && e.ps.x(1, j) > 0.005)  // the last round's spheres, still in place
        REQUIRE((e.ps.x.col(i) - e.ps.x.col(j)).norm() >= 1e-3);

  // deletion: count what is removed
  const Index before = e.ps.size();
  Index in_box = 0;
  const geometry::Box del{Vec3(0, 0, 0), Vec3(0.01, 0.002, 0.01)};
  for (Index i = 0; i < e.ps.size(); ++i) in_box += del.contains(e.ps.x.col(i)) ? 1 : 0;
  REQUIRE(in_box > 0);
  CHECK(ins.delete_in_region(e, del) == in_box);
  CHECK(ins.counts().deleted == in_box);
  CHECK(e.ps.size() == before - in_box);
  for (Index i = 0; i < e.ps.size(); ++i) CHECK_FALSE(del.contains(e.ps.x.col(i)));

  // a requirement that cannot be met in the rounds given
  MockEngine e2;
  Inserter ins2(s);
  InsertParams q = p;
  q.count = 5000;
  REQUIRE_THROWS_WITH(ins2.insert_in_rounds(e2, q, 2, [](MockEngine&, int) {}),
                      Contains("spheres did not fit after 2 rounds"));
}

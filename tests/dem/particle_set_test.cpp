// SPDX-License-Identifier: MIT
// ParticleSet: ids stay valid through removal (swap with last) and reordering; mass and inertia.
#include <cfddem/dem/particle_set.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using namespace cfddem::dem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

TEST_CASE("ParticleSet add, remove, permute", "[dem][particle_set]") {
  ParticleSet p;
  for (int i = 0; i < 5; ++i) p.add(0, 1e-3 * (i + 1), 1000.0, Vec3(i, 0, 0), Vec3(0, i, 0));
  // m = rho 4/3 pi r^3 = 4.18879e-6 kg for r = 1 mm, I = 0.4 m r^2 = 1.67552e-12 kg m^2.
  CHECK_THAT(p.mass[0], WithinRel(4.18879e-6, 1e-5));
  CHECK_THAT(p.inertia[0], WithinRel(1.67552e-12, 1e-5));
  p.remove(1);
  CHECK(p.size() == 4);
  CHECK(p.index_of(1) == -1);
  CHECK(p.index_of(4) == 1);  // the last moved into the hole
  CHECK(p.x(0, 1) == 4.0);
  CHECK(p.radius[1] == 5e-3);
  const std::vector<Index> perm{3, 2, 1, 0};
  p.apply_permutation(perm);
  for (std::int64_t id : {0, 2, 3, 4}) {
    const Index i = p.index_of(id);
    REQUIRE(i >= 0);
    CHECK(p.id[static_cast<std::size_t>(i)] == id);
    CHECK(p.x(0, i) == static_cast<double>(id));
    CHECK(p.v(1, i) == static_cast<double>(id));
  }
  CHECK(p.add(0, 1e-3, 1000.0, Vec3::Zero()) == 5);
  REQUIRE_THROWS_WITH(p.add(0, -1.0, 1000.0, Vec3::Zero()), Contains("radius = -1 m"));
  REQUIRE_THROWS_WITH(p.add(0, 1.0, 0.0, Vec3::Zero()), Contains("density = 0 kg/m^3"));
  REQUIRE_THROWS_WITH(p.remove(1), Contains("no particle with id 1"));
}

TEST_CASE("ParticleSet add_many equals repeated add", "[dem][particle_set]") {
  ParticleSet a, b;
  Vec3Field x(3, 3), v(3, 3);
  x << 0, 1, 2, 0, 0, 0, 0, 0, 0;
  v << 1, 2, 3, 0, 0, 0, 0, 0, 0;
  ScalarField r(3);
  r << 1e-3, 2e-3, 3e-3;
  a.add(0, 1e-3, 1000.0, Vec3(9, 9, 9));
  b.add(0, 1e-3, 1000.0, Vec3(9, 9, 9));
  CHECK(a.add_many(1, r, 1000.0, x, v) == 1);
  for (Index q = 0; q < 3; ++q) b.add(1, r[q], 1000.0, x.col(q), v.col(q));
  CHECK(a.id == b.id);
  CHECK(a.type == b.type);
  CHECK((a.x.array() == b.x.array()).all());
  CHECK((a.v.array() == b.v.array()).all());
  CHECK((a.mass.array() == b.mass.array()).all());
  CHECK((a.inertia.array() == b.inertia.array()).all());
  CHECK(a.index_of(3) == 3);
  r[1] = -1.0;
  REQUIRE_THROWS_WITH(a.add_many(0, r, 1000.0, x), Contains("radius = -1 m"));
  CHECK(a.size() == 4);  // nothing added on failure
}

// SPDX-License-Identifier: MIT
// Neighbour search checked against a brute-force O(N^2) oracle (the criterion of the list is
// |x_i - x_j| < r_i + r_j + skin at build time; completeness for touching pairs must hold until some
// particle has moved skin / 2), on uniform polydisperse and clustered configurations, with moving
// particles and many rebuilds; contact histories carried by ids across rebuilds and reordering.
#include <cfddem/dem/insert/random.hpp>
#include <cfddem/dem/neighbor.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace cfddem;
using namespace cfddem::dem;

namespace {

struct Config {
  Vec3Field x;
  ScalarField r;
  std::vector<std::int64_t> id;
};

// n spheres, radii uniform in [r_min, r_max]; uniform in a cube of edge L, or (clustered) in
// Gaussian clusters of width 2 r_max around 5 random centres.
Config make_config(Index n, double r_min, double r_max, double edge, bool clustered, std::uint64_t seed) {
  Random rng(seed);
  Config c;
  c.x.resize(3, n);
  c.r.resize(n);
  c.id.resize(static_cast<std::size_t>(n));
  std::vector<Vec3> centres;
  for (int k = 0; k < 5; ++k) centres.push_back(rng.uniform(Vec3::Zero(), Vec3::Constant(edge)));
  for (Index i = 0; i < n; ++i) {
    if (clustered) {
      // Box-Muller for a normal deviate (our own conversion; no std distributions)
      const Vec3& ctr = centres[static_cast<std::size_t>(i % 5)];
      for (int k = 0; k < 3; ++k) {
        const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
        c.x(k, i) = ctr[k] + 2.0 * r_max * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.141592653589793 * u2);
      }
    } else {
      c.x.col(i) = rng.uniform(Vec3::Zero(), Vec3::Constant(edge));
    }
    c.r[i] = rng.uniform(r_min, r_max);
    c.id[static_cast<std::size_t>(i)] = 1000 + 7 * i;  // ids unrelated to indices
  }
  return c;
}

using PairSet = std::set<std::pair<Index, Index>>;

PairSet brute_force(const Config& c, double skin) {
  PairSet s;
  for (Index i = 0; i < c.x.cols(); ++i)
    for (Index j = i + 1; j < c.x.cols(); ++j) {
      const double cut = c.r[i] + c.r[j] + skin;
      if ((c.x.col(i) - c.x.col(j)).squaredNorm() < cut * cut) s.insert({i, j});
    }
  return s;
}

PairSet listed(const VerletList& l) {
  PairSet s;
  for (Index i = 0; i < l.size(); ++i)
    for (Index k = l.offsets()[static_cast<std::size_t>(i)]; k < l.offsets()[static_cast<std::size_t>(i) + 1]; ++k)
      s.insert({i, l.neighbors()[static_cast<std::size_t>(k)]});
  return s;
}

}  // namespace

TEST_CASE("Verlet list equals the brute-force pair set", "[dem][neighbor]") {
  const double skin = GENERATE(0.0, 0.2e-3, 0.7e-3);
  const bool clustered = GENERATE(false, true);
  // polydisperse: radii 0.3 .. 1.2 mm (4x), 1500 spheres in a 20 mm cube (uniform: ~0.45 solid
  // fraction, overlapping freely; clustered: much denser)
  const Config c = make_config(1500, 0.3e-3, 1.2e-3, 0.02, clustered, 42 + static_cast<std::uint64_t>(clustered));
  VerletList list(VerletList::Params{skin});
  list.build(c.x, c.r, c.id);
  const PairSet ref = brute_force(c, skin);
  REQUIRE(ref.size() > 1500);  // the test is not vacuous
  CHECK(static_cast<Index>(ref.size()) == list.num_pairs());
  CHECK(listed(list) == ref);
  // rows hold only j > i, in increasing order
  for (Index i = 0; i < list.size(); ++i)
    for (Index k = list.offsets()[static_cast<std::size_t>(i)]; k < list.offsets()[static_cast<std::size_t>(i) + 1]; ++k) {
      REQUIRE(list.neighbors()[static_cast<std::size_t>(k)] > i);
      if (k > list.offsets()[static_cast<std::size_t>(i)])
        REQUIRE(list.neighbors()[static_cast<std::size_t>(k)] > list.neighbors()[static_cast<std::size_t>(k) - 1]);
    }
}

TEST_CASE("needs_rebuild triggers at half the skin", "[dem][neighbor]") {
  Config c = make_config(50, 0.5e-3, 0.5e-3, 0.01, false, 3);
  VerletList list(VerletList::Params{1e-3});
  CHECK(list.needs_rebuild(c.x));  // never built
  list.build(c.x, c.r, c.id);
  CHECK_FALSE(list.needs_rebuild(c.x));
  c.x(1, 7) += 0.49e-3;  // 0.49 skin
  CHECK_FALSE(list.needs_rebuild(c.x));
  CHECK_THAT(list.max_displacement_sq(c.x), Catch::Matchers::WithinRel(0.49e-3 * 0.49e-3, 1e-9));
  c.x(1, 7) += 0.02e-3;  // 0.51 skin
  CHECK(list.needs_rebuild(c.x));
  list.build(c.x, c.r, c.id);
  CHECK_FALSE(list.needs_rebuild(c.x));
  list.invalidate();
  CHECK(list.needs_rebuild(c.x));
  list.build(c.x, c.r, c.id);
  Vec3Field more(3, 51);
  more << c.x, Vec3(0.0, 0.0, 0.0);
  CHECK(list.needs_rebuild(more));  // count changed
}

TEST_CASE("moving particles: touching pairs always listed, across many rebuilds", "[dem][neighbor]") {
  const bool clustered = GENERATE(false, true);
  Config c = make_config(800, 0.4e-3, 1.0e-3, 0.02, clustered, 11);
  const double skin = 0.3e-3;
  VerletList list(VerletList::Params{skin});
  Random rng(5);
  Vec3Field vel(3, c.x.cols());
  for (Index i = 0; i < vel.cols(); ++i) vel.col(i) = rng.uniform(Vec3::Constant(-1.0), Vec3::Constant(1.0));
  const double dt = 2e-5;  // up to 3.5e-5 m per step: a rebuild every few steps
  int rebuilds = 0;
  for (int step = 0; step < 300; ++step) {
    if (list.needs_rebuild(c.x)) {
      list.build(c.x, c.r, c.id);
      ++rebuilds;
      if (rebuilds % 10 == 0) REQUIRE(listed(list) == brute_force(c, skin));
    }
    // completeness: every touching pair is in the current list
    const PairSet have = listed(list);
    const PairSet touching = brute_force(c, 0.0);
    for (const auto& p : touching) REQUIRE(have.count(p) == 1);
    c.x += vel * dt;
  }
  CHECK(rebuilds >= 30);
}

TEST_CASE("build is identical on 1 and 2 threads", "[dem][neighbor]") {
  const Config c = make_config(6000, 0.4e-3, 0.8e-3, 0.04, true, 99);  // above the parallel threshold
  VerletList a(VerletList::Params{0.5e-3}), b(VerletList::Params{0.5e-3});
#ifdef _OPENMP
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
#endif
  a.build(c.x, c.r, c.id);
#ifdef _OPENMP
  omp_set_num_threads(2);
#endif
  b.build(c.x, c.r, c.id);
#ifdef _OPENMP
  omp_set_num_threads(saved);
#endif
  CHECK(a.offsets() == b.offsets());
  CHECK(a.neighbors() == b.neighbors());
  CHECK(a.sorted_slots() == b.sorted_slots());
}

TEST_CASE("pair history follows the ids across rebuilds and reordering", "[dem][neighbor][history]") {
  Config c = make_config(1200, 0.5e-3, 0.9e-3, 0.025, true, 7);
  const double skin = 0.4e-3;
  VerletList list(VerletList::Params{skin});
  PairHistory<Vec3> h;
  list.build(c.x, c.r, c.id);
  h.update(list);
  REQUIRE(h.size() == list.num_pairs());
  REQUIRE(h.up_to_date(list));
  // tag every pair with a value made of its ids
  auto tag = [](std::int64_t a, std::int64_t b) { return Vec3(double(a), double(b), double(a * 3 + b)); };
  auto write_tags = [&](const VerletList& l, PairHistory<Vec3>& hist, const Config& cc) {
    for (Index i = 0; i < l.size(); ++i)
      for (Index k = l.offsets()[static_cast<std::size_t>(i)]; k < l.offsets()[static_cast<std::size_t>(i) + 1]; ++k) {
        const std::int64_t a = cc.id[static_cast<std::size_t>(i)];
        const std::int64_t b = cc.id[static_cast<std::size_t>(l.neighbors()[static_cast<std::size_t>(k)])];
        hist[k] = tag(std::min(a, b), std::max(a, b));
      }
  };
  // check: a pair listed before and now carries its tag, a new pair is zero
  auto check_tags = [&](const VerletList& l, const PairHistory<Vec3>& hist, const Config& cc,
                        const std::set<std::pair<std::int64_t, std::int64_t>>& before) {
    Index carried = 0, fresh = 0;
    for (Index i = 0; i < l.size(); ++i)
      for (Index k = l.offsets()[static_cast<std::size_t>(i)]; k < l.offsets()[static_cast<std::size_t>(i) + 1]; ++k) {
        const std::int64_t a = cc.id[static_cast<std::size_t>(i)];
        const std::int64_t b = cc.id[static_cast<std::size_t>(l.neighbors()[static_cast<std::size_t>(k)])];
        const auto key = std::make_pair(std::min(a, b), std::max(a, b));
        if (before.count(key)) {
          REQUIRE(hist[k] == tag(key.first, key.second));
          ++carried;
        } else {
          REQUIRE(hist[k] == Vec3::Zero());
          ++fresh;
        }
      }
    return std::make_pair(carried, fresh);
  };
  auto id_pairs = [](const VerletList& l, const Config& cc) {
    std::set<std::pair<std::int64_t, std::int64_t>> s;
    for (const auto& p : listed(l)) {
      const std::int64_t a = cc.id[static_cast<std::size_t>(p.first)], b = cc.id[static_cast<std::size_t>(p.second)];
      s.insert({std::min(a, b), std::max(a, b)});
    }
    return s;
  };

  Random rng(21);
  Index total_carried = 0, total_fresh = 0;
  for (int round = 0; round < 12; ++round) {
    write_tags(list, h, c);
    const auto before = id_pairs(list, c);
    // move everything a little (some pairs leave, some arrive) ...
    for (Index i = 0; i < c.x.cols(); ++i) c.x.col(i) += rng.uniform(Vec3::Constant(-0.6e-3), Vec3::Constant(0.6e-3));
    // ... and every third round reorder the particles (random shuffle or cell order)
    if (round % 3 == 1 || round % 3 == 2) {
      std::vector<Index> perm(static_cast<std::size_t>(c.x.cols()));
      if (round % 3 == 1) {
        for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = static_cast<Index>(i);
        for (std::size_t i = perm.size() - 1; i > 0; --i) std::swap(perm[i], perm[rng.bits() % (i + 1)]);
      } else {
        perm = cell_order_permutation(c.x, 2e-3);
      }
      Config p = c;
      for (std::size_t i = 0; i < perm.size(); ++i) {
        p.x.col(static_cast<Index>(i)) = c.x.col(perm[i]);
        p.r[static_cast<Index>(i)] = c.r[perm[i]];
        p.id[i] = c.id[static_cast<std::size_t>(perm[i])];
      }
      c = p;
      list.invalidate();
    }
    list.build(c.x, c.r, c.id);
    h.update(list);
    REQUIRE(h.size() == list.num_pairs());
    const auto [carried, fresh] = check_tags(list, h, c, before);
    total_carried += carried;
    total_fresh += fresh;
  }
  CHECK(total_carried > 10000);  // both kinds occur many times
  CHECK(total_fresh > 1000);
}

TEST_CASE("history of an aggregate type with an explicit zero", "[dem][neighbor][history]") {
  struct TwoVec {
    Vec3 xi, m;
  };
  ContactHistory<TwoVec> h(TwoVec{Vec3::Zero(), Vec3::Zero()});
  Config c = make_config(200, 0.5e-3, 0.5e-3, 0.008, false, 1);
  VerletList list(VerletList::Params{0.2e-3});
  list.build(c.x, c.r, c.id);
  h.update(list);
  REQUIRE(h.size() > 10);
  for (Index k = 0; k < h.size(); ++k) {
    REQUIRE(h[k].xi == Vec3::Zero());
    h[k].m = Vec3(1.0, 2.0, double(k));
  }
  const std::vector<ContactKey> keys = list.keys();
  list.build(c.x, c.r, c.id);  // same positions: same slots
  h.update(list);
  REQUIRE(list.keys() == keys);
  for (Index k = 0; k < h.size(); ++k) REQUIRE(h[k].m == Vec3(1.0, 2.0, double(k)));
}

TEST_CASE("wall list and wall history keyed by (id, wall)", "[dem][neighbor][history]") {
  // box walls x = 0 and x = L, y = 0 as three planes; distance = signed distance to the plane
  const double L = 0.01, skin = 0.3e-3;
  auto gap = [&](int w, const Vec3& p) { return w == 0 ? p.x() : (w == 1 ? L - p.x() : p.y()); };
  Config c = make_config(600, 0.4e-3, 0.8e-3, L, false, 17);
  WallList wl;
  WallHistory<Vec3> wh;
  wl.build(c.x, c.r, c.id, 3, skin, gap);
  wh.update(wl);
  Index brute = 0;
  for (Index i = 0; i < c.x.cols(); ++i)
    for (int w = 0; w < 3; ++w)
      if (gap(w, c.x.col(i)) < c.r[i] + skin) {
        ++brute;
        bool found = false;
        for (Index k = wl.offsets()[static_cast<std::size_t>(i)]; k < wl.offsets()[static_cast<std::size_t>(i) + 1]; ++k)
          found = found || wl.walls()[static_cast<std::size_t>(k)] == w;
        REQUIRE(found);
      }
  REQUIRE(brute > 50);
  CHECK(wl.num_contacts() == brute);
  for (Index k = 0; k < wh.size(); ++k) wh[k] = Vec3(double(wl.keys()[static_cast<std::size_t>(k)].a), double(wl.walls()[static_cast<std::size_t>(k)]), 1.0);
  // reverse the particle order: the history must follow the ids
  Config p = c;
  const Index n = c.x.cols();
  for (Index i = 0; i < n; ++i) {
    p.x.col(i) = c.x.col(n - 1 - i);
    p.r[i] = c.r[n - 1 - i];
    p.id[static_cast<std::size_t>(i)] = c.id[static_cast<std::size_t>(n - 1 - i)];
  }
  wl.build(p.x, p.r, p.id, 3, skin, gap);
  wh.update(wl);
  for (Index i = 0; i < n; ++i)
    for (Index k = wl.offsets()[static_cast<std::size_t>(i)]; k < wl.offsets()[static_cast<std::size_t>(i) + 1]; ++k)
      REQUIRE(wh[k] == Vec3(double(p.id[static_cast<std::size_t>(i)]), double(wl.walls()[static_cast<std::size_t>(k)]), 1.0));
}

TEST_CASE("cell-order permutation", "[dem][neighbor]") {
  const Config c = make_config(3000, 0.5e-3, 0.5e-3, 0.02, false, 8);
  const double h = 1.5e-3;
  const auto perm = cell_order_permutation(c.x, h);
  std::vector<Index> sorted = perm;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) REQUIRE(sorted[i] == static_cast<Index>(i));
  const CellGrid g = CellGrid::covering(c.x, h);
  for (std::size_t i = 1; i < perm.size(); ++i) {
    const Index c0 = g.cell_of(c.x.col(perm[i - 1])), c1 = g.cell_of(c.x.col(perm[i]));
    REQUIRE(c0 <= c1);
    if (c0 == c1) REQUIRE(perm[i - 1] < perm[i]);  // stable
  }
}

TEST_CASE("neighbour search rejects bad input", "[dem][neighbor]") {
  REQUIRE_THROWS_WITH(VerletList(VerletList::Params{-1e-3}),
                      Catch::Matchers::StartsWith("VerletList::Params: skin = -0.001 m out of range [0, inf)"));
  Config c = make_config(10, 0.5e-3, 0.5e-3, 0.01, false, 2);
  VerletList list(VerletList::Params{1e-4});
  c.r[3] = 0.0;
  REQUIRE_THROWS_WITH(list.build(c.x, c.r, c.id),
                      Catch::Matchers::StartsWith("VerletList::build: radius[3] = 0 m out of range (0, inf)"));
  c.r[3] = 1e-3;
  c.id.pop_back();
  REQUIRE_THROWS_WITH(list.build(c.x, c.r, c.id), Catch::Matchers::Contains("same length"));
  c = make_config(10, 0.5e-3, 0.5e-3, 0.01, false, 2);
  c.x(0, 4) = NAN;
  REQUIRE_THROWS_AS(list.build(c.x, c.r, c.id), NumericalError);
}

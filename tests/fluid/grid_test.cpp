// SPDX-License-Identifier: MIT
// Grid over the duct-cavity scene: 9.5 N^3 fluid cells (the OpenFOAM anchor's blockMesh: 4864 / 9500 /
// 16416 for N = 8 / 10 / 12), cell location against a brute-force search over all cells, and the
// non-cubic-grid error.
#include <cfddem/fluid/grid.hpp>
#include <cfddem/geometry/duct_cavity.hpp>

#include <catch2/catch.hpp>

#include <random>

using namespace cfddem;

TEST_CASE("duct-cavity grid has 9.5 N^3 fluid cells", "[fluid][grid]") {
  const auto scene = geometry::duct_cavity();
  for (int n : {8, 10, 12}) {
    const fluid::Grid g(scene, fluid::Grid::Params{0.02 / n});
    CHECK(g.fluid_count() == Index(9.5 * n * n * n));
    CHECK(g.count(0) == n);
    CHECK(g.count(1) == 3 * n / 2);
    CHECK(g.count(2) == 17 * n / 2);
  }
}

TEST_CASE("cell location agrees with brute force", "[fluid][grid]") {
  const auto scene = geometry::duct_cavity();
  const fluid::Grid g(scene, fluid::Grid::Params{0.02 / 8});
  std::mt19937 rng(7);
  const Vec3 lo = scene.domain.lo, hi = scene.domain.hi;
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), uz(lo.z(), hi.z());
  const double h = g.cell_size();
  for (int t = 0; t < 400; ++t) {
    const Vec3 x(ux(rng), uy(rng), uz(rng));
    Index brute = -1;
    for (Index c = 0; c < g.size(); ++c) {
      const Vec3 d = (x - g.centre(c)).cwiseAbs();
      if ((d.array() < 0.5 * h).all()) brute = c;
    }
    REQUIRE(g.locate(x) == brute);
    // the mask agrees with the scene at the point's cell centre
    CHECK(g.is_fluid(brute) == !scene.is_solid(g.centre(brute)));
  }
  CHECK(g.locate(Vec3(0.0, 0.0, hi.z() + 1e-6)) == -1);
  CHECK(g.locate(Vec3(lo.x() - 1e-6, 0.0, 0.0)) == -1);
  const auto v = g.view();
  CHECK(v.size() == g.size());
  CHECK(v.index(3, 2, 5) == g.index(3, 2, 5));
  CHECK(v.volume[static_cast<std::size_t>(g.locate(Vec3(0.0, 0.01, 0.01)))] == Approx(h * h * h));
}

TEST_CASE("a cell size that does not divide the domain is refused", "[fluid][grid]") {
  const auto scene = geometry::straight_duct(0.02, 8.5);
  REQUIRE_THROWS_WITH(fluid::Grid(scene, fluid::Grid::Params{0.003}),
                      Catch::Contains("not a whole number: the cells would not be cubic"));
  REQUIRE_THROWS_AS(fluid::Grid(scene, fluid::Grid::Params{-1.0}), InvalidArgument);
}

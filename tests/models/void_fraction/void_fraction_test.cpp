// SPDX-License-Identifier: MIT
// Void-fraction models, stencils and averaging. References:
//  docs/reference.md 5.2 centre: 2 mm cube cell (8e-9 m^3), one d = 1 mm particle -> eps = 0.9345502; 14 such
//    particles -> 0.0837021, floored to 0.1; python3: lost volume (0.1 - 0.0837021) 8e-9 = 1.303829e-10 m^3.
//  docs/reference.md 5.3 divided: r_a = 0.6276065 R, r_b = 0.9085281 R, first diagonal point of shell a
//    (0.313803, 0.313803, 0.443785) R; R = 1 mm centred 0.1 mm right of a cell face: w_L = 10/29,
//    V_L = 1.444410e-9 m^3, V_R = 2.744380e-9 m^3.
//  docs/reference.md 6 averaging: centre model, one cell, v1 = (1,0,0), v2 = (0,1,0): number-weighted
//    (0.5, 0.5, 0); divided weights w1 = 1, w2 = 10/29: (0.743590, 0.256410, 0). Volume-weighted with
//    r2 = 2 r1: (1, 8)/9.
#include <cfddem/models/void_fraction.hpp>

#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <vector>

using namespace cfddem;
using namespace cfddem::void_fraction;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
StructuredCells cube_grid(double h, Index n) {
  StructuredCells g;
  g.h = Vec3::Constant(h);
  g.n = {n, n, n};
  return g;
}
double total_solid(const StructuredCells& g, const ScalarField& eps) {
  double s = 0.0;
  for (Index c = 0; c < g.size(); ++c)
    if (g.is_fluid(c)) s += (1.0 - eps[c]) * g.cell_volume(c);
  return s;
}
}  // namespace

TEST_CASE("centre: docs/reference.md 5.2 and the floor is reported", "[models][void_fraction][centre]") {
  const StructuredCells g = cube_grid(2e-3, 1);
  VoidFractionField<Centre> vf;
  ScalarField eps;
  Vec3Field x = Vec3Field::Constant(3, 1, 1e-3);
  ScalarField r = ScalarField::Constant(1, 0.5e-3);
  auto rep = vf.update(g, x, r, eps);
  CHECK_THAT(eps[0], WithinRel(0.9345502, 1e-7));
  CHECK(rep.lossless());
  x = Vec3Field::Constant(3, 14, 1e-3);
  r = ScalarField::Constant(14, 0.5e-3);
  rep = vf.update(g, x, r, eps);
  CHECK(eps[0] == 0.1);
  CHECK(rep.floored_cells == 1);
  CHECK_THAT(rep.lost_to_floor, WithinRel(1.303829e-10, 1e-6));
  CHECK_THAT(rep.deposited + rep.lost_to_floor, WithinRel(rep.particle_volume, 1e-14));
}

TEST_CASE("divided: the 29 points and docs/reference.md's straddling particle", "[models][void_fraction][divided]") {
  const Divided dv;
  const auto& pts = dv.unit_points();
  CHECK_THAT(pts[1].x(), WithinRel(0.3138033, 1e-6));
  CHECK_THAT(pts[1].y(), WithinRel(0.3138033, 1e-6));
  CHECK_THAT(pts[1].z(), WithinRel(0.4437848, 1e-6));
  CHECK_THAT(pts[12].norm(), WithinRel(0.6276065, 1e-6));  // axis point +x of shell a
  CHECK_THAT(pts[12].x(), WithinRel(0.6276065, 1e-6));
  CHECK_THAT(pts[28].z(), WithinRel(0.9085281, 1e-6));     // +z of shell b
  // Two cells split at x = 0, large in y and z; R = 1 mm centred at x = +0.1 mm.
  StructuredCells g;
  g.origin = Vec3(-5e-3, 0, 0);
  g.h = Vec3(5e-3, 10e-3, 10e-3);
  g.n = {2, 1, 1};
  VoidFractionField<Divided> vf;
  ScalarField eps;
  Vec3Field x(3, 1);
  x.col(0) = Vec3(0.1e-3, 5e-3, 5e-3);
  const ScalarField r = ScalarField::Constant(1, 1e-3);
  const auto rep = vf.update(g, x, r, eps);
  const double vc = 5e-3 * 1e-4;
  CHECK_THAT((1.0 - eps[0]) * vc, WithinRel(1.444410e-9, 1e-6));
  CHECK_THAT((1.0 - eps[1]) * vc, WithinRel(2.744380e-9, 1e-6));
  const CellWeights& w = vf.weights();
  REQUIRE(w.count(0) == 2);
  CHECK(w.cells(0)[0] == 1);  // centre cell first
  CHECK_THAT(w.weights(0)[0], WithinRel(19.0 / 29.0, 1e-14));
  CHECK_THAT(w.weights(0)[1], WithinRel(10.0 / 29.0, 1e-14));
  CHECK(rep.lossless());
}

TEMPLATE_TEST_CASE("void fraction conserves the particle volume", "[models][void_fraction]", Centre, Divided,
                   Trilinear, Gaussian) {
  // 6^3 cells of 2 mm with a solid block, 300 particles of r = 0.2..0.9 mm (some straddle walls and
  // solid cells, some sit in solid cells and are reported as uncoupled).
  StructuredCells g = cube_grid(2e-3, 6);
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(g.size()), 1);
  for (Index k = 0; k < 2; ++k)
    for (Index j = 0; j < 2; ++j)
      for (Index i = 0; i < 2; ++i) mask[static_cast<std::size_t>(g.flat(i, j, k))] = 0;
  g.fluid = mask.data();
  // Cut cells: the top layer holds only 60 % fluid volume (the denominator of eps_f there).
  std::vector<double> vol(static_cast<std::size_t>(g.size()), 8e-9);
  for (Index j = 0; j < 6; ++j)
    for (Index i = 0; i < 6; ++i) vol[static_cast<std::size_t>(g.flat(i, j, 5))] = 0.6 * 8e-9;
  g.volume = vol.data();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(0.0, 12e-3), rad(0.2e-3, 0.9e-3);
  const Index n = 300;
  Vec3Field x(3, n);
  ScalarField r(n);
  for (Index p = 0; p < n; ++p) {
    x.col(p) = Vec3(pos(rng), pos(rng), pos(rng));
    r[p] = rad(rng);
  }
  VoidFractionField<TestType> vf(typename VoidFractionField<TestType>::Params{0.01});
  ScalarField eps;
  const auto rep = vf.update(g, x, r, eps);
  INFO(TestType::name << ": uncoupled " << rep.uncoupled_particles << ", floored cells " << rep.floored_cells);
  CHECK(rep.uncoupled_particles > 0);  // the solid block holds some centres
  // Whatever the floor removes (cut cells overfill for some models) is reported, so the books balance.
  CHECK((rep.floored_cells == 0) == (rep.lost_to_floor == 0.0));
  CHECK_THAT(total_solid(g, eps), WithinRel(rep.particle_volume - rep.lost_outside - rep.lost_to_floor, 1e-13));
  CHECK_THAT(rep.deposited, WithinRel(total_solid(g, eps), 1e-13));
  for (Index c = 0; c < g.size(); ++c) {
    CHECK(eps[c] <= 1.0);
    if (!g.is_fluid(c)) CHECK(eps[c] == 1.0);
  }
  SECTION("without cut cells nothing hits the floor and the volume is conserved exactly") {
    g.volume = nullptr;
    const auto full = vf.update(g, x, r, eps);
    CHECK(full.floored_cells == 0);
    CHECK_THAT(total_solid(g, eps), WithinRel(full.particle_volume - full.lost_outside, 1e-13));
  }
  SECTION("stencils: fluid cells, weights sum to 1, constant fields interpolate exactly, spreading conserves") {
    const CellWeights& w = vf.weights();
    Vec3Field u_cells = Vec3Field::Zero(3, g.size());
    u_cells.colwise() = Vec3(0.3, -1.2, 2.5);
    Vec3Field f(3, n);
    Vec3 f_total = Vec3::Zero();
    for (Index p = 0; p < n; ++p) {
      f.col(p) = Vec3(std::sin(p), std::cos(p), 0.1 * p);
      if (!w.coupled(p)) continue;
      double s = 0.0;
      for (Index k = 0; k < w.count(p); ++k) {
        CHECK(g.is_fluid(w.cells(p)[k]));
        CHECK(w.weights(p)[k] > 0.0);
        s += w.weights(p)[k];
      }
      CHECK_THAT(s, WithinRel(1.0, 1e-14));
      const Vec3 u = w.interpolate(p, u_cells);
      CHECK_THAT(u.x(), WithinRel(0.3, 1e-14));
      CHECK_THAT(u.y(), WithinRel(-1.2, 1e-14));
      CHECK_THAT(u.z(), WithinRel(2.5, 1e-14));
      f_total += f.col(p);
    }
    Vec3Field f_cells;
    w.spread(f, f_cells);
    const Vec3 spread_total = f_cells.rowwise().sum();
    CHECK_THAT((spread_total - f_total).norm(), WithinAbs(0.0, 1e-12 * f_total.norm()));
  }
}

TEST_CASE("trilinear interpolates linear fields exactly away from walls", "[models][void_fraction][trilinear]") {
  const StructuredCells g = cube_grid(1.0, 5);
  Vec3Field f(3, g.size());
  for (Index k = 0; k < 5; ++k)
    for (Index j = 0; j < 5; ++j)
      for (Index i = 0; i < 5; ++i) {
        const Vec3 c = g.centre(i, j, k);
        f.col(g.flat(i, j, k)) = Vec3(2.0 * c.x() - c.y() + 3.0, c.z(), 1.0);
      }
  Vec3Field x(3, 2);
  x.col(0) = Vec3(1.7, 2.2, 3.4);
  x.col(1) = Vec3(2.5, 2.5, 2.5);
  CellWeights w;
  w.build(Trilinear{}, g, x, ScalarField::Constant(2, 0.1));
  for (Index p = 0; p < 2; ++p) {
    const Vec3 v = w.interpolate(p, f);
    CHECK_THAT(v.x(), WithinRel(2.0 * x(0, p) - x(1, p) + 3.0, 1e-13));
    CHECK_THAT(v.y(), WithinRel(x(2, p), 1e-13));
  }
  CHECK(w.count(1) == 1);  // exactly at a cell centre
}

TEST_CASE("gaussian: a particle much smaller than a cell stays in its cell", "[models][void_fraction][gaussian]") {
  const StructuredCells g = cube_grid(1e-2, 3);
  Vec3Field x = Vec3Field::Constant(3, 1, 1.3e-2);
  CellWeights w;
  w.build(Gaussian{}, g, x, ScalarField::Constant(1, 1e-4));
  REQUIRE(w.count(0) == 1);
  CHECK(w.cells(0)[0] == g.flat(1, 1, 1));
  // A large one spreads symmetrically: centred in the middle cell, the 6 face neighbours are equal.
  x.col(0) = g.centre(1, 1, 1);
  w.build(Gaussian{}, g, x, ScalarField::Constant(1, 1e-2));
  CHECK(w.count(0) == 27);
  std::vector<double> face;
  for (Index k = 0; k < w.count(0); ++k) {
    const Vec3 c = g.centre(w.cells(0)[k] % 3, (w.cells(0)[k] / 3) % 3, w.cells(0)[k] / 9);
    if (std::abs((c - x.col(0)).norm() - 1e-2) < 1e-12) face.push_back(w.weights(0)[k]);
  }
  REQUIRE(face.size() == 6);
  for (const double fw : face) CHECK_THAT(fw, WithinRel(face[0], 1e-12));
}

TEST_CASE("velocity averaging: number (CFDEM dense) and volume weighted", "[models][void_fraction][averaging]") {
  StructuredCells g;
  g.origin = Vec3(-5e-3, 0, 0);
  g.h = Vec3(5e-3, 10e-3, 10e-3);
  g.n = {2, 1, 1};
  Vec3Field v(3, 2);
  v.col(0) = Vec3(1, 0, 0);
  v.col(1) = Vec3(0, 1, 0);
  Vec3Field x(3, 2);
  SECTION("centre model, one cell") {
    x.col(0) = Vec3(-2e-3, 5e-3, 5e-3);
    x.col(1) = Vec3(-3e-3, 5e-3, 5e-3);
    CellWeights w;
    ScalarField r(2);
    r << 1e-4, 2e-4;
    w.build(Centre{}, g, x, r);
    Vec3Field us;
    VelocityAverage(AverageWeighting::number).compute(w, v, r, us);
    CHECK_THAT(us(0, 0), WithinRel(0.5, 1e-15));
    CHECK_THAT(us(1, 0), WithinRel(0.5, 1e-15));
    CHECK(us.col(1).norm() == 0.0);  // empty cell
    VelocityAverage(AverageWeighting::volume).compute(w, v, r, us);
    CHECK_THAT(us(0, 0), WithinRel(1.0 / 9.0, 1e-14));
    CHECK_THAT(us(1, 0), WithinRel(8.0 / 9.0, 1e-14));
  }
  SECTION("divided weights 1 and 10/29 in the left cell (docs/reference.md 6)") {
    x.col(0) = Vec3(-2.5e-3, 5e-3, 5e-3);  // wholly inside the left cell
    x.col(1) = Vec3(0.1e-3, 5e-3, 5e-3);   // the straddling particle
    const ScalarField r = ScalarField::Constant(2, 1e-3);
    CellWeights w;
    w.build(Divided{}, g, x, r);
    Vec3Field us;
    VelocityAverage(AverageWeighting::number).compute(w, v, r, us);
    CHECK_THAT(us(0, 0), WithinRel(29.0 / 39.0, 1e-14));  // 1 / (1 + 10/29) = 0.743590
    CHECK_THAT(us(1, 0), WithinRel(10.0 / 39.0, 1e-14));  // (10/29) / (39/29) = 0.256410
  }
}

TEST_CASE("void fraction bad parameters", "[models][void_fraction]") {
  using VF = VoidFractionField<Centre>;
  REQUIRE_THROWS_WITH(VF(VF::Params{0.0}), Catch::StartsWith("VoidFractionField::Params: eps_min = 0 out of range (0, 1)"));
  REQUIRE_THROWS_WITH(VF(VF::Params{1.0}), Catch::StartsWith("VoidFractionField::Params: eps_min = 1 out of range (0, 1)"));
  StructuredCells g;
  g.h = Vec3(1e-3, -1e-3, 1e-3);
  REQUIRE_THROWS_WITH(g.validate(), Catch::StartsWith("StructuredCells: h = -0.001 m out of range (0, inf)"));
  REQUIRE_THROWS_WITH(Divided(Divided::Params{0.5}), Catch::StartsWith("Divided::Params: porosity = 0.5"));
  REQUIRE_THROWS_WITH(Gaussian(Gaussian::Params{-1.0, 3.0}), Catch::StartsWith("Gaussian::Params: sigma_factor = -1"));
}

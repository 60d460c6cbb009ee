// SPDX-License-Identifier: MIT
// Smoothing. References: docs/reference.md 7.1 (1D, 5 cells, dx = 1, zero-gradient ends, system
// (1 + 2c) f_i - c f_(i+-1) = f0_i with c = L^2/dx^2 and 1 + c in the end rows):
//   L = 1: f0 = (0,0,1,0,0) -> (1,2,5,2,1)/11; eps0 = (1,1,0.4,1,1) -> (0.945455, 0.890909,
//   0.727273, 0.890909, 0.945455), sum 4.4; L = 0.5: (0.985366, 0.926829, 0.575610, ...).
//   docs/reference.md 7.2 temporal: f = 0.4, f_ref = 1, gamma = 0.5 -> 0.6.
#include <cfddem/models/smoothing.hpp>

#include <catch2/catch.hpp>

#include <cstdint>
#include <iomanip>
#include <limits>
#include <random>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace cfddem;
using namespace cfddem::smoothing;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
StructuredCells line(Index n) {
  StructuredCells g;
  g.n = {n, 1, 1};
  return g;
}
double weighted_sum(const StructuredCells& g, const ScalarField& f) {
  double s = 0.0;
  for (Index c = 0; c < g.size(); ++c)
    if (g.is_fluid(c)) s += g.cell_volume(c) * f[c];
  return s;
}
}  // namespace

TEST_CASE("constant diffusion: docs/reference.md 7.1 1D example", "[models][smoothing][constant_diffusion]") {
  const StructuredCells g = line(5);
  ConstantDiffusion cd(ConstantDiffusion::Params{1.0});
  ScalarField f(5);
  f << 0, 0, 1, 0, 0;
  cd.smooth(g, f);
  const double ref[5] = {1.0 / 11, 2.0 / 11, 5.0 / 11, 2.0 / 11, 1.0 / 11};
  for (int i = 0; i < 5; ++i) CHECK_THAT(f[i], WithinRel(ref[i], 1e-11));
  ScalarField eps(5);
  eps << 1, 1, 0.4, 1, 1;
  cd.smooth_bounded(g, eps, 0.1, 1.0);
  const double ref_eps[5] = {0.945455, 0.890909, 0.727273, 0.890909, 0.945455};
  for (int i = 0; i < 5; ++i) CHECK_THAT(eps[i], WithinRel(ref_eps[i], 1e-6));
  CHECK_THAT(eps.sum(), WithinRel(4.4, 1e-12));
  CHECK(cd.last_clamp() < 1e-12);
  ConstantDiffusion half(ConstantDiffusion::Params{0.5});
  eps << 1, 1, 0.4, 1, 1;
  half.smooth(g, eps);
  CHECK_THAT(eps[0], WithinRel(0.985366, 1e-6));
  CHECK_THAT(eps[1], WithinRel(0.926829, 1e-6));
  CHECK_THAT(eps[2], WithinRel(0.575610, 1e-6));
}

TEST_CASE("constant diffusion in 3D: conservative and bounded with solid cells", "[models][smoothing][constant_diffusion]") {
  StructuredCells g;
  g.h = Vec3(1e-3, 2e-3, 1.5e-3);
  g.n = {12, 10, 8};
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(g.size()), 1);
  for (Index k = 2; k < 6; ++k)
    for (Index j = 3; j < 7; ++j)
      for (Index i = 4; i < 6; ++i) mask[static_cast<std::size_t>(g.flat(i, j, k))] = 0;
  g.fluid = mask.data();
  std::vector<double> vol(static_cast<std::size_t>(g.size()), 3e-9);  // h product, with one cut layer
  for (Index j = 0; j < 10; ++j)
    for (Index i = 0; i < 12; ++i) vol[static_cast<std::size_t>(g.flat(i, j, 0))] = 0.5 * 3e-9;
  g.volume = vol.data();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  ScalarField eps(g.size());
  for (Index c = 0; c < g.size(); ++c) eps[c] = g.is_fluid(c) ? u(rng) : 1.0;
  const double before = weighted_sum(g, eps);
  ConstantDiffusion cd(ConstantDiffusion::Params{3e-3});
  cd.smooth_bounded(g, eps, 0.1, 1.0);
  INFO("CG iterations " << cd.last_iterations() << ", largest clamp " << cd.last_clamp());
  INFO("before " << std::setprecision(17) << before << " after " << weighted_sum(g, eps));
  CHECK_THAT(weighted_sum(g, eps), WithinRel(before, 1e-10));
  CHECK(cd.last_clamp() < 1e-10);
  CHECK(cd.last_iterations() > 0);
  CHECK(cd.last_iterations() < 200);
  for (Index c = 0; c < g.size(); ++c) {
    CHECK(eps[c] >= 0.1);
    CHECK(eps[c] <= 1.0);
  }
  SECTION("vector fields, per component") {
    Vec3Field v(3, g.size());
    for (Index c = 0; c < g.size(); ++c) v.col(c) = g.is_fluid(c) ? Vec3(u(rng), -u(rng), 0.0) : Vec3::Zero();
    ScalarField vw(g.size());
    for (Index c = 0; c < g.size(); ++c) vw[c] = g.cell_volume(c);
    const Vec3 total = v * vw;
    cd.smooth(g, v);
    const Vec3 after = v * vw;
    CHECK_THAT(after.x(), WithinRel(total.x(), 1e-10));
    CHECK_THAT(after.y(), WithinRel(total.y(), 1e-10));
    CHECK_THAT(after.z(), WithinAbs(0.0, 1e-20));
  }
  SECTION("a very long length gives the fluid-cell mean") {
    ConstantDiffusion wide(ConstantDiffusion::Params{1.0});
    ScalarField f(g.size());
    for (Index c = 0; c < g.size(); ++c) f[c] = g.is_fluid(c) ? u(rng) : 0.0;
    double vol = 0.0;
    for (Index c = 0; c < g.size(); ++c) vol += g.is_fluid(c) ? g.cell_volume(c) : 0.0;
    const double mean = weighted_sum(g, f) / vol;
    wide.smooth(g, f);
    for (Index c = 0; c < g.size(); ++c)
      if (g.is_fluid(c)) CHECK_THAT(f[c], WithinRel(mean, 1e-3));
  }
}

TEST_CASE("constant diffusion: parallel solve, same bits on any thread count, residual checked independently",
          "[models][smoothing][constant_diffusion]") {
  // 22 x 16 x 15 = 5280 cells (above parallel_min_cells, so the solve runs in its OpenMP region)
  // with a solid block. The answer must solve f - L^2 lap f = f0 to the CG tolerance: the residual
  // |V f0 - A f| / |V f0| is recomputed here from the stencil written out afresh (row c:
  // V f_c + L^2 sum_faces (A_f / d) (f_c - f_nb) over fluid neighbours), and the three fields of a
  // vector solve and the scalar solve must be identical for 1, 2 and 3 threads.
  StructuredCells g;
  g.h = Vec3(1e-3, 1e-3, 1e-3);
  g.n = {22, 16, 15};
  REQUIRE(g.size() >= ConstantDiffusion::parallel_min_cells);
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(g.size()), 1);
  for (Index k = 4; k < 9; ++k)
    for (Index j = 0; j < 6; ++j)
      for (Index i = 0; i < 22; ++i) mask[static_cast<std::size_t>(g.flat(i, j, k))] = 0;
  g.fluid = mask.data();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ScalarField f0(g.size());
  Vec3Field v0(3, g.size());
  for (Index c = 0; c < g.size(); ++c) {
    f0[c] = g.is_fluid(c) ? 0.5 + 0.5 * u(rng) : 0.0;
    v0.col(c) = g.is_fluid(c) ? Vec3(u(rng), u(rng), 1e-3 * u(rng)) : Vec3::Zero();
  }
  ConstantDiffusion::Params sp{2.5e-3};  // L / h = 2.5, as in the duct cavity at 12 cells per Dh
  sp.tolerance = 1e-10;
  auto residual = [&](const ScalarField& f, const ScalarField& b0) {
    const double l2 = sp.length * sp.length, coef = l2 * g.h[0];  // A_f / d = h^2 / h
    double rr = 0.0, bb = 0.0;
    for (Index k = 0; k < g.n[2]; ++k)
      for (Index j = 0; j < g.n[1]; ++j)
        for (Index i = 0; i < g.n[0]; ++i) {
          const Index c = g.flat(i, j, k);
          if (!g.is_fluid(c)) continue;
          double row = g.cell_volume(c) * f[c];
          const Index nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
          for (const auto& q : nb)
            if (g.inside(q[0], q[1], q[2]) && g.is_fluid(g.flat(q[0], q[1], q[2])))
              row += coef * (f[c] - f[g.flat(q[0], q[1], q[2])]);
          const double b = g.cell_volume(c) * b0[c];
          rr += (b - row) * (b - row);
          bb += b * b;
        }
    return std::sqrt(rr / bb);
  };
  auto run = [&](int threads) {
#ifdef _OPENMP
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
#else
    (void)threads;
#endif
    ConstantDiffusion cd(sp);
    ScalarField f = f0;
    Vec3Field v = v0;
    cd.smooth(g, f);
    cd.smooth(g, v);
#ifdef _OPENMP
    omp_set_num_threads(before);
#endif
    return std::pair{f, v};
  };
  const auto [f1, v1] = run(1);
  CHECK(residual(f1, f0) < 1e-10);
  for (int q = 0; q < 3; ++q) {
    ScalarField vq = v1.row(q).transpose(), v0q = v0.row(q).transpose();
    INFO("component " << q);
    CHECK(residual(vq, v0q) < 1e-10);
  }
  for (int threads : {2, 3}) {
    const auto [f, v] = run(threads);
    INFO(threads << " threads");
    CHECK((f.array() == f1.array()).all());
    CHECK((v.array() == v1.array()).all());
  }
}

TEST_CASE("smoothing: none, temporal relaxation, bad parameters", "[models][smoothing]") {
  const StructuredCells g = line(3);
  ScalarField f(3);
  f << 0.4, 0.5, 0.6;
  None{}.smooth(g, f);
  CHECK(f[0] == 0.4);
  STATIC_REQUIRE(is_noop_v<None>);
  CHECK_THAT(TemporalRelaxation::relax(0.4, 1.0, 0.5), WithinRel(0.6, 1e-15));
  TemporalRelaxation tr;
  ScalarField first = ScalarField::Constant(3, 1.0);
  tr.smooth_bounded(g, first, 0.1, 1.0);  // first call passes through
  CHECK(first[1] == 1.0);
  ScalarField second = ScalarField::Constant(3, 0.4);
  tr.smooth_bounded(g, second, 0.1, 1.0);
  CHECK_THAT(second[1], WithinRel(0.6, 1e-15));
  ConstantDiffusion zero;  // length 0: identity
  zero.smooth(g, f);
  CHECK(f[2] == 0.6);
  REQUIRE_THROWS_WITH(ConstantDiffusion(ConstantDiffusion::Params{-1e-3}),
                      Catch::StartsWith("ConstantDiffusion::Params: length = -0.001 m out of range [0, inf)"));
  REQUIRE_THROWS_WITH(TemporalRelaxation(TemporalRelaxation::Params{-1.0}),
                      Catch::StartsWith("TemporalRelaxation::Params: gamma = -1"));
}

TEST_CASE("constant diffusion: a warm start gives the same filter in fewer iterations", "[models][smoothing][constant_diffusion]") {
  // 1D example above (L = 1, five cells): the exact answer of f0 = (0,0,1,0,0) is (1,2,5,2,1)/11.
  // Started from that answer the residual is already at round-off: no iteration. Started from the
  // answer of a slightly different field (the last coupling step's), the result is still the exact
  // filter of f0, to the tolerance.
  const StructuredCells g = line(5);
  ConstantDiffusion cd(ConstantDiffusion::Params{1.0, 1e-12});
  const double ref[5] = {1.0 / 11, 2.0 / 11, 5.0 / 11, 2.0 / 11, 1.0 / 11};
  ScalarField exact(5);
  for (int i = 0; i < 5; ++i) exact[i] = ref[i];
  ScalarField f(5);
  f << 0, 0, 1, 0, 0;
  cd.smooth(g, f, exact);
  CHECK(cd.last_iterations() == 0);
  for (int i = 0; i < 5; ++i) CHECK_THAT(f[i], WithinRel(ref[i], 1e-12));
  ScalarField near = exact * 1.01;
  f << 0, 0, 1, 0, 0;
  cd.smooth(g, f, near);
  for (int i = 0; i < 5; ++i) CHECK_THAT(f[i], WithinRel(ref[i], 1e-11));
  // A 3D field: warm start from a nearby solution takes fewer iterations than the cold start and
  // agrees with it to the tolerance.
  StructuredCells g3;
  g3.n = {12, 10, 14};
  g3.h = Vec3(1.0, 1.0, 1.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ScalarField f0(g3.size());
  for (Index c = 0; c < f0.size(); ++c) f0[c] = u(rng);
  ConstantDiffusion cd3(ConstantDiffusion::Params{3.0, 1e-10});
  ScalarField cold = f0;
  cd3.smooth(g3, cold);
  const int cold_its = cd3.last_iterations();
  ScalarField f1 = f0;
  for (Index c = 0; c < f1.size(); ++c) f1[c] += 1e-4 * (u(rng) - 0.5);  // the next step's field
  ScalarField ref1 = f1;
  cd3.smooth(g3, ref1);
  ScalarField warm = f1;
  cd3.smooth(g3, warm, cold);
  CHECK(cd3.last_iterations() < cold_its);
  CHECK((warm - ref1).norm() < 1e-8 * ref1.norm());
  Vec3Field v(3, g3.size()), vg(3, g3.size());
  for (Index c = 0; c < g3.size(); ++c) v.col(c) = Vec3(f1[c], 2.0 * f1[c], -f1[c]);
  vg = v;
  cd3.smooth(g3, vg);  // cold, all three components
  const int cold3 = cd3.last_iterations();
  Vec3Field vw = v;
  cd3.smooth(g3, vw, vg);
  CHECK(cd3.last_iterations() < cold3);
  CHECK((vw - vg).norm() < 1e-8 * vg.norm());
}

TEST_CASE("constant diffusion: reference-field smoothing keeps measured cells and fills the rest",
          "[models][smoothing][constant_diffusion]") {
  // 1D, 5 cells, dx = 1, L = 1 (c = 1), zero-gradient ends; measured value 1 in cells 0 and 1
  // (pin N = 1e5 there), cells 2-4 empty (0). Rows (class comment):
  //   (1 + N + c) f0 - c f1 = 1 + N;  (1 + N + 2c) f1 - c (f0 + f2) = 1 + N;
  //   (1 + 2c) f2 - c (f1 + f3) = 0;  (1 + 2c) f3 - c (f2 + f4) = 0;  (1 + c) f4 - c f3 = 0.
  // Exact solution (python3, rational Gaussian elimination): 0.9999999999384643, 0.999993846314788,
  // 0.38461301781338003, 0.15384520712535202, 0.07692260356267601; as N -> inf: 1, 1, 5/13, 2/13, 1/13.
  const StructuredCells g = line(5);
  ConstantDiffusion cd(ConstantDiffusion::Params{1.0});
  Vec3Field v = Vec3Field::Zero(3, 5);
  v(0, 0) = v(0, 1) = 1.0;   // x component: the case above
  v(1, 0) = v(1, 1) = -2.0;  // y component: the same case scaled by -2 (linearity)
  ScalarField pin = ScalarField::Zero(5);
  pin[0] = pin[1] = 1e5;
  cd.smooth_reference(g, v, pin);
  const double ref[5] = {0.9999999999384643, 0.999993846314788, 0.38461301781338003, 0.15384520712535202,
                         0.07692260356267601};
  for (int i = 0; i < 5; ++i) {
    CHECK_THAT(v(0, i), WithinRel(ref[i], 1e-10));
    CHECK_THAT(v(1, i), WithinRel(-2.0 * ref[i], 1e-10));
    CHECK(v(2, i) == 0.0);
  }
  // Without the pin the same call is the plain filter (rows of the 7.1 example with f0 = (1,1,0,0,0)).
  Vec3Field plain = Vec3Field::Zero(3, 5), ref_plain = Vec3Field::Zero(3, 5);
  plain(0, 0) = plain(0, 1) = ref_plain(0, 0) = ref_plain(0, 1) = 1.0;
  cd.smooth_reference(g, plain, ScalarField::Zero(5));
  cd.smooth(g, ref_plain);
  for (int i = 0; i < 5; ++i) CHECK_THAT(plain(0, i), WithinAbs(ref_plain(0, i), 1e-12));
  // The pin does not stay behind: a later plain call is the plain filter again.
  Vec3Field again = Vec3Field::Zero(3, 5);
  again(0, 0) = again(0, 1) = 1.0;
  cd.smooth(g, again);
  for (int i = 0; i < 5; ++i) CHECK_THAT(again(0, i), WithinAbs(ref_plain(0, i), 1e-12));
}

TEST_CASE("constant diffusion: values in solid cells are not read; a NaN in a fluid cell is an error",
          "[models][smoothing][constant_diffusion]") {
  // 1D, 5 cells, cell 2 solid: the two sides are separate problems with zero-gradient ends, so
  // (L = 1, c = 1) f0 = (1, 0 | solid | 0, 0) gives on the left (1 + c) f0 - c f1 = 1, (1 + c) f1 - c f0 = 0:
  // f = (2/3, 1/3); on the right all zero. Whatever the solid cell holds (NaN here) changes nothing.
  StructuredCells g = line(5);
  const std::uint8_t fluid[5] = {1, 1, 0, 1, 1};
  g.fluid = fluid;
  ConstantDiffusion cd(ConstantDiffusion::Params{1.0});
  for (const bool warm : {false, true}) {
    Vec3Field v = Vec3Field::Zero(3, 5);
    v(0, 0) = 1.0;
    v(1, 2) = std::numeric_limits<double>::quiet_NaN();
    const Vec3Field guess = Vec3Field::Zero(3, 5);
    if (warm) cd.smooth(g, v, guess);
    else cd.smooth(g, v);
    CHECK_THAT(v(0, 0), WithinRel(2.0 / 3.0, 1e-10));
    CHECK_THAT(v(0, 1), WithinRel(1.0 / 3.0, 1e-10));
    CHECK(v(0, 3) == 0.0);
    CHECK(v(0, 4) == 0.0);
  }
  ScalarField f = ScalarField::Zero(5);
  f[3] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(cd.smooth(g, f), NumericalError);
  try {
    cd.smooth(g, f);
  } catch (const NumericalError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("fluid cell 3"));
  }
}

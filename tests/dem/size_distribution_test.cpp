// SPDX-License-Identifier: MIT
// Diameter distributions (dem/insert/size_distribution.hpp): the definitions' mean and standard
// deviation against hand values (computed in the comments), 200,000 draws against the definitions
// (mean within 5 standard errors, standard deviation within 2 %, a Kolmogorov-Smirnov distance below
// its 0.1 % critical value against the distribution function written out here independently),
// bounds, reproducibility, parameter rejection; the inserter with per-sphere radii from a
// distribution (no overlaps by brute force, radii in list order across rounds).
#include <cfddem/dem/insert/random_insertion.hpp>
#include <cfddem/dem/insert/size_distribution.hpp>
#include <cfddem/dem/particle_set.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

using namespace cfddem;
using namespace cfddem::dem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr Index n_draws = 200000;

double Phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

/// Kolmogorov-Smirnov distance of the sorted sample @p d from the distribution function @p F.
double ks_distance(std::vector<double> d, const std::function<double(double)>& F) {
  std::sort(d.begin(), d.end());
  const double n = static_cast<double>(d.size());
  double D = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double f = F(d[i]);
    D = std::max({D, std::abs(f - static_cast<double>(i) / n), std::abs(static_cast<double>(i + 1) / n - f)});
  }
  return D;
}
/// Critical KS distance at significance 0.001 for large n: 1.95 / sqrt(n).
const double ks_critical = 1.95 / std::sqrt(static_cast<double>(n_draws));

void check_sample(const SizeDistribution& s, double mean, double sd, double lo, double hi,
                  const std::function<double(double)>& F) {
  const std::vector<double> d = sample_diameters(s, n_draws, 42);
  const SizeStats st = size_stats(d);
  CHECK(st.count == n_draws);
  CHECK(st.min >= lo);
  CHECK(st.max <= hi);
  CHECK_THAT(st.mean, WithinAbs(mean, 5.0 * sd / std::sqrt(static_cast<double>(n_draws))));
  CHECK_THAT(st.stddev, WithinRel(sd, 0.02));
  if (F) CHECK(ks_distance(d, F) < ks_critical);
}

}  // namespace

TEST_CASE("definitions' mean and standard deviation against hand values", "[dem][insert][size]") {
  // uniform 1.25-1.55 mm: mean 1.4 mm, sd 0.3 mm / sqrt(12) = 0.0866025 mm
  CHECK_THAT((UniformSize{1.25e-3, 1.55e-3}.mean()), WithinRel(1.4e-3, 1e-14));
  CHECK_THAT((UniformSize{1.25e-3, 1.55e-3}.stddev()), WithinRel(0.0866025e-3, 1e-6));
  // normal (1.4, 0.1) mm truncated at +-1.5 sigma: mean 1.4 by symmetry; P = Phi(1.5) - Phi(-1.5) =
  // 0.8663856, phi(1.5) = 0.1295176, variance sigma^2 (1 - 2 * 1.5 phi(1.5) / P) = 0.551529 sigma^2,
  // sd 0.0742647 mm
  const TruncatedNormalSize sym{1.4e-3, 0.1e-3, 1.25e-3, 1.55e-3};
  CHECK_THAT(sym.mean(), WithinRel(1.4e-3, 1e-12));
  CHECK_THAT(sym.stddev(), WithinRel(0.0742647e-3, 1e-5));
  // asymmetric: bounds 1.3, 1.7 mm (a = -1, b = 3): P = Phi(3) - Phi(-1) = 0.8399948,
  // phi(-1) - phi(3) = 0.2419707 - 0.0044318 = 0.2375389, mean 1.4 + 0.1 * 0.2827861 = 1.4282786 mm;
  // variance factor 1 + (-0.2419707 - 0.0132955) / 0.8399948 - 0.2827861^2 = 0.6161417, sd 0.0784947 mm
  const TruncatedNormalSize asym{1.4e-3, 0.1e-3, 1.3e-3, 1.7e-3};
  CHECK_THAT(asym.mean(), WithinRel(1.4282786e-3, 1e-6));
  CHECK_THAT(asym.stddev(), WithinRel(0.0784947e-3, 1e-5));
  // log-normal, ln d ~ N(ln 1.4 mm, 0.1^2): mean 1.4 exp(0.005) = 1.4070175 mm,
  // sd = mean sqrt(exp(0.01) - 1) = 0.1410542 mm; the truncation far out changes nothing
  const LogNormalSize ln{std::log(1.4e-3), 0.1};
  CHECK_THAT(ln.mean(), WithinRel(1.4070175e-3, 1e-7));
  CHECK_THAT(ln.stddev(), WithinRel(0.1410542e-3, 1e-6));
  CHECK_THAT((LogNormalSize{std::log(1.4e-3), 0.1, 0.5e-3, 4e-3}.mean()), WithinRel(1.4070175e-3, 1e-7));
  // discrete 1.2, 1.4, 1.6 mm with weights 1, 2, 1: mean 1.4 mm, variance (0.04 + 0.04) / 4 = 0.02 mm^2
  const DiscreteSize disc{{1.2e-3, 1.4e-3, 1.6e-3}, {1.0, 2.0, 1.0}};
  CHECK_THAT(disc.mean(), WithinRel(1.4e-3, 1e-14));
  CHECK_THAT(disc.stddev(), WithinRel(std::sqrt(0.02) * 1e-3, 1e-12));
  CHECK(mean_of(SizeDistribution(FixedSize{1.4e-3})) == 1.4e-3);
  CHECK(stddev_of(SizeDistribution(FixedSize{1.4e-3})) == 0.0);
  CHECK(min_of(SizeDistribution(UniformSize{1.25e-3, 1.55e-3})) == 1.25e-3);
  CHECK(max_of(SizeDistribution(disc)) == 1.6e-3);
  CHECK(min_of(SizeDistribution(disc)) == 1.2e-3);
  // untruncated log-normal: the 1e-12 quantiles, exp(ln 1.4 mm -+ 7.03 * 0.1)
  CHECK_THAT(min_of(SizeDistribution(ln)), WithinRel(1.4e-3 * std::exp(-0.703), 1e-12));
  CHECK_THAT(max_of(SizeDistribution(ln)), WithinRel(1.4e-3 * std::exp(0.703), 1e-12));
}

TEST_CASE("draws follow the definitions", "[dem][insert][size]") {
  SECTION("uniform") {
    check_sample(UniformSize{1.25e-3, 1.55e-3}, 1.4e-3, 0.0866025e-3, 1.25e-3, 1.55e-3,
                 [](double d) { return (d - 1.25e-3) / 0.3e-3; });
  }
  SECTION("truncated normal, symmetric and asymmetric") {
    check_sample(TruncatedNormalSize{1.4e-3, 0.1e-3, 1.25e-3, 1.55e-3}, 1.4e-3, 0.0742647e-3, 1.25e-3, 1.55e-3,
                 [](double d) { return (Phi((d - 1.4e-3) / 0.1e-3) - Phi(-1.5)) / (Phi(1.5) - Phi(-1.5)); });
    check_sample(TruncatedNormalSize{1.4e-3, 0.1e-3, 1.3e-3, 1.7e-3}, 1.4282786e-3, 0.0784947e-3, 1.3e-3, 1.7e-3,
                 [](double d) { return (Phi((d - 1.4e-3) / 0.1e-3) - Phi(-1.0)) / (Phi(3.0) - Phi(-1.0)); });
  }
  SECTION("log-normal, untruncated and truncated") {
    const double mu = std::log(1.4e-3);
    check_sample(LogNormalSize{mu, 0.1}, 1.4070175e-3, 0.1410542e-3, 0.0, INFINITY,
                 [mu](double d) { return Phi((std::log(d) - mu) / 0.1); });
    const LogNormalSize t{mu, 0.2, 1.2e-3, 1.8e-3};
    const double a = (std::log(1.2e-3) - mu) / 0.2, b = (std::log(1.8e-3) - mu) / 0.2;
    check_sample(t, t.mean(), t.stddev(), 1.2e-3, 1.8e-3,
                 [=](double d) { return (Phi((std::log(d) - mu) / 0.2) - Phi(a)) / (Phi(b) - Phi(a)); });
    // the truncated moments against a direct quadrature of d f(d) over [1.2, 1.8] mm
    double m1 = 0.0, m0 = 0.0;
    const int steps = 20000;
    for (int k = 0; k < steps; ++k) {
      const double d = 1.2e-3 + (k + 0.5) * 0.6e-3 / steps;
      const double f = std::exp(-0.5 * std::pow((std::log(d) - mu) / 0.2, 2)) / d;  // unnormalised density
      m0 += f;
      m1 += d * f;
    }
    CHECK_THAT(t.mean(), WithinRel(m1 / m0, 1e-7));
  }
  SECTION("discrete") {
    const DiscreteSize disc{{1.2e-3, 1.4e-3, 1.6e-3}, {1.0, 2.0, 1.0}};
    const std::vector<double> d = sample_diameters(disc, n_draws, 3);
    double count[3] = {0, 0, 0};
    for (double x : d) {
      REQUIRE((x == 1.2e-3 || x == 1.4e-3 || x == 1.6e-3));
      count[x == 1.2e-3 ? 0 : x == 1.4e-3 ? 1 : 2] += 1.0;
    }
    const double p[3] = {0.25, 0.5, 0.25};
    for (int k = 0; k < 3; ++k) {  // binomial: within 5 standard errors sqrt(p (1 - p) / n)
      CHECK_THAT(count[k] / n_draws, WithinAbs(p[k], 5.0 * std::sqrt(p[k] * (1.0 - p[k]) / n_draws)));
    }
    const SizeStats st = size_stats(d);
    CHECK_THAT(st.mean, WithinAbs(1.4e-3, 5.0 * std::sqrt(0.02) * 1e-3 / std::sqrt(double(n_draws))));
    // equal weights when none are given
    const std::vector<double> e = sample_diameters(DiscreteSize{{1e-3, 2e-3}, {}}, 10000, 5);
    CHECK_THAT(size_stats(e).mean, WithinAbs(1.5e-3, 5.0 * 0.5e-3 / 100.0));
  }
}

TEST_CASE("draws are reproducible and the statistics are the standard ones", "[dem][insert][size]") {
  const SizeDistribution s = TruncatedNormalSize{1.4e-3, 0.1e-3, 1.25e-3, 1.55e-3};
  CHECK(sample_diameters(s, 1000, 9) == sample_diameters(s, 1000, 9));
  CHECK(sample_diameters(s, 1000, 9) != sample_diameters(s, 1000, 10));
  const std::vector<double> r = sample_radii(s, 10, 9), d = sample_diameters(s, 10, 9);
  for (std::size_t k = 0; k < 10; ++k) CHECK(r[k] == 0.5 * d[k]);
  // 1, 2, 3 mm: mean 2, sample sd 1, d32 = (1 + 8 + 27) / (1 + 4 + 9) = 36 / 14 mm
  const std::vector<double> v = {1e-3, 2e-3, 3e-3};
  const SizeStats st = size_stats(v);
  CHECK_THAT(st.mean, WithinRel(2e-3, 1e-14));
  CHECK_THAT(st.stddev, WithinRel(1e-3, 1e-12));
  CHECK_THAT(st.sauter, WithinRel(36.0 / 14.0 * 1e-3, 1e-14));
  CHECK(st.min == 1e-3);
  CHECK(st.max == 3e-3);
  CHECK(describe(s, st).rfind("truncated_normal: 3 beads", 0) == 0);
  CHECK(derived_seed(1, 1) != derived_seed(1, 2));
  CHECK(derived_seed(1, 1) != derived_seed(2, 1));
}

TEST_CASE("bad distribution parameters are refused naming the field", "[dem][insert][size]") {
  REQUIRE_THROWS_WITH(validate(UniformSize{-1e-3, 1e-3}), Contains("UniformSize: d_min = -0.001 m"));
  REQUIRE_THROWS_WITH(validate(UniformSize{2e-3, 1e-3}), Contains("UniformSize: d_max = 0.001 m"));
  REQUIRE_THROWS_WITH(validate(TruncatedNormalSize{1.4e-3, 0.0, 1e-3, 2e-3}), Contains("sigma = 0 m"));
  REQUIRE_THROWS_WITH(validate(TruncatedNormalSize{1.4e-3, 1e-5, 1.6e-3, 1.7e-3}),
                      Contains("keep only 0 of the distribution"));
  REQUIRE_THROWS_WITH(validate(LogNormalSize{-6.5, -0.1}), Contains("sigma_ln_d = -0.1"));
  REQUIRE_THROWS_WITH(validate(LogNormalSize{-6.5, 0.1, 2e-3, 1e-3}), Contains("must exceed d_min"));
  REQUIRE_THROWS_WITH(validate(DiscreteSize{}), Contains("diameters is empty"));
  REQUIRE_THROWS_WITH(validate(DiscreteSize{{1e-3, 2e-3}, {1.0}}), Contains("weights has 1 entries for 2"));
  REQUIRE_THROWS_WITH(validate(DiscreteSize{{1e-3, 2e-3}, {0.0, 0.0}}), Contains("positive, finite sum"));
  REQUIRE_THROWS_WITH(validate(DiscreteSize{{1e-3, -2e-3}, {}}), Contains("diameters[1] = -0.002 m"));
  REQUIRE_THROWS_WITH(sample_diameters(UniformSize{1e-3, 2e-3}, -1, 1), Contains("non-negative"));
}

namespace {
struct MockEngine {  // the part of the Engine interface the Inserter uses
  ParticleSet ps;
  const ParticleSet& particles() const { return ps; }
  std::int64_t add_particle(int type, double r, const Vec3& x, const Vec3& v = Vec3::Zero()) {
    return ps.add(type, r, 2500.0, x, v);
  }
  void remove_particle(std::int64_t id) { ps.remove(id); }
};
}  // namespace

TEST_CASE("insertion with per-sphere radii from a distribution", "[dem][insert][size]") {
  geometry::Scene scene;
  scene.domain = geometry::Box{Vec3(0, 0, 0), Vec3(0.02, 0.02, 0.02)};
  InsertParams p;
  p.region = scene.domain;
  p.count = 1500;  // 27 % of the box by volume: more than one round of 15,000 attempts places
  p.radii = sample_radii(UniformSize{1.25e-3, 1.55e-3}, p.count, derived_seed(1, 1));
  p.seed = 1;
  p.require_all = false;
  p.max_attempts = 15000;
  MockEngine e;
  Inserter ins(scene);
  // two rounds without settling: the second continues with the radii the first did not place
  const auto rounds = ins.insert_in_rounds(e, p, 2, [](MockEngine&, int) {});
  const ParticleSet& ps = e.ps;
  REQUIRE(ps.size() > 100);
  REQUIRE(rounds[0].placed < p.count);  // so the second round continued the list
  REQUIRE(ps.size() == static_cast<Index>(ins.inserted_diameters().size()));
  for (Index i = 0; i < ps.size(); ++i) {
    CHECK(ps.radius[i] == p.radii[static_cast<std::size_t>(i)]);  // list order
    CHECK(ins.inserted_diameters()[static_cast<std::size_t>(i)] == 2.0 * ps.radius[i]);
    for (int k = 0; k < 3; ++k) {
      CHECK(ps.x(k, i) - ps.radius[i] >= 0.0);
      CHECK(ps.x(k, i) + ps.radius[i] <= 0.02);
    }
    for (Index j = i + 1; j < ps.size(); ++j) REQUIRE((ps.x.col(i) - ps.x.col(j)).norm() >= ps.radius[i] + ps.radius[j]);
  }
  CHECK(rounds.size() == 2);
  // the wrong number of radii is refused
  InsertParams bad = p;
  bad.radii.pop_back();
  REQUIRE_THROWS_WITH(bad.validate(), Contains("radii has 1499 entries for count = 1500"));
  // a single radius in the list form places the same spheres as the scalar form
  InsertParams one;
  one.region = scene.domain;
  one.count = 50;
  one.radius = 0.7e-3;
  InsertParams list = one;
  list.radii.assign(50, 0.7e-3);
  const Vec3Field none(3, 0);
  const ScalarField no_r(0);
  CHECK(find_insertion_positions(one, scene, none, no_r).positions ==
        find_insertion_positions(list, scene, none, no_r).positions);
}

// SPDX-License-Identifier: MIT
// Richardson extrapolation and GCI (docs/reference.md 12, Roache 1994, Celik et al. 2008).
// Hand values: f(h) = 8 + 3 h^2 on h = 1/8, 1/10, 1/12 (varying ratio 1.25, 1.2):
//   f = 8.046875, 8.03, 8.0208333...; p = 2 exactly, f_0 = 8 exactly;
//   GCI_fine = 1.25 |(8.0208333 - 8.03) / 8.0208333| / (1.2^2 - 1) = 1.25 * 0.00114286 / 0.44 = 0.00324675.
// Constant ratio 2 on f = 1 + h (p = 1): 1.4, 1.2, 1.1 -> p = ln(0.2/0.1)/ln 2 = 1, f_0 = 1.0,
//   GCI_fine = 1.25 * (0.1/1.1) / 1 = 0.113636; GCI_medium = 1.25 (0.2/1.2) / 1 = 0.208333;
//   asymptotic ratio = 0.208333 / (2 * 0.113636) = 0.916667.
#include <cfddem/analysis/richardson.hpp>
#include <cfddem/analysis/steady_state.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("Richardson: second-order data on grids 8/10/12 (varying ratio)", "[analysis][gci]") {
  auto f = [](double h) { return 8.0 + 3.0 * h * h; };
  const auto g = analysis::richardson_gci(f(1.0 / 8), f(1.0 / 10), f(1.0 / 12), 1.0 / 8, 1.0 / 10, 1.0 / 12);
  CHECK_THAT(g.order, WithinAbs(2.0, 1e-9));
  CHECK_THAT(g.extrapolated, WithinAbs(8.0, 1e-12));
  CHECK_THAT(g.gci_fine, WithinRel(0.00324675, 1e-5));
  CHECK_FALSE(g.oscillatory);
}

TEST_CASE("Richardson: first-order data, constant ratio 2", "[analysis][gci]") {
  const auto g = analysis::richardson_gci(1.4, 1.2, 1.1, 0.4, 0.2, 0.1);
  CHECK_THAT(g.order, WithinAbs(1.0, 1e-12));
  CHECK_THAT(g.extrapolated, WithinAbs(1.0, 1e-12));
  CHECK_THAT(g.gci_fine, WithinRel(0.113636, 1e-5));
  CHECK_THAT(g.gci_medium, WithinRel(0.208333, 1e-5));
  CHECK_THAT(g.asymptotic_ratio, WithinRel(0.916667, 1e-5));
}

TEST_CASE("Richardson: bad input", "[analysis][gci]") {
  CHECK_THROWS_AS(analysis::richardson_gci(1.0, 1.0, 1.1, 0.4, 0.2, 0.1), InvalidArgument);
  CHECK_THROWS_AS(analysis::richardson_gci(1.4, 1.2, 1.1, 0.1, 0.2, 0.4), InvalidArgument);
}

TEST_CASE("steady-state index and online detector", "[analysis][steady]") {
  // 1 + exp(-t) sampled at t = 0..20: |v - v_end| / v_end < 1e-4 first holds (and keeps holding)
  // where exp(-t) - exp(-20) < 1e-4 (1 + exp(-20)), i.e. t > 9.21: index 10.
  std::vector<double> v;
  for (int t = 0; t <= 20; ++t) v.push_back(1.0 + std::exp(-double(t)));
  CHECK(analysis::steady_index(v, 1e-4) == 10);
  CHECK(analysis::steady_index(v, 1e-12) == 20);
  analysis::SteadyStateDetector det(analysis::SteadyStateDetector::Params{3.0, 1e-3});
  int first = -1;
  for (int t = 0; t <= 20 && first < 0; ++t)
    if (det.add(double(t), v[static_cast<std::size_t>(t)])) first = t;
  // needs |v(t-3) - v(t)| / v(t) < 1e-3: exp(-(t-3)) (1 - e^-3) < 1e-3 -> t - 3 > 6.86 -> t = 10
  CHECK(first == 10);
}

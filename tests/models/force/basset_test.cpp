// SPDX-License-Identifier: MIT
// Basset history force. Exact check (docs/reference.md 4.4b): slip growing from rest at constant a gives
// F_B = 3 d^2 sqrt(pi rho mu) a sqrt(t): d = 1 mm, rho = 1000, mu = 1e-3, a = 0.1, t = 0.01 s ->
// 5.317362e-8 N. The window integrates piecewise-constant du_r/dt exactly, so inside the window the
// result is exact to round-off; the exponential tail approximates 1/sqrt(s) to ~2e-4 (python3 check
// of the quadrature: max relative error 2.23e-4 on [T_w, 1e4 T_w] for h = 1). Oracle: the full
// history summed with the same exact step weights (O(n^2)).
#include <cfddem/models/force/basset.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace cfddem;
using namespace cfddem::force;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
const double d = 1e-3, rho = 1000.0, nu = 1e-6, a = 0.1;
const double coef = 1.5 * d * d * std::sqrt(pi * rho * rho * nu);
}  // namespace

TEST_CASE("Basset: constant acceleration inside the window is exact", "[models][force][basset]") {
  const BassetHistory b(BassetHistory::Params{1e-4, 0.02, 10.0, true, 1.0});
  auto s = b.make_state(1);
  Vec3 f = Vec3::Zero();
  for (int n = 1; n <= 100; ++n) f = b.advance(s, 0, Vec3(a * n * 1e-4, 0, 0), d, rho, nu);
  CHECK_THAT(f.x(), WithinRel(5.317362e-8, 1e-6));
  CHECK_THAT(f.x(), WithinRel(2.0 * coef * a * std::sqrt(0.01), 1e-12));
  CHECK(f.y() == 0.0);
}

TEST_CASE("Basset: window plus tail over long times", "[models][force][basset]") {
  const BassetHistory b(BassetHistory::Params{1e-4, 1e-3, 10.0, true, 1.0});
  CHECK(b.window_steps() == 10);
  auto s = b.make_state(2);
  for (int n = 1; n <= 10000; ++n) {
    const double t = n * 1e-4;
    const Vec3 f = b.advance(s, 1, Vec3(0, 0, -a * t), d, rho, nu);
    if (n == 100) CHECK_THAT(f.z(), WithinRel(-5.317362e-8, 5e-4));
    if (n == 10000) CHECK_THAT(f.z(), WithinRel(-2.0 * coef * a * std::sqrt(t), 5e-4));
  }
  SECTION("without the tail only the window counts: 2 a sqrt(T_w)") {
    const BassetHistory w(BassetHistory::Params{1e-4, 1e-3, 10.0, false, 1.0});
    auto sw = w.make_state(1);
    Vec3 f = Vec3::Zero();
    for (int n = 1; n <= 100; ++n) f = w.advance(sw, 0, Vec3(a * n * 1e-4, 0, 0), d, rho, nu);
    CHECK_THAT(f.x(), WithinRel(2.0 * coef * a * std::sqrt(1e-3), 1e-9));
  }
}

TEST_CASE("Basset: window plus tail against the full-history oracle", "[models][force][basset]") {
  const double dt = 1e-3;
  const BassetHistory b(BassetHistory::Params{dt, 0.01, 100.0, true, 1.0});
  auto s = b.make_state(1);
  const int steps = 3000;
  std::vector<double> g(static_cast<std::size_t>(steps + 1), 0.0);
  double u_prev = 0.0, max_err = 0.0, max_f = 0.0;
  for (int n = 1; n <= steps; ++n) {
    const double t = n * dt;
    const double u = 0.02 * std::sin(3.0 * t) + 0.01 * t * std::exp(-0.5 * t);  // an oscillating, drifting slip
    g[static_cast<std::size_t>(n)] = (u - u_prev) / dt;
    u_prev = u;
    const double f = b.advance(s, 0, Vec3(u, 0, 0), d, rho, nu).x();
    double oracle = 0.0;
    for (int k = 0; k < n; ++k) oracle += 2.0 * (std::sqrt((k + 1) * dt) - std::sqrt(k * dt)) * g[static_cast<std::size_t>(n - k)];
    oracle *= coef;
    max_err = std::max(max_err, std::abs(f - oracle));
    max_f = std::max(max_f, std::abs(oracle));
  }
  INFO("max |F - oracle| / max |F| = " << max_err / max_f);
  CHECK(max_err < 1e-3 * max_f);
}

TEST_CASE("Basset: state is per particle and resettable", "[models][force][basset]") {
  const BassetHistory b;
  auto s = b.make_state(3);
  const Vec3 f1 = b.advance(s, 0, Vec3(1e-3, 0, 0), d, rho, nu);
  b.advance(s, 2, Vec3(5e-3, 0, 0), d, rho, nu);
  s.reset(0);
  CHECK(b.advance(s, 0, Vec3(1e-3, 0, 0), d, rho, nu).x() == f1.x());
}

TEST_CASE("Basset: bad parameters", "[models][force][basset]") {
  REQUIRE_THROWS_WITH(BassetHistory(BassetHistory::Params{-1e-4, 1e-3, 10.0, true, 1.0}),
                      Catch::StartsWith("BassetHistory::Params: dt = -0.0001 s"));
  REQUIRE_THROWS_WITH(BassetHistory(BassetHistory::Params{1e-3, 1e-4, 10.0, true, 1.0}),
                      Catch::StartsWith("BassetHistory::Params: window = 0.0001 s"));
}

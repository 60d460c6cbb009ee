// SPDX-License-Identifier: MIT
// Properties every drag law must have, over all of them (TEMPLATE_LIST_TEST_CASE):
//  - beta > 0 and finite over the whole input range (eps_f 0.05..1, slip 0..10 m/s, d 0.1..5 mm);
//  - the drag force |F| = beta |u_r| never decreases as the slip grows;
//  - beta never increases as eps_f grows (denser is never less drag);
//  - Re -> 0 at eps_f = 1 gives Stokes (Di Felice: Dallavalle's 0.96 x Stokes).
// (beta alone is not monotone in slip for every law: Di Felice's exponent chi(Re) makes it dip at
// eps_f = 0.35 for 6e-4 < |u_r| < 8e-3 m/s, d = 1 mm; python3 sweep. So the test is on |F|.)
#include <cfddem/models/drag.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace cfddem;
using namespace cfddem::drag;
using Catch::Matchers::WithinRel;

namespace {
DragInput at(double d, double u, double eps) {
  DragInput in;
  in.d = d;
  in.u_r = Vec3(0.6 * u, -0.8 * u, 0.0);
  in.eps_f = eps;
  return in;
}
}  // namespace

TEMPLATE_LIST_TEST_CASE("drag laws are positive and finite", "[models][drag][properties]", AllDragLaws) {
  const TestType law{};
  for (const double d : {1e-4, 1e-3, 5e-3})
    for (const double u : {0.0, 1e-6, 1e-3, 0.1, 1.0, 10.0})
      for (const double eps : {0.05, 0.1, 0.3, 0.4, 0.6, 0.8, 0.95, 1.0}) {
        const double b = law.beta(at(d, u, eps));
        INFO(TestType::name << " d = " << d << " u = " << u << " eps = " << eps << " beta = " << b);
        CHECK(std::isfinite(b));
        CHECK(b > 0.0);
      }
}

TEMPLATE_LIST_TEST_CASE("drag force grows with slip", "[models][drag][properties]", AllDragLaws) {
  const TestType law{};
  for (const double eps : {0.35, 0.5, 0.7, 0.9, 0.99, 1.0}) {
    double last = 0.0;
    for (int k = -60; k <= 10; ++k) {
      const double u = std::pow(10.0, 0.1 * k);
      const double f = law.beta(at(1e-3, u, eps)) * u;
      INFO(TestType::name << " eps = " << eps << " u = " << u);
      CHECK(f >= last * (1.0 - 1e-12));
      last = f;
    }
  }
}

TEMPLATE_LIST_TEST_CASE("drag never decreases as the bed gets denser", "[models][drag][properties]", AllDragLaws) {
  const TestType law{};
  for (const double u : {1e-4, 0.01, 0.1, 1.0}) {
    double last = INFINITY;
    for (int k = 1; k < 200; ++k) {
      const double eps = 0.3 + 0.7 * k / 200.0;
      const double b = law.beta(at(1e-3, u, eps));
      INFO(TestType::name << " u = " << u << " eps = " << eps);
      CHECK(b <= last * (1.0 + 1e-12));
      last = b;
    }
  }
}

TEMPLATE_LIST_TEST_CASE("drag: Re -> 0 in clear fluid gives Stokes", "[models][drag][properties]", AllDragLaws) {
  const TestType law{};
  const double ratio = law.beta(at(1e-3, 1e-12, 1.0)) / stokes_beta(1e-3, 1000.0, 1e-6);
  const double expected = std::is_same_v<TestType, DiFelice> ? 0.96 : 1.0;
  CHECK_THAT(ratio, WithinRel(expected, 1e-5));
}

TEST_CASE("drag::force is beta times the slip", "[models][drag]") {
  const SchillerNaumann sn;
  const DragInput in = at(1e-3, 0.01, 1.0);
  const Vec3 f = force(sn, in);
  CHECK_THAT(f.x(), WithinRel(sn.beta(in) * in.u_r.x(), 1e-15));
  CHECK_THAT(f.norm(), WithinRel(1.630120e-7, 1e-6));  // docs/reference.md 2.2
}

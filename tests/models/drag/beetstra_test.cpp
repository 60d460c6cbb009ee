// SPDX-License-Identifier: MIT
// Beetstra (monodisperse). References: docs/reference.md 2.5 (eps = 0.7, d = 1 mm, |u_r| = 0.01): Re = 7,
// F = 7.824418, K = 5.162038e-5. Own hand calculation (python3): eps = 0.5, |u_r| = 0.1 (Re = 50):
// F = 36.138517, K = 1.702988e-4; d = 2 mm, eps = 0.9, |u_r| = 0.05 (Re = 90): F = 8.0225732,
// K = 1.360997e-4.
#include <cfddem/models/drag/beetstra.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using namespace cfddem::drag;
using Catch::Matchers::WithinRel;

namespace {
DragInput at(double d, double u, double eps) {
  DragInput in;
  in.d = d;
  in.u_r = Vec3(u, 0.0, 0.0);
  in.eps_f = eps;
  return in;
}
}  // namespace

TEST_CASE("Beetstra reference points", "[models][drag][beetstra]") {
  const Beetstra b;
  CHECK_THAT(Beetstra::f(0.7, 7.0), WithinRel(7.824418, 1e-6));
  CHECK_THAT(b.beta(at(1e-3, 0.01, 0.7)), WithinRel(5.162038e-5, 1e-6));
  CHECK_THAT(b.beta(at(1e-3, 0.1, 0.5)), WithinRel(1.702988e-4, 1e-6));
  CHECK_THAT(b.beta(at(2e-3, 0.05, 0.9)), WithinRel(1.360997e-4, 1e-6));
}

TEST_CASE("Beetstra limits", "[models][drag][beetstra]") {
  const Beetstra b;
  CHECK_THAT(b.beta(at(1e-3, 0.0, 1.0)), WithinRel(3.0 * pi * 1e-3 * 1e-3, 1e-12));
  CHECK_THAT(b.beta(at(1e-3, 1e-10, 1.0)), WithinRel(3.0 * pi * 1e-3 * 1e-3, 1e-4));
}

TEST_CASE("Beetstra bad parameters", "[models][drag][beetstra]") {
  REQUIRE_THROWS_WITH(Beetstra(Beetstra::Params{-0.1}), Catch::StartsWith("Beetstra::Params: eps_min = -0.1"));
}

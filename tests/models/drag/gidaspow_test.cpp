// SPDX-License-Identifier: MIT
// Gidaspow. References: docs/reference.md 2.4 (d = 1 mm, |u_r| = 0.01): eps = 0.9 -> Re = 9, K = 2.091668e-5;
// eps = 0.6 -> beta_P = 117500 (150 * 0.4 * 1e-3 / (0.6 * 1e-6) + 1.75 * 1000 * 0.01 / 1e-3),
// K = 6.152286e-5. Own hand calculation (python3): eps = 0.9, |u_r| = 2 (Re = 1800): capped C_D = 0.44
// -> K = 4.111899e-4, uncapped (CFDEM code) K = 3.345612e-4; at eps = 0.8 (Ergun) K = 2.879793e-5 and
// just above (Wen-Yu) 2.768089e-5: a 3.9 % jump of the published law.
#include <cfddem/models/drag/gidaspow.hpp>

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

TEST_CASE("Gidaspow reference points", "[models][drag][gidaspow]") {
  const Gidaspow g;
  CHECK_THAT(g.beta(at(1e-3, 0.01, 0.9)), WithinRel(2.091668e-5, 1e-6));
  CHECK_THAT(g.beta(at(1e-3, 0.01, 0.6)), WithinRel(6.152286e-5, 1e-6));
  CHECK_THAT(g.beta(at(1e-3, 2.0, 0.9)), WithinRel(4.111899e-4, 1e-6));
  const Gidaspow code(Gidaspow::Params{0.8, 1.0, false, 0.1});
  CHECK_THAT(code.beta(at(1e-3, 2.0, 0.9)), WithinRel(3.345612e-4, 1e-6));
  CHECK_THAT(code.beta(at(1e-3, 0.01, 0.9)), WithinRel(2.091668e-5, 1e-6));  // below Re 1000 the same
}

TEST_CASE("Gidaspow limits and the eps = 0.8 switch", "[models][drag][gidaspow]") {
  const Gidaspow g;
  CHECK_THAT(g.beta(at(1e-3, 0.0, 1.0)), WithinRel(3.0 * pi * 1e-3 * 1e-3, 1e-12));
  const double ergun = g.beta(at(1e-3, 0.01, 0.8));
  const double wen_yu = g.beta(at(1e-3, 0.01, 0.8 + 1e-12));
  CHECK_THAT(ergun, WithinRel(2.879793e-5, 1e-6));
  CHECK_THAT(wen_yu, WithinRel(2.768089e-5, 1e-6));
  WARN("Gidaspow jump at eps = 0.8: " << (wen_yu / ergun - 1.0) * 100.0 << " %");
}

TEST_CASE("Gidaspow bad parameters", "[models][drag][gidaspow]") {
  REQUIRE_THROWS_WITH(Gidaspow(Gidaspow::Params{0.8, 0.0, true, 0.1}),
                      Catch::StartsWith("Gidaspow::Params: sphericity = 0"));
  REQUIRE_THROWS_WITH(Gidaspow(Gidaspow::Params{1.2, 1.0, true, 0.1}),
                      Catch::StartsWith("Gidaspow::Params: eps_switch = 1.2"));
}

// SPDX-License-Identifier: MIT
// Koch-Hill-Ladd drag. References: docs/reference.md 2.1 worked table (rho = 1000, nu = 1e-6, d = 1 mm,
// |u_r| = 0.01 m/s): eps = 0.70 -> K = 4.792967e-5 kg/s, eps = 0.55 -> 8.200156e-5; branch values
// at phi = 0.4: 18.3275 (dilute) vs 18.5185 (dense). Own hand calculation (python3, the formula of
// the header written out independently: K = 3 pi mu d eps^2 (F0 + F3 Re/2), Re = eps d u / nu):
//   d = 2 mm, u = 0.05, eps = 0.9: Re = 90, F0 = 2.8232292, F3 = 0.1277894, K = 1.309053e-4;
//   d = 1 mm, u = 0.1, eps = 0.5 (dense branch): Re = 50, F0 = 40, F3 = 0.9157, K = 1.481870e-4.
#include <cfddem/models/drag/koch_hill_ladd.hpp>
#include <cfddem/models/drag/stokes.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using namespace cfddem::drag;
using Catch::Matchers::WithinRel;

namespace {
DragInput at(double d, double u, double eps) {
  DragInput in;
  in.d = d;
  in.u_r = Vec3(0.0, u, 0.0);
  in.eps_f = eps;
  return in;
}
}  // namespace

TEST_CASE("Koch-Hill-Ladd reference points", "[models][drag][koch_hill_ladd]") {
  const KochHillLadd khl;
  CHECK_THAT(khl.beta(at(1e-3, 0.01, 0.70)), WithinRel(4.792967e-5, 1e-6));
  CHECK_THAT(khl.beta(at(1e-3, 0.01, 0.55)), WithinRel(8.200156e-5, 1e-6));
  CHECK_THAT(khl.beta(at(2e-3, 0.05, 0.90)), WithinRel(1.309053e-4, 1e-6));
  CHECK_THAT(khl.beta(at(1e-3, 0.10, 0.50)), WithinRel(1.481870e-4, 1e-6));
  CHECK_THAT(KochHillLadd::f0(0.3), WithinRel(9.437280, 1e-6));
  CHECK_THAT(KochHillLadd::f3(0.3), WithinRel(0.268938, 1e-5));
  // Force along the slip: F = K u_r, docs/reference.md |F| = 4.792967e-7 N.
  CHECK_THAT(force(khl, at(1e-3, 0.01, 0.70)).norm(), WithinRel(4.792967e-7, 1e-6));
}

TEST_CASE("Koch-Hill-Ladd: CFDEMcoupling-PUBLIC variant", "[models][drag][koch_hill_ladd]") {
  const KochHillLadd pub(KochHillLadd::Params{KochHillLaddForm::cfdem_public, 0.1});
  // The hidden eps factors resolve to the paper's per-particle value (docs/reference.md 10.1).
  CHECK_THAT(pub.beta(at(1e-3, 0.01, 0.70)), WithinRel(4.792967e-5, 1e-6));
  CHECK_THAT(pub.beta(at(1e-3, 0.01, 0.55)), WithinRel(8.200156e-5, 1e-6));
  // It returns 0 at zero slip (the paper form returns the Re -> 0 limit instead).
  CHECK(pub.beta(at(1e-3, 0.0, 0.7)) == 0.0);
  CHECK(KochHillLadd{}.beta(at(1e-3, 0.0, 0.7)) > 0.0);
  // With eps_min = 0.4 (its interpolation clamp) eps = 0.3 is evaluated at 0.4.
  const KochHillLadd pub04(KochHillLadd::Params{KochHillLaddForm::cfdem_public, 0.4});
  CHECK(pub04.beta(at(1e-3, 0.01, 0.3)) == pub04.beta(at(1e-3, 0.01, 0.4)));
  // Two-fluid beta: phi K / V_p; docs/reference.md: beta_P = K / V_p = 91538.92 at eps = 0.7.
  CHECK_THAT(KochHillLadd{}.two_fluid_beta(at(1e-3, 0.01, 0.70)), WithinRel(0.3 * 91538.92, 1e-6));
}

TEST_CASE("Koch-Hill-Ladd limits and the phi = 0.4 switch", "[models][drag][koch_hill_ladd]") {
  const KochHillLadd khl;
  const Stokes st;
  SECTION("Re -> 0 and eps -> 1 gives Stokes") {
    CHECK_THAT(khl.beta(at(1e-3, 1e-12, 1.0)) / st.beta(at(1e-3, 0.0, 1.0)), WithinRel(1.0, 1e-6));
  }
  SECTION("the F0 branches jump by 1.04 % at phi = 0.4, as in the paper") {
    const double below = KochHillLadd::f0(0.4 - 1e-12), above = KochHillLadd::f0(0.4);
    CHECK_THAT(below, WithinRel(18.327518, 1e-6));
    CHECK_THAT(above, WithinRel(18.518519, 1e-6));
    const double jump = above / below - 1.0;
    WARN("Koch-Hill-Ladd F0 jump at phi = 0.4: " << jump * 100.0 << " %");
    CHECK_THAT(jump, WithinRel(0.010420, 1e-3));
  }
}

TEST_CASE("Koch-Hill-Ladd bad parameters", "[models][drag][koch_hill_ladd]") {
  REQUIRE_THROWS_WITH(KochHillLadd(KochHillLadd::Params{KochHillLaddForm::paper, 0.0}),
                      Catch::Contains("KochHillLadd::Params: eps_min = 0") && Catch::Contains("out of range (0, 1)"));
  REQUIRE_THROWS_AS(KochHillLadd(KochHillLadd::Params{KochHillLaddForm::paper, 1.0}), InvalidArgument);
}

// SPDX-License-Identifier: MIT
// Schiller-Naumann. References: docs/reference.md 2.2 (d = 1 mm, rho = 1000, nu = 1e-6): |u_r| = 0.01 ->
// Re = 10, C_D = 4.151066, K = 1.630120e-5; |u_r| = 2 -> Re = 2000, C_D = 0.44, K = 3.455752e-4.
// Own hand calculation (python3): |u_r| = 1e-3 -> Re = 1, C_D = 24 (1.15) = 27.6, K = 1.083849e-5;
// d = 2 mm, |u_r| = 0.05 -> Re = 100, C_D = 1.0917311, K = 8.574436e-5.
// Cap: 24/Re (1 + 0.15 Re^0.687) = 0.44 at Re = 988.9 (the max() form is continuous there).
#include <cfddem/models/drag/schiller_naumann.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using namespace cfddem::drag;
using Catch::Matchers::WithinRel;

namespace {
DragInput at(double d, double u) {
  DragInput in;
  in.d = d;
  in.u_r = Vec3(u, 0.0, 0.0);
  in.eps_f = 0.5;  // ignored by this law
  return in;
}
}  // namespace

TEST_CASE("Schiller-Naumann reference points", "[models][drag][schiller_naumann]") {
  const SchillerNaumann sn;
  CHECK_THAT(sn.cd(10.0), WithinRel(4.151066, 1e-6));
  CHECK_THAT(sn.beta(at(1e-3, 0.01)), WithinRel(1.630120e-5, 1e-6));
  CHECK_THAT(sn.beta(at(1e-3, 2.0)), WithinRel(3.455752e-4, 1e-6));
  CHECK_THAT(sn.beta(at(1e-3, 1e-3)), WithinRel(1.083849e-5, 1e-6));
  CHECK_THAT(sn.beta(at(2e-3, 0.05)), WithinRel(8.574436e-5, 1e-6));
}

TEST_CASE("Schiller-Naumann limits and the Newton cap", "[models][drag][schiller_naumann]") {
  const SchillerNaumann sn;
  CHECK_THAT(sn.beta(at(1e-3, 1e-12)), WithinRel(3.0 * pi * 1e-3 * 1e-3, 1e-6));
  CHECK_THAT(sn.beta(at(1e-3, 0.0)), WithinRel(3.0 * pi * 1e-3 * 1e-3, 1e-12));
  // Continuity at the cap: the branches meet at Re* where 24/Re (1 + 0.15 Re^0.687) = 0.44.
  double lo = 900.0, hi = 1100.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (24.0 / mid * (1.0 + 0.15 * std::pow(mid, 0.687)) > 0.44 ? lo : hi) = mid;
  }
  CHECK_THAT(lo, WithinRel(988.9, 1e-3));
  CHECK_THAT(sn.cd(lo * (1 - 1e-9)) / sn.cd(lo * (1 + 1e-9)), WithinRel(1.0, 1e-8));
  CHECK(sn.cd(5000.0) == 0.44);
}

TEST_CASE("Schiller-Naumann bad parameters", "[models][drag][schiller_naumann]") {
  REQUIRE_THROWS_WITH(SchillerNaumann(SchillerNaumann::Params{-0.44}),
                      Catch::StartsWith("SchillerNaumann::Params: cd_newton = -0.44"));
}

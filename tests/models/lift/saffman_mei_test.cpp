// SPDX-License-Identifier: MIT
// Saffman lift with Mei's correction. References: docs/reference.md 3.4 (rho = 1000, nu = 1e-6, d = 1 mm,
// u_r = (0.01,0,0), omega = (0,0,-10)): Re_p = 10, beta = 0.5, f = 0.5160075, uncorrected
// F = (0, 5.107078e-8, 0), with Mei (0, 2.635291e-8, 0). Own hand calculation (python3):
//   u_r = (0.05,0,0) (Re_p = 50 > 40 branch), omega = (0,0,-10): beta = 0.1, f = 0.0524 sqrt(5) =
//   0.1171700, F = (0, 2.991981e-8, 0); u_r = (0.002,0,0), omega = (0,0,-20): f = 0.9530572,
//   F = (0, 1.376691e-8, 0).
#include <cfddem/models/lift/saffman_mei.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using namespace cfddem::lift;
using Catch::Matchers::WithinRel;

namespace {
ForceInput at(const Vec3& u_r, const Vec3& w) {
  ForceInput in;
  in.u_r = u_r;
  in.vorticity = w;
  return in;
}
}  // namespace

TEST_CASE("Saffman-Mei reference points", "[models][lift][saffman]") {
  CHECK_THAT(SaffmanMei::mei_factor(10.0, 0.5), WithinRel(0.5160075, 1e-6));
  CHECK_THAT(Saffman{}.force(at(Vec3(0.01, 0, 0), Vec3(0, 0, -10))).y(), WithinRel(5.107078e-8, 1e-6));
  CHECK_THAT(SaffmanMei{}.force(at(Vec3(0.01, 0, 0), Vec3(0, 0, -10))).y(), WithinRel(2.635291e-8, 1e-6));
  CHECK_THAT(SaffmanMei{}.force(at(Vec3(0.05, 0, 0), Vec3(0, 0, -10))).y(), WithinRel(2.991981e-8, 1e-6));
  CHECK_THAT(SaffmanMei{}.force(at(Vec3(0.002, 0, 0), Vec3(0, 0, -20))).y(), WithinRel(1.376691e-8, 1e-6));
  // Mei's two branches at Re_p = 40 (beta = 0.5): (1 - 0.3314 sqrt .5) e^-4 + 0.3314 sqrt .5 = 0.2484
  // vs 0.0524 sqrt 20 = 0.2343: a 5.6 % jump in Mei's fit.
  const double lo = SaffmanMei::mei_factor(40.0, 0.5), hi = SaffmanMei::mei_factor(40.0 + 1e-9, 0.5);
  CHECK_THAT(lo, WithinRel(0.2483588, 1e-6));
  CHECK_THAT(hi, WithinRel(0.2343399, 1e-6));
  WARN("Saffman-Mei factor jump at Re_p = 40: " << lo << " -> " << hi);
  CHECK(SaffmanMei{}.force(at(Vec3(0.01, 0, 0), Vec3::Zero())).norm() == 0.0);
}

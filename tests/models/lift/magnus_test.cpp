// SPDX-License-Identifier: MIT
// Magnus lift. References: docs/reference.md 3.5 (same flow as 3.4: u_r = (0.01,0,0), omega = (0,0,-10)):
// omega_p = 0 -> Omega_r = (0,0,-5), Re_R = 5, C_LR = 0.4902910, F = (0, -1.925368e-8, 0);
// omega_p = (0,0,-20) -> Omega_r = (0,0,15), C_LR = 1.201078, F = (0, 4.716624e-8, 0). Own hand
// calculation (python3): u_r = (0,0.02,0), omega = 0, omega_p = (3,0,0): Omega_r = (-3,0,0),
// Re_R = 3, Re_p = 20, C_LR = 0.2084428, F = (0, 0, -3.274213e-8).
#include <cfddem/core/constants.hpp>
#include <cfddem/models/lift/magnus.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using namespace cfddem::lift;
using Catch::Matchers::WithinRel;

namespace {
ForceInput at(const Vec3& u_r, const Vec3& w, const Vec3& wp) {
  ForceInput in;
  in.u_r = u_r;
  in.vorticity = w;
  in.spin = wp;
  return in;
}
}  // namespace

TEST_CASE("Magnus reference points", "[models][lift][magnus]") {
  const Magnus m;
  CHECK_THAT(m.force(at(Vec3(0.01, 0, 0), Vec3(0, 0, -10), Vec3::Zero())).y(), WithinRel(-1.925368e-8, 1e-6));
  CHECK_THAT(m.force(at(Vec3(0.01, 0, 0), Vec3(0, 0, -10), Vec3(0, 0, -20))).y(), WithinRel(4.716624e-8, 1e-6));
  CHECK_THAT(m.force(at(Vec3(0, 0.02, 0), Vec3::Zero(), Vec3(3, 0, 0))).z(), WithinRel(-3.274213e-8, 1e-6));
}

TEST_CASE("Magnus: co-rotation gives none, small spin gives Rubinow-Keller", "[models][lift][magnus]") {
  const Magnus m;
  CHECK(m.force(at(Vec3(0.01, 0, 0), Vec3(0, 0, -10), Vec3(0, 0, -5))).norm() == 0.0);
  // Re_R, Re_p -> 0 with Re_R^0.6 >> 0.0256 Re_p^1.3: C_LR -> Re_R / Re_p and
  // F -> pi/8 rho d^3 (Omega_r x u_r). Re_p = 1e-3, Re_R = 1e-4: C_LR = 0.1000629 (python3), 6.3e-4 above.
  const ForceInput in = at(Vec3(1e-6, 0, 0), Vec3::Zero(), Vec3(0, 0, -1e-4));  // Omega_r = (0,0,1e-4)
  const double rk = 0.125 * pi * 1000.0 * 1e-9 * (1e-4 * 1e-6);                 // Omega_r x u_r = (0, 1e-10, 0)
  CHECK_THAT(m.force(in).y(), WithinRel(rk * 1.000629, 1e-6));
}

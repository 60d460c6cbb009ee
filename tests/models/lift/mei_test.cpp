// SPDX-License-Identifier: MIT
// Mei lift (Loth & Dorgan 2009) and CFDEMcoupling-PUBLIC's variant. References: docs/reference.md 3.3
// (rho = 1000, nu = 1e-6, d = 1 mm, u_r = (0.01, 0, 0), shear U_x = 10 y so omega = (0, 0, -10);
// Re_p = 10, Re_w = 10, w* = 1, e = 0.316228):
//   Loth-Dorgan shear: J* = 0.0679719, C_L = 0.0883428, F = (0, +3.469215e-9, 0) N
//   combined, Omega = (0,0,-5): C_L = 0.3108483, F = (0, +1.220698e-8, 0)
//   spin only, Omega = (0,0,-5): C* = 0.6059572, F = (0, +1.189794e-8, 0)
//   PUBLIC Omega_p = (0,0,-10): F = (0, -2.118505e-9, 0); 2nd order (0, -1.085627e-8, 0);
//   PUBLIC Omega_p = (0,0,-5): F = (0, -1.689944e-10, 0)
//   J* tables LD vs PUBLIC: e = 0.2: 0.002197 / 0.001280, 0.5: 0.320510 / 0.215024,
//   1: 0.722016 / 0.594270, 5: 0.988652 / 0.979900.
// Own hand calculation (python3, formulas of docs/reference.md 3.2 written out independently):
//   u_r = (0.05,0,0), omega = (0,0,-50): e = 0.141421, C_L = -0.00153722, F = (0, -1.509166e-9, 0)
//   (the small-e branch of J* is negative: Loth-Dorgan predict a reversed lift there);
//   same with combined and Omega = (0,0,-10): C_L = 0.0551589, F = (0, +5.415212e-8, 0).
//   Jumps of J*: e = 0.1: -0.0064472 (e < 0.1) vs -0.0020628 (LD) / -0.0011719 (PUBLIC);
//   e = 20: 0.9996246 (LD) vs 0.9992825 (asymptote).
#include <cfddem/models/lift/mei.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using namespace cfddem::lift;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
ForceInput shear_case(const Vec3& u_r, const Vec3& vorticity, const Vec3& spin) {
  ForceInput in;
  in.u_r = u_r;
  in.vorticity = vorticity;
  in.spin = spin;
  return in;
}
}  // namespace

TEST_CASE("Loth-Dorgan (Mei) lift reference points", "[models][lift][mei]") {
  const ForceInput in = shear_case(Vec3(0.01, 0, 0), Vec3(0, 0, -10), Vec3(0, 0, -5));
  const Vec3 f = LothDorgan{}.force(in);
  CHECK_THAT(f.y(), WithinRel(3.469215e-9, 1e-6));
  CHECK_THAT(f.x(), WithinAbs(0.0, 1e-20));
  CHECK_THAT(f.z(), WithinAbs(0.0, 1e-20));
  CHECK_THAT(LothDorgan::j_star(0.316227766), WithinRel(0.0679719, 1e-5));
  CHECK_THAT(LothDorganSecondOrder{}.force(in).y(), WithinRel(1.220698e-8, 1e-6));
  CHECK_THAT((Mei<MeiTerms::spin>{}.force(in).y()), WithinRel(1.189794e-8, 1e-6));
  CHECK_THAT(LothDorgan::c_spin(0.5, 10.0), WithinRel(0.6059572, 1e-6));
  // shear_and_spin is the sum of the two separate terms.
  CHECK_THAT((Mei<MeiTerms::shear_and_spin>{}.force(in).y()), WithinRel(3.469215e-9 + 1.189794e-8, 1e-6));
  // Own points.
  const ForceInput in2 = shear_case(Vec3(0.05, 0, 0), Vec3(0, 0, -50), Vec3(0, 0, -10));
  CHECK_THAT(LothDorgan{}.force(in2).y(), WithinRel(-1.509166e-9, 1e-6));
  CHECK_THAT(LothDorganSecondOrder{}.force(in2).y(), WithinRel(5.415212e-8, 1e-6));
}

TEST_CASE("Mei lift: CFDEMcoupling-PUBLIC variant", "[models][lift][mei]") {
  const Vec3 ur(0.01, 0, 0), w(0, 0, -10);
  CHECK_THAT(MeiCfdemPublic{}.force(shear_case(ur, w, Vec3(0, 0, -10))).y(), WithinRel(-2.118505e-9, 1e-6));
  CHECK_THAT(MeiCfdemPublicSecondOrder{}.force(shear_case(ur, w, Vec3(0, 0, -10))).y(), WithinRel(-1.085627e-8, 1e-6));
  CHECK_THAT(MeiCfdemPublic{}.force(shear_case(ur, w, Vec3(0, 0, -5))).y(), WithinRel(-1.689944e-10, 1e-5));
  // It ignores the fluid vorticity: no spin, no lift.
  CHECK(MeiCfdemPublic{}.force(shear_case(ur, w, Vec3::Zero())).norm() == 0.0);
}

TEST_CASE("Mei lift J* tables and the switch jumps", "[models][lift][mei]") {
  using Pub = Mei<MeiTerms::shear, MeiVariant::cfdem_public>;
  const double e[4] = {0.2, 0.5, 1.0, 5.0};
  const double ld[4] = {0.002197319, 0.320510443, 0.722016388, 0.988652227};
  const double pub[4] = {0.001279726, 0.215023775, 0.594270433, 0.979900405};
  for (int i = 0; i < 4; ++i) {
    CHECK_THAT(LothDorgan::j_star(e[i]), WithinRel(ld[i], 1e-6));
    CHECK_THAT(Pub::j_star(e[i]), WithinRel(pub[i], 1e-6));
  }
  const double below = LothDorgan::j_star(0.1 - 1e-12), at = LothDorgan::j_star(0.1);
  CHECK_THAT(below, WithinRel(-0.0064472, 1e-4));
  CHECK_THAT(at, WithinRel(-0.0020628, 1e-4));
  CHECK_THAT(Pub::j_star(0.1), WithinRel(-0.0011719, 1e-4));
  WARN("Mei J* jump at e = 0.1 (both codes and the paper): " << below << " -> " << at);
  const double lo20 = LothDorgan::j_star(20.0), hi20 = LothDorgan::j_star(20.0 + 1e-9);
  CHECK_THAT(lo20, WithinRel(0.9996246, 1e-6));
  CHECK_THAT(hi20, WithinRel(0.9992825, 1e-6));
  WARN("Mei J* jump at e = 20: " << lo20 << " -> " << hi20);
}

TEST_CASE("Mei lift declares the inputs it reads", "[models][lift][mei]") {
  STATIC_REQUIRE(LothDorgan::needs_vorticity);
  STATIC_REQUIRE_FALSE(LothDorgan::needs_spin);
  STATIC_REQUIRE(LothDorganSecondOrder::needs_spin);
  STATIC_REQUIRE_FALSE(MeiCfdemPublic::needs_vorticity);
  STATIC_REQUIRE(MeiCfdemPublic::needs_spin);
  CHECK(LothDorgan{}.force(shear_case(Vec3::Zero(), Vec3(0, 0, -10), Vec3::Zero())).norm() == 0.0);
}

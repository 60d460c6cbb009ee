// SPDX-License-Identifier: MIT
// No silent breakdown in the models (docs/stability.md): a NaN slip, vorticity or spin gives NaN
// (which the coupler reports with the particle id), never 0 or a plausible force; a NaN radius or
// position in the void fraction is a NumericalError, not NaN eps_f with lossless() true; clamps and
// extrapolations are flagged by validity() with the tests the laws apply.
#include <cfddem/models.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace cfddem;
using Catch::Matchers::Contains;

namespace {
constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();
// Water, d = 1 mm: Re_p = 1000 |u_r| (m/s), Re_w = |omega| (1/s).
force::ForceInput lift_input(const Vec3& u_r, const Vec3& vorticity, const Vec3& spin) {
  force::ForceInput in;
  in.d = 1e-3;
  in.rho_f = 1000.0;
  in.nu = 1e-6;
  in.u_r = u_r;
  in.vorticity = vorticity;
  in.spin = spin;
  return in;
}
drag::DragInput drag_input(double eps, const Vec3& u_r) {
  drag::DragInput in;
  in.d = 1e-3;
  in.eps_f = eps;
  in.u_r = u_r;
  return in;
}
template <class L>
void check_lift_nan(const L& law) {
  const Vec3 u(0.01, 0, 0), w(0, 0, -10), sp(0, 0, -2), bad(nan_v, 0, 0);  // (spin != w / 2: Magnus acts)
  INFO(L::name);
  REQUIRE(law.force(lift_input(u, w, sp)).allFinite());
  CHECK(law.force(lift_input(bad, w, sp)).hasNaN());
  if constexpr (force::needs_vorticity_v<L>) CHECK(law.force(lift_input(u, bad, sp)).hasNaN());
  if constexpr (force::needs_spin_v<L>) CHECK(law.force(lift_input(u, w, bad)).hasNaN());
  // Zero slip still gives exactly zero (the documented limit).
  CHECK(law.force(lift_input(Vec3::Zero(), w, sp)) == Vec3::Zero());
}
}  // namespace

TEST_CASE("lift laws turn a NaN slip, vorticity or spin into NaN, not 0", "[models][breakdown]") {
  check_lift_nan(lift::SaffmanMei{});
  check_lift_nan(lift::Saffman{});
  check_lift_nan(lift::Magnus{});
  check_lift_nan(lift::LothDorgan{});
  check_lift_nan(lift::LothDorganSecondOrder{});
  check_lift_nan(lift::Mei<lift::MeiTerms::shear_and_spin>{});
  check_lift_nan(lift::MeiCfdemPublic{});
  check_lift_nan(lift::MeiCfdemPublicSecondOrder{});
}

TEST_CASE("Beetstra and the CFDEMcoupling KHL turn a NaN slip into NaN", "[models][breakdown]") {
  const Vec3 bad(nan_v, 0, 0);
  CHECK(std::isnan(drag::Beetstra{}.beta(drag_input(0.5, bad))));
  const drag::KochHillLadd khl(drag::KochHillLadd::Params{drag::KochHillLaddForm::cfdem_public, 0.1});
  CHECK(std::isnan(khl.beta(drag_input(0.5, bad))));
  CHECK(khl.beta(drag_input(0.5, Vec3::Zero())) == 0.0);  // its documented zero-slip value
  // Every drag law passes a NaN eps or diameter through as NaN (the coupler and ForceSet::compute
  // then report it): none clamps NaN into range.
  for (const double beta : {drag::DiFelice{}.beta(drag_input(nan_v, Vec3(0.01, 0, 0))),
                            drag::Beetstra{}.beta(drag_input(nan_v, Vec3(0.01, 0, 0))),
                            drag::KochHillLadd{}.beta(drag_input(nan_v, Vec3(0.01, 0, 0))),
                            drag::Gidaspow{}.beta(drag_input(nan_v, Vec3(0.01, 0, 0)))})
    CHECK(std::isnan(beta));
}

TEST_CASE("drag laws flag their clamps and extrapolations", "[models][breakdown][validity]") {
  const Vec3 slow(0.01, 0, 0);  // Re_p = 10 eps
  // At or below the floor and above 1: clamped (the value is that at the bound, and counted).
  for (const double eps : {0.05, 1.2}) {
    INFO("eps = " << eps);
    CHECK((drag::DiFelice{}.validity(drag_input(eps, slow)) & models::clamped) != 0);
    CHECK((drag::Beetstra{}.validity(drag_input(eps, slow)) & models::clamped) != 0);
    CHECK((drag::KochHillLadd{}.validity(drag_input(eps, slow)) & models::clamped) != 0);
    CHECK((drag::Gidaspow{}.validity(drag_input(eps, slow)) & models::clamped) != 0);
  }
  // Exactly at the floor eps_min = 0.1: evaluated as written, not clamped.
  CHECK((drag::DiFelice{}.validity(drag_input(0.1, slow)) & models::clamped) == 0);
  // Inside the fits.
  CHECK(drag::DiFelice{}.validity(drag_input(0.6, slow)) == models::within_range);
  CHECK(drag::Beetstra{}.validity(drag_input(0.6, slow)) == models::within_range);
  // Beetstra's data: 0.4 <= eps <= 0.9, Re_p <= 1000 (Re_p = eps d |u| / nu = 0.6 * 1000 * 2 = 1200).
  CHECK(drag::Beetstra{}.validity(drag_input(0.95, slow)) == models::extrapolated);
  CHECK(drag::Beetstra{}.validity(drag_input(0.6, Vec3(2.0, 0, 0))) == models::extrapolated);
  // Schiller-Naumann beyond the drag crisis, Re_p = 1000 * 250 = 2.5e5 > 2e5.
  CHECK(drag::SchillerNaumann{}.validity(drag_input(1.0, Vec3(250.0, 0, 0))) == models::extrapolated);
  CHECK(drag::SchillerNaumann{}.validity(drag_input(1.0, Vec3(100.0, 0, 0))) == models::within_range);
}

TEST_CASE("lift laws flag evaluations past their fits", "[models][breakdown][validity]") {
  const Vec3 w(0, 0, -10), sp(0, 0, -5);
  // Magnus: Re_p < 140 (Re_p = 1000 |u_r|).
  CHECK(lift::Magnus{}.validity(lift_input(Vec3(0.1, 0, 0), w, sp)) == models::within_range);
  CHECK(lift::Magnus{}.validity(lift_input(Vec3(0.15, 0, 0), w, sp)) == models::extrapolated);
  // Saffman-Mei: Re_p <= 100; Saffman alone: Re_p <= 1.
  CHECK(lift::SaffmanMei{}.validity(lift_input(Vec3(0.05, 0, 0), w, sp)) == models::within_range);
  CHECK(lift::SaffmanMei{}.validity(lift_input(Vec3(0.2, 0, 0), w, sp)) == models::extrapolated);
  CHECK(lift::Saffman{}.validity(lift_input(Vec3(0.01, 0, 0), w, sp)) == models::extrapolated);
  // Second-order Mei: its factor 1 - 0.062 sqrt(Re_p) - 0.001 Re_p is 1 - 0.8235 - 0.1764 = 0.0001 at
  // Re_p = 176.4 and negative above, so the combined term flips the lift's sign there.
  const double re = 180.0, factor = 1.0 - 0.062 * std::sqrt(re) - 0.001 * re;
  CHECK(factor < 0.0);
  CHECK(lift::LothDorganSecondOrder{}.validity(lift_input(Vec3(0.05, 0, 0), w, sp)) == models::within_range);
  CHECK(lift::LothDorganSecondOrder{}.validity(lift_input(Vec3(0.18, 0, 0), w, sp)) == models::extrapolated);
  CHECK(lift::LothDorganSecondOrder{}.validity(lift_input(Vec3(0.05, 0, 0), Vec3(0, 0, -120), sp)) ==
        models::extrapolated);  // Re_w = 120 > 100
  CHECK(lift::LothDorgan{}.validity(lift_input(Vec3(0.18, 0, 0), w, sp)) == models::within_range);
}

TEST_CASE("a NaN radius or position in the void fraction is a NumericalError", "[models][breakdown]") {
  void_fraction::StructuredCells g;
  g.h = Vec3::Constant(1e-3);
  g.n = {4, 4, 4};
  Vec3Field x = Vec3Field::Constant(3, 2, 1.5e-3);
  ScalarField r = ScalarField::Constant(2, 2e-4);
  ScalarField eps;
  void_fraction::VoidFractionField<void_fraction::Divided> vf;
  const auto ok = vf.update(g, x, r, eps);
  CHECK(ok.lossless());
  CHECK(eps.allFinite());
  r[1] = nan_v;
  REQUIRE_THROWS_AS(vf.update(g, x, r, eps), NumericalError);
  REQUIRE_THROWS_WITH(vf.update(g, x, r, eps), Contains("particle index 1") && Contains("radius nan m"));
  r[1] = 2e-4;
  x(2, 0) = nan_v;
  REQUIRE_THROWS_WITH(vf.update(g, x, r, eps), Contains("particle index 0"));
  // The cell lookup itself is defined for NaN and huge coordinates (no undefined cast): outside.
  CHECK(g.locate(Vec3(nan_v, 0, 0)) == -1);
  CHECK(g.locate(Vec3(1e300, 0, 0)) == -1);
  CHECK(g.coords(Vec3(nan_v, 0, 0))[0] == void_fraction::StructuredCells::far_outside);
}

// SPDX-License-Identifier: MIT
// Di Felice. References: docs/reference.md 2.3 (eps = 0.7, d = 1 mm, |u_r| = 0.01): Re = 7, C_D = 5.974258,
// chi = 3.175459, K = 3.567999e-5; chi_Rong = 3.378043. Own hand calculation (python3):
//   Rong at the same point: K = C_D rho pi d^2 eps^(2-chi) u / 8 = 3.835354e-5;
//   eps = 0.5, |u_r| = 0.1: Re = 50, chi = 3.0627399, K = 1.405200e-4;
//   d = 2 mm, eps = 0.9, |u_r| = 0.05: Re = 90, chi = 3.1137160, K = 1.139673e-4.
#include <cfddem/models/drag/di_felice.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using namespace cfddem::drag;
using Catch::Matchers::WithinRel;

namespace {
DragInput at(double d, double u, double eps) {
  DragInput in;
  in.d = d;
  in.u_r = Vec3(0.0, 0.0, -u);
  in.eps_f = eps;
  return in;
}
}  // namespace

TEST_CASE("Di Felice reference points", "[models][drag][di_felice]") {
  const DiFelice df;
  CHECK_THAT(df.chi(0.7, 7.0), WithinRel(3.175459, 1e-6));
  CHECK_THAT(df.beta(at(1e-3, 0.01, 0.7)), WithinRel(3.567999e-5, 1e-6));
  CHECK_THAT(df.beta(at(1e-3, 0.1, 0.5)), WithinRel(1.405200e-4, 1e-6));
  CHECK_THAT(df.beta(at(2e-3, 0.05, 0.9)), WithinRel(1.139673e-4, 1e-6));
  const DiFelice rong(DiFelice::Params{DiFeliceExponent::rong, 0.3});
  CHECK_THAT(rong.chi(0.7, 7.0), WithinRel(3.378043, 1e-6));
  CHECK_THAT(rong.beta(at(1e-3, 0.01, 0.7)), WithinRel(3.835354e-5, 1e-6));
}

TEST_CASE("Di Felice limits", "[models][drag][di_felice]") {
  const DiFelice df;
  // eps = 1: eps^(2 - chi) = 1, the Dallavalle single-sphere law; Re -> 0: 23.04 / 24 of Stokes.
  const double stokes = 3.0 * pi * 1e-3 * 1e-3;
  CHECK_THAT(df.beta(at(1e-3, 0.0, 1.0)) / stokes, WithinRel(0.96, 1e-12));
  CHECK_THAT(df.beta(at(1e-3, 1e-9, 1.0)) / stokes, WithinRel(0.96, 1e-3));
  // The default clamp is the void-fraction floor 0.1: eps = 0.1 is evaluated as written. Hand
  // calculation from the header's formulas (d = 1 mm, |u_r| = 0.01 m/s, nu = 1e-6, rho 1000): Re_p = 1,
  // chi = 3.7 - 0.65 exp(-1.125) = 3.488976, C_D = 5.43^2 = 29.4849, beta = C_D rho pi d^2 eps^(2-chi)
  // |u_r| / 8 = 3.569731e-3 kg/s: 16.14 x the value at eps = 0.3 (2.212137e-4 kg/s), which the old
  // default clamp (0.3, CFDEMcoupling's) returned.
  CHECK_THAT(df.beta(at(1e-3, 0.01, 0.1)), WithinRel(3.569731e-3, 1e-6));
  CHECK_THAT(df.beta(at(1e-3, 0.01, 0.3)), WithinRel(2.212137e-4, 1e-6));
  // With CFDEMcoupling's clamp 0.3 set explicitly, eps below it is evaluated at 0.3 (and counted).
  const DiFelice cfdem(DiFelice::Params{DiFeliceExponent::di_felice, 0.3});
  CHECK(cfdem.beta(at(1e-3, 0.01, 0.1)) == cfdem.beta(at(1e-3, 0.01, 0.3)));
  CHECK(cfdem.validity(at(1e-3, 0.01, 0.1)) == (models::clamped | models::extrapolated));  // 0.1 < 0.4 too
  CHECK(df.validity(at(1e-3, 0.01, 0.1)) == models::extrapolated);  // below the fit's eps 0.4, not clamped
}

TEST_CASE("Di Felice bad parameters", "[models][drag][di_felice]") {
  REQUIRE_THROWS_WITH(DiFelice(DiFelice::Params{DiFeliceExponent::di_felice, 1.5}),
                      Catch::StartsWith("DiFelice::Params: eps_min = 1.5"));
}

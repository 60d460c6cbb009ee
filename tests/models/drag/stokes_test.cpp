// SPDX-License-Identifier: MIT
// Stokes: beta = 3 pi mu d. Hand values: d = 1 mm, mu = 1e-3 -> 9.424778e-6 kg/s; d = 0.1 mm in
// air (rho 1.2, nu 1.5e-5, mu = 1.8e-5) -> 1.696460e-8; d = 2 mm, water -> 1.884956e-5.
#include <cfddem/models/drag/stokes.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using namespace cfddem::drag;
using Catch::Matchers::WithinRel;

TEST_CASE("Stokes reference points", "[models][drag][stokes]") {
  const Stokes s;
  DragInput in;
  in.d = 1e-3;
  CHECK_THAT(s.beta(in), WithinRel(9.424778e-6, 1e-6));
  in.d = 2e-3;
  in.eps_f = 0.4;  // ignored
  CHECK_THAT(s.beta(in), WithinRel(1.884956e-5, 1e-6));
  in.d = 1e-4;
  in.rho_f = 1.2;
  in.nu = 1.5e-5;
  CHECK_THAT(s.beta(in), WithinRel(1.696460e-8, 1e-6));
}

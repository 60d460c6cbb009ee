// SPDX-License-Identifier: MIT
// The coupler's runaway bound (coupling/runaway_check.hpp, docs/stability.md "Runaway particles"):
// the bound worked out by hand (with and without the DEM's expected impact speed), the first particle above it reported with its id and speed, no
// bound without drag, the check off at factor 0.
#include <cfddem/coupling/runaway_check.hpp>

#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

using namespace cfddem;
using Catch::Matchers::Contains;

TEST_CASE("runaway bound: factor x (fastest fluid + terminal slip + max(fastest start speed, impact speed))") {
  coupling::SpeedBound b;
  b.factor = 3.0;
  b.fluid_max = 0.2;
  b.initial_max = 0.1;
  b.gravity = 9.81;
  b.rho_f = 1000.0;
  // m = 1e-3 kg, V = 5e-7 m^3: net weight (1e-3 - 1000 x 5e-7) 9.81 = 4.905e-3 N; beta = 0.1 kg/s:
  // terminal slip 4.905e-3 / 0.1 = 0.04905 m/s; bound 3 (0.2 + 0.04905 + 0.1) = 1.04715 m/s
  CHECK(b.of(1e-3, 5e-7, 0.1) == Approx(1.04715).epsilon(1e-12));
  // a bead lighter than the fluid: |m - rho_f V| (4e-4 kg - 5e-4 kg: 1e-4 kg) 9.81 / 0.1 = 9.81e-3 m/s
  CHECK(b.of(4e-4, 5e-7, 0.1) == Approx(3.0 * (0.2 + 9.81e-3 + 0.1)).epsilon(1e-12));
  CHECK(b.of(1e-3, 5e-7, 0.0) == INFINITY);  // no drag: no terminal speed, no bound
  b.impact_speed = 0.05;  // below v0_max: the start speed counts
  CHECK(b.of(1e-3, 5e-7, 0.1) == Approx(1.04715).epsilon(1e-12));
  b.impact_speed = 0.5;  // the DEM sized for 0.5 m/s impacts: 3 (0.2 + 0.04905 + 0.5) = 2.24715 m/s
  CHECK(b.of(1e-3, 5e-7, 0.1) == Approx(2.24715).epsilon(1e-12));
  b.impact_speed = 0.0;

  Vec3Field v(3, 3);
  v.col(0) = Vec3(0.5, 0.0, 0.0);
  v.col(1) = Vec3(0.0, -1.04, 0.0);  // below 1.04715
  v.col(2) = Vec3(0.0, 0.0, 0.9);
  ScalarField m = ScalarField::Constant(3, 1e-3), vol = ScalarField::Constant(3, 5e-7), beta = ScalarField::Constant(3, 0.1);
  const std::vector<std::int64_t> ids = {7, 8, 9};
  const coupling::CheckContext ctx{12, 0.25};
  CHECK_NOTHROW(coupling::check_particle_speeds(v, m, vol, beta, ids, b, ctx));
  v.col(1) = Vec3(0.0, -1.05, 0.0);  // above it
  CHECK_THROWS_AS(coupling::check_particle_speeds(v, m, vol, beta, ids, b, ctx), NumericalError);
  CHECK_THROWS_WITH(coupling::check_particle_speeds(v, m, vol, beta, ids, b, ctx),
                    Contains("coupling step 12") && Contains("particle 8 moves at 1.05 m/s") &&
                        Contains("above the bound 1.04715 m/s"));
  beta[1] = 0.0;  // the same bead without drag is not bounded
  CHECK_NOTHROW(coupling::check_particle_speeds(v, m, vol, beta, ids, b, ctx));
  beta[1] = 0.1;
  b.factor = 0.0;  // the check off
  CHECK_NOTHROW(coupling::check_particle_speeds(v, m, vol, beta, ids, b, ctx));
}

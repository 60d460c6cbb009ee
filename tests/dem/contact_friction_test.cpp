// SPDX-License-Identifier: MIT
// Hertz-Mindlin kernel values, Coulomb cap, oblique impact and sliding-to-rolling transition.
// Hand calculation (python3), anchor spheres: Y* = 3.3e8 Pa, G* = Y/(4 (2 - nu)(1 + nu)) with
// Y = 6.25086e8, nu = 0.23 -> 7.17797e7 Pa; R* = 0.35 mm, delta = 1 um -> sqrt(R* delta) = 1.870829e-5 m,
// k_n = 4/3 Y* sqrt(R* delta) = 8231.646 N/m, elastic force 8.231646e-3 N, k_t = 8 G* sqrt(R* delta)
// = 10742.996 N/m; m* = m/2 = 1.795944e-6 kg; beta(0.69) = -0.1172979;
// gamma_n = -2 sqrt(5/6) beta sqrt(2 Y* sqrt(R* delta) m*) = 0.03189076 kg/s,
// gamma_t = -2 sqrt(5/6) beta sqrt(k_t m*) = 0.02974669 kg/s.
// Rigid-body theory: a sphere launched sliding (v0, omega 0) on a plane with Coulomb friction rolls
// without slipping at v = 5/7 v0 (I = 2/5 m r^2: m dv = -F dt, I domega = F r dt, v = omega r).
#include "contact_setup.hpp"

#include <catch2/catch.hpp>

using namespace dem_test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
contact::ContactInput pp_input(const V3& v_rel, double delta = 1e-6) {
  return contact::ContactInput{V3(1, 0, 0), delta, 0.5 * r, 0.5 * mass, r - 0.5 * delta, r - 0.5 * delta, v_rel, V3{}};
}
}  // namespace

TEST_CASE("Hertz-Mindlin kernel against the hand calculation", "[dem][contact]") {
  const Interaction in{0.69, 0.4, 0.0, 0.0};
  const contact::HertzMindlin lig(contact::HertzMindlin::Params::liggghts());
  const auto c = lig.coefficients(glass, glass, in);
  CHECK_THAT(c.y_eff, WithinRel(3.3e8, 1e-9));
  CHECK_THAT(c.g_eff, WithinRel(7.17797e7, 1e-5));
  V3 xi{};
  const double dt = 1e-7;
  SECTION("elastic normal force, no motion") {
    const auto out = lig.evaluate(c, pp_input(V3{}), xi, dt);
    CHECK_THAT(out.f_n, WithinRel(8.231646e-3, 1e-6));
    CHECK_THAT(out.k_n, WithinRel(8231.646, 1e-6));
  }
  SECTION("normal dashpot on approach (v_n = -0.1 m/s): F_n = k_n delta + gamma_n 0.1") {
    const auto out = lig.evaluate(c, pp_input(V3(-0.1, 0, 0)), xi, dt);
    CHECK_THAT(out.f_n, WithinRel(8.231646e-3 + 0.03189076 * 0.1, 1e-6));
  }
  SECTION("sticking tangential spring and dashpot: F_t = -k_t xi - gamma_t v_t") {
    const auto out = lig.evaluate(c, pp_input(V3(0, 0.01, 0)), xi, dt);
    CHECK_THAT(xi.y, WithinRel(1e-9, 1e-12));  // xi += v_t dt
    CHECK_THAT(out.force_i.y, WithinRel(-10742.996 * 1e-9 - 0.02974669 * 0.01, 1e-6));
  }
  SECTION("sliding: |F_t| capped at mu |F_n|, history reset to -F_t/k_t") {
    xi = V3(0, 1e-6, 0);  // k_t |xi| = 1.07e-2 N > mu F_n = 3.29e-3 N
    const auto out = lig.evaluate(c, pp_input(V3{}), xi, dt);
    CHECK_THAT(std::abs(out.force_i.y), WithinRel(0.4 * 8.231646e-3, 1e-6));
    CHECK(out.force_i.y < 0.0);
    CHECK_THAT(xi.y, WithinRel(0.4 * 8.231646e-3 / 10742.996, 1e-6));
  }
  SECTION("rolling of i about the contact gives v_t = n x (c_i omega_i)") {
    contact::ContactInput inp = pp_input(V3{});
    inp.omega_sum = V3(0, 0, inp.c_i * 10.0);  // omega_i = 10 rad/s about z; n = x: n x omega = (0,-c_i 10,0)
    (void)lig.evaluate(c, inp, xi, dt);
    CHECK_THAT(xi.y, WithinRel(-inp.c_i * 10.0 * dt, 1e-12));
  }
}

TEST_CASE("oblique impact on a wall: |F_t| <= mu F_n at every step", "[dem][contact][walls]") {
  const double mu = 0.4;
  Engine<> eng(box_scene(), table(Interaction{0.69, mu, 0.0, 0.0}), params(5e-7), {});
  eng.add_particle(0, r, Vec3(0, -0.01 + r + 5e-6, 0), Vec3(0.3, -0.26, 0), Vec3(0, 0, 50.0));
  const auto& P = eng.particles();
  int contact_steps = 0, sliding_steps = 0;
  double e_t_before = 0.3;
  for (int n = 0; n < 400; ++n) {
    eng.step();
    const double fn = P.force(1, 0), ft = std::hypot(P.force(0, 0), P.force(2, 0));
    if (fn > 0.0) {
      ++contact_steps;
      CHECK(ft <= mu * fn * (1.0 + 1e-9));
      if (ft > mu * fn * (1.0 - 1e-9)) ++sliding_steps;
    }
  }
  CHECK(contact_steps > 20);
  CHECK(sliding_steps > 0);  // the impact is steep enough to slide
  // Friction slowed the tangential motion of the contact point.
  CHECK(P.v(0, 0) < e_t_before);
}

TEST_CASE("a sphere sliding on a wall reaches rolling without slipping at 5/7 v0", "[dem][contact][walls]") {
  EngineParams p = params(1e-6);
  p.gravity = Vec3(0, -9.81, 0);
  Engine<> eng(box_scene(), table(Interaction{0.69, 0.4, 0.0, 0.0}), p, {});
  // Resting overlap m g = 4/3 Y*pw sqrt(r) delta^1.5 -> delta = 1.33e-7 m; start there and settle.
  const double y_pw = effective_youngs_modulus(glass, wall_mat);
  const double d0 = std::pow(mass * 9.81 / (4.0 / 3.0 * y_pw * std::sqrt(r)), 2.0 / 3.0);
  eng.add_particle(0, r, Vec3(0, -0.01 + r - d0, 0));
  eng.step(3000);
  eng.state().v.col(0) = Vec3(0.1, 0, 0);
  eng.state().omega.col(0).setZero();
  // Slip stops after t = 2 v0 / (7 mu g) = 7.28 ms; run 10 ms.
  eng.step(10000);
  const auto& P = eng.particles();
  CHECK_THAT(P.v(0, 0), WithinRel(0.1 * 5.0 / 7.0, 0.005));
  CHECK_THAT(-P.omega(2, 0) * r, WithinRel(0.1 * 5.0 / 7.0, 0.005));
}

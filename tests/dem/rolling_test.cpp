// SPDX-License-Identifier: MIT
// Rolling resistance on a wall: CDT (LIGGGHTS anchor case A2) and EPSD.
// References:
//  - CDT, mu = 0.4, mu_r(pw) = 0.7, sphere set rolling at v = 0.1 m/s: the CDT wall torque
//    mu_r m g r would need a friction force 0.5 m g > mu m g, so the sphere slides:
//    dv/dt = -mu g = -3.924 m/s^2, d(omega_z r)/dt = (mu_r - mu) g / 0.4 = 7.3575 m/s^2
//    (LIGGGHTS 3.8 measured -3.9240 and 7.3576, docs/dem.md). The wall lever is R* = r exactly
//    (an earlier lever c_i = r - delta/2 was 0.01 % shorter here, inside this test's tolerance).
//  - Rolling without slip against a resisting torque M (I = 0.4 m r^2): F (1/m + r^2/I) = -M r/I, so
//    dv/dt = -M / (1.4 m r). EPSD saturates at M_max = mu_r |F_n| R* with R* = r at a wall and
//    |F_n| = m g at rest, so dv/dt = -mu_r g / 1.4 = -0.700714 m/s^2 for mu_r = 0.1 (mu = 0.4 is
//    enough: the friction needed is mu_r m g / 1.4 = 0.071 m g).
#include "contact_setup.hpp"

#include <catch2/catch.hpp>

using namespace dem_test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

// History = tangential spring + rolling history + a touch stamp; None and Cdt add nothing.
static_assert(sizeof(Engine<contact::HertzMindlin, rolling::None>::History) == sizeof(V3) + sizeof(std::int64_t),
              "rolling::None must add no history storage");
static_assert(sizeof(Engine<contact::HertzMindlin, rolling::Cdt>::History) == sizeof(V3) + sizeof(std::int64_t),
              "rolling::Cdt keeps no history");
static_assert(sizeof(Engine<contact::HertzMindlin, rolling::Epsd>::History) ==
              2 * sizeof(V3) + sizeof(std::int64_t));
static_assert(!rolling::None::enabled && rolling::Cdt::enabled && rolling::Epsd::enabled);

namespace {
template <class Rolling>
Engine<contact::HertzMindlin, Rolling> resting_sphere(const Interaction& pw, double dt = 1e-6) {
  EngineParams p = params(dt);
  p.gravity = cfddem::default_gravity();  // (0, -9.81, 0) m/s^2
  MaterialTable mt({glass, wall_mat}, Interaction{0.69, 0.4, 0.0, 0.0});
  mt.set_interaction(0, 1, pw);
  Engine<contact::HertzMindlin, Rolling> eng(box_scene(), mt, p, {});
  const double y_pw = effective_youngs_modulus(glass, wall_mat);
  const double d0 = std::pow(mass * 9.81 / (4.0 / 3.0 * y_pw * std::sqrt(r)), 2.0 / 3.0);
  eng.add_particle(0, r, Vec3(0, -0.01 + r - d0, 0));
  eng.step(3000);
  return eng;
}
}  // namespace

TEST_CASE("CDT on a wall: the sphere slides, dv/dt = -mu g, d(omega r)/dt = (mu_r - mu) g / 0.4", "[dem][rolling]") {
  auto eng = resting_sphere<rolling::Cdt>(Interaction{0.69, 0.4, 0.7, 0.0});
  eng.state().v.col(0) = Vec3(0.1, 0, 0);
  eng.state().omega.col(0) = Vec3(0, 0, -0.1 / r);
  eng.step(1000);  // let the contact settle into sliding
  const auto& P = eng.particles();
  const double v1 = P.v(0, 0), w1 = P.omega(2, 0) * r, t1 = eng.time();
  eng.step(5000);
  const double dt = eng.time() - t1;
  CHECK_THAT((P.v(0, 0) - v1) / dt, WithinRel(-3.924, 0.003));
  CHECK_THAT((P.omega(2, 0) * r - w1) / dt, WithinRel(7.3575, 0.003));
}

TEST_CASE("EPSD on a wall: saturated spring decelerates rolling at mu_r g / 1.4", "[dem][rolling]") {
  auto eng = resting_sphere<rolling::Epsd>(Interaction{0.69, 0.4, 0.1, 0.3});
  eng.state().v.col(0) = Vec3(0.1, 0, 0);
  eng.state().omega.col(0) = Vec3(0, 0, -0.1 / r);
  eng.step(2000);  // the spring saturates within k_r-limited time (M_max / (k_r omega) ~ 1e-5 s)
  const auto& P = eng.particles();
  const double v1 = P.v(0, 0), t1 = eng.time();
  eng.step(10000);
  const double dt = eng.time() - t1;
  CHECK_THAT((P.v(0, 0) - v1) / dt, WithinRel(-0.1 * 9.81 / 1.4, 0.01));
  // Still rolling without slip.
  CHECK_THAT(-P.omega(2, 0) * r, WithinRel(P.v(0, 0), 1e-3));
}

TEST_CASE("a small spin at rest: EPSD stops it, CDT keeps chattering", "[dem][rolling]") {
  auto epsd = resting_sphere<rolling::Epsd>(Interaction{0.69, 0.4, 0.3, 0.3});
  auto cdt = resting_sphere<rolling::Cdt>(Interaction{0.69, 0.4, 0.3, 0.0});
  epsd.state().omega.col(0) = Vec3(0, 0, 1e-2);
  cdt.state().omega.col(0) = Vec3(0, 0, 1e-2);
  double w_epsd = 0.0, w_cdt = 0.0;
  for (int k = 0; k < 20; ++k) {
    epsd.step(1000);
    cdt.step(1000);
    if (k >= 10) {
      w_epsd = std::max(w_epsd, epsd.particles().omega.col(0).norm());
      w_cdt = std::max(w_cdt, cdt.particles().omega.col(0).norm());
    }
  }
  CHECK(w_epsd < 1e-4);
  CHECK(w_cdt > 10.0 * w_epsd);  // CDT has no stick state (LIGGGHTS 3.8 on the same case: residual ~1e-3 rad/s)
  CHECK(epsd.particles().v.col(0).norm() < 1e-6);
}

// One-step CDT torque, lever R* for every contact (T_r = mu_r (k_n delta) R*, k_n delta = 4/3 Y* sqrt(R*
// delta) delta, the elastic force). Hand values for r = 0.7 mm, delta = 1 um, mu_r = 1, Y* = 3.3e8 Pa
// (a wall of the particle material, nu 0.23 on both sides):
//  - wall, R* = r: k_n delta = 4/3 3.3e8 sqrt(7e-10) 1e-6 = 1.1641306e-2 N, T_r = 8.148914e-6 N m
//    (LIGGGHTS 3.8 measured 8.14891e-6 with these parameters; the lever c_i = r - delta/2 gave 8.143093e-6);
//  - pair, R* = r/2: k_n delta = 4/3 3.3e8 sqrt(3.5e-10) 1e-6 = 8.231646e-3 N, T_r = 2.881076e-6 N m.
// The torque on i is -T_r along the spin (perpendicular to n here, so nothing is removed as twist).
// mu = 0 removes the tangential torque; dt = 1e-9 s keeps the overlap at 1 um over the step (the
// half kick moves the sphere by dt^2 F / (2 m) = 2e-15 m); e = 1 leaves k_n unreduced by the
// pair-implicit dashpot (for e < 1 the default law's k_n is divided by 1 + dt gamma_n / (2 m*)).
TEST_CASE("CDT torque after one step: lever R* at a wall (r_i) and between particles (R*)", "[dem][rolling]") {
  using HM = contact::HertzMindlin;
  const double delta = 1e-6, w = 10.0;
  for (const bool simd : {true, false}) {
    for (const HM::Params& cp : {HM::Params{}, HM::Params::liggghts()}) {
      CAPTURE(simd, cp.tensile);
      EngineParams p = params(1e-9);
      p.simd = simd;
      const Interaction in{cp.tensile ? 0.69 : 1.0, 0.0, 1.0, 0.0};
      Engine<contact::HertzMindlin, rolling::Cdt> wall(box_scene(), MaterialTable({glass, glass}, in), p, cp);
      wall.add_particle(0, r, Vec3(0, -0.01 + r - delta, 0), Vec3::Zero(), Vec3(0, 0, w));
      wall.step();
      CHECK_THAT(wall.particles().torque(2, 0), WithinRel(-8.148914e-6, 1e-6));
      CHECK_THAT(wall.particles().torque(0, 0), WithinAbs(0.0, 1e-20));
      Engine<contact::HertzMindlin, rolling::Cdt> pair(box_scene(), MaterialTable({glass, glass}, in), p, cp);
      pair.add_particle(0, r, Vec3(0, r - 0.5 * delta, 0), Vec3::Zero(), Vec3(0, 0, w));
      pair.add_particle(0, r, Vec3(0, -r + 0.5 * delta, 0));
      pair.step();
      CHECK_THAT(pair.particles().torque(2, 0), WithinRel(-2.881076e-6, 1e-6));
      CHECK_THAT(pair.particles().torque(2, 1), WithinRel(2.881076e-6, 1e-6));
    }
  }
}

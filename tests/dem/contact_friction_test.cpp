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
  p.gravity = cfddem::default_gravity();  // (0, -9.81, 0) m/s^2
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

// ---- Work of the tangential force in oblique impacts ----
// The Mindlin spring with a Coulomb cap is a spring in series with a slider: while the cap holds, the
// slider slips against F_t (it dissipates), and the spring can at most give back what it stored, which
// the cap bounds by (mu F_n)^2 / (2 k_t). Hence, with W(n) = sum over contact steps of F_t . v_t dt
// (v_t the contact-point slip velocity the kernel saw: the half-step velocities),
//  (1) W(n) <= 0 at every step n of an impact (the contact starts unloaded, so it cannot have
//      returned more than it took), and so over the whole impact;
//  (2) as long as the slip keeps its first direction, every capped step has F_t . v_t <= 0 (the
//      spring has stored nothing it could return along the slip).
// After the slip reverses (tangential recoil) a capped step may push along v_t: the spring releases
// its energy while the cap mu F_n shrinks faster than k_t (F_n ~ delta^1.5, k_t ~ delta^0.5), so the
// slider slips back (dissipating) while the spring still pushes the body along v_t; LIGGGHTS' own law
// does this (e.g. 60 of 159 capped steps of a wall impact at v_t/v_n = 0.5, dt = 1e-7 s). The old
// reset xi = -(F_t + gamma_t v_t)/k_t broke (1) and (2): at v_t/v_n >= 2 it pushed along the slip
// before any reversal and W(n) became positive (docs/dem.md).
namespace {
struct ImpactWork {
  int contact_steps = 0, capped = 0, capped_pushing_before_reversal = 0;
  double w_max = -INFINITY;  ///< largest running W(n) [J]
  double w_total = 0.0;      ///< W over the impact [J]
  double j_n = 0.0, j_t = 0.0;  ///< normal and tangential impulse [N s]
  double spin_max = -INFINITY;  ///< largest omega_z of particle 0 during contact [rad/s]
  double spin_end = 0.0;        ///< omega_z of particle 0 after separation [rad/s]
  double v_n_end = 0.0;         ///< rebound normal velocity of particle 0 [m/s]
};

/// Particle 0 hits the floor y = -0.01 (wall) or particle 1 (pair; equal and opposite velocities)
/// with normal speed v_n and tangential speed v_t along x, starting @p gap apart; no spin, no gravity.
ImpactWork oblique_impact(bool wall, double v_t, double v_n, double dt, const contact::HertzMindlin::Params& cp,
                          double gap = 1e-6) {
  EngineParams p = params(dt, v_n);
  if (dt <= 0.0) {  // the largest step the engine accepts for this set-up (max_dt_fraction 1)
    p.dt = 1e-9;
    Engine<> probe(box_scene(), table(Interaction{0.69, 0.4, 0.0, 0.0}), p, cp);
    probe.add_particle(0, r, Vec3::Zero());
    p.dt = probe.limits().smallest;
  }
  Engine<> eng(box_scene(), table(Interaction{0.69, 0.4, 0.0, 0.0}), p, cp);
  if (wall) {
    eng.add_particle(0, r, Vec3(0, -0.01 + r + gap, 0), Vec3(v_t, -v_n, 0));
  } else {
    eng.add_particle(0, r, Vec3(0, r + 0.5 * gap, 0), Vec3(0.5 * v_t, -0.5 * v_n, 0));
    eng.add_particle(0, r, Vec3(0, -r - 0.5 * gap, 0), Vec3(-0.5 * v_t, 0.5 * v_n, 0));
  }
  const auto& P = eng.particles();
  const double h = p.dt;
  auto half = [&](Index i) {  // the half-step velocities the force was evaluated with
    return std::pair<V3, V3>{V3(P.v.col(i)) - (0.5 * h / P.mass[i]) * V3(P.force.col(i)),
                             V3(P.omega.col(i)) - (0.5 * h / P.inertia[i]) * V3(P.torque.col(i))};
  };
  ImpactWork w;
  V3 slip0{};
  bool reversed = false, started = false;
  for (int n = 0; n < 1000000; ++n) {
    eng.step();
    const V3 f(P.force.col(0));
    if (norm2(f) == 0.0) {
      if (started) break;
      continue;
    }
    started = true;
    ++w.contact_steps;
    V3 nrm, v_rel, omega_sum;
    const auto [vi, wi] = half(0);
    if (wall) {
      nrm = V3(0, 1, 0);
      const double delta = r - (P.x(1, 0) + 0.01);
      v_rel = vi;
      omega_sum = (r - 0.5 * delta) * wi;
    } else {
      const V3 d = V3(P.x.col(0)) - V3(P.x.col(1));
      const double dist = std::sqrt(norm2(d));
      nrm = (1.0 / dist) * d;
      const auto [vj, wj] = half(1);
      v_rel = vi - vj;
      omega_sum = (r - 0.5 * (2.0 * r - dist)) * (wi + wj);
    }
    const double f_n = dot(f, nrm);
    const V3 f_t = f - f_n * nrm;
    const V3 slip = v_rel - dot(v_rel, nrm) * nrm + cross(nrm, omega_sum);
    if (w.contact_steps == 1) slip0 = slip;
    if (dot(slip, slip0) < 0.0) reversed = true;
    const double power = dot(f_t, slip);
    w.w_total += power * h;
    w.w_max = std::max(w.w_max, w.w_total);
    w.j_n += f_n * h;
    w.j_t += std::sqrt(norm2(f_t)) * h;
    const bool capped = std::sqrt(norm2(f_t)) >= 0.4 * std::abs(f_n) * (1.0 - 1e-9);
    if (capped) {
      ++w.capped;
      if (!reversed && power > 0.0) ++w.capped_pushing_before_reversal;
    }
    w.spin_max = std::max(w.spin_max, P.omega(2, 0));
  }
  w.spin_end = P.omega(2, 0);
  w.v_n_end = P.v(1, 0);
  return w;
}
}  // namespace

TEST_CASE("oblique impacts: the tangential force never returns more work than it took", "[dem][contact][friction]") {
  using HM = contact::HertzMindlin;
  for (const bool wall : {true, false}) {
    for (const HM::Params& cp : {HM::Params{}, HM::Params::liggghts()}) {
      for (const double dt : {1e-7, 1e-6, 0.0}) {  // 0: the largest accepted step (the Rayleigh time here)
        for (const double ratio : {0.1, 0.3, 1.0, 3.0, 10.0}) {
          const double v_n = 0.3;
          CAPTURE(wall, cp.tensile, dt, ratio);
          const ImpactWork w = oblique_impact(wall, ratio * v_n, v_n, dt, cp);
          CHECK(w.contact_steps >= 4);
          CHECK(w.capped_pushing_before_reversal == 0);
          CHECK(w.w_max <= 1e-9 * std::abs(w.w_total));
          CHECK(w.w_total < 0.0);
          if (ratio >= 3.0) CHECK(w.capped == w.contact_steps);  // gross sliding throughout (see below)
        }
      }
    }
  }
}

// The audit's impact (sphere on the wall, v_t = 0.78 m/s, v_n = 0.26 m/s, 20 um gap, e = 0.69,
// mu = 0.4, Y*pw = 3.45313e8 Pa, dt = 1e-7 s). Rigid-body theory (Maw, Barber and Fawcett 1976; Brach
// 1991): the slip changes by mu J_n (1/m + r^2/I) = 3.5 mu (1 + e) v_n = 0.615 m/s < 0.78 m/s, so the
// sphere slides throughout and leaves with omega_z = -mu J_n r / I = -2.5 mu (1 + e) v_n / r =
// -627.71 rad/s (J_n = m (1 + e) v_n; the engine's torque lever c_i = r - delta/2 is 0.2 % shorter at
// this overlap). LIGGGHTS 3.8 measured -660.6 rad/s (docs/dem.md): its cap is mu |F_n| with the tensile
// end included, so friction keeps acting while the contact pulls (tangential impulse 1.054 mu J_n).
// The old reset gave +10.2 rad/s during contact and -594.8 at the end.
TEST_CASE("the audit's oblique wall impact: spin keeps its sign, rebound spin as theory and LIGGGHTS", "[dem][contact][friction]") {
  using HM = contact::HertzMindlin;
  const ImpactWork d = oblique_impact(true, 0.78, 0.26, 1e-7, HM::Params{}, 2e-5);
  CHECK(d.spin_max < 0.0);
  CHECK_THAT(d.v_n_end / 0.26, WithinAbs(0.69, 0.002));
  CHECK_THAT(d.spin_end, WithinRel(-627.71, 0.005));
  CHECK_THAT(d.j_t / (0.4 * d.j_n), WithinRel(1.0, 1e-6));  // |F_t| = mu F_n at every step
  const ImpactWork l = oblique_impact(true, 0.78, 0.26, 1e-7, HM::Params::liggghts(), 2e-5);
  CHECK(l.spin_max < 0.0);
  CHECK_THAT(l.spin_end, WithinRel(-660.6, 1e-4));
}

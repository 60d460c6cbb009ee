// SPDX-License-Identifier: MIT
// Head-on impacts through dem::Engine: restitution and contact duration.
// References:
//  - The damped Hertz law returns the requested e exactly as dt -> 0 (the LIGGGHTS
//    anchor's checks: fine RK4 of the law gives e_out = e_in to 2e-7 for e = 0.1 .. 0.9; cfddem's
//    clipped variant is calibrated to do the same, checked here at fine dt). So the reference is the
//    input e.
//  - Undamped Hertz contact time t_c = 2.8683 (m*^2 / (R* Y*^2 v))^(1/5) (Johnson 11.2): 36.318 us for
//    two spheres at v = 0.26 m/s (m* = 1.79594e-6 kg, R* = 0.35 mm, Y* = 3.3e8 Pa); sphere on the
//    anchor wall: m* = m, R* = r, Y*pw = 1/((1-0.23^2)/Y + (1-0.37^2)/Y) = 3.45313e8 Pa.
//  - Time steps as fractions of the damped contact time from integrate_hertz_collision.
#include "contact_setup.hpp"

#include <catch2/catch.hpp>

using namespace dem_test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
struct Impact {
  double e = NAN;
  double duration = NAN;
};

/// Overlap-based contact time: first step with overlap to first step without (interpolated).
template <class Eng, class Overlap, class Speed>
Impact run_impact(Eng& eng, Overlap overlap, Speed speed_out, double v_in, double t_end) {
  double prev = overlap(), t_on = NAN, t_off = NAN;
  const double dt = eng.dt();
  while (eng.time() < t_end) {
    eng.step();
    const double d = overlap(), t = eng.time();
    if (prev <= 0.0 && d > 0.0 && std::isnan(t_on)) t_on = t - dt * d / (d - prev);
    if (prev > 0.0 && d <= 0.0 && std::isnan(t_off)) t_off = t - dt * d / (d - prev);
    prev = d;
  }
  return {speed_out() / v_in, t_off - t_on};
}

/// The anchor's set-up (20 um gap); @p extra_gap shifts where the first touch falls within a step.
Impact two_spheres(double e, double dt, contact::HertzMindlin::Params cp = {}, double extra_gap = 0.0) {
  Engine<> eng(box_scene(), table(Interaction{e, 0.0, 0.0, 0.0}), params(dt), cp);
  eng.add_particle(0, r, Vec3(-0.71e-3 - 0.5 * extra_gap, 0, 0), Vec3(0.13, 0, 0));
  eng.add_particle(0, r, Vec3(0.71e-3 + 0.5 * extra_gap, 0, 0), Vec3(-0.13, 0, 0));
  const auto& P = eng.particles();
  return run_impact(
      eng, [&] { return 2 * r - (P.x.col(1) - P.x.col(0)).norm(); }, [&] { return P.v(0, 1) - P.v(0, 0); }, 0.26,
      2.5e-4);
}

double damped_tc_pp(double e) { return integrate_hertz_collision(0.5 * mass, 0.5 * r, 3.3e8, e, 0.26).duration; }
const double y_pw = effective_youngs_modulus(glass, wall_mat);
double damped_tc_pw(double e) { return integrate_hertz_collision(mass, r, y_pw, e, 0.26).duration; }
}  // namespace

TEST_CASE("two-sphere head-on restitution within 1 % at dt = t_c/50", "[dem][contact]") {
  for (double e : {0.69, 0.9}) {
    CAPTURE(e);
    CHECK_THAT(two_spheres(e, damped_tc_pp(e) / 50).e, WithinRel(e, 0.01));
    CHECK_THAT(two_spheres(e, damped_tc_pp(e) / 100).e, WithinRel(e, 0.01));
    // LIGGGHTS treatment too (its own anchor: 0.688322 at dt = 1e-6 for e = 0.69).
    CHECK_THAT(two_spheres(e, damped_tc_pp(e) / 50, contact::HertzMindlin::Params::liggghts()).e, WithinRel(e, 0.01));
  }
  // Fine dt: the calibrated clipped law returns the input e (reference: input e, see header).
  CHECK_THAT(two_spheres(0.3, 2e-8).e, WithinRel(0.3, 2e-3));
}

TEST_CASE("LIGGGHTS treatment reproduces the anchor's measured restitution", "[dem][contact]") {
  // LIGGGHTS 3.8.0 on the same set-up (docs/dem.md, "e versus dt"): e = 0.0501 -> 0.043633 at dt = 1e-6 and
  // 0.023869 at dt = 4.3e-6; e = 0.69 -> 0.677859 at dt = 4.3e-6.
  const auto lig = contact::HertzMindlin::Params::liggghts();
  CHECK_THAT(two_spheres(0.0501, 1e-6, lig).e, WithinRel(0.043633, 0.01));
  CHECK_THAT(two_spheres(0.0501, 4.3e-6, lig).e, WithinRel(0.023869, 0.01));
  CHECK_THAT(two_spheres(0.69, 4.3e-6, lig).e, WithinRel(0.677859, 0.002));
}

TEST_CASE("e = 0.05 at dt = t_c/50: tensile + pair-implicit within 5 % at every phase", "[dem][contact]") {
  // What was achieved (bench/dem/restitution_vs_dt, 10 first-touch phases): at t_c/50 the tensile
  // law with the pair-implicit dashpot stays within -1.5 .. +3.3 %, the default (clipped,
  // calibrated, pair-implicit) within -5.5 .. +7.9 %, LIGGGHTS' treatment -16 .. -13 %.
  const double tc = damped_tc_pp(0.05);  // 64.59 us
  const double dt = tc / 50;
  const contact::HertzMindlin::Params tens_pi{true, contact::NormalDamping::pair_implicit, false};
  for (int k = 0; k < 10; ++k) {
    CAPTURE(k);
    const double g = 0.26 * dt * k / 10.0;
    CHECK_THAT(two_spheres(0.05, dt, tens_pi, g).e, WithinRel(0.05, 0.05));
    CHECK_THAT(two_spheres(0.05, dt, {}, g).e, WithinRel(0.05, 0.08));
    CHECK(two_spheres(0.05, dt, contact::HertzMindlin::Params::liggghts(), g).e < 0.05 * 0.9);
  }
  // The anchor's own phase (20 um gap): the default is within 5 % there too.
  CHECK_THAT(two_spheres(0.05, dt).e, WithinRel(0.05, 0.05));
  // At t_c/15 (the study's dt) the tensile + pair-implicit treatment keeps 5 % at this phase (it
  // spans -5 .. +12 % over phases), where LIGGGHTS loses 52 %.
  CHECK_THAT(two_spheres(0.05, tc / 15, tens_pi).e, WithinRel(0.05, 0.05));
}

TEST_CASE("contact duration within 2 % of Hertz for e -> 1", "[dem][contact]") {
  const double tc = hertz_contact_time(0.5 * mass, 0.5 * r, 3.3e8, 0.26);  // 36.318 us
  CHECK_THAT(tc, WithinRel(36.318e-6, 2e-4));
  const Impact a = two_spheres(1.0, tc / 50);
  CHECK_THAT(a.duration, WithinRel(tc, 0.02));
  CHECK_THAT(a.e, WithinRel(1.0, 0.01));
  const Impact b = two_spheres(0.999, tc / 50);
  CHECK_THAT(b.duration, WithinRel(tc, 0.02));
}

namespace {
/// Sphere falling (no gravity, v = 0.26 m/s) onto the floor plane y = -h, or onto the +y face of a
/// solid box's edge (sphere coming in along the diagonal of the edge).
Impact sphere_on_plane(double e, double dt) {
  Engine<> eng(box_scene(), table(Interaction{e, 0.0, 0.0, 0.0}), params(dt), {});
  eng.add_particle(0, r, Vec3(0, -0.01 + r + 10e-6, 0), Vec3(0, -0.26, 0));
  const auto& P = eng.particles();
  return run_impact(
      eng, [&] { return r - (P.x(1, 0) + 0.01); }, [&] { return P.v(1, 0); }, 0.26, 2.5e-4);
}
Impact sphere_on_edge(double e, double dt) {
  geometry::Scene s = box_scene();
  s.solids.push_back(geometry::Box{Vec3(-0.005, -0.01, -0.005), Vec3(0.0, 0.0, 0.005)});  // edge along z at x = 0, y = 0
  Engine<> eng(s, table(Interaction{e, 0.0, 0.0, 0.0}), params(dt), {});
  const Vec3 dir = Vec3(1, 1, 0).normalized();
  eng.add_particle(0, r, (r + 10e-6) * dir, -0.26 * dir);
  const auto& P = eng.particles();
  return run_impact(
      eng, [&] { return r - Vec3(P.x(0, 0), P.x(1, 0), 0).norm(); },
      [&] { return Vec3(P.v.col(0)).dot(dir); }, 0.26, 2.5e-4);
}
}  // namespace

TEST_CASE("sphere-wall and sphere-box-edge impacts", "[dem][contact][walls]") {
  for (double e : {0.69, 0.9}) {
    CAPTURE(e);
    const double dt = damped_tc_pw(e) / 50;
    CHECK_THAT(sphere_on_plane(e, dt).e, WithinRel(e, 0.01));
    CHECK_THAT(sphere_on_edge(e, dt).e, WithinRel(e, 0.01));
  }
  const double tc = hertz_contact_time(mass, r, y_pw, 0.26);
  CHECK_THAT(y_pw, WithinRel(3.45313e8, 1e-5));
  const Impact p = sphere_on_plane(1.0, tc / 50), q = sphere_on_edge(1.0, tc / 50);
  CHECK_THAT(p.duration, WithinRel(tc, 0.02));
  CHECK_THAT(q.duration, WithinRel(tc, 0.02));
  CHECK_THAT(p.e, WithinRel(1.0, 0.01));
  CHECK_THAT(q.e, WithinRel(1.0, 0.01));
}

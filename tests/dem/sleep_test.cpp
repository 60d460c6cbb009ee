// SPDX-License-Identifier: MIT
// Resting beads (dem/sleep.hpp, EngineParams::sleep): a bed at rest falls asleep and stays where it
// is; the contacts it holds keep their tangential history (so the bed is still in equilibrium when
// it wakes); a moving neighbour, a changed fluid force and a velocity set from outside wake beads;
// with sleep on and no bead resting the engine computes bitwise what it computes with sleep off
// (both contact loops); bad settings are refused.
//
// The bed: 300 spheres (d = 1.4 mm, soft: E* = 3.3e7 Pa so that dt = 1e-5 s is 0.41 of the Rayleigh
// time, as in bed_settle_test) poured into an 8.4 mm square column under gravity tilted 20 degrees
// from the column axis, so that friction (mu 0.5) carries a shear load in the contacts: with the
// tangential springs reset, the contacts would lose that load and the beads would not be in balance.
#include <cfddem/dem/engine.hpp>
#include <cfddem/dem/insert/random_insertion.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace cfddem;
using namespace cfddem::dem;

namespace {

constexpr double r = 0.7e-3, side = 0.0084;
const double tilt = 20.0 * 3.14159265358979323846 / 180.0;

using Eng = Engine<contact::HertzMindlin, rolling::None>;

EngineParams bed_params(double sleep_speed, bool simd = true) {
  EngineParams ep;
  ep.dt = 1e-5;
  ep.gravity = Vec3(9.81 * std::sin(tilt), -9.81 * std::cos(tilt), 0.0);
  ep.skin = 0.5 * r;
  ep.expected_impact_speed = 1.0;
  ep.max_dt_fraction = 0.5;
  ep.wall_type = 1;
  ep.simd = simd;
  ep.sleep.speed = sleep_speed;
  ep.sleep.check_every = 500;
  return ep;
}

Eng make_bed(const EngineParams& ep, int count = 300) {
  geometry::Scene scene;
  scene.domain = geometry::Box{Vec3(0, 0, 0), Vec3(side, 0.05, side)};
  const double y_eff = 3.3e7;
  const Material glass{2500.0, youngs_modulus_for_self_effective(y_eff, 0.23), 0.23};
  MaterialTable mats({glass, glass}, Interaction{0.5, 0.5, 0.0, 0.0});
  Eng e(scene, mats, ep);
  Inserter ins(scene);
  InsertParams ip;
  ip.region = geometry::Box{Vec3(0, 0, 0), Vec3(side, 0.035, side)};
  ip.count = count;
  ip.radius = r;
  ip.type = 0;
  ip.seed = 77;
  ip.clearance = 0.01 * r;
  REQUIRE(ins.insert(e, ip) == count);
  return e;
}

double weight(const Eng& e, Index i) { return e.particles().mass[i] * e.params().gravity.norm(); }

/// The q-quantile of |F_i| / (m_i g) over the beads.
double force_quantile(const Eng& e, double q) {
  std::vector<double> f;
  for (Index i = 0; i < e.particle_count(); ++i) f.push_back(e.particles().force.col(i).norm() / weight(e, i));
  std::sort(f.begin(), f.end());
  return f[static_cast<std::size_t>(q * static_cast<double>(f.size() - 1))];
}

struct OneThread {
#ifdef _OPENMP
  int saved = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(saved); }
#endif
};

}  // namespace

TEST_CASE("with sleep on and no bead resting the engine computes bitwise what it computes with sleep off",
          "[dem][sleep]") {
  OneThread one;
  for (const bool simd : {true, false}) {
    // The pour's first 0.03 s: every bead falls (speeds above 1e-4 m/s from the first sweep on).
    Eng off = make_bed(bed_params(0.0, simd));
    Eng on = make_bed(bed_params(1e-4, simd));
    for (int k = 0; k < 6; ++k) {
      off.step(500);
      on.step(500);
    }
    INFO("simd " << simd);
    REQUIRE(on.sleep_counts().slept == 0);  // else the comparison below would test nothing
    CHECK(off.sleep_counts().asleep == 0);
    CHECK((on.positions().array() == off.positions().array()).all());
    CHECK((on.velocities().array() == off.velocities().array()).all());
    CHECK((on.angular_velocities().array() == off.angular_velocities().array()).all());
  }
}

TEST_CASE("a bed at rest falls asleep, stays put, and keeps the shear load of its contacts", "[dem][sleep]") {
  OneThread one;
  Eng e = make_bed(bed_params(1e-3));
  // Pour and settle: 0.4 s (the fall from 3.5 cm takes 0.085 s).
  e.step(40000);
  const SleepCounts c = e.sleep_counts();
  INFO("asleep " << c.asleep << " of " << e.particle_count() << ", slept " << c.slept << ", woken by contact "
                 << c.woken_contact);
  REQUIRE(c.asleep >= 0.8 * e.particle_count());

  // Resting beads do not move, however long it runs (nothing wakes them here).
  const Vec3Field x0 = e.positions();
  std::vector<std::uint8_t> was = e.particles().asleep;
  e.step(5000);
  Index still = 0, resting = 0;
  for (Index i = 0; i < e.particle_count(); ++i) {
    if (!was[static_cast<std::size_t>(i)] || !e.particles().asleep[static_cast<std::size_t>(i)]) continue;
    ++resting;
    still += (e.positions().col(i).array() == x0.col(i).array()).all() ? 1 : 0;
  }
  CHECK(resting > 0);
  CHECK(still == resting);

  // Wake every bead (a velocity set from outside) and evaluate once: the contacts held while asleep
  // continue with their springs, so the bed is nearly in balance. The shear load per bead is about
  // m g sin(20 deg) = 0.34 m g; with the springs reset at the wake the contacts carry none of it by
  // friction in the first evaluation (measured with the stamp renewal removed: median 1.16, 90th
  // percentile 2.9 weights). What remains with the springs kept is the approximation itself: a
  // resting bead is not moved by neighbours slower than the wake speed (0.1 of the sleep speed by
  // default), so a slow neighbour's push stays unbalanced (measured: median 0.014, 90th percentile
  // 0.11 weights; 0.003 and 0.013 with the wake speed at 2e-5 m/s).
  const SleepCounts before = e.sleep_counts();
  for (Index i = 0; i < e.particle_count(); ++i)
    if (e.particles().asleep[static_cast<std::size_t>(i)]) e.state().v(0, i) = 1e-12;
  e.step(1);
  const SleepCounts after = e.sleep_counts();
  CHECK(after.woken_moved - before.woken_moved == before.asleep);
  CHECK(after.asleep == 0);
  const double f50 = force_quantile(e, 0.5), f90 = force_quantile(e, 0.9);
  INFO("net force / weight after the wake: median " << f50 << ", 90th percentile " << f90);
  CHECK(f50 < 0.05);
  CHECK(f90 < 0.3);
}

TEST_CASE("a moving neighbour, a changed fluid force and a set velocity wake resting beads", "[dem][sleep]") {
  OneThread one;
  Eng e = make_bed(bed_params(1e-3));
  e.step(40000);
  REQUIRE(e.sleep_counts().asleep >= 0.8 * e.particle_count());

  SECTION("a bead dropped on the bed wakes the beads it strikes and does not pass through them") {
    double top = 0.0;
    for (Index i = 0; i < e.particle_count(); ++i) top = std::max(top, e.positions()(1, i));  // (highest centre)
    const SleepCounts before = e.sleep_counts();
    const std::int64_t id = e.add_particle(0, r, Vec3(0.5 * side, top + 6 * r, 0.5 * side), Vec3(0, -0.3, 0));
    e.step(3000);
    const SleepCounts after = e.sleep_counts();
    CHECK(after.woken_contact > before.woken_contact);
    const Index k = e.particles().index_of(id);
    REQUIRE(k >= 0);
    // It lies on the surface (no bead above it within a radius across the fall line) and overlaps
    // none by more than 1 % of d (the impact at 0.3 m/s compresses a Hertz contact by about 0.2 %).
    const Vec3 down = e.params().gravity.normalized();
    const Vec3 xk = e.positions().col(k);
    Index above = 0;
    double deepest = 0.0;
    for (Index i = 0; i < e.particle_count(); ++i) {
      if (i == k) continue;
      const Vec3 d = e.positions().col(i) - xk;
      const double along = -d.dot(down);
      if (along > 0.0 && (d + along * down).norm() < r) ++above;
      deepest = std::max(deepest, 2 * r - d.norm());
    }
    CHECK(above == 0);
    CHECK(deepest < 0.01 * 2 * r);
  }

  SECTION("the fluid force at rest changed by more than wake_force weights wakes the bead, less does not") {
    // Find two resting beads; the engine reads the coupling arrays once the coupler has asked for them.
    std::vector<Index> rest;
    for (Index i = 0; i < e.particle_count() && rest.size() < 2; ++i)
      if (e.particles().asleep[static_cast<std::size_t>(i)]) rest.push_back(i);
    REQUIRE(rest.size() == 2);
    Vec3Field& fc = e.coupling_force();
    fc.col(rest[0]) = Vec3(0, 0, 0.02 * weight(e, rest[0]));   // 2 % of its weight: above 1 %
    fc.col(rest[1]) = Vec3(0, 0, 0.005 * weight(e, rest[1]));  // 0.5 %: below
    const std::int64_t id0 = e.particles().id[static_cast<std::size_t>(rest[0])];
    const std::int64_t id1 = e.particles().id[static_cast<std::size_t>(rest[1])];
    const SleepCounts before = e.sleep_counts();
    e.step(1);
    CHECK(e.sleep_counts().woken_fluid - before.woken_fluid == 1);
    CHECK(e.particles().asleep[static_cast<std::size_t>(e.particles().index_of(id0))] == 0);
    CHECK(e.particles().asleep[static_cast<std::size_t>(e.particles().index_of(id1))] == 1);
  }
}

TEST_CASE("bad sleep settings are refused with the field named", "[dem][sleep]") {
  auto refused = [](auto set, const char* what) {
    EngineParams ep;
    set(ep.sleep);
    CHECK_THROWS_WITH(ep.validate(), Catch::Contains(what));
  };
  refused([](SleepParams& s) { s.speed = -1.0; }, "speed");
  refused([](SleepParams& s) { s.speed = 1e-3, s.displacement = 0.0; }, "displacement");
  refused([](SleepParams& s) { s.speed = 1e-3, s.wake_force = 0.0; }, "wake_force");
  refused([](SleepParams& s) { s.speed = 1e-3, s.check_every = 0; }, "check_every");
  refused([](SleepParams& s) { s.speed = NAN; }, "speed");
}

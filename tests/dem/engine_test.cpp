// SPDX-License-Identifier: MIT
// Engine: input validation, time-step limits, reproducibility, removal and outlet deletion.
// Limits reference (docs/dem.md "Time-step limits", anchor spheres): Rayleigh time 7.546e-6 s; undamped
// Hertz time 36.318 us at v = 0.26 m/s (pp: m* = m/2, R* = r/2 is the shortest pair here); damped
// contact time 37.911 us for e = 0.69 (fine RK4 of the law); damping limit of the default
// (pair-implicit) dashpot 2 t_c / 4.030246 = 18.0227 us.
#include "contact_setup.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace dem_test;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

TEST_CASE("bad input is rejected with a message naming the value", "[dem][engine]") {
  const Interaction in{0.69, 0.4, 0.0, 0.0};
  REQUIRE_THROWS_WITH(MaterialTable({Material{-2500.0, y_glass, 0.23}}, in), Contains("density = -2500 kg/m^3"));
  REQUIRE_THROWS_WITH(MaterialTable({Material{2500.0, 0.0, 0.23}}, in), Contains("youngs_modulus = 0 Pa"));
  REQUIRE_THROWS_WITH(MaterialTable({Material{2500.0, y_glass, 0.5}}, in), Contains("poisson_ratio = 0.5"));
  REQUIRE_THROWS_WITH(MaterialTable({Material{2500.0, y_glass, -1.0}}, in), Contains("poisson_ratio = -1"));
  REQUIRE_THROWS_WITH(MaterialTable({glass}, Interaction{0.0, 0.4, 0, 0}), Contains("restitution = 0 out of range (0, 1]"));
  REQUIRE_THROWS_WITH(MaterialTable({glass}, Interaction{1.2, 0.4, 0, 0}), Contains("restitution = 1.2"));
  REQUIRE_THROWS_WITH(MaterialTable({glass}, Interaction{0.5, -0.1, 0, 0}), Contains("friction = -0.1"));
  REQUIRE_THROWS_WITH(MaterialTable({glass}, Interaction{0.5, 0.1, -1, 0}), Contains("rolling_friction = -1"));
  MaterialTable mt = table(in);
  REQUIRE_THROWS_WITH(mt.set_interaction(0, 1, Interaction{0.5, -2.0, 0, 0}), Contains("friction = -2"));

  Engine<> eng(box_scene(), table(in), params(1e-7));
  REQUIRE_THROWS_WITH(eng.add_particle(0, 0.0, Vec3::Zero()), Contains("radius = 0 m"));
  REQUIRE_THROWS_WITH(eng.add_particle(0, -1e-3, Vec3::Zero()), Contains("radius = -0.001 m"));
  REQUIRE_THROWS_WITH(eng.add_particle(5, 1e-3, Vec3::Zero()), Contains("type = 5"));
  EngineParams bad = params(1e-7);
  bad.skin = 0.0;
  REQUIRE_THROWS_WITH((Engine<>(box_scene(), table(in), bad)), Contains("skin = 0 m"));
  bad = params(-1e-7);
  REQUIRE_THROWS_WITH((Engine<>(box_scene(), table(in), bad)), Contains("dt = -1e-07 s"));
  bad = params(1e-7);
  bad.wall_type = 3;
  REQUIRE_THROWS_WITH((Engine<>(box_scene(), table(in), bad)), Contains("wall_type"));
}

TEST_CASE("time-step limits and refusal of a too large dt", "[dem][engine]") {
  const Interaction in{0.69, 0.4, 0.0, 0.0};
  EngineParams p = params(4.3e-6);
  p.max_dt_fraction = 0.6;
  Engine<> eng(box_scene(), table(in), p);
  eng.add_particle(0, r, Vec3::Zero());
  const TimeStepLimits L = eng.limits();
  CHECK_THAT(L.rayleigh, WithinRel(7.54598e-6, 1e-5));
  CHECK_THAT(L.hertz, WithinRel(36.318e-6, 2e-4));
  CHECK_THAT(L.collision, WithinRel(37.911e-6, 3e-4));
  CHECK_THAT(L.damping, WithinRel(18.0227e-6, 2e-4));
  CHECK(L.smallest == L.rayleigh);
  CHECK(L.smallest_name == "rayleigh");
  // 5e-6 s > 0.6 x 7.546e-6 s = 4.528e-6 s: refused, naming the limit and its value.
  EngineParams q = params(5e-6);
  q.max_dt_fraction = 0.6;
  Engine<> big(box_scene(), table(in), q);
  REQUIRE_THROWS_WITH(big.add_particle(0, r, Vec3::Zero()),
                      Contains("dt = 5e-06 s") && Contains("rayleigh time 7.54598e-06 s"));
  CHECK(big.particle_count() == 0);
  // A smaller particle tightens the limit: r = 0.35 mm halves the Rayleigh time (3.773e-6 s).
  REQUIRE_THROWS_WITH(eng.add_particle(0, 0.5 * r, Vec3(0.005, 0, 0)), Contains("rayleigh time 3.77299e-06 s"));
  // reference_radius checks at construction.
  q.reference_radius = r;
  REQUIRE_THROWS_WITH((Engine<>(box_scene(), table(in), q)), Contains("exceeds max_dt_fraction 0.6"));
}

namespace {
/// A few hundred particles falling into a box, deterministic initial state.
template <class E>
void fill(E& eng, int n) {
  std::mt19937_64 rng(42);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (int i = 0; i < n; ++i) {
    const int ix = i % 12, iy = (i / 12) % 12, iz = i / 144;
    const Vec3 x(-0.0085 + ix * 1.5e-3, -0.0085 + iz * 1.5e-3, -0.0085 + iy * 1.5e-3);
    eng.add_particle(0, r * (0.9 + 0.2 * u()), x, Vec3(u() - 0.5, u() - 0.5, u() - 0.5) * 0.2);
  }
}
}  // namespace

TEST_CASE("bitwise reproducible run to run on 2 threads", "[dem][engine]") {
#ifdef _OPENMP
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
#endif
  EngineParams p = params(1e-6);
  p.gravity = cfddem::default_gravity();  // (0, -9.81, 0) m/s^2
  p.reorder_every = 100;
  p.particles_per_thread = 100;  // thread 800 particles
  auto run = [&] {
    Engine<contact::HertzMindlin, rolling::Cdt> eng(box_scene(), table(Interaction{0.69, 0.4, 0.3, 0.0}), p);
    fill(eng, 800);
    eng.step(300);
    return eng;
  };
  const auto a = run();
  const auto b = run();
#ifdef _OPENMP
  omp_set_num_threads(saved);
#endif
  CHECK(a.rebuild_count() > 1);
  CHECK(a.reorder_count() > 1);  // the runs include cell-order sorts after the first build's
  const auto &A = a.particles(), &B = b.particles();
  REQUIRE(A.size() == B.size());
  CHECK(A.id == B.id);
  CHECK((A.x.array() == B.x.array()).all());
  CHECK((A.v.array() == B.v.array()).all());
  CHECK((A.omega.array() == B.omega.array()).all());
  CHECK(a.contact_counts().particle_pairs > 0);
}

TEST_CASE("2 and 3 threads follow the 1-thread trajectory to round-off", "[dem][engine]") {
  // The threads split the contact rows; each sends the sums of neighbours beyond its rows to a buffer
  // that the owner of those particles adds. A contribution lost or added twice would change a
  // bead's velocity by about F dt / m = 1e-3 N x 1e-6 s / 2.9e-6 kg = 3e-4 m/s in one step; summing in
  // another order changes it by round-off (about 1e-17 m/s per contact), which 200 steps of a
  // settling pile amplify far less than to 1e-9 m/s. Each thread also checks its block for beads
  // past the outlet; every thread count must delete the same beads.
#ifndef _OPENMP
  WARN("built without OpenMP: nothing to compare");
#else
  const int saved = omp_get_max_threads();
  EngineParams p = params(1e-6);
  p.gravity = cfddem::default_gravity();
  p.reorder_every = 100;
  p.particles_per_thread = 100;
  geometry::Scene scene = box_scene();
  scene.faces[5] = geometry::FaceKind::outlet;  // +z: the threads' outlet checks decide the deletions
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    Engine<contact::HertzMindlin, rolling::Cdt> eng(scene, table(Interaction{0.69, 0.4, 0.3, 0.0}), p);
    // a simple cubic column standing on the floor (y = -0.01 m), spacing 0.9999 d: every bead
    // touches its lattice neighbours under its weight, and small random velocities make it jostle
    std::mt19937_64 rng(7);
    auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    const double a = 0.9999 * 2.0 * r;
    for (int i = 0; i < 800; ++i) {
      const int ix = i % 10, iz = (i / 10) % 10, iy = i / 100;
      eng.add_particle(0, r, Vec3(-0.007 + ix * a, -0.01 + r + iy * a, -0.007 + iz * a),
                       Vec3(u() - 0.5, u() - 0.5, u() - 0.5) * 0.01);
    }
    // and 36 beads flying out through the +z outlet (0.3 mm from it at 1 to 2 m/s: gone within 300 steps)
    for (int i = 0; i < 36; ++i)
      eng.add_particle(0, r, Vec3(-0.0085 + 2.9e-3 * (i % 6), -0.0085 + 2.9e-3 * (i / 6), 0.0097),
                       Vec3(0.0, 0.0, 1.0 + u()));
    eng.step(300);
    return eng;
  };
  const auto one = run(1);
  for (int threads : {2, 3}) {
    const auto many = run(threads);
    INFO(threads << " threads");
    const auto &A = one.particles(), &B = many.particles();
    CHECK(one.deleted_count() == 36);
    CHECK(many.deleted_count() == 36);
    REQUIRE(A.size() == B.size());
    CHECK(one.contact_counts().particle_pairs > 500);
    double dx = 0.0, dv = 0.0, dw = 0.0;
    for (Index i = 0; i < A.size(); ++i) {
      const Index k = B.index_of(A.id[static_cast<std::size_t>(i)]);
      REQUIRE(k >= 0);
      dx = std::max(dx, (A.x.col(i) - B.x.col(k)).norm());
      dv = std::max(dv, (A.v.col(i) - B.v.col(k)).norm());
      dw = std::max(dw, (A.omega.col(i) - B.omega.col(k)).norm());
    }
    INFO("largest differences: x " << dx << " m, v " << dv << " m/s, omega " << dw << " rad/s");
    CHECK(dx < 1e-12);
    CHECK(dv < 1e-9);
    CHECK(dw < 1e-5);
  }
  omp_set_num_threads(saved);
#endif
}

TEST_CASE("removal keeps ids valid; outlet faces delete and count", "[dem][engine]") {
  Engine<> eng(box_scene(), table(Interaction{0.69, 0.4, 0.0, 0.0}), params(1e-6));
  std::vector<std::int64_t> ids;
  for (int i = 0; i < 10; ++i) ids.push_back(eng.add_particle(0, r, Vec3(-0.008 + 1.6e-3 * i, 0, 0)));
  eng.step(5);
  eng.remove_particle(ids[3]);
  eng.remove_particle(ids[0]);
  const auto& P = eng.particles();
  CHECK(P.size() == 8);
  CHECK(P.index_of(ids[3]) == -1);
  CHECK(P.index_of(ids[0]) == -1);
  for (int i : {1, 2, 4, 5, 6, 7, 8, 9}) {
    const Index k = P.index_of(ids[static_cast<std::size_t>(i)]);
    REQUIRE(k >= 0);
    CHECK(P.id[static_cast<std::size_t>(k)] == ids[static_cast<std::size_t>(i)]);
    CHECK(P.x(0, k) == -0.008 + 1.6e-3 * i);
  }
  CHECK_THROWS_AS(eng.remove_particle(ids[3]), InvalidArgument);
  {  // batch insertion: one resize, consecutive ids, same time-step check
    Vec3Field xb(3, 2);
    xb << 0.002, 0.004, 0.005, 0.005, 0, 0;
    ScalarField rb = ScalarField::Constant(2, r);
    CHECK(eng.add_particles(0, rb, xb) == 10);
    CHECK(eng.particle_count() == 10);
    eng.remove_particle(10);
    eng.remove_particle(11);
  }
  const std::int64_t fresh = eng.add_particle(0, r, Vec3(0, 0.005, 0));
  CHECK(fresh == 12);  // never reused
  eng.step(5);

  // Outlet at +z: two particles moving out are deleted and counted, the others stay.
  geometry::Scene s = box_scene();
  s.faces[5] = geometry::FaceKind::outlet;
  Engine<> out(s, table(Interaction{0.69, 0.4, 0.0, 0.0}), params(1e-6));
  out.add_particle(0, r, Vec3(0, 0, 0.0099), Vec3(0, 0, 1.0));
  const std::int64_t stay = out.add_particle(0, r, Vec3(0, 0, 0), Vec3(0, 0, 0));
  out.add_particle(0, r, Vec3(0.003, 0, 0.0098), Vec3(0, 0, 0.5));
  out.step(2000);
  CHECK(out.deleted_count() == 2);
  CHECK(out.particle_count() == 1);
  CHECK(out.particles().index_of(stay) == 0);
  // The -z face is an ordinary wall: a particle moving there bounces.
  CHECK(out.delete_if([](const Vec3&, Index) { return true; }) == 1);
  CHECK(out.deleted_count() == 3);
}

TEST_CASE("coupling hooks: implicit drag with the current velocity, explicit force, added mass", "[dem][engine][integrate]") {
  Engine<> eng(box_scene(), table(Interaction{0.69, 0.4, 0.0, 0.0}), params(5e-6));
  eng.add_particle(0, r, Vec3::Zero());
  eng.add_particle(0, r, Vec3(0.005, 0, 0));
  // Particle 0: beta = m / tau with tau = 1 ms, u_f = 0.1 m/s: v(t) = u_f (1 - exp(-t/tau)).
  // The drag uses the half-step velocity, a first-order-accurate lag of dt/2: after 1 ms (200
  // steps, dt/tau = 0.005) v agrees with the exponential to ~1e-3 relative.
  const double tau = 1e-3;
  eng.coupling_beta()[0] = mass / tau;
  eng.coupling_fluid_velocity().col(0) = Vec3(0.1, 0, 0);
  // Particle 1: explicit force F = 1e-6 N and X = 0.5: v(t) = F t / (m (1 + X)).
  eng.coupling_force().col(1) = Vec3(0, 1e-6, 0);
  eng.added_mass_coefficient()[1] = 0.5;
  eng.step(200);
  const auto& P = eng.particles();
  CHECK_THAT(P.v(0, 0), WithinRel(0.1 * (1.0 - std::exp(-1.0)), 2e-3));
  CHECK_THAT(P.v(1, 1), WithinRel(1e-6 * 1e-3 / (mass * 1.5), 1e-9));
}

TEST_CASE("an uncoupled run skips the coupling arrays and gives the same bits as zero coupling", "[dem][engine][integrate]") {
  // Until a coupling hook is handed out the engine starts the force sums with m g alone; with the
  // hooks handed out but left zero it evaluates m g + 0 (0 - v) + 0 = m g: the same trajectory.
  EngineParams p = params(1e-6);
  p.gravity = cfddem::default_gravity();  // (0, -9.81, 0) m/s^2
  auto run = [&](bool hooks) {
    Engine<contact::HertzMindlin, rolling::Cdt> eng(box_scene(), table(Interaction{0.69, 0.4, 0.3, 0.0}), p);
    fill(eng, 300);
    if (hooks) {
      (void)eng.coupling_beta();
      (void)eng.coupling_force();
    }
    eng.step(200);
    return eng;
  };
  const auto a = run(false);
  const auto b = run(true);
  CHECK(a.contact_counts().particle_pairs > 0);
  CHECK((a.particles().x.array() == b.particles().x.array()).all());
  CHECK((a.particles().v.array() == b.particles().v.array()).all());
  CHECK((a.particles().omega.array() == b.particles().omega.array()).all());
}

TEST_CASE("free fall is exact under velocity Verlet", "[dem][integrate]") {
  EngineParams p = params(5e-6);
  p.gravity = cfddem::default_gravity();  // (0, -9.81, 0) m/s^2
  Engine<> eng(box_scene(0.1), table(Interaction{0.69, 0.4, 0.0, 0.0}), p);
  eng.add_particle(0, r, Vec3::Zero(), Vec3(0.1, 0, 0));
  eng.step(2000);  // t = 0.01 s: y = -g t^2 / 2 = -4.905e-4 m, v_y = -0.0981 m/s, x = 1e-3 m
  const auto& P = eng.particles();
  CHECK_THAT(P.x(1, 0), WithinRel(-4.905e-4, 1e-9));  // round-off of 2000 additions
  CHECK_THAT(P.v(1, 0), WithinRel(-0.0981, 1e-9));
  CHECK_THAT(P.x(0, 0), WithinRel(1e-3, 1e-9));
}

// SPDX-License-Identifier: MIT
// The AVX2 pair and wall kernels (contact/pair_lanes.hpp) against their scalar references on random
// contacts, and the engine's lane path against its scalar path. The oracle is pair_forces_scalar, which runs the
// engine's one-contact-at-a-time arithmetic (HertzMindlin::evaluate, Cdt::torque); the lanes perform
// the same IEEE operations in the same order, so the results must agree to round-off (in practice
// bitwise; the engine test checks bitwise equality of whole trajectories, which EngineParams::simd
// documents).
#include "contact_setup.hpp"

#include <cfddem/dem/contact/pair_lanes.hpp>

#include <catch2/catch.hpp>

#include <random>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace dem_test;

namespace {

struct Contacts {
  Vec3Field x, v, w;
  ScalarField r, m;
  std::vector<Index> i, j;
  std::vector<contact::PairCoefficients> coef;
  std::vector<const contact::PairCoefficients*> c;
  std::vector<V3> xi;
};

/// n pairs (2q, 2q+1) of random radii (0.5 to 0.9 mm), overlaps (1e-9 to 5e-6 m), normals,
/// velocities (up to 0.5 m/s), spins (up to 500 rad/s; every 7th pair has equal spins, so the CDT
/// zero-spin branch is taken) and springs (up to 1e-6 m), the magnitudes spread over decades so that
/// some contacts stick, some hit the Coulomb cap and (tensile laws) some pull,
/// with three coefficient sets assigned at random (the kernel's per-lane gather) or one for all.
Contacts make(std::size_t n, const contact::HertzMindlin& law, bool one_type, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  auto uv = [&](double s) -> Vec3 { return Vec3(u() - 0.5, u() - 0.5, u() - 0.5) * (2.0 * s); };
  Contacts k;
  const auto np = static_cast<Index>(2 * n);
  k.x.resize(3, np);
  k.v.resize(3, np);
  k.w.resize(3, np);
  k.r.resize(np);
  k.m.resize(np);
  for (std::size_t q = 0; q < n; ++q) {
    const auto a = static_cast<Index>(2 * q), b = a + 1;
    k.r[a] = 5e-4 + 4e-4 * u();
    k.r[b] = 5e-4 + 4e-4 * u();
    k.m[a] = 2500.0 * 4.0 / 3.0 * pi * k.r[a] * k.r[a] * k.r[a];
    k.m[b] = 2500.0 * 4.0 / 3.0 * pi * k.r[b] * k.r[b] * k.r[b];
    Vec3 nrm = uv(1.0);
    nrm.normalize();
    const double delta = 1e-9 + 5e-6 * u() * u();
    k.x.col(b) = uv(0.01);
    k.x.col(a) = k.x.col(b) + (k.r[a] + k.r[b] - delta) * nrm;
    const double sv = 0.5 * u() * u(), sw = 500.0 * u() * u();  // magnitudes over decades
    k.v.col(a) = uv(sv);
    k.v.col(b) = uv(sv);
    k.w.col(a) = uv(sw);
    k.w.col(b) = q % 7 == 3 ? Vec3(k.w.col(a)) : uv(sw);
    k.i.push_back(a);
    k.j.push_back(b);
    const Vec3 s = uv(1e-6 * u() * u() * u());
    k.xi.push_back(V3(s - s.dot(nrm) * nrm));
  }
  const Material m2{2500.0, 3.0 * y_glass, 0.3};
  k.coef = {law.coefficients(glass, glass, Interaction{0.69, 0.4, 1.0, 0.0}),
            law.coefficients(glass, m2, Interaction{0.5, 0.2, 0.3, 0.0}),
            law.coefficients(m2, m2, Interaction{0.9, 0.8, 0.05, 0.0})};
  for (std::size_t q = 0; q < n; ++q) k.c.push_back(&k.coef[one_type ? 0 : rng() % 3]);
  return k;
}

contact::PairBatch batch(const Contacts& k, std::vector<V3*>& ptr, std::vector<V3>& xi, double dt) {
  ptr.clear();
  for (auto& s : xi) ptr.push_back(&s);
  contact::PairBatch b;
  b.x = k.x.data();
  b.v = k.v.data();
  b.w = k.w.data();
  b.r = k.r.data();
  b.m = k.m.data();
  b.i = k.i.data();
  b.j = k.j.data();
  b.c = k.c.data();
  b.xi = ptr.data();
  b.n = k.i.size();
  b.dt = dt;
  return b;
}

/// Largest |a - b| / (|b| + scale) over the components.
/// (NaN or infinity in either gives infinity, so that a broken kernel cannot pass.)
double rel_diff(double a, double b, double scale) {
  if (!std::isfinite(a) || !std::isfinite(b)) return INFINITY;
  return std::abs(a - b) / (std::abs(b) + scale);
}

}  // namespace

TEST_CASE("AVX2 pair kernel matches the scalar kernel on random contacts", "[dem][contact][simd]") {
  if (!contact::avx2_available()) {
    WARN("no AVX2 on this CPU (or built with CFDDEM_NO_SIMD): the lane kernel is not used, nothing to compare");
    return;
  }
#if CFDDEM_PAIR_LANES_AVX2
  using HM = contact::HertzMindlin;
  const HM::Params variants[] = {HM::Params{}, HM::Params::liggghts(),
                                 HM::Params{false, contact::NormalDamping::half_step, true, false},
                                 HM::Params{true, contact::NormalDamping::pair_implicit, false, true}};
  const double dt = 4.3e-6;
  int vi = 0;
  for (const HM::Params& p : variants) {
    const HM law(p);
    for (const std::size_t n : {std::size_t{1}, std::size_t{3}, std::size_t{4}, std::size_t{6}, std::size_t{401}}) {
      for (const bool one_type : {true, false}) {
        CAPTURE(vi, n, one_type);
        const Contacts k = make(n, law, one_type, 1000 * vi + n + (one_type ? 7 : 0));
        const std::size_t stride = (n + 3) / 4 * 4;
        std::vector<double> out_s(contact::out_components * stride), out_v(contact::out_components * stride);
        std::vector<V3> xi_s = k.xi, xi_v = k.xi;
        std::vector<V3*> ps, pv;
        contact::pair_forces_scalar<true>(law, batch(k, ps, xi_s, dt), out_s.data(), stride);
        contact::pair_forces_avx2<true>(law, batch(k, pv, xi_v, dt), out_v.data(), stride);
        double worst = 0.0;
        int capped = 0, tensile = 0, still = 0;
        for (std::size_t q = 0; q < n; ++q) {
          for (int c = 0; c < contact::out_components; ++c) {
            const double scale = c < 3 ? 1e-12 : 1e-16;  // N, N m: far below any component's magnitude
            worst = std::max(worst, rel_diff(out_v[c * stride + q], out_s[c * stride + q], scale));
          }
          worst = std::max(worst, rel_diff(xi_v[q].x, xi_s[q].x, 1e-20));
          worst = std::max(worst, rel_diff(xi_v[q].y, xi_s[q].y, 1e-20));
          worst = std::max(worst, rel_diff(xi_v[q].z, xi_s[q].z, 1e-20));
          // Classify the contact from the reference result (independently of either kernel's
          // branches): F = f_n n + F_t with F_t tangential; capped when |F_t| = mu |f_n|.
          const Vec3 d = k.x.col(k.i[q]) - k.x.col(k.j[q]);
          const Vec3 nrm = d / d.norm();
          const Vec3 f(out_s[q], out_s[stride + q], out_s[2 * stride + q]);
          const double f_n = f.dot(nrm);
          const double ft = (f - f_n * nrm).norm();
          if (std::abs(ft - k.c[q]->mu * std::abs(f_n)) <= 1e-9 * (ft + 1e-30)) ++capped;
          if (f_n < 0.0) ++tensile;
          if (out_s[contact::out_rolling * stride + q] == 0.0 && out_s[(contact::out_rolling + 1) * stride + q] == 0.0)
            ++still;
        }
        CHECK(worst <= 1e-13);
        if (n == 401) {  // the random set exercises every branch of the law
          CHECK(capped > 40);
          CHECK(capped < 360);
          CHECK(tensile + capped < 401);
          CHECK(still >= 50);
          if (p.tensile) CHECK(tensile > 10);
          if (!p.tensile) CHECK(tensile == 0);
        }
      }
    }
    ++vi;
  }
#endif
}

TEST_CASE("AVX2 wall kernel matches the scalar wall kernel on random contacts", "[dem][contact][simd]") {
  if (!contact::avx2_available()) {
    WARN("no AVX2 on this CPU (or built with CFDDEM_NO_SIMD): the lane kernel is not used, nothing to compare");
    return;
  }
#if CFDDEM_PAIR_LANES_AVX2
  using HM = contact::HertzMindlin;
  const HM::Params variants[] = {HM::Params{}, HM::Params::liggghts(),
                                 HM::Params{true, contact::NormalDamping::pair_implicit, false, true}};
  const double dt = 4.3e-6;
  int vi = 0;
  for (const HM::Params& p : variants) {
    const HM law(p);
    for (const std::size_t n : {std::size_t{1}, std::size_t{5}, std::size_t{8}, std::size_t{401}}) {
      CAPTURE(vi, n);
      // Particle i of each random pair against a wall through the pair's contact point: the
      // normal and overlap of the pair (so the same spread of sticking, capped and pulling contacts).
      Contacts k = make(n, law, false, 5000 + 1000 * vi + n);
      for (std::size_t q = 4; q < n; q += 9) k.w.col(k.i[q]).setZero();  // the CDT zero-spin branch
      std::vector<double> nx(n), ny(n), nz(n), delta(n);
      for (std::size_t q = 0; q < n; ++q) {
        const Vec3 d = k.x.col(k.i[q]) - k.x.col(k.j[q]);
        const Vec3 nrm = d / d.norm();
        nx[q] = nrm[0];
        ny[q] = nrm[1];
        nz[q] = nrm[2];
        delta[q] = k.r[k.i[q]] + k.r[k.j[q]] - d.norm();
      }
      const std::size_t stride = (n + 3) / 4 * 4;
      std::vector<double> out_s(contact::out_components * stride), out_v(contact::out_components * stride);
      std::vector<V3> xi_s = k.xi, xi_v = k.xi;
      auto wall_batch = [&](std::vector<V3>& xi, std::vector<V3*>& ptr) {
        ptr.clear();
        for (auto& t : xi) ptr.push_back(&t);
        contact::WallBatch b;
        b.v = k.v.data();
        b.w = k.w.data();
        b.r = k.r.data();
        b.m = k.m.data();
        b.i = k.i.data();
        b.nx = nx.data();
        b.ny = ny.data();
        b.nz = nz.data();
        b.delta = delta.data();
        b.c = k.c.data();
        b.xi = ptr.data();
        b.n = n;
        b.dt = dt;
        return b;
      };
      std::vector<V3*> ps, pv;
      contact::wall_forces_scalar<true>(law, wall_batch(xi_s, ps), out_s.data(), stride);
      contact::wall_forces_avx2<true>(law, wall_batch(xi_v, pv), out_v.data(), stride);
      int capped = 0, spinning = 0, still = 0;
      for (std::size_t q = 0; q < n; ++q) {
        for (const int c : {contact::out_force, contact::out_torque_i, contact::out_rolling})
          for (int a = 0; a < 3; ++a) {
            const std::size_t o = static_cast<std::size_t>(c + a) * stride + q;
            CHECK(std::isfinite(out_s[o]));
            CHECK(out_v[o] == out_s[o]);  // the same IEEE operations in the same order
          }
        CHECK(xi_v[q].x == xi_s[q].x);
        CHECK(xi_v[q].y == xi_s[q].y);
        CHECK(xi_v[q].z == xi_s[q].z);
        const Vec3 nrm(nx[q], ny[q], nz[q]);
        const Vec3 f(out_s[q], out_s[stride + q], out_s[2 * stride + q]);
        const double f_n = f.dot(nrm), ft = (f - f_n * nrm).norm();
        if (std::abs(ft - k.c[q]->mu * std::abs(f_n)) <= 1e-9 * (ft + 1e-30)) ++capped;
        if (out_s[contact::out_rolling * stride + q] != 0.0) ++spinning;
        if (k.w.col(k.i[q]).isZero(0.0)) {
          ++still;
          CHECK(out_s[contact::out_rolling * stride + q] == 0.0);
        }
      }
      if (n == 401) {  // both branches of the Coulomb cap and of the rolling torque are exercised
        CHECK(capped > 40);
        CHECK(capped < 360);
        CHECK(spinning > 200);
        CHECK(still >= 40);
      }
    }
    ++vi;
  }
#endif
}

namespace {
template <class Rolling>
Engine<contact::HertzMindlin, Rolling> dense_run(bool simd, const contact::HertzMindlin::Params& cp, int threads) {
#ifdef _OPENMP
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
#else
  (void)threads;
#endif
  EngineParams p = params(1e-6);
  p.gravity = cfddem::default_gravity();  // (0, -9.81, 0) m/s^2
  p.reorder_every = 100;
  p.particles_per_thread = 100;
  p.simd = simd;
  Engine<contact::HertzMindlin, Rolling> eng(box_scene(), table(Interaction{0.69, 0.4, 0.3, 0.0}), p, cp);
  std::mt19937_64 rng(5);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (int i = 0; i < 600; ++i) {  // a lattice on the floor, about half the neighbours overlapping
    const int ix = i % 10, iy = i / 100, iz = (i / 10) % 10;
    const Vec3 x(-0.007 + ix * 1.4e-3, -0.0093 + iy * 1.4e-3, -0.007 + iz * 1.4e-3);
    eng.add_particle(0, r * (0.97 + 0.06 * u()), x, Vec3(u() - 0.5, u() - 0.5, u() - 0.5) * 0.1,
                     Vec3(u() - 0.5, u() - 0.5, u() - 0.5) * 200.0);
  }
  REQUIRE(eng.contact_counts().particle_pairs > 500);
  eng.step(300);
#ifdef _OPENMP
  omp_set_num_threads(saved);
#endif
  return eng;
}
}  // namespace

TEST_CASE("engine: the SIMD pair path gives bitwise the same trajectory as the scalar path", "[dem][engine][simd]") {
  using HM = contact::HertzMindlin;
  for (const int threads : {1, 2}) {
    for (const HM::Params& cp : {HM::Params{}, HM::Params::liggghts()}) {
      if (threads == 2 && cp.tensile) continue;  // (2 threads on a loaded machine are slow: one law suffices)
      CAPTURE(threads, cp.tensile);
      const auto a = dense_run<rolling::Cdt>(true, cp, threads);
      const auto b = dense_run<rolling::Cdt>(false, cp, threads);
      CHECK(a.uses_simd() == contact::avx2_available());
      CHECK_FALSE(b.uses_simd());
      CHECK(a.contact_counts().particle_pairs > 20);
      CHECK((a.positions().array() == b.positions().array()).all());
      CHECK((a.velocities().array() == b.velocities().array()).all());
      CHECK((a.angular_velocities().array() == b.angular_velocities().array()).all());
      const auto c = dense_run<rolling::None>(true, cp, threads);
      const auto d = dense_run<rolling::None>(false, cp, threads);
      CHECK((c.positions().array() == d.positions().array()).all());
      CHECK((c.angular_velocities().array() == d.angular_velocities().array()).all());
    }
  }
  // EPSD has no lane kernel: the engine runs the scalar loop whatever EngineParams::simd says.
  EngineParams p = params(1e-6);
  Engine<contact::HertzMindlin, rolling::Epsd> e(box_scene(), table(Interaction{0.69, 0.4, 0.3, 0.0}), p);
  CHECK_FALSE(e.uses_simd());
}

TEST_CASE("engine: step(n) is bitwise n x step(1) (fused half kicks inside step(n))", "[dem][engine][integrate]") {
  // Inside step(n) the second half kick of a step runs in one sweep with the next step's first half
  // kick and drift (integrate::kick_kick_drift); step(1) never fuses. Reordering every 40 steps makes
  // the parallel path pause for serial work (list rebuild) inside the run.
  for (const int threads : {1, 2}) {
    CAPTURE(threads);
#ifdef _OPENMP
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
#endif
    EngineParams p = params(1e-6);
    p.gravity = cfddem::default_gravity();  // (0, -9.81, 0) m/s^2
    p.reorder_every = 40;
    p.particles_per_thread = 100;
    auto make_engine = [&] {
      Engine<contact::HertzMindlin, rolling::Cdt> eng(box_scene(), table(Interaction{0.69, 0.4, 0.3, 0.0}), p);
      std::mt19937_64 rng(9);
      auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
      for (int i = 0; i < 400; ++i) {
        const int ix = i % 10, iy = i / 100, iz = (i / 10) % 10;
        eng.add_particle(0, r * (0.97 + 0.06 * u()), Vec3(-0.007 + ix * 1.4e-3, -0.0093 + iy * 1.4e-3, -0.007 + iz * 1.4e-3),
                         Vec3(u() - 0.5, u() - 0.5, u() - 0.5) * 0.1, Vec3(u() - 0.5, u() - 0.5, u() - 0.5) * 200.0);
      }
      return eng;
    };
    auto a = make_engine();
    auto b = make_engine();
    a.step(150);
    for (int s = 0; s < 150; ++s) b.step(1);
#ifdef _OPENMP
    omp_set_num_threads(saved);
#endif
    CHECK(a.rebuild_count() > 2);
    CHECK(a.reorder_count() > 1);
    CHECK(a.step_count() == b.step_count());
    CHECK((a.positions().array() == b.positions().array()).all());
    CHECK((a.velocities().array() == b.velocities().array()).all());
    CHECK((a.angular_velocities().array() == b.angular_velocities().array()).all());
  }
}

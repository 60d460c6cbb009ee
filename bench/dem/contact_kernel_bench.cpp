// SPDX-License-Identifier: MIT
// Google Benchmark of the pair contact kernel (HertzMindlin::evaluate, optionally + CDT rolling) on
// 4096 touching contacts with random overlaps (up to 3e-7 m, the settled bed's maximum), normals and
// velocities, anchor glass spheres. items_per_second = contact evaluations per second.
// BM_PairBatch_*: the batched kernels of contact/pair_lanes.hpp (geometry from positions included,
// LIGGGHTS law + CDT), scalar reference against the AVX2 lanes, on 4096 touching pairs among 8192
// particles.
#include <cfddem/dem.hpp>
#include <cfddem/dem/contact/pair_lanes.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

using namespace cfddem;
using namespace cfddem::dem;

namespace {
struct Set {
  std::vector<contact::ContactInput> in;
  std::vector<V3> xi;
};

Set make_set(std::size_t n) {
  std::mt19937_64 rng(1);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const double r = 7e-4, m = 2500.0 * 4.0 / 3.0 * pi * r * r * r;
  Set s;
  for (std::size_t k = 0; k < n; ++k) {
    V3 nrm(u() - 0.5, u() - 0.5, u() - 0.5);
    nrm *= 1.0 / std::sqrt(norm2(nrm));
    const double delta = 3e-7 * u() + 1e-9;
    s.in.push_back({nrm, delta, 0.5 * r, 0.5 * m, r - 0.5 * delta, r - 0.5 * delta,
                    V3(u() - 0.5, u() - 0.5, u() - 0.5) * 1e-3, V3(u() - 0.5, u() - 0.5, u() - 0.5) * 1e-3});
    s.xi.push_back(V3(u() - 0.5, u() - 0.5, u() - 0.5) * 1e-8);
  }
  return s;
}

template <bool WithCdt>
void run(benchmark::State& state, const contact::HertzMindlin::Params& cp) {
  const double y = youngs_modulus_for_self_effective(3.3e8, 0.23);
  const Material glass{2500.0, y, 0.23};
  const contact::HertzMindlin law(cp);
  const auto c = law.coefficients(glass, glass, Interaction{0.69, 0.4, 1.0, 0.0});
  const rolling::Cdt cdt;
  Set s = make_set(4096);
  const double dt = 4.3e-6, r = 7e-4;
  for (auto _ : state) {
    V3 acc{};
    for (std::size_t k = 0; k < s.in.size(); ++k) {
      const auto out = law.evaluate(c, s.in[k], s.xi[k], dt);
      acc += out.force_i;
      if constexpr (WithCdt) {
        rolling::NoHistory h;
        const rolling::RollingInput rin{s.in[k].n, s.in[k].omega_sum, out.k_n, s.in[k].delta, out.f_n, s.in[k].r_eff, r,
                                        s.in[k].c_i, 0.0, 0.0, c.mu_r, c.eta_r, dt};
        acc += cdt.torque<false>(rin, h);
      }
    }
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(s.in.size()));
}

struct PairSet {
  Vec3Field x, v, w;
  ScalarField r, m;
  std::vector<Index> i, j;
  std::vector<const contact::PairCoefficients*> c;
  std::vector<V3> xi;
  std::vector<V3*> xp;
  contact::PairCoefficients coef;
};

void make_pairs(PairSet& s, std::size_t n, const contact::HertzMindlin& law) {
  std::mt19937_64 rng(2);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const double y = youngs_modulus_for_self_effective(3.3e8, 0.23);
  s.coef = law.coefficients(Material{2500.0, y, 0.23}, Material{2500.0, y, 0.23}, Interaction{0.69, 0.4, 1.0, 0.0});
  const auto np = static_cast<Index>(2 * n);
  s.x.resize(3, np);
  s.v.resize(3, np);
  s.w.resize(3, np);
  s.r.resize(np);
  s.m.resize(np);
  for (std::size_t q = 0; q < n; ++q) {
    const auto a = static_cast<Index>(2 * q), b = a + 1;
    s.r[a] = s.r[b] = 7e-4;
    s.m[a] = s.m[b] = 2500.0 * 4.0 / 3.0 * pi * 7e-4 * 7e-4 * 7e-4;
    Vec3 nrm(u() - 0.5, u() - 0.5, u() - 0.5);
    nrm.normalize();
    s.x.col(b) = Vec3(u(), u(), u()) * 0.01;
    s.x.col(a) = s.x.col(b) + (1.4e-3 - 3e-7 * u() - 1e-9) * nrm;
    for (const Index k : {a, b}) {
      s.v.col(k) = Vec3(u() - 0.5, u() - 0.5, u() - 0.5) * 1e-3;
      s.w.col(k) = Vec3(u() - 0.5, u() - 0.5, u() - 0.5) * 1.0;
    }
    s.i.push_back(a);
    s.j.push_back(b);
    s.c.push_back(&s.coef);
    s.xi.push_back(V3(u() - 0.5, u() - 0.5, u() - 0.5) * 1e-8);
  }
  for (auto& h : s.xi) s.xp.push_back(&h);
}

template <bool Avx2>
void run_batch(benchmark::State& state) {
  const contact::HertzMindlin law(contact::HertzMindlin::Params::liggghts());
  PairSet s;
  const std::size_t n = 4096;
  make_pairs(s, n, law);
  contact::PairBatch b;
  b.x = s.x.data();
  b.v = s.v.data();
  b.w = s.w.data();
  b.r = s.r.data();
  b.m = s.m.data();
  b.i = s.i.data();
  b.j = s.j.data();
  b.c = s.c.data();
  b.xi = s.xp.data();
  b.n = n;
  b.dt = 4.3e-6;
  std::vector<double> out(contact::out_components * n);
  if (Avx2 && !contact::avx2_available()) {
    state.SkipWithError("no AVX2 on this CPU");
    return;
  }
  for (auto _ : state) {
#if CFDDEM_PAIR_LANES_AVX2
    if constexpr (Avx2)
      contact::pair_forces_avx2<true>(law, b, out.data(), n);
    else
      contact::pair_forces_scalar<true>(law, b, out.data(), n);
#else
    contact::pair_forces_scalar<true>(law, b, out.data(), n);
#endif
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n));
}

void BM_HertzMindlin_default(benchmark::State& st) { run<false>(st, {}); }
void BM_HertzMindlin_liggghts(benchmark::State& st) { run<false>(st, contact::HertzMindlin::Params::liggghts()); }
void BM_HertzMindlin_liggghts_cdt(benchmark::State& st) { run<true>(st, contact::HertzMindlin::Params::liggghts()); }
}  // namespace

BENCHMARK(BM_HertzMindlin_default);
BENCHMARK(BM_HertzMindlin_liggghts);
BENCHMARK(BM_HertzMindlin_liggghts_cdt);
void BM_PairBatch_scalar(benchmark::State& st) { run_batch<false>(st); }
void BM_PairBatch_avx2(benchmark::State& st) { run_batch<true>(st); }
BENCHMARK(BM_PairBatch_scalar);
BENCHMARK(BM_PairBatch_avx2);
BENCHMARK_MAIN();

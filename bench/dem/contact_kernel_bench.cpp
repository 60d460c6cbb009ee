// SPDX-License-Identifier: MIT
// Google Benchmark of the pair contact kernel (HertzMindlin::evaluate, optionally + CDT rolling) on
// 4096 touching contacts with random overlaps (up to 3e-7 m, the settled bed's maximum), normals and
// velocities, anchor glass spheres. items_per_second = contact evaluations per second.
#include <cfddem/dem.hpp>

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

void BM_HertzMindlin_default(benchmark::State& st) { run<false>(st, {}); }
void BM_HertzMindlin_liggghts(benchmark::State& st) { run<false>(st, contact::HertzMindlin::Params::liggghts()); }
void BM_HertzMindlin_liggghts_cdt(benchmark::State& st) { run<true>(st, contact::HertzMindlin::Params::liggghts()); }
}  // namespace

BENCHMARK(BM_HertzMindlin_default);
BENCHMARK(BM_HertzMindlin_liggghts);
BENCHMARK(BM_HertzMindlin_liggghts_cdt);
BENCHMARK_MAIN();

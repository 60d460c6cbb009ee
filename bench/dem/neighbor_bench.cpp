// SPDX-License-Identifier: MIT
// Google Benchmark of the neighbour-list rebuild (cell list + Verlet half list + history re-keying)
// on the settled cavity bed (7,000 spheres) and on random packings of growing size.
// items_per_second = particles listed per second of rebuild.
#include "bed_case_b.hpp"

#include <cfddem/dem/insert/random.hpp>
#include <cfddem/dem/neighbor.hpp>
#include <cfddem/io/particles_csv.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

using namespace cfddem;

namespace {

struct Bed {
  Vec3Field x;
  ScalarField r;
  std::vector<std::int64_t> id;
};

Bed shared_bed() {
  Bed b;
  const std::string p = bench::find_shared_file("settled_cavity.csv");
  if (p.empty()) return b;
  const io::ParticleTable t = io::read_particles_csv(p);
  b.x = t.x;
  b.r = t.radius;
  b.id = t.id;
  return b;
}

// n spheres of radius 0.7 mm on a jittered cubic lattice of spacing 1.45 mm (~0.46 solid fraction).
Bed lattice_bed(Index n) {
  Bed b;
  b.x.resize(3, n);
  b.r = ScalarField::Constant(n, 7e-4);
  const auto side = static_cast<Index>(std::ceil(std::cbrt(static_cast<double>(n))));
  dem::Random rng(1);
  for (Index i = 0; i < n; ++i) {
    const Vec3 c(double(i % side), double((i / side) % side), double(i / (side * side)));
    b.x.col(i) = 1.45e-3 * c + rng.uniform(Vec3::Constant(-2e-5), Vec3::Constant(2e-5));
    b.id.push_back(i);
  }
  return b;
}

void run(benchmark::State& state, const Bed& b) {
  if (b.x.cols() == 0) {
    state.SkipWithError("shared bed not found");
    return;
  }
  dem::VerletList list(dem::VerletList::Params{7e-4});
  dem::PairHistory<Vec3> h;
  for (auto _ : state) {
    list.build(b.x, b.r, b.id);
    h.update(list);
    benchmark::DoNotOptimize(list.neighbors().data());
  }
  state.SetItemsProcessed(state.iterations() * b.x.cols());
  state.counters["pairs_per_particle"] = static_cast<double>(list.num_pairs()) / static_cast<double>(b.x.cols());
}

void BM_rebuild_settled_bed(benchmark::State& state) {
  static const Bed b = shared_bed();
  run(state, b);
}
BENCHMARK(BM_rebuild_settled_bed)->Unit(benchmark::kMillisecond);

// The same bed after the engine's cell-order reordering (the file is in insertion order, i.e. random
// in space, so the unordered build misses the cache on nearly every neighbour cell).
void BM_rebuild_settled_bed_cell_ordered(benchmark::State& state) {
  static const Bed b = [] {
    const Bed in = shared_bed();
    if (in.x.cols() == 0) return in;
    const std::vector<Index> perm = dem::cell_order_permutation(in.x, 2.1e-3);
    Bed out = in;
    for (std::size_t i = 0; i < perm.size(); ++i) {
      out.x.col(static_cast<Index>(i)) = in.x.col(perm[i]);
      out.r[static_cast<Index>(i)] = in.r[perm[i]];
      out.id[i] = in.id[static_cast<std::size_t>(perm[i])];
    }
    return out;
  }();
  run(state, b);
}
BENCHMARK(BM_rebuild_settled_bed_cell_ordered)->Unit(benchmark::kMillisecond);

void BM_rebuild_lattice(benchmark::State& state) {
  const Bed b = lattice_bed(state.range(0));
  run(state, b);
}
BENCHMARK(BM_rebuild_lattice)->RangeMultiplier(4)->Range(1000, 64000)->Unit(benchmark::kMillisecond);

void BM_needs_rebuild(benchmark::State& state) {
  const Bed b = lattice_bed(state.range(0));
  dem::VerletList list(dem::VerletList::Params{7e-4});
  list.build(b.x, b.r, b.id);
  for (auto _ : state) benchmark::DoNotOptimize(list.needs_rebuild(b.x));
  state.SetItemsProcessed(state.iterations() * b.x.cols());
}
BENCHMARK(BM_needs_rebuild)->Arg(7000);

}  // namespace

BENCHMARK_MAIN();

// SPDX-License-Identifier: MIT
// checks_cost_bench: the cost of the coupler's breakdown checks (coupling/finiteness_check.hpp,
// coupling/validity_counts.hpp; docs/stability.md) against the coupled step they guard.
//
//   BM_CoupledStep     one coupling step (100 DEM steps of a 980-bead bed settling in water, the
//                      fluid::Piso step, the refresh), checks included as shipped
//   BM_CouplerChecks   what the coupler checks per coupling step, on the same state: the position
//                      check, the particle-data check twice (coupling and refresh), the cell-field
//                      check, and the validity flags of every particle and model plus their tally;
//                      its counter percent_of_step is its time over BM_CoupledStep's
// The DEM's own checks sit inside its loops (an addition per particle in the drift's displacement
// scan, a max per contact); they cannot be timed apart. The same source compiles against the headers
// of a commit without any checks (BM_CouplerChecks is then left out), so BM_CoupledStep can be
// compared with and without them (docs/stability.md "Cost" has the commands and figures).
//
// Usage: checks_cost_bench [--benchmark_repetitions=3 ...]
#include "coupler_settling.hpp"

#if __has_include(<cfddem/coupling/finiteness_check.hpp>)
#define CFDDEM_BENCH_HAS_CHECKS 1
#include <cfddem/coupling/finiteness_check.hpp>
#include <cfddem/coupling/validity_counts.hpp>
#endif

#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <vector>

using namespace cfddem;

namespace {
using FS = coupling::ForceSet<drag::DiFelice, force::Buoyancy, force::PressureGradient<false>>;
using CouplerT = coupling::Coupler<fluid::Piso, dem::Engine<>, FS, void_fraction::Divided>;

/// The scene: a 14 x 14 x 5 simple cubic bed (1.4 mm beads, 1.5 mm apart, 980 beads) at the bottom
/// of an 8 x 8-cell column (cells 2.8 mm, d/dx = 0.5) of water with an open top.
struct Scene {
  static constexpr double h = 2.8e-3;
  geometry::Scene scene = settling::column(h, 8, 0.0);
  fluid::Piso fluid{scene, fluid::Inlet{}, settling::water(h, 1e-8, 1e-6)};
  dem::Engine<> dem = settling::engine(scene);
  std::unique_ptr<CouplerT> c;
  Scene() {
    settling::add_cubic_bed(dem);
    const coupling::CouplerParams cp = settling::bench_coupler_params();
    c = std::make_unique<CouplerT>(fluid, dem, cp, FS(drag::DiFelice{}, force::Buoyancy{}, {}));
    c->initialize();
    for (int s = 0; s < 5; ++s) c->step();  // past the first contacts
  }
};
Scene& scene() {
  static Scene s;
  return s;
}
double step_seconds = 0.0;  // BM_CoupledStep's mean time per step

void BM_CoupledStep(benchmark::State& st) {
  Scene& s = scene();
  double total = 0.0;
  long n = 0;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    s.c->step();
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++n;
  }
  step_seconds = total / static_cast<double>(n);
  st.counters["beads"] = static_cast<double>(s.dem.particle_count());
}
BENCHMARK(BM_CoupledStep)->Unit(benchmark::kMillisecond)->Iterations(60);

#ifdef CFDDEM_BENCH_HAS_CHECKS
void BM_CouplerChecks(benchmark::State& st) {
  Scene& s = scene();
  const CouplerT& c = *s.c;
  const Index n = s.dem.particle_count();
  // The same stencils the coupler uses (its model on the same positions) and the inputs it builds.
  const void_fraction::StructuredCells g = coupling::structured_cells(s.fluid.cells());
  void_fraction::VoidFractionField<void_fraction::Divided> vf;
  ScalarField eps_cells;
  vf.update(g, s.dem.positions(), s.dem.radii(), eps_cells);
  std::vector<force::ForceInput> in(static_cast<std::size_t>(n));
  for (Index p = 0; p < n; ++p) {
    in[static_cast<std::size_t>(p)].d = 2.0 * s.dem.radii()[p];
    in[static_cast<std::size_t>(p)].u_r = c.fluid_velocity().col(p) - s.dem.velocities().col(p);
    in[static_cast<std::size_t>(p)].eps_f = c.particle_void_fraction()[p];
  }
  coupling::ValidityCounts<FS> vc;
  vc.resize(n);
  const coupling::ParticleCouplingData data{&vf.weights(), &c.beta(), &c.explicit_force(),
                                            &c.interpolated_velocity(), &c.fluid_velocity(),
                                            &c.particle_void_fraction()};
  const coupling::CheckContext ctx{c.steps(), c.time()};
  double total = 0.0;
  long k = 0;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    coupling::check_positions(s.dem.positions(), s.dem.ids(), ctx);
    for (Index p = 0; p < n; ++p) vc.record(c.forces(), p, in[static_cast<std::size_t>(p)]);
    coupling::check_particle_data(data, s.dem.ids(), ctx);
    benchmark::DoNotOptimize(vc.tally(vf.weights()));
    coupling::check_cell_fields(c.void_fraction(), c.exchange_coefficient(), ctx);
    coupling::check_particle_data(data, s.dem.ids(), ctx);  // the refresh's
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++k;
  }
  if (step_seconds > 0.0) st.counters["percent_of_step"] = 100.0 * total / static_cast<double>(k) / step_seconds;
  st.counters["cells"] = static_cast<double>(g.size());
}
BENCHMARK(BM_CouplerChecks)->Unit(benchmark::kMicrosecond);
#endif
}  // namespace

BENCHMARK_MAIN();

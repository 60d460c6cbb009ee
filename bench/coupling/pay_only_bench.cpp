// SPDX-License-Identifier: MIT
// pay_only_bench: what a coupled step costs with and without the parts a scene may not need, on one
// scene: a 14 x 14 x 5 simple cubic bed of 980 glass beads (1.4 mm) at the bottom of an 8 x 8-cell
// water column (cells 2.8 mm, d/dx = 0.5), Di Felice drag, 100 DEM steps per coupling step.
//
//   BM_Step<Piso>              fluid::Piso, no smoothing (the base; no model reads vorticity, DU/Dt or
//                              nu lap U, so the coupler switched those fields off)
//   BM_Step<PisoAllQueries>    the same with the three derived fields kept up to date anyway (what the
//                              fluid step cost before fluid::DerivedQueries)
//   BM_Step<PisoSmoothed>      the same with constant-diffusion smoothing (L = 3 d, tolerance 1e-8)
//   BM_Step<Quiescent>         fluid::Quiescent (a fluid at rest: no fluid solve at all)
// Counters per coupling step, from the coupler's own timings (Coupler::timings()): dem_ms,
// void_fraction_ms, forces_ms, fluid_ms and fluid_share (fluid / whole step). The smoothing's cost is
// the difference of void_fraction_ms + forces_ms between the first two; Quiescent's fluid_share says
// whether a fluid at rest costs anything. (rolling::None against CDT: dem_throughput --rolling;
// ForceSet against a hand-written drag loop: models_bench; docs/performance.md has the figures.)
//
// Usage: pay_only_bench [--benchmark_repetitions=5 --benchmark_enable_random_interleaving=true]
#include "coupler_settling.hpp"

#include <cfddem/models/smoothing/constant_diffusion.hpp>

#include <benchmark/benchmark.h>

#include <memory>

using namespace cfddem;

namespace {
using FS = coupling::ForceSet<drag::DiFelice, force::Buoyancy, force::PressureGradient<false>>;
// A fluid at rest carries the hydrostatic head in its pressure: the pressure gradient then includes
// buoyancy (PressureGradient<true>), and force::Buoyancy would count it twice.
using FSq = coupling::ForceSet<drag::DiFelice, force::PressureGradient<true>>;
constexpr double h = 2.8e-3;

struct Piso {
  using Fluid = fluid::Piso;
  using C = coupling::Coupler<fluid::Piso, dem::Engine<>, FS, void_fraction::Divided>;
  static fluid::Piso make_fluid(const geometry::Scene& s) { return fluid::Piso(s, fluid::Inlet{}, settling::water(h, 1e-8, 1e-6)); }
  static std::unique_ptr<C> make(Fluid& f, dem::Engine<>& e, const coupling::CouplerParams& cp) {
    return std::make_unique<C>(f, e, cp, FS(drag::DiFelice{}, force::Buoyancy{}, {}));
  }
};
struct PisoAllQueries : Piso {
  static constexpr bool all_queries = true;
};
struct PisoSmoothed {
  using Fluid = fluid::Piso;
  using C = coupling::Coupler<fluid::Piso, dem::Engine<>, FS, void_fraction::Divided, smoothing::ConstantDiffusion>;
  static fluid::Piso make_fluid(const geometry::Scene& s) { return Piso::make_fluid(s); }
  static std::unique_ptr<C> make(Fluid& f, dem::Engine<>& e, const coupling::CouplerParams& cp) {
    smoothing::ConstantDiffusion::Params sp;
    sp.length = 3.0 * settling::d;
    sp.tolerance = 1e-8;
    return std::make_unique<C>(f, e, cp, FS(drag::DiFelice{}, force::Buoyancy{}, {}), void_fraction::Divided{},
                               smoothing::ConstantDiffusion(sp));
  }
};
struct Quiescent {
  using Fluid = fluid::Quiescent;
  using C = coupling::Coupler<fluid::Quiescent, dem::Engine<>, FSq, void_fraction::Divided>;
  static fluid::Quiescent make_fluid(const geometry::Scene& s) {
    fluid::Quiescent::Params qp;
    qp.cell_size = h;
    qp.nu = settling::nu;
    return fluid::Quiescent(s, qp);
  }
  static std::unique_ptr<C> make(Fluid& f, dem::Engine<>& e, const coupling::CouplerParams& cp) {
    return std::make_unique<C>(f, e, cp);
  }
};

template <class Comp>
struct Scene {
  geometry::Scene scene = settling::column(h, 8, 0.0);
  typename Comp::Fluid fluid = Comp::make_fluid(scene);
  dem::Engine<> dem = settling::engine(scene);
  std::unique_ptr<typename Comp::C> c;
  Scene() {
    settling::add_cubic_bed(dem);
    const coupling::CouplerParams cp = settling::bench_coupler_params();
    c = Comp::make(fluid, dem, cp);
    if constexpr (requires { Comp::all_queries; }) fluid.set_derived_queries(fluid::DerivedQueries{});
    c->initialize();
    for (int s = 0; s < 5; ++s) c->step();  // past the first contacts
  }
};

template <class Comp>
void BM_Step(benchmark::State& st) {
  static Scene<Comp> s;  // one scene per composition, stepped on across repetitions
  const coupling::CouplerTimings t0 = s.c->timings();
  long n = 0;
  for (auto _ : st) {
    s.c->step();
    ++n;
  }
  const coupling::CouplerTimings& t1 = s.c->timings();
  const double k = 1e3 / static_cast<double>(n);
  st.counters["dem_ms"] = (t1.dem - t0.dem) * k;
  st.counters["void_fraction_ms"] = (t1.void_fraction - t0.void_fraction) * k;
  st.counters["forces_ms"] = (t1.forces - t0.forces) * k;
  st.counters["fluid_ms"] = (t1.fluid - t0.fluid) * k;
  st.counters["fluid_share"] = (t1.fluid - t0.fluid) / (t1.total() - t0.total());
}
BENCHMARK_TEMPLATE(BM_Step, Piso)->Unit(benchmark::kMillisecond)->Iterations(40);
BENCHMARK_TEMPLATE(BM_Step, PisoAllQueries)->Unit(benchmark::kMillisecond)->Iterations(40);
BENCHMARK_TEMPLATE(BM_Step, PisoSmoothed)->Unit(benchmark::kMillisecond)->Iterations(40);
BENCHMARK_TEMPLATE(BM_Step, Quiescent)->Unit(benchmark::kMillisecond)->Iterations(40);
}  // namespace

BENCHMARK_MAIN();

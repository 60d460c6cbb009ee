// SPDX-License-Identifier: MIT
// Kernels of the fluid-particle models over 1e5 particles (items_per_second = particles/s):
// drag laws, lift laws, void-fraction models (stencils + deposit), the Helmholtz smoothing solve,
// and the zero-cost claims: ForceSet<drag> versus ForceSet<drag, NoOp> and versus the same drag loop
// written by hand (run them side by side with --benchmark_repetitions and
// --benchmark_enable_random_interleaving, compare medians; docs/performance.md).
#include <cfddem/coupling/force_set.hpp>
#include <cfddem/models.hpp>

#include <benchmark/benchmark.h>

#include <random>

using namespace cfddem;

namespace {
constexpr Index n_particles = 100000;

struct Inputs {
  ScalarField d, eps;
  Vec3Field u_r, vorticity, spin;
  Inputs() : d(n_particles), eps(n_particles), u_r(3, n_particles), vorticity(3, n_particles), spin(3, n_particles) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-0.1, 0.1), e(0.4, 1.0), dd(0.5e-3, 2e-3);
    for (Index p = 0; p < n_particles; ++p) {
      d[p] = dd(rng);
      eps[p] = e(rng);
      u_r.col(p) = Vec3(u(rng), u(rng), u(rng));
      vorticity.col(p) = 100.0 * Vec3(u(rng), u(rng), u(rng));
      spin.col(p) = 100.0 * Vec3(u(rng), u(rng), u(rng));
    }
  }
};
const Inputs& inputs() {
  static const Inputs in;
  return in;
}

template <class Law>
void BM_Drag(benchmark::State& state) {
  const Inputs& in = inputs();
  const Law law{};
  ScalarField beta(n_particles);
  for (auto _ : state) {
    for (Index p = 0; p < n_particles; ++p) {
      drag::DragInput di;
      di.d = in.d[p];
      di.u_r = in.u_r.col(p);
      di.eps_f = in.eps[p];
      beta[p] = law.beta(di);
    }
    benchmark::DoNotOptimize(beta.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_particles);
}
BENCHMARK_TEMPLATE(BM_Drag, drag::Stokes);
BENCHMARK_TEMPLATE(BM_Drag, drag::SchillerNaumann);
BENCHMARK_TEMPLATE(BM_Drag, drag::DiFelice);
BENCHMARK_TEMPLATE(BM_Drag, drag::KochHillLadd);
BENCHMARK_TEMPLATE(BM_Drag, drag::Gidaspow);
BENCHMARK_TEMPLATE(BM_Drag, drag::Beetstra);

template <class Law>
void BM_Lift(benchmark::State& state) {
  const Inputs& in = inputs();
  const Law law{};
  Vec3Field f(3, n_particles);
  for (auto _ : state) {
    for (Index p = 0; p < n_particles; ++p) {
      force::ForceInput fi;
      fi.d = in.d[p];
      fi.u_r = in.u_r.col(p);
      fi.vorticity = in.vorticity.col(p);
      fi.spin = in.spin.col(p);
      f.col(p) = law.force(fi);
    }
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_particles);
}
BENCHMARK_TEMPLATE(BM_Lift, lift::SaffmanMei);
BENCHMARK_TEMPLATE(BM_Lift, lift::LothDorgan);
BENCHMARK_TEMPLATE(BM_Lift, lift::LothDorganSecondOrder);
BENCHMARK_TEMPLATE(BM_Lift, lift::Magnus);

// 1e5 particles of d = 1 mm at 30 % solids in a 40^3 grid of 2 mm cells (about 12 per cell).
template <class Model>
void BM_VoidFraction(benchmark::State& state) {
  void_fraction::StructuredCells g;
  g.h = Vec3::Constant(2e-3);
  g.n = {40, 40, 40};
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> x(0.0, 80e-3);
  Vec3Field pos(3, n_particles);
  for (Index p = 0; p < n_particles; ++p) pos.col(p) = Vec3(x(rng), x(rng), x(rng));
  const ScalarField r = ScalarField::Constant(n_particles, 0.5e-3);
  void_fraction::VoidFractionField<Model> vf;
  ScalarField eps;
  for (auto _ : state) {
    const auto rep = vf.update(g, pos, r, eps);
    benchmark::DoNotOptimize(rep);
    benchmark::DoNotOptimize(eps.data());
  }
  state.SetItemsProcessed(state.iterations() * n_particles);
}
BENCHMARK_TEMPLATE(BM_VoidFraction, void_fraction::Centre);
BENCHMARK_TEMPLATE(BM_VoidFraction, void_fraction::Divided);
BENCHMARK_TEMPLATE(BM_VoidFraction, void_fraction::Trilinear);
BENCHMARK_TEMPLATE(BM_VoidFraction, void_fraction::Gaussian);

// The Helmholtz smoothing of eps_f on the 40^3 grid, L = one cell (items = cells).
void BM_SmoothConstantDiffusion(benchmark::State& state) {
  void_fraction::StructuredCells g;
  g.h = Vec3::Constant(2e-3);
  g.n = {40, 40, 40};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> e(0.3, 1.0);
  ScalarField eps0(g.size());
  for (Index c = 0; c < g.size(); ++c) eps0[c] = e(rng);
  smoothing::ConstantDiffusion cd(smoothing::ConstantDiffusion::Params{2e-3});
  ScalarField eps = eps0;
  for (auto _ : state) {
    eps = eps0;
    cd.smooth_bounded(g, eps, 0.1, 1.0);
    benchmark::DoNotOptimize(eps.data());
  }
  state.counters["cg_iterations"] = cd.last_iterations();
  state.SetItemsProcessed(state.iterations() * g.size());
}
BENCHMARK(BM_SmoothConstantDiffusion);

// The zero-cost claim: the same drag-only kernel through ForceSet with and without a NoOp model.
template <class Set>
void BM_ForceSet(benchmark::State& state) {
  const Inputs& in = inputs();
  coupling::ParticleInputs pi;
  pi.d = &in.d;
  pi.u_r = &in.u_r;
  pi.eps_f = &in.eps;
  coupling::ParticleOutputs out;
  const Set set{};
  for (auto _ : state) {
    set.compute(pi, out);
    benchmark::DoNotOptimize(out.beta.data());
    benchmark::DoNotOptimize(out.force.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_particles);
}
using DragOnly = coupling::ForceSet<drag::KochHillLadd>;
using DragNoOp = coupling::ForceSet<drag::KochHillLadd, force::NoOp>;
BENCHMARK_TEMPLATE(BM_ForceSet, DragOnly);
BENCHMARK_TEMPLATE(BM_ForceSet, DragNoOp);

// What a user would write by hand for drag only: the same law, the same outputs (beta, a zero
// explicit force), the same OpenMP loop; with the set's finiteness check (the same work as
// BM_ForceSet<DragOnly>) and without it (the check's own cost).
template <bool WithCheck>
void BM_HandWrittenDrag(benchmark::State& state) {
  const Inputs& in = inputs();
  coupling::ParticleOutputs out;
  const drag::KochHillLadd law{};
  for (auto _ : state) {
    out.beta.resize(n_particles);
    out.force.resize(3, n_particles);
#pragma omp parallel for schedule(static)
    for (Index p = 0; p < n_particles; ++p) {
      drag::DragInput di;
      di.d = in.d[p];
      di.u_r = in.u_r.col(p);
      di.eps_f = in.eps[p];
      out.beta[p] = law.beta(di);
      out.force.col(p).setZero();
    }
    if constexpr (WithCheck) coupling::check_force_batch(out.beta, out.force, in.d, in.eps, in.u_r);
    benchmark::DoNotOptimize(out.beta.data());
    benchmark::DoNotOptimize(out.force.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_particles);
}
BENCHMARK_TEMPLATE(BM_HandWrittenDrag, true)->Name("BM_HandWrittenDrag/with_check");
BENCHMARK_TEMPLATE(BM_HandWrittenDrag, false)->Name("BM_HandWrittenDrag/no_check");
}  // namespace

BENCHMARK_MAIN();

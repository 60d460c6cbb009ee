// SPDX-License-Identifier: MIT
// Google Benchmark of the reference fluid solver on the duct-cavity scene at Re 500:
//   BM_PisoStep          one PISO step (momentum predictor + 2 correctors) from the state after 40 steps
//                        from rest (restored before every timed step), dt = 2 dx/U
//   BM_CollocatedPisoStep  one CollocatedPiso (icoFoam-equivalent) step from the state after 200 steps
//                        from rest at the OpenFOAM anchor's dt = 0.11 dx/U (restored before every step)
//   BM_PressureSolve     one pressure solve from zero to the last-corrector tolerance (PCG + MIC(0))
//   BM_PcgMicRelative    PCG + MIC(0) from zero to 1e-10 of max |b| (factorisation included)
//   BM_PcgMultigridRelative  PCG + aggregation-multigrid V-cycle, same system and tolerance
//   BM_EigenCgIc         the same system with Eigen's ConjugateGradient + IncompleteCholesky
//                        (to 1e-10 relative L2 residual), the alternative the design asked us to measure
// items_per_second = cell updates per second. Arg: cells per Dh.
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/fluid/cartesian/multigrid.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/geometry/duct_cavity.hpp>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

using namespace cfddem;

namespace {
constexpr double nu = 1.0023e-6, dh = 0.02, u_avg = 500.0 * nu / dh;

/// A solver advanced 40 steps from rest (developing flow with the cavity vortex established).
std::unique_ptr<fluid::Piso> developed(int n) {
  fluid::Piso::Params p;
  p.cell_size = dh / n;
  p.nu = nu;
  p.max_courant = 100.0;
  fluid::Inlet in;
  in.u_mean = u_avg;
  in.start = fluid::StartUp::sudden;
  auto s = std::make_unique<fluid::Piso>(geometry::duct_cavity(), in, p);
  for (int k = 0; k < 40; ++k) s->step(2.0 * p.cell_size / u_avg);
  return s;
}
}  // namespace

static void BM_PisoStep(benchmark::State& st) {
  auto s = developed(int(st.range(0)));
  const fluid::Piso base = *s;  // every timed step starts from the same developing state
  const double dt = 2.0 * s->grid().cell_size() / u_avg;
  for (auto _ : st) {
    st.PauseTiming();
    *s = base;
    st.ResumeTiming();
    s->step(dt);
  }
  st.SetItemsProcessed(st.iterations() * s->grid().fluid_count());
  st.counters["p_iters"] = s->last_pressure_iterations();
}
BENCHMARK(BM_PisoStep)->Arg(8)->Arg(12)->Arg(16)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

static void BM_CollocatedPisoStep(benchmark::State& st) {
  const int n = int(st.range(0));
  fluid::CollocatedPiso::Params p;
  p.cell_size = dh / n;
  p.nu = nu;
  fluid::Inlet in;
  in.u_mean = u_avg;
  in.start = fluid::StartUp::sudden;
  fluid::CollocatedPiso s(geometry::duct_cavity(), in, p);
  const double dt = 0.11 * p.cell_size / u_avg;
  for (int k = 0; k < 200; ++k) s.step(dt);
  const fluid::CollocatedPiso base = s;
  for (auto _ : st) {
    st.PauseTiming();
    s = base;
    st.ResumeTiming();
    s.step(dt);
  }
  st.SetItemsProcessed(st.iterations() * s.grid().fluid_count());
  st.counters["p_iters"] = s.last_pressure_iterations();
  st.counters["sweeps"] = s.last_momentum_sweeps();
}
// 30 timed steps per repetition (the automatic count gives 3, because the restore is paused), 5 repetitions
BENCHMARK(BM_CollocatedPisoStep)->Arg(8)->Arg(12)->Arg(16)->Unit(benchmark::kMillisecond)->Iterations(30)->Repetitions(5)->ReportAggregatesOnly(true);

static void BM_PressureSolve(benchmark::State& st) {
  auto s = developed(int(st.range(0)));
  const double dt = 2.0 * s->grid().cell_size() / u_avg;
  int it = 0;
  for (auto _ : st) it = s->benchmark_pressure_solve(dt);
  st.SetItemsProcessed(st.iterations() * s->grid().fluid_count());
  st.counters["iterations"] = it;
}
BENCHMARK(BM_PressureSolve)->Arg(8)->Arg(12)->Arg(16)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

/// Same system, both solvers from zero to the same relative L2 residual 1e-10.
static void BM_PcgMicRelative(benchmark::State& st) {
  auto s = developed(int(st.range(0)));
  s->assemble_pressure_system(2.0 * s->grid().cell_size() / u_avg);
  const auto& a = s->pressure_matrix();
  const auto b = s->pressure_rhs();
  fluid::PcgMic pcg(a.size());
  pcg.factor(a);
  double bmax = 0.0;
  for (double v : b) bmax = std::max(bmax, std::abs(v));
  std::vector<double> x(b.size());
  int it = 0;
  for (auto _ : st) {
    std::fill(x.begin(), x.end(), 0.0);
    pcg.factor(a);  // the matrix changes every step: the factorisation is part of the cost
    it = pcg.solve(a, b.data(), x.data(), 1e-10 * bmax, 0.0);
  }
  st.SetItemsProcessed(st.iterations() * a.size());
  st.counters["iterations"] = it;
}
BENCHMARK(BM_PcgMicRelative)->Arg(12)->Arg(16)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

static void BM_PcgMultigridRelative(benchmark::State& st) {
  auto s = developed(int(st.range(0)));
  s->assemble_pressure_system(2.0 * s->grid().cell_size() / u_avg);
  const auto& a = s->pressure_matrix();
  const auto b = s->pressure_rhs();
  std::vector<std::array<Index, 3>> ijk;
  for (auto c : s->pressure_cells()) ijk.push_back(s->grid().ijk(c));
  fluid::PcgMultigrid mg;
  mg.setup(ijk, a);
  double bmax = 0.0;
  for (double v : b) bmax = std::max(bmax, std::abs(v));
  std::vector<double> x(b.size());
  int it = 0;
  for (auto _ : st) {
    std::fill(x.begin(), x.end(), 0.0);
    mg.update(a);  // new coefficients every step: rebuilding the coarse levels is part of the cost
    it = mg.solve(a, b.data(), x.data(), 1e-10 * bmax, 0.0);
  }
  st.SetItemsProcessed(st.iterations() * a.size());
  st.counters["iterations"] = it;
  st.counters["levels"] = mg.levels();
}
BENCHMARK(BM_PcgMultigridRelative)->Arg(12)->Arg(16)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

static void BM_EigenCgIc(benchmark::State& st) {
  auto s = developed(int(st.range(0)));
  s->assemble_pressure_system(2.0 * s->grid().cell_size() / u_avg);
  const auto& a = s->pressure_matrix();
  const auto bs = s->pressure_rhs();
  const Index n = a.size();
  std::vector<Eigen::Triplet<double>> t;
  for (Index c = 0; c < n; ++c) {
    t.emplace_back(c, c, a.diag[static_cast<std::size_t>(c)]);
    for (std::size_t ax = 0; ax < 3; ++ax) {
      const auto u = a.upper[static_cast<std::size_t>(3 * c) + ax];
      if (u >= 0) {
        t.emplace_back(c, u, a.upper_coef[static_cast<std::size_t>(3 * c) + ax]);
        t.emplace_back(u, c, a.upper_coef[static_cast<std::size_t>(3 * c) + ax]);
      }
    }
  }
  Eigen::SparseMatrix<double> m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(bs.data(), n);
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> cg;
  cg.setTolerance(1e-10);
  long it = 0;
  for (auto _ : st) {
    cg.compute(m);  // new matrix every step
    Eigen::VectorXd x = cg.solve(b);
    benchmark::DoNotOptimize(x.data());
    it = cg.iterations();
  }
  st.SetItemsProcessed(st.iterations() * n);
  st.counters["iterations"] = double(it);
}
BENCHMARK(BM_EigenCgIc)->Arg(12)->Arg(16)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

// SPDX-License-Identifier: MIT
// Run time versus error for the settling-sphere scene: fall-time error against the isolated-particle
// ODE (same forces, RK4) versus wall time, over the DEM step, the coupling interval (quiescent fluid,
// one-way) and the grid (two-way with fluid::Piso, uncorrected and corrected), printed as a table.
// Each configuration runs `repeat` times; the median wall time of the time loop (set-up excluded:
// dem::Engine's construction integrates contact collisions for its time-step limits, about 1 s here)
// is reported, and the ODE's own wall time is measured in the same invocation as the anchor (ratios
// wall / wall_ode). Times are CPU seconds of the process (bench/runtime_error_csv.hpp: cpu_seconds) on one
// OpenMP thread: the wall time of a single-threaded run on a quiet machine, and robust on a shared one.
//
// Usage: coupling_runtime_vs_error [fall_height_m=0.1] [repeat=3] [grid=1] [--csv FILE]
//   --csv FILE: the rows also as bench/runtime_error_csv.hpp's CSV (error = |fall time / ODE - 1|)
#include "coupler_settling.hpp"
#include "runtime_error_csv.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace cfddem;
using SN = drag::SchillerNaumann;

namespace {
double now() { return bench::cpu_seconds(); }
/// f() returns (result, wall of its timed part); returns (result, median wall).
template <class F>
std::pair<double, double> timed(F&& f, int repeat) {
  std::vector<double> w;
  double r = 0.0;
  for (int k = 0; k < repeat; ++k) {
    const auto [res, wall] = f();
    r = res;
    w.push_back(wall);
  }
  std::sort(w.begin(), w.end());
  return {r, w[w.size() / 2]};
}
template <class C>
std::pair<double, double> timed_fall(C& c, double height) {
  const double t0 = now();
  const double t = settling::fall(c, height).fall_time;
  return {t, now() - t0};
}

std::pair<double, double> quiescent(double height, double dt_fluid, double dt_dem) {
  using FS = coupling::ForceSet<SN, force::PressureGradient<true>>;
  const double h = 4.0 * settling::d;
  const auto s = settling::column(h, 4, height);
  fluid::Quiescent::Params qp;
  qp.cell_size = h;
  fluid::Quiescent fl(s, qp);
  auto eng = settling::engine(s, dt_dem);
  eng.add_particle(0, 0.5 * settling::d, settling::release(s, h));
  coupling::CouplerParams cp;
  cp.dt_fluid = dt_fluid;
  cp.override_advice = true;
  coupling::Coupler<fluid::Quiescent, dem::Engine<>, FS> c(fl, eng, cp);
  return timed_fall(c, height);
}

template <class Correction>
std::pair<double, double> two_way(double height, double dpdx, double dt_fluid, long* cells) {
  using FS = coupling::ForceSet<SN, force::Buoyancy, force::PressureGradient<false>>;
  const double h = settling::d / dpdx;
  const int n = std::max(4, static_cast<int>(std::lround(0.0186667 / h)));
  const auto s = settling::column(h, n, height);
  fluid::Piso::Params pp;
  pp.cell_size = h;
  pp.pressure_tol = 1e-9;
  pp.momentum_tol = 1e-6;
  fluid::Piso fl(s, fluid::Inlet{}, pp);
  *cells = static_cast<long>(fl.grid().size());
  auto eng = settling::engine(s);
  eng.add_particle(0, 0.5 * settling::d, settling::release(s, h));
  coupling::CouplerParams cp;
  cp.dt_fluid = dt_fluid;
  cp.override_advice = true;
  coupling::Coupler<fluid::Piso, dem::Engine<>, FS, void_fraction::Divided, smoothing::None, coupling::ImplicitCoupling,
                    Correction>
      c(fl, eng, cp, FS(SN{}, force::Buoyancy{}, {}));
  return timed_fall(c, height);
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<const char*> pos;
  std::string csv_path;
  for (int k = 1; k < argc; ++k) {
    if (std::string(argv[k]) == "--csv" && k + 1 < argc)
      csv_path = argv[++k];
    else
      pos.push_back(argv[k]);
  }
  const double height = pos.size() > 0 ? std::atof(pos[0]) : 0.1;
  const int repeat = pos.size() > 1 ? std::atoi(pos[1]) : 3;
  const bool grid = pos.size() > 2 ? std::atoi(pos[2]) != 0 : true;
  if (!(height > 0.0) || repeat < 1) {
    std::fprintf(stderr, "usage: coupling_runtime_vs_error [fall_height_m > 0] [repeat >= 1] [grid 0|1] [--csv FILE]\n");
    return 2;
  }
  bench::RuntimeErrorCsv csv(csv_path);
#ifdef _OPENMP
  omp_set_num_threads(1);  // one thread: CPU time = run time (the fluid's loops would spin a second core)
#endif
  using FSq = coupling::ForceSet<SN, force::PressureGradient<true>>;
  const auto ode_run = timed(
      [&] {
        const double t0 = now();
        const double t = coupling::settle_isolated(FSq{}, settling::ode_setup(height)).fall_time;
        return std::make_pair(t, now() - t0);
      },
      repeat);
  const double ode = ode_run.first, w_ode = ode_run.second;  // plain copies: lambdas below capture them
  std::printf("settling sphere d = 1.4 mm, Schiller-Naumann, fall %.3g m; ODE fall time %.6f s (CPU %.4f s, the anchor)\n",
              height, ode, w_ode);
  std::printf("%-28s %10s %10s %8s %12s %10s %10s %12s\n", "configuration", "dt_dem_s", "dt_fluid_s", "d/dx", "fall_time_s",
              "error_%", "cpu_s", "cpu/ode");
  // series: the CSV's configuration (what is held fixed) and the swept parameter with its value
  auto row = [&](const char* name, double ddem, double dfl, double dpdx, double t, double w, const std::string& series,
                 const char* parameter, double value) {
    std::printf("%-28s %10.2g %10.2g %8.2f %12.6f %+10.4f %10.3f %12.1f\n", name, ddem, dfl, dpdx, t, 100.0 * (t / ode - 1.0),
                w, w / w_ode);
    csv.row("settling_sphere", series, parameter, value, std::abs(t / ode - 1.0), w);
  };
  for (double ddem : {2e-5, 1e-5, 5e-6}) {
    const auto [t, w] = timed([&] { return quiescent(height, 1e-3, ddem); }, repeat);
    row("quiescent, DEM step", ddem, 1e-3, 0.25, t, w, "quiescent one-way | DEM step swept (coupling step 1e-3 s)", "dt_dem_s", ddem);
  }
  for (double dfl : {2e-3, 1e-3, 5e-4, 2.5e-4, 1e-4}) {
    const auto [t, w] = timed([&] { return quiescent(height, dfl, 1e-5); }, repeat);
    row("quiescent, coupling step", 1e-5, dfl, 0.25, t, w, "quiescent one-way | coupling step swept (DEM step 1e-5 s)", "dt_coupling_s", dfl);
  }
  if (grid) {
    for (double dpdx : {0.3, 0.5, 0.7, 0.9}) {
      long cells = 0;
      const auto [tu, wu] = timed([&] { return two_way<correction::None>(height, dpdx, 1e-3, &cells); }, 1);
      row("two-way uncorrected, grid", 1e-5, 1e-3, dpdx, tu, wu, "two-way Piso | uncorrected", "dp_over_dx", dpdx);
      const auto [tc, wc] = timed([&] { return two_way<correction::RegularisedStokeslet>(height, dpdx, 1e-3, &cells); }, 1);
      row("two-way corrected, grid", 1e-5, 1e-3, dpdx, tc, wc, "two-way Piso | regularised-Stokeslet corrected", "dp_over_dx",
          dpdx);
      std::printf("%-28s %ld cells, 18.7 mm square column\n", "", cells);
    }
  }
  return 0;
}

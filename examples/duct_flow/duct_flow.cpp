// SPDX-License-Identifier: MIT
// duct_flow: the reference fluid solver on the straight square duct and on the duct-cavity scene
// (no particles), run to steady state. Prints progress, then one JSON object on its last line.
//
//   duct_flow --case straight|cavity --cells-per-dh N --re R [options]   (--help lists them)
#include <cfddem/analysis/continuation_start.hpp>
#include <cfddem/analysis/friction_factor.hpp>
#include <cfddem/analysis/steady_state.hpp>
#include <cfddem/fluid.hpp>
#include <cfddem/geometry/duct_cavity.hpp>
#include <cfddem/io/grid_vtk.hpp>
#include <cfddem/io/omp_wait.hpp>
#include <cfddem/io/slice_csv.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <type_traits>
#include <string>
#include <vector>

using namespace cfddem;

namespace {

void usage() {
  std::cout <<
      "duct_flow: PISO (cfddem::fluid::Piso or CollocatedPiso) on the straight duct or the duct-cavity scene\n"
      "usage: duct_flow --case straight|cavity --cells-per-dh N --re R [options]\n"
      "  --case straight|cavity   straight square duct of 8.5 Dh (from the developed profile) or the\n"
      "                           duct-cavity scene (from rest, sudden start)\n"
      "  --cells-per-dh N         cubic cells per hydraulic diameter (>= 4)\n"
      "  --re R                   Reynolds number U_avg Dh / nu\n"
      "options:\n"
      "  --arrangement staggered|collocated  staggered MAC (fluid::Piso, default) or collocated cell-centred U and p\n"
      "                           with icoFoam's PISO and ddtCorr (fluid::CollocatedPiso: upwind, half-cell walls;\n"
      "                           --convection, --wall do not apply)\n"
      "  --courant C              dt = C dx / U_avg (default 4: steady-state runs; use <= 0.5 for accurate transients).\n"
      "                           Collocated: default 0.11, the OpenFOAM anchor's dt (its steady state depends on dt,\n"
      "                           as icoFoam's does)\n"
      "  --t-end T                stop at T seconds at the latest (default 15 straight, 40 cavity)\n"
      "  --steady-tol E           steady (and stop) once dP stayed within E (relative) over 5 Dh/U (default 1e-6)\n"
      "  --courant-start C0       continuation start for steady-state runs (default 0: off): steps of C0 dx / U_avg\n"
      "                           until dP holds within --start-tol over --start-window, then --courant's dt. The\n"
      "                           steady state is still the fixed point of --courant's step; the record is not a\n"
      "                           time-accurate transient. Meant for the collocated arrangement (e.g. C0 = 1)\n"
      "  --start-tol E0           relative dP band that ends the start (default 1e-4)\n"
      "  --start-window W         time span of that band in Dh / U_avg (default 1)\n"
      "  --correctors K           PISO correctors (default 2)\n"
      "  --convection upwind|tvd|linear-upwind|collocated-upwind  convection scheme (default upwind; tvd: van\n"
      "                           Leer limited; linear-upwind: unlimited second-order upwind; collocated-upwind:\n"
      "                           OpenFOAM's Gauss upwind of cell-centred U, for comparisons with icoFoam)\n"
      "  --wall quadratic|half    wall closure (default quadratic)\n"
      "  --pressure-solver mg|mic pressure preconditioner (default mg: aggregation multigrid)\n"
      "  --gradient-limiter none|cell_limited  cell gradients Gauss linear (default) or OpenFOAM's cellLimited;\n"
      "                           collocated: grad p of the momentum equation and the queries, staggered: the\n"
      "                           queries only (the flow is the same)\n"
      "  --limiter-coefficient K  cellLimited's k in [0, 1] (default 1)\n"
      "  --start sudden|exponential  inlet start-up (default sudden)\n"
      "  --inlet developed|uniform   inlet shape (default developed; uniform: plug flow, straight case from rest)\n"
      "  --nu NU                  kinematic viscosity (default 1.0023e-6, the OpenFOAM anchor's)\n"
      "  --threads T              OpenMP threads (default: OpenMP's); the program sets OMP_WAIT_POLICY=passive\n"
      "                           and GOMP_SPINCOUNT=3000 unless one of them or a binding variable is set\n"
      "  --vtk FILE               write the final fields as VTK rectilinear grid\n"
      "  --csv FILE               write the centre-plane (x = 0) slice as CSV\n"
      "  --compare-csv FILE       compare |U| at the points of an OpenFOAM anchor centre-plane CSV\n"
      "  --history FILE           write t, dP, wall time per step\n"
      "  --save-state FILE        write the final fluid state as a checkpoint (docs/checkpoint.md)\n"
      "  --load-state FILE        start from a state written by --save-state with the same grid, scheme and\n"
      "                           closure (its clock goes on: --t-end is the absolute end time); --courant\n"
      "                           may differ (the time step is not part of the state)\n"
      "  --help                   this text\n"
      "Last output line: JSON with cells, f_re (straight) or f_over_f0 (cavity), steps, physical_time_s,\n"
      "wall_time_s, steady, t_ss_1e-4_s, wall_time_to_steady_s and more.\n";
}

[[noreturn]] void fail(const std::string& m) {
  std::cerr << "duct_flow: " << m << " (see --help)\n";
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  // the pressure solve is serial: a second thread that spins through it only burns a core
  io::prefer_polite_omp_wait(argv);
  std::map<std::string, std::string> opt;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage();
      return 0;
    }
    if (a.rfind("--", 0) != 0) fail("unexpected argument '" + a + "'");
    if (i + 1 >= argc) fail("option " + a + " needs a value");
    opt[a.substr(2)] = argv[++i];
  }
  auto get = [&](const std::string& k, const std::string& def) { return opt.count(k) ? opt[k] : def; };
  const std::string kase = get("case", "");
  if (kase != "straight" && kase != "cavity") fail("--case must be straight or cavity");
  if (!opt.count("cells-per-dh")) fail("--cells-per-dh is required");
  if (!opt.count("re")) fail("--re is required");
  const int n = std::atoi(opt["cells-per-dh"].c_str());
  const double re = std::atof(opt["re"].c_str());
  const std::string arrangement = get("arrangement", "staggered");
  if (arrangement != "staggered" && arrangement != "collocated") fail("--arrangement must be staggered or collocated");
  const bool collocated = arrangement == "collocated";
  // the collocated steady state depends on dt (ddtCorr): default to the OpenFOAM anchor's dt
  const double courant = std::atof(get("courant", collocated ? "0.11" : "4").c_str());
  const double nu = std::atof(get("nu", "1.0023e-6").c_str());
  const bool straight = kase == "straight";
  const double t_end = std::atof(get("t-end", straight ? "15" : "40").c_str());
  const double steady_tol = std::atof(get("steady-tol", "1e-6").c_str());
  const double start_courant = std::atof(get("courant-start", "0").c_str());
  const double start_tol = std::atof(get("start-tol", "1e-4").c_str());
  const double start_window = std::atof(get("start-window", "1").c_str());  // in Dh / U_avg
  int threads = 1;
#ifdef _OPENMP
  if (opt.count("threads")) omp_set_num_threads(std::atoi(opt["threads"].c_str()));
  threads = omp_get_max_threads();
#endif

  const double dh = 0.02;
  const double length = 8.5 * dh;
  try {
    if (n < 1) fail("--cells-per-dh must be a positive integer");
    require_positive("duct_flow", "re", re, "");
    const double u_avg = re * nu / dh;
    const geometry::Scene scene = straight ? geometry::straight_duct(dh, 8.5) : geometry::duct_cavity();
    const double z_in = scene.domain.lo.z(), z_out = scene.domain.hi.z();

    fluid::Inlet inlet;
    const bool plug = get("inlet", "developed") == "uniform";
    inlet.shape = plug ? fluid::InletShape::uniform : fluid::InletShape::fully_developed_duct;
    inlet.u_mean = u_avg;
    inlet.start = get("start", "sudden") == "exponential" ? fluid::StartUp::exponential : fluid::StartUp::sudden;
    fluid::Piso::Params p;
    p.cell_size = dh / n;
    p.nu = nu;
    p.n_correctors = std::atoi(get("correctors", "2").c_str());
    const std::string conv = get("convection", "upwind");
    if (conv != "upwind" && conv != "tvd" && conv != "linear-upwind" && conv != "collocated-upwind")
      fail("--convection must be upwind, tvd, linear-upwind or collocated-upwind");
    p.convection = conv == "tvd"                 ? fluid::Convection::limited_linear
                   : conv == "linear-upwind"     ? fluid::Convection::linear_upwind
                   : conv == "collocated-upwind" ? fluid::Convection::collocated_upwind
                                                 : fluid::Convection::upwind;
    p.wall = get("wall", "quadratic") == "half" ? fluid::WallClosure::half_cell : fluid::WallClosure::quadratic;
    p.pressure_solver = get("pressure-solver", "mg") == "mic" ? fluid::PressureSolver::mic : fluid::PressureSolver::multigrid;
    const std::string lim = get("gradient-limiter", "none");
    if (lim != "none" && lim != "cell_limited") fail("--gradient-limiter must be none or cell_limited");
    p.gradient_limiter = lim == "cell_limited" ? fluid::GradientLimiter::cell_limited : fluid::GradientLimiter::none;
    p.limiter_coefficient = std::atof(get("limiter-coefficient", "1").c_str());
    p.max_courant = std::max(10.0, 10.0 * std::max(courant, start_courant));  // cell Courant peaks near 4 U_avg-based Courant (slot under the block)
    if (collocated && (opt.count("convection") || opt.count("wall")))
      fail("--convection and --wall apply to the staggered arrangement only (collocated: Gauss upwind and the half-cell wall gradient, as icoFoam)");
    auto run = [&](auto& solver, std::chrono::steady_clock::time_point t_setup0) {
    using Solver = std::decay_t<decltype(solver)>;
    if (straight && !plug) {
      // start from the developed profile everywhere (the anchor does the same): copy the inlet values
      const double h = p.cell_size;
      const Vec3 o = scene.domain.lo;
      std::map<std::pair<long, long>, double> prof;
      if constexpr (std::is_same_v<Solver, fluid::Piso>) {
        const auto w_in = solver.face_velocity(2);
        const auto fd = solver.face_counts(2);
        for (Index j = 0; j < fd[1]; ++j)
          for (Index i = 0; i < fd[0]; ++i) prof[{long(i), long(j)}] = w_in[static_cast<std::size_t>(i + fd[0] * j)];
      } else {
        for (const auto& [c, w] : solver.inlet_speeds()) {
          const auto a = solver.grid().ijk(c);
          prof[{long(a[0]), long(a[1])}] = w;
        }
      }
      solver.set_velocity([&](const Vec3& x) {
        const long i = std::lround((x.x() - o.x()) / h - 0.5), j = std::lround((x.y() - o.y()) / h - 0.5);
        auto it = prof.find({i, j});
        return Vec3(0.0, 0.0, it == prof.end() ? 0.0 : it->second);
      });
    }
    if (opt.count("load-state")) {
      checkpoint::Reader r(opt["load-state"]);
      solver.load_state(r);
      r.finish();
    }
    const double t_start = solver.time();
    const double setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_setup0).count();
    const double dt = courant * p.cell_size / u_avg;
    // optional continuation start: larger steps until dP settles, then dt (the fixed point wanted)
    analysis::ContinuationStart sched(analysis::ContinuationStart::Params{
        dt, start_courant * p.cell_size / u_avg, start_tol, start_window * dh / u_avg});
    std::cout << "duct_flow: case " << kase << ", " << n << " cells/Dh, Re " << re << ", U_avg " << u_avg
              << " m/s, fluid cells " << solver.grid().fluid_count() << ", dt " << dt << " s (setup " << setup_s
              << " s)" << (opt.count("load-state") ? ", from the state at t = " + std::to_string(solver.time()) + " s" : "")
              << "\n";

    analysis::SteadyStateDetector det(analysis::SteadyStateDetector::Params{5.0 * dh / u_avg, steady_tol});
    std::vector<double> wall_at, cpu_at, rec_t, rec_dp;  // every step, both phases
    double max_div = 0.0, max_co = 0.0;
    bool steady = false;
    long piters = 0;
    std::ofstream hist;
    if (opt.count("history")) hist.open(opt["history"]);
    hist.precision(10);  // dP to 1e-10 relative: the default 6 digits hide changes below 1e-5
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    while (solver.time() < t_end - 0.5 * sched.dt()) {
      const bool start_step = sched.in_start();
      max_co = std::max(max_co, solver.courant_number(sched.dt()));
      solver.step(sched.dt());
      piters += solver.last_pressure_iterations();
      max_div = std::max(max_div, solver.last_divergence());
      const double dp = analysis::pressure_drop(solver, 2, z_in, z_out);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      wall_at.push_back(wall);
      rec_t.push_back(solver.time());
      rec_dp.push_back(dp);
      cpu_at.push_back(double(std::clock() - c0) / CLOCKS_PER_SEC);
      if (hist) hist << solver.time() << ' ' << dp << ' ' << wall << '\n';
      if (solver.steps() % 50 == 0)
        std::cout << "  step " << solver.steps() << " t " << solver.time() << " dP " << dp << " p-iters "
                  << solver.last_pressure_iterations() << " sweeps " << solver.last_momentum_sweeps() << "\n";
      if (start_step) {
        if (sched.add(solver.time(), dp))
          std::cout << "  step " << solver.steps() << " t " << solver.time() << " dP " << dp
                    << ": continuation start settled, dt " << dt << " s from here on\n";
        continue;  // the steady test starts with the target dt
      }
      if (det.add(solver.time(), dp)) {
        steady = true;
        break;
      }
    }
    const double wall_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (sched.in_start())
      std::cerr << "duct_flow: warning: the continuation start did not settle before --t-end; the result is the\n"
                   "  state after " << sched.start_steps() << " start steps of " << sched.dt()
                << " s, not the fixed point of dt = " << dt << " s (raise --t-end or --start-tol)\n";
    const auto& dps = rec_dp;
    const double dp_end = dps.back();
    const std::size_t iss = analysis::steady_index(dps, 1e-4);
    const std::size_t iss3 = analysis::steady_index(dps, 1e-3);
    const double t_ss = iss < dps.size() ? rec_t[iss] : -1.0;
    const double wall_ss = iss < dps.size() ? wall_at[iss] : -1.0;
    const double cpu_ss = iss < dps.size() ? cpu_at[iss] : -1.0;
    const double f = analysis::friction_factor(dp_end, dh, length, u_avg);
    const double dp_first_cell = [&] {
      // the anchor's definition: first-cell layer mean at the inlet (zero-gradient p)
      return analysis::mean_pressure_on_plane(solver, 2, z_in + 0.5 * p.cell_size);
    }();
    const double f_cell = analysis::friction_factor(dp_first_cell, dh, length, u_avg);
    // spanwise (x) asymmetry of the final state: largest |U(x) - mirror(U)(x_m)| over fluid cells / U_avg
    // (the scenes are mirror-symmetric in x; a symmetric steady state gives round-off)
    const double asym = [&] {
      const fluid::Grid& g = solver.grid();
      double m = 0.0;
      for (Index c = 0; c < g.size(); ++c) {
        if (!g.is_fluid(c)) continue;
        const auto a = g.ijk(c);
        const Index cm = g.index(g.count(0) - 1 - a[0], a[1], a[2]);
        const Vec3 u = solver.cell_velocity(c), v = solver.cell_velocity(cm);
        m = std::max({m, std::abs(u.x() + v.x()), std::abs(u.y() - v.y()), std::abs(u.z() - v.z())});
      }
      return m / u_avg;
    }();

    if (opt.count("save-state")) {
      checkpoint::Writer w;
      solver.save_state(w);
      w.write_file(opt["save-state"]);
    }
    if (opt.count("vtk")) io::write_grid_vtk(opt["vtk"], solver);
    if (opt.count("csv")) io::write_centre_plane_csv(opt["csv"], solver, 0, 0.0, u_avg);
    std::ostringstream extra;
    if (opt.count("compare-csv")) {
      const auto cmp = io::compare_anchor_csv(opt["compare-csv"], solver, u_avg, dh, Vec3(-0.5 * dh, 0.0, z_in));
      extra << ", \"csv_points\": " << cmp.points << ", \"csv_max_diff_over_uavg\": " << cmp.max_diff
            << ", \"csv_mean_diff_over_uavg\": " << cmp.mean_diff;
      std::cout << "centre-plane |U| vs " << opt["compare-csv"] << ": " << cmp.points << " points, max diff "
                << cmp.max_diff << " U_avg at anchor (x, y, z) = (" << cmp.max_at.transpose() << ") Dh, mean diff " << cmp.mean_diff << " U_avg\n";
    }

    std::ostringstream js;
    js.precision(8);
    js << "{\"case\": \"" << kase << "\", \"arrangement\": \"" << arrangement << "\", \"cells_per_dh\": " << n << ", \"re\": " << re
       << ", \"cells\": " << solver.grid().fluid_count() << ", \"gradient_limiter\": \"" << lim
       << "\", \"limiter_coefficient\": " << p.limiter_coefficient << ", ";
    if (straight) js << "\"f_re\": " << f * re << ", \"f_re_first_cell\": " << f_cell * re << ", ";
    else js << "\"f_over_f0\": " << f * re / analysis::square_duct_f_re << ", \"f_over_f0_first_cell\": "
            << f_cell * re / analysis::square_duct_f_re << ", ";
    js << "\"dp\": " << dp_end << ", \"dp_first_cell\": " << dp_first_cell << ", \"steps\": " << solver.steps() << ", \"dt\": " << dt
       << ", \"courant_start\": " << start_courant << ", \"start_steps\": " << sched.start_steps()
       << ", \"start_settled\": " << (start_courant > 0.0 && sched.in_start() ? "false" : "true")
       << ", \"start_time_s\": " << t_start << ", \"physical_time_s\": " << solver.time() << ", \"wall_time_s\": " << wall_total
       << ", \"steady\": " << (steady ? "true" : "false") << ", \"t_ss_1e-4_s\": " << t_ss
       << ", \"t_ss_1e-3_s\": " << (iss3 < dps.size() ? rec_t[iss3] : -1.0)
       << ", \"steps_to_steady\": " << (iss < dps.size() ? long(iss) + 1 : -1)
       << ", \"wall_time_to_steady_s\": " << wall_ss << ", \"cpu_time_to_steady_s\": " << cpu_ss
       << ", \"cpu_time_s\": " << cpu_at.back() << ", \"max_divergence\": " << max_div
       << ", \"max_courant\": " << max_co << ", \"pressure_iterations\": " << piters
       << ", \"setup_s\": " << setup_s << ", \"x_asymmetry_over_uavg\": " << asym
       << ", \"threads\": " << threads << ", \"omp_wait\": \"" << io::omp_wait_description() << "\"" << extra.str() << "}";
    std::cout << js.str() << std::endl;
    };
    const auto t_setup0 = std::chrono::steady_clock::now();
    if (collocated) {
      fluid::CollocatedPiso::Params cp;
      cp.cell_size = p.cell_size;
      cp.nu = p.nu;
      cp.n_correctors = p.n_correctors;
      cp.pressure_solver = p.pressure_solver;
      cp.max_courant = p.max_courant;
      cp.gradient_limiter = p.gradient_limiter;
      cp.limiter_coefficient = p.limiter_coefficient;
      fluid::CollocatedPiso solver(scene, inlet, cp);
      run(solver, t_setup0);
    } else {
      fluid::Piso solver(scene, inlet, p);
      run(solver, t_setup0);
    }
  } catch (const std::exception& e) {
    std::cerr << "duct_flow: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

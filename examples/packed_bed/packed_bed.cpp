// SPDX-License-Identifier: MIT
// packed_bed: the dense-bed validations (docs/packed_bed.md). A square column of 1.4 mm glass beads
// in water with an upward flow from a uniform inlet at the bottom:
//   --run ergun         the settled bed held fixed (dem::FrozenBed) at a sweep of superficial
//                       velocities up to half of u_mf, with each of four drag laws: the pressure drop
//                       against Ergun's equation at the bed's measured porosity and against what
//                       the law predicts for a uniform bed at that porosity;
//   --run fluidisation  the beads free, the velocity ramped slowly up through u_mf and back down:
//                       the pressure drop and bed height against velocity, u_mf against Wen & Yu,
//                       the expanded bed against Richardson & Zaki.
// Both write summary.json, CSV tables and PNG plots (gnuplot) into --out.
//
// Usage: packed_bed --out DIR [--run ergun|fluidisation] [--config FILE.json] [--threads T]
//                   [key=value ...]                                       (--help lists every key)
//
// Model choices are types chosen once at the edge (fluid arrangement x drag law); every other
// switch is a value of the configuration.
#include "settings.hpp"
#include "setup.hpp"

#include <cfddem/analysis/friction_factor.hpp>
#include <cfddem/analysis/packed_bed.hpp>
#include <cfddem/dem/frozen_bed.hpp>
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/fluid/inlet_schedule.hpp>
#include <cfddem/io/omp_wait.hpp>
#include <cfddem/io/particles_csv.hpp>
#include <cfddem/io/progress.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace packed_bed {

using cfddem::examples::json;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

/// Bed measures of a bead state: solid volume, height above the distributor, mean porosity.
struct BedState {
  double solid_volume = 0.0, height = 0.0, porosity = 0.0;
};
BedState bed_state(const Vec3Field& x, const ScalarField& r, const Column& k) {
  BedState b;
  for (Index p = 0; p < r.size(); ++p) b.solid_volume += 4.0 / 3.0 * pi * r[p] * r[p] * r[p];
  b.height = analysis::bed_height(x, r, 1, k.y_d, k.area(), 0.25 * k.d);
  b.porosity = b.height > 0.0 ? 1.0 - b.solid_volume / (k.area() * b.height) : NAN;
  return b;
}

void run_gnuplot(const std::string& dir, const std::string& script) {
  const std::string cmd = "cd '" + dir + "' && gnuplot " + script + " 2>gnuplot.log";
  if (std::system(cmd.c_str()) != 0)
    std::fprintf(stderr, "packed_bed: gnuplot failed or is missing (see %s/gnuplot.log); %s kept\n", dir.c_str(),
                 script.c_str());
}

/// The fill (seeded insertion and settling), written as bed.csv.
void fill_column(Engine& engine, const Configuration& c, const Column& k, const std::string& dir, double& wall) {
  const auto t0 = Clock::now();
  const dem::FillReport rep = fill(engine, c, k);
  wall = seconds_since(t0);
  std::fprintf(stderr, "packed_bed: filled %lld of %lld beads in %.1f s (%.3f s simulated)\n",
               static_cast<long long>(engine.particle_count()), static_cast<long long>(rep.requested), wall,
               rep.simulated_time);
  io::write_particles_csv(dir + "/bed.csv", engine.particles());
}

/// The porosity against the distance from the side walls: the beads themselves (lattice sampled)
/// and the void-fraction model's cells, over the bed's interior layers.
void write_wall_profiles(const std::string& dir, const Vec3Field& x, const ScalarField& r, const Column& k,
                         const BedState& b, const ScalarField& eps_cells) {
  const double margin = std::min(2.0 * k.d, 0.25 * b.height);
  const double lo = k.y_d + margin, hi = k.y_d + b.height - margin;
  const analysis::WallProfile w = analysis::wall_void_fraction_profile(
      x, r, 1, Vec3(0.0, 0.0, 0.0), Vec3(k.width, 0.0, k.width), lo, hi, 0.125 * k.d, k.d / 20.0);
  std::ofstream o(dir + "/wall_porosity.csv");
  o << "distance_over_d,void_fraction_beads\n";
  o.precision(6);
  for (std::size_t q = 0; q < w.distance.size(); ++q) o << w.distance[q] / k.d << ',' << w.void_fraction[q] << '\n';
  // cell rings: ring m holds the cells m cells in from the nearest side wall
  // the fluid grid: cells of h from the origin, flat index i + nx (j + ny k)
  const Index nx = static_cast<Index>(std::llround(k.width / k.h)), ny = static_cast<Index>(std::llround(k.top / k.h)),
              nz = nx;
  const Index rings = (std::min(nx, nz) + 1) / 2;
  std::vector<double> sum(static_cast<std::size_t>(rings), 0.0);
  std::vector<int> cnt(static_cast<std::size_t>(rings), 0);
  for (Index j = 0; j < ny; ++j) {
    const double yc = (j + 0.5) * k.h;
    if (yc - 0.5 * k.h < lo - 1e-12 || yc + 0.5 * k.h > hi + 1e-12) continue;  // whole cells in the layer
    for (Index kk = 0; kk < nz; ++kk)
      for (Index i = 0; i < nx; ++i) {
        const Index m = std::min({i, nx - 1 - i, kk, nz - 1 - kk});
        sum[static_cast<std::size_t>(m)] += eps_cells[i + nx * (j + ny * kk)];
        ++cnt[static_cast<std::size_t>(m)];
      }
  }
  std::ofstream oc(dir + "/cell_ring_porosity.csv");
  oc << "distance_over_d,void_fraction_cells\n";
  oc.precision(6);
  for (Index m = 0; m < rings; ++m)
    if (cnt[static_cast<std::size_t>(m)] > 0)
      oc << (m + 0.5) * k.h / k.d << ',' << sum[static_cast<std::size_t>(m)] / cnt[static_cast<std::size_t>(m)]
         << '\n';
}

// ---------------------------------------------------------------------------------------------
// --run ergun

/// One fixed-bed point: the steady pressure drop at superficial velocity u with drag law Drag.
struct FixedPoint {
  double dp = NAN;           ///< p(y_d) - p(bed top + one cell) [Pa]
  double bed_force = NAN;    ///< sum over beads of drag + pressure-gradient force, along y [N]
  double bed_drag = NAN;     ///< the drag alone [N]
  double momentum_error = NAN;
  int steps = 0;
  bool steady = false;
  ScalarField eps_cells;
  double eps_at_beads = NAN;  ///< mean void fraction the beads see (interpolated from the cells)
};

template <class Fluid, class Drag>
FixedPoint fixed_point(const Configuration& c, const Column& k, const Vec3Field& x, const ScalarField& r,
                       const ScalarField& m, double u, double y_above, bool print_advice) {
  fluid::Inlet in;
  in.shape = fluid::InletShape::uniform;
  in.u_mean = u;
  in.start = fluid::StartUp::sudden;  // steady state wanted; the bed's response time is a few ms
  Fluid fl(k.fluid_scene, in, fluid_params<Fluid>(c, k));
  const double dt = c.num("ergun_dt_fluid");
  dem::FrozenBed bed(x, r, m, dt);
  coupling::CouplerParams cp;
  cp.dt_fluid = dt;
  cp.eps_min = c.num("eps_min");
  cp.print_advice = print_advice;
  coupling::Coupler<Fluid, dem::FrozenBed, FixedForces<Drag>, void_fraction::Divided> sim(fl, bed, cp);
  sim.initialize();
  fl.initialize_void_fraction();
  const double rho = c.num("rho_f"), tol = c.num("ergun_steady_tol");
  const int max_steps = c.int_value("ergun_max_steps");
  FixedPoint fp;
  double last = NAN;
  for (int s = 1; s <= max_steps; ++s) {
    sim.step();
    const double dp = rho * analysis::pressure_drop(fl, 1, k.y_d, y_above);
    if (!std::isfinite(dp))
      throw NumericalError("packed_bed: non-finite pressure drop at step " + std::to_string(s) + " (u = " +
                           std::to_string(u) + " m/s, " + std::string(Drag::name) + ")");
    fp.steps = s;
    fp.dp = dp;
    if (s >= 10 && std::abs(dp - last) < tol * std::abs(dp)) {
      fp.steady = true;
      break;
    }
    last = dp;
  }
  fp.bed_force = bed.total_fluid_force().y();
  fp.bed_drag = bed.total_drag().y();
  fp.momentum_error = sim.balance().momentum_error();
  fp.eps_cells = sim.void_fraction();
  fp.eps_at_beads = sim.particle_void_fraction().mean();
  return fp;
}

template <class Fluid>
json run_ergun(const Configuration& c, const std::string& dir) {
  const auto wall0 = Clock::now();
  const Column k = column(c);
  const analysis::BedMaterials bm = bed_materials(c);
  Engine engine(k.dem_scene, materials(c), engine_params(c));
  double fill_wall = 0.0;
  fill_column(engine, c, k, dir, fill_wall);
  const Vec3Field x = engine.positions();
  const ScalarField r = engine.radii(), m = engine.masses();
  const BedState b = bed_state(x, r, k);
  double top = k.y_d;
  for (Index p = 0; p < r.size(); ++p) top = std::max(top, x(1, p) + r[p]);
  const double y_above = top + k.h;  // a plane clear of the bed
  if (y_above > k.top - 0.5 * k.h)
    throw InvalidArgument("packed_bed: the settled bed reaches " + std::to_string(1e3 * top) +
                          " mm, within a cell of the outlet at " + std::to_string(1e3 * k.top) +
                          " mm; raise column_cells (now " + std::to_string(c.int_value("column_cells")) + ")");
  const double u_mf = analysis::wen_yu_u_mf(bm);
  std::fprintf(stderr, "packed_bed: bed of %lld beads, height %.2f mm (%.1f d), porosity %.4f; u_mf (Wen & Yu) %.5f m/s\n",
               static_cast<long long>(r.size()), 1e3 * b.height, b.height / k.d, b.porosity, u_mf);

  const int n = c.int_value("ergun_points");
  const double lo = c.num("ergun_u_min"), hi = c.num("ergun_u_max");
  if (n > 1 && !(hi > lo))
    throw InvalidArgument("packed_bed: ergun_u_max = " + std::to_string(hi) + " must exceed ergun_u_min = " +
                          std::to_string(lo) + " for a sweep of several points");
  std::vector<double> us;
  for (int q = 0; q < n; ++q) us.push_back(u_mf * (n == 1 ? lo : lo * std::pow(hi / lo, double(q) / (n - 1))));

  const std::vector<std::string> laws = {"koch_hill_ladd", "di_felice", "gidaspow", "beetstra"};
  std::ofstream csv(dir + "/ergun.csv");
  csv << "law,u_superficial,re_p,dp_sim,dp_ergun,dp_law_uniform,error_vs_ergun_pct,error_vs_law_pct,bed_force,"
         "dp_times_area,force_balance_error_pct,momentum_error,steps,steady\n";
  csv.precision(8);
  json err_ergun = json::object(), err_law = json::object(), dp_json = json::object(), bal_json = json::object();
  io::Progress progress("packed_bed ergun", double(laws.size() * us.size()), stderr, 10.0);
  int done = 0;
  bool all_steady = true;
  ScalarField eps_cells;
  double eps_at_beads = NAN;
  const auto sweep0 = Clock::now();
  for (const std::string& law : laws) {
    json e1 = json::array(), e2 = json::array(), d1 = json::array(), bl = json::array();
    for (double u : us) {
      FixedPoint fp;
      double dp_law = NAN;
      const bool first = done == 0;
      if (law == "koch_hill_ladd") {
        fp = fixed_point<Fluid, drag::KochHillLadd>(c, k, x, r, m, u, y_above, first);
        dp_law = analysis::uniform_bed_pressure_gradient(drag::KochHillLadd{}, u, b.porosity, bm) * b.height;
      } else if (law == "di_felice") {
        fp = fixed_point<Fluid, drag::DiFelice>(c, k, x, r, m, u, y_above, first);
        dp_law = analysis::uniform_bed_pressure_gradient(drag::DiFelice{}, u, b.porosity, bm) * b.height;
      } else if (law == "gidaspow") {
        fp = fixed_point<Fluid, drag::Gidaspow>(c, k, x, r, m, u, y_above, first);
        dp_law = analysis::uniform_bed_pressure_gradient(drag::Gidaspow{}, u, b.porosity, bm) * b.height;
      } else {
        fp = fixed_point<Fluid, drag::Beetstra>(c, k, x, r, m, u, y_above, first);
        dp_law = analysis::uniform_bed_pressure_gradient(drag::Beetstra{}, u, b.porosity, bm) * b.height;
      }
      if (first) eps_cells = fp.eps_cells, eps_at_beads = fp.eps_at_beads;
      all_steady = all_steady && fp.steady;
      const double dp_erg = analysis::ergun_pressure_gradient(u, b.porosity, bm) * b.height;
      const double e_erg = 100.0 * (fp.dp / dp_erg - 1.0), e_law = 100.0 * (fp.dp / dp_law - 1.0);
      const double bal = 100.0 * (fp.bed_force / (fp.dp * k.area()) - 1.0);
      csv << law << ',' << u << ',' << bm.rho_f * u * bm.d / bm.mu << ',' << fp.dp << ',' << dp_erg << ',' << dp_law
          << ',' << e_erg << ',' << e_law << ',' << fp.bed_force << ',' << fp.dp * k.area() << ',' << bal << ','
          << fp.momentum_error << ',' << fp.steps << ',' << (fp.steady ? 1 : 0) << '\n';
      e1.push_back(num(e_erg));
      e2.push_back(num(e_law));
      d1.push_back(num(fp.dp));
      bl.push_back(num(bal));
      char note[160];
      std::snprintf(note, sizeof note, "%s u %.5f m/s: dp %.3f Pa (Ergun %.3f, law %.3f), %d steps", law.c_str(), u,
                    fp.dp, dp_erg, dp_law, fp.steps);
      progress.update(++done, note);
    }
    err_ergun[law] = e1;
    err_law[law] = e2;
    dp_json[law] = d1;
    bal_json[law] = bl;
  }
  csv.close();
  const double sweep_wall = seconds_since(sweep0);
  {
    std::ofstream o(dir + "/ergun_line.csv");  // Ergun at the bed's porosity, for the plot
    o << "u_superficial,dp_ergun\n";
    o.precision(8);
    for (int q = 0; q <= 100; ++q) {
      const double u = 0.01 * q * 1.05 * us.back();
      o << u << ',' << analysis::ergun_pressure_gradient(u, b.porosity, bm) * b.height << '\n';
    }
  }
  write_wall_profiles(dir, x, r, k, b, eps_cells);
  {
    std::ofstream o(dir + "/cell_void_fraction.csv");  // the divided model's field, cell by cell
    o << "i,j,k,y_centre,void_fraction\n";
    o.precision(8);
    const Index nx = static_cast<Index>(std::llround(k.width / k.h)), ny = static_cast<Index>(std::llround(k.top / k.h));
    for (Index q = 0; q < eps_cells.size(); ++q) {
      const Index i = q % nx, j = (q / nx) % ny, kk = q / (nx * ny);
      o << i << ',' << j << ',' << kk << ',' << (j + 0.5) * k.h << ',' << eps_cells[q] << '\n';
    }
  }
  if (c.flag("plots")) {
    std::ofstream gp(dir + "/plot.gp");
    gp << "# gnuplot script of packed_bed --run ergun (run: gnuplot plot.gp in this folder)\n"
          "set terminal pngcairo size 900,600 noenhanced font ',11'\nset datafile separator ','\nset grid\n"
          "set key top left\nset output 'pressure_drop.png'\n"
          "set title 'Fixed bed: pressure drop against superficial velocity (eps = "
       << b.porosity << ")'\nset xlabel 'u [m/s]'; set ylabel 'dp [Pa]'\n"
          "plot 'ergun_line.csv' using 1:2 every ::1 with lines lw 2 lc rgb 'black' title 'Ergun', \\\n";
    const char* pts[4] = {"7", "5", "9", "11"};
    for (std::size_t l = 0; l < laws.size(); ++l)
      gp << "     'ergun.csv' using (strcol(1) eq '" << laws[l] << "' ? $2 : 1/0):4 every ::1 with points pt " << pts[l]
         << " ps 1.3 title '" << laws[l] << "'" << (l + 1 < laws.size() ? ", \\\n" : "\n");
    gp << "set output 'ergun_error.png'\nset title 'Pressure drop against Ergun at the bed porosity'\n"
          "set logscale x; set ylabel '(dp - dp_Ergun) / dp_Ergun [%]'\nplot ";
    for (std::size_t l = 0; l < laws.size(); ++l)
      gp << "'ergun.csv' using (strcol(1) eq '" << laws[l] << "' ? $2 : 1/0):7 every ::1 with linespoints pt " << pts[l]
         << " title '" << laws[l] << "'" << (l + 1 < laws.size() ? ", " : "\n");
    gp << "unset logscale x\nset output 'wall_porosity.png'\nset title 'Porosity against the distance from the side walls'\n"
          "set xlabel 'distance / d'; set ylabel 'void fraction'; set key top right\n"
          "plot 'wall_porosity.csv' using 1:2 every ::1 with lines lw 2 title 'beads (lattice sampled)', "
          "'cell_ring_porosity.csv' using 1:2 every ::1 with linespoints pt 7 ps 1.5 title 'fluid cells (divided model)'\n";
    gp.close();
    run_gnuplot(dir, "plot.gp");
  }
  json sum;
  sum["run"] = "ergun";
  sum["fluid"] = std::string(Fluid::name);
  sum["particles"] = static_cast<long long>(r.size());
  sum["bed_porosity"] = num(b.porosity);
  sum["bed_height_m"] = num(b.height);
  sum["mean_void_fraction_at_beads"] = num(eps_at_beads);
  sum["u_mf_measured"] = nullptr;  // the fixed bed does not fluidise
  sum["u_mf_wen_yu"] = u_mf;
  sum["u_mf_ergun_at_bed_porosity"] = analysis::ergun_u_mf(b.porosity, bm);
  sum["velocities_m_per_s"] = us;
  sum["ergun_error_pct"] = err_ergun;
  sum["uniform_law_error_pct"] = err_law;
  sum["pressure_drop_pa"] = dp_json;
  sum["force_balance_error_pct"] = bal_json;
  sum["all_steady"] = all_steady;
  sum["fill_wall_time_s"] = fill_wall;
  sum["sweep_wall_time_s"] = sweep_wall;
  sum["wall_time_s"] = seconds_since(wall0);
  return sum;
}

// ---------------------------------------------------------------------------------------------
// --run fluidisation

struct Sample {
  double t, u, dp, height, porosity, ke;
  bool up;
  double support;  ///< the fluid's force on the beads (drag, pressure gradient, buoyancy) over their weight
};

template <class Fluid, class Drag>
json run_fluidisation(const Configuration& c, const std::string& dir) {
  const auto wall0 = Clock::now();
  const Column k = column(c);
  const analysis::BedMaterials bm = bed_materials(c);
  Engine filled(k.dem_scene, materials(c), engine_params(c));
  double fill_wall = 0.0;
  fill_column(filled, c, k, dir, fill_wall);
  // The coupled run starts a fresh engine at the fluid's t = 0 with the settled beads at rest (the
  // coupler refuses clocks that differ), as a rerun from bed.csv would.
  Engine engine(k.dem_scene, materials(c), engine_params(c));
  engine.add_particles(0, filled.radii(), filled.positions());
  const BedState b0 = bed_state(engine.positions(), engine.radii(), k);
  const double u_mf = analysis::wen_yu_u_mf(bm), peak = c.num("ramp_peak") * u_mf;
  const double t_up = c.num("ramp_up_time"), t_hold = c.num("ramp_hold_time"), t_down = c.num("ramp_down_time");
  const double t_end = t_up + t_hold + t_down;
  fluid::Inlet in;
  in.shape = fluid::InletShape::uniform;
  in.u_mean = peak;
  in.start = fluid::StartUp::scheduled;
  in.schedule = fluid::InletSchedule(t_hold > 0.0 ? std::vector<std::pair<double, double>>{{0.0, 0.0}, {t_up, 1.0}, {t_up + t_hold, 1.0}, {t_end, 0.0}}
                                                  : std::vector<std::pair<double, double>>{{0.0, 0.0}, {t_up, 1.0}, {t_end, 0.0}});
  Fluid fl(k.fluid_scene, in, fluid_params<Fluid>(c, k));
  coupling::CouplerParams cp;
  cp.dt_fluid = c.int_value("coupling_interval") * c.num("dt_dem");
  cp.eps_min = c.num("eps_min");
  force::Buoyancy::Params bp;
  bp.gravity = Vec3(0.0, -c.num("gravity"), 0.0);
  const FreeForces<Drag> forces(Drag{}, force::PressureGradient<false>{}, force::Buoyancy(bp));
  coupling::Coupler<Fluid, Engine, FreeForces<Drag>, void_fraction::Divided> sim(fl, engine, cp, forces);
  sim.initialize();
  fl.initialize_void_fraction();
  std::fprintf(stderr,
               "packed_bed: fluidisation, %s fluid, %s drag, %lld beads, bed %.2f mm at porosity %.4f; u_mf (Wen & Yu) "
               "%.5f m/s, ramp 0 -> %.5f m/s in %.2f s, hold %.2f s, down in %.2f s; coupling every %d DEM steps\n",
               std::string(Fluid::name).c_str(), std::string(Drag::name).c_str(),
               static_cast<long long>(engine.particle_count()), 1e3 * b0.height, b0.porosity, u_mf, peak, t_up, t_hold,
               t_down, sim.interval());

  const double rho = c.num("rho_f"), dts = c.num("sample_interval");
  std::vector<Sample> samples;
  std::ofstream csv(dir + "/fluidisation.csv");
  csv << "time,u_superficial_mean,branch,dp_mean,bed_height,bed_porosity,bed_kinetic_energy,fluid_support\n";
  csv.precision(8);
  io::Progress progress("packed_bed fluidisation", t_end, stderr, 5.0);
  double next = dts;
  const auto run0 = Clock::now();
  std::string failure;
  try {
    // The pressure drop of a moving bed carries the fluid's response to d eps/dt from step to step;
    // each sample is its mean over the coupling steps of the sample interval (u its mean too).
    double dp_sum = 0.0, u_sum = 0.0, support_sum = 0.0, weight_total = 0.0;
    for (Index p = 0; p < engine.particle_count(); ++p) weight_total += engine.masses()[p] * c.num("gravity");
    int n_sum = 0;
    while (sim.time() < t_end - 0.5 * sim.dt()) {
      sim.step();
      dp_sum += rho * analysis::pressure_drop(fl, 1, k.y_d, k.top);
      u_sum += peak * in.schedule(sim.time());
      {
        // the fluid's share of the bed's support: beta (u_f - v) + explicit forces, along y
        const ScalarField& beta = sim.beta();
        const Vec3Field &uf = sim.fluid_velocity(), &fe = sim.explicit_force(), &v = engine.velocities();
        double fy = 0.0;
        for (Index p = 0; p < engine.particle_count(); ++p) fy += beta[p] * (uf(1, p) - v(1, p)) + fe(1, p);
        support_sum += fy / weight_total;
      }
      ++n_sum;
      if (sim.time() < next - 0.5 * sim.dt()) continue;
      next += dts;
      const BedState b = bed_state(engine.positions(), engine.radii(), k);
      Sample q{sim.time(), u_sum / n_sum, dp_sum / n_sum, b.height, b.porosity, engine.kinetic_energy(),
               sim.time() <= t_up + 0.5 * t_hold, support_sum / n_sum};
      dp_sum = u_sum = support_sum = 0.0;
      n_sum = 0;
      if (!std::isfinite(q.dp) || !std::isfinite(q.ke))
        throw NumericalError("packed_bed: non-finite pressure drop or bed kinetic energy at t = " + std::to_string(q.t) + " s");
      csv << q.t << ',' << q.u << ',' << (q.up ? "up" : "down") << ',' << q.dp << ',' << q.height << ',' << q.porosity
          << ',' << q.ke << ',' << q.support << '\n';
      samples.push_back(q);
      char note[160];
      std::snprintf(note, sizeof note, "u %.5f m/s, dp %.2f Pa, H %.2f mm", q.u, q.dp, 1e3 * q.height);
      progress.update(q.t, note);
    }
  } catch (const std::exception& e) {
    failure = e.what();
    std::fprintf(stderr, "\npacked_bed: the coupled run broke down at t = %.4f s: %s\n", sim.time(), e.what());
  }
  csv.close();
  const double run_wall = seconds_since(run0);

  // ---- analyses ----
  const double weight = analysis::buoyant_weight_per_area(b0.solid_volume, k.area(), bm);
  double plateau = 0.0, support = 0.0;
  int np = 0;
  std::vector<double> ud, dpd, uu, dpu;
  for (const Sample& q : samples) {
    if (q.u >= 0.8 * peak) plateau += q.dp, support += q.support, ++np;
    (q.up ? uu : ud).push_back(q.u);
    (q.up ? dpu : dpd).push_back(q.dp);
  }
  plateau = np ? plateau / np : NAN;
  support = np ? support / np : NAN;
  auto umf_of = [&](const std::vector<double>& u, const std::vector<double>& dp) -> double {
    try {
      return std::isfinite(plateau) && plateau > 0.0 ? analysis::u_mf_from_curve(u, dp, plateau) : NAN;
    } catch (const InvalidArgument& e) {
      std::fprintf(stderr, "packed_bed: no u_mf from the curve: %s\n", e.what());
      return NAN;
    }
  };
  const double u_mf_down = umf_of(ud, dpd), u_mf_up = umf_of(uu, dpu);
  // Richardson-Zaki on the fluidised samples of the way down (u above 1.2 u_mf measured)
  const analysis::RichardsonZaki rz = analysis::richardson_zaki(bm, k.width);
  double dev = 0.0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  int nrz = 0;
  for (const Sample& q : samples) {
    if (q.up || !std::isfinite(u_mf_down) || q.u < 1.2 * u_mf_down || !(q.porosity > 0.0 && q.porosity < 1.0)) continue;
    const double e_rz = rz.void_fraction(q.u);
    dev += q.porosity - e_rz;
    const double lx = std::log(q.porosity), ly = std::log(q.u);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
    ++nrz;
  }
  const double rz_mean_dev = nrz ? dev / nrz : NAN;
  const double n_fit = nrz >= 3 ? (nrz * sxy - sx * sy) / (nrz * sxx - sx * sx) : NAN;
  {
    std::ofstream o(dir + "/model_lines.csv");  // Ergun at the settled porosity, the plateau, Richardson-Zaki height
    o << "u_superficial,dp_ergun,dp_buoyant_weight,bed_height_rz\n";
    o.precision(8);
    for (int q = 1; q <= 200; ++q) {
      const double u = 0.005 * q * 1.05 * peak;
      const double h_rz = u < rz.u_i ? b0.solid_volume / (k.area() * (1.0 - rz.void_fraction(u))) : NAN;
      o << u << ',' << analysis::ergun_pressure_gradient(u, b0.porosity, bm) * b0.height << ',' << weight << ',';
      if (std::isfinite(h_rz)) o << h_rz;
      o << '\n';
    }
  }
  const BedState b_end = bed_state(engine.positions(), engine.radii(), k);
  if (c.flag("plots")) {
    std::ofstream gp(dir + "/plot.gp");
    gp << "# gnuplot script of packed_bed --run fluidisation (run: gnuplot plot.gp in this folder)\n"
          "set terminal pngcairo size 900,600 noenhanced font ',11'\nset datafile separator ','\nset grid\n"
          "set key bottom right\nset output 'pressure_drop.png'\n"
          "set title 'Fluidisation: pressure drop against superficial velocity'\n"
          "set xlabel 'u [m/s]'; set ylabel 'dp [Pa]'\nset xrange [0:"
       << 1.05 * peak << "]; set yrange [0:" << 1.4 * weight
       << "]\n"
          "plot 'model_lines.csv' using 1:2 every ::1 with lines lw 2 lc rgb 'black' title 'Ergun (settled bed)', \\\n"
          "     'model_lines.csv' using 1:3 every ::1 with lines dt 2 lc rgb 'black' title 'buoyant weight / area', \\\n"
          "     'fluidisation.csv' using (strcol(3) eq 'up' ? $2 : 1/0):4 every ::1 with points pt 7 ps 0.6 title 'rising u', \\\n"
          "     'fluidisation.csv' using (strcol(3) eq 'down' ? $2 : 1/0):4 every ::1 with points pt 6 ps 0.8 title 'falling u'"
       << (std::isfinite(u_mf_down) ? ", \\\n     '+' using (" + std::to_string(u_mf_down) + "):(" + std::to_string(weight) +
                                           ") with points pt 3 ps 3 lc rgb 'red' title 'u_mf measured'"
                                     : std::string())
       << (", \\\n     '+' using (" + std::to_string(u_mf) + "):(" + std::to_string(weight) +
           ") with points pt 2 ps 3 lc rgb 'blue' title 'u_mf Wen & Yu'\n")
       << "set output 'bed_height.png'\nset title 'Bed height against superficial velocity'\n"
          "set ylabel 'H [mm]'; set yrange [*:*]; set key top left\n"
          "plot 'model_lines.csv' using 1:($4*1000) every ::1 with lines lw 2 lc rgb 'black' title 'Richardson-Zaki', \\\n"
          "     'fluidisation.csv' using (strcol(3) eq 'up' ? $2 : 1/0):($5*1000) every ::1 with points pt 7 ps 0.6 title 'rising u', \\\n"
          "     'fluidisation.csv' using (strcol(3) eq 'down' ? $2 : 1/0):($5*1000) every ::1 with points pt 6 ps 0.8 title 'falling u'\n";
    gp.close();
    run_gnuplot(dir, "plot.gp");
  }
  const coupling::CouplerTimings& tm = sim.timings();
  const double wall = seconds_since(wall0);
  json sum;
  sum["run"] = "fluidisation";
  sum["fluid"] = std::string(Fluid::name);
  sum["drag"] = std::string(Drag::name);
  sum["particles"] = static_cast<long long>(engine.particle_count());
  sum["particles_lost"] = static_cast<long long>(engine.deleted_count());
  sum["bed_porosity"] = num(b0.porosity);
  sum["bed_height_m"] = num(b0.height);
  sum["bed_porosity_end"] = num(b_end.porosity);
  sum["u_mf_measured"] = num(u_mf_down);
  sum["u_mf_measured_rising"] = num(u_mf_up);
  sum["u_mf_wen_yu"] = u_mf;
  sum["u_mf_ergun_at_bed_porosity"] = analysis::ergun_u_mf(b0.porosity, bm);
  sum["ergun_error_pct"] = nullptr;  // the fixed-bed comparison is --run ergun's
  sum["buoyant_weight_per_area_pa"] = weight;
  sum["plateau_dp_pa"] = num(plateau);
  sum["plateau_error_pct"] = num(100.0 * (plateau / weight - 1.0));
  sum["plateau_fluid_support"] = num(support);  // fluid force on the beads / their weight, same samples
  sum["richardson_zaki_n"] = rz.n;
  sum["richardson_zaki_u_i"] = rz.u_i;
  sum["richardson_zaki_mean_porosity_deviation"] = num(rz_mean_dev);
  sum["fitted_expansion_exponent"] = num(n_fit);
  sum["samples"] = static_cast<long long>(samples.size());
  sum["physical_time_s"] = sim.time();
  sum["fill_wall_time_s"] = fill_wall;
  sum["coupled_wall_time_s"] = run_wall;
  sum["wall_time_share"] = json{{"dem", tm.dem / wall}, {"void_fraction", tm.void_fraction / wall},
                                {"forces", tm.forces / wall}, {"fluid", tm.fluid / wall}};
  sum["wall_time_s"] = wall;
  sum["ended_by"] = failure.empty() ? "end_of_ramp" : "breakdown";
  if (!failure.empty()) std::ofstream(dir + "/failure.txt") << failure << '\n';
  return sum;
}

template <class Fluid>
json run_fluidisation_any(const Configuration& c, const std::string& dir) {
  const std::string d = c.str("drag");
  if (d == "di_felice") return run_fluidisation<Fluid, drag::DiFelice>(c, dir);
  if (d == "gidaspow") return run_fluidisation<Fluid, drag::Gidaspow>(c, dir);
  if (d == "beetstra") return run_fluidisation<Fluid, drag::Beetstra>(c, dir);
  return run_fluidisation<Fluid, drag::KochHillLadd>(c, dir);
}

void usage(const Configuration& c) {
  std::printf(
      "Usage: packed_bed --out DIR [--run ergun|fluidisation] [--config FILE.json] [--threads T] [key=value ...]\n\n"
      "  A square column of glass beads in water with an upward flow (docs/packed_bed.md):\n"
      "  --run ergun          (default) the settled bed held fixed at a sweep of superficial velocities up to\n"
      "                       ergun_u_max u_mf, with the Koch-Hill-Ladd, Di Felice, Gidaspow and Beetstra drag\n"
      "                       laws: pressure drop against Ergun and against each law's uniform-bed value\n"
      "  --run fluidisation   free beads, velocity ramped up to ramp_peak u_mf and back: pressure drop and bed\n"
      "                       height against velocity, u_mf against Wen & Yu, expansion against Richardson-Zaki\n"
      "  --out DIR            output folder (created): summary.json, CSV tables, plot.gp and PNG plots\n"
      "  --config FILE        JSON object of entries (applied after the built-in defaults)\n"
      "  --threads T          OpenMP threads (same as threads=T)\n"
      "  key=value            any entry below (applied last; value as JSON)\n\n"
      "Entries:\n%s",
      c.help_table().c_str());
}

int main_(int argc, char** argv) {
  std::string out, run = "ergun", config;
  std::vector<std::string> overrides;
  bool help = false;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) throw InvalidArgument("packed_bed: " + arg + " needs a value (see --help)");
      return argv[++a];
    };
    if (arg == "--help" || arg == "-h") help = true;
    else if (arg == "--out") out = value();
    else if (arg == "--run") run = value();
    else if (arg == "--config") config = value();
    else if (arg == "--threads") overrides.push_back("threads=" + value());
    else if (arg.rfind("--", 0) == 0) throw InvalidArgument("packed_bed: unknown option " + arg + " (see --help)");
    else overrides.push_back(arg);
  }
  Configuration c = schema();
  if (help) {
    usage(c);
    return 0;
  }
  if (out.empty()) throw InvalidArgument("packed_bed: --out DIR is required (see --help)");
  if (run != "ergun" && run != "fluidisation")
    throw InvalidArgument("packed_bed: --run " + run + " is neither ergun nor fluidisation");
  if (!config.empty()) c.merge_file(config);
  for (const auto& o : overrides) c.apply_override(o);
#ifdef _OPENMP
  if (const int t = c.int_value("threads"); t > 0) omp_set_num_threads(t);
#endif
  std::filesystem::create_directories(out);
  std::ofstream(out + "/configuration.json") << c.to_json().dump(2) << '\n';
  const bool collocated = c.str("fluid") == "collocated";
  json sum;
  if (run == "ergun") sum = collocated ? run_ergun<fluid::CollocatedPiso>(c, out) : run_ergun<fluid::Piso>(c, out);
  else sum = collocated ? run_fluidisation_any<fluid::CollocatedPiso>(c, out) : run_fluidisation_any<fluid::Piso>(c, out);
  std::ofstream(out + "/summary.json") << sum.dump(2) << '\n';
  std::printf("%s\n", sum.dump().c_str());
  return sum.value("ended_by", std::string("done")) == "breakdown" ? 3 : 0;
}

}  // namespace packed_bed

int main(int argc, char** argv) {
  cfddem::io::prefer_polite_omp_wait(argv);
  try {
    return packed_bed::main_(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}

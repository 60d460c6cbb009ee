// SPDX-License-Identifier: MIT
// duct_cavity's coupled run, generic over the DEM engine: run_case<Fluid, Engine> (fill or --bed,
// the coupled loop, the analyses and summary.json). duct_cavity.cpp instantiates it for dem::Engine,
// duct_cavity_liggghts.cpp (only with LIGGGHTS) for dem::Liggghts, so that the main translation
// unit does not compile the LIGGGHTS couplers. What differs between the engines is in DemHooks.
#pragma once

#include "../common/fill_settings.hpp"
#include "settings.hpp"
#include "setup.hpp"
#include <cfddem/analysis/bed_profile.hpp>
#include <cfddem/analysis/friction_factor.hpp>
#include <cfddem/core/material.hpp>
#include <cfddem/coupling.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/dem/insert/bed_fill.hpp>
#include <cfddem/dem/rolling/epsd.hpp>
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/geometry/duct_cavity.hpp>
#include <cfddem/io/coupling_output.hpp>
#include <cfddem/io/grid_csv.hpp>
#include <cfddem/io/checkpoint.hpp>
#include <cfddem/io/grid_vtk.hpp>
#include <cfddem/io/load_bed.hpp>
#include <cfddem/io/omp_wait.hpp>
#include <cfddem/io/particles_csv.hpp>
#include <cfddem/io/particles_vtk.hpp>
#include <cfddem/io/progress.hpp>
#include <cfddem/io/slice_csv.hpp>
#include <cfddem/models.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace duct_cavity {

using namespace cfddem;
using cfddem::examples::json;
using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// A --bed file, read and checked (io::read_checked_bed) before anything runs.
struct BedIn {
  io::ParticleTable table;
  std::string path;
};

/// One run of the study: a preset name and the effective configuration.
struct Case {
  std::string name;    ///< folder name below --out ("" = --out itself)
  std::string preset;  ///< validation | parametric
  Configuration cfg;
  double checkpoint_every = 0.0;  ///< --checkpoint-every [s] (0: only at the end and when interrupted)
  std::string restart;            ///< --restart FILE ("" = a new run)
  std::string dem = "engine";     ///< --dem: engine (dem::Engine) | liggghts (dem::Liggghts)
};

/// What differs between the DEM engines of the coupled run, specialised per engine type (dem::Engine
/// below; dem::Liggghts in duct_cavity_liggghts.cpp): construction, the --bed path, what the engine
/// cannot do (checked before anything runs), its entry in summary.json.
template <class Engine>
struct DemHooks;

/// The coupled run's contact law on dem::Engine (entry contact_law): auto and calibrated are
/// cfddem's default HertzMindlin, liggghts is LIGGGHTS 3.8's exact law (for comparisons with
/// --dem liggghts).
inline dem::contact::HertzMindlin::Params engine_contact_law(const Configuration& c) {
  return c.str("contact_law") == "liggghts" ? dem::contact::HertzMindlin::Params::liggghts()
                                             : dem::contact::HertzMindlin::Params{};
}

template <class Rolling>
struct DemHooks<dem::Engine<dem::contact::HertzMindlin, Rolling>> {
  using Engine = dem::Engine<dem::contact::HertzMindlin, Rolling>;
  static constexpr bool checkpoints = true;
  static void check(const Case&) {}
  static Engine make(const Case& cs, const geometry::Scene& scene, const dem::MaterialTable& mats,
                     const dem::EngineParams& ep) {
    return Engine(scene, mats, ep, engine_contact_law(cs.cfg));
  }
  static io::BedLoadReport add_bed(Engine& engine, const BedIn& bed, const io::BedLoadParams& bp) {
    return io::add_bed(engine, bed.table, bed.path, bp);  // ids, types, radii kept
  }
  static json describe(const Engine&, const Case& cs) {
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    return json{{"engine", "dem::Engine"}, {"contact_law", cs.cfg.str("contact_law") == "liggghts" ? "liggghts" : "calibrated"},
                {"ranks", 1}, {"threads", threads}};
  }
};

/// Refuses what dem::Liggghts cannot do in this case (DemHooks<dem::Liggghts>::check; without
/// LIGGGHTS: says the build has none).
void check_liggghts_case(const Case& cs);
/// The coupled run on dem::Liggghts (duct_cavity_liggghts.cpp; without LIGGGHTS it says so).
json run_case_liggghts(const Case& cs, const std::optional<BedIn>& bed_in, const std::string& dir);
/// The whole program, errors reported, the exit code (duct_cavity.cpp).
int run_program(int argc, char** argv);
/// --dem liggghts: MPI_Init; rank 0 runs run_program and then releases the other ranks, which serve
/// the LIGGGHTS instances of its cases; MPI_Finalize (duct_cavity_liggghts.cpp).
int run_with_liggghts_ranks(int argc, char** argv);

/// The signal that asked the run to stop (SIGINT, SIGTERM), 0 while none did. The handler only sets
/// it; the loop finishes the coupling step, writes the checkpoint and stops.
inline volatile std::sig_atomic_t g_stop_signal = 0;

/// Thrown after the checkpoint of an interrupted run is written (main exits with 128 + signal).
struct Interrupted {
  int signal;
};

/// Time series kept for the steady-state test and the plots.
struct Sample {
  double t, ke, dp, f_over_f0;
  Index in_cavity, left;
  std::vector<double> line;  ///< top position line [m]
};

inline void write_plots(const std::string& dir, const SceneFacts& s, bool run_gnuplot) {
  std::ofstream gp(dir + "/plot.gp");
  gp << "# gnuplot script of duct_cavity (run: gnuplot plot.gp in this folder)\n"
        "set terminal pngcairo size 1200,520 noenhanced font ',11'\n"
        "set datafile separator ','\n"
        "set output 'top_position_line.png'\n"
        "set title 'Top position line in the central band'\n"
        "set xlabel 'z / Dh'; set ylabel 'y_max / Dh'; set grid\n"
        "set xrange [-0.2:4.2]; set yrange [-0.55:1.05]\n"
        "set object 1 rect from "
     << s.geo.block_start << ",0 to " << s.geo.block_start + s.geo.block_length
     << ",1 fc rgb '#bbbbbb' fs solid 0.5 behind\n"
        "set arrow 1 from -0.2,0 to 0,0 nohead lc rgb 'black'\n"
        "set arrow 2 from 0,0 to 0,-0.5 nohead lc rgb 'black'\n"
        "set arrow 3 from 0,-0.5 to 4,-0.5 nohead lc rgb 'black'\n"
        "set arrow 4 from 4,-0.5 to 4,0 nohead lc rgb 'black'\n"
        "set arrow 5 from 4,0 to 4.2,0 nohead lc rgb 'black'\n"
        "plot 'top_position_line.csv' using 1:2 every ::1 with linespoints lw 2 pt 7 ps 0.6 title 'y_max / Dh'\n"
        "unset object 1; unset arrow\n"
        "set output 'centre_plane_velocity.png'\n"
        "set title 'Centre plane x = 0: |U| / U_avg, beads of the central band'\n"
        "set xlabel 'z / Dh'; set ylabel 'y / Dh'; set size ratio -1\n"
        "set xrange ["
     << s.z_in / s.dh << ":" << s.z_out / s.dh
     << "]; set yrange [-0.5:1]\n"
        "set cblabel '|U| / U_avg'; set palette rgbformulae 33,13,10\n"
        "plot 'centre_plane.csv' using ($2/"
     << s.dh << "):($1/" << s.dh
     << "):(" << 0.5 * s.h / s.dh << "):(" << 0.5 * s.h / s.dh
     << "):6 every ::1 with boxxyerror fs solid 1.0 noborder lc palette notitle, \\\n"
        "     'band_beads.csv' using ($3/"
     << s.dh << "):($2/" << s.dh << "):($4/" << s.dh
     << ") every ::1 with circles lc rgb 'black' lw 0.5 fs transparent solid 0.2 notitle\n"
        "set size noratio; unset cblabel\n"
        "set terminal pngcairo size 1000,900 noenhanced font ',11'\n"
        "set output 'time_series.png'\n"
        "set multiplot layout 3,1 title 'Time series'\n"
        "set xrange [*:*]; set yrange [*:*]; set xlabel 't [s]'\n"
        "set ylabel 'bed KE [J]'; set logscale y\n"
        "plot 'time_series.csv' using 1:2 every ::1 with lines notitle\n"
        "unset logscale y; set ylabel 'beads'\n"
        "plot 'time_series.csv' using 1:3 every ::1 with lines title 'in the cavity region', "
        "'' using 1:4 every ::1 with lines title 'left through the outlet'\n"
        "set ylabel 'f / f0'\n"
        "plot 'time_series.csv' using 1:6 every ::1 with lines notitle\n"
        "unset multiplot\n";
  gp.close();
  if (!run_gnuplot) return;
  const std::string cmd = "cd '" + dir + "' && gnuplot plot.gp 2>gnuplot.log";
  if (std::system(cmd.c_str()) != 0)
    std::fprintf(stderr, "duct_cavity: gnuplot failed or is missing (see %s/gnuplot.log); plot.gp kept\n", dir.c_str());
}

/// One coupled run into @p dir with the force set ForceModels. Returns the summary (also written as
/// summary.json).
template <class Fluid, class Engine, class ForceModels>
json run_case_with(const Case& cs, const std::optional<BedIn>& bed_in, const std::string& dir) {
  const Configuration& c = cs.cfg;
  using Hooks = DemHooks<Engine>;
  Hooks::check(cs);  // what this DEM cannot do, before anything is written
  const auto wall0 = Clock::now();
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/configuration.json") << c.to_json().dump(2) << '\n';

  const SceneFacts s = scene_facts(c);
  const geometry::Scene& scene = s.scene;
  const dem::MaterialTable mats = materials(c);
  const dem::EngineParams ep = engine_params(c);
  using Rolling = typename Engine::RollingLaw;
  // the fill (and the settling with the block) always runs in dem::Engine with the default law
  using FillEngine = dem::Engine<dem::contact::HertzMindlin, Rolling>;
  Engine engine = Hooks::make(cs, scene, mats, coupled_engine_params(c));
  const auto lim_check = [&] {
    const auto L = engine.limits();
    std::fprintf(stderr, "duct_cavity: DEM dt %.3g s = %.2f of the %s limit %.3g s (Rayleigh %.3g, Hertz %.3g, collision %.3g s)\n",
                 ep.dt, ep.dt / L.smallest, L.smallest_name.c_str(), L.smallest, L.rayleigh, L.hertz, L.collision);
  };

  double fill_wall = 0.0;
  if (!cs.restart.empty()) {
    // the particles come with the checkpoint (read below, once the fluid and the coupler exist)
  } else if (bed_in) {
    io::BedLoadParams bp;
    bp.check = bed_check(c);
    bp.keep_velocities = false;  // the coupled run starts from the bed at rest, as after a fill
    const io::BedLoadReport br = Hooks::add_bed(engine, *bed_in, bp);
    std::fprintf(stderr, "duct_cavity: bed of %lld beads read (ids %lld to %lld, radii %.4g to %.4g m)\n",
                 static_cast<long long>(br.beads), static_cast<long long>(br.min_id),
                 static_cast<long long>(br.max_id), br.r_min, br.r_max);
  } else {
    geometry::DuctCavityParams open = s.geo;
    open.block_length = 0.0;
    FillEngine fill(geometry::duct_cavity(open), mats, ep);
    const dem::SizeDistribution diameters = fill_diameters(c);
    const dem::FillParams fp = fill_params(
        c, geometry::Box{Vec3(-0.5 * s.dh, 0.0, 0.0), Vec3(0.5 * s.dh, s.dh, s.geo.cavity_length * s.dh)}, diameters);
    // Progress over the phases' time budgets: rounds x max_time, then the settling with the block.
    const double budget = fp.rounds * fp.settle.max_time + fp.final_settle.max_time;
    double done_before = 0.0;
    io::Progress prog("duct_cavity fill", budget, stderr, 10.0);
    const auto t0 = Clock::now();
    // The last settling (with the block) runs in its own engine: the coupled run starts a fresh
    // engine at t = 0 with the settled beads at rest, exactly as a rerun from bed.csv with --bed.
    FillEngine settled(scene, mats, ep);
    const auto rep = dem::fill_bed(
        fill, &settled, std::optional<geometry::Box>(scene.solids.back()), fp,
        [&](const dem::FillProgress& f) {
          const double phase = f.phase == "with solid" ? fp.final_settle.max_time : fp.settle.max_time;
          prog.update(done_before + f.phase_fraction * phase, f.phase + ", " + std::to_string(f.particles) + " beads");
        },
        [&](const FillEngine&, const dem::SettleReport& st) {
          done_before += st.label == "with solid" ? fp.final_settle.max_time : fp.settle.max_time;
          std::fprintf(stderr, "duct_cavity: fill %s: %.3f s simulated, KE %.3g J%s\n", st.label.c_str(), st.time,
                       st.kinetic_energy, st.settled ? "" : " (not settled within the phase's time)");
        });
    engine.add_particles(0, settled.particles().radius, settled.particles().x);  // at rest
    fill_wall = seconds_since(t0);
    std::fprintf(stderr, "duct_cavity: filled %lld of %lld beads (%lld removed under the block) in %.1f s\n",
                 static_cast<long long>(engine.particle_count()), static_cast<long long>(rep.requested),
                 static_cast<long long>(rep.removed_for_solid), fill_wall);
    std::vector<double> d_bed(static_cast<std::size_t>(engine.particle_count()));
    for (Index p = 0; p < engine.particle_count(); ++p) d_bed[static_cast<std::size_t>(p)] = 2.0 * engine.radii()[p];
    std::fprintf(stderr, "duct_cavity: inserted %s\nduct_cavity: bed %s\n",
                 dem::describe(diameters, dem::size_stats(rep.inserted_diameters)).c_str(),
                 dem::describe(diameters, dem::size_stats(d_bed)).c_str());
  }
  if (cs.restart.empty()) io::write_particles_csv(dir + "/bed.csv", io::dem_table(engine));  // the start bed (--bed reruns from it)

  // ---- fluid and coupler ----
  const fluid::Inlet inlet = inlet_of(c, s);
  Fluid fl(scene, inlet, fluid_params<Fluid>(c, s.dh));
  const Smoothing::Params sp = smoothing_params(c);
  Coupled<Fluid, Engine, ForceModels> sim(fl, engine, coupler_params(c), forces<ForceModels>(c), {}, Smoothing(sp));
  configure(sim, c);
  const std::string ckpt_path = dir + "/checkpoint.ckpt";
  double ckpt_wall = 0.0, ckpt_last_wall = 0.0;
  long ckpt_count = 0;
  auto write_checkpoint = [&] {  // (an engine without checkpoints: Hooks::check refused --checkpoint-every)
    if constexpr (Hooks::checkpoints) {
      const auto t0 = Clock::now();
      io::write_checkpoint(ckpt_path, sim);
      ckpt_last_wall = seconds_since(t0);
      ckpt_wall += ckpt_last_wall;
      ++ckpt_count;
    }
  };
  if (!cs.restart.empty()) {
    if constexpr (Hooks::checkpoints) {  // (otherwise Hooks::check refused --restart)
      const auto t0 = Clock::now();
      io::read_checkpoint(cs.restart, sim);  // throws naming any mismatch of composition or configuration
      std::fprintf(stderr, "duct_cavity: restarted from %s at t = %.6g s (%ld coupling steps, %lld beads) in %.2f s\n",
                   cs.restart.c_str(), sim.time(), sim.steps(), static_cast<long long>(engine.particle_count()),
                   seconds_since(t0));
      io::write_particles_csv(dir + "/bed.csv", io::dem_table(engine));  // the bed at the restart
    }
  } else {
    sim.initialize();
    // The coupler's time-step advice as a table (bench/coupling/stability_map.py sets it beside the
    // outcome of the run; with override_advice a refused setting runs and says so here).
    std::ofstream adv(dir + "/time_step_advice.csv");
    adv << "criterion,value,warn,refuse,verdict\n";
    adv.precision(8);
    for (const coupling::AdviceRow& r : sim.advice().rows)
      adv << r.name << ',' << r.value << ',' << r.warn << ',' << r.refuse << ','
          << (r.level == coupling::AdviceLevel::ok ? "ok" : r.level == coupling::AdviceLevel::warn ? "warn" : "refuse")
          << '\n';
  }
  const Index n_start = engine.particle_count();
  // Inserted = in the domain + left through the outlet: after a restart the beads that left before
  // it count too (the checkpoint carries the engine's deletion count), so the balance still closes.
  const long long n_inserted = static_cast<long long>(n_start) + static_cast<long long>(engine.deleted_count());
  lim_check();

  // ---- the run ----
  analysis::TopLineParams tl;
  tl.band_half_width = c.num("band_half_width") * s.dh;
  tl.start = 0.0;
  tl.end = s.geo.cavity_length * s.dh;
  tl.bins = c.int_value("top_line_bins");
  const double length = s.z_out - s.z_in, rho_f = c.num("rho_f"), nu = c.num("nu");
  const double max_time = c.num("max_time"), window = c.num("steady_window");
  const double t_ramp = inlet.start == fluid::StartUp::sudden ? 0.0 : inlet.ramp_time;
  std::ofstream ts(dir + "/time_series.csv");
  ts << "time,bed_kinetic_energy,beads_in_cavity_region,beads_left,pressure_drop,f_over_f0\n";
  ts.precision(10);
  std::ofstream diag(dir + "/diagnostics.csv");
  // (volume_error: the void fraction's volume bookkeeping, particle volume = deposited + floored +
  // outside, relative; floored_share: the share of the particle volume the eps_min floor discarded;
  // clamped / extrapolated: force-model evaluations of that coupling step outside their ranges)
  diag << "time,courant,max_bead_speed,momentum_error,uncoupled,inlet_factor,volume_error,floored_share,clamped,"
          "extrapolated\n";
  diag.precision(6);
  io::PvdSeries beads_pvd(dir + "/beads.pvd"), fluid_pvd(dir + "/fluid.pvd");
  const io::VtkEncoding vtk_format = io::vtk_encoding(c.str("vtk_format"));
  const bool csv_frames = c.flag("csv_frames");
  double output_wall = 0.0, next_frame = 0.0;
  int frame = 0;
  auto write_frame = [&] {
    const auto t0 = Clock::now();
    char name[64];
    // the beads with the fluid force on each split by model, the fluid with the coupler's fields
    const io::ParticleTable beads = io::dem_table(engine);
    const std::vector<io::NamedArray> bead_arrays = io::coupled_particle_arrays(sim);
    const std::vector<io::NamedArray> cell_arrays = io::coupled_cell_arrays(sim);
    std::snprintf(name, sizeof name, "beads_%04d.vtp", frame);
    io::write_particles_vtp(dir + "/" + name, beads, bead_arrays, vtk_format);
    beads_pvd.add(sim.time(), name);
    std::snprintf(name, sizeof name, "fluid_%04d.vtr", frame);
    io::write_grid_vtr(dir + "/" + name, fl, vtk_format, cell_arrays);
    fluid_pvd.add(sim.time(), name);
    if (csv_frames) {
      std::snprintf(name, sizeof name, "beads_%04d.csv", frame);
      io::write_particles_csv(dir + "/" + name, beads, bead_arrays);
      std::snprintf(name, sizeof name, "fluid_%04d.csv", frame);
      io::write_grid_csv(dir + "/" + name, fl, cell_arrays);
    }
    ++frame;
    output_wall += seconds_since(t0);
  };
  auto sample = [&] {
    Sample q;
    q.t = sim.time();
    q.ke = engine.kinetic_energy();
    q.dp = rho_f * analysis::pressure_drop(fl, 2, s.z_in, s.z_out);
    const double u_in = s.u_avg * inlet.ramp_factor(q.t, inlet.ramp_time);
    // f Re / (f0 Re) with the inlet's current mean velocity: 2 dp Dh^2 / (rho L U nu) / 56.9083
    q.f_over_f0 = u_in > 0.0 ? 2.0 * q.dp * s.dh * s.dh / (rho_f * length * u_in * nu) / analysis::square_duct_f_re : NAN;
    q.in_cavity = analysis::count_in_box(engine.positions(), s.cavity_region);
    q.left = static_cast<Index>(engine.deleted_count());
    q.line = analysis::top_position_line(engine.positions(), engine.radii(), tl).top;
    return q;
  };
  auto record = [&](const Sample& q) {
    ts << q.t << ',' << q.ke << ',' << q.in_cavity << ',' << q.left << ',' << q.dp << ',';
    if (std::isfinite(q.f_over_f0)) ts << q.f_over_f0;
    ts << '\n';
    double vmax = 0.0;
    for (Index p = 0; p < engine.particle_count(); ++p) vmax = std::max(vmax, engine.velocities().col(p).norm());
    diag << q.t << ',' << fl.courant_number(sim.dt()) << ',' << vmax << ',' << sim.balance().momentum_error() << ','
         << sim.balance().uncoupled_particles << ',' << inlet.ramp_factor(q.t, inlet.ramp_time) << ','
         << sim.balance().volume_error() << ','
         << (sim.balance().particle_volume > 0.0 ? sim.balance().lost_to_floor / sim.balance().particle_volume : 0.0)
         << ',' << sim.balance().clamped_evaluations << ',' << sim.balance().extrapolated_evaluations << '\n';
  };
  // Steady: over the last window, KE and the cavity count vary less than their thresholds and the
  // top line moved less than its threshold (mean over bins of |change|), once the inlet is at 99.3 %.
  std::deque<Sample> hist;
  auto steady_now = [&](const Sample& q) {
    if (q.t < t_ramp + window || hist.empty() || q.t - hist.front().t < window - 0.5 * sim.dt()) return false;
    double kmin = INFINITY, kmax = -INFINITY;
    Index cmin = q.in_cavity, cmax = q.in_cavity;
    for (const Sample& h : hist) {
      kmin = std::min(kmin, h.ke), kmax = std::max(kmax, h.ke);
      cmin = std::min(cmin, h.in_cavity), cmax = std::max(cmax, h.in_cavity);
    }
    double change = 0.0;
    int bins = 0;
    const Sample& old = hist.front();
    for (std::size_t b = 0; b < q.line.size(); ++b) {
      if (!std::isfinite(q.line[b]) || !std::isfinite(old.line[b])) continue;
      change += std::abs(q.line[b] - old.line[b]);
      ++bins;
    }
    change = bins ? change / bins / s.dh : INFINITY;
    return kmax - kmin < c.num("steady_ke_change") && cmax - cmin <= c.integer_value("steady_count_change") &&
           change < c.num("steady_line_change");
  };

  std::fprintf(stderr,
               "duct_cavity: %s, %s fluid, %s rolling, Re %.0f (U_avg %.5f m/s), chi %.2f, %lld beads, %d cells/Dh, "
               "coupling every %d DEM steps (%.3g s), %s start%s, smoothing %s, up to %.1f s\n",
               cs.preset.c_str(), std::string(Fluid::name).c_str(), std::string(Rolling::name).c_str(), c.num("re"),
               s.u_avg, c.num("chi"), static_cast<long long>(n_start), c.int_value("cells_per_dh"), sim.interval(),
               sim.dt(), c.str("start").c_str(),
               inlet.start == fluid::StartUp::exponential ? (" (ramp " + std::to_string(t_ramp) + " s)").c_str() : "",
               c.flag("smoothing") ? ("L = " + std::to_string(sp.length) + " m").c_str() : "off", max_time);
  io::Progress progress("duct_cavity", max_time, stderr, 2.0, sim.time());
  write_frame();
  next_frame = sim.time() + c.num("output_interval");
  double next_ckpt = sim.time() + cs.checkpoint_every;
  std::string ended_by = "max_time", failure;
  bool steady = false;
  const auto run0 = Clock::now();
  std::vector<double> dp_window;
  try {
    Sample q0 = sample();
    record(q0);
    hist.push_back(std::move(q0));
    while (sim.time() < max_time - 0.5 * sim.dt()) {
      sim.step();
      Sample q = sample();
      record(q);
      char note[200];
      const int w = std::snprintf(note, sizeof note, "t %.3f s, %lld beads left, KE %.2e J, f/f0 %.3f", q.t,
                                  static_cast<long long>(q.left), q.ke, q.f_over_f0);
      if constexpr (requires { engine.sleep_counts(); }) {
        if (engine.params().sleep.enabled() && w > 0 && static_cast<std::size_t>(w) < sizeof note) {
          const dem::SleepCounts sc = engine.sleep_counts();
          std::snprintf(note + w, sizeof note - static_cast<std::size_t>(w), ", %lld resting (woken by contact %lld, fluid %lld)",
                        static_cast<long long>(sc.asleep), static_cast<long long>(sc.woken_contact),
                        static_cast<long long>(sc.woken_fluid));
        }
      }
      progress.update(q.t, note);
      if (!(std::isfinite(q.ke) && std::isfinite(q.dp)))
        throw NumericalError("duct_cavity: non-finite bed kinetic energy or pressure drop at t = " + std::to_string(q.t) + " s");
      if (c.num("output_interval") > 0.0 && q.t >= next_frame - 0.5 * sim.dt()) {
        write_frame();
        next_frame += c.num("output_interval");
      }
      if (g_stop_signal != 0) {  // the coupling step is complete: write the checkpoint below and stop
        ended_by = "interrupted";
        break;
      }
      if (cs.checkpoint_every > 0.0 && q.t >= next_ckpt - 0.5 * sim.dt()) {
        write_checkpoint();
        next_ckpt += cs.checkpoint_every;
      }
      const bool st = steady_now(q);
      hist.push_back(std::move(q));
      while (hist.size() > 2 && hist.back().t - hist[1].t >= window - 0.5 * sim.dt()) hist.pop_front();
      if (st) {
        steady = true;
        ended_by = "steady";
        break;
      }
    }
  } catch (const std::exception& e) {
    failure = e.what();
    ended_by = "breakdown";
    std::fprintf(stderr, "\nduct_cavity: the coupled run broke down at t = %.4f s: %s\n", sim.time(), e.what());
  }
  ts.flush();
  diag.flush();
  if (Hooks::checkpoints && failure.empty()) {  // at the end, and when interrupted (not over a broken-down state)
    write_checkpoint();
    std::fprintf(stderr, "duct_cavity: checkpoint %s at t = %.6g s: %.3g MB, written in %.3f s\n", ckpt_path.c_str(),
                 sim.time(), static_cast<double>(std::filesystem::file_size(ckpt_path)) / 1e6, ckpt_last_wall);
  }
  if (ended_by == "interrupted") {
    if (Hooks::checkpoints)
      std::fprintf(stderr, "duct_cavity: interrupted by signal %d at t = %.6g s; the state is in %s (continue with --restart %s)\n",
                   static_cast<int>(g_stop_signal), sim.time(), ckpt_path.c_str(), ckpt_path.c_str());
    else
      std::fprintf(stderr, "duct_cavity: interrupted by signal %d at t = %.6g s (this DEM writes no checkpoint)\n",
                   static_cast<int>(g_stop_signal), sim.time());
    throw Interrupted{static_cast<int>(g_stop_signal)};
  }
  const double run_wall = seconds_since(run0);
  if (frame == 0 || beads_pvd.size() == 0 || std::abs(sim.time() - (next_frame - c.num("output_interval"))) > 0.5 * sim.dt())
    write_frame();

  // ---- analyses of the end state ----
  const auto out0 = Clock::now();
  const Vec3Field& x = engine.positions();
  const ScalarField& rad = engine.radii();
  const analysis::TopLine line = analysis::top_position_line(x, rad, tl);
  {
    std::ofstream o(dir + "/top_position_line.csv");
    o << "z_over_dh,y_max_over_dh\n";
    o.precision(8);
    for (std::size_t b = 0; b < line.top.size(); ++b) {
      o << line.centre[b] / s.dh << ',';
      if (std::isfinite(line.top[b])) o << line.top[b] / s.dh;
      o << '\n';
    }
  }
  {
    std::ofstream o(dir + "/band_beads.csv");  // the central band's beads, for the centre-plane picture
    o << "x,y,z,radius\n";
    o.precision(8);
    for (Index p = 0; p < engine.particle_count(); ++p)
      if (std::abs(x(0, p)) <= tl.band_half_width) o << x(0, p) << ',' << x(1, p) << ',' << x(2, p) << ',' << rad[p] << '\n';
  }
  io::write_centre_plane_csv(dir + "/centre_plane.csv", fl, 0, 0.0, s.u_avg);
  io::write_particles_csv(dir + "/bed_end.csv", io::dem_table(engine));
  const analysis::HighestParticle hp = analysis::highest_particle(x, rad, s.cavity_region);
  const analysis::Flank flank = analysis::rising_flank(line, analysis::FlankParams{s.z_block_end()});
  const Index n_res = analysis::count_in_box(x, s.cavity_region);
  const double n_p0 = analysis::simple_cubic_count(s.geo.cavity_depth * s.dh, s.geo.cavity_length * s.dh, s.dh,
                                                    c.num("particle_diameter"));
  // f / f0 of the end state: the mean over the last steady_window of the record
  double fsum = 0.0;
  int fn = 0;
  for (const Sample& h : hist)
    if (std::isfinite(h.f_over_f0) && h.t >= sim.time() - window) fsum += h.f_over_f0, ++fn;
  const double f_over_f0 = fn ? fsum / fn : NAN;
  if (c.flag("plots")) write_plots(dir, s, true);
  output_wall += seconds_since(out0);

  const double wall = seconds_since(wall0);
  const coupling::CouplerTimings& tm = sim.timings();
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json sum;
  sum["configuration"] = cs.preset;
  sum["dem"] = Hooks::describe(engine, cs);
  sum["re"] = c.num("re");
  sum["chi"] = c.num("chi");
  sum["H_star_floor"] = num(hp.top / s.dh);
  sum["H_star_cavity_bottom"] = num(hp.top / s.dh + s.geo.cavity_depth);
  sum["peak_z_over_dh"] = num(hp.along / s.dh);
  sum["incline_deg"] = num(flank.angle_deg);
  sum["n_res"] = n_res;
  sum["n_p0"] = n_p0;
  sum["n_res_over_n0"] = static_cast<double>(n_res) / n_p0;
  sum["f_over_f0"] = num(f_over_f0);
  sum["f0_re"] = analysis::square_duct_f_re;
  sum["particles_inserted"] = n_inserted;
  sum["particles_left"] = static_cast<long long>(engine.deleted_count());
  sum["physical_time_s"] = sim.time();
  sum["wall_time_s"] = wall;
  sum["wall_time_share"] = json{{"dem", (tm.dem + fill_wall) / wall},
                                {"void_fraction", tm.void_fraction / wall},
                                {"forces", tm.forces / wall},
                                {"fluid", tm.fluid / wall},
                                {"output", output_wall / wall}};
  sum["steady"] = steady;
  sum["ended_by"] = ended_by;
  sum["restarted_from"] = cs.restart.empty() ? json(nullptr) : json(cs.restart);
  sum["checkpoint"] = json{{"file", Hooks::checkpoints ? json(ckpt_path) : json(nullptr)},
                           {"bytes", Hooks::checkpoints && std::filesystem::exists(ckpt_path) ? json(std::filesystem::file_size(ckpt_path)) : json(nullptr)},
                           {"writes", ckpt_count},
                           {"write_time_s", ckpt_wall}};
  {  // force-model evaluations outside their stated ranges (docs/stability.md "Counts")
    json v = json::array();
    for (const auto& m : sim.validity().counts())
      if (m.stated)
        v.push_back({{"model", std::string(m.name)}, {"evaluations", m.evaluations}, {"clamped", m.clamped},
                     {"extrapolated", m.extrapolated}});
    sum["model_validity"] = v;
    std::fprintf(stderr, "duct_cavity: force-model evaluations outside their stated ranges:\n%s",
                 sim.validity().report().c_str());
  }
  std::ofstream(dir + "/summary.json") << sum.dump(2) << '\n';
  if (!failure.empty()) std::ofstream(dir + "/failure.txt") << failure << '\n';
  std::fprintf(stderr,
               "duct_cavity: %s after %.3f s physical (%s), %.1f s wall (coupled run %.1f s: DEM %.1f, void fraction %.1f, "
               "forces %.1f, fluid %.1f, output %.1f); %lld beads left, n_res/n_p0 %.3f, H* %.3f Dh at z %.2f Dh, "
               "incline %.1f deg, f/f0 %.3f\n",
               steady ? "steady" : "not steady", sim.time(), ended_by.c_str(), wall, run_wall, tm.dem, tm.void_fraction,
               tm.forces, tm.fluid, output_wall, static_cast<long long>(engine.deleted_count()),
               static_cast<double>(n_res) / n_p0, hp.top / s.dh, hp.along / s.dh, flank.angle_deg, f_over_f0);
  return sum;
}

/// run_case with the force set of the entry force_sampling (the composition is a type: one coupler
/// per choice, picked here at the program's edge).
template <class Fluid, class Engine>
json run_case(const Case& cs, const std::optional<BedIn>& bed_in, const std::string& dir) {
  if (cs.cfg.str("force_sampling") == "study") return run_case_with<Fluid, Engine, StudySampledForces>(cs, bed_in, dir);
  return run_case_with<Fluid, Engine, Forces>(cs, bed_in, dir);
}

}  // namespace duct_cavity

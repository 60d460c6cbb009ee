// SPDX-License-Identifier: MIT
// dem_fill: fills the duct cavity (shared/scenes/duct-cavity.md) with 1.4 mm glass beads the way the
// study did: random non-overlapping insertion over the cavity in up to three rounds, settling under
// gravity (no fluid) in between, until the cavity is full to about its rim. Writes the settled bed as
// CSV (the shared bed format) and VTK (.vtp + .pvd of the rounds) into --out, progress on stderr,
// and a JSON summary on the last line of stdout.
//
// Contact configurations (scene file, "Contact model"): parametric (default) E*pp 3.3e8 Pa,
// E*pw 3e6 Pa, e 0.69, mu 0.4 / 0.4, mu_r 1.0 / 0.7; validation: E*pw 2.9e7 Pa, e 0.05, mu 0.06,
// mu_r 0.3. Per-material moduli come from youngs_modulus_for_effective (glass nu 0.23, acrylic 0.37).
#include <cfddem/core/material.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/dem/insert/bed_fill.hpp>
#include <cfddem/geometry/duct_cavity.hpp>
#include <cfddem/io/omp_wait.hpp>
#include <cfddem/io/particles_csv.hpp>
#include <cfddem/io/particles_vtk.hpp>
#include <cfddem/io/progress.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>

#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace cfddem;

namespace {

struct Options {
  long long particles = 7000;
  std::uint64_t seed = 1;
  int rounds = 3;
  int threads = 0;              // 0 = OpenMP default
  double settle_time = 0.2;    // max settling per round [s]
  double min_settle_time = 0.08;  // settle at least this long per round [s] (the fall from the top takes ~0.08 s)
  double ke_per_particle = 1e-11;  // settled when KE / N below this [J] (~2.4 mm/s rms speed)
  double density = 2500.0;      // [kg/m^3]
  std::string config = "parametric";
  bool block_last = true;         // fill without the block, then remove what it overlaps and settle again
  double final_settle_time = 0.06;  // settling after adding the block [s]
  std::string region = "above";  // above: the channel over the cavity (beads fall in); cavity: also the cavity itself
  std::string out = "out/dem_fill";
};


void usage() {
  std::printf(
      "Usage: dem_fill [options]\n"
      "  Fills the duct cavity with 1.4 mm glass beads: random insertion over the cavity in rounds,\n"
      "  settling in between; writes bed.csv, bed.vtp and rounds.pvd into --out.\n"
      "  --particles N       beads to insert (default 7000)\n"
      "  --seed S            random seed (default 1; same seed, same bed for a given thread count)\n"
      "  --rounds R          insertion rounds (default 3)\n"
      "  --threads T         OpenMP threads (default: OMP_NUM_THREADS or all cores)\n"
      "  --settle-time S     longest settling per round [s] (default 0.2)\n"
      "  --min-settle-time S shortest settling per round [s] (default 0.08)\n"
      "  --ke-per-particle E settled when kinetic energy per bead < E [J] (default 1e-11)\n"
      "  --density RHO       bead density [kg/m^3] (default 2500; the study used 1500, 2000, 2500)\n"
      "  --config C          parametric (default) or validation (scene file, contact model)\n"
      "  --region R          above (default: insert in the channel over the cavity, the beads fall in)\n"
      "                      or cavity (the cavity and the channel over it: one quick round, looser bed)\n"
      "  --block-first       keep the block in the scene while filling (the cavity under it then stays\n"
      "                      loosely filled: beads reach it only sideways); default: fill the open\n"
      "                      cavity, remove the beads the block overlaps, settle again with the block\n"
      "  --final-settle-time S  settling after adding the block [s] (default 0.06)\n"
      "  --out DIR           output folder (default out/dem_fill)\n");
}

Options parse(int argc, char** argv, bool& help) {
  Options o;
  help = false;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) throw InvalidArgument("dem_fill: " + arg + " needs a value");
      return argv[++a];
    };
    if (arg == "--help" || arg == "-h") help = true;
    else if (arg == "--particles") o.particles = std::stoll(value());
    else if (arg == "--seed") o.seed = std::stoull(value());
    else if (arg == "--rounds") o.rounds = std::stoi(value());
    else if (arg == "--threads") o.threads = std::stoi(value());
    else if (arg == "--settle-time") o.settle_time = std::stod(value());
    else if (arg == "--min-settle-time") o.min_settle_time = std::stod(value());
    else if (arg == "--ke-per-particle") o.ke_per_particle = std::stod(value());
    else if (arg == "--density") o.density = std::stod(value());
    else if (arg == "--config") o.config = value();
    else if (arg == "--out") o.out = value();
    else if (arg == "--region") o.region = value();
    else if (arg == "--block-first") o.block_last = false;
    else if (arg == "--final-settle-time") o.final_settle_time = std::stod(value());
    else throw InvalidArgument("dem_fill: unknown argument '" + arg + "' (see --help)");
  }
  require_in_range("dem_fill", "--particles", static_cast<double>(o.particles), "", 1, Bound::closed, 1e6, Bound::closed);
  require_in_range("dem_fill", "--rounds", o.rounds, "", 1, Bound::closed, 100, Bound::closed);
  require_non_negative("dem_fill", "--threads", o.threads, "");
  require_positive("dem_fill", "--settle-time", o.settle_time, "s");
  require_non_negative("dem_fill", "--min-settle-time", o.min_settle_time, "s");
  require_positive("dem_fill", "--ke-per-particle", o.ke_per_particle, "J");
  require_positive("dem_fill", "--density", o.density, "kg/m^3");
  require_positive("dem_fill", "--final-settle-time", o.final_settle_time, "s");
  require(o.config == "parametric" || o.config == "validation", "dem_fill",
          "--config = " + o.config + " must be parametric or validation");
  require(o.region == "above" || o.region == "cavity", "dem_fill", "--region = " + o.region + " must be above or cavity");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  io::prefer_polite_omp_wait(argv);
  try {
    bool help = false;
    const Options o = parse(argc, argv, help);
    if (help) {
      usage();
      return 0;
    }
#ifdef _OPENMP
    if (o.threads > 0) omp_set_num_threads(o.threads);
    const int threads = omp_get_max_threads();
#else
    const int threads = 1;
#endif
    const auto wall0 = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };

    // ---- scene and materials ----
    const geometry::DuctCavityParams geo;
    const geometry::Scene scene = geometry::duct_cavity(geo);
    // --block-last: fill the scene without the block first (as the LIGGGHTS anchor's box), then
    // remove the beads the block would overlap and settle again in the real scene.
    geometry::DuctCavityParams geo_open = geo;
    geo_open.block_length = 0.0;
    const geometry::Scene fill_scene = o.block_last ? geometry::duct_cavity(geo_open) : scene;
    const geometry::Box block = scene.solids.back();  // duct_cavity(): floor, floor, block
    const double dh = geo.dh, r = 0.5 * 0.07 * dh;  // Dp = 0.07 Dh = 1.4 mm
    const bool validation = o.config == "validation";
    const double y_pp = 3.3e8, y_pw = validation ? 2.9e7 : 3e6;
    const double nu_glass = 0.23, nu_wall = 0.37;
    const Material glass{o.density, youngs_modulus_for_self_effective(y_pp, nu_glass), nu_glass};
    const Material acrylic{1190.0, youngs_modulus_for_effective(y_pw, nu_wall, glass), nu_wall};
    const dem::Interaction pp = validation ? dem::Interaction{0.05, 0.06, 0.3, 0.0} : dem::Interaction{0.69, 0.4, 1.0, 0.0};
    const dem::Interaction pw = validation ? dem::Interaction{0.05, 0.06, 0.3, 0.0} : dem::Interaction{0.69, 0.4, 0.7, 0.0};
    dem::MaterialTable mats({glass, acrylic}, pp);
    mats.set_interaction(0, 1, pw);
    mats.set_interaction(1, 1, pw);
    dem::EngineParams ep;
    ep.dt = 4.3e-6;  // the study's DEM step
    ep.skin = r;     // as the LIGGGHTS anchor (neighbor 7e-4 bin)
    ep.gravity = default_gravity();  // (0, -9.81, 0) m/s^2, the study's
    ep.expected_impact_speed = 1.0;  // a 3 cm fall gives 0.77 m/s
    ep.max_dt_fraction = 0.6;        // 4.3e-6 s is 0.57 of the Rayleigh time
    ep.wall_type = 1;
    using Engine = dem::Engine<dem::contact::HertzMindlin, dem::rolling::Cdt>;
    Engine engine(fill_scene, mats, ep);

    // ---- insertion region: the channel over the cavity (the block, if present, is a solid and
    // skipped); with --region cavity also the cavity itself ----
    dem::FillParams fp;
    dem::InsertParams& ip = fp.insert;
    const double y_lo = o.region == "cavity" ? -geo.cavity_depth * dh : 0.0;
    ip.region = geometry::Box{Vec3(-0.5 * dh, y_lo, 0.0), Vec3(0.5 * dh, dh, geo.cavity_length * dh)};
    ip.count = static_cast<Index>(o.particles);
    ip.radius = r;
    ip.type = 0;
    ip.seed = o.seed;
    ip.clearance = 0.02 * r;                              // no touching pairs at insertion
    ip.max_attempts = 400 * ip.count + 100000;            // per round
    ip.require_all = false;
    fp.rounds = o.rounds;
    fp.settle = dem::SettleParams{o.min_settle_time, o.settle_time, o.ke_per_particle, 500};
    fp.final_settle = dem::SettleParams{std::min(o.final_settle_time, o.min_settle_time), o.final_settle_time,
                                        o.ke_per_particle, 500};

    std::filesystem::create_directories(o.out);
    io::PvdSeries series(o.out + "/rounds.pvd");
    const double budget = o.settle_time * o.rounds + (o.block_last ? o.final_settle_time : 0.0);  // [s]
    io::Progress progress("dem_fill", budget, stderr, 5.0);
    double phases_done = 0.0;  // simulated-time budget of the finished phases [s]
    std::fprintf(stderr,
                 "dem_fill: %s configuration, %lld beads of %.2f mm, seed %llu, up to %d rounds, region %s, %s, "
                 "%d threads, out %s\n",
                 o.config.c_str(), o.particles, 2e3 * r, static_cast<unsigned long long>(o.seed), o.rounds,
                 o.region.c_str(), o.block_last ? "block added after the fill" : "block present while filling",
                 threads, o.out.c_str());
    auto on_progress = [&](const dem::FillProgress& f) {
      const double phase_budget = f.phase == "with solid" ? o.final_settle_time : o.settle_time;
      char note[160];
      std::snprintf(note, sizeof note, "%s  %lld beads  KE %.3g J", f.phase.c_str(), static_cast<long long>(f.particles),
                    f.kinetic_energy);
      progress.update(phases_done + f.phase_fraction * phase_budget, note);
    };
    int snapshot_no = 0;
    auto on_settled = [&](const Engine& e, const dem::SettleReport& s) {
      std::fprintf(stderr, "dem_fill: %s settled after %.3f s (%lld steps), KE %.3g J\n", s.label.c_str(), s.time,
                   s.steps, s.kinetic_energy);
      phases_done += s.label == "with solid" ? o.final_settle_time : o.settle_time;
      const std::string name = s.label == "with solid" ? "final" : "round_" + std::to_string(++snapshot_no);
      io::write_particles_vtp(o.out + "/" + name + ".vtp", e.particles());
      series.add(e.time(), name + ".vtp");
    };
    Engine final_engine(scene, mats, ep);
    const std::optional<geometry::Box> late = o.block_last ? std::optional<geometry::Box>(block) : std::nullopt;
    const dem::FillReport rep = dem::fill_bed(engine, &final_engine, late, fp, on_progress, on_settled);
    for (std::size_t k = 0; k < rep.rounds.size(); ++k)
      std::fprintf(stderr, "dem_fill: round %zu placed %lld of %lld still wanted (%lld attempts)\n", k + 1,
                   static_cast<long long>(rep.rounds[k].placed), static_cast<long long>(rep.rounds[k].requested),
                   static_cast<long long>(rep.rounds[k].attempts));
    if (o.block_last)
      std::fprintf(stderr, "dem_fill: block added: %lld beads it overlapped were removed before the last settling\n",
                   static_cast<long long>(rep.removed_for_solid));
    const Index deleted_for_block = rep.removed_for_solid;
    const std::int64_t steps_total = rep.steps;
    const double sim_time = rep.simulated_time;
    const std::int64_t rebuilds = engine.rebuild_count() + final_engine.rebuild_count();
    const std::int64_t deleted_outlet = engine.deleted_count() + final_engine.deleted_count();
    Engine* out_engine = o.block_last ? &final_engine : &engine;
    progress.update(budget);

    // ---- the settled bed ----
    const Engine& fin = *out_engine;
    const auto& ps = fin.particles();
    io::write_particles_csv(o.out + "/bed.csv", ps);
    io::write_particles_vtp(o.out + "/bed.vtp", ps);
    double top = -INFINITY, vol_cavity = 0.0;
    Index above_floor = 0, in_cavity = 0, outside = 0;
    for (Index i = 0; i < ps.size(); ++i) {
      const Vec3 x = ps.x.col(i);
      top = std::max(top, x.y() + ps.radius[i]);
      if (x.y() > 0.0) ++above_floor;
      if (x.y() < 0.0 && x.z() > 0.0 && x.z() < geo.cavity_length * dh) {
        ++in_cavity;
        vol_cavity += 4.0 / 3.0 * pi * std::pow(ps.radius[i], 3);
      }
      if (!scene.domain.contains(x)) ++outside;
    }
    const double cavity_volume = dh * geo.cavity_depth * dh * geo.cavity_length * dh;
    const Index inserted = rep.inserted;
    const std::int64_t deleted = deleted_outlet + deleted_for_block;
    const Index missing = static_cast<Index>(o.particles) - inserted;
    if (missing > 0)
      std::fprintf(stderr, "dem_fill: warning: %lld beads did not fit in %d rounds\n", static_cast<long long>(missing),
                   o.rounds);
    std::printf(
        "{\"program\": \"dem_fill\", \"config\": \"%s\", \"region\": \"%s\", \"block_last\": %s, \"seed\": %llu, "
        "\"threads\": %d, \"particles\": %lld, \"requested\": %lld, \"inserted\": %lld, \"deleted\": %lld, "
        "\"deleted_for_block\": %lld, \"rounds\": %zu, \"steps\": %lld, \"simulated_time_s\": %.6g, "
        "\"wall_time_s\": %.4g, \"kinetic_energy_J\": %.6g, \"bed_top_m\": %.6g, \"bed_top_dh\": %.5g, "
        "\"beads_above_floor\": %lld, \"beads_in_cavity\": %lld, \"cavity_solid_fraction\": %.4f, "
        "\"outside_domain\": %lld, \"neighbor_rebuilds\": %lld, \"out\": \"%s\"}\n",
        o.config.c_str(), o.region.c_str(), o.block_last ? "true" : "false", static_cast<unsigned long long>(o.seed),
        threads, static_cast<long long>(ps.size()), o.particles, static_cast<long long>(inserted),
        static_cast<long long>(deleted), static_cast<long long>(deleted_for_block), rep.rounds.size(),
        static_cast<long long>(steps_total), sim_time, elapsed(), fin.kinetic_energy(), top, top / dh,
        static_cast<long long>(above_floor), static_cast<long long>(in_cavity), vol_cavity / cavity_volume,
        static_cast<long long>(outside), static_cast<long long>(rebuilds), o.out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem_fill: error: %s\n", e.what());
    return 1;
  }
}

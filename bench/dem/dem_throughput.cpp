// SPDX-License-Identifier: MIT
// dem_throughput: particle-steps per second of dem::Engine on the settled 7,000-sphere cavity bed
// with the contact configuration of the LIGGGHTS anchor's case B (Hertz + tangential history + CDT,
// mu 0.4, mu_r 1.0 pp / 0.7 pw, e 0.69, Y 6.25086e8 Pa, nu 0.23 / 0.37, dt 4.3e-6 s, skin 7e-4 m,
// six planes). Progress on stderr; one JSON object on the last line of stdout.
#include "bed_case_b.hpp"

#include <cfddem/dem/engine.hpp>
#include <cfddem/io/omp_wait.hpp>
#include <cfddem/io/particles_csv.hpp>
#include <cfddem/io/progress.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <initializer_list>
#include <string>

#include <time.h>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace cfddem;

namespace {


/// CPU time of the process [s] (all threads): on a shared machine it is less sensitive than wall time
/// to other jobs, though not to their cache traffic.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void usage() {
  std::printf(
      "Usage: dem_throughput [--bed FILE] [--steps N] [--threads T] [--contact liggghts|cfddem]\n"
      "                      [--kernel simd|scalar] [--rolling cdt|none] [--sleep-speed V]\n"
      "  Times N DEM steps of the settled cavity bed with the LIGGGHTS anchor case-B settings\n"
      "  (docs/dem_performance.md) and prints one JSON object on the last line.\n"
      "  --bed FILE    particle CSV id,x,y,z,radius[,vx,vy,vz,omegax,omegay,omegaz]\n"
      "                (default: ../shared/data/settled_cavity.csv next to the source tree)\n"
      "  --steps N     timed steps (default 10000, as the anchor's timed runs)\n"
      "  --threads T   OpenMP threads (default 1)\n"
      "  --contact C   liggghts (default: tensile end, half-step dashpot, as LIGGGHTS 3.8) or\n"
      "                cfddem (the engine's default contact treatment)\n"
      "  --kernel K    simd (default: AVX2 pair lanes where the CPU has them) or scalar\n"
      "                (EngineParams::simd = false; bitwise the same trajectory)\n"
      "  --rolling R   cdt (default: the anchor's constant directional torque, mu_r of case B) or\n"
      "                none (dem::rolling::None: what the rolling model costs; another trajectory)\n"
      "  --sleep-speed V  resting beads (EngineParams::sleep.speed, m/s; default 0 = off): beads\n"
      "                slower than V that moved less than 1e-3 r over a sweep are held still and\n"
      "                their mutual contacts skipped (docs/dem.md \"Resting beads\")\n");
}

}  // namespace

/// FNV-1a hash of the bytes of x, v and omega: equal hashes mean bitwise identical states (to check
/// that a code change or a build variant leaves the trajectory unchanged).
static std::uint64_t state_hash(const dem::ParticleSet& p) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const Vec3Field* f : {&p.x, &p.v, &p.omega}) {
    const auto* b = reinterpret_cast<const unsigned char*>(f->data());
    for (std::size_t k = 0; k < static_cast<std::size_t>(f->size()) * sizeof(double); ++k) h = (h ^ b[k]) * 1099511628211ULL;
  }
  return h;
}

int main(int argc, char** argv) {
  io::prefer_polite_omp_wait(argv);
  std::string bed;
  long long steps = 10000;
  int threads = 1;
  std::string contact_name = "liggghts";
  std::string kernel = "simd";
  double sleep_speed = 0.0;
  std::string rolling_name = "cdt";
  try {
    for (int a = 1; a < argc; ++a) {
      const std::string arg = argv[a];
      auto value = [&]() -> std::string {
        if (a + 1 >= argc) throw InvalidArgument("dem_throughput: " + arg + " needs a value");
        return argv[++a];
      };
      if (arg == "--help" || arg == "-h") {
        usage();
        return 0;
      } else if (arg == "--bed") {
        bed = value();
      } else if (arg == "--steps") {
        steps = std::stoll(value());
      } else if (arg == "--threads") {
        threads = std::stoi(value());
      } else if (arg == "--contact") {
        contact_name = value();
      } else if (arg == "--kernel") {
        kernel = value();
      } else if (arg == "--rolling") {
        rolling_name = value();
      } else if (arg == "--sleep-speed") {
        sleep_speed = std::stod(value());
      } else {
        throw InvalidArgument("dem_throughput: unknown argument '" + arg + "' (see --help)");
      }
    }
    require(steps > 0, "dem_throughput", "--steps must be positive");
    require(threads > 0, "dem_throughput", "--threads must be positive");
    require(contact_name == "liggghts" || contact_name == "cfddem", "dem_throughput",
            "--contact must be liggghts or cfddem");
    require(kernel == "simd" || kernel == "scalar", "dem_throughput", "--kernel must be simd or scalar");
    require(rolling_name == "cdt" || rolling_name == "none", "dem_throughput", "--rolling must be cdt or none");
    if (bed.empty()) bed = bench::find_shared_file("settled_cavity.csv");
    require(!bed.empty(), "dem_throughput",
            "settled_cavity.csv not found (looked in $CFDDEM_SHARED/data, <source>/../shared/data, ../shared/data); "
            "pass --bed FILE");
#ifdef _OPENMP
    omp_set_num_threads(threads);
#else
    if (threads != 1) std::fprintf(stderr, "dem_throughput: built without OpenMP, running on 1 thread\n");
    threads = 1;
#endif

    const io::ParticleTable t = io::read_particles_csv(bed);
    const geometry::Scene scene = bench::case_b_scene();
    const auto contact_params =
        contact_name == "liggghts" ? dem::contact::HertzMindlin::Params::liggghts() : dem::contact::HertzMindlin::Params{};
    dem::EngineParams engine_params = bench::case_b_params();
    engine_params.simd = kernel == "simd";
    engine_params.sleep.speed = sleep_speed;
    // the rolling model is a type: one engine instantiation per choice
    auto run = [&]<class Rolling>() {
      dem::Engine<dem::contact::HertzMindlin, Rolling> engine(scene, bench::case_b_materials(), engine_params, contact_params);
      for (Index i = 0; i < t.size(); ++i) {
        if (t.has_velocity)
          engine.add_particle(0, t.radius[i], t.x.col(i), t.v.col(i), t.omega.col(i));
        else
          engine.add_particle(0, t.radius[i], t.x.col(i));
      }
      const Index n = engine.particle_count();
      const bench::GeometricContacts g0 = bench::count_contacts(engine.positions(), engine.radii(), scene);
      std::fprintf(stderr, "dem_throughput: %lld particles from %s; %lld pp contacts (%.3f per particle), %lld wall contacts\n",
                   static_cast<long long>(n), bed.c_str(), static_cast<long long>(g0.pairs), 2.0 * g0.pairs / n,
                   static_cast<long long>(g0.walls));
      const double ke0 = engine.kinetic_energy();

      engine.step(1);  // first list build and forces, not timed (LIGGGHTS' setup is not in its loop time either)
      const std::int64_t rebuilds0 = engine.rebuild_count();
      const Index listed = engine.neighbor_list().num_pairs();
      io::Progress progress("dem_throughput", static_cast<double>(steps), stderr, 10.0);
      const long long chunk = std::max(1LL, steps / 20);
      const auto t0 = std::chrono::steady_clock::now();
      const double cpu0 = cpu_seconds();
      for (long long done = 0; done < steps;) {
        const long long k = std::min(chunk, steps - done);
        engine.step(static_cast<int>(k));
        done += k;
        progress.update(static_cast<double>(done));
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double cpu = cpu_seconds() - cpu0;
      const dem::ContactCounts c1 = engine.contact_counts();
      const double ps = static_cast<double>(n) * static_cast<double>(steps) / wall;
      std::printf(
          "{\"program\": \"dem_throughput\", \"bed\": \"%s\", \"contact\": \"%s\", \"rolling\": \"%s\", \"particles\": %lld, "
          "\"steps\": %lld, \"threads\": %d, \"kernel\": \"%s\", \"wall_time_s\": %.6g, \"cpu_time_s\": %.6g, "
          "\"particle_steps_per_second\": %.6g, \"particle_steps_per_cpu_second\": %.6g, "
          "\"seconds_per_particle_step\": %.6g, \"contacts_per_particle\": %.6g, \"all_contacts_per_particle\": %.6g, "
          "\"pp_contacts\": %lld, \"wall_contacts\": %lld, \"pp_contacts_end\": %lld, \"wall_contacts_end\": %lld, "
          "\"neighbor_pairs\": %lld, \"rebuilds_timed\": %lld, \"kinetic_energy_start_J\": %.6g, "
          "\"kinetic_energy_end_J\": %.6g, \"state_hash\": \"%016llx\", \"omp_wait_policy\": \"%s\", "
          "\"sleep_speed\": %.6g, \"resting_end\": %lld, \"slept\": %lld, \"woken_by_contact\": %lld}\n",
          bed.c_str(), contact_name.c_str(), rolling_name.c_str(), static_cast<long long>(n), steps, threads,
          engine.uses_simd() ? "simd" : "scalar", wall, cpu, ps, static_cast<double>(n) * static_cast<double>(steps) / cpu,
          1.0 / ps,
          2.0 * static_cast<double>(g0.pairs) / static_cast<double>(n),
          (2.0 * static_cast<double>(g0.pairs) + static_cast<double>(g0.walls)) / static_cast<double>(n),
          static_cast<long long>(g0.pairs), static_cast<long long>(g0.walls), static_cast<long long>(c1.particle_pairs),
          static_cast<long long>(c1.wall), static_cast<long long>(listed),
          static_cast<long long>(engine.rebuild_count() - rebuilds0), ke0, engine.kinetic_energy(),
          static_cast<unsigned long long>(state_hash(engine.particles())),
          io::omp_wait_description().c_str(), sleep_speed, static_cast<long long>(engine.sleep_counts().asleep),
          static_cast<long long>(engine.sleep_counts().slept), static_cast<long long>(engine.sleep_counts().woken_contact));
    };
    if (rolling_name == "cdt")
      run.template operator()<dem::rolling::Cdt>();
    else
      run.template operator()<dem::rolling::None>();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem_throughput: error: %s\n", e.what());
    return 1;
  }
}

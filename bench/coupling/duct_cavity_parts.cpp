// SPDX-License-Identifier: MIT
// duct_cavity_parts: where the time of the coupled duct-cavity step goes, side by side with the same
// scene's DEM alone and fluid alone, in one invocation (docs/validation.md, "Run time").
//
//   DEM alone      dem::Engine over the duct-cavity scene (outlet, block) with the study's contact
//                  settings from the bed, N x interval steps, no coupling hooks
//   fluid alone    the fluid solver, N steps of interval x dt_dem from rest (sudden start: full flow)
//   coupled        the duct_cavity composition, N coupling steps from the bed (sudden start), with
//                  Coupler::timings() per part
// for each thread count given. Prints a table and one JSON line per row on stdout.
// With --liggghts (built with cfddem::liggghts), the DEM anchor in the same invocation: the same bed,
// scene and steps through dem::Engine with LIGGGHTS' contact treatment (contact_law=liggghts) on each
// thread count and through dem::Liggghts (LIGGGHTS 3.8, one rank), with the study's parametric contact
// settings (e = 0.69: LIGGGHTS accepts no e <= 0.05, the validation configuration's value).
// bench/coupling/duct_cavity_parts_anchors.sh adds the fluid anchor (OpenFOAM icoFoam).
//
// Usage: duct_cavity_parts --bed FILE [--steps N=20] [--threads 1,2] [--liggghts] [key=value ...]
//        (key=value: any duct_cavity configuration entry, e.g. fluid=staggered smoothing=false)
#include "../../examples/duct_cavity/setup.hpp"

#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/io/omp_wait.hpp>
#include <cfddem/io/particles_csv.hpp>
#ifdef CFDDEM_PARTS_LIGGGHTS
#include <cfddem/dem/liggghts.hpp>
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace duct_cavity;
using Clock = std::chrono::steady_clock;

namespace {
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using Engine = dem::Engine<dem::contact::HertzMindlin, dem::rolling::Cdt>;

template <class E>
void load(E& e, const io::ParticleTable& t, const geometry::Scene& scene) {
  Vec3Field x(3, t.size());
  ScalarField r(t.size());
  Index k = 0;
  for (Index i = 0; i < t.size(); ++i) {
    if (!scene.is_open(t.x.col(i))) continue;
    x.col(k) = t.x.col(i);
    r[k++] = t.radius[i];
  }
  x.conservativeResize(3, k);
  r.conservativeResize(k);
  e.add_particles(0, r, x);
}

/// Each force model of the set timed alone over the coupled particles' inputs of the last coupling
/// step (Coupler::particle_input, the input the DEM's forces came from), one thread, as a share of
/// the coupled step: what each model costs in the force evaluation (the rest of "forces" is the
/// interpolation, the spreading and the smoothing of the coupling fields).
template <class C>
void model_costs(const C& sim, double step_s) {
  const int reps = 20;
  std::vector<cfddem::force::ForceInput> in;
  std::vector<double> t_in(reps);
  for (int r = 0; r < reps; ++r) {  // the inputs: the fluid's fields at each particle (u, grad p, vorticity, ...)
    in.clear();
    const auto t0 = Clock::now();
    for (Index p = 0; p < static_cast<Index>(sim.dem().particle_count()); ++p)
      if (sim.coupled(p)) in.push_back(sim.particle_input(p));
    t_in[static_cast<std::size_t>(r)] = since(t0);
  }
  std::nth_element(t_in.begin(), t_in.begin() + reps / 2, t_in.end());
  double sink = 0.0;  // (keeps the evaluations from being optimised away)
  std::printf("# force models, each alone over %zu particle inputs (median of %d passes), as a share of the coupled step\n",
              in.size(), reps);
  std::printf("model %-22s %9.3g s per coupling step = %6.3f %% of the coupled step (%.3g ns per particle)\n",
              "(inputs: field queries)", t_in[reps / 2], 100.0 * t_in[reps / 2] / step_s,
              1e9 * t_in[reps / 2] / static_cast<double>(in.size()));
  sim.forces().for_each([&](const auto& m) {
    using M = std::remove_cvref_t<decltype(m)>;
    std::vector<double> t(reps);
    for (int r = 0; r < reps; ++r) {
      const auto t0 = Clock::now();
      for (const auto& x : in) {
        if constexpr (cfddem::drag::DragLaw<M>) sink += static_cast<double>(m.beta(cfddem::coupling::drag_input(x)));
        else if constexpr (!cfddem::force::is_noop_v<M>) sink += m.force(x).squaredNorm();
      }
      t[static_cast<std::size_t>(r)] = since(t0);
    }
    std::nth_element(t.begin(), t.begin() + reps / 2, t.end());
    const double med = t[static_cast<std::size_t>(reps / 2)];
    std::printf("model %-22s %9.3g s per coupling step = %6.3f %% of the coupled step (%.3g ns per particle)\n",
                std::string(M::name).c_str(), med, 100.0 * med / step_s, 1e9 * med / static_cast<double>(in.size()));
  });
  std::printf("# (checksum %g)\n", sink);
  std::fflush(stdout);
}
template <class Fluid>
void run(const Configuration& c, const io::ParticleTable& bed, int steps, int threads) {
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
  const SceneFacts s = scene_facts(c);
  const int interval = c.int_value("coupling_interval");
  // DEM alone
  double dem_alone = 0.0, psteps = 0.0;
  {
    Engine e(s.scene, materials(c), engine_params(c));
    load(e, bed, s.scene);
    e.step(interval);  // lists built, first sort done
    const auto t0 = Clock::now();
    for (int k = 0; k < steps; ++k) e.step(interval);
    dem_alone = since(t0) / steps;
    psteps = static_cast<double>(e.particle_count()) * interval / dem_alone;
  }
  // fluid alone
  double fluid_alone = 0.0;
  {
    Configuration cs = c;
    cs.set("start", "sudden", "duct_cavity_parts");
    Fluid fl(s.scene, inlet_of(cs, s), fluid_params<Fluid>(cs, s.dh));
    const double dt = interval * c.num("dt_dem");
    fl.step(dt);
    const auto t0 = Clock::now();
    for (int k = 0; k < steps; ++k) fl.step(dt);
    fluid_alone = since(t0) / steps;
  }
  // coupled
  Configuration cs = c;
  cs.set("start", "sudden", "duct_cavity_parts");
  Engine e(s.scene, materials(cs), engine_params(cs));
  load(e, bed, s.scene);
  Fluid fl(s.scene, inlet_of(cs, s), fluid_params<Fluid>(cs, s.dh));
  coupling::CouplerParams cp = coupler_params(cs);
  cp.print_advice = false;
  Coupled<Fluid, Engine> sim(fl, e, cp, forces(cs), {}, Smoothing(smoothing_params(cs)));
  configure(sim, cs);
  sim.initialize();
  sim.step();
  const coupling::CouplerTimings t_before = sim.timings();
  long long solves0 = 0, iters0 = 0;
  if constexpr (requires { sim.smoothing().solves(); }) {
    solves0 = sim.smoothing().solves();
    iters0 = sim.smoothing().total_iterations();
  }
  const auto t0 = Clock::now();
  for (int k = 0; k < steps; ++k) sim.step();
  const double total = since(t0) / steps;
  coupling::CouplerTimings tm = sim.timings();
  tm.dem = (tm.dem - t_before.dem) / steps;
  tm.void_fraction = (tm.void_fraction - t_before.void_fraction) / steps;
  tm.forces = (tm.forces - t_before.forces) / steps;
  tm.fluid = (tm.fluid - t_before.fluid) / steps;
  std::printf("%-10s %7d %9.4f %9.4f | %9.4f %9.4f %9.4f %9.4f %9.4f | %9.3g %9.3g\n", std::string(Fluid::name).substr(0, 10).c_str(),
              threads, dem_alone, fluid_alone, total, tm.dem, tm.void_fraction, tm.forces, tm.fluid, psteps,
              static_cast<double>(e.particle_count()) * interval / tm.dem);
  std::printf("{\"fluid\": \"%s\", \"threads\": %d, \"particles\": %lld, \"steps\": %d, \"dem_alone_s\": %.5f, "
              "\"fluid_alone_s\": %.5f, \"coupled_step_s\": %.5f, \"coupled_dem_s\": %.5f, \"coupled_void_fraction_s\": %.5f, "
              "\"coupled_forces_s\": %.5f, \"coupled_fluid_s\": %.5f, \"dem_alone_particle_steps_per_s\": %.4g, "
              "\"coupled_dem_particle_steps_per_s\": %.4g}\n",
              std::string(Fluid::name).c_str(), threads, static_cast<long long>(e.particle_count()), steps, dem_alone,
              fluid_alone, total, tm.dem, tm.void_fraction, tm.forces, tm.fluid, psteps,
              static_cast<double>(e.particle_count()) * interval / tm.dem);
  if constexpr (requires { sim.smoothing().solves(); }) {
    const long long ns = sim.smoothing().solves() - solves0, ni = sim.smoothing().total_iterations() - iters0;
    std::printf("# smoothing: %.3g solves and %.4g CG iterations per coupling step (%.3g per solve)\n",
                static_cast<double>(ns) / steps, static_cast<double>(ni) / steps,
                ns > 0 ? static_cast<double>(ni) / static_cast<double>(ns) : 0.0);
  }
  std::fflush(stdout);
  model_costs(sim, total);
}


/// The DEM anchor (--liggghts): the DEM alone on the same bed and scene, the parametric contact
/// settings, N x interval steps after one warm-up interval, through dem::Engine with LIGGGHTS'
/// contact treatment on each thread count and through dem::Liggghts on one rank.
void dem_anchor(const Configuration& base, const io::ParticleTable& bed, int steps, const std::vector<int>& threads) {
  Configuration c = base;
  apply_parametric_contact(c);
  const SceneFacts s = scene_facts(c);
  const int interval = c.int_value("coupling_interval");
  auto timed = [&](auto& e) {
    load(e, bed, s.scene);
    e.step(interval);  // lists built, first sort done
    const auto t0 = Clock::now();
    for (int k = 0; k < steps; ++k) e.step(interval);
    return std::pair{since(t0) / steps, static_cast<double>(e.particle_count())};
  };
  std::printf("# DEM anchor: the same bed and scene, the parametric contact settings (e 0.69, mu 0.4, mu_r 1.0 / 0.7), "
              "%d x %d steps\n", steps, interval);
  double engine_one = 0.0;
  for (int th : threads) {
#ifdef _OPENMP
    omp_set_num_threads(th);
#endif
    Engine e(s.scene, materials(c), engine_params(c), dem::contact::HertzMindlin::Params::liggghts());
    const auto [t, n] = timed(e);
    if (th == 1) engine_one = t;
    std::printf("dem anchor  dem::Engine (LIGGGHTS' contact treatment) %d thread(s): %9.4f s per coupling step, %9.3g "
                "particle-steps/s\n", th, t, n * interval / t);
    std::printf("{\"anchor\": \"dem::Engine\", \"threads\": %d, \"seconds_per_coupling_step\": %.5f, "
                "\"particle_steps_per_s\": %.4g}\n", th, t, n * interval / t);
  }
#ifdef CFDDEM_PARTS_LIGGGHTS
  dem::Liggghts<dem::rolling::Cdt> lg(s.scene, materials(c), engine_params(c));
  const auto [t, n] = timed(lg);
  std::printf("dem anchor  dem::Liggghts (LIGGGHTS 3.8) 1 rank:                %9.4f s per coupling step, %9.3g "
              "particle-steps/s%s\n", t, n * interval / t,
              engine_one > 0.0 ? (", " + std::to_string(t / engine_one) + "x dem::Engine on 1 thread").c_str() : "");
  std::printf("{\"anchor\": \"dem::Liggghts\", \"ranks\": 1, \"seconds_per_coupling_step\": %.5f, "
              "\"particle_steps_per_s\": %.4g}\n", t, n * interval / t);
#else
  std::printf("# dem::Liggghts: not built (needs libliggghts-dev and MPI: the CMake target cfddem::liggghts)\n");
#endif
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  io::prefer_polite_omp_wait(argv);
  try {
    std::string bed;
    int steps = 20;
    std::vector<int> threads{1, 2};
    bool anchor = false;
    Configuration c = schema();
    for (int a = 1; a < argc; ++a) {
      const std::string arg = argv[a];
      auto value = [&]() -> std::string {
        if (a + 1 >= argc) throw InvalidArgument(arg + " needs a value");
        return argv[++a];
      };
      if (arg == "--bed") bed = value();
      else if (arg == "--liggghts") anchor = true;
      else if (arg == "--steps") steps = std::stoi(value());
      else if (arg == "--threads") {
        threads.clear();
        std::stringstream ss(value());
        for (std::string t; std::getline(ss, t, ',');) threads.push_back(std::stoi(t));
      } else c.apply_override(arg);
    }
    require(!bed.empty(), "duct_cavity_parts", "--bed FILE is required (e.g. a duct_cavity run's bed.csv)");
    const io::ParticleTable t = io::read_particles_csv(bed);
    std::printf("# per coupling step [s] (interval %d): DEM alone, fluid alone | coupled: total, DEM, void fraction "
                "(+ smoothing), forces (+ spreading, smoothing), fluid | particle-steps/s alone, coupled\n",
                c.int_value("coupling_interval"));
    std::printf("%-10s %7s %9s %9s | %9s %9s %9s %9s %9s | %9s %9s\n", "fluid", "threads", "dem", "fluid", "coupled",
                "dem", "vf", "forces", "fluid", "ps/s", "ps/s");
    for (int th : threads) {
      if (c.str("fluid") == "collocated") run<fluid::CollocatedPiso>(c, t, steps, th);
      else run<fluid::Piso>(c, t, steps, th);
    }
    if (anchor) dem_anchor(c, t, steps, threads);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "duct_cavity_parts: %s\n", e.what());
    return 1;
  }
}

// SPDX-License-Identifier: MIT
// duct_cavity --dem liggghts: the coupled run on dem::Liggghts (LIGGGHTS 3.8, docs/liggghts.md), in
// its own translation unit (built only with the CMake target cfddem::liggghts) so that the main one
// does not compile these four couplers.
//
// Ranks (`mpirun -np N duct_cavity --dem liggghts ...`): rank 0 runs the whole program. For each
// case it broadcasts the configuration (JSON) and constructs dem::Liggghts on MPI_COMM_WORLD; the
// other ranks construct the same instance from the same configuration and serve() it until rank 0
// destroys it, then wait for the next case. At the end (also after an error) rank 0 broadcasts "no
// more cases", so the others never wait forever. A set-up LIGGGHTS refuses fails on every rank alike
// (its errors are collective); the other ranks drop that case and wait for the next message.
#include "run_case.hpp"

#include <cfddem/dem/liggghts.hpp>

#include <mpi.h>

#include <algorithm>
#include <string>
#include <vector>

namespace duct_cavity {

namespace {

/// The broadcast that opens a case on the serving ranks: the configuration's length, then its JSON
/// text; a negative length ends the service.
void broadcast_case(const std::string& cfg_json) {
  long long n = static_cast<long long>(cfg_json.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  MPI_Bcast(const_cast<char*>(cfg_json.data()), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}
/// After a case's configuration: every rank says whether it could read it (rank 0 throws naming a
/// rank that could not, before any collective set-up the others would never join).
void agree_on_case(bool ok, const std::string& why) {
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (!ok) std::fprintf(stderr, "duct_cavity: a serving rank could not read the configuration: %s\n", why.c_str());
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0 && all == 0)
    throw InvalidArgument("duct_cavity: --dem liggghts: a serving rank could not read the case's configuration (its "
                          "message is above)");
}
void broadcast_end() {
  long long n = -1;
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
}

bool mpi_running() {
  int flag = 0;
  MPI_Initialized(&flag);
  return flag != 0;
}

/// The engine parameters of the coupled run, the same function of the configuration on every rank.
dem::EngineParams liggghts_params(const Configuration& c) { return coupled_engine_params(c); }

template <class Rolling>
void serve_case(const Configuration& c) {
  dem::Liggghts<Rolling> d(scene_facts(c).scene, materials(c), liggghts_params(c), MPI_COMM_WORLD);
  d.serve();
}

}  // namespace

template <class Rolling>
struct DemHooks<dem::Liggghts<Rolling>> {
  using Engine = dem::Liggghts<Rolling>;
  static constexpr bool checkpoints = false;

  /// What dem::Liggghts cannot do, refused before the fill. (The added mass: the virtual-mass force
  /// gives X = C_add rho_f / rho_p, the same for every bead of the one bead material; Liggghts::step
  /// checks it is uniform and refuses otherwise. The coupler hands the DEM no torque.)
  static void check(const Case& cs) {
    const Configuration& c = cs.cfg;
    auto refuse = [](const std::string& what) { throw InvalidArgument("duct_cavity: --dem liggghts: " + what); };
    if (cs.checkpoint_every > 0.0)
      refuse("--checkpoint-every needs --dem engine (dem::Liggghts saves no state; LIGGGHTS' restart files hold "
             "neither cfddem's ids nor the coupler's state)");
    if (!cs.restart.empty()) refuse("--restart needs --dem engine (dem::Liggghts saves no state)");
    if (c.num("sleep_speed") > 0.0)
      refuse("sleep_speed = " + cfddem::detail::format_value(c.num("sleep_speed")) +
             " m/s: resting beads are dem::Engine's (LIGGGHTS 3.8 has none); set sleep_speed=0 or use --dem engine");
    if (c.str("contact_law") == "calibrated")
      refuse("contact_law = calibrated is dem::Engine's default law; LIGGGHTS runs its own (contact_law liggghts or "
             "auto)");
    for (const char* k : {"restitution_pp", "restitution_pw"})
      if (!(c.num(k) > 0.05))
        refuse(std::string(k) + " = " + cfddem::detail::format_value(c.num(k)) +
               " out of LIGGGHTS 3.8's range (0.05, 1] (its sanity check '0.05 < coefficientRestitution <= 1 "
               "required'); set e.g. " + k + "=0.06, or use --dem engine");
  }

  static Engine make(const Case& cs, const geometry::Scene& scene, const dem::MaterialTable& mats,
                     const dem::EngineParams& ep) {
    (void)ep;  // the serving ranks build the same parameters from the configuration
    if (mpi_running()) {
      int size = 1;
      MPI_Comm_size(MPI_COMM_WORLD, &size);
      if (size > 1) {
        broadcast_case(cs.cfg.to_json().dump());
        agree_on_case(true, "");
        return Engine(scene, mats, liggghts_params(cs.cfg), MPI_COMM_WORLD);
      }
    }
    return Engine(scene, mats, liggghts_params(cs.cfg));
  }

  /// --bed: read and checked into a dem::Engine (ids, types, radii, overlaps, as for --dem engine),
  /// then added to LIGGGHTS at rest, one add_particles per run of equal type. dem::Liggghts numbers
  /// the beads itself (0, 1, ... in the file's order), so bed.csv holds new ids.
  static io::BedLoadReport add_bed(Engine& engine, const BedIn& bed, const io::BedLoadParams& bp) {
    dem::Engine<dem::contact::HertzMindlin, Rolling> reader(engine.scene(), engine.materials(), engine_params_of(engine));
    const io::BedLoadReport rep = io::add_bed(reader, bed.table, bed.path, bp);
    const dem::ParticleSet& ps = reader.particles();
    std::vector<Index> order(static_cast<std::size_t>(ps.size()));
    for (Index i = 0; i < ps.size(); ++i) order[static_cast<std::size_t>(i)] = i;
    std::sort(order.begin(), order.end(), [&](Index a, Index b) { return ps.id[static_cast<std::size_t>(a)] < ps.id[static_cast<std::size_t>(b)]; });
    for (std::size_t i0 = 0; i0 < order.size();) {
      std::size_t i1 = i0 + 1;
      const int type = ps.type[static_cast<std::size_t>(order[i0])];
      while (i1 < order.size() && ps.type[static_cast<std::size_t>(order[i1])] == type) ++i1;
      const Index k = static_cast<Index>(i1 - i0);
      ScalarField r(k);
      Vec3Field x(3, k);
      for (Index q = 0; q < k; ++q) {
        const Index p = order[i0 + static_cast<std::size_t>(q)];
        r[q] = ps.radius[p];
        x.col(q) = ps.x.col(p);
      }
      engine.add_particles(type, r, x);
      i0 = i1;
    }
    return rep;
  }

  static json describe(const Engine& e, const Case&) {
    json per_rank = json::array();
    for (int n : e.particles_per_rank()) per_rank.push_back(n);
    return json{{"engine", "dem::Liggghts"},
                {"contact_law", "liggghts"},
                {"ranks", e.ranks()},
                {"particles_per_rank", per_rank},
                {"exchange_s", e.exchange_seconds()},
                {"liggghts_run_s", e.run_seconds()}};
  }

 private:
  /// The reader engine: the coupled parameters without resting beads (check() refused them anyway).
  static dem::EngineParams engine_params_of(const Engine& e) {
    dem::EngineParams p = e.params();
    p.sleep = dem::SleepParams{};
    return p;
  }
};

void check_liggghts_case(const Case& cs) { DemHooks<dem::Liggghts<dem::rolling::Cdt>>::check(cs); }

json run_case_liggghts(const Case& cs, const std::optional<BedIn>& bed_in, const std::string& dir) {
  using Cdt = dem::Liggghts<dem::rolling::Cdt>;
  using Epsd = dem::Liggghts<dem::rolling::Epsd>;
  const bool collocated = cs.cfg.str("fluid") == "collocated", cdt = cs.cfg.str("rolling") == "cdt";
  if (collocated && cdt) return run_case<fluid::CollocatedPiso, Cdt>(cs, bed_in, dir);
  if (collocated) return run_case<fluid::CollocatedPiso, Epsd>(cs, bed_in, dir);
  if (cdt) return run_case<fluid::Piso, Cdt>(cs, bed_in, dir);
  return run_case<fluid::Piso, Epsd>(cs, bed_in, dir);
}

int run_with_liggghts_ranks(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int rc = 0;
  if (rank == 0) {
    rc = run_program(argc, argv);  // every dem::Liggghts of it is destroyed (its ranks released) on return
    if (size > 1) broadcast_end();
  } else {
    for (;;) {
      long long n = 0;
      MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
      if (n < 0) break;
      std::string text(static_cast<std::size_t>(n), '\0');
      MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
      Configuration c = schema();
      std::string why;
      try {
        const json j = json::parse(text);  // (named: items() of a temporary would dangle in the loop)
        for (const auto& [k, v] : j.items()) c.set(k, v, "rank 0");
      } catch (const std::exception& e) {
        why = e.what();
      }
      agree_on_case(why.empty(), why);
      if (!why.empty()) continue;
      try {
        if (c.str("rolling") == "cdt") serve_case<dem::rolling::Cdt>(c);
        else serve_case<dem::rolling::Epsd>(c);
      } catch (const std::exception&) {
        // rank 0 met the same error (the same configuration; LIGGGHTS' errors are collective) and reports it
      }
    }
  }
  MPI_Finalize();
  return rc;
}

}  // namespace duct_cavity

// SPDX-License-Identifier: MIT
/// @file liggghts.hpp  dem::Liggghts<Rolling>: the DemEngine concept on a LIGGGHTS 3.8 instance (the
/// DEM half of CFDEMcoupling), built from the same Scene, MaterialTable and EngineParams as dem::Engine.
///
/// Needs the CMake target cfddem::liggghts (defined only when LIGGGHTS and MPI are found). docs/liggghts.md
/// has the design; in short:
/// - Setup: the scene becomes LIGGGHTS commands: `create_box` around the domain, `fix wall/gran
///   primitive` planes for wall and inlet faces and axis-aligned scene planes, a `fix mesh/surface`
///   (an STL file written for the purpose) per solid box, the material table as `fix property/global`
///   (youngsModulus, poissonsRatio, coefficientRestitution, coefficientFriction and, with rolling
///   resistance, coefficientRollingFriction / coefficientRollingViscousDamping), and `pair_style gran
///   model hertz tangential history [rolling_friction cdt|epsd]`, integrated by `fix nve/sphere`. That
///   is contact::HertzMindlin with HertzMindlin::Params::liggghts(): the tensile end of a damped
///   contact, beta(e) unchanged, the half-step dashpot and the spring-only Coulomb test.
/// - Coupling hook: CFDEMcoupling's own fixes, `fix couple/cfd couple_every 0 mpi` and `fix
///   couple/cfd/force/implicit`, which add F = Ksl (u_f - v) + dragforce in every DEM step with the
///   velocity of that step (the per-step implicit drag of coupling_beta()). Their per-atom arrays
///   Ksl, uf and dragforce are written through the library interface (lammps_extract_fix) rather than
///   CFDEMcoupling's cfd_datacoupling_mpi, which all-reduces arrays of length max id on every rank
///   each coupling step: here the fluid lives on one rank, so a gather to it and a scatter back is
///   the whole exchange.
/// - Ranks: LIGGGHTS runs on every rank of the communicator with its own domain decomposition. Rank 0
///   owns the views the coupler reads (positions, velocities, ... in ascending id order, gathered after
///   every step() call) and drives the others, which sit in serve() and follow its commands.
/// - Errors: a LIGGGHTS error becomes cfddem::InvalidArgument (a command built from the input was
///   refused) or cfddem::NumericalError (a run failed) with LIGGGHTS' message (liggghts/error_trap.hpp);
///   the instance is unusable afterwards and every later call says so.
///
/// Differences from dem::Engine (measured in tests/dem/liggghts_test.cpp and docs/liggghts.md): with
/// HertzMindlin::Params::liggghts() dem::Engine gives the same collisions, CDT rolling and coupled
/// settling to round-off. Here outlet deletion happens after each step(n) call (dem::Engine: every
/// step); the coupling torque is not supported (couple/cfd/force/implicit in 3.8 applies none), so
/// step() refuses a non-zero one; the added-mass coefficient X must be the same for every particle
/// (LIGGGHTS' `fix nve/sphere update CAddRhoFluid X` is one global value; step() applies it and
/// refuses a non-uniform X); scene planes must be axis-aligned (LIGGGHTS primitives).
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/material.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/concepts.hpp>
#include <cfddem/dem/contact/hertz_mindlin.hpp>
#include <cfddem/dem/engine_params.hpp>
#include <cfddem/dem/liggghts/error_trap.hpp>
#include <cfddem/dem/liggghts/scene_commands.hpp>
#include <cfddem/dem/material_table.hpp>
#include <cfddem/dem/pair_table.hpp>
#include <cfddem/dem/particle_set.hpp>
#include <cfddem/dem/rolling/cdt.hpp>
#include <cfddem/dem/rolling/epsd.hpp>
#include <cfddem/dem/rolling/none.hpp>
#include <cfddem/dem/state_checks.hpp>
#include <cfddem/dem/time_step_limits.hpp>
#include <cfddem/dem/walls/wall_set.hpp>
#include <cfddem/geometry/scene.hpp>

#include <mpi.h>
#include <unistd.h>

#include <liggghts/lammps.h>  // LAMMPS_NS::LAMMPS::screen (see the constructor)
#include <liggghts/library.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace cfddem::dem {

namespace detail {
/// Initialises MPI (and finalises it at exit) when the program has not: the serial case.
inline void ensure_mpi_initialised() {
  int flag = 0;
  MPI_Initialized(&flag);
  if (flag) return;
  MPI_Init(nullptr, nullptr);
  std::atexit([] {
    int done = 0;
    MPI_Finalized(&done);
    if (!done) MPI_Finalize();
  });
}
}  // namespace detail

template <class Rolling = rolling::None>
class Liggghts {
  static_assert(std::is_same_v<Rolling, rolling::None> || std::is_same_v<Rolling, rolling::Cdt> ||
                    std::is_same_v<Rolling, rolling::Epsd>,
                "dem::Liggghts maps rolling::None, rolling::Cdt and rolling::Epsd onto LIGGGHTS' rolling_friction "
                "off, cdt and epsd; other rolling laws have no LIGGGHTS counterpart");

 public:
  using ContactLaw = contact::HertzMindlin;
  using RollingLaw = Rolling;

  /// Serial: one LIGGGHTS instance on MPI_COMM_SELF (MPI is initialised here if the program has not).
  Liggghts(geometry::Scene scene, MaterialTable materials, EngineParams params)
      : Liggghts(std::move(scene), std::move(materials), params, MPI_COMM_NULL) {}

  /// LIGGGHTS on every rank of @p comm (MPI must be initialised; MPI_COMM_NULL means serial). Every
  /// rank constructs; then rank 0 uses the object and the others call serve(). Throws InvalidArgument
  /// on bad parameters, a scene LIGGGHTS cannot represent, or a setting LIGGGHTS refuses (its message).
  Liggghts(geometry::Scene scene, MaterialTable materials, EngineParams params, MPI_Comm comm)
      : scene_(std::move(scene)),
        materials_(std::move(materials)),
        params_(params),
        contact_(contact::HertzMindlin::Params::liggghts()),
        walls_(scene_) {
    params_.validate();
    require(materials_.type_count() > 0, "Liggghts", "the material table is empty");
    materials_.check_type(params_.wall_type, "EngineParams: wall_type");
    require(detail::liggghts_error_trap_linked(), "Liggghts", "the LIGGGHTS error trap is not linked");
    if (comm == MPI_COMM_NULL) {
      detail::ensure_mpi_initialised();
      comm = MPI_COMM_SELF;
    } else {
      int flag = 0;
      MPI_Initialized(&flag);
      require(flag != 0, "Liggghts", "a communicator was passed but MPI is not initialised; call MPI_Init first "
                                     "or use the serial constructor");
    }
    MPI_Comm_dup(comm, &comm_);
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
    const int nt = materials_.type_count();
    coeff_ = pair_coefficient_table(contact_, materials_);
    min_radius_.assign(static_cast<std::size_t>(nt), INFINITY);
    if (params_.reference_radius > 0.0) check_dt_(compute_limits_(reference_radii(params_, nt)));
    // Everything that can be refused before LIGGGHTS sees it (named in cfddem's terms).
    long long tag = static_cast<long long>(getpid());  // names the solid-box files, the same on every rank
    MPI_Bcast(&tag, 1, MPI_LONG_LONG, 0, comm_);
    const std::vector<std::string> setup =
        liggghts::scene_commands(scene_, materials_, params_, liggghts::rolling_style<Rolling>(), rank_ == 0, tag);
    MPI_Barrier(comm_);  // the files exist before any rank reads them
    // (-screen none would leave LIGGGHTS' screen pointer null, which its STL reader prints to unchecked)
    const char* args[] = {"liggghts", "-screen", "/dev/null", "-log", "none"};
    lammps_open(5, const_cast<char**>(args), comm_, &lmp_);
    // LIGGGHTS opens the screen file on rank 0 only and leaves the others' null, but some of its
    // code prints to it unchecked (fix nve/sphere's CAddRhoFluid note: a crash on rank 1)
    if (rank_ != 0) {
      devnull_ = std::fopen("/dev/null", "w");
      static_cast<LAMMPS_NS::LAMMPS*>(lmp_)->screen = devnull_;
    }
    try {
      for (const auto& c : setup) command_local_(c);
    } catch (const LiggghtsError& e) {
      lammps_close(lmp_);
      lmp_ = nullptr;
      if (devnull_ != nullptr) std::fclose(devnull_);
      MPI_Comm_free(&comm_);
      if (rank_ == 0) liggghts::remove_scene_files(scene_, tag);
      throw InvalidArgument(std::string("Liggghts: LIGGGHTS refused the set-up built from the scene, materials and "
                                        "parameters (command '") +
                            last_command_ + "'): " + e.what());
    }
    MPI_Barrier(comm_);
    if (rank_ == 0) liggghts::remove_scene_files(scene_, tag);
  }

  Liggghts(const Liggghts&) = delete;
  Liggghts& operator=(const Liggghts&) = delete;

  /// Rank 0 releases the other ranks from serve(); every rank closes its LIGGGHTS instance.
  ~Liggghts() {
    if (lmp_ == nullptr) return;
    if (rank_ == 0 && size_ > 1) {
      Header h{op_stop, 0, 0};
      MPI_Bcast(&h, 3, MPI_LONG_LONG, 0, comm_);
    }
    if (!failed_) {  // (a failed instance may hold a half-done command: leak it, and its screen)
      lammps_close(lmp_);
      if (devnull_ != nullptr) std::fclose(devnull_);
    }
    MPI_Comm_free(&comm_);
  }

  // ---- ranks ----
  [[nodiscard]] int rank() const noexcept { return rank_; }
  [[nodiscard]] int ranks() const noexcept { return size_; }
  [[nodiscard]] bool is_root() const noexcept { return rank_ == 0; }

  /// On ranks other than 0: follows rank 0's commands until rank 0 destroys its object. An error
  /// LIGGGHTS raises on all ranks is reported on rank 0; here it only ends the service.
  void serve() {
    require(rank_ != 0, "Liggghts::serve", "rank 0 drives the instance; only the other ranks serve");
    for (;;) {
      Header h{};
      MPI_Bcast(&h, 3, MPI_LONG_LONG, 0, comm_);
      if (h.op == op_stop) return;
      try {
        serve_one_(h);
      } catch (const LiggghtsError&) {
        failed_ = true;
      }
    }
  }

  // ---- particles (rank 0) ----

  /// Adds a sphere of material @p type (density from the table); returns its id. Same checks as
  /// dem::Engine::add_particle (state_checks.hpp), then LIGGGHTS `create_atoms`.
  std::int64_t add_particle(int type, double radius, const Vec3& x, const Vec3& v = Vec3::Zero(),
                            const Vec3& omega = Vec3::Zero()) {
    Vec3Field xs = x, vs = v, ws = omega;
    return add_particles(type, ScalarField::Constant(1, radius), xs, vs, ws);
  }

  /// Adds x.cols() spheres of @p type; returns the first new id (the ids are consecutive).
  std::int64_t add_particles(int type, const ScalarField& radius, const Vec3Field& x, const Vec3Field& v = Vec3Field(),
                             const Vec3Field& omega = Vec3Field()) {
    root_only_("add_particles");
    materials_.check_type(type, "Liggghts::add_particles");
    require(radius.size() == x.cols(), "Liggghts::add_particles", "radius and position counts differ");
    require(v.cols() == 0 || v.cols() == x.cols(), "Liggghts::add_particles", "velocity count differs");
    require(omega.cols() == 0 || omega.cols() == x.cols(), "Liggghts::add_particles", "omega count differs");
    if (radius.size() == 0) return next_id_;
    require_positive("Liggghts::add_particles", "radius", radius.minCoeff(), "m");
    ParticleSet existing;
    if (particle_count() > 0) existing.add_many(0, radii_, 1.0, x_);
    check_placement(scene_, walls_, existing, radius, x, v, omega, params_.max_placement_overlap, next_id_,
                    "Liggghts::add_particles");
    admit_radius_(type, radius.minCoeff());
    const Index k = radius.size();
    const double density = materials_.material(type).density;
    std::vector<double> rows(static_cast<std::size_t>(k * new_row));
    for (Index q = 0; q < k; ++q) {
      double* r = &rows[static_cast<std::size_t>(q * new_row)];
      r[0] = static_cast<double>(next_id_ + q);
      r[1] = radius[q];
      r[2] = density;
      for (int a = 0; a < 3; ++a) {
        r[3 + a] = v.cols() ? v(a, q) : 0.0;
        r[6 + a] = omega.cols() ? omega(a, q) : 0.0;
      }
    }
    const std::int64_t first = next_id_;
    const Index before = particle_count();
    guarded_("add_particles", [&] {
      for (Index q = 0; q < k; ++q) command_(liggghts::create_atom_command(type, Vec3(x.col(q))));
      broadcast_(op_set_new, static_cast<long long>(k), 0);
      set_new_(rows);
      // LIGGGHTS checks the pair settings (such as 0.05 < e <= 1) only at a run's set-up, and refuses
      // one without atoms: this is where a refused material table is reported
      command_("run 0 post no");
      // the first run's set-up re-creates the per-atom property arrays at their defaults (measured:
      // cfddem_id back to -1), so the new atoms' values are written again
      broadcast_(op_set_new, static_cast<long long>(k), 0);
      set_new_(rows);
      gather_();
    });
    next_id_ += k;
    setup_needed_ = true;
    require(particle_count() == before + k, "Liggghts::add_particles",
            "LIGGGHTS created " + std::to_string(particle_count() - before) + " of " + std::to_string(k) +
                " particles (a centre on the domain boundary?)");
    return first;
  }

  /// Removes the particle with @p id.
  void remove_particle(std::int64_t id) {
    root_only_("remove_particle");
    const auto it = std::lower_bound(ids_.begin(), ids_.end(), id);
    require(it != ids_.end() && *it == id, "Liggghts::remove_particle", "id = " + std::to_string(id) + " not present");
    delete_tags_({tags_[static_cast<std::size_t>(it - ids_.begin())]});
  }

  /// Deletes every particle for which pred(x, index) is true; returns how many.
  template <class Pred>
  Index delete_if(Pred&& pred) {
    root_only_("delete_if");
    std::vector<long long> tags;
    for (Index i = 0; i < particle_count(); ++i)
      if (pred(Vec3(x_.col(i)), i)) tags.push_back(tags_[static_cast<std::size_t>(i)]);
    const Index before = particle_count();
    if (!tags.empty()) delete_tags_(tags);
    deleted_ += before - particle_count();
    return before - particle_count();
  }

  // ---- time stepping (rank 0) ----

  /// Advances @p n steps: hands the coupling arrays to LIGGGHTS (the added-mass ratio, when it
  /// changed, as the integration fix), `run n`, deletes particles past outlet faces, gathers the new
  /// state. Throws InvalidArgument on a non-zero coupling torque or a non-uniform added-mass
  /// coefficient, NumericalError (with LIGGGHTS' message) when the run fails.
  void step(int n = 1) {
    root_only_("step");
    if (n <= 0) return;
    const double x_add = check_coupling_supported_();
    const Index before = particle_count();
    guarded_("step", [&] {
      using Clock = std::chrono::steady_clock;
      const auto t0 = Clock::now();
      apply_added_mass_(x_add);
      scatter_coupling_();
      const auto t1 = Clock::now();
      // As CFDEMcoupling's runLiggghts: `pre no` unless the atoms changed since the last run (a full
      // set-up re-neighbours and, measured, perturbs the wall contacts' tangential history)
      command_("run " + std::to_string(n) + (setup_needed_ ? " post no" : " pre no post no"));
      setup_needed_ = false;
      const auto t2 = Clock::now();
      for (int f = 0; f < 6; ++f)
        if (scene_.faces[static_cast<std::size_t>(f)] == geometry::FaceKind::outlet)
          command_("delete_atoms region " + liggghts::outlet_region(f) + " compress no");
      const auto t3 = Clock::now();
      gather_();
      const auto t4 = Clock::now();
      exchange_seconds_ += std::chrono::duration<double>((t1 - t0) + (t4 - t3)).count();
      run_seconds_ += std::chrono::duration<double>(t2 - t1).count();
    });
    time_ += n * params_.dt;
    steps_ += n;
    deleted_ += before - particle_count();
    if (particle_count() != before) setup_needed_ = true;
  }

  /// Runs a LIGGGHTS input command on every rank (for settings cfddem has no name for, such as an
  /// output fix); rank 0 only. A refused command throws InvalidArgument with LIGGGHTS' message.
  void command(const std::string& c) {
    root_only_("command");
    guarded_("command", [&] {
      command_(c);
      gather_();
    });
    setup_needed_ = true;
  }

  // ---- views (rank 0; indices in ascending id order) ----
  [[nodiscard]] Index particle_count() const noexcept { return static_cast<Index>(ids_.size()); }
  [[nodiscard]] const Vec3Field& positions() const noexcept { return x_; }
  [[nodiscard]] const Vec3Field& velocities() const noexcept { return v_; }
  [[nodiscard]] const Vec3Field& angular_velocities() const noexcept { return w_; }
  [[nodiscard]] const ScalarField& radii() const noexcept { return radii_; }
  [[nodiscard]] const ScalarField& masses() const noexcept { return masses_; }
  [[nodiscard]] std::span<const std::int64_t> ids() const noexcept { return {ids_.data(), ids_.size()}; }
  [[nodiscard]] const std::vector<int>& types() const noexcept { return types_; }
  [[nodiscard]] double dt() const noexcept { return params_.dt; }
  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] std::int64_t step_count() const noexcept { return steps_; }
  [[nodiscard]] const EngineParams& params() const noexcept { return params_; }
  [[nodiscard]] Vec3 gravity() const noexcept { return params_.gravity; }
  [[nodiscard]] const MaterialTable& materials() const noexcept { return materials_; }
  [[nodiscard]] const geometry::Scene& scene() const noexcept { return scene_; }
  [[nodiscard]] const WallSet& walls() const noexcept { return walls_; }
  [[nodiscard]] const contact::HertzMindlin& contact_law() const noexcept { return contact_; }
  [[nodiscard]] TimeStepLimits limits() const { return limits_; }
  /// Wall time rank 0 spent gathering the particles and scattering the coupling data so far [s]
  /// (the exchange cost of keeping the fluid on one rank; docs/liggghts.md has measurements).
  [[nodiscard]] double exchange_seconds() const noexcept { return exchange_seconds_; }
  /// Wall time rank 0 spent in LIGGGHTS `run` commands so far [s].
  [[nodiscard]] double run_seconds() const noexcept { return run_seconds_; }
  /// Particles each rank held at the last gather (LIGGGHTS' domain decomposition; rank 0 only).
  [[nodiscard]] const std::vector<int>& particles_per_rank() const noexcept { return counts_; }
  /// Particles deleted at outlet faces and by delete_if / remove_particle.
  [[nodiscard]] std::int64_t deleted_count() const noexcept { return deleted_; }
  [[nodiscard]] double kinetic_energy() const noexcept {
    double e = 0.0;
    for (Index i = 0; i < particle_count(); ++i) {
      const double m = masses_[i], r = radii_[i];
      e += 0.5 * m * v_.col(i).squaredNorm() + 0.5 * 0.4 * m * r * r * w_.col(i).squaredNorm();
    }
    return e;
  }

  // ---- coupling hooks (rank 0; per index, handed to LIGGGHTS at the next step()) ----
  [[nodiscard]] ScalarField& coupling_beta() noexcept { return beta_; }
  [[nodiscard]] Vec3Field& coupling_fluid_velocity() noexcept { return uf_; }
  [[nodiscard]] Vec3Field& coupling_force() noexcept { return fc_; }
  /// Must stay zero (step() refuses other values; see the file comment).
  [[nodiscard]] Vec3Field& coupling_torque() noexcept { return tc_; }
  /// X = m_add / m: the same value for every particle (within added_mass_tolerance), applied as
  /// LIGGGHTS' global `CAddRhoFluid`; step() refuses a non-uniform X.
  [[nodiscard]] ScalarField& added_mass_coefficient() noexcept { return xa_; }
  /// The added-mass ratio the integration fix uses now (`fix nve/sphere update CAddRhoFluid`).
  [[nodiscard]] double applied_added_mass_ratio() const noexcept { return applied_xa_; }

  /// "The same X": |X_i - X_0| <= added_mass_tolerance (1 + X_0), i.e. the inertias m (1 + X) agree
  /// to 1e-12 relative. The coupler computes each X = m_add / m from the particle's own volume and
  /// mass, so one ratio arrives with a few ulps (1e-16) of scatter; a physical difference (another
  /// density or fluid) is orders of magnitude larger. The particle with the lowest id sets the value.
  static constexpr double added_mass_tolerance = 1e-12;

 private:
  // One gathered atom: id, LIGGGHTS tag, type, x, v, omega, radius, mass.
  static constexpr int gather_row = 14;
  // One new atom: id, radius, density, v, omega.
  static constexpr int new_row = 9;
  // One scattered atom: Ksl, uf, dragforce.
  static constexpr int scatter_row = 7;
  enum : long long { op_stop = 0, op_command = 1, op_set_new = 2, op_gather = 3, op_scatter = 4 };
  struct Header {
    long long op, a, b;
  };

  geometry::Scene scene_;
  MaterialTable materials_;
  EngineParams params_;
  contact::HertzMindlin contact_;
  WallSet walls_;
  std::vector<contact::PairCoefficients> coeff_;
  std::vector<double> min_radius_;
  TimeStepLimits limits_;
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  void* lmp_ = nullptr;
  std::FILE* devnull_ = nullptr;  ///< the screen of ranks other than 0
  bool failed_ = false;
  bool setup_needed_ = true;  ///< the next run needs LIGGGHTS' full set-up (atoms added or deleted)
  std::string last_command_;
  std::string failure_;
  double time_ = 0.0;
  double applied_xa_ = 0.0;  ///< CAddRhoFluid of the integration fix (0: plain nve/sphere)
  double exchange_seconds_ = 0.0, run_seconds_ = 0.0;
  std::int64_t steps_ = 0, deleted_ = 0, next_id_ = 0;

  // rank 0: the gathered state, ascending id
  Vec3Field x_, v_, w_;
  ScalarField radii_, masses_;
  std::vector<std::int64_t> ids_;
  std::vector<long long> tags_;
  std::vector<int> types_;
  ScalarField beta_, xa_;
  Vec3Field uf_, fc_, tc_;
  std::vector<int> counts_, displs_;  // per rank, in atoms, of the last gather
  std::vector<Index> from_gathered_;  // index i <- row from_gathered_[i] of the last gather

  void root_only_(const char* what) const {
    require(rank_ == 0, std::string("Liggghts::") + what, "call on rank 0 only; the other ranks run serve()");
    require(!failed_, std::string("Liggghts::") + what,
            "the LIGGGHTS instance failed earlier (" + failure_ + "); construct a new dem::Liggghts");
  }

  /// Runs @p f; a LIGGGHTS error inside becomes InvalidArgument (step: NumericalError) naming the command.
  template <class F>
  void guarded_(const char* what, F&& f) {
    try {
      f();
    } catch (const LiggghtsError& e) {
      failed_ = true;
      failure_ = std::string("'") + last_command_ + "': " + e.what();
      const std::string msg = std::string("Liggghts::") + what + ": LIGGGHTS error in command " + failure_;
      if (std::string_view(what) == "step")
        throw NumericalError(msg + " (" + dem::detail::step_time(steps_, time_) + ")");
      throw InvalidArgument(msg);
    }
  }

  void command_local_(const std::string& c) {
    last_command_ = c;
    lammps_command(lmp_, const_cast<char*>(c.c_str()));
  }
  void broadcast_(long long op, long long a, long long b) {
    if (size_ == 1) return;
    Header h{op, a, b};
    MPI_Bcast(&h, 3, MPI_LONG_LONG, 0, comm_);
  }
  /// A command on every rank (rank 0 broadcasts it first).
  void command_(const std::string& c) {
    if (size_ > 1) {
      broadcast_(op_command, static_cast<long long>(c.size()), 0);
      MPI_Bcast(const_cast<char*>(c.data()), static_cast<int>(c.size()), MPI_CHAR, 0, comm_);
    }
    command_local_(c);
  }

  void serve_one_(const Header& h) {
    if (h.op == op_command) {
      std::string c(static_cast<std::size_t>(h.a), '\0');
      MPI_Bcast(c.data(), static_cast<int>(h.a), MPI_CHAR, 0, comm_);
      command_local_(c);
    } else if (h.op == op_set_new) {
      set_new_({});
    } else if (h.op == op_gather) {
      gather_local_();
    } else if (h.op == op_scatter) {
      scatter_local_();
    }
  }

  // ---- per-atom access of the local atoms ----
  [[nodiscard]] int nlocal_() const { return *static_cast<int*>(lammps_extract_atom(lmp_, const_cast<char*>("nlocal"))); }
  template <class T>
  [[nodiscard]] T atom_(const char* name) const {
    return static_cast<T>(lammps_extract_atom(lmp_, const_cast<char*>(name)));
  }
  [[nodiscard]] double* fix_vector_(const char* id) const {
    return static_cast<double*>(lammps_extract_fix(lmp_, const_cast<char*>(id), 1, 1, 0, 0));
  }
  [[nodiscard]] double** fix_array_(const char* id) const {
    return static_cast<double**>(lammps_extract_fix(lmp_, const_cast<char*>(id), 1, 2, 0, 0));
  }

  /// Collective (after rank 0's op_set_new): the atoms just created get radius, mass, density,
  /// velocity, spin and cfddem id from rank 0's rows. LIGGGHTS gives each `create_atoms single` the
  /// tag (largest tag present) + 1, so the batch holds tags first, first + 1, ... in row order, with
  /// first = 1 + the largest tag of the last gather.
  void set_new_(std::vector<double> rows) {
    long long head[2] = {static_cast<long long>(rows.size() / new_row),
                         1 + (tags_.empty() ? 0 : *std::max_element(tags_.begin(), tags_.end()))};
    MPI_Bcast(head, 2, MPI_LONG_LONG, 0, comm_);
    const long long k = head[0], first = head[1];
    rows.resize(static_cast<std::size_t>(k * new_row));
    MPI_Bcast(rows.data(), static_cast<int>(rows.size()), MPI_DOUBLE, 0, comm_);
    const int n = nlocal_();
    double* id = fix_vector_("cfddem_id");
    const int* tag = atom_<int*>("id");
    double* radius = atom_<double*>("radius");
    double* rmass = atom_<double*>("rmass");
    double* density = atom_<double*>("density");
    double** v = atom_<double**>("v");
    double** omega = atom_<double**>("omega");
    for (int i = 0; i < n; ++i) {
      const long long q = tag[i] - first;
      if (q < 0) continue;
      CFDDEM_ASSERT(q < k);
      const double* r = &rows[static_cast<std::size_t>(q * new_row)];
      id[i] = r[0];
      radius[i] = r[1];
      density[i] = r[2];
      rmass[i] = r[2] * 4.0 / 3.0 * pi * r[1] * r[1] * r[1];
      for (int a = 0; a < 3; ++a) {
        v[i][a] = r[3 + a];
        omega[i][a] = r[6 + a];
      }
    }
  }

  /// This rank's atoms as gather rows.
  [[nodiscard]] std::vector<double> local_rows_() const {
    const int n = nlocal_();
    const double* id = fix_vector_("cfddem_id");
    const int* tag = atom_<int*>("id");
    const int* type = atom_<int*>("type");
    double** x = atom_<double**>("x");
    double** v = atom_<double**>("v");
    double** w = atom_<double**>("omega");
    const double* radius = atom_<double*>("radius");
    const double* rmass = atom_<double*>("rmass");
    std::vector<double> rows(static_cast<std::size_t>(n * gather_row));
    for (int i = 0; i < n; ++i) {
      double* r = &rows[static_cast<std::size_t>(i * gather_row)];
      r[0] = id[i];
      r[1] = tag[i];
      r[2] = type[i] - 1;
      for (int a = 0; a < 3; ++a) {
        r[3 + a] = x[i][a];
        r[6 + a] = v[i][a];
        r[9 + a] = w[i][a];
      }
      r[12] = radius[i];
      r[13] = rmass[i];
    }
    return rows;
  }

  /// Worker side of a gather.
  void gather_local_() {
    const std::vector<double> rows = local_rows_();
    int n = static_cast<int>(rows.size());
    MPI_Gather(&n, 1, MPI_INT, nullptr, 0, MPI_INT, 0, comm_);
    MPI_Gatherv(rows.data(), n, MPI_DOUBLE, nullptr, nullptr, nullptr, MPI_DOUBLE, 0, comm_);
  }

  /// Rank 0: gathers every rank's atoms, sorts them by id, and carries the coupling arrays over by id.
  void gather_() {
    broadcast_(op_gather, 0, 0);
    std::vector<double> mine = local_rows_();
    std::vector<double> all;
    counts_.assign(static_cast<std::size_t>(size_), 0);
    displs_.assign(static_cast<std::size_t>(size_), 0);
    if (size_ == 1) {
      all = std::move(mine);
      counts_[0] = static_cast<int>(all.size() / gather_row);
    } else {
      int n = static_cast<int>(mine.size());
      std::vector<int> nd(static_cast<std::size_t>(size_)), dd(static_cast<std::size_t>(size_));
      MPI_Gather(&n, 1, MPI_INT, nd.data(), 1, MPI_INT, 0, comm_);
      for (int r = 1; r < size_; ++r) dd[static_cast<std::size_t>(r)] = dd[static_cast<std::size_t>(r - 1)] + nd[static_cast<std::size_t>(r - 1)];
      all.resize(static_cast<std::size_t>(dd.back() + nd.back()));
      MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), nd.data(), dd.data(), MPI_DOUBLE, 0, comm_);
      for (int r = 0; r < size_; ++r) {
        counts_[static_cast<std::size_t>(r)] = nd[static_cast<std::size_t>(r)] / gather_row;
        displs_[static_cast<std::size_t>(r)] = dd[static_cast<std::size_t>(r)] / gather_row;
      }
    }
    const Index n = static_cast<Index>(all.size() / gather_row);
    from_gathered_.resize(static_cast<std::size_t>(n));
    std::iota(from_gathered_.begin(), from_gathered_.end(), Index{0});
    auto row = [&](Index g) { return &all[static_cast<std::size_t>(g * gather_row)]; };
    std::sort(from_gathered_.begin(), from_gathered_.end(), [&](Index a, Index b) { return row(a)[0] < row(b)[0]; });
    // coupling arrays follow their particle by id (both id lists ascend)
    ScalarField beta = ScalarField::Zero(n), xa = ScalarField::Zero(n);
    Vec3Field uf = Vec3Field::Zero(3, n), fc = Vec3Field::Zero(3, n), tc = Vec3Field::Zero(3, n);
    std::size_t o = 0;
    for (Index i = 0; i < n; ++i) {
      const auto id = static_cast<std::int64_t>(row(from_gathered_[static_cast<std::size_t>(i)])[0]);
      while (o < ids_.size() && ids_[o] < id) ++o;
      if (o < ids_.size() && ids_[o] == id && static_cast<Index>(o) < beta_.size()) {
        const auto io = static_cast<Index>(o);
        beta[i] = beta_[io];
        xa[i] = xa_[io];
        uf.col(i) = uf_.col(io);
        fc.col(i) = fc_.col(io);
        tc.col(i) = tc_.col(io);
      }
    }
    beta_ = std::move(beta);
    xa_ = std::move(xa);
    uf_ = std::move(uf);
    fc_ = std::move(fc);
    tc_ = std::move(tc);
    x_.resize(3, n);
    v_.resize(3, n);
    w_.resize(3, n);
    radii_.resize(n);
    masses_.resize(n);
    ids_.resize(static_cast<std::size_t>(n));
    tags_.resize(static_cast<std::size_t>(n));
    types_.resize(static_cast<std::size_t>(n));
    for (Index i = 0; i < n; ++i) {
      const double* r = row(from_gathered_[static_cast<std::size_t>(i)]);
      ids_[static_cast<std::size_t>(i)] = static_cast<std::int64_t>(r[0]);
      tags_[static_cast<std::size_t>(i)] = static_cast<long long>(r[1]);
      types_[static_cast<std::size_t>(i)] = static_cast<int>(r[2]);
      for (int a = 0; a < 3; ++a) {
        x_(a, i) = r[3 + a];
        v_(a, i) = r[6 + a];
        w_(a, i) = r[9 + a];
      }
      radii_[i] = r[12];
      masses_[i] = r[13];
    }
  }

  /// Worker side of a scatter: this rank's rows, in the order of the last gather.
  void scatter_local_() {
    const int n = nlocal_();
    std::vector<double> rows(static_cast<std::size_t>(n * scatter_row));
    MPI_Scatterv(nullptr, nullptr, nullptr, MPI_DOUBLE, rows.data(), n * scatter_row, MPI_DOUBLE, 0, comm_);
    write_coupling_(rows);
  }

  void write_coupling_(const std::vector<double>& rows) const {
    const int n = nlocal_();
    double* ksl = fix_vector_("Ksl");
    double** uf = fix_array_("uf");
    double** fd = fix_array_("dragforce");
    for (int i = 0; i < n; ++i) {
      const double* r = &rows[static_cast<std::size_t>(i * scatter_row)];
      ksl[i] = r[0];
      for (int a = 0; a < 3; ++a) {
        uf[i][a] = r[1 + a];
        fd[i][a] = r[4 + a];
      }
    }
  }

  /// Rank 0: hands beta, u_f and the explicit force to each rank's atoms (the atom order of the last
  /// gather: no LIGGGHTS run has happened since).
  void scatter_coupling_() {
    const Index n = particle_count();
    std::vector<double> all(static_cast<std::size_t>(n * scatter_row));
    for (Index i = 0; i < n; ++i) {
      double* r = &all[static_cast<std::size_t>(from_gathered_[static_cast<std::size_t>(i)] * scatter_row)];
      r[0] = beta_[i];
      for (int a = 0; a < 3; ++a) {
        r[1 + a] = uf_(a, i);
        r[4 + a] = fc_(a, i);
      }
    }
    if (size_ == 1) {
      write_coupling_(all);
      return;
    }
    broadcast_(op_scatter, 0, 0);
    std::vector<int> nd(static_cast<std::size_t>(size_)), dd(static_cast<std::size_t>(size_));
    for (int r = 0; r < size_; ++r) {
      nd[static_cast<std::size_t>(r)] = counts_[static_cast<std::size_t>(r)] * scatter_row;
      dd[static_cast<std::size_t>(r)] = displs_[static_cast<std::size_t>(r)] * scatter_row;
    }
    std::vector<double> mine(static_cast<std::size_t>(nd[0]));
    MPI_Scatterv(all.data(), nd.data(), dd.data(), MPI_DOUBLE, mine.data(), nd[0], MPI_DOUBLE, 0, comm_);
    write_coupling_(mine);
  }

  void delete_tags_(const std::vector<long long>& tags) {
    guarded_("delete", [&] {
      // `group ... id` takes a list; in chunks to keep each command short
      for (std::size_t k = 0; k < tags.size(); k += 256) {
        std::string c = "group cfddem_delete id";
        for (std::size_t q = k; q < std::min(tags.size(), k + 256); ++q) (c += ' ') += std::to_string(tags[q]);
        command_(c);
      }
      command_("delete_atoms group cfddem_delete compress no");
      command_("group cfddem_delete delete");
      gather_();
    });
    setup_needed_ = true;
  }

  /// Checks the coupling arrays; returns the uniform added-mass ratio X (the applied one when there
  /// are no particles).
  [[nodiscard]] double check_coupling_supported_() const {
    const Index n = particle_count();
    require(beta_.size() == n && uf_.cols() == n && fc_.cols() == n && tc_.cols() == n && xa_.size() == n,
            "Liggghts::step", "the coupling arrays must hold particle_count() entries");
    const double x0 = n > 0 ? xa_[0] : applied_xa_;
    if (!(std::isfinite(x0) && x0 >= 0.0))
      throw InvalidArgument("Liggghts::step: added_mass_coefficient of particle " + std::to_string(ids_[0]) + " = " +
                            cfddem::detail::format_value(x0) + " out of range [0, inf) (X = m_add / m, an added mass)");
    for (Index i = 0; i < n; ++i) {
      if (tc_.col(i).squaredNorm() != 0.0)
        throw InvalidArgument("Liggghts::step: coupling_torque of particle " + std::to_string(ids_[static_cast<std::size_t>(i)]) +
                              " = " + cfddem::detail::format_vec(tc_.col(i)) +
                              " N m; LIGGGHTS 3.8's couple/cfd/force/implicit applies no torque (use dem::Engine "
                              "for force sets with torques)");
      if (!(std::abs(xa_[i] - x0) <= added_mass_tolerance * (1.0 + x0)))
        throw InvalidArgument(
            "Liggghts::step: added_mass_coefficient of particle " + std::to_string(ids_[static_cast<std::size_t>(i)]) +
            " = " + cfddem::detail::format_value(xa_[i]) + " differs from particle " + std::to_string(ids_[0]) + "'s " +
            cfddem::detail::format_value(x0) +
            " (tolerance 1e-12 of 1 + X); LIGGGHTS integrates one added-mass ratio for all particles (fix nve/sphere "
            "update CAddRhoFluid X), so X must be uniform: set a uniform ratio (coupling::CouplerParams::"
            "dem_added_mass_ratio >= 0; duct_cavity's dem_added_mass_ratio entry) or use dem::Engine");
      if (!(std::isfinite(beta_[i]) && uf_.col(i).allFinite() && fc_.col(i).allFinite()))
        throw NumericalError("Liggghts::step: non-finite coupling data for particle " +
                             std::to_string(ids_[static_cast<std::size_t>(i)]) + " (" + dem::detail::step_time(steps_, time_) + ")");
    }
    return x0;
  }

  /// Redefines the integration fix when the added-mass ratio changed (beyond added_mass_tolerance).
  /// `fix nve/sphere update CAddRhoFluid X` divides the whole force by m (1 + X) in both half kicks
  /// (LIGGGHTS' fix_nve_sphere.cpp), as dem::Engine does. A fix with an existing ID and the same
  /// style replaces the old one in its slot (Modify::add_fix); the new fix's init() (its dt factors)
  /// runs only in a full set-up, so the next run does one.
  void apply_added_mass_(double x) {
    if (std::abs(x - applied_xa_) <= added_mass_tolerance * (1.0 + applied_xa_)) return;
    char value[32];
    std::snprintf(value, sizeof value, "%.17g", x);  // round-trips the double through LIGGGHTS' atof
    command_(x == 0.0 ? std::string("fix cfddem_integrate all nve/sphere")
                      : std::string("fix cfddem_integrate all nve/sphere update CAddRhoFluid ") + value);
    applied_xa_ = x;
    setup_needed_ = true;
  }

  [[nodiscard]] TimeStepLimits compute_limits_(const std::vector<double>& min_r) const {
    return compute_time_step_limits(materials_, coeff_, contact::NormalDamping::half_step, params_.expected_impact_speed,
                                    params_.wall_type, min_r);
  }
  void check_dt_(const TimeStepLimits& L) const {
    check_time_step(params_.dt, params_.max_dt_fraction, L, contact::NormalDamping::half_step,
                    params_.expected_impact_speed);
  }
  void admit_radius_(int type, double r) {
    if (r >= min_radius_[static_cast<std::size_t>(type)]) return;
    std::vector<double> mr = min_radius_;
    mr[static_cast<std::size_t>(type)] = r;
    const TimeStepLimits lim = compute_limits_(mr);
    check_dt_(lim);
    min_radius_ = std::move(mr);
    limits_ = lim;
  }
};

static_assert(DemEngine<Liggghts<>>);
static_assert(DemEngine<Liggghts<rolling::Cdt>>);

}  // namespace cfddem::dem

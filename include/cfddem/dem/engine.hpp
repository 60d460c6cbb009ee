// SPDX-License-Identifier: MIT
/// @file engine.hpp  dem::Engine<Contact, Rolling>: spheres with Hertz-Mindlin contacts, rolling
/// resistance, scene walls, Verlet neighbour lists, velocity Verlet, coupling hooks, time-step limits.
///
/// One step (as LIGGGHTS nve/sphere): half kick and drift; delete particles past outlet faces;
/// rebuild neighbour and wall lists when some particle moved more than skin / 2, sorting the
/// particles by cell first at the first build and then at the first rebuild at least reorder_every
/// steps after the last sort (as LAMMPS' atom sort, done only on reneighbouring steps); forces
/// (gravity, coupling, pair contacts, wall contacts); half kick.
///
/// Threads (OpenMP): the force loop splits the particle rows into one contiguous run per thread,
/// balanced by estimated contact work at each rebuild (integration uses equal particle blocks);
/// thread 0 accumulates into the particle arrays, each other thread into its own buffer, and the
/// buffers are added in thread order, so results are bitwise reproducible for a given thread count
/// (no atomics, static schedules only).
#pragma once

#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/core/error.hpp>
#include <cfddem/core/material.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/concepts.hpp>
#include <cfddem/dem/contact_rows.hpp>
#include <cfddem/dem/contact/hertz_mindlin.hpp>
#include <cfddem/dem/contact/lane_scratch.hpp>
#include <cfddem/dem/contact/pair_lanes.hpp>
#include <cfddem/dem/engine_params.hpp>
#include <cfddem/dem/integrate/velocity_verlet.hpp>
#include <cfddem/dem/material_table.hpp>
#include <cfddem/dem/pair_table.hpp>
#include <cfddem/dem/neighbor/cell_list.hpp>
#include <cfddem/dem/neighbor/contact_history.hpp>
#include <cfddem/dem/neighbor/row_balance.hpp>
#include <cfddem/dem/neighbor/verlet_list.hpp>
#include <cfddem/dem/neighbor/wall_list.hpp>
#include <cfddem/dem/particle_set.hpp>
#include <cfddem/dem/rolling/cdt.hpp>
#include <cfddem/dem/rolling/epsd.hpp>
#include <cfddem/dem/rolling/none.hpp>
#include <cfddem/dem/sleep.hpp>
#include <cfddem/dem/state_checks.hpp>
#include <cfddem/dem/time_step_limits.hpp>
#include <cfddem/dem/walls/wall_set.hpp>
#include <cfddem/geometry/scene.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace cfddem::dem {

/// Counts of touching contacts (computed on request, not in the step).
struct ContactCounts {
  Index particle_pairs = 0;  ///< touching particle-particle pairs
  Index wall = 0;            ///< touching particle-wall contacts
};

template <class Contact = contact::HertzMindlin, class Rolling = rolling::None>
class Engine {
 public:
  using ContactLaw = Contact;
  using RollingLaw = Rolling;
  /// Per-contact history: tangential spring plus the rolling policy's (none for None and Cdt).
  struct History {
    typename Contact::History t;
    [[no_unique_address]] typename Rolling::History r;
    /// Force evaluation at which the contact last touched. A contact found touching whose stamp is
    /// not the previous evaluation is new and starts from zero history; this replaces LIGGGHTS'
    /// reset on opening and keeps the overlap scan free of branches on the history.
    std::int64_t touched = -2;
  };

  /// Builds walls from @p scene and the pair constants from @p materials. Throws InvalidArgument on
  /// bad parameters, a bad wall_type, or (with reference_radius > 0) a dt above the limit.
  Engine(geometry::Scene scene, MaterialTable materials, EngineParams params,
         typename Contact::Params contact_params = {}, typename Rolling::Params rolling_params = {})
      : scene_(std::move(scene)),
        materials_(std::move(materials)),
        params_(params),
        contact_(contact_params),
        rolling_(rolling_params),
        walls_(scene_),
        list_(VerletList::Params{params.skin}),
        pair_hist_(History{history_zero<typename Contact::History>(), history_zero<typename Rolling::History>(), -2}),
        wall_hist_(History{history_zero<typename Contact::History>(), history_zero<typename Rolling::History>(), -2}) {
    params_.validate();
    lanes_ = lanes_supported_ && params_.simd && contact::avx2_available();
    require(materials_.type_count() > 0, "Engine", "the material table is empty");
    materials_.check_type(params_.wall_type, "EngineParams: wall_type");
    const int nt = materials_.type_count();
    coeff_ = pair_coefficient_table(contact_, materials_);
    min_radius_.assign(static_cast<std::size_t>(nt), INFINITY);
    if (params_.reference_radius > 0.0) check_dt_(compute_limits_(reference_radii(params_, nt)));
  }

  // ---- particles ----

  /// Adds a sphere of material @p type (density from the table) and returns its id. Throws
  /// InvalidArgument on a bad type, radius, position, on a placement check_placement refuses
  /// (state_checks.hpp), or when its radius makes dt exceed the limit.
  std::int64_t add_particle(int type, double radius, const Vec3& x, const Vec3& v = Vec3::Zero(),
                            const Vec3& omega = Vec3::Zero()) {
    materials_.check_type(type, "Engine::add_particle");
    require_positive("Engine::add_particle", "radius", radius, "m");
    check_placement(scene_, walls_, p_, ScalarField::Constant(1, radius), x, v, omega, params_.max_placement_overlap,
                    p_.next_id(), "Engine::add_particle");
    admit_radius_(type, radius);
    const std::int64_t pid = p_.add(type, radius, materials_.material(type).density, x, v, omega);
    const Index i = p_.size() - 1;
    p_.force.col(i) = p_.mass[i] * params_.gravity;
    invalidate_();
    return pid;
  }

  /// Adds x.cols() spheres of material @p type at once (one resize instead of one per particle; use
  /// it for large insertions). @p v / @p omega may be empty. Returns the first new id (consecutive ids,
  /// or @p ids: ParticleSet::add_many). Same checks as add_particle, done before anything is added.
  std::int64_t add_particles(int type, const ScalarField& radius, const Vec3Field& x, const Vec3Field& v = Vec3Field(),
                             const Vec3Field& omega = Vec3Field(), std::span<const std::int64_t> ids = {}) {
    materials_.check_type(type, "Engine::add_particles");
    require(radius.size() == x.cols(), "Engine::add_particles", "radius and position counts differ");
    if (p_.check_new_ids(ids, x.cols()); radius.size() == 0) return p_.next_id();  // ids before any change
    const double r_min = radius.minCoeff();
    require_positive("Engine::add_particles", "radius", r_min, "m");
    check_placement(scene_, walls_, p_, radius, x, v, omega, params_.max_placement_overlap, p_.next_id(),
                    "Engine::add_particles");
    admit_radius_(type, r_min);
    const Index n0 = p_.size();
    const std::int64_t first = p_.add_many(type, radius, materials_.material(type).density, x, v, omega, ids);
    for (Index i = n0; i < p_.size(); ++i) p_.force.col(i) = p_.mass[i] * params_.gravity;
    invalidate_();
    return first;
  }

  /// Removes the particle with @p id (the last particle takes its index; all ids stay valid).
  void remove_particle(std::int64_t id) {
    p_.remove(id);
    invalidate_();
  }

  // ---- time stepping ----

  /// Advances @p n velocity-Verlet steps. With more than one thread the n steps run inside one
  /// OpenMP parallel region (two barriers per step, no fork/join per step).
  void step(int n = 1) {
    if (n <= 0) return;
    if (params_.sleep.enabled())
      sleep::wake_on_inputs(p_, params_.sleep, params_.gravity, coupled_, sleep_counts_,
                            [this](Index i) { renew_held_stamps_(i); });
    if (threads_() > 1) {
      step_parallel_(n);
      return;
    }
    step_serial_(n);
  }

  // ---- views ----
  [[nodiscard]] const ParticleSet& particles() const noexcept { return p_; }
  /// Mutable state for setting velocities, positions or spins between steps (not the count: use
  /// add_particle / remove_particle). Changed positions are picked up by the skin check.
  [[nodiscard]] ParticleSet& state() noexcept { return p_; }
  [[nodiscard]] Index particle_count() const noexcept { return p_.size(); }
  [[nodiscard]] const Vec3Field& positions() const noexcept { return p_.x; }
  [[nodiscard]] const Vec3Field& velocities() const noexcept { return p_.v; }
  [[nodiscard]] const Vec3Field& angular_velocities() const noexcept { return p_.omega; }
  [[nodiscard]] const ScalarField& radii() const noexcept { return p_.radius; }
  [[nodiscard]] const ScalarField& masses() const noexcept { return p_.mass; }
  /// Stable particle ids by index (never reused; the coupler keys per-particle state by them).
  [[nodiscard]] std::span<const std::int64_t> ids() const noexcept { return {p_.id.data(), p_.id.size()}; }
  [[nodiscard]] double dt() const noexcept { return params_.dt; }
  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] std::int64_t step_count() const noexcept { return steps_; }
  [[nodiscard]] const EngineParams& params() const noexcept { return params_; }
  [[nodiscard]] const MaterialTable& materials() const noexcept { return materials_; }
  [[nodiscard]] const geometry::Scene& scene() const noexcept { return scene_; }
  [[nodiscard]] const WallSet& walls() const noexcept { return walls_; }
  [[nodiscard]] const Contact& contact_law() const noexcept { return contact_; }
  /// Pair constants of types @p a, @p b.
  [[nodiscard]] const contact::PairCoefficients& coefficients(int a, int b) const {
    materials_.check_type(a, "Engine::coefficients");
    materials_.check_type(b, "Engine::coefficients");
    return coeff_[static_cast<std::size_t>(a * materials_.type_count() + b)];
  }
  /// Time-step limits for the particles added so far (all zero before the first).
  [[nodiscard]] TimeStepLimits limits() const { return limits_; }
  /// Particles deleted at outlet faces (and by delete_if).
  [[nodiscard]] std::int64_t deleted_count() const noexcept { return deleted_; }
  /// Neighbour-list builds so far.
  [[nodiscard]] std::int64_t rebuild_count() const noexcept { return rebuilds_; }
  /// Cell-order sorts of the particles so far (each one inside a rebuild).
  [[nodiscard]] std::int64_t reorder_count() const noexcept { return reorders_; }
  [[nodiscard]] const VerletList& neighbor_list() const noexcept { return list_; }
  /// Resting beads (EngineParams::sleep): how many rest now, and how often beads fell asleep and woke.
  [[nodiscard]] SleepCounts sleep_counts() const {
    SleepCounts c = sleep_counts_;
    for (const std::uint8_t a : p_.asleep) c.asleep += a;
    return c;
  }
  /// Whether the pair contacts run in the AVX2 lane kernel (EngineParams::simd, CPU and laws permitting).
  [[nodiscard]] bool uses_simd() const noexcept { return lanes_; }

  // ---- coupling hooks (per particle index; they move with their particle) ----
  // Until one of these four is first called the arrays are zero and the step does not read them
  // (body forces m g only): an uncoupled DEM run pays nothing for the coupling.
  [[nodiscard]] ScalarField& coupling_beta() noexcept {
    coupled_ = true;
    return p_.beta;
  }
  [[nodiscard]] Vec3Field& coupling_fluid_velocity() noexcept {
    coupled_ = true;
    return p_.fluid_velocity;
  }
  [[nodiscard]] Vec3Field& coupling_force() noexcept {
    coupled_ = true;
    return p_.coupling_force;
  }
  [[nodiscard]] Vec3Field& coupling_torque() noexcept {
    coupled_ = true;
    return p_.coupling_torque;
  }
  [[nodiscard]] ScalarField& added_mass_coefficient() noexcept { return p_.added_mass; }

  /// Deletes every particle for which pred(x, index) is true (a deletion region); returns how many,
  /// adding them to deleted_count().
  template <class Pred>
  Index delete_if(Pred&& pred) {
    Index k = 0;
    for (Index i = p_.size() - 1; i >= 0; --i)
      if (pred(Vec3(p_.x.col(i)), i)) {
        p_.remove_at(i);
        ++k;
      }
    if (k > 0) invalidate_();
    deleted_ += k;
    return k;
  }

  void save_state(checkpoint::Writer& w) const;  ///< complete state to / from section "dem" (engine_state_io.hpp)
  void load_state(checkpoint::Reader& r);

  // ---- diagnostics ----
  [[nodiscard]] double kinetic_energy() const noexcept { return p_.kinetic_energy(); }
  /// Gravitational potential energy -sum m g . x [J] (zero at the origin).
  [[nodiscard]] double potential_energy() const noexcept {
    double e = 0.0;
    for (Index i = 0; i < p_.size(); ++i) e -= p_.mass[i] * params_.gravity.dot(p_.x.col(i));
    return e;
  }
  /// Elastic energy of the normal Hertz springs, sum (8/15) Y* sqrt(R*) delta^(5/2) [J] (walls
  /// included; the tangential springs are not counted).
  [[nodiscard]] double elastic_energy() const {
    double e = 0.0;
    const int nt = materials_.type_count();
    for_each_touching_([&](Index i, Index j, double delta) {
      const int b = j >= 0 ? p_.type[static_cast<std::size_t>(j)] : params_.wall_type;
      const double y = coeff_[static_cast<std::size_t>(p_.type[static_cast<std::size_t>(i)] * nt + b)].y_eff;
      const double r = j >= 0 ? effective_radius(p_.radius[i], p_.radius[j]) : p_.radius[i];
      e += 8.0 / 15.0 * y * std::sqrt(r) * std::pow(delta, 2.5);
    });
    return e;
  }
  /// Kinetic + gravitational + normal elastic energy [J].
  [[nodiscard]] double total_energy() const { return kinetic_energy() + potential_energy() + elastic_energy(); }
  /// Touching contacts now (geometric test; O(N) over the lists plus walls).
  [[nodiscard]] ContactCounts contact_counts() const {
    ContactCounts c;
    for_each_touching_([&](Index, Index j, double) { (j >= 0 ? c.particle_pairs : c.wall)++; });
    return c;
  }

 private:
  geometry::Scene scene_;
  MaterialTable materials_;
  EngineParams params_;
  Contact contact_;
  [[no_unique_address]] Rolling rolling_;
  WallSet walls_;
  ParticleSet p_;
  VerletList list_;
  WallList wall_list_;
  PairHistory<History> pair_hist_;
  WallHistory<History> wall_hist_;
  std::vector<contact::PairCoefficients> coeff_;  // type_count^2, row-major
  std::vector<double> min_radius_;                // per type, INFINITY when none added
  TimeStepLimits limits_;
  std::vector<Vec3Field> fbuf_, tbuf_;            // per thread but the last
  /// Contact rows of thread t: [row_split_[t], row_split_[t + 1]), balanced by estimated work (see
  /// balance_rows_); thread t writes its buffers only in columns [row_split_[t + 1], far_end_[t])
  /// (neighbours j > i beyond its rows; far_end_ from the neighbour list).
  std::vector<Index> row_split_, far_end_;
  int split_threads_ = 0;
  std::int64_t split_rebuild_ = -1;
  double time_ = 0.0;
  Vec3Field x_build_;                             // positions at the last neighbour build
  std::size_t row_cap_ = 1;                       // longest neighbour row seen
  std::vector<Index> touch_;                      // per-thread scratch, row_cap_ each
  std::vector<PairGeometry> geo_;                 // per-thread scratch, row_cap_ each
  std::vector<double> split_cost_;                // balance_rows_ scratch (prefix sums of row work)
  /// The lane kernel exists for these laws only (others run the scalar loop).
  static constexpr bool lanes_supported_ =
      std::is_same_v<Contact, contact::HertzMindlin> &&
      (std::is_same_v<Rolling, rolling::Cdt> || std::is_same_v<Rolling, rolling::None>);
  using Rows = ContactRows<Contact, Rolling, History>;  // the force loop (contact_rows.hpp)
  static constexpr std::size_t lane_chunk_ = Rows::lane_chunk;
  using LaneScratch = typename Rows::Lanes;       // per-thread scratch of the lane path
  std::vector<LaneScratch> lane_;                 // per thread (lane path only)
  std::vector<double> max_delta_;                 // per thread: the force loop's largest overlap (check_contacts_)
  bool lanes_ = false;
  std::int64_t eval_ = 0;                         // force evaluations so far (history stamps)
  std::int64_t steps_ = 0, deleted_ = 0, rebuilds_ = 0, reorders_ = 0;
  std::int64_t last_reorder_ = -1;  ///< step count at the last cell-order sort (-1: never sorted)
  bool forces_valid_ = false, list_valid_ = false;
  bool coupled_ = false;  ///< a coupling hook has been handed out (see coupling_beta())
  // Resting beads (sleep.hpp): wake marks of the contact loop (zero between evaluations), the
  // step of the last sweep, counts (wakes by contact per thread, summed on request).
  std::vector<std::uint8_t> wake_;
  std::uint8_t any_wake_ = 0;
  std::int64_t last_sweep_ = 0;
  SleepCounts sleep_counts_;
  std::vector<Index> rev_off_, rev_slot_;  // list slots where particle i is the neighbour j (CSR)
  /// Beads woken while the lists were stale (ids): their held stamps are renewed after the next build
  /// (a touching pair of two such beads restarts its history: both must have been woken by the inputs
  /// between the same two steps, after beads were added or removed).
  std::vector<std::int64_t> renew_pending_;

  // ---- limits (dem/time_step_limits.hpp) ----
  /// The normal dashpot form of the contact law (laws without the option are treated as the
  /// explicit half-step dashpot, the stricter bound).
  [[nodiscard]] contact::NormalDamping damping_form_() const noexcept {
    if constexpr (requires { contact_.params().damping; })
      return contact_.params().damping;
    else
      return contact::NormalDamping::half_step;
  }
  [[nodiscard]] TimeStepLimits compute_limits_(const std::vector<double>& min_r) const {
    return compute_time_step_limits(materials_, coeff_, damping_form_(), params_.expected_impact_speed,
                                    params_.wall_type, min_r);
  }
  void check_dt_(const TimeStepLimits& L) const {
    check_time_step(params_.dt, params_.max_dt_fraction, L, damping_form_(), params_.expected_impact_speed);
  }
  /// Checks dt against the limits with a new particle of radius @p r of @p type (throws before changing anything).
  void admit_radius_(int type, double r) {
    if (r >= min_radius_[static_cast<std::size_t>(type)]) return;
    std::vector<double> mr = min_radius_;
    mr[static_cast<std::size_t>(type)] = r;
    const TimeStepLimits lim = compute_limits_(mr);
    check_dt_(lim);
    min_radius_ = std::move(mr);
    limits_ = lim;
  }

  // ---- step ----
  void step_once_() {
    const double dt = params_.dt;
    if (!forces_valid_) {
      if (needs_rebuild_(0.0)) rebuild_();
      forces_(false);
      forces_valid_ = true;
    }
    const double maxd2 = kick_drift_();
    between_(maxd2);
    forces_(true);
    time_ += dt;
    ++steps_;
  }

  /// n steps on one thread: as n step_once_() calls, but the second half kick of each step but the
  /// last is fused with the next step's first half kick and drift (integrate::kick_kick_drift: the
  /// same arithmetic, bitwise the same state, one sweep of the particle arrays less per step).
  void step_serial_(int n) {
    const double dt = params_.dt;
    if (!forces_valid_) {
      if (needs_rebuild_(0.0)) rebuild_();
      forces_(false);
      forces_valid_ = true;
    }
    double maxd2 = kick_drift_();
    for (int s = 0; s < n; ++s) {
      between_(maxd2);
      const bool last = s + 1 == n;
      forces_(last);
      time_ += dt;
      ++steps_;
      if (!last) {
        const Index np = p_.size();
        const double* xr = (list_valid_ && x_build_.cols() == np) ? x_build_.data() : nullptr;
        maxd2 = integrate::kick_kick_drift(p_, dt, 0, np, xr);
      }
    }
  }

  /// The serial part between drift and forces: outlet deletion, list rebuild (with the sort when due).
  void between_(double maxd2) {
    if (maxd2 == INFINITY) throw_non_finite(p_, steps_, time_);  // (max_displacement2: inf for a NaN)
    if (!walls_.outlets().empty()) {
      Index k = 0;
      for (Index i = p_.size() - 1; i >= 0; --i)
        if (walls_.past_outlet(p_.x.col(i))) {
          p_.remove_at(i);
          ++k;
        }
      if (k > 0) invalidate_();
      deleted_ += k;
    }
    if (needs_rebuild_(maxd2)) rebuild_();
    if (sweep_due_()) {
      sleep::sweep(p_, params_.sleep, params_.gravity, sleep_counts_);
      last_sweep_ = steps_;
    }
  }
  [[nodiscard]] bool sweep_due_() const noexcept {
    return params_.sleep.enabled() && steps_ - last_sweep_ >= params_.sleep.check_every;
  }

  /// Grows the per-thread force/torque buffers and row scratch for @p nt threads and the current count.
  void prepare_buffers_(int nt) {
    const Index n = p_.size();
    if (max_delta_.size() < static_cast<std::size_t>(nt)) max_delta_.resize(static_cast<std::size_t>(nt));
    if (params_.sleep.enabled()) {
      if (wake_.size() < static_cast<std::size_t>(n)) wake_.resize(static_cast<std::size_t>(n), 0);
    }
    if (static_cast<int>(fbuf_.size()) < nt - 1) {
      fbuf_.resize(static_cast<std::size_t>(nt - 1));
      tbuf_.resize(static_cast<std::size_t>(nt - 1));
    }
    for (int t = 0; t < nt - 1; ++t)
      if (fbuf_[static_cast<std::size_t>(t)].cols() != n) {
        fbuf_[static_cast<std::size_t>(t)].setZero(3, n);
        tbuf_[static_cast<std::size_t>(t)].setZero(3, n);
      }
    if (touch_.size() < static_cast<std::size_t>(nt) * row_cap_) touch_.resize(static_cast<std::size_t>(nt) * row_cap_);
    if (geo_.size() < static_cast<std::size_t>(nt) * row_cap_) geo_.resize(static_cast<std::size_t>(nt) * row_cap_);
    if (lanes_) {
      if (lane_.size() < static_cast<std::size_t>(nt)) lane_.resize(static_cast<std::size_t>(nt));
      const std::size_t cap = (lane_chunk_ + row_cap_ + 3) / 4 * 4;  // see compact_touching
      for (int t = 0; t < nt; ++t)
        lane_[static_cast<std::size_t>(t)].reserve(cap, static_cast<std::size_t>(wall_list_.num_contacts()));
    }
    if (split_threads_ != nt || split_rebuild_ != rebuilds_ || row_split_.empty() || row_split_.back() != n)
      balance_rows_(nt);
    else if (far_end_.size() != static_cast<std::size_t>(nt))  // a split read from a checkpoint
      far_ends_(nt);
  }

  /// Splits the contact rows into @p nt runs of about equal estimated work (neighbor/row_balance.hpp).
  void balance_rows_(int nt) {
    split_threads_ = nt;
    split_rebuild_ = rebuilds_;
    balance_rows(p_, list_, wall_list_, walls_, list_valid_, nt, split_cost_, row_split_);
    far_ends_(nt);
  }
  /// far_end_ for the current list and row_split_ (after a balance, or a split read from a checkpoint).
  void far_ends_(int nt) {
    far_end_.assign(static_cast<std::size_t>(nt), p_.size());  // (a stale list: the whole range)
    if (!list_valid_ || list_.size() != p_.size()) return;
    const Index* off = list_.offsets().data();
    const Index* nb = list_.neighbors().data();
    for (int t = 0; t + 1 < nt; ++t) {  // the largest neighbour listed under thread t's rows, + 1
      const Index r0 = row_split_[static_cast<std::size_t>(t)], r1 = row_split_[static_cast<std::size_t>(t) + 1];
      Index e = r1;
      for (Index k = off[r0]; k < off[r1]; ++k) e = std::max(e, nb[k] + 1);
      far_end_[static_cast<std::size_t>(t)] = e;
    }
  }

  /// Starts the force sums of [i0, i1): m g, plus the coupling terms once the coupling is in use.
  void body_forces_(Index i0, Index i1) noexcept {
    if (coupled_)
      integrate::body_and_coupling_forces(p_, params_.gravity, i0, i1);
    else
      integrate::gravity_forces(p_, params_.gravity, i0, i1);
  }

  /// Thread @p t's block: body and coupling forces. (The buffers need no zeroing here: they are
  /// zero between evaluations, cleared by whoever adds them up; a thread zeroing its own buffer at the
  /// start of a step could overwrite values its neighbour is still adding from the last one.)
  void forces_init_(int t, int nt) {
    const Index n = p_.size();
    body_forces_(n * t / nt, n * (t + 1) / nt);
  }

  /// Thread @p t's share of the force evaluation (call from inside a parallel region of @p nt
  /// threads; contains one barrier, two without @p initialised): the contacts of its rows
  /// (row_split_), then the buffer sums and (with @p kick) the second half kick of its particle
  /// block. With @p initialised, the caller has already run forces_init_(t, nt) and a barrier since.
  double forces_block_(int t, int nt, bool kick, bool initialised = false) {
    const Index n = p_.size();
    const Index i0 = n * t / nt, i1 = n * (t + 1) / nt;
    const Index r0 = row_split_[static_cast<std::size_t>(t)], r1 = row_split_[static_cast<std::size_t>(t) + 1];
    if (!initialised) {
      forces_init_(t, nt);
#ifdef _OPENMP
#pragma omp barrier
#endif
    }
    {  // the contacts of its rows; their largest overlap for check_contacts_
      Index* touch = touch_.data() + static_cast<std::size_t>(t) * row_cap_;
      PairGeometry* geo = geo_.data() + static_cast<std::size_t>(t) * row_cap_;
      // Rows [r0, r1) and their neighbours j < r1 are this thread's alone (no other thread's pairs
      // reach them: a half list has j > i), so their sums go straight into the particle arrays;
      // those of j >= r1 go to its buffer (the last thread has none).
      const auto st = static_cast<std::size_t>(t);
      max_delta_[st] = t + 1 < nt ? contacts_(r0, r1, p_.force, p_.torque, touch, geo, t, r1, fbuf_[st].data(), tbuf_[st].data())
                                  : contacts_(r0, r1, p_.force, p_.torque, touch, geo, t);
    }
#ifdef _OPENMP
#pragma omp barrier
#endif
    // Every thread reads all of them here; they are rewritten only after the next step's first barrier.
    const double max_delta = *std::max_element(max_delta_.begin(), max_delta_.begin() + nt);
    double* F = p_.force.data();
    double* T = p_.torque.data();
    for (int s = 0; s < nt - 1; ++s) {  // buffer s is thread s's, non-zero in [row_split_[s + 1], far_end_[s])
      double* fb = fbuf_[static_cast<std::size_t>(s)].data();
      double* tb = tbuf_[static_cast<std::size_t>(s)].data();
      const Index k1 = 3 * std::min(i1, far_end_[static_cast<std::size_t>(s)]);
      for (Index k = 3 * std::max(i0, row_split_[static_cast<std::size_t>(s) + 1]); k < k1; ++k) {
        F[k] += fb[k];
        T[k] += tb[k];
        fb[k] = 0.0;  // consumed: zero for the next evaluation
        tb[k] = 0.0;
      }
    }
    if (params_.sleep.enabled()) sleep::hold(p_, i0, i1);
    if (kick) integrate::half_kick(p_, params_.dt, i0, i1);
    if (params_.sleep.enabled() && any_wake_) {  // (set before the last barrier: every thread sees it)
#ifdef _OPENMP
#pragma omp barrier
#pragma omp master
#endif
      wake_marked_();  // serial: after every thread's hold, before the next step's contacts
    }
    return max_delta;
  }

  /// Whether between_() has work to do (it then runs outside the parallel region: the neighbour
  /// build and the reordering have parallel regions of their own).
  /// @p past_outlet: some particle is past an outlet (past_outlet_in_ over all blocks).
  [[nodiscard]] bool needs_between_(double maxd2, bool past_outlet) const {
    return past_outlet || needs_rebuild_(maxd2) || sweep_due_();
  }
  /// Whether a particle of [i0, i1) is past an outlet (each thread checks its own block).
  [[nodiscard]] bool past_outlet_in_(Index i0, Index i1) const noexcept {
    if (walls_.outlets().empty()) return false;
    for (Index i = i0; i < i1; ++i)
      if (walls_.past_outlet(p_.x.col(i))) return true;
    return false;
  }

  /// n steps with one parallel region per run of steps that need no serial work in between; a
  /// step that needs a rebuild or deletion finishes outside the region.
  void step_parallel_(int nsteps) {
#ifdef _OPENMP
    const int nt = threads_();
    if (!forces_valid_) {
      if (needs_rebuild_(0.0)) rebuild_();
      forces_(false);
      forces_valid_ = true;
    }
    const double dt = params_.dt;
    std::vector<double> m2(static_cast<std::size_t>(nt), 0.0);
    std::vector<char> out(static_cast<std::size_t>(nt), 0);  // per thread: a particle of its block past an outlet
    int done = 0;
    while (done < nsteps) {
      prepare_buffers_(nt);
      int completed = 0;
      bool paused = false;
      double paused_maxd2 = 0.0, max_delta = 0.0;
#pragma omp parallel num_threads(nt)
      {
        const int t = omp_get_thread_num();
        const Index n = p_.size();  // constant inside the region
        const double* xr = (list_valid_ && x_build_.cols() == n) ? x_build_.data() : nullptr;
        for (int s = done; s < nsteps; ++s) {
          // A region starts from a fully kicked state; inside it, the second half kick of a step is
          // fused with the next step's first half kick and drift (one sweep of the block).
          m2[static_cast<std::size_t>(t)] =
              s == done ? integrate::kick_drift(p_, dt, n * t / nt, n * (t + 1) / nt, xr)
                        : integrate::kick_kick_drift(p_, dt, n * t / nt, n * (t + 1) / nt, xr);
          out[static_cast<std::size_t>(t)] = past_outlet_in_(n * t / nt, n * (t + 1) / nt) ? 1 : 0;
          // Body forces of the block now (they need only the drifted block), so that this barrier
          // orders them before the contacts: two barriers per step (this one and the one after the
          // contacts). If the step pauses for serial work, forces_(true) recomputes them. The master
          // stamps the evaluation before the barrier (the other threads read eval_ only after it);
          // a paused step takes the stamp back below.
          forces_init_(t, nt);
#pragma omp master
          ++eval_;
#pragma omp barrier
          // Every thread reads all displacements and outlet flags (written before the barrier,
          // rewritten only after the next one) and takes the same decision, so no extra barrier is
          // needed for it.
          const double maxd2 = *std::max_element(m2.begin(), m2.end());
          if (needs_between_(maxd2, std::find(out.begin(), out.end(), 1) != out.end())) {
            if (t == 0) {
              paused = true;
              paused_maxd2 = maxd2;
            }
            break;
          }
          const double e = forces_block_(t, nt, s + 1 == nsteps, true);  // the last step's half kick is not deferred
#pragma omp master
          {
            time_ += dt;
            ++steps_;
            ++completed;
            max_delta = e;
          }
          if (e > deep_bound_()) break;  // (every thread read the same overlaps)
        }
      }
      done += completed;
      check_contacts_(max_delta);
      if (paused) {  // finish the drifted step serially, then continue in a new region
        --eval_;     // forces_ stamps this evaluation itself
        between_(paused_maxd2);
        forces_(true);
        time_ += dt;
        ++steps_;
        ++done;
      }
    }
#else
    for (int s = 0; s < nsteps; ++s) step_once_();
#endif
  }

  void invalidate_() noexcept {
    list_.invalidate();
    list_valid_ = false;
  }
  [[nodiscard]] bool needs_rebuild_(double maxd2) const noexcept {
    return !list_valid_ || x_build_.cols() != p_.size() || maxd2 > 0.25 * params_.skin * params_.skin;
  }
  [[nodiscard]] bool reorder_due_() const noexcept {
    return params_.reorder_every > 0 && p_.size() > 1 &&
           (last_reorder_ < 0 || steps_ - last_reorder_ >= params_.reorder_every);
  }
  /// Rebuilds the neighbour and wall lists (sorting the particles by cell first when due: the
  /// permutation moves every per-particle array; ids and contact histories are unaffected).
  void rebuild_() {
    if (reorder_due_()) {
      p_.apply_permutation(cell_order_permutation(p_.x, 2.0 * p_.radius.maxCoeff() + params_.skin));
      last_reorder_ = steps_;
      ++reorders_;
    }
    check_positions(p_, scene_.domain, steps_, time_);
    const std::span<const std::int64_t> ids(p_.id.data(), p_.id.size());
    list_.build(p_.x, p_.radius, ids);
    pair_hist_.update(list_);
    wall_list_.build(p_.x, p_.radius, ids, walls_.size(), params_.skin,
                     [this](int w, const Vec3& q) { return walls_.gap(w, q); });
    wall_hist_.update(wall_list_);
    x_build_ = p_.x;
    if (params_.sleep.enabled()) {
      build_reverse_();
      list_valid_ = true;  // (renew_held_stamps_ reads the new list)
      for (const std::int64_t id : renew_pending_)
        if (const Index i = p_.index_of(id); i >= 0) renew_held_stamps_(i);
      renew_pending_.clear();
    }
    const auto& off = list_.offsets();
    Index longest = 1;
    for (std::size_t i = 0; i + 1 < off.size(); ++i) longest = std::max(longest, off[i + 1] - off[i]);
    row_cap_ = std::max(row_cap_, static_cast<std::size_t>(longest));
    list_valid_ = true;
    ++rebuilds_;
  }

  [[nodiscard]] int threads_() const noexcept {
#ifdef _OPENMP
    const Index by_size = std::max<Index>(1, p_.size() / params_.particles_per_thread);
    return static_cast<int>(std::min<Index>(omp_get_max_threads(), by_size));
#else
    return 1;
#endif
  }

  /// First half of the step on all particles; returns the largest squared displacement since the
  /// last neighbour build (0 when the list is stale anyway).
  double kick_drift_() {
    const Index n = p_.size();
    const double* xr = (list_valid_ && x_build_.cols() == n) ? x_build_.data() : nullptr;
    const int nt = threads_();
    if (nt == 1) return integrate::kick_drift(p_, params_.dt, 0, n, xr);
    double m2 = 0.0;
#ifdef _OPENMP
#pragma omp parallel num_threads(nt) reduction(max : m2)
    {
      const int t = omp_get_thread_num();
      m2 = integrate::kick_drift(p_, params_.dt, n * t / nt, n * (t + 1) / nt, xr);
    }
#endif
    return m2;
  }

  /// Body and coupling forces, contacts, and (with @p kick) the second half kick, in one parallel
  /// region: each thread initialises its block, then (after a barrier) accumulates the contacts of
  /// its rows into the particle arrays, except the sums of neighbours beyond its rows, which go to its
  /// buffer; after a second barrier each thread adds the buffers in thread order to its block and
  /// kicks it.
  void forces_(bool kick) {
    const Index n = p_.size();
    const int nt = threads_();
    ++eval_;
    prepare_buffers_(nt);
    if (nt == 1) {
      body_forces_(0, n);
      const double max_delta = contacts_(0, n, p_.force, p_.torque, touch_.data(), geo_.data(), 0);
      check_contacts_(max_delta);
      if (params_.sleep.enabled()) {
        sleep::hold(p_, 0, n);
        if (any_wake_) wake_marked_();
      }
      if (kick) integrate::half_kick(p_, params_.dt, 0, n);
      return;
    }
#ifdef _OPENMP
    double max_delta = 0.0;
#pragma omp parallel num_threads(nt)
    {
      const double e = forces_block_(omp_get_thread_num(), nt, kick);
#pragma omp master
      max_delta = e;
    }
    check_contacts_(max_delta);
#endif
  }


  /// Wakes the beads the contact loop marked (serial; between an evaluation and the next step's).
  void wake_marked_() {
    for (Index i = 0; i < p_.size(); ++i)
      if (wake_[static_cast<std::size_t>(i)]) {
        renew_held_stamps_(i);
        sleep::wake(p_, i);
        wake_[static_cast<std::size_t>(i)] = 0;
        ++sleep_counts_.woken_contact;
      }
    any_wake_ = 0;
  }
  /// Before resting bead @p i wakes: its touching contacts with resting beads and walls, skipped while
  /// it rested, get the last evaluation's stamp, so the next evaluation continues their history.
  void renew_held_stamps_(Index i) {
    if (!list_valid_ || x_build_.cols() != p_.size()) {  // (particles added or removed since the last step)
      renew_pending_.push_back(p_.id[static_cast<std::size_t>(i)]);  // renewed right after the next build
      return;
    }
    const Index* off = list_.offsets().data();
    const Index* nb = list_.neighbors().data();
    const std::uint8_t* S = p_.asleep.data();
    auto touching = [this](Index a, Index b) {
      const double rs = p_.radius[a] + p_.radius[b];
      return (p_.x.col(a) - p_.x.col(b)).squaredNorm() < rs * rs;
    };
    for (Index k = off[i]; k < off[i + 1]; ++k)
      if (S[nb[k]] && touching(i, nb[k])) pair_hist_[k].touched = eval_;
    for (Index q = rev_off_[static_cast<std::size_t>(i)]; q < rev_off_[static_cast<std::size_t>(i) + 1]; ++q) {
      const Index k = rev_slot_[static_cast<std::size_t>(q)];
      const Index row = std::upper_bound(off, off + p_.size() + 1, k) - off - 1;
      if (S[row] && touching(row, i)) pair_hist_[k].touched = eval_;
    }
    const Index* woff = wall_list_.offsets().data();
    for (Index k = woff[i]; k < woff[i + 1]; ++k)
      if (p_.radius[i] - walls_.gap(wall_list_.walls()[static_cast<std::size_t>(k)], p_.x.col(i)) > 0.0)
        wall_hist_[k].touched = eval_;
  }
  /// The reverse of the neighbour list (slots k where particle i is the neighbour), for renew_held_stamps_.
  void build_reverse_() {
    const Index n = p_.size();
    const Index* off = list_.offsets().data();
    const Index* nb = list_.neighbors().data();
    rev_off_.assign(static_cast<std::size_t>(n) + 1, 0);
    for (Index k = 0; k < off[n]; ++k) ++rev_off_[static_cast<std::size_t>(nb[k]) + 1];
    for (Index i = 0; i < n; ++i) rev_off_[static_cast<std::size_t>(i) + 1] += rev_off_[static_cast<std::size_t>(i)];
    rev_slot_.resize(static_cast<std::size_t>(off[n]));
    std::vector<Index> fill(rev_off_.begin(), rev_off_.end() - 1);
    for (Index k = 0; k < off[n]; ++k) rev_slot_[static_cast<std::size_t>(fill[static_cast<std::size_t>(nb[k])]++)] = k;
  }

  /// The pair and wall contacts of rows [r0, r1) into F and T (thread @p t's scratch); returns the
  /// largest overlap. One view of the arrays per call (contact_rows.hpp), the lane or the scalar
  /// loop, with or without resting beads.
  /// Contacts of rows [r0, r1) into F, T, except the sums of particles from @p far_from on, which go
  /// to @p Ffar, @p Tfar (another thread's particles).
  double contacts_(Index r0, Index r1, Vec3Field& F, Vec3Field& T, Index* touch, PairGeometry* geo, int t,
                   Index far_from = std::numeric_limits<Index>::max(), double* Ffar = nullptr, double* Tfar = nullptr) {
    const bool sleep = params_.sleep.enabled();
    const double ws = params_.sleep.effective_wake_speed();
    Rows view{contact_,           rolling_,          walls_,
                    pair_hist_,         wall_hist_,        list_.offsets().data(),
                    list_.neighbors().data(), wall_list_.offsets().data(), wall_list_.walls().data(),
                    coeff_.data(),      materials_.type_count(), params_.wall_type,
                    p_.x.data(),        p_.v.data(),       p_.omega.data(),
                    p_.radius.data(),   p_.mass.data(),    p_.type.data(),
                    params_.dt,         eval_,             sleep ? p_.asleep.data() : nullptr,
                    sleep ? wake_.data() : nullptr, sleep ? &any_wake_ : nullptr, ws * ws};
    view.far_from = far_from;
    view.F_far = Ffar;
    view.T_far = Tfar;
    double* Fp = F.data();
    double* Tp = T.data();
    if constexpr (lanes_supported_) {
      if (lanes_) {
        LaneScratch& s = lane_[static_cast<std::size_t>(t)];
        return sleep ? view.template lane_rows<true>(r0, r1, Fp, Tp, s) : view.template lane_rows<false>(r0, r1, Fp, Tp, s);
      }
    }
    return sleep ? view.template rows<true>(r0, r1, Fp, Tp, touch, geo) : view.template rows<false>(r0, r1, Fp, Tp, touch, geo);
  }

  /// Calls f(i, j, delta) for every touching pair (j >= 0) and wall contact (j = -1), using the
  /// current lists (or brute force when the lists are stale).
  template <class Fn>
  void for_each_touching_(Fn&& f) const {
    for_each_touching(p_, walls_, list_fresh_(), list_.offsets(), list_.neighbors(), f);
  }
  [[nodiscard]] bool list_fresh_() const {
    return list_valid_ && list_.size() == p_.size() && !list_.needs_rebuild(p_.x);
  }
  [[nodiscard]] double deep_bound_() const {
    return params_.max_contact_overlap * *std::min_element(min_radius_.begin(), min_radius_.end());
  }
  /// The force loop's largest overlap @p max_delta: below the bound for the smallest radius ever
  /// added (every contact's depth scale is at least that) nothing is deep; otherwise the exact test
  /// per contact (rare: it throws, or passes for large beads of a polydisperse bed).
  void check_contacts_(double max_delta) const {
    if (max_delta > deep_bound_())
      check_contact_depth(p_, walls_, list_fresh_(), list_.offsets(), list_.neighbors(), params_.max_contact_overlap,
                          steps_, time_);
  }
};

static_assert(DemEngine<Engine<contact::HertzMindlin, rolling::None>>);
static_assert(DemEngine<Engine<contact::HertzMindlin, rolling::Cdt>>);
static_assert(DemEngine<Engine<contact::HertzMindlin, rolling::Epsd>>);

}  // namespace cfddem::dem
#include <cfddem/dem/engine_state_io.hpp>  // the definitions of save_state / load_state

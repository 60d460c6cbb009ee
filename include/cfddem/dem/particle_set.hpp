// SPDX-License-Identifier: MIT
/// @file particle_set.hpp  Spheres as a structure of arrays: state, properties, stable ids and the
/// per-particle coupling inputs, with removal and reordering that keep every id valid.
#pragma once

#include <cfddem/core/constants.hpp>
#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>

#include <algorithm>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace cfddem::dem {

/// Structure of arrays, one column (Vec3Field) or entry (ScalarField, vectors) per particle,
/// index i in [0, size()). Indices change on remove() and apply_permutation(); ids never do and
/// are never reused.
///
/// Besides the DEM state it carries the coupling inputs the engine reads every step (implicit drag
/// coefficient and fluid velocity, explicit force and torque, added-mass coefficient), so that they
/// move with their particle when it is removed or reordered.
struct ParticleSet {
  Vec3Field x;                     ///< position [m]
  Vec3Field v;                     ///< velocity [m/s]
  Vec3Field omega;                 ///< angular velocity [rad/s]
  Vec3Field force;                 ///< force accumulated this step [N]
  Vec3Field torque;                ///< torque accumulated this step [N m]
  ScalarField radius;              ///< [m]
  ScalarField mass;                ///< [kg]
  ScalarField inertia;             ///< moment of inertia 0.4 m r^2 [kg m^2]
  std::vector<int> type;           ///< material index into the MaterialTable
  std::vector<std::int64_t> id;    ///< stable id, never reused

  // Coupling inputs (frozen over a coupling interval by the coupler; zero by default).
  ScalarField beta;                ///< implicit drag coefficient [kg/s]: F += beta (u_f - v) every step
  Vec3Field fluid_velocity;        ///< u_f at the particle [m/s]
  Vec3Field coupling_force;        ///< explicit fluid force [N]
  Vec3Field coupling_torque;       ///< explicit fluid torque [N m]
  ScalarField added_mass;          ///< X [-]: dv = dt F / (m (1 + X))

  // Resting beads (dem/sleep.hpp; untouched while the engine's sleep is off).
  std::vector<std::uint8_t> asleep;  ///< 1 = resting: held still, contacts with resting beads skipped
  Vec3Field sleep_reference;         ///< fluid force at rest beta u_f + F_c when it fell asleep [N]
  Vec3Field sweep_x;                 ///< position at the last sleep sweep [m]

  /// Number of particles.
  [[nodiscard]] Index size() const noexcept { return static_cast<Index>(id.size()); }

  /// Index of the particle with @p pid, or -1 if it was removed or never existed. O(1).
  [[nodiscard]] Index index_of(std::int64_t pid) const noexcept {
    if (pid < 0 || pid >= static_cast<std::int64_t>(index_of_id_.size())) return -1;
    return index_of_id_[static_cast<std::size_t>(pid)];
  }

  /// Largest id handed out so far plus one.
  [[nodiscard]] std::int64_t next_id() const noexcept { return static_cast<std::int64_t>(index_of_id_.size()); }

  /// Appends a sphere of density @p density and returns its new id. Throws InvalidArgument for a
  /// radius or density that is not positive and finite.
  /// Cost: O(size()) (the arrays are resized exactly so that their size is always size()).
  std::int64_t add(int type_index, double r, double density, const Vec3& x0, const Vec3& v0 = Vec3::Zero(),
                   const Vec3& omega0 = Vec3::Zero()) {
    require_positive("ParticleSet::add", "radius", r, "m");
    require_positive("ParticleSet::add", "density", density, "kg/m^3");
    require(x0.allFinite() && v0.allFinite() && omega0.allFinite(), "ParticleSet::add",
            "position, velocity and angular velocity must be finite");
    const Index n = size();
    resize_(n + 1);
    const double m = density * 4.0 / 3.0 * pi * r * r * r;
    x.col(n) = x0;
    v.col(n) = v0;
    omega.col(n) = omega0;
    force.col(n).setZero();
    torque.col(n).setZero();
    radius[n] = r;
    mass[n] = m;
    inertia[n] = 0.4 * m * r * r;
    type.push_back(type_index);
    const std::int64_t pid = next_id();
    id.push_back(pid);
    index_of_id_.push_back(n);
    beta[n] = 0.0;
    fluid_velocity.col(n).setZero();
    coupling_force.col(n).setZero();
    coupling_torque.col(n).setZero();
    added_mass[n] = 0.0;
    asleep.push_back(0);
    sleep_reference.col(n).setZero();
    sweep_x.col(n) = x0;
    return pid;
  }

  /// Appends x0.cols() spheres of one type in one resize (add() resizes per particle, O(size())
  /// each); @p v0 / @p omega0 may be empty (zero) or have x0.cols() columns. Returns the first new
  /// id; the ids are consecutive, unless @p ids gives them (a bed read back keeps its ids): then
  /// each must be >= next_id() (ids are never reused), no two alike, and below next_id() +
  /// max_id_gap (the id table is dense, 8 bytes per id). Validates everything before changing the set.
  std::int64_t add_many(int type_index, const ScalarField& r, double density, const Vec3Field& x0,
                        const Vec3Field& v0 = Vec3Field(), const Vec3Field& omega0 = Vec3Field(),
                        std::span<const std::int64_t> ids = {}) {
    const Index k = x0.cols();
    require(r.size() == k, "ParticleSet::add_many", "radius and position counts differ");
    check_new_ids(ids, k);
    require(v0.cols() == 0 || v0.cols() == k, "ParticleSet::add_many", "velocity count differs from position count");
    require(omega0.cols() == 0 || omega0.cols() == k, "ParticleSet::add_many", "omega count differs from position count");
    require_positive("ParticleSet::add_many", "density", density, "kg/m^3");
    for (Index q = 0; q < k; ++q) require_positive("ParticleSet::add_many", "radius", r[q], "m");
    require(x0.allFinite() && v0.allFinite() && omega0.allFinite(), "ParticleSet::add_many",
            "positions, velocities and angular velocities must be finite");
    const Index n = size();
    const std::int64_t first = next_id();
    resize_(n + k);
    for (Index q = 0; q < k; ++q) {
      const Index i = n + q;
      const double m = density * 4.0 / 3.0 * pi * r[q] * r[q] * r[q];
      x.col(i) = x0.col(q);
      v.col(i) = v0.cols() ? Vec3(v0.col(q)) : Vec3::Zero();
      omega.col(i) = omega0.cols() ? Vec3(omega0.col(q)) : Vec3::Zero();
      force.col(i).setZero();
      torque.col(i).setZero();
      radius[i] = r[q];
      mass[i] = m;
      inertia[i] = 0.4 * m * r[q] * r[q];
      type.push_back(type_index);
      const std::int64_t pid = ids.empty() ? first + q : ids[static_cast<std::size_t>(q)];
      id.push_back(pid);
      if (pid >= next_id()) index_of_id_.resize(static_cast<std::size_t>(pid) + 1, -1);
      index_of_id_[static_cast<std::size_t>(pid)] = i;
      beta[i] = 0.0;
      fluid_velocity.col(i).setZero();
      coupling_force.col(i).setZero();
      coupling_torque.col(i).setZero();
      added_mass[i] = 0.0;
      asleep.push_back(0);
      sleep_reference.col(i).setZero();
      sweep_x.col(i) = x.col(i);
    }
    return ids.empty() ? first : ids.front();
  }

  /// Largest accepted distance of a given id above next_id() (add_many).
  static constexpr std::int64_t max_id_gap = std::int64_t{1} << 26;

  /// Refuses (InvalidArgument) @p ids for @p k new particles unless they are k ids in [next_id(),
  /// next_id() + max_id_gap) with no duplicates; empty @p ids (consecutive new ids) always pass.
  void check_new_ids(std::span<const std::int64_t> ids, Index k) const {
    if (ids.empty()) return;
    require(static_cast<Index>(ids.size()) == k, "ParticleSet::add_many", "id and position counts differ");
    const std::int64_t lo = next_id(), hi = next_id() + max_id_gap;
    std::vector<std::int64_t> sorted(ids.begin(), ids.end());
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t q = 0; q < sorted.size(); ++q) {
      const std::int64_t v = sorted[q];
      if (v < lo || v >= hi)
        throw InvalidArgument("ParticleSet::add_many: id " + std::to_string(v) + " out of range [" + std::to_string(lo) +
                              ", " + std::to_string(hi) +
                              "): ids are never reused, so a given id must exceed every id handed out so far, "
                              "and ids are stored densely; renumber the ids");
      if (q > 0 && sorted[q - 1] == v)
        throw InvalidArgument("ParticleSet::add_many: id " + std::to_string(v) + " given twice; ids must be unique");
    }
  }

  /// Removes the particle at index @p i: the last particle moves into its slot (its id stays
  /// valid, its index becomes i). Pre: 0 <= i < size().
  void remove_at(Index i) {
    CFDDEM_ASSERT(i >= 0 && i < size());
    const Index last = size() - 1;
    index_of_id_[static_cast<std::size_t>(id[static_cast<std::size_t>(i)])] = -1;
    if (i != last) {
      copy_(last, i);
      index_of_id_[static_cast<std::size_t>(id[static_cast<std::size_t>(i)])] = i;
    }
    type.pop_back();
    id.pop_back();
    asleep.pop_back();
    resize_(last);
  }

  /// Removes the particle with id @p pid. Throws InvalidArgument if there is none.
  void remove(std::int64_t pid) {
    const Index i = index_of(pid);
    require(i >= 0, "ParticleSet::remove", "no particle with id " + std::to_string(pid));
    remove_at(i);
  }

  /// Reorders every array: new index i holds the particle that was at old index perm[i]. Ids are
  /// kept. Pre: perm is a permutation of [0, size()).
  void apply_permutation(const std::vector<Index>& perm) {
    CFDDEM_ASSERT(static_cast<Index>(perm.size()) == size());
    permute_cols_(x, perm);
    permute_cols_(v, perm);
    permute_cols_(omega, perm);
    permute_cols_(force, perm);
    permute_cols_(torque, perm);
    permute_cols_(fluid_velocity, perm);
    permute_cols_(coupling_force, perm);
    permute_cols_(coupling_torque, perm);
    permute_cols_(sleep_reference, perm);
    permute_cols_(sweep_x, perm);
    permute_entries_(radius, perm);
    permute_entries_(mass, perm);
    permute_entries_(inertia, perm);
    permute_entries_(beta, perm);
    permute_entries_(added_mass, perm);
    permute_vector_(type, perm);
    permute_vector_(id, perm);
    permute_vector_(asleep, perm);
    for (Index i = 0; i < size(); ++i) index_of_id_[static_cast<std::size_t>(id[static_cast<std::size_t>(i)])] = i;
  }

  /// Rebuilds the id -> index map from `id` after the arrays were filled directly (a checkpoint
  /// load): ids [0, @p next) were handed out, those not in `id` were removed. Throws InvalidArgument
  /// on an id outside [0, next) or a repeated id.
  void reindex(std::int64_t next) {
    require(next >= 0, "ParticleSet::reindex", "next id must be >= 0");
    index_of_id_.assign(static_cast<std::size_t>(next), -1);
    for (Index i = 0; i < size(); ++i) {
      const std::int64_t pid = id[static_cast<std::size_t>(i)];
      require(pid >= 0 && pid < next && index_of_id_[static_cast<std::size_t>(pid)] < 0, "ParticleSet::reindex",
              "id " + std::to_string(pid) + " at index " + std::to_string(i) + " is out of range [0, " +
                  std::to_string(next) + ") or repeated");
      index_of_id_[static_cast<std::size_t>(pid)] = i;
    }
  }
  /// Kinetic energy sum 1/2 m v^2 + 1/2 I omega^2 [J].
  [[nodiscard]] double kinetic_energy() const noexcept {
    double e = 0.0;
    for (Index i = 0; i < size(); ++i)
      e += 0.5 * mass[i] * v.col(i).squaredNorm() + 0.5 * inertia[i] * omega.col(i).squaredNorm();
    return e;
  }

 private:
  std::vector<Index> index_of_id_;  // by id; -1 once removed

  void resize_(Index n) {
    x.conservativeResize(3, n);
    v.conservativeResize(3, n);
    omega.conservativeResize(3, n);
    force.conservativeResize(3, n);
    torque.conservativeResize(3, n);
    fluid_velocity.conservativeResize(3, n);
    coupling_force.conservativeResize(3, n);
    coupling_torque.conservativeResize(3, n);
    sleep_reference.conservativeResize(3, n);
    sweep_x.conservativeResize(3, n);
    radius.conservativeResize(n);
    mass.conservativeResize(n);
    inertia.conservativeResize(n);
    beta.conservativeResize(n);
    added_mass.conservativeResize(n);
  }
  void copy_(Index from, Index to) {
    x.col(to) = x.col(from);
    v.col(to) = v.col(from);
    omega.col(to) = omega.col(from);
    force.col(to) = force.col(from);
    torque.col(to) = torque.col(from);
    fluid_velocity.col(to) = fluid_velocity.col(from);
    coupling_force.col(to) = coupling_force.col(from);
    coupling_torque.col(to) = coupling_torque.col(from);
    sleep_reference.col(to) = sleep_reference.col(from);
    sweep_x.col(to) = sweep_x.col(from);
    radius[to] = radius[from];
    mass[to] = mass[from];
    inertia[to] = inertia[from];
    beta[to] = beta[from];
    added_mass[to] = added_mass[from];
    type[static_cast<std::size_t>(to)] = type[static_cast<std::size_t>(from)];
    id[static_cast<std::size_t>(to)] = id[static_cast<std::size_t>(from)];
    asleep[static_cast<std::size_t>(to)] = asleep[static_cast<std::size_t>(from)];
  }
  static void permute_cols_(Vec3Field& f, const std::vector<Index>& perm) {
    Vec3Field out(3, f.cols());
    for (std::size_t i = 0; i < perm.size(); ++i) out.col(static_cast<Index>(i)) = f.col(perm[i]);
    f.swap(out);
  }
  static void permute_entries_(ScalarField& f, const std::vector<Index>& perm) {
    ScalarField out(f.size());
    for (std::size_t i = 0; i < perm.size(); ++i) out[static_cast<Index>(i)] = f[perm[i]];
    f.swap(out);
  }
  template <class T>
  static void permute_vector_(std::vector<T>& f, const std::vector<Index>& perm) {
    std::vector<T> out(f.size());
    for (std::size_t i = 0; i < perm.size(); ++i) out[i] = f[static_cast<std::size_t>(perm[i])];
    f.swap(out);
  }
};

}  // namespace cfddem::dem

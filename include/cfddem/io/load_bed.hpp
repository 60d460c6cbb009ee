// SPDX-License-Identifier: MIT
/// @file load_bed.hpp  A bed file into a dem::Engine in one call (docs/dem.md, "Loading a bed"):
/// read it, check it against the scene (a clear error naming the file line and the bead id), and
/// add it keeping the file's ids, material types, radii and, when present, velocities and spins.
///
/// Three steps, each usable alone: read_bed(path) -> ParticleTable (the source is chosen by the
/// file name; a second source, such as a checkpoint, adds one branch that fills the same table with
/// its own record numbers in ParticleTable::line); check_bed(table, ...) (everything that can be
/// known before an engine exists); add_bed(engine, table) (one add_particles call per run of equal
/// types, in file order, with the file's ids). load_bed = the three.
#pragma once

#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/geometry/scene.hpp>
#include <cfddem/io/particles_csv.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>
#include <string>
#include <vector>

namespace cfddem::io {

/// What check_bed accepts.
struct BedCheckParams {
  /// Largest accepted overlap [-]: for a pair, of r_i + r_j - |x_i - x_j| as a fraction of the
  /// smaller radius; for a wall face, solid box or plane, of r - gap as a fraction of the radius.
  /// In [0, 1); 0.05 accepts the few-percent overlaps of a settled bed under gravity.
  double overlap_max = 0.05;
  /// Name of the setting in messages (a program passes its own entry name, e.g. "bed_overlap_max").
  std::string overlap_name = "BedCheckParams::overlap_max";
  /// Material types accepted: [0, type_count); 0 = do not check (add_bed checks against the engine).
  int type_count = 0;
  void validate() const {
    require_in_range("BedCheckParams", "overlap_max", overlap_max, "", 0.0, Bound::closed, 1.0, Bound::open);
    require_non_negative("BedCheckParams", "type_count", static_cast<double>(type_count), "");
  }
};

/// How add_bed / load_bed add a checked table.
struct BedLoadParams {
  BedCheckParams check;
  int default_type = 0;          ///< type of every bead when the file has no type column
  bool keep_velocities = true;   ///< false: every bead starts at rest whatever the file holds
};

/// What add_bed did.
struct BedLoadReport {
  Index beads = 0;
  std::int64_t min_id = 0, max_id = 0;
  double r_min = 0.0, r_max = 0.0;  ///< [m]
  bool types_from_file = false, velocities_from_file = false;
  int add_calls = 0;                ///< add_particles calls (runs of equal type)
};

namespace detail {
/// "line L (bead id N)" for row i (the row number when the table has no lines).
inline std::string bed_row(const ParticleTable& t, Index i) {
  const auto k = static_cast<std::size_t>(i);
  const std::string at = k < t.line.size() ? "line " + std::to_string(t.line[k]) : "row " + std::to_string(i + 1);
  return at + " (bead id " + std::to_string(t.id[k]) + ")";
}
/// "<source> line L (bead id N)".
inline std::string bed_where(const ParticleTable& t, const std::string& source, Index i) {
  return source + " " + bed_row(t, i);
}
inline std::string fraction(double f) { return cfddem::detail::format_value(f); }
}  // namespace detail

/// The beads of the DEM section of checkpoint @p path (written by a dem::Engine of any contact or
/// rolling law and any configuration; docs/checkpoint.md): ids, types, radii, positions, velocities
/// and spins. The file's integrity is checked as for a restart (checksums, truncation, version); the
/// contact histories are not part of a bed (restart from the checkpoint to keep them). Rows have no
/// line numbers: messages name the row and the bead id.
[[nodiscard]] inline ParticleTable read_checkpoint_bed(const std::string& path) {
  checkpoint::Reader r(path);
  const std::string kind = r.open_section_for_reading("dem");
  require(kind.rfind("dem::Engine", 0) == 0, "read_bed",
          "checkpoint '" + path + "': its DEM section was written by '" + kind + "', not a dem::Engine");
  ParticleTable t;
  const auto n = r.get<std::int64_t>("particle_count");
  (void)r.get<std::int64_t>("next_id");
  t.id = r.get_vector<std::int64_t>("id");
  t.type = r.get_vector<int>("type");
  r.get_field("x", t.x);
  r.get_field("v", t.v);
  r.get_field("omega", t.omega);
  require(n >= 0 && t.size() == n && static_cast<Index>(t.type.size()) == n && t.x.cols() == n && t.v.cols() == n &&
              t.omega.cols() == n,
          "read_bed", "checkpoint '" + path + "': the DEM section's particle arrays do not hold particle_count entries");
  // (the radius follows force and torque in the section)
  Vec3Field skip;
  r.get_field("force", skip);
  r.get_field("torque", skip);
  r.get_field("radius", t.radius);
  require(t.radius.size() == n, "read_bed", "checkpoint '" + path + "': " + std::to_string(t.radius.size()) + " radii for " +
                                                std::to_string(n) + " beads");
  r.leave_section();
  t.has_velocity = true;
  t.has_type = true;
  return t;
}

/// Reads the bed at @p path. Sources: the shared particle CSV (*.csv, read_particles_csv: malformed,
/// non-finite values and non-positive radii are refused there, naming the line) and a checkpoint
/// (*.ckpt, read_checkpoint_bed). Throws InvalidArgument for another file name, naming the accepted ones.
[[nodiscard]] inline ParticleTable read_bed(const std::string& path) {
  const auto ends_with = [&](const std::string& e) {
    return path.size() >= e.size() && std::equal(e.rbegin(), e.rend(), path.rbegin(),
                                                 [](char a, char b) { return a == std::tolower(b); });
  };
  if (ends_with(".csv")) return read_particles_csv(path);
  if (ends_with(".ckpt")) return read_checkpoint_bed(path);
  throw InvalidArgument("read_bed: '" + path + "' is not a bed file this library reads; accepted: the shared " +
                        "particle CSV (*.csv, columns id,x,y,z,radius[,vx,vy,vz,omegax,omegay,omegaz][,type]) and a " +
                        "checkpoint (*.ckpt, its DEM section)");
}

/// Checks table @p t (from @p source, named in messages) against @p scene: at least one bead; finite
/// positions, velocities and spins; radii positive and finite; ids non-negative and unique; types
/// in [0, type_count) when asked; every centre inside the domain box and outside every solid box
/// and plane; no bead penetrating a wall face, a solid box or a plane, and no pair overlapping, by
/// more than overlap_max (BedCheckParams). Throws InvalidArgument naming the line and the bead id of
/// the first failure. Cost O(N log N) plus the pairs within one largest diameter along z.
inline void check_bed(const ParticleTable& t, const std::string& source, const geometry::Scene& scene,
                      const BedCheckParams& p = {}) {
  p.validate();
  const Index n = t.size();
  if (n == 0) throw InvalidArgument("check_bed: " + source + " holds no bead");
  require(t.x.cols() == n && t.radius.size() == n && (!t.has_type || static_cast<Index>(t.type.size()) == n) &&
              (!t.has_velocity || (t.v.cols() == n && t.omega.cols() == n)),
          "check_bed", source + ": the table's columns differ in length");
  auto fail = [&](Index i, const std::string& what) {
    throw InvalidArgument("check_bed: " + detail::bed_where(t, source, i) + ": " + what);
  };
  const std::string accepted = " (accepted: " + detail::fraction(p.overlap_max) + ", " + p.overlap_name + ")";
  const geometry::Box& d = scene.domain;
  for (Index i = 0; i < n; ++i) {
    const Vec3 x = t.x.col(i);
    const double r = t.radius[i];
    const auto k = static_cast<std::size_t>(i);
    if (!x.allFinite()) fail(i, "position " + cfddem::detail::format_vec(x) + " m is not finite");
    if (!(r > 0.0) || !std::isfinite(r)) fail(i, "radius " + cfddem::detail::format_value(r) + " m is not positive");
    if (t.has_velocity && !(t.v.col(i).allFinite() && t.omega.col(i).allFinite()))
      fail(i, "velocity or angular velocity is not finite");
    if (t.id[k] < 0) fail(i, "id is negative");
    if (t.has_type && (t.type[k] < 0 || (p.type_count > 0 && t.type[k] >= p.type_count)))
      fail(i, "type " + std::to_string(t.type[k]) + " is not a material type (accepted: 0 to " +
                  std::to_string(p.type_count - 1) + ")");
    if (!d.contains(x))
      fail(i, "centre outside the domain box " + cfddem::detail::format_vec(d.lo) + " to " +
                  cfddem::detail::format_vec(d.hi) + " m");
    if (scene.is_solid(x)) fail(i, "centre inside a solid");
    for (int f = 0; f < 6; ++f) {
      if (scene.faces[static_cast<std::size_t>(f)] != geometry::FaceKind::wall) continue;
      const int a = geometry::face_axis(f);
      const double gap = geometry::face_is_upper(f) ? d.hi[a] - x[a] : x[a] - d.lo[a];
      if (r - gap > p.overlap_max * r)
        fail(i, "penetrates the wall of face " + std::to_string(f) + " by " + detail::fraction((r - gap) / r) +
                    " of its radius" + accepted);
    }
    for (std::size_t s = 0; s < scene.solids.size(); ++s) {
      const double dist = (scene.solids[s].closest_point(x) - x).norm();
      if (r - dist > p.overlap_max * r)
        fail(i, "penetrates solid box " + std::to_string(s) + " by " + detail::fraction((r - dist) / r) +
                    " of its radius" + accepted);
    }
    for (std::size_t s = 0; s < scene.planes.size(); ++s) {
      const double dist = scene.planes[s].signed_distance(x);
      if (r - dist > p.overlap_max * r)
        fail(i, "penetrates plane " + std::to_string(s) + " by " + detail::fraction((r - dist) / r) + " of its radius" +
                    accepted);
    }
  }
  std::vector<Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Index{0});
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) {  // stable: the later line is named
    return t.id[static_cast<std::size_t>(a)] < t.id[static_cast<std::size_t>(b)];
  });
  for (std::size_t a = 1; a < order.size(); ++a)
    if (t.id[static_cast<std::size_t>(order[a])] == t.id[static_cast<std::size_t>(order[a - 1])])
      fail(order[a], "id also used at " + detail::bed_row(t, order[a - 1]));
  // Pair overlaps: sweep along z (sorted), testing only beads within the largest diameter.
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return t.x(2, a) < t.x(2, b); });
  const double reach = 2.0 * t.radius.maxCoeff();
  for (std::size_t a = 0; a < order.size(); ++a) {
    const Index i = order[a];
    for (std::size_t b = a + 1; b < order.size(); ++b) {
      const Index j = order[b];
      if (t.x(2, j) - t.x(2, i) > reach) break;
      const double r_small = std::min(t.radius[i], t.radius[j]);
      const double overlap = t.radius[i] + t.radius[j] - (t.x.col(i) - t.x.col(j)).norm();
      if (overlap > p.overlap_max * r_small)  // named from the later row
        fail(std::max(i, j), "overlaps " + detail::bed_row(t, std::min(i, j)) + " by " +
                                 detail::fraction(overlap / r_small) + " of the smaller radius" + accepted);
    }
  }
}

/// Reads @p path (read_bed) and checks it (check_bed) against @p scene.
[[nodiscard]] inline ParticleTable read_checked_bed(const std::string& path, const geometry::Scene& scene,
                                                    const BedCheckParams& p = {}) {
  ParticleTable t = read_bed(path);
  check_bed(t, path, scene, p);
  return t;
}

/// Adds table @p t (from @p source) to @p engine (a dem::Engine, or any engine with materials(),
/// params().max_placement_overlap, scene(), particles().next_id() and add_particles(type, radius, x,
/// v, omega, ids)): checks
/// it first (check_bed against the engine's scene and material types; p.check.overlap_max must not
/// exceed the engine's max_placement_overlap, which the engine applies again), then one
/// add_particles call per run of consecutive equal types, so the beads keep the file's order, ids,
/// types and radii (and velocities and spins when the table has them and p.keep_velocities).
/// The ids must all exceed the engine's existing ones (ids are never reused; an empty engine takes
/// any). Nothing is added when check_bed fails; a refusal by the engine itself (a radius whose
/// time-step limit is below dt, a clash with beads already in a non-empty engine) can come after
/// the runs of other types before it were added.
template <class Engine>
BedLoadReport add_bed(Engine& engine, const ParticleTable& t, const std::string& source, const BedLoadParams& p = {}) {
  BedCheckParams cp = p.check;
  cp.type_count = engine.materials().type_count();
  require(cp.overlap_max <= engine.params().max_placement_overlap, "add_bed",
          p.check.overlap_name + " = " + detail::fraction(cp.overlap_max) +
              " exceeds the engine's EngineParams::max_placement_overlap = " +
              detail::fraction(engine.params().max_placement_overlap) + "; raise that or lower " + p.check.overlap_name);
  require(t.has_type || (p.default_type >= 0 && p.default_type < cp.type_count), "add_bed",
          "BedLoadParams::default_type = " + std::to_string(p.default_type) + " is not a material type (accepted: 0 to " +
              std::to_string(cp.type_count - 1) + ")");
  check_bed(t, source, engine.scene(), cp);
  const Index n = t.size();
  const std::int64_t next = engine.particles().next_id();
  for (Index i = 0; i < n; ++i)
    if (t.id[static_cast<std::size_t>(i)] < next)
      throw InvalidArgument("add_bed: " + detail::bed_where(t, source, i) + ": the engine has handed out ids up to " +
                            std::to_string(next - 1) +
                            " already, and ids are never reused; load the bed into an empty engine or renumber it");
  const bool vel = t.has_velocity && p.keep_velocities;
  BedLoadReport rep;
  rep.types_from_file = t.has_type;
  rep.velocities_from_file = vel;
  auto type_of = [&](Index i) { return t.has_type ? t.type[static_cast<std::size_t>(i)] : p.default_type; };
  for (Index i0 = 0; i0 < n;) {
    Index i1 = i0 + 1;
    while (i1 < n && type_of(i1) == type_of(i0)) ++i1;
    const Index k = i1 - i0;
    const ScalarField r = t.radius.segment(i0, k);
    const Vec3Field x = t.x.middleCols(i0, k);
    const Vec3Field v = vel ? Vec3Field(t.v.middleCols(i0, k)) : Vec3Field();
    const Vec3Field w = vel ? Vec3Field(t.omega.middleCols(i0, k)) : Vec3Field();
    engine.add_particles(type_of(i0), r, x, v, w,
                         std::span<const std::int64_t>(t.id.data() + i0, static_cast<std::size_t>(k)));
    ++rep.add_calls;
    i0 = i1;
  }
  rep.beads = n;
  rep.min_id = *std::min_element(t.id.begin(), t.id.end());
  rep.max_id = *std::max_element(t.id.begin(), t.id.end());
  rep.r_min = t.radius.minCoeff();
  rep.r_max = t.radius.maxCoeff();
  return rep;
}

/// Reads, checks and adds the bed at @p path to @p engine in one call (read_bed, add_bed).
template <class Engine>
BedLoadReport load_bed(Engine& engine, const std::string& path, const BedLoadParams& p = {}) {
  return add_bed(engine, read_bed(path), path, p);
}

}  // namespace cfddem::io

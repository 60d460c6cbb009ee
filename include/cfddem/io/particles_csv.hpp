// SPDX-License-Identifier: MIT
/// @file particles_csv.hpp  Particle CSV in the shared bed format `id,x,y,z,radius[,vx,vy,vz,omegax,omegay,omegaz][,type]`
/// (SI, 17 significant digits, so a write + read round trip is exact).
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/dem/particle_set.hpp>
#include <cfddem/io/named_array.hpp>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace cfddem::io {

/// Particles as read from or written to a file: plain arrays, one column / entry per particle.
struct ParticleTable {
  std::vector<std::int64_t> id;
  Vec3Field x;             ///< [m]
  ScalarField radius;      ///< [m]
  Vec3Field v;             ///< [m/s] (empty when has_velocity is false)
  Vec3Field omega;         ///< [rad/s] (empty when has_velocity is false)
  std::vector<int> type;   ///< material type (empty when has_type is false)
  /// Where each row came from in its file (read_particles_csv: the line, 1 = the header), for error
  /// messages; empty for a table not read from a file.
  std::vector<std::int64_t> line;
  bool has_velocity = false;
  bool has_type = false;
  [[nodiscard]] Index size() const noexcept { return static_cast<Index>(id.size()); }
};

/// The table of a ParticleSet (velocities always, type when @p with_type).
[[nodiscard]] inline ParticleTable to_table(const dem::ParticleSet& ps, bool with_type = true) {
  ParticleTable t;
  t.id = ps.id;
  t.x = ps.x;
  t.radius = ps.radius;
  t.v = ps.v;
  t.omega = ps.omega;
  t.has_velocity = true;
  if (with_type) {
    t.type = ps.type;
    t.has_type = true;
  }
  return t;
}

/// Writes @p t to @p path (columns as in the file comment; velocity and type columns only when the
/// table has them), then the columns of each of @p extra (NamedArray::columns(), one tuple per
/// particle: the same data as the VTK frame, docs/output.md; read_particles_csv ignores them, so
/// such a file still loads as a bed). Throws InvalidArgument when the file cannot be written or an
/// extra array has the wrong length.
inline void write_particles_csv(const std::string& path, const ParticleTable& t,
                                const std::vector<NamedArray>& extra = {}) {
  for (const NamedArray& a : extra)
    if (a.tuples() != t.size() || a.components < 1)
      throw InvalidArgument("write_particles_csv: array '" + a.name + "' has " + std::to_string(a.tuples()) +
                            " tuples for " + std::to_string(t.size()) + " particles");
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw InvalidArgument("write_particles_csv: cannot open '" + path + "' for writing");
  std::fputs("id,x,y,z,radius", f);
  if (t.has_velocity) std::fputs(",vx,vy,vz,omegax,omegay,omegaz", f);
  if (t.has_type) std::fputs(",type", f);
  for (const NamedArray& a : extra)
    for (const std::string& c : a.columns()) std::fprintf(f, ",%s", c.c_str());
  std::fputc('\n', f);
  for (Index i = 0; i < t.size(); ++i) {
    std::fprintf(f, "%lld,%.16e,%.16e,%.16e,%.16e", static_cast<long long>(t.id[static_cast<std::size_t>(i)]),
                 t.x(0, i), t.x(1, i), t.x(2, i), t.radius[i]);
    if (t.has_velocity)
      std::fprintf(f, ",%.16e,%.16e,%.16e,%.16e,%.16e,%.16e", t.v(0, i), t.v(1, i), t.v(2, i), t.omega(0, i),
                   t.omega(1, i), t.omega(2, i));
    if (t.has_type) std::fprintf(f, ",%d", t.type[static_cast<std::size_t>(i)]);
    for (const NamedArray& a : extra)
      for (int k = 0; k < a.components; ++k)
        std::fprintf(f, ",%.16e", a.values[static_cast<std::size_t>(i * a.components + k)]);
    std::fputc('\n', f);
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw InvalidArgument("write_particles_csv: error writing '" + path + "'");
}

/// Writes a ParticleSet (with velocities and types).
inline void write_particles_csv(const std::string& path, const dem::ParticleSet& ps) {
  write_particles_csv(path, to_table(ps));
}

/// Reads a particle CSV. Columns are found by their header names (any order; other columns are
/// ignored); id, x, y, z, radius are required; vx..omegaz (all six) and type are optional. Throws
/// InvalidArgument naming the file, the line and the column for a missing file, missing columns, a
/// malformed value, a value that is not finite (nan, inf) or a radius that is not positive.
/// (Geometric checks against a scene, duplicate ids and overlaps: io::check_bed, load_bed.hpp.)
[[nodiscard]] inline ParticleTable read_particles_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InvalidArgument("read_particles_csv: cannot open '" + path + "'");
  std::string line;
  if (!std::getline(in, line)) throw InvalidArgument("read_particles_csv: '" + path + "' is empty");
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : s) {
      if (c == ',') {
        out.push_back(cur);
        cur.clear();
      } else if (c != '\r' && c != ' ' && c != '\t') {
        cur += c;
      }
    }
    out.push_back(cur);
    return out;
  };
  const std::vector<std::string> header = split(line);
  static constexpr std::array<const char*, 12> names{"id", "x", "y", "z", "radius", "vx", "vy", "vz",
                                                     "omegax", "omegay", "omegaz", "type"};
  std::array<int, 12> col{};
  col.fill(-1);
  for (std::size_t c = 0; c < header.size(); ++c)
    for (std::size_t k = 0; k < names.size(); ++k)
      if (header[c] == names[k]) col[k] = static_cast<int>(c);
  for (std::size_t k = 0; k < 5; ++k)
    if (col[k] < 0)
      throw InvalidArgument("read_particles_csv: '" + path + "' has no column '" + names[k] +
                            "' (header: " + line + "); expected id,x,y,z,radius[,vx,vy,vz,omegax,omegay,omegaz]");
  int n_vel = 0;
  for (std::size_t k = 5; k < 11; ++k) n_vel += col[k] >= 0 ? 1 : 0;
  if (n_vel != 0 && n_vel != 6)
    throw InvalidArgument("read_particles_csv: '" + path + "' has only some of vx,vy,vz,omegax,omegay,omegaz");
  ParticleTable t;
  t.has_velocity = n_vel == 6;
  t.has_type = col[11] >= 0;
  std::vector<std::array<double, 11>> rows;
  std::size_t lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = split(line);
    std::array<double, 11> row{};
    for (std::size_t k = 0; k < 12; ++k) {
      if (col[k] < 0) continue;
      auto bad = [&](const std::string& why) {
        return InvalidArgument("read_particles_csv: '" + path + "' line " + std::to_string(lineno) + " column '" +
                               names[k] + "': " + why);
      };
      if (static_cast<std::size_t>(col[k]) >= f.size()) throw bad("missing value");
      const std::string& s = f[static_cast<std::size_t>(col[k])];
      char* end = nullptr;
      errno = 0;
      if (k == 0 || k == 11) {
        const long long v = std::strtoll(s.c_str(), &end, 10);
        if (s.empty() || *end != '\0' || errno != 0) throw bad("'" + s + "' is not an integer");
        if (k == 0)
          t.id.push_back(v);
        else
          t.type.push_back(static_cast<int>(v));
      } else {
        const double v = std::strtod(s.c_str(), &end);
        // underflow to a subnormal (ERANGE with a finite result) is fine: LIGGGHTS writes such values
        if (s.empty() || *end != '\0' || (errno == ERANGE && std::isinf(v))) throw bad("'" + s + "' is not a number");
        if (!std::isfinite(v)) throw bad("'" + s + "' is not finite");
        if (k == 4 && !(v > 0.0)) throw bad("radius " + s + " m is not positive");
        row[k - 1] = v;
      }
    }
    rows.push_back(row);
    t.line.push_back(static_cast<std::int64_t>(lineno));
  }
  const auto n = static_cast<Index>(rows.size());
  t.x.resize(3, n);
  t.radius.resize(n);
  if (t.has_velocity) {
    t.v.resize(3, n);
    t.omega.resize(3, n);
  }
  for (Index i = 0; i < n; ++i) {
    const auto& r = rows[static_cast<std::size_t>(i)];
    t.x.col(i) = Vec3(r[0], r[1], r[2]);
    t.radius[i] = r[3];
    if (t.has_velocity) {
      t.v.col(i) = Vec3(r[4], r[5], r[6]);
      t.omega.col(i) = Vec3(r[7], r[8], r[9]);
    }
  }
  return t;
}

}  // namespace cfddem::io

// SPDX-License-Identifier: MIT
/// @file particles_vtk.hpp  Particles as VTK XML PolyData (.vtp: one vertex per sphere with radius,
/// velocity, omega, id and type point data and any further named arrays, ready for ParaView's Glyph
/// filter scaled by radius; ASCII or binary, vtk_xml.hpp) and a .pvd collection writer for time
/// series (docs/output.md).
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/io/particles_csv.hpp>
#include <cfddem/io/vtk_xml.hpp>

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace cfddem::io {

/// Writes @p t as VTK XML PolyData to @p path in encoding @p enc (vtk_xml.hpp; ASCII with 17
/// significant digits by default). Point data: radius [m], velocity [m/s] and omega [rad/s] (zeros
/// when the table has none), id (Int64), type (Int32, zeros when none), then each of @p extra (one
/// tuple per particle, e.g. the coupling forces of io/coupling_output.hpp). Throws InvalidArgument
/// when the file cannot be written or an extra array has the wrong length.
inline void write_particles_vtp(const std::string& path, const ParticleTable& t, const std::vector<NamedArray>& extra,
                                VtkEncoding enc = VtkEncoding::ascii) {
  const Index n = t.size();
  for (const NamedArray& a : extra)
    if (a.tuples() != n || a.components < 1)
      throw InvalidArgument("write_particles_vtp: array '" + a.name + "' has " + std::to_string(a.tuples()) +
                            " tuples for " + std::to_string(n) + " particles");
  detail::VtkXmlFile f(path, "PolyData", enc, "write_particles_vtp");
  const std::string nn = std::to_string(n);
  f.line("  <PolyData>");
  f.line("    <Piece NumberOfPoints=\"" + nn + "\" NumberOfVerts=\"" + nn +
         "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">");
  const auto nz = static_cast<std::size_t>(n);
  auto vec3 = [&](const char* name, const Vec3Field* a) {
    if (a != nullptr && a->cols() == n) {
      f.array<double>(name, 3, std::span<const double>(a->data(), 3 * nz));
    } else {
      const std::vector<double> zeros(3 * nz, 0.0);
      f.array<double>(name, 3, zeros);
    }
  };
  f.line("      <PointData Scalars=\"radius\" Vectors=\"velocity\">");
  f.array<double>("radius", 1, std::span<const double>(t.radius.data(), nz));
  vec3("velocity", t.has_velocity ? &t.v : nullptr);
  vec3("omega", t.has_velocity ? &t.omega : nullptr);
  f.array<std::int64_t>("id", 1, t.id);
  std::vector<std::int32_t> type(nz, 0);
  if (t.has_type)
    for (std::size_t i = 0; i < nz; ++i) type[i] = static_cast<std::int32_t>(t.type[i]);
  f.array<std::int32_t>("type", 1, type);
  for (const NamedArray& a : extra) f.array<double>(a.name, a.components, a.values);
  f.line("      </PointData>");
  f.line("      <Points>");
  vec3("Points", &t.x);
  f.line("      </Points>");
  f.line("      <Verts>");
  std::vector<std::int64_t> conn(nz), offs(nz);
  for (std::size_t i = 0; i < nz; ++i) {
    conn[i] = static_cast<std::int64_t>(i);
    offs[i] = static_cast<std::int64_t>(i + 1);
  }
  f.array<std::int64_t>("connectivity", 1, conn);
  f.array<std::int64_t>("offsets", 1, offs);
  f.line("      </Verts>");
  f.line("    </Piece>\n  </PolyData>");
  f.close();
}

/// Writes @p t as ASCII VTK XML PolyData (the arrays of the overload above, no extra ones).
inline void write_particles_vtp(const std::string& path, const ParticleTable& t) {
  write_particles_vtp(path, t, {}, VtkEncoding::ascii);
}

/// Writes a ParticleSet as .vtp.
inline void write_particles_vtp(const std::string& path, const dem::ParticleSet& ps) {
  write_particles_vtp(path, to_table(ps));
}

/// A ParaView time series: add(time, file) for each written .vtp, write() (re)writes the .pvd.
/// File names are stored as given (relative to the .pvd's folder is what ParaView expects).
class PvdSeries {
 public:
  explicit PvdSeries(std::string pvd_path) : path_(std::move(pvd_path)) {}
  /// Records one data set at @p time [s] and rewrites the collection file (so it is valid at any moment).
  void add(double time, const std::string& file) {
    entries_.emplace_back(time, file);
    write();
  }
  void write() const {
    std::FILE* f = std::fopen(path_.c_str(), "w");
    if (f == nullptr) throw InvalidArgument("PvdSeries: cannot open '" + path_ + "' for writing");
    std::fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n  <Collection>\n");
    for (const auto& [t, file] : entries_)
      std::fprintf(f, "    <DataSet timestep=\"%.16e\" part=\"0\" file=\"%s\"/>\n", t, xml_escape(file).c_str());
    std::fprintf(f, "  </Collection>\n</VTKFile>\n");
    std::fclose(f);
  }
  [[nodiscard]] std::size_t size() const noexcept { return entries_.size(); }

 private:
  static std::string xml_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
      switch (c) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        default: o += c;
      }
    }
    return o;
  }
  std::string path_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace cfddem::io

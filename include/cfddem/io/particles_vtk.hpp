// SPDX-License-Identifier: MIT
/// @file particles_vtk.hpp  Particles as VTK XML PolyData (.vtp: one vertex per sphere with radius,
/// velocity, omega, id and type point data, ready for ParaView's Glyph filter scaled by radius) and
/// a .pvd collection writer for time series.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/io/particles_csv.hpp>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace cfddem::io {

/// Writes @p t as ASCII VTK XML PolyData to @p path (17 significant digits). Point data: radius,
/// velocity and omega (zeros when the table has none), id (Int64), type (Int32, zeros when none).
/// Throws InvalidArgument when the file cannot be written.
inline void write_particles_vtp(const std::string& path, const ParticleTable& t) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw InvalidArgument("write_particles_vtp: cannot open '" + path + "' for writing");
  const Index n = t.size();
  const long long nn = static_cast<long long>(n);
  std::fprintf(f, "<?xml version=\"1.0\"?>\n");
  std::fprintf(f, "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n");
  std::fprintf(f, "  <PolyData>\n");
  std::fprintf(f, "    <Piece NumberOfPoints=\"%lld\" NumberOfVerts=\"%lld\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n", nn, nn);
  auto vec3 = [&](const char* name, const Vec3Field* a) {
    std::fprintf(f, "        <DataArray type=\"Float64\" Name=\"%s\" NumberOfComponents=\"3\" format=\"ascii\">\n", name);
    for (Index i = 0; i < n; ++i) {
      if (a != nullptr && a->cols() == n)
        std::fprintf(f, "          %.16e %.16e %.16e\n", (*a)(0, i), (*a)(1, i), (*a)(2, i));
      else
        std::fprintf(f, "          0 0 0\n");
    }
    std::fprintf(f, "        </DataArray>\n");
  };
  std::fprintf(f, "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n");
  std::fprintf(f, "        <DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n");
  for (Index i = 0; i < n; ++i) std::fprintf(f, "          %.16e\n", t.radius[i]);
  std::fprintf(f, "        </DataArray>\n");
  vec3("velocity", t.has_velocity ? &t.v : nullptr);
  vec3("omega", t.has_velocity ? &t.omega : nullptr);
  std::fprintf(f, "        <DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n");
  for (Index i = 0; i < n; ++i) std::fprintf(f, "          %lld\n", static_cast<long long>(t.id[static_cast<std::size_t>(i)]));
  std::fprintf(f, "        </DataArray>\n");
  std::fprintf(f, "        <DataArray type=\"Int32\" Name=\"type\" format=\"ascii\">\n");
  for (Index i = 0; i < n; ++i) std::fprintf(f, "          %d\n", t.has_type ? t.type[static_cast<std::size_t>(i)] : 0);
  std::fprintf(f, "        </DataArray>\n");
  std::fprintf(f, "      </PointData>\n");
  std::fprintf(f, "      <Points>\n");
  vec3("Points", &t.x);
  std::fprintf(f, "      </Points>\n");
  std::fprintf(f, "      <Verts>\n");
  std::fprintf(f, "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (Index i = 0; i < n; ++i) std::fprintf(f, "          %lld\n", static_cast<long long>(i));
  std::fprintf(f, "        </DataArray>\n");
  std::fprintf(f, "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (Index i = 0; i < n; ++i) std::fprintf(f, "          %lld\n", static_cast<long long>(i + 1));
  std::fprintf(f, "        </DataArray>\n");
  std::fprintf(f, "      </Verts>\n");
  std::fprintf(f, "    </Piece>\n  </PolyData>\n</VTKFile>\n");
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw InvalidArgument("write_particles_vtp: error writing '" + path + "'");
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

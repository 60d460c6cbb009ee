// SPDX-License-Identifier: MIT
/// @file grid_vtk.hpp  Fluid fields as a VTK rectilinear grid (ParaView): U, p, eps_f, Ksl and the
/// solid mask as cell data, in the legacy format (.vtk) or as XML (.vtr, which a .pvd time series
/// can list; ParaView's collection reader takes XML data sets only).
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/fluid/grid.hpp>

#include <fstream>
#include <string>

namespace cfddem::io {

/// Writes @p s (a fluid::Piso or any solver with grid(), cell_velocity(c), pressure(),
/// void_fraction() and exchange_coefficient() const) to @p path. Blocked cells get solid = 1 and
/// zero fields; threshold on solid in ParaView to hide them.
template <class Solver>
void write_grid_vtk(const std::string& path, const Solver& s) {
  const fluid::Grid& g = s.grid();
  std::ofstream o(path);
  if (!o) throw InvalidArgument("write_grid_vtk: cannot open '" + path + "' for writing");
  o.precision(9);
  o << "# vtk DataFile Version 3.0\ncfddem fluid t = " << s.time() << " s\nASCII\nDATASET RECTILINEAR_GRID\n";
  o << "DIMENSIONS " << g.count(0) + 1 << ' ' << g.count(1) + 1 << ' ' << g.count(2) + 1 << '\n';
  const char* names[3] = {"X_COORDINATES", "Y_COORDINATES", "Z_COORDINATES"};
  for (int a = 0; a < 3; ++a) {
    o << names[a] << ' ' << g.count(a) + 1 << " double\n";
    for (Index i = 0; i <= g.count(a); ++i) o << g.origin()[a] + g.cell_size() * double(i) << (i == g.count(a) ? '\n' : ' ');
  }
  const Index n = g.size();
  o << "CELL_DATA " << n << "\nSCALARS solid int 1\nLOOKUP_TABLE default\n";
  for (Index c = 0; c < n; ++c) o << (g.is_fluid(c) ? 0 : 1) << '\n';
  const auto p = s.pressure();
  o << "SCALARS p double 1\nLOOKUP_TABLE default\n";
  for (Index c = 0; c < n; ++c) o << (g.is_fluid(c) ? p[static_cast<std::size_t>(c)] : 0.0) << '\n';
  const auto eps = s.void_fraction();
  o << "SCALARS eps_f double 1\nLOOKUP_TABLE default\n";
  for (Index c = 0; c < n; ++c) o << eps[static_cast<std::size_t>(c)] << '\n';
  const auto ksl = s.exchange_coefficient();
  o << "SCALARS Ksl double 1\nLOOKUP_TABLE default\n";
  for (Index c = 0; c < n; ++c) o << ksl[static_cast<std::size_t>(c)] << '\n';
  o << "VECTORS U double\n";
  for (Index c = 0; c < n; ++c) {
    const Vec3 u = g.is_fluid(c) ? s.cell_velocity(c) : Vec3::Zero();
    o << u.x() << ' ' << u.y() << ' ' << u.z() << '\n';
  }
  if (!o) throw InvalidArgument("write_grid_vtk: writing '" + path + "' failed");
}

/// Writes the same fields as write_grid_vtk as an ASCII XML RectilinearGrid (.vtr) to @p path.
template <class Solver>
void write_grid_vtr(const std::string& path, const Solver& s) {
  const fluid::Grid& g = s.grid();
  std::ofstream o(path);
  if (!o) throw InvalidArgument("write_grid_vtr: cannot open '" + path + "' for writing");
  o.precision(9);
  const Index nx = g.count(0), ny = g.count(1), nz = g.count(2), n = g.size();
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"RectilinearGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <RectilinearGrid WholeExtent=\"0 " << nx << " 0 " << ny << " 0 " << nz << "\">\n"
    << "    <FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
    << s.time() << "</DataArray></FieldData>\n"
    << "    <Piece Extent=\"0 " << nx << " 0 " << ny << " 0 " << nz << "\">\n      <Coordinates>\n";
  for (int a = 0; a < 3; ++a) {
    o << "        <DataArray type=\"Float64\" format=\"ascii\">";
    for (Index i = 0; i <= g.count(a); ++i) o << (i ? " " : "") << g.origin()[a] + g.cell_size() * double(i);
    o << "</DataArray>\n";
  }
  o << "      </Coordinates>\n      <CellData Scalars=\"p\" Vectors=\"U\">\n";
  auto scalars = [&](const char* name, auto&& value) {
    o << "        <DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (Index c = 0; c < n; ++c) o << value(c) << '\n';
    o << "        </DataArray>\n";
  };
  const auto p = s.pressure();
  const auto eps = s.void_fraction();
  const auto ksl = s.exchange_coefficient();
  scalars("solid", [&](Index c) { return g.is_fluid(c) ? 0.0 : 1.0; });
  scalars("p", [&](Index c) { return g.is_fluid(c) ? p[static_cast<std::size_t>(c)] : 0.0; });
  scalars("eps_f", [&](Index c) { return eps[static_cast<std::size_t>(c)]; });
  scalars("Ksl", [&](Index c) { return ksl[static_cast<std::size_t>(c)]; });
  o << "        <DataArray type=\"Float64\" Name=\"U\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (Index c = 0; c < n; ++c) {
    const Vec3 u = g.is_fluid(c) ? s.cell_velocity(c) : Vec3::Zero();
    o << u.x() << ' ' << u.y() << ' ' << u.z() << '\n';
  }
  o << "        </DataArray>\n      </CellData>\n    </Piece>\n  </RectilinearGrid>\n</VTKFile>\n";
  if (!o) throw InvalidArgument("write_grid_vtr: writing '" + path + "' failed");
}

}  // namespace cfddem::io

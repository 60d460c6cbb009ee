// SPDX-License-Identifier: MIT
/// @file grid_vtk.hpp  Fluid fields as a VTK rectilinear grid (ParaView): U, p, eps_f, Ksl and the
/// solid mask as cell data, in the legacy format (.vtk) or as XML (.vtr, ASCII or binary, with any
/// further cell arrays; a .pvd time series can list it, ParaView's collection reader takes XML data
/// sets only). docs/output.md lists the arrays.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/fluid/grid.hpp>
#include <cfddem/io/named_array.hpp>
#include <cfddem/io/vtk_xml.hpp>

#include <fstream>
#include <span>
#include <string>
#include <vector>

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

/// The fluid's cell fields as named arrays, one tuple per cell in the grid's flat order: solid (1
/// in blocked cells), p (the solver's pressure; kinematic, p / rho_f [m^2/s^2], for fluid::Piso and
/// fluid::CollocatedPiso), eps_f [-], Ksl [kg/(m^3 s)], U [m/s] (blocked cells: 0). The same data for
/// the VTK grid and the CSV table (docs/output.md).
template <class Solver>
[[nodiscard]] std::vector<NamedArray> fluid_cell_arrays(const Solver& s) {
  const fluid::Grid& g = s.grid();
  const Index n = g.size();
  const auto p = s.pressure();
  const auto eps = s.void_fraction();
  const auto ksl = s.exchange_coefficient();
  std::vector<NamedArray> a{{"solid", 1, {}}, {"p", 1, {}}, {"eps_f", 1, {}}, {"Ksl", 1, {}}, {"U", 3, {}}};
  for (NamedArray& x : a) x.values.reserve(static_cast<std::size_t>(n * x.components));
  for (Index c = 0; c < n; ++c) {
    const auto k = static_cast<std::size_t>(c);
    const bool fl = g.is_fluid(c);
    a[0].values.push_back(fl ? 0.0 : 1.0);
    a[1].values.push_back(fl ? p[k] : 0.0);
    a[2].values.push_back(eps[k]);
    a[3].values.push_back(ksl[k]);
    const Vec3 u = fl ? s.cell_velocity(c) : Vec3::Zero();
    for (int d = 0; d < 3; ++d) a[4].values.push_back(u[d]);
  }
  return a;
}

/// Writes the fields of fluid_cell_arrays, then each of @p extra (one tuple per cell, e.g. the
/// coupler's U_s and force density, io/coupling_output.hpp), as an XML RectilinearGrid (.vtr) with
/// the time as field data, in encoding @p enc (vtk_xml.hpp). Throws InvalidArgument when the file
/// cannot be written or an extra array has the wrong length.
template <class Solver>
void write_grid_vtr(const std::string& path, const Solver& s, VtkEncoding enc = VtkEncoding::ascii,
                    const std::vector<NamedArray>& extra = {}) {
  const fluid::Grid& g = s.grid();
  const Index n = g.size();
  for (const NamedArray& a : extra)
    if (a.tuples() != n || a.components < 1)
      throw InvalidArgument("write_grid_vtr: array '" + a.name + "' has " + std::to_string(a.tuples()) +
                            " tuples for " + std::to_string(n) + " cells");
  detail::VtkXmlFile f(path, "RectilinearGrid", enc, "write_grid_vtr");
  const std::string ext = "0 " + std::to_string(g.count(0)) + " 0 " + std::to_string(g.count(1)) + " 0 " +
                          std::to_string(g.count(2));
  f.line("  <RectilinearGrid WholeExtent=\"" + ext + "\">");
  f.line("    <FieldData>");
  const double t = static_cast<double>(s.time());
  f.array<double>("TimeValue", 1, std::span<const double>(&t, 1), 6);
  f.line("    </FieldData>");
  f.line("    <Piece Extent=\"" + ext + "\">");
  f.line("      <Coordinates>");
  for (int a = 0; a < 3; ++a) {
    std::vector<double> c(static_cast<std::size_t>(g.count(a) + 1));
    for (Index i = 0; i <= g.count(a); ++i) c[static_cast<std::size_t>(i)] = g.origin()[a] + g.cell_size() * double(i);
    f.array<double>(a == 0 ? "x" : a == 1 ? "y" : "z", 1, c);
  }
  f.line("      </Coordinates>");
  f.line("      <CellData Scalars=\"p\" Vectors=\"U\">");
  for (const NamedArray& a : fluid_cell_arrays(s)) f.array<double>(a.name, a.components, a.values);
  for (const NamedArray& a : extra) f.array<double>(a.name, a.components, a.values);
  f.line("      </CellData>");
  f.line("    </Piece>");
  f.line("  </RectilinearGrid>");
  f.close();
}

}  // namespace cfddem::io

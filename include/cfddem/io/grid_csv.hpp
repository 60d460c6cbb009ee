// SPDX-License-Identifier: MIT
/// @file grid_csv.hpp  The fluid's cell fields as a CSV table for Python users (docs/output.md):
/// one row per cell, `cell,i,j,k,x,y,z` (flat index, cell indices, centre [m]) then the columns of
/// fluid_cell_arrays (solid, p, eps_f, Ksl, U_x, U_y, U_z) and of any extra arrays (the coupler's
/// U_s and force density, io/coupling_output.hpp): the same data as the .vtr frame.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/fluid/grid.hpp>
#include <cfddem/io/grid_vtk.hpp>
#include <cfddem/io/named_array.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace cfddem::io {

/// Writes the table of the file comment to @p path; @p fluid_only skips blocked cells. Values with
/// 17 significant digits. Throws InvalidArgument when the file cannot be written or an extra array
/// has the wrong length.
template <class Solver>
void write_grid_csv(const std::string& path, const Solver& s, const std::vector<NamedArray>& extra = {},
                    bool fluid_only = false) {
  const fluid::Grid& g = s.grid();
  const Index n = g.size();
  std::vector<NamedArray> cols = fluid_cell_arrays(s);
  for (const NamedArray& a : extra) {
    if (a.tuples() != n || a.components < 1)
      throw InvalidArgument("write_grid_csv: array '" + a.name + "' has " + std::to_string(a.tuples()) +
                            " tuples for " + std::to_string(n) + " cells");
    cols.push_back(a);
  }
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw InvalidArgument("write_grid_csv: cannot open '" + path + "' for writing");
  std::fputs("cell,i,j,k,x,y,z", f);
  for (const NamedArray& a : cols)
    for (const std::string& c : a.columns()) std::fprintf(f, ",%s", c.c_str());
  std::fputc('\n', f);
  for (Index k = 0; k < g.count(2); ++k)
    for (Index j = 0; j < g.count(1); ++j)
      for (Index i = 0; i < g.count(0); ++i) {
        const Index c = g.index(i, j, k);
        if (fluid_only && !g.is_fluid(c)) continue;
        const Vec3 x = g.centre(c);
        std::fprintf(f, "%lld,%lld,%lld,%lld,%.16e,%.16e,%.16e", static_cast<long long>(c), static_cast<long long>(i),
                     static_cast<long long>(j), static_cast<long long>(k), x[0], x[1], x[2]);
        for (const NamedArray& a : cols)
          for (int d = 0; d < a.components; ++d)
            std::fprintf(f, ",%.16e", a.values[static_cast<std::size_t>(c * a.components + d)]);
        std::fputc('\n', f);
      }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw InvalidArgument("write_grid_csv: error writing '" + path + "'");
}

}  // namespace cfddem::io

// SPDX-License-Identifier: MIT
/// @file slice_csv.hpp  Centre-plane slice of a fluid solution as CSV, and a point-by-point
/// comparison with an OpenFOAM anchor's centre-plane sample CSV.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/fluid/grid.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cfddem::io {

/// Writes the velocity interpolated on the plane x[axis] = coord at the cell-centre positions of
/// the other two axes (fluid cells only): columns a1, a2 [m], Ux, Uy, Uz [m/s], |U|/u_ref, p.
template <class Solver>
void write_centre_plane_csv(const std::string& path, const Solver& s, int axis, double coord, double u_ref) {
  const fluid::Grid& g = s.grid();
  std::ofstream o(path);
  if (!o) throw InvalidArgument("write_centre_plane_csv: cannot open '" + path + "' for writing");
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  const char* ax = "xyz";
  o << ax[a1] << ',' << ax[a2] << ",Ux,Uy,Uz,magU_over_uref,p\n";
  o.precision(9);
  const Index layer = std::clamp<Index>(static_cast<Index>((coord - g.origin()[axis]) / g.cell_size()), 0, g.count(axis) - 1);
  for (Index j = 0; j < g.count(a2); ++j)
    for (Index i = 0; i < g.count(a1); ++i) {
      std::array<Index, 3> ix{};
      ix[static_cast<std::size_t>(axis)] = layer;
      ix[static_cast<std::size_t>(a1)] = i;
      ix[static_cast<std::size_t>(a2)] = j;
      const Index c = g.index(ix[0], ix[1], ix[2]);
      if (!g.is_fluid(c)) continue;
      Vec3 x = g.centre(c);
      x[axis] = coord;
      const Vec3 u = s.velocity_at(x);
      o << x[a1] << ',' << x[a2] << ',' << u.x() << ',' << u.y() << ',' << u.z() << ',' << u.norm() / u_ref << ','
        << s.pressure()[static_cast<std::size_t>(c)] << '\n';
    }
}

struct CsvComparison {
  long points = 0;
  double max_diff = 0.0;   ///< largest | |U|/U_avg (ours) - magU_over_Uavg (anchor) |
  double mean_diff = 0.0;  ///< mean of the same
  Vec3 max_at = Vec3::Zero();  ///< anchor coordinates (Dh units) of the largest difference
};

/// Reads an anchor CSV (columns line,x_Dh,y_Dh,z_Dh,...,magU_over_Uavg,p; '#' comments), maps its
/// points by x = offset + dh * (x_Dh, y_Dh, z_Dh) and compares |U|/u_avg at each point.
template <class Solver>
[[nodiscard]] CsvComparison compare_anchor_csv(const std::string& path, const Solver& s, double u_avg, double dh,
                                               const Vec3& offset) {
  std::ifstream in(path);
  if (!in) throw InvalidArgument("compare_anchor_csv: cannot open '" + path + "'");
  std::string line;
  CsvComparison r;
  double sum = 0.0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("line", 0) == 0) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (f.size() < 10) continue;
    const Vec3 x = offset + dh * Vec3(std::stod(f[1]), std::stod(f[2]), std::stod(f[3]));
    const double ref = std::stod(f[8]);
    const double d = std::abs(s.velocity_at(x).norm() / u_avg - ref);
    if (d > r.max_diff) {
      r.max_diff = d;
      r.max_at = Vec3(std::stod(f[1]), std::stod(f[2]), std::stod(f[3]));
    }
    sum += d;
    ++r.points;
  }
  if (r.points > 0) r.mean_diff = sum / double(r.points);
  return r;
}

}  // namespace cfddem::io

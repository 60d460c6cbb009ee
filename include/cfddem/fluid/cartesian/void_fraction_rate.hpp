// SPDX-License-Identifier: MIT
/// @file void_fraction_rate.hpp  The particle-flux form of the d eps_f/dt source of the fluids' continuity equation,
///   d eps_f/dt + div(eps_f U) = 0,
/// three ways (docs/fluid.md "The void-fraction rate"; CFDEMcoupling's useDDTvoidfraction b / a / off,
/// docs/reference.md):
///   finite_difference  (eps^{n+1} - eps^n) / dt, the void fraction's own change over the step
///   particle_flux      div((1 - eps_f) U_s), from the solid phase's continuity d(1 - eps)/dt +
///                      div((1 - eps) U_s) = 0 with the cell-averaged particle velocity U_s
///   none               0 (CFDEMcoupling's default): the fluid does not see the volume the particles displace
/// The first two agree for a smooth void fraction. The particle-to-cell map is not smooth in time (a
/// bead's volume, or a divided sub-volume, moves to the next cell in one step), so the finite
/// difference carries spikes of size (jump) / dt; the pressure that answers them grows as 1 / dt^2
/// and, fed back to the beads through the pressure-gradient force, drove the duct-cavity bed
/// unstable at coupling intervals of a few DEM steps (docs/stability.md, the stability map).
/// particle_flux follows the beads' velocities, which are smooth in time.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/fluid/grid.hpp>
#include <cfddem/fluid/void_fraction_rate.hpp>
#include <cfddem/geometry/scene.hpp>

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace cfddem::fluid {

/// The domain faces particles leave through (the outlets), in the order of geometry::Scene::faces.
[[nodiscard]] inline std::array<bool, 6> outlet_faces(const geometry::Scene& s) noexcept {
  std::array<bool, 6> o{};
  for (std::size_t f = 0; f < 6; ++f) o[f] = s.faces[f] == geometry::FaceKind::outlet;
  return o;
}

/// V_c d eps_f/dt = sum over the faces of cell c of ((1 - eps) U_s)_f . S_f (outward) into @p out
/// (size: all cells, flat index i + nx (j + ny k); 0 in blocked cells) [m^3/s]. Face values are the
/// mean of the two cells; a face to a blocked cell, and a domain face that is a wall or an inlet (a
/// contact wall for the particles, geometry::FaceKind), carries no particle flux; at a domain face
/// in @p open (an outlet: particles cross it and are deleted) the cell's own (1 - eps) U_s . n leaves.
/// Without open faces the rate sums to 0 over the cells: the fluid volume is conserved.
inline void particle_flux_rate(const CellGridView& g, std::span<const double> eps, const Vec3Field& us,
                               const std::array<bool, 6>& open, std::vector<double>& out) {
  const Index nx = g.counts[0], ny = g.counts[1], nz = g.counts[2];
  const double area = g.cell_size * g.cell_size;
  out.assign(static_cast<std::size_t>(g.size()), 0.0);
  auto solid_flux = [&](Index c, int d) { return (1.0 - eps[static_cast<std::size_t>(c)]) * us(d, c); };
  for (Index k = 0; k < nz; ++k)
    for (Index j = 0; j < ny; ++j)
      for (Index i = 0; i < nx; ++i) {
        const Index c = g.index(i, j, k);
        if (!g.fluid[static_cast<std::size_t>(c)]) continue;
        const Index up[3] = {i + 1 < nx ? g.index(i + 1, j, k) : -1, j + 1 < ny ? g.index(i, j + 1, k) : -1,
                             k + 1 < nz ? g.index(i, j, k + 1) : -1};
        const Index at[3] = {i, j, k}, last[3] = {nx - 1, ny - 1, nz - 1};
        for (int d = 0; d < 3; ++d) {  // open domain faces: 0 = -x, 1 = +x, ... (geometry/scene.hpp)
          if (at[d] == 0 && open[static_cast<std::size_t>(2 * d)])
            out[static_cast<std::size_t>(c)] -= solid_flux(c, d) * area;
          if (at[d] == last[d] && open[static_cast<std::size_t>(2 * d + 1)])
            out[static_cast<std::size_t>(c)] += solid_flux(c, d) * area;
        }
        for (int d = 0; d < 3; ++d) {
          const Index n = up[d];
          if (n < 0 || !g.fluid[static_cast<std::size_t>(n)]) continue;
          const double f = 0.5 * (solid_flux(c, d) + solid_flux(n, d)) * area;  // through the face, along +d
          out[static_cast<std::size_t>(c)] += f;
          out[static_cast<std::size_t>(n)] -= f;
        }
      }
}

}  // namespace cfddem::fluid

// SPDX-License-Identifier: MIT
/// @file start_checks.hpp  What Coupler::initialize() refuses because the parts would not start
/// together: clocks that differ, a fluid grid that does not cover the DEM domain, particles in no
/// fluid cell. Each leaves particles silently uncoupled or the two solvers at different times (the
/// coupler advances both by the same T_c from one start), visible only in balance() otherwise.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/fluid/concepts.hpp>  // CellGridView, the grid as the FluidSolver concept shows it
#include <cfddem/geometry/box.hpp>

#include <cmath>
#include <cstdint>
#include <span>
#include <string>

namespace cfddem::coupling {

namespace detail {
inline std::string format_point(const Vec3& x) { return cfddem::detail::format_vec(x) + " m"; }
inline std::string format_box(const geometry::Box& b) { return "[" + format_point(b.lo) + ", " + format_point(b.hi) + "]"; }
}  // namespace detail

/// The region the fluid grid covers: [origin, origin + counts h] [m].
[[nodiscard]] inline geometry::Box fluid_extent(const fluid::CellGridView& c) {
  const Vec3 n(static_cast<double>(c.counts[0]), static_cast<double>(c.counts[1]), static_cast<double>(c.counts[2]));
  return geometry::Box{c.origin, c.origin + c.cell_size * n};
}

/// Throws InvalidArgument when the DEM's clock @p t_dem and the fluid's @p t_fluid differ by more
/// than 1e-6 of the DEM step @p dt_dem (round-off of summed steps stays far below that).
inline void check_start_clocks(double t_fluid, double t_dem, double dt_dem) {
  if (std::abs(t_dem - t_fluid) <= 1e-6 * dt_dem) return;
  const double lead = t_dem - t_fluid;
  throw InvalidArgument("Coupler::initialize: the DEM's time t = " + cfddem::detail::format_value(t_dem) +
                        " s differs from the fluid's t = " + cfddem::detail::format_value(t_fluid) + " s (the DEM is " +
                        cfddem::detail::format_value(std::abs(lead)) + " s " + (lead > 0.0 ? "ahead" : "behind") +
                        "); the coupler advances both by the same coupling step from one start, so they must "
                        "start at the same time: couple a fresh engine that holds the prepared particles "
                        "(add_particles from the one used for filling, as examples/duct_cavity does) and a fluid "
                        "at the same time");
}

/// Throws InvalidArgument when the DEM domain @p dem reaches outside the fluid grid (beyond a
/// millionth of a cell), naming both extents.
inline void check_fluid_covers_dem_domain(const geometry::Box& dem, const fluid::CellGridView& c) {
  const geometry::Box f = fluid_extent(c);
  const double tol = 1e-6 * c.cell_size;
  bool covered = true;
  for (int a = 0; a < 3; ++a) covered = covered && dem.lo[a] >= f.lo[a] - tol && dem.hi[a] <= f.hi[a] + tol;
  if (covered) return;
  throw InvalidArgument("Coupler::initialize: the DEM domain " + detail::format_box(dem) +
                        " reaches outside the fluid grid " + detail::format_box(f) +
                        "; particles there would be uncoupled (no drag, no buoyancy, no void fraction): build "
                        "the fluid over a domain that contains the DEM's (the same geometry::Scene for both)");
}

/// Throws InvalidArgument when particles lie in no fluid cell (outside the grid or in a blocked
/// cell) at the start: how many, and the first one's id and position. @p coupled(p) tells whether
/// particle p has a cell (the void-fraction stencils of the first coupling).
template <class Coupled>
void check_particles_coupled(Index count, const Coupled& coupled, std::span<const std::int64_t> ids, const Vec3Field& x,
                             const fluid::CellGridView& c) {
  Index n_out = 0, first = -1;
  for (Index p = 0; p < count; ++p)
    if (!coupled(p)) {
      if (first < 0) first = p;
      ++n_out;
    }
  if (n_out == 0) return;
  throw InvalidArgument("Coupler::initialize: " + std::to_string(n_out) + " of " + std::to_string(count) +
                        " particles lie in no fluid cell of the grid " + detail::format_box(fluid_extent(c)) +
                        " (outside it or in a blocked cell), the first is id " +
                        std::to_string(ids[static_cast<std::size_t>(first)]) + " at " +
                        detail::format_point(x.col(first)) +
                        "; they would stay uncoupled: remove them or extend the fluid domain");
}

}  // namespace cfddem::coupling

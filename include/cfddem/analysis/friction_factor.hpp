// SPDX-License-Identifier: MIT
/// @file friction_factor.hpp  Pressure drop between planes, wall shear and the Darcy friction factor.
///
/// Works on any solver exposing grid() (fluid::Grid) and pressure() (kinematic p per cell); the
/// wall shear needs the staggered face velocities of fluid::Piso.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/fluid/grid.hpp>

#include <cmath>
#include <span>
#include <vector>

namespace cfddem::analysis {

/// Area-averaged kinematic pressure [m^2/s^2] over the fluid cells of the plane x[axis] = coord.
/// Between two cell-centre layers the layer means are interpolated linearly; within half a cell of
/// a domain face they are extrapolated linearly from the two nearest layers, except at an outlet
/// face, where the boundary value p = 0 is returned.
template <class Solver>
[[nodiscard]] double mean_pressure_on_plane(const Solver& s, int axis, double coord) {
  const fluid::Grid& g = s.grid();
  require_in_range("mean_pressure_on_plane", "axis", axis, "", 0, Bound::closed, 2, Bound::closed);
  const double h = g.cell_size();
  const Index n = g.count(axis);
  const double lo = g.origin()[axis], hi = lo + h * double(n);
  require_in_range("mean_pressure_on_plane", "coord", coord, "m", lo, Bound::closed, hi, Bound::closed,
                   "the plane must cut the domain");
  const auto& faces = g.scene().faces;
  if (std::abs(coord - hi) < 1e-9 * h && faces[static_cast<std::size_t>(2 * axis + 1)] == geometry::FaceKind::outlet) return 0.0;
  if (std::abs(coord - lo) < 1e-9 * h && faces[static_cast<std::size_t>(2 * axis)] == geometry::FaceKind::outlet) return 0.0;
  const auto p = s.pressure();
  auto layer_mean = [&](Index layer) {
    double sum = 0.0;
    Index cnt = 0;
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (Index j = 0; j < g.count(a2); ++j)
      for (Index i = 0; i < g.count(a1); ++i) {
        std::array<Index, 3> ix{};
        ix[static_cast<std::size_t>(axis)] = layer;
        ix[static_cast<std::size_t>(a1)] = i;
        ix[static_cast<std::size_t>(a2)] = j;
        const Index c = g.index(ix[0], ix[1], ix[2]);
        if (g.is_fluid(c)) {
          sum += p[static_cast<std::size_t>(c)];
          ++cnt;
        }
      }
    require(cnt > 0, "mean_pressure_on_plane", "the plane has no fluid cell");
    return sum / double(cnt);
  };
  const double s_c = (coord - lo) / h - 0.5;  // in layer-centre units
  Index k0 = static_cast<Index>(std::floor(s_c));
  k0 = std::max<Index>(0, std::min<Index>(k0, n - 2));
  const double t = s_c - double(k0);
  const double a = layer_mean(k0), b = layer_mean(k0 + 1);
  return a + t * (b - a);
}

/// Pressure drop p(plane at c1) - p(plane at c2) along @p axis [m^2/s^2] (kinematic).
template <class Solver>
[[nodiscard]] double pressure_drop(const Solver& s, int axis, double c1, double c2) {
  return mean_pressure_on_plane(s, axis, c1) - mean_pressure_on_plane(s, axis, c2);
}

/// Darcy friction factor f = 2 dp D_h / (L U^2) from a kinematic pressure drop dp over length L.
[[nodiscard]] inline double friction_factor(double dp, double dh, double length, double u_mean) {
  require_positive("friction_factor", "dh", dh, "m");
  require_positive("friction_factor", "length", length, "m");
  require_positive("friction_factor", "u_mean", u_mean, "m/s");
  return 2.0 * dp * dh / (length * u_mean * u_mean);
}

/// Fully developed laminar square-duct f Re (docs/reference.md 12: 2 / 0.0351443).
inline constexpr double square_duct_f_re = 56.9083;

/// Mean kinematic wall shear [m^2/s^2] of the streamwise component @p axis on the walls parallel
/// to it, over the streamwise range [c1, c2]: nu du/dn with the quadratic one-sided gradient
/// (3 u_P - u_PP / 3) / h through the wall value 0 (u_P half a cell, u_PP 1.5 cells off the wall).
template <class Solver>
[[nodiscard]] double mean_wall_shear(const Solver& s, int axis, double c1, double c2) {
  const fluid::Grid& g = s.grid();
  const double h = g.cell_size(), nu = s.viscosity();
  const auto u = s.face_velocity(axis);
  const auto fd = s.face_counts(axis);
  auto fidx = [&](const std::array<Index, 3>& ix) { return ix[0] + fd[0] * (ix[1] + fd[1] * ix[2]); };
  auto interior = [&](const std::array<Index, 3>& ix) {
    for (int a = 0; a < 3; ++a)
      if (ix[static_cast<std::size_t>(a)] < 0 || ix[static_cast<std::size_t>(a)] >= fd[static_cast<std::size_t>(a)]) return false;
    return s.face_is_interior(axis, fidx(ix));
  };
  double sum = 0.0;
  Index cnt = 0;
  for (Index k = 0; k < fd[2]; ++k)
    for (Index j = 0; j < fd[1]; ++j)
      for (Index i = 0; i < fd[0]; ++i) {
        const std::array<Index, 3> ix{i, j, k};
        if (!interior(ix)) continue;
        const double z = s.face_centre(axis, fidx(ix))[axis];
        if (z < c1 || z > c2) continue;
        for (int a = 0; a < 3; ++a) {
          if (a == axis) continue;
          for (int side = -1; side <= 1; side += 2) {
            std::array<Index, 3> nb = ix, op = ix;
            nb[static_cast<std::size_t>(a)] += side;
            op[static_cast<std::size_t>(a)] -= side;
            // a wall lies beyond this node when the neighbour face has no fluid cell at all
            std::array<Index, 3> c_lo = nb, c_hi = nb;
            c_lo[static_cast<std::size_t>(axis)] -= 1;
            if (g.is_fluid(c_lo[0], c_lo[1], c_lo[2]) || g.is_fluid(c_hi[0], c_hi[1], c_hi[2])) continue;
            const double up = u[static_cast<std::size_t>(fidx(ix))];
            const double upp = interior(op) ? u[static_cast<std::size_t>(fidx(op))] : 0.0;
            const double grad = interior(op) ? (3.0 * up - upp / 3.0) / h : 2.0 * up / h;
            sum += nu * grad;
            ++cnt;
          }
        }
      }
  require(cnt > 0, "mean_wall_shear", "no wall-adjacent face in the range");
  return sum / double(cnt);
}

}  // namespace cfddem::analysis

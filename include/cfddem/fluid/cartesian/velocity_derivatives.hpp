// SPDX-License-Identifier: MIT
/// @file velocity_derivatives.hpp  The derived fields of the cell-centred velocity that the point
/// queries of both Cartesian solvers read: vorticity, material acceleration DU/Dt and the Laplacian
/// (docs/fluid.md, the query bullets; the limited vorticity: "Cell-limited gradients"). Central
/// differences over the padded field (its ghost layer holds the boundary values: mirrored at walls,
/// the inlet value behind inlet faces); one cell at a time, so each solver keeps its own loop and
/// OpenMP schedule.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/fluid/cartesian/cell_gradient.hpp>
#include <cfddem/fluid/cartesian/padded_field.hpp>
#include <cfddem/fluid/concepts.hpp>
#include <cfddem/fluid/grid.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <limits>

namespace cfddem::fluid {

/// The fields of cell (i, j, k) = @p a at padded index @p pc: with g(i, j) = dU_i/dx_j by central
/// differences of @p uc, vorticity = curl U, DU/Dt = g U + (U - U_old)/dt (the convective part only
/// when dt = 0) and lap U by the 7-point stencil; each written only when @p which asks for it.
/// With @p limiter = cell_limited the vorticity is that of g limited by cell_limited_velocity_gradient
/// (coefficient @p k), whose side values are the neighbour's U across a face to a fluid cell and the
/// face value (U_P + U_ghost) / 2 across a boundary: the face value the central difference itself
/// uses (0 at walls, the inlet value at inlets, U_P at outlets). DU/Dt and lap U stay unlimited.
inline void velocity_derivatives_at(const Grid& grid, const std::array<Index, 3>& a, Index pc, const Vec3Field& uc,
                                    const Vec3& u_old, double dt, const DerivedQueries& which, GradientLimiter limiter,
                                    double k, Vec3Field& vort, Vec3Field& dudt, Vec3Field& lapu) {
  const double h = grid.cell_size();
  Eigen::Matrix3d g;  // g(i, j) = d U_i / d x_j
  Vec3 lap = Vec3::Zero();
  std::array<Vec3, 6> side{};  // the limiter's side values, in side order
  for (int j = 0; j < 3; ++j) {
    std::array<Index, 3> lo = a, hi = a;
    lo[static_cast<std::size_t>(j)] -= 1;
    hi[static_cast<std::size_t>(j)] += 1;
    const Vec3 uh = uc.col(padded_index(grid, hi[0], hi[1], hi[2])), ul = uc.col(padded_index(grid, lo[0], lo[1], lo[2]));
    g.col(j) = (uh - ul) / (2.0 * h);
    if (which.laplacian) lap += (uh - 2.0 * Vec3(uc.col(pc)) + ul) / (h * h);
    if (limiter == GradientLimiter::none) continue;
    const auto sj = static_cast<std::size_t>(2 * j);
    side[sj] = grid.is_fluid(lo[0], lo[1], lo[2]) ? ul : Vec3(0.5 * (Vec3(uc.col(pc)) + ul));
    side[sj + 1] = grid.is_fluid(hi[0], hi[1], hi[2]) ? uh : Vec3(0.5 * (Vec3(uc.col(pc)) + uh));
  }
  if (which.laplacian) lapu.col(pc) = lap;
  if (which.vorticity) {
    const Eigen::Matrix3d gv = limiter == GradientLimiter::none ? g : cell_limited_velocity_gradient(g, uc.col(pc), side, h, k);
    vort.col(pc) = Vec3(gv(2, 1) - gv(1, 2), gv(0, 2) - gv(2, 0), gv(1, 0) - gv(0, 1));
  }
  if (which.acceleration) {
    const Vec3 u = uc.col(pc);
    Vec3 acc = g * u;
    if (dt > 0.0) acc += (u - u_old) / dt;
    dudt.col(pc) = acc;
  }
}

/// Marks the fields @p which does not keep as NaN (a query of them then says so instead of returning
/// a stale value).
inline void poison_unused(const DerivedQueries& which, Vec3Field& vort, Vec3Field& dudt, Vec3Field& lapu) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (!which.vorticity) vort.setConstant(nan);
  if (!which.acceleration) dudt.setConstant(nan);
  if (!which.laplacian) lapu.setConstant(nan);
}

}  // namespace cfddem::fluid

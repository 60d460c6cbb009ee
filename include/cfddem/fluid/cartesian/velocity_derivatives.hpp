// SPDX-License-Identifier: MIT
/// @file velocity_derivatives.hpp  The derived fields of the cell-centred velocity that the point
/// queries of both Cartesian solvers read: vorticity, material acceleration DU/Dt and the Laplacian
/// (docs/fluid.md, the query bullets). Central differences over the padded field (its ghost layer holds
/// the boundary values: mirrored at walls, the inlet value behind inlet faces); one cell at a time,
/// so each solver keeps its own loop and OpenMP schedule.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/fluid/concepts.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <limits>

namespace cfddem::fluid {

/// The fields of cell (i, j, k) = @p a at padded index @p pc: with g(i, j) = dU_i/dx_j by central
/// differences of @p uc, vorticity = curl U, DU/Dt = g U + (U - U_old)/dt (the convective part only
/// when dt = 0) and lap U by the 7-point stencil; each written only when @p which asks for it.
/// @p pad maps (i, j, k) to the padded index.
template <class Pad>
inline void velocity_derivatives_at(const std::array<Index, 3>& a, Index pc, const Vec3Field& uc, const Vec3& u_old,
                                    double h, double dt, const DerivedQueries& which, const Pad& pad, Vec3Field& vort,
                                    Vec3Field& dudt, Vec3Field& lapu) {
  Eigen::Matrix3d g;  // g(i, j) = d U_i / d x_j
  Vec3 lap = Vec3::Zero();
  for (int j = 0; j < 3; ++j) {
    std::array<Index, 3> lo = a, hi = a;
    lo[static_cast<std::size_t>(j)] -= 1;
    hi[static_cast<std::size_t>(j)] += 1;
    const Vec3 uh = uc.col(pad(hi[0], hi[1], hi[2])), ul = uc.col(pad(lo[0], lo[1], lo[2]));
    g.col(j) = (uh - ul) / (2.0 * h);
    if (which.laplacian) lap += (uh - 2.0 * Vec3(uc.col(pc)) + ul) / (h * h);
  }
  if (which.laplacian) lapu.col(pc) = lap;
  if (which.vorticity) vort.col(pc) = Vec3(g(2, 1) - g(1, 2), g(0, 2) - g(2, 0), g(1, 0) - g(0, 1));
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

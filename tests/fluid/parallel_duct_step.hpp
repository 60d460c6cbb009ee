// SPDX-License-Identifier: MIT
/// @file parallel_duct_step.hpp  Test helper: one step of parallel flow in a straight duct, for the
/// convection tests (a scheme without a spurious term leaves parallel flow as upwind does).
#pragma once

#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/geometry/duct_cavity.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace cfddem::test {

/// The inlet profile w(x, y) of @p in copied onto every w face of a straight duct (side @p dh, 2 Dh
/// long, 8 cells per Dh: p.cell_size = dh / 8), then one step of 2 dx / @p u for each of the two
/// schemes; returns the largest difference of their w faces [m/s].
inline double parallel_duct_step_difference(fluid::Piso::Params p, const fluid::Inlet& in, double dh, double u,
                                            fluid::Convection a, fluid::Convection b) {
  std::vector<std::vector<double>> w;
  for (auto conv : {a, b}) {
    p.convection = conv;
    fluid::Piso s(geometry::straight_duct(dh, 2.0), in, p);
    const auto w_in = s.face_velocity(2);
    std::vector<double> prof(w_in.begin(), w_in.begin() + 64);
    s.set_velocity([&](const Vec3& x) {
      const auto i = static_cast<std::size_t>((x.x() + 0.01) / p.cell_size);
      const auto j = static_cast<std::size_t>(x.y() / p.cell_size);
      return Vec3(0.0, 0.0, prof[i + 8 * j]);
    });
    s.step(2.0 * p.cell_size / u);
    w.emplace_back(s.face_velocity(2).begin(), s.face_velocity(2).end());
  }
  double dmax = 0.0;
  for (std::size_t i = 0; i < w[0].size(); ++i) dmax = std::max(dmax, std::abs(w[0][i] - w[1][i]));
  return dmax;
}

}  // namespace cfddem::test

// SPDX-License-Identifier: MIT
// Shared set-up of the DEM-core tests: the LIGGGHTS anchor's glass spheres (r = 0.7 mm, rho = 2500,
// nu = 0.23, Y chosen so that Y*pp = 3.3e8 Pa) and a wall material, plus small helpers.
#pragma once

#include <cfddem/dem.hpp>

#include <cmath>

namespace dem_test {
using namespace cfddem;
using namespace cfddem::dem;

inline constexpr double r = 7e-4;
inline const double y_glass = youngs_modulus_for_self_effective(3.3e8, 0.23);  // 6.25086e8 Pa
inline const Material glass{2500.0, y_glass, 0.23};
inline const Material wall_mat{2500.0, y_glass, 0.37};  // the anchor's wall: same Y, nu 0.37
inline const double mass = 2500.0 * 4.0 / 3.0 * pi * r * r * r;  // 3.59189e-6 kg

/// A closed box [-h, h]^3 of walls.
inline geometry::Scene box_scene(double h = 0.01) {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3(-h, -h, -h), Vec3(h, h, h)};
  return s;
}

/// Two types: 0 = glass, 1 = wall; every pair gets @p in.
inline MaterialTable table(const Interaction& in) { return MaterialTable({glass, wall_mat}, in); }

inline EngineParams params(double dt, double v_impact = 0.26) {
  EngineParams p;
  p.dt = dt;
  p.gravity.setZero();
  p.skin = 1e-4;
  p.expected_impact_speed = v_impact;
  p.max_dt_fraction = 1.0;
  p.wall_type = 1;
  p.reorder_every = 0;
  return p;
}
}  // namespace dem_test

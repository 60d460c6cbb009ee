// SPDX-License-Identifier: MIT
/// @file pair_table.hpp  What a DEM engine derives from its material table and settings once, at
/// construction: the contact law's constants for every pair of material types, and the radii of the
/// construction-time time-step check (EngineParams::reference_radius).
#pragma once

#include <cfddem/dem/contact/hertz_mindlin.hpp>
#include <cfddem/dem/engine_params.hpp>
#include <cfddem/dem/material_table.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

namespace cfddem::dem {

/// The constants of @p law for every pair of types (a, b) of @p m, row-major: entry a * n + b.
template <class Contact>
[[nodiscard]] std::vector<contact::PairCoefficients> pair_coefficient_table(const Contact& law, const MaterialTable& m) {
  const int nt = m.type_count();
  std::vector<contact::PairCoefficients> c(static_cast<std::size_t>(nt * nt));
  for (int a = 0; a < nt; ++a)
    for (int b = 0; b < nt; ++b)
      c[static_cast<std::size_t>(a * nt + b)] = law.coefficients(m.material(a), m.material(b), m.interaction(a, b));
  return c;
}

/// The smallest radius per type to check the step against at construction: p.reference_radius for
/// every type but the walls' (unless the walls' is the only one), infinity for the walls.
[[nodiscard]] inline std::vector<double> reference_radii(const EngineParams& p, int type_count) {
  std::vector<double> r(static_cast<std::size_t>(type_count), INFINITY);
  for (int a = 0; a < type_count; ++a)
    if (a != p.wall_type || type_count == 1) r[static_cast<std::size_t>(a)] = p.reference_radius;
  return r;
}

}  // namespace cfddem::dem

// SPDX-License-Identifier: MIT
/// @file duct_cavity.hpp  The duct-cavity scene (shared/scenes/duct-cavity.md) and a straight duct.
///
/// Axes: x across the duct, y up (gravity -y), z downstream. Origin at the channel floor, centre of
/// the width, upstream cavity edge. All lengths in multiples of the hydraulic diameter Dh.
#pragma once

#include <cfddem/core/validate.hpp>
#include <cfddem/geometry/scene.hpp>

namespace cfddem::geometry {

struct DuctCavityParams {
  double dh = 0.02;             ///< hydraulic diameter = duct side [m]
  double inlet_length = 1.5;    ///< L0 [Dh]: inlet channel before the cavity
  double cavity_length = 4.0;   ///< [Dh]
  double cavity_depth = 0.5;    ///< H1 [Dh]
  double block_start = 1.5;     ///< z of the block's upstream face from the cavity edge [Dh]
  double block_length = 1.0;    ///< L2 [Dh]
  double outlet_length = 3.0;   ///< L4 [Dh]: outlet channel after the cavity

  void validate() const {
    constexpr std::string_view o = "DuctCavityParams";
    require_positive(o, "dh", dh, "m");
    require_positive(o, "inlet_length", inlet_length, "Dh");
    require_positive(o, "cavity_length", cavity_length, "Dh");
    require_positive(o, "cavity_depth", cavity_depth, "Dh");
    require_non_negative(o, "block_length", block_length, "Dh");
    require_positive(o, "outlet_length", outlet_length, "Dh");
    require_in_range(o, "block_start", block_start, "Dh", 0.0, Bound::closed, cavity_length - block_length,
                     Bound::closed, "the block must hang over the cavity");
  }
};

/// The duct-cavity scene: inlet face -z, outlet face +z, all other faces walls; solids are the floor
/// beside the cavity (upstream and downstream) and the block hanging from the ceiling.
[[nodiscard]] inline Scene duct_cavity(const DuctCavityParams& p = {}) {
  p.validate();
  const double d = p.dh;
  const double z_in = -p.inlet_length * d, z_cav_end = p.cavity_length * d;
  const double z_out = z_cav_end + p.outlet_length * d, y_bot = -p.cavity_depth * d;
  Scene s;
  s.domain = Box{Vec3(-0.5 * d, y_bot, z_in), Vec3(0.5 * d, d, z_out)};
  s.faces[4] = FaceKind::inlet;
  s.faces[5] = FaceKind::outlet;
  s.solids.push_back(Box{Vec3(-0.5 * d, y_bot, z_in), Vec3(0.5 * d, 0.0, 0.0)});          // floor, upstream
  s.solids.push_back(Box{Vec3(-0.5 * d, y_bot, z_cav_end), Vec3(0.5 * d, 0.0, z_out)});   // floor, downstream
  if (p.block_length > 0.0)
    s.solids.push_back(Box{Vec3(-0.5 * d, 0.0, p.block_start * d),
                           Vec3(0.5 * d, d, (p.block_start + p.block_length) * d)});     // block
  s.validate();
  return s;
}

/// A straight square duct of side @p dh [m] and length @p length_dh [Dh], inlet at z = 0.
[[nodiscard]] inline Scene straight_duct(double dh = 0.02, double length_dh = 8.5) {
  require_positive("straight_duct", "dh", dh, "m");
  require_positive("straight_duct", "length_dh", length_dh, "Dh");
  Scene s;
  s.domain = Box{Vec3(-0.5 * dh, 0.0, 0.0), Vec3(0.5 * dh, dh, length_dh * dh)};
  s.faces[4] = FaceKind::inlet;
  s.faces[5] = FaceKind::outlet;
  return s;
}

}  // namespace cfddem::geometry

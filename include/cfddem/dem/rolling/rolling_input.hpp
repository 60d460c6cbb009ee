// SPDX-License-Identifier: MIT
/// @file rolling_input.hpp  What a rolling-resistance policy receives for one touching contact.
#pragma once

#include <cfddem/dem/contact/v3.hpp>

namespace cfddem::dem::rolling {

/// Inputs of a rolling-resistance torque (docs/dem.md, "Rolling resistance"). Body j is a particle or a wall.
struct RollingInput {
  V3 n;              ///< unit normal from j to i
  V3 omega_rel;      ///< omega_i - omega_j (omega_i for a wall) [rad/s]
  double k_n;        ///< normal stiffness (4/3) Y* sqrt(R* delta) [N/m]
  double delta;      ///< overlap [m]
  double f_n;        ///< normal force incl. damping [N]
  double r_eff;      ///< R* (r_i for a wall) [m]; the CDT lever
  double r_i;        ///< radius of i [m]
  double c_i;        ///< contact radius r_i - delta / 2 [m] (EPSD scales a wall spin by c_i / (r_i - delta))
  double mr2_i;      ///< m_i r_i^2 [kg m^2]
  double mr2_j;      ///< m_j r_j^2 [kg m^2] (unused for a wall)
  double mu_r;       ///< rolling friction [-]
  double eta_r;      ///< rolling viscous damping [-]
  double dt;         ///< time step [s]
};

/// History of policies that keep none (costs no storage under [[no_unique_address]]).
struct NoHistory {};

}  // namespace cfddem::dem::rolling

// SPDX-License-Identifier: MIT
/// @file engine_params.hpp  dem::EngineParams: the settings of dem::Engine (SI).
#pragma once

#include <cfddem/core/gravity.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/sleep.hpp>

#include <cmath>
#include <string_view>

namespace cfddem::dem {

/// Engine settings (SI).
struct EngineParams {
  double dt = 1e-6;                    ///< DEM time step [s]
  /// Gravitational acceleration [m/s^2]; the coupler refuses a fluid or force model that uses another.
  Vec3 gravity = default_gravity();
  double skin = 1e-4;                  ///< Verlet skin [m], > 0 (0.5 to 1 radius is typical)
  double expected_impact_speed = 1.0;  ///< relative impact speed for the Hertz, collision and damping limits [m/s]
  /// Refuse dt above this fraction of the smallest limit. 0.6 admits the duct-cavity study's
  /// dt = 4.3e-6 s (0.57 of the Rayleigh time) with the default law; 0.2 is the usual conservative
  /// rule. Below 1 it is also the margin for what the damping limit does not cover (docs/dem.md).
  double max_dt_fraction = 0.6;
  int wall_type = 0;                   ///< material type of the scene's walls
  /// Least steps between cell-order sorts of the particles (0 = never). The sort is done only where
  /// the lists are rebuilt anyway: at the first build (so an insertion-order bed starts in cell order)
  /// and at the first rebuild at least this many steps after the last sort.
  int reorder_every = 1000;
  /// Radius [m] for a time-step check of every particle type at construction (0 = check only when
  /// particles are added; the check is always repeated for each new smallest radius).
  double reference_radius = 0.0;
  /// OpenMP threads used = min(omp_get_max_threads(), max(1, particles / particles_per_thread)):
  /// below a few thousand particles a step is too short to pay for the barriers (and on a loaded
  /// machine every barrier can wait a scheduler time slice).
  int particles_per_thread = 2000;
  /// Evaluate the particle-pair contacts four at a time in AVX2 lanes (contact/pair_lanes.hpp) when
  /// the CPU has AVX2 and the laws allow it (HertzMindlin with rolling::None or rolling::Cdt);
  /// false: one contact at a time. Both give bitwise identical results.
  bool simd = true;
  /// Largest overlap a new bead may have with a wall or another bead, as a fraction of the smaller
  /// radius (state_checks.hpp; beyond it the contact would start with a force far above any impact's).
  double max_placement_overlap = 0.1;
  /// A contact deeper than this fraction of 2 r_i r_j / (r_i + r_j) (the radius for equal beads; a
  /// wall contact: of r) is a breakdown (NumericalError); a Hertz contact at the accepted step stays
  /// below 0.01 at the expected impact speed (docs/stability.md).
  double max_contact_overlap = 0.25;
  /// Resting beads held still with their mutual contacts skipped (sleep.hpp); off by default.
  SleepParams sleep;

  void validate() const {
    constexpr std::string_view o = "EngineParams";
    require_positive(o, "dt", dt, "s");
    require(gravity.allFinite(), o, "gravity must be finite");
    require_positive(o, "skin", skin, "m", "use about 0.5 to 1 particle radius");
    require_positive(o, "expected_impact_speed", expected_impact_speed, "m/s");
    require_in_range(o, "max_dt_fraction", max_dt_fraction, "", 0.0, Bound::open, 1.0, Bound::closed);
    require_in_range(o, "reorder_every", reorder_every, "steps", 0.0, Bound::closed, INFINITY, Bound::open);
    require_non_negative(o, "reference_radius", reference_radius, "m");
    require_in_range(o, "particles_per_thread", particles_per_thread, "", 1.0, Bound::closed, INFINITY, Bound::open);
    require_in_range(o, "max_placement_overlap", max_placement_overlap, "", 0.0, Bound::closed, 1.0, Bound::open);
    require_in_range(o, "max_contact_overlap", max_contact_overlap, "", max_placement_overlap, Bound::open, 2.0,
                     Bound::closed, "above max_placement_overlap; 0.25 by default");
    sleep.validate();
  }
};

}  // namespace cfddem::dem

// SPDX-License-Identifier: MIT
// packed_bed's configuration: every entry with its unit, default and range (docs/packed_bed.md
// lists the scene). The defaults are the documented runs: a 20-diameter square column of 1.4 mm
// glass beads in water.
#pragma once

#include "../common/configuration.hpp"

#include <string>

namespace packed_bed {

using cfddem::Bound;
using cfddem::examples::Configuration;

inline Configuration schema() {
  Configuration c("packed_bed");
  // ---- beads and fluid ----
  c.number("particle_diameter", 1.4e-3, "m", "bead diameter d", 0.0, Bound::open, 0.05);
  c.number("rho_p", 2500.0, "kg/m^3", "bead density (glass)", 0.0, Bound::open, 2e4);
  c.number("rho_f", 1000.0, "kg/m^3", "fluid density (water)", 0.0, Bound::open, 2e4);
  c.number("mu", 1e-3, "Pa s", "fluid dynamic viscosity", 0.0, Bound::open, 10.0);
  c.number("gravity", 9.81, "m/s^2", "gravity, along -y (against the flow)", 0.0, Bound::open, 100.0);
  c.integer("particles", 4000, "-", "beads inserted and settled into the column", 10, 200000);
  c.integer("seed", 1, "-", "random seed of the insertion (same seed, same bed for a thread count)", 0, 4e18);
  c.integer("fill_rounds", 2, "-", "insertion rounds of the fill", 1, 100);
  c.number("fill_settle_time", 0.3, "s", "longest settling per fill round", 0.0, Bound::open, 10.0);
  // ---- column and grid ----
  c.integer("cells_across", 10, "-", "fluid cells across the column (cubic cells)", 4, 200);
  c.number("column_width_d", 20.0, "-", "column side in bead diameters (square section)", 4.0, Bound::closed, 500.0);
  c.integer("column_cells", 24, "-", "cells of the column above the distributor (beads live there)", 2, 10000);
  c.integer("plenum_cells", 2, "-", "cells between the inlet and the distributor the beads rest on", 1, 100);
  c.choice("fluid", "collocated", {"collocated", "staggered"},
           "fluid arrangement: collocated (fluid::CollocatedPiso) or staggered MAC grid (fluid::Piso)");
  c.number("max_courant", 2.0, "-", "fluid Courant guard", 0.0, Bound::open, 1e3);
  c.number("eps_min", 0.1, "-", "void-fraction floor", 0.0, Bound::open, 1.0, Bound::open);
  // ---- contact (soft glass: E* 3.3e7 Pa keeps the DEM step at 1e-5 s; overlaps under the bed's
  //      weight stay below 1 % of d) ----
  c.number("youngs_pp", 3.3e7, "Pa", "effective particle-particle Young's modulus E*", 0.0, Bound::open);
  c.number("youngs_pw", 3.3e7, "Pa", "effective particle-wall Young's modulus E*", 0.0, Bound::open);
  c.number("poisson", 0.23, "-", "Poisson ratio of beads and walls", 0.0, Bound::closed, 0.5, Bound::open);
  c.number("restitution", 0.6, "-", "coefficient of restitution (pairs and walls)", 0.0, Bound::open, 1.0);
  c.number("friction_pp", 0.3, "-", "sliding friction particle-particle", 0.0, Bound::closed, 10.0);
  c.number("friction_pw", 0.3, "-", "sliding friction particle-wall", 0.0, Bound::closed, 10.0);
  c.number("dt_dem", 1e-5, "s", "DEM time step", 0.0, Bound::open, 1e-3);
  // ---- --run ergun: the fixed bed ----
  c.integer("ergun_points", 6, "-", "superficial velocities of the sweep (geometric spacing)", 1, 100);
  c.number("ergun_u_min", 0.02, "-", "lowest velocity of the sweep, in u_mf (Wen & Yu)", 0.0, Bound::open, 10.0);
  c.number("ergun_u_max", 0.5, "-", "highest velocity of the sweep, in u_mf (Wen & Yu)", 0.0, Bound::open, 10.0);
  c.number("ergun_dt_fluid", 2e-3, "s", "fluid step of the fixed-bed runs (the beads do not move)", 0.0, Bound::open, 1.0);
  c.integer("ergun_max_steps", 400, "-", "most fluid steps per velocity", 10, 1e7);
  c.number("ergun_steady_tol", 1e-6, "-", "steady: relative change of the pressure drop per step below this", 0.0,
           Bound::open, 1e-1);
  // ---- --run fluidisation: free beads, velocity ramped up and down ----
  c.choice("drag", "koch_hill_ladd", {"koch_hill_ladd", "di_felice", "gidaspow", "beetstra"},
           "drag law of the fluidisation run (the Ergun run uses all four)");
  c.integer("coupling_interval", 50, "-", "DEM steps per fluid step of the fluidisation run", 1, 100000);
  c.number("ramp_peak", 2.5, "-", "peak superficial velocity, in u_mf (Wen & Yu)", 0.0, Bound::open, 20.0);
  c.number("ramp_up_time", 2.5, "s", "time of the rise from 0 to the peak", 0.0, Bound::open, 1e3);
  c.number("ramp_hold_time", 0.5, "s", "time at the peak", 0.0, Bound::closed, 1e3);
  c.number("ramp_down_time", 2.5, "s", "time of the fall from the peak to 0", 0.0, Bound::open, 1e3);
  c.number("sample_interval", 0.02, "s", "physical time between samples of the curve", 0.0, Bound::open, 10.0);
  // ---- output ----
  c.integer("threads", 0, "-", "OpenMP threads (0: OMP_NUM_THREADS or all cores)", 0, 1024);
  c.boolean("plots", true, "write the PNG plots (gnuplot)");
  return c;
}

}  // namespace packed_bed

// SPDX-License-Identifier: MIT
// duct_cavity's configuration: every entry with its unit, default and range (docs/validation.md
// lists them too). The defaults are the study's validation configuration; the parametric preset
// changes the contact parameters (scene: "Contact model") and the Reynolds number / density ratio
// per case.
#pragma once

#include "../common/configuration.hpp"

#include <string>

namespace duct_cavity {

using cfddem::Bound;
using cfddem::examples::Configuration;

inline Configuration schema() {
  Configuration c("duct_cavity");
  // ---- flow and particles ----
  c.number("re", 1241.0, "-", "Reynolds number U_avg Dh / nu (U_avg: mean inlet velocity)", 0.0, Bound::open, 1e4);
  c.number("chi", 2.5, "-", "density ratio rho_p / rho_f", 1.0, Bound::open, 20.0);
  c.number("rho_f", 1000.0, "kg/m^3", "fluid density", 0.0, Bound::open);
  c.number("nu", 1.002e-6, "m^2/s", "kinematic viscosity", 0.0, Bound::open);
  c.number("gravity", 9.81, "m/s^2", "gravity, along -y", 0.0, Bound::closed, 100.0);
  c.number("dh", 0.02, "m", "hydraulic diameter = duct side", 0.0, Bound::open);
  c.number("particle_diameter", 1.4e-3, "m",
           "bead diameter (scene: 0.07 Dh); with diameter_distribution = truncated_normal the normal's mean", 0.0,
           Bound::open);
  c.choice("diameter_distribution", "single", {"single", "uniform", "truncated_normal"},
           "diameters of the filled beads: all particle_diameter; uniform in [diameter_min, diameter_max] (the "
           "study's real beads: 1.25-1.55 mm); or normal (mean particle_diameter, sd diameter_sigma) truncated "
           "to [diameter_min, diameter_max]. Not used with --bed (the file's radii are kept)");
  c.number("diameter_min", 1.25e-3, "m", "smallest filled bead diameter (uniform, truncated_normal)", 0.0, Bound::open);
  c.number("diameter_max", 1.55e-3, "m", "largest filled bead diameter (uniform, truncated_normal)", 0.0, Bound::open);
  c.number("diameter_sigma", 0.1e-3, "m", "standard deviation of the normal before truncation (truncated_normal)",
           0.0, Bound::open);
  c.integer("particles", 7000, "-", "beads to insert when filling the cavity", 1, 200000);
  c.integer("seed", 1, "-", "random seed of the insertion (same seed, same bed for a thread count)", 0, 4e18);
  c.integer("fill_rounds", 3, "-", "insertion rounds of the fill", 1, 100);
  c.number("fill_settle_time", 0.2, "s", "longest settling per fill round", 0.0, Bound::open, 10.0);
  // ---- fluid ----
  c.integer("cells_per_dh", 12, "-", "fluid cells per Dh (cubic cells)", 2, 64);
  c.choice("fluid", "collocated", {"collocated", "staggered"},
           "fluid arrangement: collocated (OpenFOAM icoFoam discretisation) or staggered (MAC grid)");
  c.choice("start", "exponential", {"exponential", "sudden"}, "inlet start-up: exponential ramp or sudden");
  c.number("ramp_t_star", 25.0, "-", "exponential start: t* = t U_avg / Dh at which the inlet reaches 99.3 %", 0.0,
           Bound::open, 1e3);
  c.choice("void_fraction_rate", "particle_flux", {"particle_flux", "finite_difference", "none"},
           "d eps/dt in the fluid's continuity: div((1 - eps) U_s), (eps^{n+1} - eps^n) / dt, or none "
           "(CFDEMcoupling's useDDTvoidfraction a, b, off; docs/fluid.md)");
  c.choice("gradient_limiter", "cell_limited", {"cell_limited", "none"},
           "cell gradients the force models read (grad p, curl U) and, collocated, the momentum equation's grad p: "
           "OpenFOAM's cellLimited Gauss linear (the study's gradSchemes) or Gauss linear unlimited (docs/fluid.md, "
           "\"Cell-limited gradients\")");
  c.number("limiter_coefficient", 1.0, "-", "cellLimited's k: 1 strict (the study's), 0 no limiting", 0.0, Bound::closed,
           1.0, Bound::closed);
  c.number("max_courant", 10.0, "-", "fluid Courant guard (face-flux definition, both arrangements)", 0.0, Bound::open,
           1e3);
  // ---- coupling ----
  c.number("dt_dem", 4.3e-6, "s", "DEM time step", 0.0, Bound::open, 1e-3);
  c.integer("coupling_interval", 1000, "-", "DEM steps per fluid step", 1, 100000);
  c.number("max_dt_fraction", 0.6, "-",
           "largest dt_dem as a fraction of the DEM's smallest time-step limit (Rayleigh time here); 0.6 admits "
           "the study's 0.57, 1 is the limit itself (docs/dem.md)",
           0.0, Bound::open, 1.0, Bound::closed);
  c.number("eps_min", 0.1, "-", "void-fraction floor", 0.0, Bound::open, 1.0, Bound::open);
  c.boolean("smoothing", true, "constant-diffusion smoothing of the coupling fields");
  c.number("smoothing_length", 0.005, "m", "smoothing length L", 0.0, Bound::open, 1.0);
  c.number("smoothing_tolerance", 1e-8, "-", "relative residual of the smoothing solves", 0.0, Bound::open, 1e-2);
  c.choice("smoothed_exchange", "implicit_force_balanced", {"coefficient", "implicit_force", "implicit_force_balanced"},
           "what the smoothing acts on in the implicit coupling: K_sl and K_sl U_s; the implicit force with U_s "
           "as a reference field, K_sl = |f|/|U - U_s| (CFDEMcoupling's cfdemSolverPiso, the study's); or that "
           "plus the remainder as an explicit force, so the fluid gets exactly the smoothed force (conserves "
           "momentum)");
  c.choice("interpolation", "stencil", {"stencil", "point"},
           "fluid velocity at the particles: void-fraction stencil (conservative) or the fluid's point value");
  c.choice("force_sampling", "uniform", {"uniform", "study"},
           "how each force model samples the fluid: uniform, every model as `interpolation` says; study, "
           "CFDEMcoupling's per-model switches of the study: Koch-Hill-Ladd as `interpolation` says, the "
           "pressure-gradient, viscous, lift and virtual-mass forces the values of the cell holding the bead "
           "(docs/coupling.md \"Sampling per force model\")");
  c.boolean("override_advice", false, "run even where the coupler's time-step advice refuses");
  c.number("runaway_speed_factor", 3.0, "-",
           "a bead faster than this x (fastest fluid + its terminal slip + fastest bead at the start) is a "
           "breakdown (docs/stability.md); 0: no check",
           0.0, Bound::closed, 1e6);
  c.choice("particle_velocity_average", "drag_weighted", {"drag_weighted", "count_weighted"},
           "U_s per cell in the implicit coupling: drag-weighted (conserves momentum) or count-weighted "
           "(CFDEMcoupling's dense averaging, the study's)");
  c.boolean("refresh_dem_data", true,
            "re-evaluate the DEM's coupling data with the fluid after its step (false: CFDEMcoupling's order)");
  c.number("dem_added_mass_ratio", -1.0, "-",
           "added mass the DEM integrates with, X = m_add/m (negative: from the virtual-mass force, 0.2 for "
           "glass in water; the study's LIGGGHTS input: 0.4)", -1.0, Bound::closed, 10.0);
  // ---- resting beads (dem::SleepParams; docs/dem.md "Resting beads") ----
  c.number("sleep_speed", 0.0, "m/s",
           "beads slower than this, that moved less than 1e-3 r over a sweep and are in balance, are held still "
           "and their mutual contacts skipped until something moves them (0: off)", 0.0, Bound::closed, 1.0);
  c.number("sleep_force", 0.01, "-", "resting beads: largest net force that lets a bead fall asleep, in its weights",
           0.0, Bound::open, 10.0);
  c.number("wake_speed", 0.0, "m/s", "resting beads: relative speed of a touching moving bead that wakes one (0: "
           "sleep_speed / 50)", 0.0, Bound::closed, 1.0);
  c.number("wake_force", 0.01, "-", "resting beads: change of the fluid force that wakes one, in its weights", 0.0,
           Bound::open, 10.0);
  c.integer("sleep_check_every", 1000, "-", "resting beads: DEM steps between sweeps", 1, 1000000);
  // ---- contact (validation configuration of the scene) ----
  c.choice("rolling", "cdt", {"cdt", "epsd"}, "rolling resistance law");
  c.choice("contact_law", "auto", {"auto", "calibrated", "liggghts"},
           "coupled run's Hertz-Mindlin variant: calibrated (cfddem's default), liggghts (LIGGGHTS 3.8's exact "
           "law, HertzMindlin::Params::liggghts()); auto: calibrated on --dem engine, LIGGGHTS' own on --dem "
           "liggghts (the fill always uses the calibrated law)");
  c.number("youngs_pp", 3.3e8, "Pa", "effective particle-particle Young's modulus E*", 0.0, Bound::open);
  c.number("youngs_pw", 2.9e7, "Pa", "effective particle-wall Young's modulus E*", 0.0, Bound::open);
  c.number("poisson_particle", 0.23, "-", "Poisson ratio of the beads", 0.0, Bound::closed, 0.5, Bound::open);
  c.number("poisson_wall", 0.37, "-", "Poisson ratio of the walls (acrylic)", 0.0, Bound::closed, 0.5, Bound::open);
  c.number("restitution_pp", 0.05, "-", "coefficient of restitution particle-particle", 0.0, Bound::open, 1.0);
  c.number("restitution_pw", 0.05, "-", "coefficient of restitution particle-wall", 0.0, Bound::open, 1.0);
  c.number("friction_pp", 0.06, "-", "sliding friction particle-particle", 0.0, Bound::closed, 10.0);
  c.number("friction_pw", 0.06, "-", "sliding friction particle-wall", 0.0, Bound::closed, 10.0);
  c.number("rolling_friction_pp", 0.3, "-", "rolling friction particle-particle", 0.0, Bound::closed, 10.0);
  c.number("rolling_friction_pw", 0.3, "-", "rolling friction particle-wall", 0.0, Bound::closed, 10.0);
  // ---- run length, steady state, output ----
  c.number("max_time", 20.0, "s", "longest physical time of the coupled run (guard)", 0.0, Bound::open, 1e4);
  c.number("steady_window", 1.0, "s", "window over which the steady-state criteria must hold", 0.0, Bound::open, 1e3);
  c.number("steady_ke_change", 2e-8, "J", "steady: bed kinetic energy varies less than this over the window", 0.0,
           Bound::open);
  c.integer("steady_count_change", 5, "-", "steady: beads in the cavity region vary by at most this over the window",
            0, 1e9);
  c.number("steady_line_change", 0.01, "-",
           "steady: mean |change| of the top position line over the window, in Dh", 0.0, Bound::open, 1.0);
  c.number("output_interval", 0.5, "s", "physical time between ParaView frames (0: first and last only)", 0.0,
           Bound::closed, 1e4);
  c.choice("vtk_format", "appended", {"appended", "base64", "ascii"},
           "encoding of the ParaView frames: appended raw binary (smallest, fastest), inline base64 binary, or "
           "ASCII text");
  c.boolean("csv_frames", false,
            "also write every frame as CSV (beads_NNNN.csv, fluid_NNNN.csv: the same arrays, docs/output.md)");
  c.integer("top_line_bins", 40, "-", "bins of the top position line over the cavity span", 2, 10000);
  c.number("band_half_width", 0.1, "-", "half width of the central band, in Dh", 0.0, Bound::open, 0.5);
  c.number("bed_overlap_max", 0.05, "-", "--bed: largest accepted overlap, as a fraction of the smaller radius", 0.0,
           Bound::closed, 1.0);
  c.integer("threads", 0, "-", "OpenMP threads (0: OMP_NUM_THREADS or all cores)", 0, 1024);
  c.boolean("plots", true, "write the PNG plots (gnuplot)");
  return c;
}

/// The study's parametric contact configuration (scene: "Contact model", parametric table).
inline void apply_parametric_contact(Configuration& c) {
  const std::string o = "the parametric preset";
  c.set("youngs_pw", 3e6, o);
  c.set("restitution_pp", 0.69, o);
  c.set("restitution_pw", 0.69, o);
  c.set("friction_pp", 0.4, o);
  c.set("friction_pw", 0.4, o);
  c.set("rolling_friction_pp", 1.0, o);
  c.set("rolling_friction_pw", 0.7, o);
}

}  // namespace duct_cavity

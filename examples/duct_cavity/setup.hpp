// SPDX-License-Identifier: MIT
// duct_cavity's composition from its configuration: the scene, materials, DEM step, fluid, force set,
// smoothing and coupler settings of the study (docs/validation.md, "The study's set-up"). Shared by
// the program and bench/coupling/duct_cavity_parts.
#pragma once

#include "settings.hpp"

#include <cfddem/fluid/cartesian/cell_gradient.hpp>
#include <cfddem/fluid/cartesian/void_fraction_rate.hpp>
#include <cfddem/core/material.hpp>
#include <cfddem/coupling.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/dem/insert/size_distribution.hpp>
#include <cfddem/fluid/boundary.hpp>
#include <cfddem/geometry/duct_cavity.hpp>
#include <cfddem/io/load_bed.hpp>
#include <cfddem/models.hpp>

#include <string>

namespace duct_cavity {

using namespace cfddem;

/// The study's force models (CFDEMcoupling names): KochHillDrag (implicit), gradPForce, viscForce,
/// MeiLift with second-order terms, virtualMassForce. The fluid carries no gravity, so its pressure
/// is the dynamic one: PressureGradient<false> plus Buoyancy for the hydrostatic part (the coupler
/// checks both at compile time against the fluid's pressure_includes_hydrostatic).
using Forces = coupling::DuctCavityForces;
/// The same models sampled per model as the study's CFDEMcoupling switches (force_sampling = study):
/// the drag as `interpolation` says, the other models the cell holding the bead.
using StudySampledForces = coupling::DuctCavityStudySampledForces;
using Smoothing = smoothing::ConstantDiffusion;
template <class Fluid, class Engine, class ForceModels = Forces>
using Coupled = coupling::Coupler<Fluid, Engine, ForceModels, void_fraction::Divided, Smoothing>;

/// The scene and the lengths the analyses need, in SI.
struct SceneFacts {
  geometry::DuctCavityParams geo;
  geometry::Scene scene;
  double dh = 0.0, h = 0.0, z_in = 0.0, z_out = 0.0, u_avg = 0.0;  ///< h: fluid cell size
  geometry::Box cavity_region;  ///< z 0..L, whole width and height (cavity and the channel above)
  [[nodiscard]] double z_block_end() const { return (geo.block_start + geo.block_length) * dh; }
};

inline SceneFacts scene_facts(const Configuration& c) {
  SceneFacts s;
  s.geo.dh = c.num("dh");
  s.dh = s.geo.dh;
  s.h = s.dh / c.int_value("cells_per_dh");
  s.scene = geometry::duct_cavity(s.geo);
  s.z_in = s.scene.domain.lo.z();
  s.z_out = s.scene.domain.hi.z();
  s.u_avg = c.num("re") * c.num("nu") / s.dh;
  s.cavity_region = geometry::Box{Vec3(s.scene.domain.lo.x(), s.scene.domain.lo.y(), 0.0),
                                  Vec3(s.scene.domain.hi.x(), s.scene.domain.hi.y(), s.geo.cavity_length * s.dh)};
  return s;
}

/// Type 0 the beads, type 1 the walls (acrylic); per-material moduli from the effective pair moduli.
inline dem::MaterialTable materials(const Configuration& c) {
  const double nu_p = c.num("poisson_particle"), nu_w = c.num("poisson_wall");
  const Material glass{c.num("chi") * c.num("rho_f"), youngs_modulus_for_self_effective(c.num("youngs_pp"), nu_p), nu_p};
  const Material acrylic{1190.0, youngs_modulus_for_effective(c.num("youngs_pw"), nu_w, glass), nu_w};
  const dem::Interaction pp{c.num("restitution_pp"), c.num("friction_pp"), c.num("rolling_friction_pp"), 0.0};
  const dem::Interaction pw{c.num("restitution_pw"), c.num("friction_pw"), c.num("rolling_friction_pw"), 0.0};
  dem::MaterialTable mats({glass, acrylic}, pp);
  mats.set_interaction(0, 1, pw);
  mats.set_interaction(1, 1, pw);
  return mats;
}

inline dem::EngineParams engine_params(const Configuration& c) {
  dem::EngineParams ep;
  ep.dt = c.num("dt_dem");
  ep.skin = 0.5 * c.num("particle_diameter");  // one radius, as the study's LIGGGHTS input
  ep.gravity = Vec3(0.0, -c.num("gravity"), 0.0);
  ep.expected_impact_speed = 1.0;  // a fall from the channel ceiling into the cavity: 0.77 m/s
  ep.max_dt_fraction = c.num("max_dt_fraction");  // 0.6: the study's 4.3e-6 s is 0.57 of the Rayleigh time
  ep.wall_type = 1;
  return ep;
}

/// The coupled run's engine settings: engine_params plus resting beads (the fill does without them,
/// so that a bed is the same whatever the sleep settings).
inline dem::EngineParams coupled_engine_params(const Configuration& c) {
  dem::EngineParams ep = engine_params(c);
  ep.sleep.speed = c.num("sleep_speed");
  ep.sleep.force = c.num("sleep_force");
  ep.sleep.wake_speed = c.num("wake_speed");
  ep.sleep.wake_force = c.num("wake_force");
  ep.sleep.check_every = c.int_value("sleep_check_every");
  return ep;
}

/// The fill's diameter distribution (entries diameter_distribution, particle_diameter, diameter_min,
/// diameter_max, diameter_sigma); validated, so a bad range is refused before anything runs.
inline dem::SizeDistribution fill_diameters(const Configuration& c) {
  const std::string k = c.str("diameter_distribution");
  dem::SizeDistribution d;
  if (k == "uniform") d = dem::UniformSize{c.num("diameter_min"), c.num("diameter_max")};
  else if (k == "truncated_normal")
    d = dem::TruncatedNormalSize{c.num("particle_diameter"), c.num("diameter_sigma"), c.num("diameter_min"),
                                 c.num("diameter_max")};
  else d = dem::FixedSize{c.num("particle_diameter")};
  dem::validate(d);
  return d;
}

/// Refuses, before anything runs, a fill whose smallest bead (diameter_distribution) makes dt_dem
/// exceed the DEM's time-step limit (the engine checks its reference radius at construction).
inline void check_fill_time_step(const Configuration& c) {
  const dem::SizeDistribution d = fill_diameters(c);
  dem::EngineParams ep = engine_params(c);
  ep.reference_radius = 0.5 * dem::min_of(d);
  try {
    const dem::Engine<> probe(scene_facts(c).scene, materials(c), ep);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument("duct_cavity: the fill's smallest beads (diameter " +
                          cfddem::detail::format_value(dem::min_of(d)) + " m, diameter_distribution = " +
                          c.str("diameter_distribution") + ") need a shorter DEM step: " + e.what() +
                          " (set dt_dem, and coupling_interval to keep dt_dem x coupling_interval)");
  }
}

/// What a --bed file must satisfy (io::check_bed, named after the configuration entry in messages):
/// pair and wall overlaps up to bed_overlap_max, the material types of materials().
inline io::BedCheckParams bed_check(const Configuration& c) {
  io::BedCheckParams p;
  p.type_count = materials(c).type_count();
  p.overlap_max = c.num("bed_overlap_max");
  p.overlap_name = "bed_overlap_max";
  return p;
}

inline fluid::Inlet inlet_of(const Configuration& c, const SceneFacts& s) {
  fluid::Inlet inlet;
  inlet.shape = fluid::InletShape::fully_developed_duct;
  inlet.u_mean = s.u_avg;
  inlet.start = c.str("start") == "sudden" ? fluid::StartUp::sudden : fluid::StartUp::exponential;
  inlet.ramp_time = c.num("ramp_t_star") * s.dh / s.u_avg;
  return inlet;
}

template <class Fluid>
typename Fluid::Params fluid_params(const Configuration& c, double dh) {
  typename Fluid::Params p;
  p.cell_size = dh / c.int_value("cells_per_dh");
  p.nu = c.num("nu");
  p.rho = c.num("rho_f");
  p.max_courant = c.num("max_courant");
  const std::string r = c.str("void_fraction_rate");
  p.void_fraction_rate = r == "finite_difference" ? fluid::VoidFractionRate::finite_difference
                         : r == "none"            ? fluid::VoidFractionRate::none
                                                  : fluid::VoidFractionRate::particle_flux;
  p.gradient_limiter = c.str("gradient_limiter") == "none" ? fluid::GradientLimiter::none : fluid::GradientLimiter::cell_limited;
  p.limiter_coefficient = c.num("limiter_coefficient");
  return p;
}

inline coupling::CouplerParams coupler_params(const Configuration& c) {
  coupling::CouplerParams cp;
  cp.dt_fluid = c.int_value("coupling_interval") * c.num("dt_dem");
  cp.eps_min = c.num("eps_min");
  cp.interpolation = c.str("interpolation") == "point" ? coupling::Interpolation::point : coupling::Interpolation::stencil;
  cp.override_advice = c.flag("override_advice");
  cp.runaway_speed_factor = c.num("runaway_speed_factor");
  cp.refresh_dem_data = c.flag("refresh_dem_data");
  cp.dem_added_mass_ratio = c.num("dem_added_mass_ratio");
  const std::string sx = c.str("smoothed_exchange");
  cp.smoothed_exchange = sx == "implicit_force"            ? coupling::SmoothedExchange::implicit_force
                         : sx == "implicit_force_balanced" ? coupling::SmoothedExchange::implicit_force_balanced
                                                           : coupling::SmoothedExchange::coefficient;
  return cp;
}

/// Options of the coupler's parts that are not in CouplerParams.
template <class Sim>
void configure(Sim& sim, const Configuration& c) {
  sim.momentum_coupling().average = c.str("particle_velocity_average") == "count_weighted"
                                        ? coupling::ParticleVelocityAverage::count_weighted
                                        : coupling::ParticleVelocityAverage::drag_weighted;
}

/// The force models; only the buoyancy has a parameter here, its gravity (the engine's, from the same
/// configuration value: the coupler refuses the two if they differ).
template <class ForceModels = Forces>
ForceModels forces(const Configuration& c) {
  force::Buoyancy::Params bp;
  bp.gravity = Vec3(0.0, -c.num("gravity"), 0.0);
  return ForceModels(force::Buoyancy(bp));
}

inline Smoothing::Params smoothing_params(const Configuration& c) {
  Smoothing::Params sp;
  sp.length = c.flag("smoothing") ? c.num("smoothing_length") : 0.0;
  sp.tolerance = c.num("smoothing_tolerance");
  return sp;
}

}  // namespace duct_cavity

// SPDX-License-Identifier: MIT
// packed_bed's composition from its configuration: the column (fluid scene and DEM scene), the bead
// material, the DEM step, the fluid parameters, the force sets and the seeded fill.
//
// The column: a square section of side W, cells of h = W / cells_across. The fluid domain runs from
// the inlet (y = 0, uniform upward flow) through a bead-free plenum of plenum_cells to the
// distributor at y_d, and on through column_cells to the outlet. The distributor is a wall for the
// beads only (a DEM scene whose floor is at y_d) and open to the fluid, like the sintered plate of
// a fluidisation column: the inlet face then sees eps = 1, so its flux is the superficial velocity
// exactly, and the bed's pressure drop is read between y_d and a plane above the bed.
#pragma once

#include "../common/fill_settings.hpp"
#include "settings.hpp"

#include <cfddem/analysis/packed_bed.hpp>
#include <cfddem/core/material.hpp>
#include <cfddem/coupling.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/dem/insert/bed_fill.hpp>
#include <cfddem/fluid/boundary.hpp>
#include <cfddem/geometry/scene.hpp>
#include <cfddem/models.hpp>

#include <cstdio>
#include <optional>

namespace packed_bed {

using namespace cfddem;

/// The fluidisation run's forces: drag, the pressure-gradient force of the dynamic pressure and
/// buoyancy (the fluid carries no gravity). Lift, virtual mass and the viscous-stress force are
/// left out: the slip changes slowly along the ramp and the bed's shear is small.
template <class Drag>
using FreeForces = coupling::ForceSet<Drag, force::PressureGradient<false>, force::Buoyancy>;
/// The fixed bed's forces: what the fluid exerts on a bead that cannot move.
template <class Drag>
using FixedForces = coupling::ForceSet<Drag, force::PressureGradient<false>>;
using Engine = dem::Engine<dem::contact::HertzMindlin, dem::rolling::None>;

/// Lengths of the column [m].
struct Column {
  double d = 0.0, width = 0.0, h = 0.0, y_d = 0.0, top = 0.0;
  geometry::Scene fluid_scene, dem_scene;
  [[nodiscard]] double area() const { return width * width; }
};

inline Column column(const Configuration& c) {
  Column k;
  k.d = c.num("particle_diameter");
  k.width = c.num("column_width_d") * k.d;
  k.h = k.width / c.int_value("cells_across");
  k.y_d = c.int_value("plenum_cells") * k.h;
  k.top = k.y_d + c.int_value("column_cells") * k.h;
  k.fluid_scene.domain = geometry::Box{Vec3::Zero(), Vec3(k.width, k.top, k.width)};
  k.fluid_scene.faces[2] = geometry::FaceKind::inlet;
  k.fluid_scene.faces[3] = geometry::FaceKind::outlet;
  // the beads' column: floor at the distributor, a lid at the top (no bead reaches it below u_t)
  k.dem_scene.domain = geometry::Box{Vec3(0.0, k.y_d, 0.0), Vec3(k.width, k.top, k.width)};
  return k;
}

inline analysis::BedMaterials bed_materials(const Configuration& c) {
  return analysis::BedMaterials{c.num("particle_diameter"), c.num("rho_p"), c.num("rho_f"), c.num("mu"),
                                c.num("gravity")};
}

/// Type 0 the beads; the walls (type 0 too) are of the same glass.
inline dem::MaterialTable materials(const Configuration& c) {
  const double nu = c.num("poisson");
  const Material glass{c.num("rho_p"), youngs_modulus_for_self_effective(c.num("youngs_pp"), nu), nu};
  const Material wall{c.num("rho_p"), youngs_modulus_for_effective(c.num("youngs_pw"), nu, glass), nu};
  const dem::Interaction pp{c.num("restitution"), c.num("friction_pp"), 0.0, 0.0};
  const dem::Interaction pw{c.num("restitution"), c.num("friction_pw"), 0.0, 0.0};
  dem::MaterialTable mats({glass, wall}, pp);
  mats.set_interaction(0, 1, pw);
  mats.set_interaction(1, 1, pw);
  return mats;
}

inline dem::EngineParams engine_params(const Configuration& c) {
  dem::EngineParams ep;
  ep.dt = c.num("dt_dem");
  ep.skin = 0.5 * c.num("particle_diameter");
  ep.gravity = Vec3(0.0, -c.num("gravity"), 0.0);
  ep.expected_impact_speed = 0.5;  // the fill's fall of a few cm: at most ~0.4 m/s in water-free settling
  ep.max_dt_fraction = 0.6;
  ep.wall_type = 1;
  return ep;
}

template <class Fluid>
typename Fluid::Params fluid_params(const Configuration& c, const Column& k) {
  typename Fluid::Params p;
  p.cell_size = k.h;
  p.nu = c.num("mu") / c.num("rho_f");
  p.rho = c.num("rho_f");
  p.max_courant = c.num("max_courant");
  return p;
}

/// Fills @p engine (empty, over the DEM scene) with the configuration's beads: random insertion over
/// the whole column above the distributor, settling under gravity (no fluid) after each round.
inline dem::FillReport fill(Engine& engine, const Configuration& c, const Column& k) {
  const double r = 0.5 * k.d;
  dem::FillParams fp = fill_params(c, k.dem_scene.domain, r);
  fp.settle.min_time = std::min(0.1, fp.settle.max_time);  // a fall over the column takes ~0.1 s
  return dem::fill_bed(
      engine, static_cast<Engine*>(nullptr), std::optional<geometry::Box>{}, fp, [](const dem::FillProgress&) {},
      [](const Engine& e, const dem::SettleReport& s) {
        std::fprintf(stderr, "packed_bed: fill %s: %lld beads, %.3f s simulated, KE %.3g J%s\n", s.label.c_str(),
                     static_cast<long long>(e.particle_count()), s.time, s.kinetic_energy,
                     s.settled ? "" : " (not settled within the round's time)");
      });
}

}  // namespace packed_bed

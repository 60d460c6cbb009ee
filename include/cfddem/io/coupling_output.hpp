// SPDX-License-Identifier: MIT
/// @file coupling_output.hpp  What a coupled run's output frame adds to the particle and fluid
/// files (docs/output.md): per particle the fluid force split by model (force_breakdown.hpp), the
/// fluid velocity, void fraction and drag coefficient it sees; per cell the particle velocity field
/// and the explicit force density the coupler hands the fluid. Pass them as the `extra` arrays of
/// write_particles_vtp / write_particles_csv and write_grid_vtr / write_grid_csv.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/coupling/force_breakdown.hpp>
#include <cfddem/io/named_array.hpp>
#include <cfddem/io/particles_csv.hpp>

#include <span>
#include <string>
#include <vector>

namespace cfddem::io {

/// Per particle, in the DEM's index order: force_<name> [N] for every entry of
/// coupling::force_breakdown (force_drag, force_<model>..., force_lift, force_total), u_f [m/s] (the
/// fluid velocity the DEM's drag uses), eps_f [-] (void fraction at the particle), beta [kg/s]
/// (drag coefficient). Zeros until the coupler has coupled the current particle set.
template <class C>
[[nodiscard]] std::vector<NamedArray> coupled_particle_arrays(const C& c) {
  const coupling::ForceBreakdown b = coupling::force_breakdown(c);
  std::vector<NamedArray> a;
  for (std::size_t k = 0; k < b.names.size(); ++k) a.push_back(NamedArray::vector("force_" + b.names[k], b.forces[k]));
  const Index n = static_cast<Index>(c.dem().particle_count());
  const bool seen = c.beta().size() == n;
  a.push_back(seen ? NamedArray::vector("u_f", c.fluid_velocity()) : NamedArray::vector("u_f", Vec3Field::Zero(3, n)));
  a.push_back(seen ? NamedArray::scalar("eps_f", c.particle_void_fraction())
                   : NamedArray::scalar("eps_f", ScalarField::Zero(n)));
  a.push_back(seen ? NamedArray::scalar("beta", c.beta()) : NamedArray::scalar("beta", ScalarField::Zero(n)));
  return a;
}

/// Per fluid cell, in the grid's flat order: U_s [m/s] (the particle velocity field of the implicit
/// coupling) and f_particles [N/m^3] (the explicit force density on the fluid), as handed to the
/// fluid for its last step (the fluid's own eps_f and Ksl are in fluid_cell_arrays).
template <class C>
[[nodiscard]] std::vector<NamedArray> coupled_cell_arrays(const C& c) {
  return {NamedArray::vector("U_s", c.cell_particle_velocity()), NamedArray::vector("f_particles", c.force_density())};
}

/// The particle table of any DemEngine: ids, positions, radii, velocities and spins, and types when
/// it has particles().type (dem::Engine) or types() (dem::Liggghts).
template <class Dem>
[[nodiscard]] ParticleTable dem_table(const Dem& d) {
  ParticleTable t;
  const std::span<const std::int64_t> ids(d.ids());
  t.id.assign(ids.begin(), ids.end());
  t.x = d.positions();
  t.radius = d.radii();
  t.v = d.velocities();
  t.omega = d.angular_velocities();
  t.has_velocity = true;
  if constexpr (requires { d.particles().type; }) {
    t.type = d.particles().type;
    t.has_type = true;
  } else if constexpr (requires { d.types(); }) {
    t.type.assign(d.types().begin(), d.types().end());
    t.has_type = true;
  }
  return t;
}

}  // namespace cfddem::io

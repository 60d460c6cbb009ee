// SPDX-License-Identifier: MIT
/// @file velocity_verlet.hpp  Velocity Verlet for translation and rotation as LIGGGHTS `fix
/// nve/sphere` (half kick, drift, forces, half kick; omega kicked by T dt / (2 I), I = 0.4 m r^2),
/// with the added-mass coefficient X of `CAddRhoFluid` (dv = dt F / (m (1 + X))), plus the body and
/// coupling forces: gravity m g, implicit drag beta (u_f - v) with the velocity at force time (the
/// half-step velocity, i.e. the current DEM velocity, every step), explicit force and torque.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/dem/particle_set.hpp>

namespace cfddem::dem::integrate {

/// Half kick of v and omega by the accumulated force and torque.
inline void half_kick(ParticleSet& p, double dt) noexcept {
  const Index n = p.size();
  const double h = 0.5 * dt;
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if (n > 2048)
#endif
  for (Index i = 0; i < n; ++i) {
    p.v.col(i) += (h / (p.mass[i] * (1.0 + p.added_mass[i]))) * p.force.col(i);
    p.omega.col(i) += (h / p.inertia[i]) * p.torque.col(i);
  }
}

/// Half kick then drift x += dt v (first half of a step).
inline void kick_drift(ParticleSet& p, double dt) noexcept {
  const Index n = p.size();
  const double h = 0.5 * dt;
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if (n > 2048)
#endif
  for (Index i = 0; i < n; ++i) {
    p.v.col(i) += (h / (p.mass[i] * (1.0 + p.added_mass[i]))) * p.force.col(i);
    p.omega.col(i) += (h / p.inertia[i]) * p.torque.col(i);
    p.x.col(i) += dt * p.v.col(i);
  }
}

/// Sets force = m g + beta (u_f - v) + F_coupling and torque = T_coupling (the start of the force
/// accumulation each step; contacts are added afterwards).
inline void body_and_coupling_forces(ParticleSet& p, const Vec3& gravity) noexcept {
  const Index n = p.size();
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if (n > 2048)
#endif
  for (Index i = 0; i < n; ++i) {
    p.force.col(i) = p.mass[i] * gravity + p.beta[i] * (p.fluid_velocity.col(i) - p.v.col(i)) + p.coupling_force.col(i);
    p.torque.col(i) = p.coupling_torque.col(i);
  }
}

}  // namespace cfddem::dem::integrate

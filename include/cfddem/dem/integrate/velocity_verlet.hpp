// SPDX-License-Identifier: MIT
/// @file velocity_verlet.hpp  Velocity Verlet for translation and rotation as LIGGGHTS `fix
/// nve/sphere` (half kick, drift, forces, half kick; omega kicked by T dt / (2 I), I = 0.4 m r^2),
/// with the added-mass coefficient X of `CAddRhoFluid` (dv = dt F / (m (1 + X))), plus the body and
/// coupling forces: gravity m g, implicit drag beta (u_f - v) with the velocity at force time (the
/// half-step velocity, i.e. the current DEM velocity, every step), explicit force and torque.
///
/// Each function works on an index range [i0, i1) so that the engine can call it from inside its
/// own parallel region (one contiguous block per thread, no extra fork/join per step).
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/dem/particle_set.hpp>

#include <algorithm>

namespace cfddem::dem::integrate {

/// Half kick of v and omega by the accumulated force and torque over [i0, i1).
inline void half_kick(ParticleSet& p, double dt, Index i0, Index i1) noexcept {
  const double h = 0.5 * dt;
  double* v = p.v.data();
  double* w = p.omega.data();
  const double* f = p.force.data();
  const double* t = p.torque.data();
  for (Index i = i0; i < i1; ++i) {
    const double a = h / (p.mass[i] * (1.0 + p.added_mass[i])), b = h / p.inertia[i];
    for (Index k = 3 * i; k < 3 * i + 3; ++k) {
      v[k] += a * f[k];
      w[k] += b * t[k];
    }
  }
}

/// Half kick then drift x += dt v over [i0, i1) (first half of a step). Returns the largest
/// squared displacement from @p x_ref (positions at the last neighbour build; nullptr: 0).
inline double kick_drift(ParticleSet& p, double dt, Index i0, Index i1, const double* x_ref) noexcept {
  const double h = 0.5 * dt;
  double* x = p.x.data();
  double* v = p.v.data();
  double* w = p.omega.data();
  const double* f = p.force.data();
  const double* t = p.torque.data();
  double m2 = 0.0;
  for (Index i = i0; i < i1; ++i) {
    const double a = h / (p.mass[i] * (1.0 + p.added_mass[i])), b = h / p.inertia[i];
    double d2 = 0.0;
    for (Index k = 3 * i; k < 3 * i + 3; ++k) {
      v[k] += a * f[k];
      w[k] += b * t[k];
      x[k] += dt * v[k];
      if (x_ref) d2 += (x[k] - x_ref[k]) * (x[k] - x_ref[k]);
    }
    m2 = std::max(m2, d2);
  }
  return m2;
}

/// Sets force = m g + beta (u_f - v) + F_coupling and torque = T_coupling over [i0, i1) (the start
/// of the force accumulation each step; contacts are added afterwards).
inline void body_and_coupling_forces(ParticleSet& p, const Vec3& gravity, Index i0, Index i1) noexcept {
  double* f = p.force.data();
  double* t = p.torque.data();
  const double* v = p.v.data();
  const double* u = p.fluid_velocity.data();
  const double* fc = p.coupling_force.data();
  const double* tc = p.coupling_torque.data();
  for (Index i = i0; i < i1; ++i) {
    const double m = p.mass[i], beta = p.beta[i];
    for (int c = 0; c < 3; ++c) {
      const Index k = 3 * i + c;
      f[k] = m * gravity[c] + beta * (u[k] - v[k]) + fc[k];
      t[k] = tc[k];
    }
  }
}

}  // namespace cfddem::dem::integrate

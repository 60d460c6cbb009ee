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
#include <cfddem/dem/contact/v3.hpp>
#include <cfddem/dem/particle_set.hpp>

#include <algorithm>
#include <cmath>

/// Non-aliasing pointer qualifier for the particle loops.
#ifndef CFDDEM_RESTRICT
#if defined(__GNUC__) || defined(__clang__)
#define CFDDEM_RESTRICT __restrict__
#else
#define CFDDEM_RESTRICT
#endif
#endif

namespace cfddem::dem::integrate {

namespace detail {
/// @p Kicks half kicks in sequence (v += dt F / (2 m (1 + X)), omega += dt T / (2 I) each, summed
/// one after the other, so two kicks give the bits of half_kick then kick_drift), then with @p Drift
/// x += dt v, over [i0, i1). (The loops read the arrays through local __restrict pointers: through
/// the ParticleSet reference GCC reloaded every Eigen data pointer per particle and could not
/// vectorise.)
template <int Kicks, bool Drift>
CFDDEM_DEM_HOT inline void kick_pass(ParticleSet& p, double dt, Index i0, Index i1) noexcept {
  const double h = 0.5 * dt;
  double* CFDDEM_RESTRICT x = p.x.data();
  double* CFDDEM_RESTRICT v = p.v.data();
  double* CFDDEM_RESTRICT w = p.omega.data();
  const double* CFDDEM_RESTRICT f = p.force.data();
  const double* CFDDEM_RESTRICT t = p.torque.data();
  const double* CFDDEM_RESTRICT m = p.mass.data();
  const double* CFDDEM_RESTRICT am = p.added_mass.data();
  const double* CFDDEM_RESTRICT in = p.inertia.data();
  for (Index i = i0; i < i1; ++i) {
    const double a = h / (m[i] * (1.0 + am[i])), b = h / in[i];
    const Index k = 3 * i;
    for (int c = 0; c < 3; ++c) {
      const double af = a * f[k + c], bt = b * t[k + c];
      double vc = v[k + c], wc = w[k + c];
      for (int kick = 0; kick < Kicks; ++kick) {
        vc += af;
        wc += bt;
      }
      v[k + c] = vc;
      w[k + c] = wc;
      if constexpr (Drift) x[k + c] += dt * vc;
    }
  }
}

/// Largest squared displacement over [i0, i1) from @p x_ref (positions at the last neighbour
/// build; nullptr: 0). A non-finite position gives +inf: the engine's finiteness check of the
/// state, at one addition per particle (the max drops a NaN d, the sum of all d keeps it; an
/// infinite d is the max itself; the sum of squared displacements within a domain cannot overflow).
inline double max_displacement2(const ParticleSet& p, Index i0, Index i1, const double* x_ref) noexcept {
  if (!x_ref) return 0.0;
  const double* CFDDEM_RESTRICT x = p.x.data();
  const double* CFDDEM_RESTRICT xr = x_ref;
  double m2 = 0.0, sum = 0.0;
  for (Index i = i0; i < i1; ++i) {
    const double d0 = x[3 * i] - xr[3 * i], d1 = x[3 * i + 1] - xr[3 * i + 1], d2 = x[3 * i + 2] - xr[3 * i + 2];
    const double d = d0 * d0 + d1 * d1 + d2 * d2;
    m2 = d > m2 ? d : m2;
    sum += d;
  }
  return sum == sum ? m2 : INFINITY;
}
}  // namespace detail

/// Half kick of v and omega by the accumulated force and torque over [i0, i1).
CFDDEM_DEM_HOT inline void half_kick(ParticleSet& p, double dt, Index i0, Index i1) noexcept {
  detail::kick_pass<1, false>(p, dt, i0, i1);
}

/// Half kick then drift x += dt v over [i0, i1) (first half of a step). Returns the largest
/// squared displacement from @p x_ref (positions at the last neighbour build; nullptr: 0).
CFDDEM_DEM_HOT inline double kick_drift(ParticleSet& p, double dt, Index i0, Index i1, const double* x_ref) noexcept {
  detail::kick_pass<1, true>(p, dt, i0, i1);
  return detail::max_displacement2(p, i0, i1, x_ref);
}

/// The second half kick of a step followed by the first half kick and the drift of the next, in one
/// pass over [i0, i1) (the same operations in the same order as half_kick then kick_drift, hence
/// the same bits, with one sweep of the arrays instead of two). Returns what kick_drift returns.
CFDDEM_DEM_HOT inline double kick_kick_drift(ParticleSet& p, double dt, Index i0, Index i1, const double* x_ref) noexcept {
  detail::kick_pass<2, true>(p, dt, i0, i1);
  return detail::max_displacement2(p, i0, i1, x_ref);
}

/// Sets force = m g and torque = 0 over [i0, i1): body_and_coupling_forces with zero coupling
/// arrays (m g + 0 (0 - v) + 0 is m g), without reading them.
CFDDEM_DEM_HOT inline void gravity_forces(ParticleSet& p, const Vec3& gravity, Index i0, Index i1) noexcept {
  double* CFDDEM_RESTRICT f = p.force.data();
  double* CFDDEM_RESTRICT t = p.torque.data();
  const double* CFDDEM_RESTRICT mass = p.mass.data();
  const double g0 = gravity[0], g1 = gravity[1], g2 = gravity[2];
  for (Index i = i0; i < i1; ++i) {
    const double m = mass[i];
    const Index k = 3 * i;
    f[k] = m * g0;
    f[k + 1] = m * g1;
    f[k + 2] = m * g2;
  }
  for (Index k = 3 * i0; k < 3 * i1; ++k) t[k] = 0.0;
}

/// Sets force = m g + beta (u_f - v) + F_coupling and torque = T_coupling over [i0, i1) (the start
/// of the force accumulation each step; contacts are added afterwards).
CFDDEM_DEM_HOT inline void body_and_coupling_forces(ParticleSet& p, const Vec3& gravity, Index i0, Index i1) noexcept {
  double* CFDDEM_RESTRICT f = p.force.data();
  double* CFDDEM_RESTRICT t = p.torque.data();
  const double* CFDDEM_RESTRICT v = p.v.data();
  const double* CFDDEM_RESTRICT u = p.fluid_velocity.data();
  const double* CFDDEM_RESTRICT fc = p.coupling_force.data();
  const double* CFDDEM_RESTRICT tc = p.coupling_torque.data();
  const double* CFDDEM_RESTRICT mass = p.mass.data();
  const double* CFDDEM_RESTRICT beta = p.beta.data();
  const double g0 = gravity[0], g1 = gravity[1], g2 = gravity[2];
  for (Index i = i0; i < i1; ++i) {
    const double m = mass[i], b = beta[i];
    const Index k = 3 * i;
    f[k] = m * g0 + b * (u[k] - v[k]) + fc[k];
    f[k + 1] = m * g1 + b * (u[k + 1] - v[k + 1]) + fc[k + 1];
    f[k + 2] = m * g2 + b * (u[k + 2] - v[k + 2]) + fc[k + 2];
  }
  for (Index k = 3 * i0; k < 3 * i1; ++k) t[k] = tc[k];
}

}  // namespace cfddem::dem::integrate

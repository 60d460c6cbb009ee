// SPDX-License-Identifier: MIT
/// @file sleep.hpp  Resting beads (off by default): beads of a bed at rest are held still and their
/// mutual contacts are not evaluated until something moves them.
///
/// Why: in a settled bed under a flow (the duct cavity) most beads do not move for seconds, yet each
/// DEM step evaluates all their contacts. A bead at rest whose contacts are all with beads at rest
/// feels constant contact forces (Hertz normal force from an unchanged overlap, tangential spring
/// unchanged at zero relative velocity, no damping), so skipping those contacts changes nothing as
/// long as nothing moves. This is the "deactivation" or "sleeping" of rigid-body and DEM codes.
///
/// The rule (every check_every steps, a sweep): an awake bead falls asleep when its speed and the
/// rim speed r |omega| are below `speed` and it moved less than `displacement` r since the last
/// sweep (its mean motion over the sweep interval, which a vibration does not have), and, with
/// `force` > 0, its net force is below `force` times its weight m |g| (a bead caught in the middle of
/// a vibration is slow but not in balance: held there, it keeps the vibration's spring force; in a
/// bed with CDT rolling resistance every bead chatters, its torque flipping sign step by step with the
/// magnitude mu_r R F_n, and the instantaneous net force is no measure of balance: the duct-cavity bed
/// shows a median of 0.13 weights); its v and omega are set to 0 and the explicit and implicit fluid force on it at rest,
/// beta u_f + F_c, is kept as its reference. A resting bead is held still (its force and torque are
/// zeroed after the contacts, so velocity Verlet leaves it where it is) and the contacts between two
/// resting beads, and its wall contacts, are skipped (history kept). It wakes, taking part from
/// the next step on:
///  - when a touching awake bead moves relative to it faster than `wake_speed` (checked every step
///    in the contact loop: an impact or a neighbour sliding away);
///  - when the fluid force on it at rest has changed by more than `wake_force` times its weight
///    m |g| since it fell asleep (checked when a step() call starts: the coupler changes the
///    coupling data only between calls);
///  - when its velocity or spin is found non-zero (a user set it between steps).
/// The approximation: a resting bead is rigid and fixed; forces from moving beads slower than the
/// wake speed do not move it, and its small residual net force (below what moved it by
/// `displacement` r over a sweep) is dropped. docs/dem.md gives the measured effect on the duct
/// cavity's answer and run time.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/particle_set.hpp>

#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

namespace cfddem::dem {

/// Settings of resting beads (SI). speed = 0 turns the feature off (the default).
struct SleepParams {
  double speed = 0.0;            ///< a bead slower than this [m/s] (and r |omega| below it) may fall asleep; 0 = off
  double displacement = 1e-3;    ///< ... if it moved less than this fraction of its radius since the last sweep [-]
  double force = 0.0;            ///< ... and (when > 0) its net force is below this many weights m |g| [-]
  double wake_speed = 0.0;       ///< relative speed of a touching awake bead that wakes it [m/s]; 0 = speed / 10
  double wake_force = 0.01;      ///< change of the fluid force at rest that wakes it, in weights m |g| [-]
  int check_every = 1000;        ///< steps between sweeps

  [[nodiscard]] bool enabled() const noexcept { return speed > 0.0; }
  [[nodiscard]] double effective_wake_speed() const noexcept { return wake_speed > 0.0 ? wake_speed : 0.1 * speed; }

  void validate() const {
    constexpr std::string_view o = "EngineParams::sleep";
    require_non_negative(o, "speed", speed, "m/s", "0 turns resting beads off");
    require_in_range(o, "displacement", displacement, "", 0.0, Bound::open, 1.0, Bound::closed,
                     "a fraction of the bead radius, 1e-3 by default");
    require_non_negative(o, "wake_speed", wake_speed, "m/s", "0 means the same as speed");
    require_non_negative(o, "force", force, "", "a fraction of the bead's weight; 0 = not checked");
    require_in_range(o, "wake_force", wake_force, "", 0.0, Bound::open, INFINITY, Bound::open,
                     "a fraction of the bead's weight, 0.01 by default");
    require_in_range(o, "check_every", check_every, "steps", 1.0, Bound::closed, INFINITY, Bound::open);
  }
};

/// Counts of the resting-bead bookkeeping (cumulative since the engine was made).
struct SleepCounts {
  Index asleep = 0;            ///< beads resting now
  std::int64_t slept = 0;      ///< times a bead fell asleep
  std::int64_t woken_contact = 0;  ///< wakes by a moving neighbour
  std::int64_t woken_fluid = 0;    ///< wakes by a changed fluid force
  std::int64_t woken_moved = 0;    ///< wakes by a velocity set from outside
};

namespace sleep {

/// Wakes bead i. Its sweep position is set to infinity, so that the next sweep does not put it to
/// sleep again before it has been awake for a whole sweep interval.
inline void wake(ParticleSet& p, Index i) noexcept {
  p.asleep[static_cast<std::size_t>(i)] = 0;
  p.sweep_x.col(i).setConstant(INFINITY);
}

/// The fluid force on bead i at rest: beta (u_f - 0) + F_c.
[[nodiscard]] inline Vec3 rest_fluid_force(const ParticleSet& p, Index i) noexcept {
  return p.beta[i] * Vec3(p.fluid_velocity.col(i)) + Vec3(p.coupling_force.col(i));
}

/// The sweep: beads that qualify fall asleep (v = omega = 0, reference fluid force kept); every
/// bead's sweep position is renewed.
inline void sweep(ParticleSet& p, const SleepParams& s, const Vec3& gravity, SleepCounts& c) {
  const double v2 = s.speed * s.speed, g = gravity.norm();
  for (Index i = 0; i < p.size(); ++i) {
    auto& a = p.asleep[static_cast<std::size_t>(i)];
    if (!a) {
      const double r = p.radius[i];
      const double d2 = (p.x.col(i) - p.sweep_x.col(i)).squaredNorm();
      const double lim = s.displacement * r;
      const double fmax = s.force > 0.0 ? s.force * p.mass[i] * g : INFINITY;
      if (p.v.col(i).squaredNorm() < v2 && r * r * p.omega.col(i).squaredNorm() < v2 && d2 < lim * lim &&
          p.force.col(i).squaredNorm() < fmax * fmax) {
        a = 1;
        p.v.col(i).setZero();
        p.omega.col(i).setZero();
        p.sleep_reference.col(i) = rest_fluid_force(p, i);
        ++c.slept;
      }
    }
    p.sweep_x.col(i) = p.x.col(i);
  }
}

/// At the start of a step() call: wakes resting beads whose fluid force at rest moved by more than
/// wake_force weights from their reference, or whose velocity or spin is non-zero; calls
/// @p on_wake(i) for each (the engine renews the stamps of its held contacts).
template <class OnWake>
void wake_on_inputs(ParticleSet& p, const SleepParams& s, const Vec3& gravity, bool coupled, SleepCounts& c,
                    OnWake&& on_wake) {
  const double g = gravity.norm();
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.asleep[static_cast<std::size_t>(i)]) continue;
    if (p.v.col(i).squaredNorm() > 0.0 || p.omega.col(i).squaredNorm() > 0.0) {
      on_wake(i);
      wake(p, i);
      ++c.woken_moved;
      continue;
    }
    if (!coupled) continue;
    const double tol = s.wake_force * p.mass[i] * g;
    if ((rest_fluid_force(p, i) - Vec3(p.sleep_reference.col(i))).squaredNorm() > tol * tol) {
      on_wake(i);
      wake(p, i);
      ++c.woken_fluid;
    }
  }
}

/// After the contacts of an evaluation, over [i0, i1): zeroes the force and torque of resting beads,
/// so that the kicks leave them where they are.
inline void hold(ParticleSet& p, Index i0, Index i1) noexcept {
  double* F = p.force.data();
  double* T = p.torque.data();
  const std::uint8_t* a = p.asleep.data();
  for (Index i = i0; i < i1; ++i)
    if (a[i])
      for (int k = 0; k < 3; ++k) F[3 * i + k] = T[3 * i + k] = 0.0;
}

}  // namespace sleep
}  // namespace cfddem::dem

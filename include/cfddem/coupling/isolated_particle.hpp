// SPDX-License-Identifier: MIT
/// @file isolated_particle.hpp  The reference for settling runs: the isolated-particle ODE for the
/// same force models, integrated to high accuracy (RK4), and the fall measures of a velocity history.
///
///   (m + m_add) dv/dt = m g + beta(u_r) u_r + F_explicit(u_r) [+ F_Basset],   u_r = -v (fluid at rest)
/// with the force set's own laws: drag (beta), explicit forces (buoyancy, or the pressure gradient of a
/// hydrostatic pressure when the set's pressure-gradient model provides buoyancy), the added mass
/// m_add of its virtual-mass model, and optionally the Basset history force.
#pragma once

#include <cfddem/core/constants.hpp>
#include <cfddem/core/gravity.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/coupling/force_set.hpp>
#include <cfddem/models/drag/concepts.hpp>
#include <cfddem/models/force/basset.hpp>
#include <cfddem/models/force/concepts.hpp>

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace cfddem::coupling {

/// One sphere released from rest in still fluid (SI).
struct SettlingSetup {
  double d = 1.4e-3;                   ///< diameter [m]
  double rho_p = 2500.0;               ///< particle density [kg/m^3]
  double rho_f = 1000.0;               ///< fluid density [kg/m^3]
  double nu = 1.002e-6;                ///< kinematic viscosity [m^2/s]
  Vec3 gravity = default_gravity();    ///< [m/s^2]; the force models that use gravity must use the same
  double fall_height = 0.4;            ///< timed fall [m]
  double dt = 1e-5;                    ///< integration step [s]
  double t_max = 60.0;                 ///< give up after this [s]
  bool history = false;                ///< add the Basset history force
  double record_every = 1e-3;          ///< spacing of the stored history [s]
  void validate() const {
    constexpr std::string_view o = "SettlingSetup";
    require_positive(o, "d", d, "m");
    require_positive(o, "rho_p", rho_p, "kg/m^3");
    require_positive(o, "rho_f", rho_f, "kg/m^3");
    require_positive(o, "nu", nu, "m^2/s");
    require(gravity.norm() > 0.0, o, "gravity must not be zero");
    require_positive(o, "fall_height", fall_height, "m");
    require_positive(o, "dt", dt, "s");
    require_positive(o, "t_max", t_max, "s");
  }
};

/// Fall time, terminal velocity and time to 99 % of it, plus the sampled history.
struct FallMeasures {
  double fall_time = NAN;            ///< time to fall fall_height [s] (NaN if it never did)
  double terminal_velocity = NAN;    ///< speed along gravity at the end of the fall [m/s]
  double time_to_99pct = NAN;        ///< first time the speed reached 99 % of terminal_velocity [s]
  std::vector<double> t, distance, speed;  ///< samples [s], [m], [m/s]
};

/// Measures of a sampled fall (t increasing, distance fallen and speed along gravity): linear
/// interpolation between samples for the crossing of @p height and of 99 % of the terminal speed.
[[nodiscard]] inline FallMeasures fall_measures(std::vector<double> t, std::vector<double> dist,
                                                std::vector<double> speed, double height) {
  FallMeasures m;
  const std::size_t n = t.size();
  for (std::size_t k = 1; k < n; ++k) {
    if (dist[k] >= height && dist[k - 1] < height) {
      const double a = (height - dist[k - 1]) / (dist[k] - dist[k - 1]);
      m.fall_time = t[k - 1] + a * (t[k] - t[k - 1]);
      m.terminal_velocity = speed[k - 1] + a * (speed[k] - speed[k - 1]);
      break;
    }
  }
  if (std::isfinite(m.terminal_velocity)) {
    const double target = 0.99 * m.terminal_velocity;
    for (std::size_t k = 1; k < n; ++k)
      if (speed[k] >= target && speed[k - 1] < target) {
        m.time_to_99pct = t[k - 1] + (target - speed[k - 1]) / (speed[k] - speed[k - 1]) * (t[k] - t[k - 1]);
        break;
      }
  }
  m.t = std::move(t);
  m.distance = std::move(dist);
  m.speed = std::move(speed);
  return m;
}

namespace detail {
template <class FS>
struct HydrostaticGradP;
template <class... Ms>
struct HydrostaticGradP<ForceSet<Ms...>> {
  /// The set's pressure-gradient model holds the buoyancy: its grad p is the hydrostatic rho_f g.
  static constexpr bool value = ((force::needs_pressure_gradient_v<Ms> && force::provides_buoyancy_v<Ms>) || ...);
};
}  // namespace detail

/// Integrates the isolated-particle ODE for the models of @p forces (a coupling::ForceSet) with RK4
/// (the history force, if on, is advanced once per step with the slip at the step start and held over
/// the step: first order in its own part, the exact window at dt = s.dt). Returns the fall measures.
/// Throws InvalidArgument when a force model (force::Buoyancy) uses another gravity than @p s.
template <class Forces>
[[nodiscard]] FallMeasures settle_isolated(const Forces& forces, const SettlingSetup& s) {
  s.validate();
  {
    GravityCheck g("settle_isolated");
    g.add_vector("SettlingSetup", s.gravity);
    forces.for_each([&](const auto& m) {
      g.add("the force model '" + std::string(std::remove_cvref_t<decltype(m)>::name) + "'", m);
    });
  }
  const double vol = pi * s.d * s.d * s.d / 6.0;
  const double m = s.rho_p * vol;
  const Vec3 gdir = s.gravity.normalized();
  const Vec3 grad_p = detail::HydrostaticGradP<Forces>::value ? Vec3(s.rho_f * s.gravity) : Vec3::Zero();
  auto input = [&](const Vec3& v) {
    force::ForceInput in;
    in.d = s.d;
    in.volume = vol;
    in.u_r = -v;
    in.eps_f = 1.0;
    in.rho_f = s.rho_f;
    in.nu = s.nu;
    in.grad_p = grad_p;
    return in;
  };
  const double m_add = forces.evaluate(input(Vec3::Zero())).added_mass;
  const double m_eff = m + m_add;
  std::optional<force::BassetHistory> basset;
  force::BassetHistory::State state;
  if (s.history) {
    force::BassetHistory::Params hp;
    hp.dt = s.dt;
    hp.window = 100.0 * s.dt;
    hp.memory = std::max(10.0, 2.0 * s.t_max);
    basset.emplace(hp);
    state = basset->make_state(1);
  }
  Vec3 fb = Vec3::Zero();
  auto accel = [&](const Vec3& v) {
    const ParticleForces f = forces.evaluate(input(v));
    return Vec3((m * s.gravity + f.beta * (-v) + f.force + fb) / m_eff);
  };
  Vec3 x = Vec3::Zero(), v = Vec3::Zero();
  double t = 0.0, next_rec = s.record_every;
  std::vector<double> ts, ds, vs;
  auto rec = [&] {
    ts.push_back(t);
    ds.push_back(gdir.dot(x));
    vs.push_back(gdir.dot(v));
  };
  rec();
  while (t < s.t_max) {
    if (basset) fb = basset->advance(state, 0, -v, s.d, s.rho_f, s.nu);
    const double h = s.dt;
    const Vec3 x0 = x, v0 = v;
    const double t0 = t;
    const Vec3 k1v = accel(v), k1x = v;
    const Vec3 k2v = accel(v + 0.5 * h * k1v), k2x = v + 0.5 * h * k1v;
    const Vec3 k3v = accel(v + 0.5 * h * k2v), k3x = v + 0.5 * h * k2v;
    const Vec3 k4v = accel(v + h * k3v), k4x = v + h * k3v;
    v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    t += h;
    if (gdir.dot(x) >= s.fall_height) {
      // the step before the crossing too, so the crossing is interpolated within one step
      if (ts.back() < t0) {
        ts.push_back(t0);
        ds.push_back(gdir.dot(x0));
        vs.push_back(gdir.dot(v0));
      }
      rec();
      break;
    }
    if (t >= next_rec - 1e-9 * s.dt) {
      rec();
      next_rec += s.record_every;
    }
  }
  return fall_measures(std::move(ts), std::move(ds), std::move(vs), s.fall_height);
}

}  // namespace cfddem::coupling

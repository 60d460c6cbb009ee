// SPDX-License-Identifier: MIT
/// @file boundary.hpp  Inlet specification (shape and start-up) for the Cartesian fluid solvers.
///
/// Outlets are fixed pressure p = 0 with zero-gradient velocity; walls are no-slip. Which domain
/// face is which comes from geometry::Scene::faces.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/fluid/inlet_schedule.hpp>

#include <cmath>
#include <functional>

namespace cfddem::fluid {

/// Shape of the inflow velocity over the open part of an inlet face.
enum class InletShape {
  fully_developed_duct,  ///< converged square-duct series over the open rectangle of the face
  uniform,               ///< plug flow
  user,                  ///< Inlet::user_profile(x) gives the normal speed at face centre x
};

/// How the inlet magnitude rises from rest.
enum class StartUp {
  sudden,       ///< full value from t = 0
  exponential,  ///< factor 1 - exp(-5 t / ramp_time): 99.3 % reached at t = ramp_time
  scheduled,    ///< factor Inlet::schedule(t), piecewise linear in [0, 1] (inlet_schedule.hpp)
};

struct Inlet {
  InletShape shape = InletShape::fully_developed_duct;
  double u_mean = 0.0;   ///< mean normal velocity into the domain [m/s] (ignored for user shapes)
  std::function<double(const Vec3&)> user_profile;  ///< normal speed into the domain [m/s] (user shape)
  StartUp start = StartUp::exponential;
  /// Time to (99.3 % of) the full value [s]; <= 0 means 25 Dh / u_mean (the study's t* = 25),
  /// with Dh the side of the inlet's open rectangle.
  double ramp_time = 0.0;
  InletSchedule schedule;  ///< the factor over time for StartUp::scheduled (u_mean is its peak)
  /// Rescale the sampled face values so their discrete mean equals u_mean exactly (exact flux).
  bool rescale_to_mean = true;

  void validate() const {
    if (shape != InletShape::user)
      require_positive("Inlet", "u_mean", u_mean, "m/s", "give the mean inflow velocity");
    require(shape != InletShape::user || static_cast<bool>(user_profile), "Inlet",
            "shape = user needs user_profile");
  }
  /// Magnitude factor at time t for the resolved ramp time.
  [[nodiscard]] double ramp_factor(double t, double resolved_ramp_time) const noexcept {
    if (start == StartUp::sudden) return 1.0;
    if (start == StartUp::scheduled) return schedule(t);
    return t <= 0.0 ? 0.0 : 1.0 - std::exp(-5.0 * t / resolved_ramp_time);
  }
};

}  // namespace cfddem::fluid

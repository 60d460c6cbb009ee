// SPDX-License-Identifier: MIT
/// @file inlet_schedule.hpp  A piecewise-linear time schedule of the inlet magnitude (a slow ramp up
/// and down for a fluidisation curve, steps of a velocity sweep), for Inlet's StartUp::scheduled.
///
/// The factor multiplies Inlet::u_mean, so u_mean is the schedule's peak: factors lie in [0, 1] by
/// construction (the solvers' Courant guard max_dt() assumes the full inlet value is the largest).
#pragma once

#include <cfddem/core/validate.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace cfddem::fluid {

class InletSchedule {
 public:
  /// Full value at all times.
  InletSchedule() : InletSchedule({{0.0, 1.0}}) {}
  /// Breakpoints (t [s], factor [-]) with strictly increasing times and factors in [0, 1]; linear in
  /// between, the first factor before the first time and the last after the last. Throws
  /// InvalidArgument naming the bad breakpoint.
  explicit InletSchedule(std::vector<std::pair<double, double>> points) : pts_(std::move(points)) {
    require(!pts_.empty(), "InletSchedule", "needs at least one breakpoint (t, factor)");
    for (std::size_t k = 0; k < pts_.size(); ++k) {
      const std::string f = "factor of breakpoint " + std::to_string(k);
      require_in_range("InletSchedule", f, pts_[k].second, "", 0.0, Bound::closed, 1.0, Bound::closed,
                       "the factor scales Inlet::u_mean, which must be the schedule's peak");
      require(std::isfinite(pts_[k].first), "InletSchedule", "breakpoint times must be finite");
      if (k > 0 && !(pts_[k].first > pts_[k - 1].first))
        throw InvalidArgument("InletSchedule: time of breakpoint " + std::to_string(k) + " = " +
                              cfddem::detail::format_value(pts_[k].first) + " s is not after the previous one (" +
                              cfddem::detail::format_value(pts_[k - 1].first) + " s); times must increase strictly");
    }
  }
  /// The factor at time @p t [-], in [0, 1].
  [[nodiscard]] double operator()(double t) const noexcept {
    if (t <= pts_.front().first) return pts_.front().second;
    if (t >= pts_.back().first) return pts_.back().second;
    std::size_t k = 1;
    while (pts_[k].first < t) ++k;  // a handful of breakpoints: a linear scan is enough
    const auto& [t0, f0] = pts_[k - 1];
    const auto& [t1, f1] = pts_[k];
    return f0 + (f1 - f0) * (t - t0) / (t1 - t0);
  }
  [[nodiscard]] const std::vector<std::pair<double, double>>& points() const noexcept { return pts_; }

 private:
  std::vector<std::pair<double, double>> pts_;
};

}  // namespace cfddem::fluid

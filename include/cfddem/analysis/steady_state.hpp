// SPDX-License-Identifier: MIT
/// @file steady_state.hpp  Steady-state detection of a monitored scalar (pressure drop, kinetic energy).
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

namespace cfddem::analysis {

/// t_ss(eps) as the OpenFOAM anchor defines it: the first time after which
/// |v - v_end| / |v_end| < eps for the rest of the record (v_end = the last value). Returns the
/// index of that sample (values.size() when even the last sample fails, i.e. never).
[[nodiscard]] inline std::size_t steady_index(const std::vector<double>& values, double eps) {
  require_positive("steady_index", "eps", eps, "");
  if (values.empty()) return 0;
  const double end = values.back();
  const double scale = std::abs(end) > 0.0 ? std::abs(end) : 1.0;
  std::size_t first = values.size();
  for (std::size_t i = values.size(); i-- > 0;) {
    if (std::abs(values[i] - end) / scale < eps) first = i;
    else break;
  }
  return first;
}

/// Online detector: steady once the monitored value changed by less than tol (relative) over the
/// last `window` of time, checked at every sample. Samples are kept (setup-time growth only).
class SteadyStateDetector {
 public:
  struct Params {
    double window = 1.0;  ///< time span the value must stay within tol [s]
    double tol = 1e-6;    ///< relative band
    void validate() const {
      require_positive("SteadyStateDetector::Params", "window", window, "s");
      require_positive("SteadyStateDetector::Params", "tol", tol, "");
    }
  };
  SteadyStateDetector() : SteadyStateDetector(Params{}) {}
  explicit SteadyStateDetector(const Params& p) : prm_((p.validate(), p)) {}

  /// Adds a sample; returns whether the record is steady now.
  bool add(double t, double v) {
    t_.push_back(t);
    v_.push_back(v);
    if (t - t_.front() < prm_.window) return false;
    const double scale = std::abs(v) > 0.0 ? std::abs(v) : 1.0;
    for (std::size_t i = t_.size(); i-- > 0;) {
      if (t - t_[i] > prm_.window) break;
      if (std::abs(v_[i] - v) / scale >= prm_.tol) return false;
    }
    return true;
  }
  [[nodiscard]] const std::vector<double>& times() const noexcept { return t_; }
  [[nodiscard]] const std::vector<double>& values() const noexcept { return v_; }

 private:
  Params prm_;
  std::vector<double> t_, v_;
};

}  // namespace cfddem::analysis

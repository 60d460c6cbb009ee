// SPDX-License-Identifier: MIT
/// @file inlet_profile.hpp  Fully developed laminar square-duct profile (docs/reference.md section 12).
///
/// With x, y scaled by the side a, -lap u = 1, u = 0 on the walls has the double sine series
///   u(x, y) = (16 / pi^4) sum_{n, m odd} sin(n pi x) sin(m pi y) / (n m (n^2 + m^2)),
/// whose section mean is (64 / pi^6) sum_{n, m odd} 1 / (n^2 m^2 (n^2 + m^2)) = 0.0351443 and whose
/// centre value is 0.0736714 (centre / mean = 2.096256). The profile returned here is that series
/// converged (terms up to n, m = max_term, default 999: the truncated mean differs from the limit
/// by 7.7e-10 relative) divided by the converged mean, so its section mean is 1.
#pragma once

#include <cfddem/core/constants.hpp>
#include <cfddem/core/validate.hpp>

#include <cmath>
#include <vector>

namespace cfddem::fluid {

/// The section mean (64/pi^6) sum 1/(n^2 m^2 (n^2+m^2)) over odd n, m <= max_term.
[[nodiscard]] inline double duct_series_mean(int max_term = 999) {
  require_in_range("duct_series_mean", "max_term", max_term, "", 1, Bound::closed, 1e6, Bound::closed);
  double s = 0.0;
  for (int n = max_term - (max_term % 2 == 0 ? 1 : 0); n >= 1; n -= 2) {  // small terms first
    const double n2 = double(n) * n;
    double row = 0.0;
    for (int m = max_term - (max_term % 2 == 0 ? 1 : 0); m >= 1; m -= 2) {
      const double m2 = double(m) * m;
      row += 1.0 / (m2 * (n2 + m2));
    }
    s += row / n2;
  }
  return 64.0 / std::pow(pi, 6) * s;
}

/// Fully developed square-duct profile normalised to section mean 1. Evaluating costs
/// O(max_term^2 / 4): build it once and sample it at the inlet faces during setup.
class DuctProfile {
 public:
  explicit DuctProfile(int max_term = 999) {
    require_in_range("DuctProfile", "max_term", max_term, "", 1, Bound::closed, 1e5, Bound::closed,
                     "use at least a few hundred terms: the series converges slowly near the walls");
    mean_ = duct_series_mean(max_term);
    sn_.resize(static_cast<std::size_t>(max_term / 2 + 1));
    sm_.resize(sn_.size());
  }
  /// Series mean of the unscaled solution (0.0351443 in the limit).
  [[nodiscard]] double series_mean() const noexcept { return mean_; }
  /// Unscaled solution of -lap u = 1 at (xi, eta) in [0, 1]^2 (0 outside).
  [[nodiscard]] double unscaled(double xi, double eta) const {
    if (xi <= 0.0 || xi >= 1.0 || eta <= 0.0 || eta >= 1.0) return 0.0;
    const std::size_t nt = sn_.size();
    for (std::size_t t = 0; t < nt; ++t) {
      const double n = double(2 * t + 1);
      sn_[t] = std::sin(n * pi * xi) / n;
      sm_[t] = std::sin(n * pi * eta) / n;
    }
    double s = 0.0;
    for (std::size_t a = nt; a-- > 0;) {
      const double n = double(2 * a + 1);
      double row = 0.0;
      for (std::size_t b = nt; b-- > 0;) {
        const double m = double(2 * b + 1);
        row += sm_[b] / (n * n + m * m);
      }
      s += sn_[a] * row;
    }
    return 16.0 / std::pow(pi, 4) * s;
  }
  /// Profile with section mean 1 at (xi, eta) in [0, 1]^2 (coordinates scaled by the side).
  [[nodiscard]] double operator()(double xi, double eta) const { return unscaled(xi, eta) / mean_; }

 private:
  double mean_ = 0.0;
  mutable std::vector<double> sn_, sm_;  // setup-time scratch (not thread safe; setup only)
};

}  // namespace cfddem::fluid

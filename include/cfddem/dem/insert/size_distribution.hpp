// SPDX-License-Identifier: MIT
/// @file size_distribution.hpp  Bead diameter distributions for insertion (docs/dem.md, "Size
/// distributions"): a single size, uniform, normal truncated to [d_min, d_max], log-normal
/// (optionally truncated) and a discrete list with weights; seeded draws, the definitions' mean and
/// standard deviation, and the realised statistics of a drawn set.
///
/// Definitions (d the diameter [m], U uniform in [0, 1), Z standard normal, Phi its CDF, phi its
/// density):
///  - Fixed:     d = d0.
///  - Uniform:   d = d_min + (d_max - d_min) U; mean (d_min + d_max) / 2, variance (d_max - d_min)^2 / 12.
///  - TruncatedNormal: d = mean + sigma Z conditioned on d_min <= d <= d_max (rejection: redraw Z
///    until it falls in [a, b], a = (d_min - mean) / sigma, b = (d_max - mean) / sigma, acceptance
///    P = Phi(b) - Phi(a), refused below 1e-3); mean + sigma (phi(a) - phi(b)) / P, variance
///    sigma^2 [1 + (a phi(a) - b phi(b)) / P - ((phi(a) - phi(b)) / P)^2] (Johnson, Kotz and
///    Balakrishnan, Continuous Univariate Distributions vol. 1, 2nd ed., 1994, ch. 13, truncated
///    normal distributions).
///    `mean` and `sigma` are those of the normal before truncation.
///  - LogNormal: ln(d / 1 m) = mean_ln_d + sigma_ln_d Z, conditioned on d_min <= d <= d_max (the
///    same rejection on Z; d_min = 0 and d_max = inf: no truncation). mean_ln_d and sigma_ln_d are
///    the mean and standard deviation of ln d (d in metres), not of d: the median is exp(mean_ln_d),
///    and untruncated E[d^k] = exp(k mean_ln_d + k^2 sigma_ln_d^2 / 2); truncated, E[d^k] is that
///    times [Phi(b - k s) - Phi(a - k s)] / [Phi(b) - Phi(a)] with s = sigma_ln_d and a, b the
///    bounds of Z (the partial moments of the log-normal, same reference, ch. 14; derived in
///    docs/dem.md).
///  - Discrete:  d = diameters[k] with probability weights[k] / sum(weights), by the cumulative
///    weights; mean sum p_k d_k, variance sum p_k (d_k - mean)^2.
/// Draws use dem::Random (mt19937_64 with our own conversion) and std::log / std::cos / std::sqrt
/// for the normal (Box-Muller), so a seed gives the same diameters on every run of one build;
/// across C libraries the last bit of a logarithm may differ.
#pragma once

#include <cfddem/core/constants.hpp>
#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/insert/random.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace cfddem::dem {

namespace size_detail {
inline double phi(double z) { return std::isfinite(z) ? std::exp(-0.5 * z * z) / std::sqrt(2.0 * pi) : 0.0; }
inline double cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }
/// z phi(z), 0 at +-inf.
inline double z_phi(double z) { return std::isfinite(z) ? z * phi(z) : 0.0; }
/// A standard normal draw in [a, b] by rejection (Box-Muller, one variate per pair of uniforms).
inline double truncated_standard_normal(Random& rng, double a, double b) {
  for (;;) {
    const double u1 = rng.uniform(), u2 = rng.uniform();
    const double z = std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * pi * u2);
    if (z >= a && z <= b) return z;
  }
}
inline void require_acceptance(std::string_view owner, double a, double b) {
  const double p = cdf(b) - cdf(a);
  require(p >= 1e-3, owner,
          "the bounds d_min, d_max keep only " + cfddem::detail::format_value(p) +
              " of the distribution (at least 1e-3 needed for the rejection draw); move the bounds toward the "
              "centre or use Uniform");
}
}  // namespace size_detail

/// Every bead the same diameter d [m].
struct FixedSize {
  static constexpr std::string_view name = "fixed";
  double d = 1.4e-3;  ///< [m], > 0
  void validate() const { require_positive("FixedSize", "d", d, "m"); }
  [[nodiscard]] double sample(Random&) const { return d; }
  [[nodiscard]] double mean() const { return d; }
  [[nodiscard]] double stddev() const { return 0.0; }
  [[nodiscard]] double min() const { return d; }
  [[nodiscard]] double max() const { return d; }
};

/// Diameters uniform in [d_min, d_max] [m].
struct UniformSize {
  static constexpr std::string_view name = "uniform";
  double d_min = 1.25e-3;  ///< [m], > 0
  double d_max = 1.55e-3;  ///< [m], >= d_min
  void validate() const {
    require_positive("UniformSize", "d_min", d_min, "m");
    require_in_range("UniformSize", "d_max", d_max, "m", d_min, Bound::closed, INFINITY, Bound::open,
                     "at least d_min");
  }
  [[nodiscard]] double sample(Random& rng) const { return rng.uniform(d_min, d_max); }
  [[nodiscard]] double mean() const { return 0.5 * (d_min + d_max); }
  [[nodiscard]] double stddev() const { return (d_max - d_min) / std::sqrt(12.0); }
  [[nodiscard]] double min() const { return d_min; }
  [[nodiscard]] double max() const { return d_max; }
};

/// Normal diameters (mean, sigma before truncation) kept to [d_min, d_max] [m] (file comment).
struct TruncatedNormalSize {
  static constexpr std::string_view name = "truncated_normal";
  double mean_d = 1.4e-3;  ///< mean of the normal before truncation [m], > 0
  double sigma = 0.1e-3;   ///< its standard deviation [m], > 0
  double d_min = 1.25e-3;  ///< [m], > 0
  double d_max = 1.55e-3;  ///< [m], > d_min
  void validate() const {
    constexpr std::string_view o = "TruncatedNormalSize";
    require_positive(o, "mean_d", mean_d, "m");
    require_positive(o, "sigma", sigma, "m");
    require_positive(o, "d_min", d_min, "m");
    require_in_range(o, "d_max", d_max, "m", d_min, Bound::open, INFINITY, Bound::open, "above d_min");
    size_detail::require_acceptance(o, a(), b());
  }
  [[nodiscard]] double a() const { return (d_min - mean_d) / sigma; }
  [[nodiscard]] double b() const { return (d_max - mean_d) / sigma; }
  [[nodiscard]] double sample(Random& rng) const {
    return mean_d + sigma * size_detail::truncated_standard_normal(rng, a(), b());
  }
  [[nodiscard]] double mean() const {
    const double p = size_detail::cdf(b()) - size_detail::cdf(a());
    return mean_d + sigma * (size_detail::phi(a()) - size_detail::phi(b())) / p;
  }
  [[nodiscard]] double stddev() const {
    const double p = size_detail::cdf(b()) - size_detail::cdf(a());
    const double q = (size_detail::phi(a()) - size_detail::phi(b())) / p;
    return sigma * std::sqrt(1.0 + (size_detail::z_phi(a()) - size_detail::z_phi(b())) / p - q * q);
  }
  [[nodiscard]] double min() const { return d_min; }
  [[nodiscard]] double max() const { return d_max; }
};

/// Log-normal diameters: ln(d / 1 m) normal with mean mean_ln_d and standard deviation sigma_ln_d,
/// optionally kept to [d_min, d_max] [m] (file comment).
struct LogNormalSize {
  static constexpr std::string_view name = "log_normal";
  double mean_ln_d = -6.571;  ///< mean of ln(d / 1 m) [-] (-6.571: median exp(-6.571) = 1.40 mm)
  double sigma_ln_d = 0.05;   ///< standard deviation of ln d [-], > 0 (0.05: about 5 % of d)
  double d_min = 0.0;         ///< [m], >= 0 (0: no lower bound)
  double d_max = INFINITY;    ///< [m], > d_min (inf: no upper bound)
  void validate() const {
    constexpr std::string_view o = "LogNormalSize";
    require(std::isfinite(mean_ln_d), o, "mean_ln_d must be finite");
    require_positive(o, "sigma_ln_d", sigma_ln_d, "");
    require_non_negative(o, "d_min", d_min, "m");
    require(d_max > d_min, o, "d_max = " + cfddem::detail::format_value(d_max) + " m must exceed d_min");
    size_detail::require_acceptance(o, a(), b());
  }
  [[nodiscard]] double a() const { return d_min > 0.0 ? (std::log(d_min) - mean_ln_d) / sigma_ln_d : -INFINITY; }
  [[nodiscard]] double b() const { return std::isfinite(d_max) ? (std::log(d_max) - mean_ln_d) / sigma_ln_d : INFINITY; }
  [[nodiscard]] double sample(Random& rng) const {
    return std::exp(mean_ln_d + sigma_ln_d * size_detail::truncated_standard_normal(rng, a(), b()));
  }
  /// E[d^k] of the (truncated) distribution.
  [[nodiscard]] double moment(int k) const {
    const double s = sigma_ln_d, kk = static_cast<double>(k);
    const double p = size_detail::cdf(b()) - size_detail::cdf(a());
    return std::exp(kk * mean_ln_d + 0.5 * kk * kk * s * s) *
           (size_detail::cdf(b() - kk * s) - size_detail::cdf(a() - kk * s)) / p;
  }
  [[nodiscard]] double mean() const { return moment(1); }
  [[nodiscard]] double stddev() const {
    const double m = moment(1);
    return std::sqrt(std::max(0.0, moment(2) - m * m));
  }
  /// Smallest and largest diameters to expect: the bounds, or where there is none the 1e-12 and
  /// 1 - 1e-12 quantiles (z = -+7.03): a draw beyond them has probability 1e-12.
  [[nodiscard]] double min() const { return d_min > 0.0 ? d_min : std::exp(mean_ln_d - 7.03 * sigma_ln_d); }
  [[nodiscard]] double max() const { return std::isfinite(d_max) ? d_max : std::exp(mean_ln_d + 7.03 * sigma_ln_d); }
};

/// A discrete list: diameters[k] [m] with probability weights[k] / sum(weights).
struct DiscreteSize {
  static constexpr std::string_view name = "discrete";
  std::vector<double> diameters;  ///< [m], each > 0
  std::vector<double> weights;    ///< [-], each >= 0, not all 0 (empty: equal weights)
  void validate() const {
    constexpr std::string_view o = "DiscreteSize";
    require(!diameters.empty(), o, "diameters is empty; list at least one diameter");
    require(weights.empty() || weights.size() == diameters.size(), o,
            "weights has " + std::to_string(weights.size()) + " entries for " + std::to_string(diameters.size()) +
                " diameters");
    double w = 0.0;
    for (std::size_t k = 0; k < diameters.size(); ++k) {
      require_positive(o, "diameters[" + std::to_string(k) + "]", diameters[k], "m");
      if (!weights.empty()) require_non_negative(o, "weights[" + std::to_string(k) + "]", weights[k], "");
      w += weights.empty() ? 1.0 : weights[k];
    }
    require(w > 0.0 && std::isfinite(w), o, "the weights must have a positive, finite sum");
  }
  [[nodiscard]] double probability(std::size_t k) const {
    if (weights.empty()) return 1.0 / static_cast<double>(diameters.size());
    double w = 0.0;
    for (double x : weights) w += x;
    return weights[k] / w;
  }
  [[nodiscard]] double sample(Random& rng) const {
    double w = 0.0;
    for (std::size_t k = 0; k < diameters.size(); ++k) w += weights.empty() ? 1.0 : weights[k];
    const double u = rng.uniform() * w;
    double c = 0.0;
    for (std::size_t k = 0; k < diameters.size(); ++k) {
      c += weights.empty() ? 1.0 : weights[k];
      if (u < c) return diameters[k];
    }
    return diameters.back();  // u within round-off of the total
  }
  [[nodiscard]] double mean() const {
    double m = 0.0;
    for (std::size_t k = 0; k < diameters.size(); ++k) m += probability(k) * diameters[k];
    return m;
  }
  [[nodiscard]] double stddev() const {
    const double m = mean();
    double v = 0.0;
    for (std::size_t k = 0; k < diameters.size(); ++k) v += probability(k) * (diameters[k] - m) * (diameters[k] - m);
    return std::sqrt(v);
  }
  [[nodiscard]] double min() const { return *std::min_element(diameters.begin(), diameters.end()); }
  [[nodiscard]] double max() const { return *std::max_element(diameters.begin(), diameters.end()); }
};

/// The closed list of diameter distributions (a program picks one from its configuration).
using SizeDistribution = std::variant<FixedSize, UniformSize, TruncatedNormalSize, LogNormalSize, DiscreteSize>;

/// Name, mean and standard deviation of the definition [m].
[[nodiscard]] inline std::string_view name_of(const SizeDistribution& s) {
  return std::visit([](const auto& d) { return std::remove_cvref_t<decltype(d)>::name; }, s);
}
[[nodiscard]] inline double mean_of(const SizeDistribution& s) {
  return std::visit([](const auto& d) { return d.mean(); }, s);
}
[[nodiscard]] inline double stddev_of(const SizeDistribution& s) {
  return std::visit([](const auto& d) { return d.stddev(); }, s);
}
/// Smallest and largest diameter a draw gives [m] (the time-step limit needs the smallest bead).
[[nodiscard]] inline double min_of(const SizeDistribution& s) {
  return std::visit([](const auto& d) { return d.min(); }, s);
}
[[nodiscard]] inline double max_of(const SizeDistribution& s) {
  return std::visit([](const auto& d) { return d.max(); }, s);
}
inline void validate(const SizeDistribution& s) {
  std::visit([](const auto& d) { d.validate(); }, s);
}

/// @p n diameters [m] drawn from @p s with @p seed (validated first). Same seed, same list.
[[nodiscard]] inline std::vector<double> sample_diameters(const SizeDistribution& s, Index n, std::uint64_t seed) {
  validate(s);
  require(n >= 0, "sample_diameters", "n must be non-negative");
  Random rng(seed);
  std::vector<double> d(static_cast<std::size_t>(n));
  std::visit([&](const auto& dist) {
    for (double& x : d) x = dist.sample(rng);
  }, s);
  return d;
}

/// The same as radii [m] (d / 2), for InsertParams::radii.
[[nodiscard]] inline std::vector<double> sample_radii(const SizeDistribution& s, Index n, std::uint64_t seed) {
  std::vector<double> r = sample_diameters(s, n, seed);
  for (double& x : r) x *= 0.5;
  return r;
}

/// Statistics of a set of diameters [m].
struct SizeStats {
  Index count = 0;
  double mean = 0.0;     ///< arithmetic mean [m]
  double stddev = 0.0;   ///< sample standard deviation (n - 1) [m]
  double min = 0.0, max = 0.0;
  double sauter = 0.0;   ///< d32 = sum d^3 / sum d^2 [m] (the surface-volume mean the drag sees)
};

/// Statistics of @p d (diameters [m]); zeros for an empty set.
[[nodiscard]] inline SizeStats size_stats(std::span<const double> d) {
  SizeStats s;
  s.count = static_cast<Index>(d.size());
  if (d.empty()) return s;
  double sum = 0.0, s2 = 0.0, s3 = 0.0;
  s.min = s.max = d[0];
  for (double x : d) {
    sum += x;
    s2 += x * x;
    s3 += x * x * x;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  s.mean = sum / static_cast<double>(d.size());
  double v = 0.0;
  for (double x : d) v += (x - s.mean) * (x - s.mean);
  s.stddev = d.size() > 1 ? std::sqrt(v / static_cast<double>(d.size() - 1)) : 0.0;
  s.sauter = s3 / s2;
  return s;
}

/// One line for logs: "uniform: 7000 beads, d mean 1.400 mm (defined 1.400), sd 0.0866 mm (0.0866), 1.250 to 1.550 mm, d32 1.405 mm".
[[nodiscard]] inline std::string describe(const SizeDistribution& s, const SizeStats& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%s: %lld beads, d mean %.4g mm (defined %.4g), sd %.3g mm (defined %.3g), %.4g to %.4g mm, d32 %.4g mm",
                std::string(name_of(s)).c_str(), static_cast<long long>(r.count), 1e3 * r.mean, 1e3 * mean_of(s),
                1e3 * r.stddev, 1e3 * stddev_of(s), 1e3 * r.min, 1e3 * r.max, 1e3 * r.sauter);
  return buf;
}

}  // namespace cfddem::dem

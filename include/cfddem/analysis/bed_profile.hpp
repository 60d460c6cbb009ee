// SPDX-License-Identifier: MIT
/// @file bed_profile.hpp  Measures of a particle bed's shape (docs/validation.md, "Measures"): the
/// top position line in a band, the highest particle, the incline of a flank of the line, counts in
/// a box and the simple-cubic reference count n_p0.
///
/// Every function takes plain positions and radii (one column / entry per particle), so it works on
/// any particle set: a dem::Engine's views, a bed read from CSV, a hand-made test set.
#pragma once

#include <cfddem/core/constants.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/geometry/box.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace cfddem::analysis {

/// Where the top position line is taken: bins along one axis, the particle top along another, a
/// band of the third.
struct TopLineParams {
  int along = 2;               ///< axis of the bins (the flow direction)
  int up = 1;                  ///< vertical axis (a particle's top is x[up] + r)
  int across = 0;              ///< axis of the band
  double band_centre = 0.0;    ///< band centre along `across` [m]
  double band_half_width = 0;  ///< particles with |x[across] - band_centre| <= this [m] count
  double start = 0.0;          ///< first bin's lower edge along `along` [m]
  double end = 0.0;            ///< last bin's upper edge [m], > start
  int bins = 40;               ///< number of equal bins, >= 1

  void validate() const {
    constexpr std::string_view o = "TopLineParams";
    for (int a : {along, up, across}) require_in_range(o, "axis", a, "", 0, Bound::closed, 2, Bound::closed);
    require(along != up && up != across && along != across, o, "along, up and across must be three different axes");
    require_positive(o, "band_half_width", band_half_width, "m");
    require(std::isfinite(start) && std::isfinite(end) && end > start, o,
            "end = " + cfddem::detail::format_value(end) + " m must exceed start = " +
                cfddem::detail::format_value(start) + " m");
    require_in_range(o, "bins", bins, "", 1, Bound::closed, 1e6, Bound::closed);
  }
  [[nodiscard]] double bin_width() const noexcept { return (end - start) / bins; }
};

/// The highest particle top per bin (a particle belongs to the bin that holds its centre).
struct TopLine {
  std::vector<double> centre;  ///< bin centres along `along` [m]
  std::vector<double> top;     ///< highest x[up] + r in the bin [m]; NaN where the bin is empty
  std::vector<Index> count;    ///< particles of the band in the bin
};

/// Top position line of the particles (@p x: 3 x N positions [m], @p r: radii [m]). Throws
/// InvalidArgument on mismatched sizes or a non-finite position or radius (naming the particle).
[[nodiscard]] inline TopLine top_position_line(const Vec3Field& x, const ScalarField& r, const TopLineParams& p) {
  p.validate();
  require(x.cols() == r.size(), "top_position_line",
          "positions and radii differ in count (" + std::to_string(x.cols()) + " and " + std::to_string(r.size()) + ")");
  TopLine t;
  const auto nb = static_cast<std::size_t>(p.bins);
  const double w = p.bin_width();
  t.centre.resize(nb);
  t.top.assign(nb, std::numeric_limits<double>::quiet_NaN());
  t.count.assign(nb, 0);
  for (std::size_t b = 0; b < nb; ++b) t.centre[b] = p.start + (static_cast<double>(b) + 0.5) * w;
  for (Index i = 0; i < x.cols(); ++i) {
    require(x.col(i).allFinite() && std::isfinite(r[i]), "top_position_line",
            "particle index " + std::to_string(i) + " has a non-finite position or radius");
    if (std::abs(x(p.across, i) - p.band_centre) > p.band_half_width) continue;
    const double s = x(p.along, i);
    if (s < p.start || s > p.end) continue;
    const auto b = std::min(nb - 1, static_cast<std::size_t>((s - p.start) / w));
    const double top = x(p.up, i) + r[i];
    ++t.count[b];
    if (!(top <= t.top[b])) t.top[b] = top;  // NaN (empty) or lower
  }
  return t;
}

/// The highest particle top inside a box (by centre).
struct HighestParticle {
  double top = std::numeric_limits<double>::quiet_NaN();    ///< x[up] + r [m] (NaN: no particle in the box)
  double along = std::numeric_limits<double>::quiet_NaN();  ///< its centre along `along` [m]
  Index index = -1;                                         ///< its index (-1: none)
};

/// Highest particle top among the particles whose centres lie in @p region (closed box).
[[nodiscard]] inline HighestParticle highest_particle(const Vec3Field& x, const ScalarField& r, const geometry::Box& region,
                                                      int up = 1, int along = 2) {
  region.validate("highest_particle: region");
  require(x.cols() == r.size(), "highest_particle", "positions and radii differ in count");
  HighestParticle h;
  for (Index i = 0; i < x.cols(); ++i) {
    const Vec3 xi = x.col(i);
    if (!region.contains(xi)) continue;
    const double top = xi[up] + r[i];
    if (h.index < 0 || top > h.top) h = HighestParticle{top, xi[along], i};
  }
  return h;
}

/// Particles whose centres lie in @p region (closed box).
[[nodiscard]] inline Index count_in_box(const Vec3Field& x, const geometry::Box& region) {
  region.validate("count_in_box: region");
  Index n = 0;
  for (Index i = 0; i < x.cols(); ++i)
    if (region.contains(Vec3(x.col(i)))) ++n;
  return n;
}

/// n_p0 = (depth / d) (length / d) (width / d): the count of a simple cubic stacking of spheres of
/// diameter @p d filling a box of those sides (the duct-cavity study's normalisation of n_res).
[[nodiscard]] inline double simple_cubic_count(double depth, double length, double width, double d) {
  require_positive("simple_cubic_count", "depth", depth, "m");
  require_positive("simple_cubic_count", "length", length, "m");
  require_positive("simple_cubic_count", "width", width, "m");
  require_positive("simple_cubic_count", "d", d, "m");
  return (depth / d) * (length / d) * (width / d);
}

/// Incline of the rising flank of a top position line downstream of a face (the bed behind a
/// block): the line from its lowest point after `from` (the trough) up to its highest point after
/// `from` (the crest), fitted by least squares over the bins whose heights lie between
/// trough + band_lo * rise and trough + band_hi * rise (rise = crest - trough), so that the rounded
/// toe and crest do not flatten the slope.
struct FlankParams {
  double from = 0.0;     ///< start of the flank search along the line [m] (the block's downstream face)
  double band_lo = 0.1;  ///< lower height fraction of the fitted part of the rise [-]
  double band_hi = 0.9;  ///< upper height fraction [-]
  void validate() const {
    require(std::isfinite(from), "FlankParams", "from must be finite");
    require_in_range("FlankParams", "band_lo", band_lo, "", 0.0, Bound::closed, 1.0, Bound::open);
    require_in_range("FlankParams", "band_hi", band_hi, "", band_lo, Bound::open, 1.0, Bound::closed);
  }
};
struct Flank {
  bool found = false;  ///< a rising flank with at least two fitted bins exists
  double angle_deg = std::numeric_limits<double>::quiet_NaN();  ///< atan(slope) [degrees]
  double slope = std::numeric_limits<double>::quiet_NaN();      ///< d top / d along [-]
  double trough_along = std::numeric_limits<double>::quiet_NaN(), trough_top = std::numeric_limits<double>::quiet_NaN();
  double crest_along = std::numeric_limits<double>::quiet_NaN(), crest_top = std::numeric_limits<double>::quiet_NaN();
  int bins_fitted = 0;
};

[[nodiscard]] inline Flank rising_flank(const TopLine& line, const FlankParams& p = {}) {
  p.validate();
  require(line.centre.size() == line.top.size(), "rising_flank", "bin centres and tops differ in count");
  Flank f;
  const std::size_t n = line.top.size();
  std::size_t crest = n;
  for (std::size_t b = 0; b < n; ++b)
    if (line.centre[b] >= p.from && std::isfinite(line.top[b]) && (crest == n || line.top[b] > line.top[crest])) crest = b;
  if (crest == n) return f;
  std::size_t trough = n;
  for (std::size_t b = 0; b <= crest; ++b)
    if (line.centre[b] >= p.from && std::isfinite(line.top[b]) && (trough == n || line.top[b] < line.top[trough]))
      trough = b;
  f.crest_along = line.centre[crest];
  f.crest_top = line.top[crest];
  f.trough_along = line.centre[trough];
  f.trough_top = line.top[trough];
  const double rise = f.crest_top - f.trough_top;
  if (!(rise > 0.0)) return f;
  const double lo = f.trough_top + p.band_lo * rise, hi = f.trough_top + p.band_hi * rise;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (std::size_t b = trough; b <= crest; ++b) {
    const double y = line.top[b];
    if (!std::isfinite(y) || y < lo || y > hi) continue;
    const double s = line.centre[b];
    sx += s, sy += y, sxx += s * s, sxy += s * y;
    ++m;
  }
  f.bins_fitted = m;
  if (m < 2) return f;
  const double den = m * sxx - sx * sx;
  if (!(den > 0.0)) return f;
  f.slope = (m * sxy - sx * sy) / den;
  f.angle_deg = std::atan(f.slope) * 180.0 / pi;
  f.found = true;
  return f;
}

}  // namespace cfddem::analysis

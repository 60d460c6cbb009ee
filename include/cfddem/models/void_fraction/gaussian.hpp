// SPDX-License-Identifier: MIT
/// @file gaussian.hpp  Normalised Gaussian-kernel void fraction.
#pragma once

#include <cfddem/core/validate.hpp>
#include <cfddem/models/void_fraction/concepts.hpp>

#include <algorithm>
#include <cmath>

namespace cfddem::void_fraction {

/// Gaussian kernel: fluid cells whose centre C lies within cutoff = 3 sigma of x get
/// w ~ exp(-|x - C|^2 / (2 sigma^2)), sigma = sigma_factor R with R = r, normalised to sum 1 over the
/// fluid cells in reach, so the particle volume is deposited exactly (CFDEMcoupling's Gauss model is
/// not normalised and over-deposits about 7.8 times, docs/reference.md 5.4; not ported). The centre cell is
/// always part of the stencil (particles much smaller than a cell fall back to it).
struct Gaussian {
  static constexpr std::string_view name = "gaussian";
  struct Params {
    double sigma_factor = 1.0;  ///< sigma / r [-]
    double cutoff = 3.0;        ///< kernel reach in sigmas [-]
    void validate() const {
      require_positive("Gaussian::Params", "sigma_factor", sigma_factor, "", "1 uses the radius as sigma");
      require_in_range("Gaussian::Params", "cutoff", cutoff, "", 1.0, Bound::closed, 6.0, Bound::closed,
                       "3 keeps 97 % of the kernel");
    }
  };
  Gaussian() : Gaussian(Params{}) {}
  explicit Gaussian(const Params& p) : p_(p) { p_.validate(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }

  [[nodiscard]] Index max_cells(const StructuredCells& g, double r) const noexcept {
    const double reach = p_.cutoff * p_.sigma_factor * r;
    Index m = 1;
    for (int a = 0; a < 3; ++a) {
      // An interval of length 2 reach meets at most ceil(2 reach / h) + 1 cells.
      const Index span = static_cast<Index>(std::ceil(2.0 * reach / g.h[a])) + 1;
      m *= std::min(span, g.n[static_cast<std::size_t>(a)]);
    }
    return m;
  }
  [[nodiscard]] Index stencil(const StructuredCells& g, const Vec3& x, double r, Index* cells, double* w) const noexcept {
    const Index c0 = g.locate(x);
    if (c0 < 0) return 0;
    const double sigma = p_.sigma_factor * r;
    const double reach = p_.cutoff * sigma;
    const auto lo = g.coords(x - Vec3::Constant(reach));
    const auto hi = g.coords(x + Vec3::Constant(reach));
    Index count = 0;
    double sum = 0.0;
    bool has_centre = false;
    for (Index k = std::max<Index>(lo[2], 0); k <= std::min(hi[2], g.n[2] - 1); ++k)
      for (Index j = std::max<Index>(lo[1], 0); j <= std::min(hi[1], g.n[1] - 1); ++j)
        for (Index i = std::max<Index>(lo[0], 0); i <= std::min(hi[0], g.n[0] - 1); ++i) {
          const Index c = g.flat(i, j, k);
          if (!g.is_fluid(c)) continue;
          const double s2 = (g.centre(i, j, k) - x).squaredNorm();
          if (s2 > reach * reach && c != c0) continue;
          const double wc = std::exp(-0.5 * s2 / (sigma * sigma));
          if (!(wc > 0.0) && c != c0) continue;
          has_centre = has_centre || c == c0;
          cells[count] = c;
          w[count] = wc;
          sum += wc;
          ++count;
        }
    if (!has_centre || !(sum > 0.0)) {  // cannot happen for c0 in the box; kept for safety
      cells[0] = c0;
      w[0] = 1.0;
      return 1;
    }
    for (Index q = 0; q < count; ++q) w[q] /= sum;
    // Drop entries that underflowed to zero weight (only the centre can be one).
    Index out = 0;
    for (Index q = 0; q < count; ++q) {
      if (w[q] > 0.0) {
        cells[out] = cells[q];
        w[out] = w[q];
        ++out;
      }
    }
    return out;
  }

 private:
  Params p_;
};
static_assert(VoidFractionModel<Gaussian>);

}  // namespace cfddem::void_fraction

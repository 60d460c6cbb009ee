// SPDX-License-Identifier: MIT
/// @file richardson.hpp  Richardson extrapolation and the grid convergence index (Roache 1994;
/// docs/reference.md 12), for three grids with constant or varying refinement ratio (Celik et al. 2008).
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/validate.hpp>

#include <cmath>

namespace cfddem::analysis {

struct GciResult {
  double order = 0.0;             ///< observed order p
  double extrapolated = 0.0;      ///< Richardson value f_{h=0}
  double gci_fine = 0.0;          ///< GCI of the finest grid (fraction, not %)
  double gci_medium = 0.0;        ///< GCI of the medium grid
  double asymptotic_ratio = 0.0;  ///< GCI_medium / (r^p GCI_fine), ~1 in the asymptotic range
  bool oscillatory = false;       ///< the differences change sign (p from |ratio|)
};

/// Three solutions f_coarse, f_medium, f_fine on grids of spacing h_coarse > h_medium > h_fine.
/// Constant ratio: p = ln((f1 - f2)/(f2 - f3)) / ln r. Varying ratio: Celik's fixed point
/// p = |ln|e32/e21| + ln((r21^p - s)/(r32^p - s))| / ln r21 (r21 = h_coarse/h_medium, ...).
/// Fs = 1.25 (three grids).
[[nodiscard]] inline GciResult richardson_gci(double f_coarse, double f_medium, double f_fine, double h_coarse,
                                              double h_medium, double h_fine, double fs = 1.25) {
  require(h_coarse > h_medium && h_medium > h_fine && h_fine > 0.0, "richardson_gci",
          "grid spacings must decrease strictly: h_coarse > h_medium > h_fine > 0");
  const double e21 = f_medium - f_coarse, e32 = f_fine - f_medium;  // changes on refinement
  require(e21 != 0.0 && e32 != 0.0, "richardson_gci", "two equal solutions: the order is undefined");
  const double r21 = h_coarse / h_medium, r32 = h_medium / h_fine;
  const double ratio = e21 / e32;
  const double sgn = ratio > 0.0 ? 1.0 : -1.0;
  GciResult g;
  g.oscillatory = ratio < 0.0;
  double p = std::log(std::abs(ratio)) / std::log(r32);
  for (int it = 0; it < 200; ++it) {
    const double q = std::log((std::pow(r32, p) - sgn) / (std::pow(r21, p) - sgn));
    // Celik: p = |ln|e21/e32| + q| / ln r32 with r32 the fine ratio (their indices: 1 = fine)
    const double pn = std::abs(std::log(std::abs(ratio)) + q) / std::log(r32);
    if (!std::isfinite(pn)) break;
    if (std::abs(pn - p) < 1e-12) {
      p = pn;
      break;
    }
    p = pn;
  }
  g.order = p;
  const double rp = std::pow(r32, p);
  g.extrapolated = f_fine + (f_fine - f_medium) / (rp - 1.0);
  g.gci_fine = fs * std::abs((f_fine - f_medium) / f_fine) / (rp - 1.0);
  g.gci_medium = fs * std::abs((f_medium - f_coarse) / f_medium) / (std::pow(r21, p) - 1.0);
  g.asymptotic_ratio = g.gci_medium / (rp * g.gci_fine);
  return g;
}

}  // namespace cfddem::analysis

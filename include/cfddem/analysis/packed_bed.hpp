// SPDX-License-Identifier: MIT
/// @file packed_bed.hpp  Packed and fluidised beds: Ergun's pressure drop, Wen & Yu's minimum
/// fluidisation velocity, Richardson & Zaki's expansion law with its exponent, the single-sphere
/// terminal velocity, and the measures of a bed of spheres (layer porosity, bed height, the porosity
/// against the distance from the column walls, u_mf from a pressure-drop curve). docs/packed_bed.md
/// has the formulas with their sources and worked values.
///
/// All SI: d bead diameter [m], rho_p, rho_f densities [kg/m^3], mu dynamic viscosity [Pa s],
/// g gravity [m/s^2], u superficial velocity [m/s], eps void fraction [-].
#pragma once

#include <cfddem/core/constants.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/models/drag/concepts.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace cfddem::analysis {

/// The bead and fluid properties the correlations read, validated once.
struct BedMaterials {
  double d = 1.4e-3;        ///< bead diameter [m]
  double rho_p = 2500.0;    ///< bead density [kg/m^3]
  double rho_f = 1000.0;    ///< fluid density [kg/m^3]
  double mu = 1e-3;         ///< fluid dynamic viscosity [Pa s]
  double g = 9.81;          ///< gravity magnitude [m/s^2]
  void validate(std::string_view owner = "BedMaterials") const {
    require_positive(owner, "d", d, "m");
    require_positive(owner, "rho_f", rho_f, "kg/m^3");
    require_in_range(owner, "rho_p", rho_p, "kg/m^3", rho_f, Bound::open, INFINITY, Bound::open,
                     "a bed fluidises only when the beads are denser than the fluid (rho_p > rho_f)");
    require_positive(owner, "mu", mu, "Pa s");
    require_positive(owner, "g", g, "m/s^2");
  }
};

namespace detail {
inline void check_void_fraction(std::string_view owner, double eps) {
  require_in_range(owner, "eps", eps, "", 0.0, Bound::open, 1.0, Bound::open, "a bed void fraction lies in (0, 1)");
}
}  // namespace detail

/// Archimedes (Galileo) number Ar = d^3 rho_f (rho_p - rho_f) g / mu^2 [-].
[[nodiscard]] inline double archimedes_number(const BedMaterials& m) {
  m.validate("archimedes_number");
  return m.d * m.d * m.d * m.rho_f * (m.rho_p - m.rho_f) * m.g / (m.mu * m.mu);
}

/// Ergun (1952, Chem. Eng. Prog. 48, 89-94) pressure gradient of a fixed bed [Pa/m]:
///   dp/L = 150 mu (1 - eps)^2 u / (eps^3 d^2) + 1.75 rho_f (1 - eps) u^2 / (eps^3 d).
[[nodiscard]] inline double ergun_pressure_gradient(double u, double eps, const BedMaterials& m) {
  m.validate("ergun_pressure_gradient");
  detail::check_void_fraction("ergun_pressure_gradient", eps);
  require_non_negative("ergun_pressure_gradient", "u", u, "m/s");
  const double phi = 1.0 - eps, e3 = eps * eps * eps;
  return 150.0 * m.mu * phi * phi * u / (e3 * m.d * m.d) + 1.75 * m.rho_f * phi * u * u / (e3 * m.d);
}

/// Pressure gradient a drag law predicts for a uniform fixed bed [Pa/m]. With the drag of the
/// law, F_d = K u_r on each of the n = (1 - eps) / V_p beads per volume at the interstitial slip
/// u_r = u / eps, and the fluid momentum balance of the coupling (model A: eps dp/dL = n F_d, the
/// rest of the fluid's push, V_p dp/dL per bead, is the pressure-gradient force):
///   dp/L = (1 - eps) K(eps, u / eps) u / (V_p eps^2).
/// For drag::Gidaspow's dense branch this is Ergun's equation exactly.
template <drag::DragLaw Law>
[[nodiscard]] double uniform_bed_pressure_gradient(const Law& law, double u, double eps, const BedMaterials& m) {
  m.validate("uniform_bed_pressure_gradient");
  detail::check_void_fraction("uniform_bed_pressure_gradient", eps);
  require_non_negative("uniform_bed_pressure_gradient", "u", u, "m/s");
  drag::DragInput in;
  in.d = m.d;
  in.u_r = Vec3(0.0, 0.0, u / eps);
  in.eps_f = eps;
  in.rho_f = m.rho_f;
  in.nu = m.mu / m.rho_f;
  return (1.0 - eps) * law.beta(in) * u / (drag::sphere_volume(m.d) * eps * eps);
}

/// Buoyant weight of the beads per unit column area [Pa]: V_s (rho_p - rho_f) g / A, the pressure
/// drop of a fully fluidised bed (wall friction and fluid wall shear neglected).
[[nodiscard]] inline double buoyant_weight_per_area(double solid_volume, double area, const BedMaterials& m) {
  m.validate("buoyant_weight_per_area");
  require_non_negative("buoyant_weight_per_area", "solid_volume", solid_volume, "m^3");
  require_positive("buoyant_weight_per_area", "area", area, "m^2");
  return solid_volume * (m.rho_p - m.rho_f) * m.g / area;
}

/// Wen & Yu (1966, Chem. Eng. Prog. Symp. Ser. 62(62), 100) minimum fluidisation Reynolds number
/// Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7 (Ergun's balance with their fitted eps_mf and shape terms).
[[nodiscard]] inline double wen_yu_re_mf(double ar) {
  require_positive("wen_yu_re_mf", "ar", ar, "");
  // sqrt(a^2 + x) - a written as x / (sqrt(a^2 + x) + a): no cancellation at small Ar
  const double x = 0.0408 * ar;
  return x / (std::sqrt(33.7 * 33.7 + x) + 33.7);
}
/// Wen & Yu's minimum fluidisation superficial velocity u_mf = Re_mf mu / (rho_f d) [m/s].
[[nodiscard]] inline double wen_yu_u_mf(const BedMaterials& m) {
  return wen_yu_re_mf(archimedes_number(m)) * m.mu / (m.rho_f * m.d);
}

/// Minimum fluidisation velocity from Ergun's equation at the bed's own void fraction eps_mf [m/s]:
/// the root u > 0 of ergun_pressure_gradient(u, eps_mf) = (1 - eps_mf)(rho_p - rho_f) g.
[[nodiscard]] inline double ergun_u_mf(double eps_mf, const BedMaterials& m) {
  m.validate("ergun_u_mf");
  detail::check_void_fraction("ergun_u_mf", eps_mf);
  const double phi = 1.0 - eps_mf, e3 = eps_mf * eps_mf * eps_mf;
  const double a = 1.75 * m.rho_f * phi / (e3 * m.d);             // [Pa s^2 / m^3]
  const double b = 150.0 * m.mu * phi * phi / (e3 * m.d * m.d);   // [Pa s / m^2]
  const double c = phi * (m.rho_p - m.rho_f) * m.g;               // [Pa / m]
  return 2.0 * c / (b + std::sqrt(b * b + 4.0 * a * c));          // stable form of (-b + sqrt(b^2 + 4ac)) / 2a
}

/// Terminal Reynolds number of one sphere, rho_f u_t d / mu, with the Schiller & Naumann (1933)
/// drag C_D = 24 / Re (1 + 0.15 Re^0.687) for Re <= 1000 and C_D = 0.44 above (the law the library's
/// drag::SchillerNaumann uses): the root of (3/4) C_D Re^2 = Ar, i.e. 18 Re (1 + 0.15 Re^0.687) = Ar
/// (bisection to round-off; the left side increases with Re).
[[nodiscard]] inline double terminal_reynolds(double ar) {
  require_positive("terminal_reynolds", "ar", ar, "");
  auto lhs = [](double re) { return 18.0 * re * (1.0 + 0.15 * std::pow(re, 0.687)); };
  if (ar >= lhs(1000.0)) return std::sqrt(ar / 0.33);  // Newton regime: (3/4) 0.44 Re^2 = Ar
  double lo = 0.0, hi = 1000.0;
  for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (lhs(mid) < ar ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
/// Terminal velocity of one sphere in an unbounded fluid [m/s] (terminal_reynolds).
[[nodiscard]] inline double terminal_velocity(const BedMaterials& m) {
  return terminal_reynolds(archimedes_number(m)) * m.mu / (m.rho_f * m.d);
}

/// Richardson & Zaki (1954, Trans. Instn Chem. Engrs 32, 35-53) expansion exponent n
/// of u = u_i eps^n from the terminal Reynolds number Re_t and the bead-to-column diameter ratio:
///   Re_t < 0.2        n = 4.65 + 19.5 d/D
///   0.2 <= Re_t < 1   n = (4.35 + 17.5 d/D) Re_t^-0.03
///   1 <= Re_t < 200   n = (4.45 + 18 d/D) Re_t^-0.1
///   200 <= Re_t < 500 n = 4.45 Re_t^-0.1
///   Re_t >= 500       n = 2.39
/// (the branches do not join exactly; the table is the paper's).
[[nodiscard]] inline double richardson_zaki_exponent(double re_t, double d_over_column) {
  require_positive("richardson_zaki_exponent", "re_t", re_t, "");
  require_in_range("richardson_zaki_exponent", "d_over_column", d_over_column, "", 0.0, Bound::closed, 0.2,
                   Bound::closed, "the correlation was fitted for d/D up to about 0.1");
  const double w = d_over_column;
  if (re_t < 0.2) return 4.65 + 19.5 * w;
  if (re_t < 1.0) return (4.35 + 17.5 * w) * std::pow(re_t, -0.03);
  if (re_t < 200.0) return (4.45 + 18.0 * w) * std::pow(re_t, -0.1);
  if (re_t < 500.0) return 4.45 * std::pow(re_t, -0.1);
  return 2.39;
}

/// Richardson & Zaki's law u = u_i eps^n with the column-wall intercept log10 u_i = log10 u_t - d/D.
struct RichardsonZaki {
  double n = 0.0;    ///< exponent [-]
  double u_i = 0.0;  ///< superficial velocity at eps -> 1 [m/s]
  /// Superficial velocity at void fraction @p eps [m/s].
  [[nodiscard]] double velocity(double eps) const {
    detail::check_void_fraction("RichardsonZaki::velocity", eps);
    return u_i * std::pow(eps, n);
  }
  /// Void fraction of the expanded bed at superficial velocity @p u [m/s] (u < u_i).
  [[nodiscard]] double void_fraction(double u) const {
    require_in_range("RichardsonZaki::void_fraction", "u", u, "m/s", 0.0, Bound::open, u_i, Bound::open,
                     "the expanded bed exists only below u_i (above it the beads are carried out)");
    return std::pow(u / u_i, 1.0 / n);
  }
};
/// The law for beads of @p m in a column of diameter (square: side) @p column [m].
[[nodiscard]] inline RichardsonZaki richardson_zaki(const BedMaterials& m, double column) {
  require_positive("richardson_zaki", "column", column, "m");
  const double re_t = terminal_reynolds(archimedes_number(m));
  const double u_t = re_t * m.mu / (m.rho_f * m.d);
  const double w = m.d / column;
  return RichardsonZaki{richardson_zaki_exponent(re_t, w), u_t * std::pow(10.0, -w)};
}

// ---- measures of a bed of spheres ----

/// Volume of the part of a sphere of radius @p r centred at @p c (along the axis) between the
/// planes @p lo and @p hi [m^3] (spherical segment: pi (r^2 z - z^3 / 3) between the cut heights).
[[nodiscard]] inline double sphere_slab_volume(double c, double r, double lo, double hi) noexcept {
  const double a = std::clamp(lo - c, -r, r), b = std::clamp(hi - c, -r, r);
  if (b <= a) return 0.0;
  auto prim = [r](double z) { return r * r * z - z * z * z / 3.0; };
  return pi * (prim(b) - prim(a));
}

/// Void fraction of the layer lo < x[axis] < hi of a column of cross-section @p area [m^2]
/// (exact sphere-segment volumes; assumes the spheres lie inside the cross-section, as they do
/// between the walls of a column).
[[nodiscard]] inline double layer_void_fraction(const Vec3Field& x, const ScalarField& r, int axis, double lo,
                                                double hi, double area) {
  require(axis >= 0 && axis < 3, "layer_void_fraction", "axis must be 0, 1 or 2");
  require(hi > lo, "layer_void_fraction", "the layer needs hi > lo");
  require_positive("layer_void_fraction", "area", area, "m^2");
  double v = 0.0;
  for (Index p = 0; p < x.cols(); ++p) v += sphere_slab_volume(x(axis, p), r[p], lo, hi);
  return 1.0 - v / (area * (hi - lo));
}

/// Solid fraction in @p bins equal layers between @p lo and @p hi along @p axis (exact segments).
[[nodiscard]] inline std::vector<double> solid_fraction_profile(const Vec3Field& x, const ScalarField& r, int axis,
                                                                double lo, double hi, int bins, double area) {
  require(axis >= 0 && axis < 3, "solid_fraction_profile", "axis must be 0, 1 or 2");
  require(hi > lo, "solid_fraction_profile", "the range needs hi > lo");
  require_in_range("solid_fraction_profile", "bins", bins, "", 1, Bound::closed, 1e7, Bound::closed);
  require_positive("solid_fraction_profile", "area", area, "m^2");
  const double w = (hi - lo) / bins;
  std::vector<double> phi(static_cast<std::size_t>(bins), 0.0);
  for (Index p = 0; p < x.cols(); ++p) {
    const double c = x(axis, p), rp = r[p];
    const int b0 = std::max(0, static_cast<int>(std::floor((c - rp - lo) / w)));
    const int b1 = std::min(bins - 1, static_cast<int>(std::floor((c + rp - lo) / w)));
    for (int b = b0; b <= b1; ++b)
      phi[static_cast<std::size_t>(b)] += sphere_slab_volume(c, rp, lo + b * w, lo + (b + 1) * w);
  }
  for (double& v : phi) v /= area * w;
  return phi;
}

/// Height of a bed above its base @p base along @p axis [m]: where the layer solid fraction (bins
/// of @p bin_width) last falls through half the bed's bulk solid fraction, the bulk being the
/// median bin below the top (the ragged surface then counts half, the usual visual height).
/// Returns 0 without particles.
[[nodiscard]] inline double bed_height(const Vec3Field& x, const ScalarField& r, int axis, double base, double area,
                                       double bin_width) {
  require_positive("bed_height", "bin_width", bin_width, "m");
  if (x.cols() == 0) return 0.0;
  double top = base;
  for (Index p = 0; p < x.cols(); ++p) top = std::max(top, x(axis, p) + r[p]);
  const int bins = std::max(1, static_cast<int>(std::ceil((top - base) / bin_width)));
  const std::vector<double> phi = solid_fraction_profile(x, r, axis, base, base + bins * bin_width, bins, area);
  std::vector<double> sorted = phi;
  std::nth_element(sorted.begin(), sorted.begin() + bins / 2, sorted.end());
  const double half = 0.5 * sorted[static_cast<std::size_t>(bins / 2)];
  for (int b = bins - 1; b >= 0; --b) {
    if (phi[static_cast<std::size_t>(b)] < half) continue;
    // bin b is the last at or above half: interpolate between its centre and the next one up
    const double c = base + (b + 0.5) * bin_width;
    if (b == bins - 1) return c + 0.5 * bin_width - base;
    const double p0 = phi[static_cast<std::size_t>(b)], p1 = phi[static_cast<std::size_t>(b + 1)];
    return c + bin_width * (p0 - half) / (p0 - p1) - base;
  }
  return 0.0;
}

/// Void fraction against the distance from the nearest side wall of a rectangular column whose
/// cross-section spans [lo, hi] in the two axes other than @p axis, over the layer
/// @p layer_lo < x[axis] < @p layer_hi: bins of @p bin_width from the wall inwards. Sampled on a
/// lattice of spacing @p spacing (an approximation: each point counts as solid or fluid; the error
/// of a bin falls with its number of points, ~1e-2 at 2e4 points).
struct WallProfile {
  std::vector<double> distance;      ///< bin centres [m]
  std::vector<double> void_fraction; ///< [-]
  std::vector<long long> samples;    ///< lattice points per bin
};
[[nodiscard]] inline WallProfile wall_void_fraction_profile(const Vec3Field& x, const ScalarField& r, int axis,
                                                            const Vec3& lo, const Vec3& hi, double layer_lo,
                                                            double layer_hi, double bin_width, double spacing) {
  constexpr std::string_view o = "wall_void_fraction_profile";
  require(axis >= 0 && axis < 3, o, "axis must be 0, 1 or 2");
  require(layer_hi > layer_lo, o, "the layer needs layer_hi > layer_lo");
  require_positive(o, "bin_width", bin_width, "m");
  require_positive(o, "spacing", spacing, "m");
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  require(hi[a1] > lo[a1] && hi[a2] > lo[a2], o, "the cross-section needs hi > lo");
  const double half_width = 0.5 * std::min(hi[a1] - lo[a1], hi[a2] - lo[a2]);
  const int bins = std::max(1, static_cast<int>(std::ceil(half_width / bin_width)));
  const Index n1 = static_cast<Index>((hi[a1] - lo[a1]) / spacing), n2 = static_cast<Index>((hi[a2] - lo[a2]) / spacing),
              n0 = static_cast<Index>((layer_hi - layer_lo) / spacing);
  require(n0 >= 1 && n1 >= 1 && n2 >= 1, o, "spacing must be smaller than the layer and the cross-section");
  // bucket the spheres into slabs along the axis so each lattice plane tests only nearby spheres
  std::vector<std::vector<Index>> slab(static_cast<std::size_t>(n0));
  for (Index p = 0; p < x.cols(); ++p) {
    const Index k0 = std::max<Index>(0, static_cast<Index>(std::floor((x(axis, p) - r[p] - layer_lo) / spacing - 0.5)));
    const Index k1 = std::min<Index>(n0 - 1, static_cast<Index>(std::floor((x(axis, p) + r[p] - layer_lo) / spacing)));
    for (Index k = k0; k <= k1; ++k) slab[static_cast<std::size_t>(k)].push_back(p);
  }
  std::vector<long long> solid(static_cast<std::size_t>(bins), 0), total(static_cast<std::size_t>(bins), 0);
  std::vector<char> mask(static_cast<std::size_t>(n1 * n2));
  for (Index k = 0; k < n0; ++k) {
    const double ya = layer_lo + (k + 0.5) * spacing;
    std::fill(mask.begin(), mask.end(), 0);
    for (Index p : slab[static_cast<std::size_t>(k)]) {
      const double dz = ya - x(axis, p), rr2 = r[p] * r[p] - dz * dz;
      if (rr2 <= 0.0) continue;
      const double rc = std::sqrt(rr2);
      const Index i0 = std::max<Index>(0, static_cast<Index>(std::ceil((x(a1, p) - rc - lo[a1]) / spacing - 0.5)));
      const Index i1 = std::min<Index>(n1 - 1, static_cast<Index>(std::floor((x(a1, p) + rc - lo[a1]) / spacing - 0.5)));
      for (Index i = i0; i <= i1; ++i) {
        const double da = lo[a1] + (i + 0.5) * spacing - x(a1, p), rj2 = rr2 - da * da;
        if (rj2 < 0.0) continue;
        const double rj = std::sqrt(rj2);
        const Index j0 = std::max<Index>(0, static_cast<Index>(std::ceil((x(a2, p) - rj - lo[a2]) / spacing - 0.5)));
        const Index j1 = std::min<Index>(n2 - 1, static_cast<Index>(std::floor((x(a2, p) + rj - lo[a2]) / spacing - 0.5)));
        for (Index j = j0; j <= j1; ++j) mask[static_cast<std::size_t>(i * n2 + j)] = 1;
      }
    }
    for (Index i = 0; i < n1; ++i)
      for (Index j = 0; j < n2; ++j) {
        const double u = lo[a1] + (i + 0.5) * spacing, v = lo[a2] + (j + 0.5) * spacing;
        const double dw = std::min({u - lo[a1], hi[a1] - u, v - lo[a2], hi[a2] - v});
        const int b = std::min(bins - 1, static_cast<int>(dw / bin_width));
        ++total[static_cast<std::size_t>(b)];
        solid[static_cast<std::size_t>(b)] += mask[static_cast<std::size_t>(i * n2 + j)];
      }
  }
  WallProfile w;
  for (int b = 0; b < bins; ++b) {
    if (total[static_cast<std::size_t>(b)] == 0) continue;
    w.distance.push_back((b + 0.5) * bin_width);
    w.void_fraction.push_back(1.0 - double(solid[static_cast<std::size_t>(b)]) / double(total[static_cast<std::size_t>(b)]));
    w.samples.push_back(total[static_cast<std::size_t>(b)]);
  }
  return w;
}

/// Minimum fluidisation velocity from a measured pressure-drop curve (the usual reading of a
/// defluidisation curve): the fixed-bed branch dp = a u + b u^2 (least squares over the points with
/// dp below @p fixed_fraction of the plateau) meets the fluidised plateau @p plateau [Pa].
/// Needs at least two fixed-bed points; returns the u [m/s] where a u + b u^2 = plateau.
[[nodiscard]] inline double u_mf_from_curve(const std::vector<double>& u, const std::vector<double>& dp, double plateau,
                                            double fixed_fraction = 0.6) {
  constexpr std::string_view o = "u_mf_from_curve";
  require(u.size() == dp.size(), o, "u and dp must have the same length");
  require_positive(o, "plateau", plateau, "Pa");
  require_in_range(o, "fixed_fraction", fixed_fraction, "", 0.0, Bound::open, 1.0, Bound::open);
  // normal equations of dp = a u + b u^2
  double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
  int n = 0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    if (!(u[k] > 0.0) || !(dp[k] < fixed_fraction * plateau) || !std::isfinite(dp[k])) continue;
    const double x1 = u[k], x2 = u[k] * u[k];
    s11 += x1 * x1, s12 += x1 * x2, s22 += x2 * x2, r1 += x1 * dp[k], r2 += x2 * dp[k];
    ++n;
  }
  require(n >= 2, o, "fewer than two fixed-bed points (u > 0, dp below fixed_fraction x plateau)");
  const double det = s11 * s22 - s12 * s12;
  require(std::abs(det) > 1e-300, o, "the fixed-bed points do not determine a u + b u^2 (all at one velocity)");
  const double a = (r1 * s22 - r2 * s12) / det, b = (s11 * r2 - s12 * r1) / det;
  require(a > 0.0 || b > 0.0, o, "the fixed-bed fit does not rise with u");
  const double disc = a * a + 4.0 * b * plateau;
  require(disc >= 0.0 && a + std::sqrt(disc) > 0.0, o, "the fixed-bed fit never reaches the plateau");
  return 2.0 * plateau / (a + std::sqrt(disc));  // root of b u^2 + a u - plateau, stable for b -> 0
}

}  // namespace cfddem::analysis

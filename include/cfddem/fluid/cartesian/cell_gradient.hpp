// SPDX-License-Identifier: MIT
/// @file cell_gradient.hpp  The cell-centred gradients of the Cartesian solvers: the Gauss linear
/// gradient of a cell scalar, the point queries' face-difference gradient, and OpenFOAM's
/// cellLimited limiter on either (docs/fluid.md, "Cell-limited gradients").
///
/// Cells are cubes of edge h; the six sides of a cell are numbered -x, +x, -y, +y, -z, +z (side s
/// lies on axis s / 2, on the upper side when s is odd), so x_f - x_P = (h/2) (+-1) e_(s/2).
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cfddem::fluid {

/// The limiter on the cell gradients (OpenFOAM's gradSchemes entry).
enum class GradientLimiter : std::uint8_t {
  none,          ///< the base gradient as it is ("Gauss linear")
  cell_limited,  ///< OpenFOAM's "cellLimited Gauss linear k" (minmod form), cell_limited_factor
};

/// Throws InvalidArgument unless @p limiter is one of GradientLimiter's values and the coefficient
/// @p k lies in [0, 1] (the range OpenFOAM's cellLimitedGrad accepts); @p owner names the Params.
inline void validate_gradient_limiter(std::string_view owner, GradientLimiter limiter, double k) {
  require(limiter == GradientLimiter::none || limiter == GradientLimiter::cell_limited, owner,
          "gradient_limiter = " + std::to_string(static_cast<int>(limiter)) + " is not a GradientLimiter (none or cell_limited)");
  require_in_range(owner, "limiter_coefficient", k, "", 0.0, Bound::closed, 1.0, Bound::closed,
                   "cellLimited's k: 1 keeps face values within the neighbours' range, 0 does not limit");
}

/// OpenFOAM's cellLimited factor of one cell for one scalar phi (cellLimitedGrad.C and
/// cellLimitedGrad.H, minmod gradient limiter, OpenFOAM-dev src/finiteVolume/finiteVolume/
/// gradSchemes/limitedGradSchemes/cellLimitedGrad): with max and min over the cell and the six side
/// values @p nb (the neighbour cell's phi across an interior face, the boundary face value across a
/// boundary face), dmax = max - phi_P, dmin = min - phi_P, both widened by (1/k - 1)(dmax - dmin)
/// when k < 1, the factor is the smallest over the six faces of
///   min(1, dmax / d)  for d > 1e-15,   min(1, dmin / d)  for d < -1e-15,   1 otherwise,
/// d = g . (x_f - x_P) the change extrapolated from the centre to the face (OpenFOAM's `small`,
/// an absolute threshold in phi's unit, as there). k < 1e-15 returns 1 (no limiting, as
/// OpenFOAM's calcGrad). The limited gradient is factor * g: its face extrapolations stay within
/// [min, max] for k = 1.
[[nodiscard]] inline double cell_limited_factor(double phi_p, const std::array<double, 6>& nb, const Vec3& g, double h,
                                                double k) noexcept {
  constexpr double small = 1e-15;
  if (k < small) return 1.0;
  double mx = phi_p, mn = phi_p;
  for (double v : nb) {
    mx = std::max(mx, v);
    mn = std::min(mn, v);
  }
  double dmax = mx - phi_p, dmin = mn - phi_p;
  if (k < 1.0) {
    const double widen = (1.0 / k - 1.0) * (dmax - dmin);
    dmax += widen;
    dmin -= widen;
  }
  double factor = 1.0;
  for (int s = 0; s < 6; ++s) {
    const double d = (s & 1 ? 0.5 : -0.5) * h * g[s / 2];
    if (d > small) factor = std::min(factor, std::min(dmax / d, 1.0));
    else if (d < -small) factor = std::min(factor, std::min(dmin / d, 1.0));
  }
  return factor;
}

/// The velocity gradient @p g (g(i, j) = dU_i / dx_j) limited as OpenFOAM limits a vector field's
/// gradient (cellLimitedGrad.C, limitGradient for a vector limiter): one factor per velocity
/// component U_i, from cell_limited_factor over U_i's side values and row i of g, multiplying row i.
/// @p nb holds the six side values of U.
[[nodiscard]] inline Eigen::Matrix3d cell_limited_velocity_gradient(const Eigen::Matrix3d& g, const Vec3& u_p,
                                                                    const std::array<Vec3, 6>& nb, double h, double k) noexcept {
  Eigen::Matrix3d r = g;
  for (int i = 0; i < 3; ++i) {
    std::array<double, 6> v{};
    for (std::size_t s = 0; s < 6; ++s) v[s] = nb[s][i];
    r.row(i) *= cell_limited_factor(u_p[i], v, g.row(i).transpose(), h, k);
  }
  return r;
}

/// What a cell side offers a cell-centred scalar such as the pressure.
enum class SideKind : std::uint8_t {
  interior,       ///< a face to a fluid neighbour: its cell value
  zero_gradient,  ///< a boundary face with value phi_P (walls and inlets for p)
  fixed_zero,     ///< a boundary face with value 0 (outlets for p)
};

/// The gradients of one cell-centred scalar over a solver's fluid cells: the Gauss linear gradient
/// (face values: the two-cell mean inside, phi_P on zero-gradient sides, 0 on fixed-zero sides) and
/// the queries' face-difference gradient, each with the limiter chosen at setup. Cell q's six side
/// kinds and neighbours are rows 6q to 6q + 5 of the tables given to setup.
class CellGradients {
 public:
  /// @p kinds and @p nb: per cell side (6 per cell, in side order) its kind and the index (into
  /// the field the gradients read) of the neighbour, or of the cell itself where there is none.
  void setup(std::vector<SideKind> kinds, std::vector<std::int32_t> nb, double h, GradientLimiter limiter, double k) {
    kind_ = std::move(kinds);
    nb_ = std::move(nb);
    h_ = h;
    limiter_ = limiter;
    k_ = k;
    cs_.assign(kind_.size(), 1.0);
    cn_.assign(kind_.size(), 0.0);
    for (std::size_t s = 0; s < kind_.size(); ++s) {
      if (kind_[s] == SideKind::interior) cs_[s] = cn_[s] = 0.5;
      if (kind_[s] == SideKind::fixed_zero) cs_[s] = 0.0;
    }
  }

  /// Gauss linear gradient of @p p at cell q into g[3q, 3q + 3), limited as set up.
  void gauss(const double* p, std::size_t q, double* g) const noexcept {
    // branch-free face values p_f = cs p_P + cn p_N: (1/2, 1/2) inside, (1, 0) on zero-gradient
    // sides, (0, 0) on fixed-zero sides; 0.5 pp + 0.5 pn is 0.5 (pp + pn) exactly
    const double pp = p[q];
    const double* cs = &cs_[6 * q];
    const double* cn = &cn_[6 * q];
    const std::int32_t* nq = &nb_[6 * q];
    for (std::size_t ax = 0; ax < 3; ++ax) {
      const double pf0 = cs[2 * ax] * pp + cn[2 * ax] * p[nq[2 * ax]];
      const double pf1 = cs[2 * ax + 1] * pp + cn[2 * ax + 1] * p[nq[2 * ax + 1]];
      g[3 * q + ax] = (pf1 - pf0) / h_;
    }
    if (limiter_ == GradientLimiter::none) return;
    const double f = cell_limited_factor(pp, side_values(p, q, q), Vec3(g[3 * q], g[3 * q + 1], g[3 * q + 2]), h_, k_);
    for (std::size_t ax = 0; ax < 3; ++ax) g[3 * q + ax] *= f;
  }

  /// The queries' gradient of @p p at cell q, whose own value is p[own]: per axis the mean of the
  /// face differences available, (p_N - p_P)/h across interior sides and (0 - p_P)/(h/2) across
  /// fixed-zero sides, none across zero-gradient sides (0 when neither side offers one). Linear p
  /// is reproduced up to walls; limited as set up.
  [[nodiscard]] Vec3 face_difference(const double* p, std::size_t q, std::size_t own) const noexcept {
    const double pp = p[own];
    Vec3 g;
    for (std::size_t ax = 0; ax < 3; ++ax) {
      double gsum = 0.0;
      int gn = 0;
      for (std::size_t up = 0; up < 2; ++up) {
        const std::size_t s = 6 * q + 2 * ax + up;
        const double sg = up ? 1.0 : -1.0;
        if (kind_[s] == SideKind::interior) {
          gsum += sg * (p[nb_[s]] - pp) / h_;
          ++gn;
        } else if (kind_[s] == SideKind::fixed_zero) {
          gsum += sg * (0.0 - pp) / (0.5 * h_);
          ++gn;
        }
      }
      g[static_cast<Index>(ax)] = gn > 0 ? gsum / gn : 0.0;
    }
    if (limiter_ == GradientLimiter::none) return g;
    return cell_limited_factor(pp, side_values(p, q, own), g, h_, k_) * g;
  }

  [[nodiscard]] GradientLimiter limiter() const noexcept { return limiter_; }
  [[nodiscard]] double coefficient() const noexcept { return k_; }

 private:
  /// The six side values of cell q for the limiter: the neighbour's p, p_P, or 0.
  [[nodiscard]] std::array<double, 6> side_values(const double* p, std::size_t q, std::size_t own) const noexcept {
    std::array<double, 6> v{};
    for (std::size_t s = 0; s < 6; ++s) {
      const auto kind = kind_[6 * q + s];
      v[s] = kind == SideKind::interior ? p[nb_[6 * q + s]] : kind == SideKind::zero_gradient ? p[own] : 0.0;
    }
    return v;
  }

  std::vector<SideKind> kind_;
  std::vector<std::int32_t> nb_;
  std::vector<double> cs_, cn_;  ///< Gauss face-value weights of p_P and p_N per side
  double h_ = 1.0;
  GradientLimiter limiter_ = GradientLimiter::none;
  double k_ = 1.0;
};

}  // namespace cfddem::fluid

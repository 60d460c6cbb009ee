// SPDX-License-Identifier: MIT
/// @file constant_diffusion.hpp  Helmholtz filter f - L^2 lap f = f0 on the structured cells.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/models/smoothing/concepts.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace cfddem::smoothing {

/// Constant-diffusion smoothing (CFDEMcoupling constDiffSmoothing, MODEL.md 7.1): one implicit Euler
/// step of diffusion with D = L^2 / dt is the screened-Poisson (Helmholtz) filter
///   f - L^2 lap f = f0,   1D kernel exp(-|x|/L) / (2L),
/// discretised with the 7-point finite-volume stencil on the fluid cells, zero-gradient at the grid
/// boundary and at solid cells. Row c: V_c f_c + L^2 sum_faces (A/dx)(f_c - f_nb) = V_c f0_c.
/// Properties (exact for the discrete system): the columns sum to V, so sum_c V_c f_c is conserved;
/// the matrix is an M-matrix with A 1 = V, so f is a convex combination of f0 and stays within
/// [min f0, max f0] (eps_f stays in [eps_min, 1] without a clamp). smooth_bounded() still clamps to
/// [lo, hi] to remove the solver's round-off and reports the largest correction in last_clamp().
/// Solver: conjugate gradients with Jacobi preconditioner to a relative residual `tolerance`; work
/// vectors are sized on the first call and reused (no allocation per call for a fixed grid).
/// Throws NumericalError if it does not converge within max_iterations.
class ConstantDiffusion {
 public:
  static constexpr std::string_view name = "constant_diffusion";
  struct Params {
    double length = 0.0;        ///< smoothing length L [m] (0: identity)
    double tolerance = 1e-12;   ///< relative residual of the CG solve [-]
    int max_iterations = 1000;  ///< CG iteration limit
    void validate() const {
      require_non_negative("ConstantDiffusion::Params", "length", length, "m",
                           "use 0 for no smoothing; CFDEMcoupling advises L below the mean particle diameter");
      require_in_range("ConstantDiffusion::Params", "tolerance", tolerance, "", 0.0, Bound::open, 1e-2, Bound::closed);
      require(max_iterations > 0, "ConstantDiffusion::Params", "max_iterations must be positive");
    }
  };
  ConstantDiffusion() : ConstantDiffusion(Params{}) {}
  explicit ConstantDiffusion(const Params& p) : p_(p) { p_.validate(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }
  /// CG iterations of the last solve.
  [[nodiscard]] int last_iterations() const noexcept { return iterations_; }
  /// Largest change smooth_bounded's clamp made in its last call.
  [[nodiscard]] double last_clamp() const noexcept { return clamp_; }

  void smooth(const StructuredCells& g, ScalarField& f) {
    CFDDEM_ASSERT(f.size() == g.size());
    if (p_.length == 0.0) return;
    solve(g, f.data());
  }
  void smooth(const StructuredCells& g, Vec3Field& v) {
    CFDDEM_ASSERT(v.cols() == g.size());
    if (p_.length == 0.0) return;
    if (comp_.size() != g.size()) comp_.resize(g.size());
    for (Index a = 0; a < 3; ++a) {
      comp_ = v.row(a).transpose();
      solve(g, comp_.data());
      v.row(a) = comp_.transpose();
    }
  }
  void smooth_bounded(const StructuredCells& g, ScalarField& f, double lo, double hi) {
    smooth(g, f);
    clamp_ = 0.0;
    for (Index c = 0; c < f.size(); ++c) {
      const double b = std::clamp(f[c], lo, hi);
      clamp_ = std::max(clamp_, std::abs(b - f[c]));
      f[c] = b;
    }
  }

 private:
  // y = A x on fluid cells. Solid cells are not unknowns: y = 0 there, and since their residual and
  // preconditioner entries are 0 too, CG never changes them (and they do not distort the norms).
  void apply(const StructuredCells& g, const double* x, double* y) const {
    const Index nx = g.n[0], ny = g.n[1], nz = g.n[2];
    const double l2 = p_.length * p_.length;
    const double cx = l2 * g.h[1] * g.h[2] / g.h[0], cy = l2 * g.h[0] * g.h[2] / g.h[1], cz = l2 * g.h[0] * g.h[1] / g.h[2];
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < nz; ++k)
      for (Index j = 0; j < ny; ++j)
        for (Index i = 0; i < nx; ++i) {
          const Index c = g.flat(i, j, k);
          if (!g.is_fluid(c)) {
            y[c] = 0.0;
            continue;
          }
          double s = g.cell_volume(c) * x[c];
          const double xc = x[c];
          auto face = [&](Index ii, Index jj, Index kk, double coef) {
            if (!g.inside(ii, jj, kk)) return;
            const Index nb = g.flat(ii, jj, kk);
            if (g.is_fluid(nb)) s += coef * (xc - x[nb]);
          };
          face(i - 1, j, k, cx);
          face(i + 1, j, k, cx);
          face(i, j - 1, k, cy);
          face(i, j + 1, k, cy);
          face(i, j, k - 1, cz);
          face(i, j, k + 1, cz);
          y[c] = s;
        }
  }
  double diagonal(const StructuredCells& g, Index i, Index j, Index k) const {
    const double l2 = p_.length * p_.length;
    const double cf[3] = {l2 * g.h[1] * g.h[2] / g.h[0], l2 * g.h[0] * g.h[2] / g.h[1], l2 * g.h[0] * g.h[1] / g.h[2]};
    const Index c = g.flat(i, j, k);
    double d = g.cell_volume(c);
    const Index nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
    for (int q = 0; q < 6; ++q) {
      if (g.inside(nb[q][0], nb[q][1], nb[q][2]) && g.is_fluid(g.flat(nb[q][0], nb[q][1], nb[q][2]))) d += cf[q / 2];
    }
    return d;
  }

  // Solves A f = V f0 in place (f holds f0 on entry).
  void solve(const StructuredCells& g, double* f) {
    const Index n = g.size();
    if (r_.size() != n) {
      r_.resize(n);
      z_.resize(n);
      p_dir_.resize(n);
      q_.resize(n);
      inv_diag_.resize(n);
    }
    for (Index k = 0; k < g.n[2]; ++k)
      for (Index j = 0; j < g.n[1]; ++j)
        for (Index i = 0; i < g.n[0]; ++i) {
          const Index c = g.flat(i, j, k);
          inv_diag_[c] = g.is_fluid(c) ? 1.0 / diagonal(g, i, j, k) : 0.0;
        }
    // b = V f0; start from x = f0 (already close for small L): r = b - A f0.
    apply(g, f, q_.data());
    double bnorm = 0.0;
    for (Index c = 0; c < n; ++c) {
      const double b = g.is_fluid(c) ? g.cell_volume(c) * f[c] : 0.0;
      bnorm += b * b;
      r_[c] = b - q_[c];
    }
    bnorm = std::sqrt(bnorm);
    iterations_ = 0;
    if (bnorm == 0.0) return;
    z_ = r_.cwiseProduct(inv_diag_);
    p_dir_ = z_;
    double rz = r_.dot(z_);
    Eigen::Map<ScalarField> x(f, n);
    while (r_.norm() > p_.tolerance * bnorm) {
      if (++iterations_ > p_.max_iterations) {
        throw NumericalError("ConstantDiffusion: CG did not converge in " + std::to_string(p_.max_iterations) +
                             " iterations (relative residual " + std::to_string(r_.norm() / bnorm) + ")");
      }
      apply(g, p_dir_.data(), q_.data());
      const double alpha = rz / p_dir_.dot(q_);
      x += alpha * p_dir_;
      r_ -= alpha * q_;
      z_ = r_.cwiseProduct(inv_diag_);
      const double rz_new = r_.dot(z_);
      p_dir_ = z_ + (rz_new / rz) * p_dir_;
      rz = rz_new;
    }
  }

  Params p_;
  ScalarField r_, z_, p_dir_, q_, inv_diag_, comp_;
  int iterations_ = 0;
  double clamp_ = 0.0;
};
static_assert(SmoothingModel<ConstantDiffusion>);

}  // namespace cfddem::smoothing

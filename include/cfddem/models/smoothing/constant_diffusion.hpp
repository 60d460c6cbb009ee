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

/// Constant-diffusion smoothing (CFDEMcoupling constDiffSmoothing, docs/reference.md 7.1): one implicit Euler
/// step of diffusion with D = L^2 / dt is the screened-Poisson (Helmholtz) filter
///   f - L^2 lap f = f0,   1D kernel exp(-|x|/L) / (2L),
/// discretised with the 7-point finite-volume stencil on the fluid cells, zero-gradient at the grid
/// boundary and at solid cells. Row c: V_c f_c + L^2 sum_faces (A/dx)(f_c - f_nb) = V_c f0_c.
/// Properties (exact for the discrete system): the columns sum to V, so sum_c V_c f_c is conserved;
/// the matrix is an M-matrix with A 1 = V, so f is a convex combination of f0 and stays within
/// [min f0, max f0] (eps_f stays in [eps_min, 1] without a clamp). smooth_bounded() still clamps to
/// [lo, hi] to remove the solver's round-off and reports the largest correction in last_clamp().
/// Solver: conjugate gradients with Jacobi preconditioner to a relative residual `tolerance`, from
/// f0 or (warm start) from a given guess; work vectors are sized on the first call and reused (no
/// allocation per call for a fixed grid). a vector field's three components are solved together (one matrix sweep serves all three) and
/// last_iterations() is the iteration count of the slowest.
/// Throws NumericalError if it does not converge within max_iterations.
///
/// Reference-field smoothing (CFDEMcoupling smoothenReferenceField, used there for the cell particle
/// velocity U_s; docs/reference.md 7.1): the same step with a large source N (f0 - f) / dt in the cells
/// that hold a measured value (mask pin_c = N, else 0), i.e. row c
///   V_c (1 + pin_c) f_c + L^2 sum_faces (A/dx)(f_c - f_nb) = V_c (1 + pin_c) f0_c,
/// so measured cells keep f0 to about 1/N and the others take what diffuses from them (f0 there is
/// whatever the caller holds, 0 for an empty cell, which CFDEMcoupling also keeps in the right-hand
/// side). Not conservative (it is not meant to be): it fills, it does not redistribute.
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
    solve(g, f.data(), nullptr);
  }
  void smooth(const StructuredCells& g, Vec3Field& v) { smooth_components(g, v, nullptr); }
  void smooth_bounded(const StructuredCells& g, ScalarField& f, double lo, double hi) {
    smooth(g, f);
    clamp(f, lo, hi);
  }
  /// Warm starts: the same filters, with CG started from @p guess (the last coupling step's result,
  /// same size) instead of from f0. The answer is the same to the tolerance; fields that change
  /// little between coupling steps need fewer iterations.
  void smooth(const StructuredCells& g, ScalarField& f, const ScalarField& guess) {
    CFDDEM_ASSERT(f.size() == g.size() && guess.size() == g.size());
    if (p_.length == 0.0) return;
    solve(g, f.data(), guess.data());
  }
  void smooth(const StructuredCells& g, Vec3Field& v, const Vec3Field& guess) {
    CFDDEM_ASSERT(guess.cols() == v.cols());
    smooth_components(g, v, &guess);
  }
  void smooth_bounded(const StructuredCells& g, ScalarField& f, double lo, double hi, const ScalarField& guess) {
    smooth(g, f, guess);
    clamp(f, lo, hi);
  }
  /// Reference-field smoothing of a vector field (class comment): @p pin holds N in the cells whose
  /// value is measured and 0 elsewhere (CFDEMcoupling's N = 1e5); @p guess (or nullptr) warm-starts.
  void smooth_reference(const StructuredCells& g, Vec3Field& v, const ScalarField& pin, const Vec3Field* guess = nullptr) {
    CFDDEM_ASSERT(v.cols() == g.size() && pin.size() == g.size());
    CFDDEM_ASSERT(guess == nullptr || guess->cols() == v.cols());
    if (p_.length == 0.0) return;
    pin_ = pin.data();
    struct Unpin {
      const double*& p;
      ~Unpin() { p = nullptr; }
    } unpin{pin_};
    solve<3>(g, v.data(), guess ? guess->data() : nullptr);
  }

 private:
  // y = A x on fluid cells for K interleaved fields (x[K c + q] is field q in cell c). Solid cells
  // are not unknowns: y = 0 there, and since their residual and preconditioner entries are 0 too, CG
  // never changes them (and they do not distort the norms).
  template <int K>
  void apply(const StructuredCells& g, const double* x, double* y) const {
    const Index nx = g.n[0], ny = g.n[1], nz = g.n[2];
    const double l2 = p_.length * p_.length;
    const double cx = l2 * g.h[1] * g.h[2] / g.h[0], cy = l2 * g.h[0] * g.h[2] / g.h[1], cz = l2 * g.h[0] * g.h[1] / g.h[2];
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < nz; ++k)
      for (Index j = 0; j < ny; ++j)
        for (Index i = 0; i < nx; ++i) {
          const Index c = g.flat(i, j, k);
          double* yc = y + K * c;
          if (!g.is_fluid(c)) {
            for (int q = 0; q < K; ++q) yc[q] = 0.0;
            continue;
          }
          const double* xc = x + K * c;
          double s[K];
          const double v = g.cell_volume(c) * (pin_ ? 1.0 + pin_[c] : 1.0);
          for (int q = 0; q < K; ++q) s[q] = v * xc[q];
          auto face = [&](Index ii, Index jj, Index kk, double coef) {
            if (!g.inside(ii, jj, kk)) return;
            const Index nb = g.flat(ii, jj, kk);
            if (!g.is_fluid(nb)) return;
            const double* xn = x + K * nb;
            for (int q = 0; q < K; ++q) s[q] += coef * (xc[q] - xn[q]);
          };
          face(i - 1, j, k, cx);
          face(i + 1, j, k, cx);
          face(i, j - 1, k, cy);
          face(i, j + 1, k, cy);
          face(i, j, k - 1, cz);
          face(i, j, k + 1, cz);
          for (int q = 0; q < K; ++q) yc[q] = s[q];
        }
  }
  double diagonal(const StructuredCells& g, Index i, Index j, Index k) const {
    const double l2 = p_.length * p_.length;
    const double cf[3] = {l2 * g.h[1] * g.h[2] / g.h[0], l2 * g.h[0] * g.h[2] / g.h[1], l2 * g.h[0] * g.h[1] / g.h[2]};
    const Index c = g.flat(i, j, k);
    double d = g.cell_volume(c) * (pin_ ? 1.0 + pin_[c] : 1.0);
    const Index nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
    for (int q = 0; q < 6; ++q) {
      if (g.inside(nb[q][0], nb[q][1], nb[q][2]) && g.is_fluid(g.flat(nb[q][0], nb[q][1], nb[q][2]))) d += cf[q / 2];
    }
    return d;
  }

  void clamp(ScalarField& f, double lo, double hi) {
    clamp_ = 0.0;
    for (Index c = 0; c < f.size(); ++c) {
      const double b = std::clamp(f[c], lo, hi);
      clamp_ = std::max(clamp_, std::abs(b - f[c]));
      f[c] = b;
    }
  }
  void smooth_components(const StructuredCells& g, Vec3Field& v, const Vec3Field* guess) {
    CFDDEM_ASSERT(v.cols() == g.size());
    if (p_.length == 0.0) return;
    solve<3>(g, v.data(), guess ? guess->data() : nullptr);  // a 3 x n field is 3 interleaved fields
  }
  void solve(const StructuredCells& g, double* f, const double* x0) { solve<1>(g, f, x0); }

  // Solves A f_q = V f0_q for K interleaved fields in place (f holds f0 on entry), starting from x0
  // (nullptr: from f0): K independent conjugate-gradient iterations that share each matrix sweep.
  template <int K>
  void solve(const StructuredCells& g, double* f, const double* x0) {
    const Index n = g.size(), m = K * n;
    if (r_.size() < m) {  // sized for the largest K used (scalar and vector calls alternate)
      r_.resize(m);
      z_.resize(m);
      p_dir_.resize(m);
      q_.resize(m);
      b_.resize(m);
    }
    if (inv_diag_.size() != n) inv_diag_.resize(n);
    for (Index k = 0; k < g.n[2]; ++k)
      for (Index j = 0; j < g.n[1]; ++j)
        for (Index i = 0; i < g.n[0]; ++i) {
          const Index c = g.flat(i, j, k);
          inv_diag_[c] = g.is_fluid(c) ? 1.0 / diagonal(g, i, j, k) : 0.0;
        }
    double bnorm[K] = {}, rz[K] = {}, alpha[K] = {}, rn[K] = {};
    bool active[K];
    for (Index c = 0; c < n; ++c) {
      const bool fl = g.is_fluid(c);
      const double v = fl ? g.cell_volume(c) * (pin_ ? 1.0 + pin_[c] : 1.0) : 0.0;
      for (int q = 0; q < K; ++q) {
        const Index e = K * c + q;
        if (fl && !std::isfinite(f[e]))  // a NaN would poison every norm and stop the solve silently
          throw NumericalError("ConstantDiffusion: the field to smooth is " + std::to_string(f[e]) + " in fluid cell " +
                               std::to_string(c) + " (component " + std::to_string(q) + ")");
        b_[e] = fl ? v * f[e] : 0.0;  // solid cells are not unknowns: whatever they hold is not read
        bnorm[q] += b_[e] * b_[e];
        if (x0 != nullptr && fl) f[e] = x0[e];
      }
    }
    iterations_ = 0;
    bool any = false;
    for (int q = 0; q < K; ++q) {
      bnorm[q] = std::sqrt(bnorm[q]);
      active[q] = bnorm[q] > 0.0;
      any = any || active[q];
      if (bnorm[q] == 0.0)  // f0 = 0 on the fluid cells: so is the answer
        for (Index c = 0; c < n; ++c)
          if (g.is_fluid(c)) f[K * c + q] = 0.0;
    }
    if (!any) return;
    apply<K>(g, f, q_.data());
    for (Index e = 0; e < m; ++e) {
      r_[e] = b_[e] - q_[e];
      z_[e] = r_[e] * inv_diag_[e / K];
      p_dir_[e] = z_[e];
    }
    auto dots = [&](const ScalarField& a, const ScalarField& bb, double* out) {
      for (int q = 0; q < K; ++q) out[q] = 0.0;
      for (Index c = 0; c < n; ++c)
        for (int q = 0; q < K; ++q) out[q] += a[K * c + q] * bb[K * c + q];
    };
    dots(r_, z_, rz);
    dots(r_, r_, rn);
    auto converged = [&] {
      bool none = true;
      for (int q = 0; q < K; ++q) {
        active[q] = active[q] && std::sqrt(rn[q]) > p_.tolerance * bnorm[q];
        none = none && !active[q];
      }
      return none;
    };
    while (!converged()) {
      if (++iterations_ > p_.max_iterations) {
        double worst = 0.0;
        for (int q = 0; q < K; ++q)
          if (active[q]) worst = std::max(worst, std::sqrt(rn[q]) / bnorm[q]);
        throw NumericalError("ConstantDiffusion: CG did not converge in " + std::to_string(p_.max_iterations) +
                             " iterations (relative residual " + std::to_string(worst) + ")");
      }
      apply<K>(g, p_dir_.data(), q_.data());
      double pq[K];
      dots(p_dir_, q_, pq);
      for (int q = 0; q < K; ++q) alpha[q] = active[q] ? rz[q] / pq[q] : 0.0;
      double rz_new[K] = {};
      for (int q = 0; q < K; ++q) rn[q] = 0.0;
      for (Index c = 0; c < n; ++c)
        for (int q = 0; q < K; ++q) {
          const Index e = K * c + q;
          f[e] += alpha[q] * p_dir_[e];
          r_[e] -= alpha[q] * q_[e];
          z_[e] = r_[e] * inv_diag_[c];
          rz_new[q] += r_[e] * z_[e];
          rn[q] += r_[e] * r_[e];
        }
      for (int q = 0; q < K; ++q) {
        const double beta = active[q] ? rz_new[q] / rz[q] : 0.0;
        rz[q] = rz_new[q];
        for (Index c = 0; c < n; ++c) p_dir_[K * c + q] = z_[K * c + q] + beta * p_dir_[K * c + q];
      }
    }
  }

  Params p_;
  const double* pin_ = nullptr;  // reference-field weights during smooth_reference(), else none
  ScalarField r_, z_, p_dir_, q_, b_, inv_diag_;
  int iterations_ = 0;
  double clamp_ = 0.0;
};
static_assert(SmoothingModel<ConstantDiffusion>);

}  // namespace cfddem::smoothing

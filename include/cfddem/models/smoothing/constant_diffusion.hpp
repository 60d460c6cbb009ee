// SPDX-License-Identifier: MIT
/// @file constant_diffusion.hpp  Helmholtz filter f - L^2 lap f = f0 on the structured cells.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/models/smoothing/concepts.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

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
  /// Grids from this many cells solve with OpenMP (smaller ones: the fork costs more than it saves).
  static constexpr Index parallel_min_cells = 4000;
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
  /// Solves and CG iterations since construction (a vector field's three components count once).
  [[nodiscard]] long long solves() const noexcept { return solves_; }
  [[nodiscard]] long long total_iterations() const noexcept { return total_iterations_; }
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
  // y = A x on the fluid cells of plane k for K interleaved fields (x[K c + q] is field q in cell c).
  // Solid cells are not unknowns: y = 0 there, and since their residual and preconditioner entries
  // are 0 too, CG never changes them (and they do not distort the norms).
  template <int K>
  void apply_plane(const StructuredCells& g, const double* x, double* y, Index k) const {
    const Index nx = g.n[0], ny = g.n[1];
    const double l2 = p_.length * p_.length;
    const double cx = l2 * g.h[1] * g.h[2] / g.h[0], cy = l2 * g.h[0] * g.h[2] / g.h[1], cz = l2 * g.h[0] * g.h[1] / g.h[2];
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

  // The CG vector kernels over the cells [c0, c1) of one plane, with the plane's partial sums
  // (restrict pointers: the arrays never alias, which lets the compiler vectorise).
  template <int K>
  static void start_cells(Index c0, Index c1, const double* __restrict b, const double* __restrict q, const double* __restrict inv,
                          double* __restrict r, double* __restrict z, double* __restrict p, double* s_rz, double* s_rn) noexcept {
    for (Index c = c0; c < c1; ++c)
      for (int k = 0; k < K; ++k) {
        const Index e = K * c + k;
        r[e] = b[e] - q[e];
        z[e] = r[e] * inv[c];
        p[e] = z[e];
        s_rz[k] += r[e] * z[e];
        s_rn[k] += r[e] * r[e];
      }
  }
  template <int K>
  static void dot_cells(Index c0, Index c1, const double* __restrict a, const double* __restrict b, double* s) noexcept {
    for (Index c = c0; c < c1; ++c)
      for (int k = 0; k < K; ++k) s[k] += a[K * c + k] * b[K * c + k];
  }
  template <int K>
  static void update_cells(Index c0, Index c1, const double* alpha, const double* __restrict p, const double* __restrict q,
                           const double* __restrict inv, double* __restrict f, double* __restrict r, double* __restrict z,
                           double* s_rz, double* s_rn) noexcept {
    for (Index c = c0; c < c1; ++c)
      for (int k = 0; k < K; ++k) {
        const Index e = K * c + k;
        f[e] += alpha[k] * p[e];
        r[e] -= alpha[k] * q[e];
        z[e] = r[e] * inv[c];
        s_rz[k] += r[e] * z[e];
        s_rn[k] += r[e] * r[e];
      }
  }
  template <int K>
  static void direction_cells(Index c0, Index c1, const double* beta, const double* __restrict z, double* __restrict p) noexcept {
    for (Index c = c0; c < c1; ++c)
      for (int k = 0; k < K; ++k) p[K * c + k] = z[K * c + k] + beta[k] * p[K * c + k];
  }

  // Solves A f_q = V f0_q for K interleaved fields in place (f holds f0 on entry), starting from x0
  // (nullptr: from f0): K independent conjugate-gradient iterations that share each matrix sweep.
  // OpenMP (from parallel_min_cells cells): one parallel region per solve, the cells split by
  // z-planes; every dot product is summed per plane and the plane sums are added in plane order by
  // every thread, so the result is the same bit for bit for any thread count.
  template <int K>
  void solve(const StructuredCells& g, double* f, const double* x0) {
    const Index n = g.size(), m = K * n, nz = g.n[2], plane = g.n[0] * g.n[1];
    if (r_.size() < m) {  // sized for the largest K used (scalar and vector calls alternate)
      r_.resize(m);
      z_.resize(m);
      p_dir_.resize(m);
      q_.resize(m);
      b_.resize(m);
    }
    if (inv_diag_.size() != n) inv_diag_.resize(n);
    // per plane and field: [0] r.z, [1] r.r (or b.b, p.q), [2] the first non-finite element + 1 (0: none)
    part_.assign(static_cast<std::size_t>(3 * K * nz), 0.0);
    pq_part_.assign(static_cast<std::size_t>(K * nz), 0.0);
    auto at = [&](Index k, int q, int w) -> double& { return part_[static_cast<std::size_t>((k * K + q) * 3 + w)]; };
    // sums of one quantity over the planes, in plane order (the same in every thread)
    auto total = [&](int w, double* out) {
      for (int q = 0; q < K; ++q) out[q] = 0.0;
      for (Index k = 0; k < nz; ++k)
        for (int q = 0; q < K; ++q) out[q] += at(k, q, w);
    };
    auto plane_cells = [&](Index k) { return std::pair<Index, Index>{k * plane, (k + 1) * plane}; };
    const bool parallel = n >= parallel_min_cells;
    (void)parallel;
#pragma omp parallel for schedule(static) if (parallel)
    for (Index k = 0; k < nz; ++k) {
      for (Index j = 0; j < g.n[1]; ++j)
        for (Index i = 0; i < g.n[0]; ++i) {
          const Index c = g.flat(i, j, k);
          inv_diag_[c] = g.is_fluid(c) ? 1.0 / diagonal(g, i, j, k) : 0.0;
        }
      const auto [c0, c1] = plane_cells(k);
      for (Index c = c0; c < c1; ++c) {
        const bool fl = g.is_fluid(c);
        const double v = fl ? g.cell_volume(c) * (pin_ ? 1.0 + pin_[c] : 1.0) : 0.0;
        for (int q = 0; q < K; ++q) {
          const Index e = K * c + q;
          if (fl && !std::isfinite(f[e]) && at(k, q, 2) == 0.0) at(k, q, 2) = static_cast<double>(e) + 1.0;
          b_[e] = fl ? v * f[e] : 0.0;  // solid cells are not unknowns: whatever they hold is not read
          at(k, q, 1) += b_[e] * b_[e];
          if (x0 != nullptr && fl) f[e] = x0[e];
        }
      }
    }
    for (Index k = 0; k < nz; ++k)  // a NaN would poison every norm and stop the solve silently
      for (int q = 0; q < K; ++q)
        if (const double e1 = at(k, q, 2); e1 > 0.0) {
          const Index e = static_cast<Index>(e1) - 1;
          throw NumericalError("ConstantDiffusion: the field to smooth is " + std::to_string(b_[e]) + " in fluid cell " +
                               std::to_string(e / K) + " (component " + std::to_string(q) + ")");
        }
    double bnorm[K];
    total(1, bnorm);
    iterations_ = 0;
    bool any = false;
    for (int q = 0; q < K; ++q) {
      bnorm[q] = std::sqrt(bnorm[q]);
      any = any || bnorm[q] > 0.0;
      if (bnorm[q] == 0.0)  // f0 = 0 on the fluid cells: so is the answer
        for (Index c = 0; c < n; ++c)
          if (g.is_fluid(c)) f[K * c + q] = 0.0;
    }
    if (!any) return;
    ++solves_;
    int iterations = 0;
    bool diverged = false;
    double *R = r_.data(), *Z = z_.data(), *P = p_dir_.data(), *Q = q_.data();
    const double *B = b_.data(), *D = inv_diag_.data();
    double worst = 0.0;
#pragma omp parallel if (parallel)
    {
      // each thread holds the same scalars, computed from the same plane sums
      bool active[K];
      double rz[K], rn[K], alpha[K], beta[K], pq[K];
      for (int q = 0; q < K; ++q) active[q] = bnorm[q] > 0.0;
      // r = b - A f, z = D^-1 r, p = z
#pragma omp for schedule(static)
      for (Index k = 0; k < nz; ++k) {
        apply_plane<K>(g, f, Q, k);
        const auto [c0, c1] = plane_cells(k);
        double s_rz[K] = {}, s_rn[K] = {};
        start_cells<K>(c0, c1, B, Q, D, R, Z, P, s_rz, s_rn);
        for (int q = 0; q < K; ++q) {
          at(k, q, 0) = s_rz[q];
          at(k, q, 1) = s_rn[q];
        }
      }  // (implicit barrier: the sums are complete)
      total(0, rz);
      total(1, rn);
      int it = 0;
      for (;;) {
        bool none = true;
        for (int q = 0; q < K; ++q) {
          active[q] = active[q] && std::sqrt(rn[q]) > p_.tolerance * bnorm[q];
          none = none && !active[q];
        }
        if (none) break;
        if (++it > p_.max_iterations) {
#pragma omp master
          {
            diverged = true;
            for (int q = 0; q < K; ++q)
              if (active[q]) worst = std::max(worst, std::sqrt(rn[q]) / bnorm[q]);
          }
          break;
        }
        // q = A p, p.q
#pragma omp for schedule(static)
        for (Index k = 0; k < nz; ++k) {
          apply_plane<K>(g, P, Q, k);
          const auto [c0, c1] = plane_cells(k);
          double s[K] = {};
          dot_cells<K>(c0, c1, P, Q, s);
          for (int q = 0; q < K; ++q) pq_part_[static_cast<std::size_t>(k * K + q)] = s[q];
        }
        for (int q = 0; q < K; ++q) pq[q] = 0.0;
        for (Index k = 0; k < nz; ++k)
          for (int q = 0; q < K; ++q) pq[q] += pq_part_[static_cast<std::size_t>(k * K + q)];
        for (int q = 0; q < K; ++q) alpha[q] = active[q] ? rz[q] / pq[q] : 0.0;
        // f += alpha p, r -= alpha q, z = D^-1 r
#pragma omp for schedule(static)
        for (Index k = 0; k < nz; ++k) {
          const auto [c0, c1] = plane_cells(k);
          double s_rz[K] = {}, s_rn[K] = {};
          update_cells<K>(c0, c1, alpha, P, Q, D, f, R, Z, s_rz, s_rn);
          for (int q = 0; q < K; ++q) {
            at(k, q, 0) = s_rz[q];
            at(k, q, 1) = s_rn[q];
          }
        }
        double rz_new[K];
        total(0, rz_new);
        total(1, rn);
        for (int q = 0; q < K; ++q) {
          beta[q] = active[q] ? rz_new[q] / rz[q] : 0.0;
          rz[q] = rz_new[q];
        }
        // p = z + beta p (a converged field's p is not used again)
#pragma omp for schedule(static)
        for (Index k = 0; k < nz; ++k) {
          const auto [c0, c1] = plane_cells(k);
          direction_cells<K>(c0, c1, beta, Z, P);
        }
      }
#pragma omp master
      iterations = it;
    }
    iterations_ = diverged ? p_.max_iterations + 1 : iterations;
    total_iterations_ += iterations_;
    if (diverged)
      throw NumericalError("ConstantDiffusion: CG did not converge in " + std::to_string(p_.max_iterations) +
                           " iterations (relative residual " + std::to_string(worst) + ")");
  }

  Params p_;
  const double* pin_ = nullptr;  // reference-field weights during smooth_reference(), else none
  ScalarField r_, z_, p_dir_, q_, b_, inv_diag_;
  std::vector<double> part_, pq_part_;  // per-plane partial sums
  int iterations_ = 0;
  long long solves_ = 0, total_iterations_ = 0;
  double clamp_ = 0.0;
};
static_assert(SmoothingModel<ConstantDiffusion>);

}  // namespace cfddem::smoothing

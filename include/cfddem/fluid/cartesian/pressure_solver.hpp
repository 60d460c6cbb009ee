// SPDX-License-Identifier: MIT
/// @file pressure_solver.hpp  Conjugate gradients with a modified incomplete Cholesky (MIC(0))
/// preconditioner for the 7-point pressure matrix on the fluid cells of a Cartesian grid.
///
/// The matrix changes every time step (its coefficients carry 1/a_P of the momentum equation), so
/// the preconditioner must be cheap to rebuild: MIC(0) on the structured stencil needs one pass over
/// the cells and no allocation. It is the alternative to the default multigrid preconditioner
/// (multigrid.hpp): 3-4x more iterations, 1.4-2x more time per solve (bench/fluid, docs/fluid.md),
/// and 4.7-6.5x less time than Eigen's CG + IncompleteCholesky on the same systems.
/// Storage is allocated once at construction; solve() does not allocate.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace cfddem::fluid {

/// Loops over fewer cells or faces than this run serially: below it OpenMP's fork/join and barrier
/// cost exceeds the work. Measured on the shared 2-core machine: on the 16k-cell duct-cavity grid
/// two threads per loop ran 2.7x slower than one (duct_flow --threads 1 vs 2), so the fluid
/// stencils go parallel only on grids of roughly 50k cells and more.
inline constexpr Index parallel_min_work = 50000;

/// Symmetric positive (semi-)definite 7-point matrix on n unknowns numbered so that every
/// "upper" neighbour (+x, +y, +z) has a larger index than its cell (lexicographic order).
/// Row c: diag[c] p_c + sum_a upper_coef[3c+a] p_{upper[3c+a]} + (same for lower neighbours).
struct SevenPointMatrix {
  std::vector<double> diag;
  std::vector<double> upper_coef;     ///< off-diagonal value (<= 0) towards the +axis neighbour
  std::vector<std::int32_t> upper;    ///< index of the +axis neighbour, -1 when none
  void resize(Index n) {
    diag.assign(static_cast<std::size_t>(n), 0.0);
    upper_coef.assign(static_cast<std::size_t>(3 * n), 0.0);
    upper.assign(static_cast<std::size_t>(3 * n), -1);
  }
  [[nodiscard]] Index size() const noexcept { return static_cast<Index>(diag.size()); }
};

class PcgMic {
 public:
  struct Params {
    double tau = 0.97;           ///< MIC modification weight (0 = plain IC(0))
    int max_iterations = 2000;
  };
  PcgMic() = default;
  explicit PcgMic(Index n) : PcgMic(n, Params{}) {}
  PcgMic(Index n, const Params& p) : prm_(p) { resize(n); }

  void resize(Index n) {
    const auto s = static_cast<std::size_t>(n);
    precon_.assign(s, 0.0);
    r_.assign(s, 0.0);
    z_.assign(s, 0.0);
    d_.assign(s, 0.0);
    q_.assign(s, 0.0);
    lower_.assign(3 * s, -1);
  }

  /// Rebuilds the preconditioner for @p a (call after the coefficients change).
  void factor(const SevenPointMatrix& a) {
    const Index n = a.size();
    CFDDEM_ASSERT(static_cast<std::size_t>(n) == precon_.size());
    std::fill(lower_.begin(), lower_.end(), -1);
    for (Index c = 0; c < n; ++c)
      for (int ax = 0; ax < 3; ++ax) {
        const auto u = a.upper[static_cast<std::size_t>(3 * c + ax)];
        if (u >= 0) lower_[static_cast<std::size_t>(3 * u + ax)] = static_cast<std::int32_t>(c);
      }
    constexpr double sigma = 0.25;  // safety: fall back to the diagonal when the pivot collapses
    for (Index c = 0; c < n; ++c) {
      const auto sc = static_cast<std::size_t>(c);
      double e = a.diag[sc];
      for (int ax = 0; ax < 3; ++ax) {
        const auto l = lower_[3 * sc + static_cast<std::size_t>(ax)];
        if (l < 0) continue;
        const auto sl = static_cast<std::size_t>(l);
        const double alc = a.upper_coef[3 * sl + static_cast<std::size_t>(ax)] * precon_[sl];
        e -= alc * alc;
        double rest = 0.0;  // the other upper couplings of the lower neighbour (the MIC fill-in)
        for (int b = 0; b < 3; ++b)
          if (b != ax) rest += a.upper_coef[3 * sl + static_cast<std::size_t>(b)];
        e -= prm_.tau * a.upper_coef[3 * sl + static_cast<std::size_t>(ax)] * rest * precon_[sl] * precon_[sl];
      }
      if (e < sigma * a.diag[sc]) e = a.diag[sc];
      precon_[sc] = 1.0 / std::sqrt(e);
    }
  }

  /// Solves a x = b from the initial guess in x. Stops when max |b - a x| <= abs_tol or when the
  /// max-norm residual fell by rel_tol from its start. Returns the iteration count; throws
  /// NumericalError if max_iterations pass without convergence.
  int solve(const SevenPointMatrix& a, const double* b, double* x, double abs_tol, double rel_tol) {
    const Index n = a.size();
    apply_matrix(a, x, q_.data());
    double r0 = 0.0;
    for (Index c = 0; c < n; ++c) {
      const auto s = static_cast<std::size_t>(c);
      r_[s] = b[s] - q_[s];
      r0 = std::max(r0, std::abs(r_[s]));
    }
    const double target = std::max(abs_tol, rel_tol * r0);
    if (r0 <= target) return 0;
    precondition(a, r_.data(), z_.data());
    std::copy(z_.begin(), z_.end(), d_.begin());
    double rz = dot(r_.data(), z_.data(), n);
    for (int it = 1; it <= prm_.max_iterations; ++it) {
      apply_matrix(a, d_.data(), q_.data());
      const double dq = dot(d_.data(), q_.data(), n);
      if (!(dq > 0.0)) throw NumericalError("PcgMic::solve: matrix not positive definite (d.Ad = " +
                                            std::to_string(dq) + ") at iteration " + std::to_string(it));
      const double alpha = rz / dq;
      double rmax = 0.0;
#ifdef _OPENMP
#pragma omp parallel for reduction(max : rmax) schedule(static) if(static_cast<Index>(n) >= parallel_min_work)
#endif
      for (Index c = 0; c < n; ++c) {
        const auto s = static_cast<std::size_t>(c);
        x[s] += alpha * d_[s];
        r_[s] -= alpha * q_[s];
        rmax = std::max(rmax, std::abs(r_[s]));
      }
      if (rmax <= target) return it;
      precondition(a, r_.data(), z_.data());
      const double rz_new = dot(r_.data(), z_.data(), n);
      const double beta = rz_new / rz;
      rz = rz_new;
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(static_cast<Index>(n) >= parallel_min_work)
#endif
      for (Index c = 0; c < n; ++c) {
        const auto s = static_cast<std::size_t>(c);
        d_[s] = z_[s] + beta * d_[s];
      }
    }
    throw NumericalError("PcgMic::solve: no convergence in " + std::to_string(prm_.max_iterations) +
                         " iterations (target residual " + std::to_string(target) + ")");
  }

  /// y = a x.
  static void apply_matrix(const SevenPointMatrix& a, const double* x, double* y) {
    const Index n = a.size();
    // Row form needs the lower neighbours too; scatter would race, so gather through both links:
    // y_c = diag x_c + sum_upper a_cu x_u, then add the transposed part in a second pass.
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(static_cast<Index>(n) >= parallel_min_work)
#endif
    for (Index c = 0; c < n; ++c) {
      const auto s = static_cast<std::size_t>(c);
      double v = a.diag[s] * x[s];
      for (std::size_t ax = 0; ax < 3; ++ax) {
        const auto u = a.upper[3 * s + ax];
        if (u >= 0) v += a.upper_coef[3 * s + ax] * x[u];
      }
      y[s] = v;
    }
    for (Index c = 0; c < n; ++c) {  // lower part: serial scatter, cheap (3 reads per row)
      const auto s = static_cast<std::size_t>(c);
      for (std::size_t ax = 0; ax < 3; ++ax) {
        const auto u = a.upper[3 * s + ax];
        if (u >= 0) y[u] += a.upper_coef[3 * s + ax] * x[s];
      }
    }
  }

 private:
  void precondition(const SevenPointMatrix& a, const double* r, double* z) {
    const Index n = a.size();
    for (Index c = 0; c < n; ++c) {  // forward: L q = r
      const auto s = static_cast<std::size_t>(c);
      double t = r[s];
      for (std::size_t ax = 0; ax < 3; ++ax) {
        const auto l = lower_[3 * s + ax];
        if (l >= 0) {
          const auto sl = static_cast<std::size_t>(l);
          t -= a.upper_coef[3 * sl + ax] * precon_[sl] * z[sl];
        }
      }
      z[s] = t * precon_[s];
    }
    for (Index c = n; c-- > 0;) {  // backward: L^T z = q
      const auto s = static_cast<std::size_t>(c);
      double t = z[s];
      for (std::size_t ax = 0; ax < 3; ++ax) {
        const auto u = a.upper[3 * s + ax];
        if (u >= 0) t -= a.upper_coef[3 * s + ax] * precon_[s] * z[static_cast<std::size_t>(u)];
      }
      z[s] = t * precon_[s];
    }
  }
  /// x . y summed in at most 256 fixed blocks (in parallel), then over the blocks in order: the
  /// same bits for every thread count (an OpenMP reduction combines in arrival order). No allocation.
  static double dot(const double* x, const double* y, Index n) {
    constexpr Index max_blocks = 256;
    const Index block = std::max<Index>(4096, (n + max_blocks - 1) / max_blocks);
    const Index nb = (n + block - 1) / block;
    std::array<double, max_blocks> part{};
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(static_cast<Index>(n) >= parallel_min_work)
#endif
    for (Index b = 0; b < nb; ++b) {
      double s = 0.0;
      const Index end = std::min(n, (b + 1) * block);
      for (Index c = b * block; c < end; ++c) s += x[c] * y[c];
      part[static_cast<std::size_t>(b)] = s;
    }
    double s = 0.0;
    for (Index b = 0; b < nb; ++b) s += part[static_cast<std::size_t>(b)];
    return s;
  }

  Params prm_{};
  std::vector<double> precon_, r_, z_, d_, q_;
  std::vector<std::int32_t> lower_;
};

}  // namespace cfddem::fluid

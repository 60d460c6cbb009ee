// SPDX-License-Identifier: MIT
/// @file multigrid.hpp  Conjugate gradients preconditioned by one V-cycle of geometric
/// aggregation multigrid (2x2x2 cell boxes, Galerkin coarse operators with piecewise-constant
/// transfer, symmetric Gauss-Seidel smoothing), for the 7-point pressure matrix on a masked grid.
///
/// The alternative to PcgMic measured in bench/fluid (docs/fluid.md gives the numbers). The
/// hierarchy's structure is built once (setup); update() recomputes the coarse coefficients for a
/// new fine matrix without allocating; solve() does not allocate. Params::fast selects branch-free
/// kernels, Params::kcycle (with fast) the K-cycle with flexible CG (CollocatedPiso uses both), and
/// solve_normalised() OpenFOAM's normalised-residual stopping rule.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/fluid/cartesian/pressure_solver.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cfddem::fluid {

class PcgMultigrid {
 public:
  struct Params {
    int max_iterations = 2000;
    int coarsest_size = 64;        ///< stop coarsening below this many unknowns
    int coarsest_sweeps = 20;      ///< symmetric Gauss-Seidel sweeps on the coarsest level
    double coarse_scale = 1.0 / 1.8;  ///< Galerkin operators of piecewise-constant aggregation are too stiff
    /// Branch-free kernels: six padded neighbour links per unknown (absent links point at a zero
    /// slot), the weights link / diag and the inverse diagonal, the Gauss-Seidel update with the
    /// x-link the sweep has just written kept in a register and applied last (the default sweep is
    /// bound by the latency of a division and four dependent subtractions per unknown), the forward
    /// sweep from zero and the residual after it over the lower / upper links only, the V-cycle in
    /// place, the product in one gather pass, four partial sums and maxima. The same preconditioner
    /// and stopping rule with a different rounding, so the iterates differ at round-off level
    /// (requires setup() after construction, as always); false keeps the original kernels bit for
    /// bit (fluid::Piso). CollocatedPiso uses true: 1.4-1.55x less time per step (docs/fluid.md).
    bool fast = false;
    /// With fast: K-cycle (Notay and Vassilevski 2008): on every level below the finest except the
    /// coarsest, the coarse correction is accelerated by up to two Krylov (conjugate-gradient)
    /// steps, each preconditioned by the cycle of the next level, instead of one plain visit. The
    /// preconditioner is then nonlinear, so the outer conjugate gradients use the flexible beta
    /// (Polak-Ribiere form, FCG(1)).
    bool kcycle = false;
    double kcycle_tol = 0.25;  ///< one Krylov step suffices when it reduces the coarse residual by this factor
  };
  PcgMultigrid() : PcgMultigrid(Params{}) {}
  explicit PcgMultigrid(const Params& p) : prm_(p) {}

  /// Builds the hierarchy for unknowns at integer cell coordinates @p ijk (level 0 order) whose
  /// upper neighbours are given by @p a.upper (the structure of the fine matrix).
  void setup(const std::vector<std::array<Index, 3>>& ijk, const SevenPointMatrix& a) {
    levels_.clear();
    levels_.emplace_back();
    levels_[0].a = a;
    levels_[0].ijk = ijk;
    while (levels_.back().a.size() > prm_.coarsest_size && levels_.size() < 12) {
      Level& f = levels_.back();
      const Index n = f.a.size();
      std::map<std::array<Index, 3>, std::int32_t> id;
      std::vector<std::array<Index, 3>> cijk;
      f.coarse.assign(static_cast<std::size_t>(n), -1);
      // lexicographic (z, y, x) numbering of the aggregates keeps "upper" = larger index
      std::vector<std::pair<std::array<Index, 3>, Index>> keys;
      for (Index c = 0; c < n; ++c) {
        const auto& x = f.ijk[static_cast<std::size_t>(c)];
        keys.push_back({{x[2] / 2, x[1] / 2, x[0] / 2}, c});
      }
      std::sort(keys.begin(), keys.end());
      for (const auto& kv : keys) {
        auto it = id.find(kv.first);
        if (it == id.end()) {
          it = id.emplace(kv.first, static_cast<std::int32_t>(cijk.size())).first;
          cijk.push_back({kv.first[2], kv.first[1], kv.first[0]});
        }
        f.coarse[static_cast<std::size_t>(kv.second)] = it->second;
      }
      Level c;
      c.ijk = cijk;
      c.a.resize(static_cast<Index>(cijk.size()));
      for (Index q = 0; q < n; ++q)
        for (int ax = 0; ax < 3; ++ax) {
          const auto u = f.a.upper[static_cast<std::size_t>(3 * q + ax)];
          if (u < 0) continue;
          const auto cq = f.coarse[static_cast<std::size_t>(q)], cu = f.coarse[static_cast<std::size_t>(u)];
          if (cq != cu) c.a.upper[static_cast<std::size_t>(3 * cq + ax)] = cu;
        }
      if (c.a.size() >= n) break;  // no coarsening possible
      levels_.push_back(std::move(c));
    }
    for (auto& l : levels_) {
      const auto s = static_cast<std::size_t>(l.a.size());
      l.x.assign(s + 1, 0.0);  // x[s] = 0: the target of absent links in the fast kernels
      l.b.assign(s, 0.0);
      l.r.assign(s, 0.0);
      l.lower.assign(3 * s, -1);
      for (std::size_t q = 0; q < s; ++q)
        for (std::size_t ax = 0; ax < 3; ++ax) {
          const auto u = l.a.upper[3 * q + ax];
          if (u >= 0) l.lower[3 * static_cast<std::size_t>(u) + ax] = static_cast<std::int32_t>(q);
        }
    }
    for (auto& l : levels_) {
      const auto s = static_cast<std::size_t>(l.a.size());
      l.nb6.assign(prm_.fast ? 6 * s : 0, static_cast<std::int32_t>(s));
      l.g6.assign(prm_.fast ? 6 * s : 0, 0.0);
      l.dinv.assign(prm_.fast ? s : 0, 0.0);
      const std::size_t sk = prm_.fast && prm_.kcycle ? s : 0;
      l.kb.assign(sk, 0.0);
      l.kc1.assign(sk ? sk + 1 : 0, 0.0);  // with the zero slot for the padded product
      l.kv1.assign(sk, 0.0);
      l.kv2.assign(sk, 0.0);
      if (!prm_.fast) continue;
      // link order: -z +z -y +y (independent of the sweep's last update), then +x, -x
      for (std::size_t q = 0; q < s; ++q) {
        const std::int32_t links[6] = {l.lower[3 * q + 2], l.a.upper[3 * q + 2], l.lower[3 * q + 1],
                                       l.a.upper[3 * q + 1], l.a.upper[3 * q], l.lower[3 * q]};
        for (std::size_t k = 0; k < 6; ++k)
          if (links[k] >= 0) l.nb6[6 * q + k] = links[k];
        // the x-links must join consecutive unknowns for the register chain of sweep_fast
        if ((links[4] >= 0 && std::size_t(links[4]) != q + 1) || (links[5] >= 0 && std::size_t(links[5]) + 1 != q)) l.chain = false;
      }
    }
    const auto n0 = static_cast<std::size_t>(a.size());
    r_.assign(n0, 0.0);
    z_.assign(n0 + 1, 0.0);  // the level-0 result of the fast V-cycle (zero slot z_[n])
    d_.assign(n0 + 1, 0.0);  // d_[n] = 0 for the padded links of the fast product
    q_.assign(n0, 0.0);
    rowsum_.assign(prm_.fast ? n0 : 0, 0.0);
  }

  /// Takes the coefficients of @p a (same structure as at setup) and rebuilds the coarse levels.
  void update(const SevenPointMatrix& a) {
    CFDDEM_ASSERT(!levels_.empty() && a.size() == levels_[0].a.size());
    std::copy(a.diag.begin(), a.diag.end(), levels_[0].a.diag.begin());
    std::copy(a.upper_coef.begin(), a.upper_coef.end(), levels_[0].a.upper_coef.begin());
    for (std::size_t l = 0; l + 1 < levels_.size(); ++l) {
      const Level& f = levels_[l];
      Level& c = levels_[l + 1];
      std::fill(c.a.diag.begin(), c.a.diag.end(), 0.0);
      std::fill(c.a.upper_coef.begin(), c.a.upper_coef.end(), 0.0);
      const Index n = f.a.size();
      for (Index q = 0; q < n; ++q) {
        const auto sq = static_cast<std::size_t>(q);
        const auto cq = static_cast<std::size_t>(f.coarse[sq]);
        c.a.diag[cq] += f.a.diag[sq];
        for (std::size_t ax = 0; ax < 3; ++ax) {
          const auto u = f.a.upper[3 * sq + ax];
          if (u < 0) continue;
          const auto cu = static_cast<std::size_t>(f.coarse[static_cast<std::size_t>(u)]);
          const double v = f.a.upper_coef[3 * sq + ax];
          if (cu == cq) c.a.diag[cq] += 2.0 * v;
          else c.a.upper_coef[3 * cq + ax] += v;
        }
      }
      for (double& v : c.a.diag) v *= prm_.coarse_scale;
      for (double& v : c.a.upper_coef) v *= prm_.coarse_scale;
    }
    if (prm_.fast)
      for (auto& l : levels_) fill_fast(l);
  }

  [[nodiscard]] int levels() const noexcept { return static_cast<int>(levels_.size()); }

  /// Solves a x = b (a as last passed to update()) from the guess in x; same stopping rule as
  /// PcgMic::solve.
  int solve(const SevenPointMatrix& a, const double* b, double* x, double abs_tol, double rel_tol) {
    if (prm_.fast) return solve_fast(b, x, abs_tol, rel_tol);
    const Index n = a.size();
    PcgMic::apply_matrix(a, x, q_.data());
    double r0 = 0.0;
    for (Index c = 0; c < n; ++c) {
      const auto s = static_cast<std::size_t>(c);
      r_[s] = b[s] - q_[s];
      r0 = std::max(r0, std::abs(r_[s]));
    }
    const double target = std::max(abs_tol, rel_tol * r0);
    if (r0 <= target) return 0;
    vcycle(r_.data(), z_.data());
    std::copy(z_.begin(), z_.end(), d_.begin());
    double rz = dot(r_.data(), z_.data(), n);
    for (int it = 1; it <= prm_.max_iterations; ++it) {
      PcgMic::apply_matrix(a, d_.data(), q_.data());
      const double dq = dot(d_.data(), q_.data(), n);
      if (!(dq > 0.0)) throw NumericalError("PcgMultigrid::solve: matrix not positive definite at iteration " + std::to_string(it));
      const double alpha = rz / dq;
      double rmax = 0.0;
      for (Index c = 0; c < n; ++c) {
        const auto s = static_cast<std::size_t>(c);
        x[s] += alpha * d_[s];
        r_[s] -= alpha * q_[s];
        rmax = std::max(rmax, std::abs(r_[s]));
      }
      if (rmax <= target) return it;
      vcycle(r_.data(), z_.data());
      const double rz_new = dot(r_.data(), z_.data(), n);
      const double beta = rz_new / rz;
      rz = rz_new;
      for (Index c = 0; c < n; ++c) d_[static_cast<std::size_t>(c)] = z_[static_cast<std::size_t>(c)] + beta * d_[static_cast<std::size_t>(c)];
    }
    throw NumericalError("PcgMultigrid::solve: no convergence in " + std::to_string(prm_.max_iterations) + " iterations");
  }

  /// Solves a x = b (fast kernels only) until OpenFOAM's normalised residual
  /// sum |b - a x| / (sum (|a x - a x_ref| + |b - a x_ref|) + 1e-20) is below @p tol, x_ref the mean
  /// of the initial x and a x_ref its row sums times x_ref (lduMatrix::solver::normFactor, v1912):
  /// the stopping rule of a GAMG pFinal with relTol 0. Returns the iteration count.
  int solve_normalised(const double* b, double* x, double tol) {
    CFDDEM_ASSERT(prm_.fast);
    const Level& L0 = levels_[0];
    const Index n = L0.a.size();
    const auto sn = static_cast<std::size_t>(n);
    std::fill(z_.begin(), z_.begin() + n, 1.0);
    z_[sn] = 0.0;
    apply_fast(L0, z_.data(), rowsum_.data());
    double xref = 0.0;
    for (Index c = 0; c < n; ++c) xref += x[c];
    xref /= double(n);
    std::copy(x, x + n, d_.begin());
    apply_fast(L0, d_.data(), q_.data());
    double nf = 0.0;
    for (std::size_t c = 0; c < sn; ++c) nf += std::abs(q_[c] - rowsum_[c] * xref) + std::abs(b[c] - rowsum_[c] * xref);
    return solve_fast(b, x, 0.0, 0.0, tol * (nf + 1e-20));
  }

  /// z = M^{-1} r: one symmetric V-cycle (forward GS down, backward GS up), zero initial guess.
  void vcycle(const double* r, double* z) {
    Level& l0 = levels_[0];
    if (prm_.fast) {
      cycle_fast(0, r, l0.x.data());
      std::copy(l0.x.begin(), l0.x.begin() + l0.a.size(), z);
      return;
    }
    std::copy(r, r + l0.a.size(), l0.b.begin());
    cycle(0);
    std::copy(l0.x.begin(), l0.x.begin() + l0.a.size(), z);
  }

 private:
  struct Level {
    SevenPointMatrix a;
    std::vector<std::int32_t> lower, coarse;
    std::vector<std::array<Index, 3>> ijk;
    std::vector<double> x, b, r;
    std::vector<std::int32_t> nb6;  ///< fast kernels: padded links (see Params::fast)
    std::vector<double> g6, dinv;   ///< link coefficient / diag (0 for absent links), 1 / diag
    std::vector<double> kb, kc1, kv1, kv2;  ///< K-cycle: right-hand side, first iterate, products
    bool chain = true;              ///< x-links join consecutive unknowns (lexicographic order)
  };

  static void fill_fast(Level& l) {
    const auto s = static_cast<std::size_t>(l.a.size());
    for (std::size_t q = 0; q < s; ++q) {
      const std::int32_t lo[3] = {l.lower[3 * q], l.lower[3 * q + 1], l.lower[3 * q + 2]};
      auto low = [&](std::size_t ax) { return lo[ax] >= 0 ? l.a.upper_coef[3 * static_cast<std::size_t>(lo[ax]) + ax] : 0.0; };
      auto up = [&](std::size_t ax) { return l.a.upper[3 * q + ax] >= 0 ? l.a.upper_coef[3 * q + ax] : 0.0; };
      const double c[6] = {low(2), up(2), low(1), up(1), up(0), low(0)};
      l.dinv[q] = 1.0 / l.a.diag[q];
      for (std::size_t k = 0; k < 6; ++k) l.g6[6 * q + k] = c[k] * l.dinv[q];
    }
  }

  /// Gauss-Seidel update of unknown s with the weights c / diag: the four y/z links and the x-link of
  /// the other side first, the x-link the sweep has just updated last. That neighbour, when it exists,
  /// is the previous unknown of the sweep (lexicographic numbering on every level), so it is taken
  /// from a register: one fused multiply-add per unknown on the dependency chain. An absent link has
  /// weight 0, so the register value is then multiplied by 0.
  /// The forward sweep from x = 0: only the lower links (-z, -y, -x) carry values.
  template <bool Chain>
  static void first_sweep_fast(const Level& L, const double* b, double* x) {
    const Index n = L.a.size();
    const std::int32_t* nb = L.nb6.data();
    const double* g = L.g6.data();
    const double* di = L.dinv.data();
    double prev = 0.0;
    for (Index t = 0; t < n; ++t) {
      const auto s = static_cast<std::size_t>(t);
      const std::int32_t* k = nb + 6 * s;
      const double* gs = g + 6 * s;
      const double v = (b[s] * di[s] - (gs[0] * x[k[0]] + gs[2] * x[k[2]])) - gs[5] * (Chain ? prev : x[k[5]]);
      x[s] = v;
      prev = v;
    }
  }

  template <bool Forward>
  static void sweep_fast(const Level& L, const double* b, double* x) {
    if (L.chain) sweep_fast<Forward, true>(L, b, x);
    else sweep_fast<Forward, false>(L, b, x);
  }
  template <bool Forward, bool Chain>
  static void sweep_fast(const Level& L, const double* b, double* x) {
    const Index n = L.a.size();
    const std::int32_t* nb = L.nb6.data();
    const double* g = L.g6.data();
    const double* di = L.dinv.data();
    double prev = 0.0;
    for (Index t = 0; t < n; ++t) {
      const auto s = static_cast<std::size_t>(Forward ? t : n - 1 - t);
      const std::int32_t* k = nb + 6 * s;
      const double* gs = g + 6 * s;
      const double yz = (gs[0] * x[k[0]] + gs[1] * x[k[1]]) + (gs[2] * x[k[2]] + gs[3] * x[k[3]]);
      double v;
      if constexpr (Forward) v = (b[s] * di[s] - yz - gs[4] * x[k[4]]) - gs[5] * (Chain ? prev : x[k[5]]);
      else v = (b[s] * di[s] - yz - gs[5] * x[k[5]]) - gs[4] * (Chain ? prev : x[k[4]]);
      x[s] = v;
      prev = v;
    }
  }

  /// y = a x = diag (x + sum_links g x) over the padded links (x needs the zero slot x[n]).
  static void apply_fast(const Level& L, const double* x, double* y) {
    const Index n = L.a.size();
    const std::int32_t* nb = L.nb6.data();
    const double* g = L.g6.data();
    const double* d = L.a.diag.data();
    // rows are independent: the same result with any number of threads
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(n >= parallel_min_work)
#endif
    for (Index q = 0; q < n; ++q) {
      const auto s = static_cast<std::size_t>(q);
      const std::int32_t* k = nb + 6 * s;
      const double* gs = g + 6 * s;
      y[s] = d[s] * (x[s] + ((gs[0] * x[k[0]] + gs[1] * x[k[1]]) + (gs[2] * x[k[2]] + gs[3] * x[k[3]]) +
                             (gs[4] * x[k[4]] + gs[5] * x[k[5]])));
    }
  }

  /// y = a x as apply_fast, returning x . y (four partial sums over the rows in order q mod 4).
  static double apply_dot_fast(const Level& L, const double* x, double* y) {
    const Index n = L.a.size();
    if (n >= parallel_min_work) {
      apply_fast(L, x, y);
      return dot4(x, y, n);
    }
    const std::int32_t* nb = L.nb6.data();
    const double* g = L.g6.data();
    const double* d = L.a.diag.data();
    auto row = [&](std::size_t s) {
      const std::int32_t* k = nb + 6 * s;
      const double* gs = g + 6 * s;
      const double v = d[s] * (x[s] + ((gs[0] * x[k[0]] + gs[1] * x[k[1]]) + (gs[2] * x[k[2]] + gs[3] * x[k[3]]) +
                                       (gs[4] * x[k[4]] + gs[5] * x[k[5]])));
      y[s] = v;
      return x[s] * v;
    };
    double s4[4] = {0.0, 0.0, 0.0, 0.0};
    std::size_t q = 0;
    const auto sn = static_cast<std::size_t>(n);
    for (; q + 4 <= sn; q += 4) {
      s4[0] += row(q);
      s4[1] += row(q + 1);
      s4[2] += row(q + 2);
      s4[3] += row(q + 3);
    }
    for (; q < sn; ++q) s4[0] += row(q);
    return (s4[0] + s4[1]) + (s4[2] + s4[3]);
  }

  static double dot4(const double* x, const double* y, Index n) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    Index c = 0;
    for (; c + 4 <= n; c += 4) {
      s0 += x[c] * y[c];
      s1 += x[c + 1] * y[c + 1];
      s2 += x[c + 2] * y[c + 2];
      s3 += x[c + 3] * y[c + 3];
    }
    for (; c < n; ++c) s0 += x[c] * y[c];
    return (s0 + s1) + (s2 + s3);
  }

  /// One V-cycle from level l down with right-hand side L.b and result in L.x (level 0: @p b0 and
  /// @p x0, x0 with the zero slot x0[n]).
  void cycle_fast(std::size_t l, const double* b0 = nullptr, double* x0 = nullptr) {
    Level& L = levels_[l];
    const double* b = l == 0 && b0 ? b0 : L.b.data();
    double* x = l == 0 && x0 ? x0 : L.x.data();
    const Index n = L.a.size();
    x[n] = 0.0;  // the zero slot; every other entry is written by the first sweep before it is read
    if (L.chain) first_sweep_fast<true>(L, b, x);
    else first_sweep_fast<false>(L, b, x);
    if (l + 1 == levels_.size()) {
      sweep_fast<false>(L, b, x);
      for (int s = 1; s < prm_.coarsest_sweeps; ++s) {
        sweep_fast<true>(L, b, x);
        sweep_fast<false>(L, b, x);
      }
      return;
    }
    Level& C = levels_[l + 1];
    std::fill(C.b.begin(), C.b.end(), 0.0);
    // residual after a forward sweep from zero: b - a x = -(upper links) x (the rest cancels)
    const std::int32_t* nb = L.nb6.data();
    const double* g = L.g6.data();
    const double* d = L.a.diag.data();
    for (Index q = 0; q < n; ++q) {
      const auto s = static_cast<std::size_t>(q);
      const std::int32_t* k = nb + 6 * s;
      const double* gs = g + 6 * s;
      C.b[static_cast<std::size_t>(L.coarse[s])] -= d[s] * ((gs[1] * x[k[1]] + gs[3] * x[k[3]]) + gs[4] * x[k[4]]);
    }
    if (prm_.kcycle && l + 2 < levels_.size()) kcycle_fast(l + 1);
    else cycle_fast(l + 1);
    for (Index q = 0; q < n; ++q) x[static_cast<std::size_t>(q)] += C.x[static_cast<std::size_t>(L.coarse[static_cast<std::size_t>(q)])];
    sweep_fast<false>(L, b, x);
  }

  /// Coarse correction of level c by up to two conjugate-gradient steps preconditioned by its cycle
  /// (the K-cycle): the right-hand side in C.b, the result in C.x.
  void kcycle_fast(std::size_t c) {
    Level& C = levels_[c];
    const Index n = C.a.size();
    const auto sn = static_cast<std::size_t>(n);
    std::copy(C.b.begin(), C.b.end(), C.kb.begin());
    cycle_fast(c);  // c1 = B rc
    std::copy(C.x.begin(), C.x.begin() + n, C.kc1.begin());
    C.kc1[sn] = 0.0;
    const double rho1 = apply_dot_fast(C, C.kc1.data(), C.kv1.data());  // v1 = A c1, c1 . v1
    const double alpha1 = dot4(C.kc1.data(), C.kb.data(), n);
    if (!(rho1 > 0.0)) return;  // zero right-hand side: C.x = c1 = 0 already
    const double a1 = alpha1 / rho1;
    double rr0 = 0.0, rr1 = 0.0;
    for (std::size_t q = 0; q < sn; ++q) {
      const double rt = C.kb[q] - a1 * C.kv1[q];
      rr0 += C.kb[q] * C.kb[q];
      rr1 += rt * rt;
      C.b[q] = rt;
    }
    if (rr1 <= prm_.kcycle_tol * prm_.kcycle_tol * rr0) {
      for (std::size_t q = 0; q < sn; ++q) C.x[q] = a1 * C.kc1[q];
      return;
    }
    cycle_fast(c);  // c2 = B rt
    C.x[sn] = 0.0;
    const double beta = apply_dot_fast(C, C.x.data(), C.kv2.data());  // v2 = A c2, c2 . v2
    const double gamma = dot4(C.x.data(), C.kv1.data(), n);
    const double alpha2 = dot4(C.x.data(), C.b.data(), n);
    const double rho2 = beta - gamma * gamma / rho1;
    if (!(rho2 > 0.0)) {
      for (std::size_t q = 0; q < sn; ++q) C.x[q] = a1 * C.kc1[q];
      return;
    }
    const double w1 = a1 - gamma * alpha2 / (rho1 * rho2), w2 = alpha2 / rho2;
    for (std::size_t q = 0; q < sn; ++q) C.x[q] = w1 * C.kc1[q] + w2 * C.x[q];
  }

  /// @p l1_target > 0: stop when sum |r| < l1_target (solve_normalised) instead of the max-norm rule.
  int solve_fast(const double* b, double* x, double abs_tol, double rel_tol, double l1_target = 0.0) {
    const Level& L0 = levels_[0];
    const Index n = L0.a.size();
    std::copy(x, x + n, d_.begin());  // the padded copy of the guess for the product
    apply_fast(L0, d_.data(), q_.data());
    double r0 = 0.0, r1 = 0.0;
    for (Index c = 0; c < n; ++c) {
      const auto s = static_cast<std::size_t>(c);
      r_[s] = b[s] - q_[s];
      r0 = std::max(r0, std::abs(r_[s]));
      r1 += std::abs(r_[s]);
    }
    const bool l1 = l1_target > 0.0;
    const double target = std::max(abs_tol, rel_tol * r0);
    if (l1 ? r1 < l1_target : r0 <= target) return 0;
    cycle_fast(0, r_.data(), z_.data());
    std::copy(z_.begin(), z_.begin() + n, d_.begin());
    double rz = dot4(r_.data(), z_.data(), n);
    for (int it = 1; it <= prm_.max_iterations; ++it) {
      const double dq = apply_dot_fast(L0, d_.data(), q_.data());
      if (!(dq > 0.0)) throw NumericalError("PcgMultigrid::solve: matrix not positive definite at iteration " + std::to_string(it));
      const double alpha = rz / dq;
      double m4[4] = {0.0, 0.0, 0.0, 0.0};  // four partial maxima: no loop-carried max chain
      Index c = 0;
      for (; c + 4 <= n; c += 4)
        for (Index j = 0; j < 4; ++j) {
          const auto s = static_cast<std::size_t>(c + j);
          x[s] += alpha * d_[s];
          const double r = r_[s] - alpha * q_[s];
          r_[s] = r;
          m4[j] = std::max(m4[j], std::abs(r));
        }
      for (; c < n; ++c) {
        const auto s = static_cast<std::size_t>(c);
        x[s] += alpha * d_[s];
        r_[s] -= alpha * q_[s];
        m4[0] = std::max(m4[0], std::abs(r_[s]));
      }
      const double rmax = std::max(std::max(m4[0], m4[1]), std::max(m4[2], m4[3]));
      if (l1) {
        double s1 = 0.0;
        for (Index c2 = 0; c2 < n; ++c2) s1 += std::abs(r_[static_cast<std::size_t>(c2)]);
        if (s1 < l1_target) return it;
      } else if (rmax <= target) {
        return it;
      }
      cycle_fast(0, r_.data(), z_.data());
      const double rz_new = dot4(r_.data(), z_.data(), n);
      // flexible (Polak-Ribiere) beta for the nonlinear K-cycle: z_new . (r_new - r_old) / rz_old,
      // with r_new - r_old = -alpha q
      const double beta = prm_.kcycle ? -alpha * dot4(z_.data(), q_.data(), n) / rz : rz_new / rz;
      rz = rz_new;
      for (Index c = 0; c < n; ++c) d_[static_cast<std::size_t>(c)] = z_[static_cast<std::size_t>(c)] + beta * d_[static_cast<std::size_t>(c)];
    }
    throw NumericalError("PcgMultigrid::solve: no convergence in " + std::to_string(prm_.max_iterations) + " iterations");
  }

  void cycle(std::size_t l) {
    Level& L = levels_[l];
    std::fill(L.x.begin(), L.x.end(), 0.0);
    if (l + 1 == levels_.size()) {
      for (int s = 0; s < prm_.coarsest_sweeps; ++s) {
        sweep(L, true);
        sweep(L, false);
      }
      return;
    }
    sweep(L, true);
    // residual, restricted by summation
    Level& C = levels_[l + 1];
    std::fill(C.b.begin(), C.b.end(), 0.0);
    const Index n = L.a.size();
    for (Index q = 0; q < n; ++q) {
      const auto s = static_cast<std::size_t>(q);
      double v = L.b[s] - L.a.diag[s] * L.x[s];
      for (std::size_t ax = 0; ax < 3; ++ax) {
        const auto u = L.a.upper[3 * s + ax];
        if (u >= 0) v -= L.a.upper_coef[3 * s + ax] * L.x[static_cast<std::size_t>(u)];
        const auto lo = L.lower[3 * s + ax];
        if (lo >= 0) v -= L.a.upper_coef[3 * static_cast<std::size_t>(lo) + ax] * L.x[static_cast<std::size_t>(lo)];
      }
      C.b[static_cast<std::size_t>(L.coarse[s])] += v;
    }
    cycle(l + 1);
    for (Index q = 0; q < n; ++q) L.x[static_cast<std::size_t>(q)] += C.x[static_cast<std::size_t>(L.coarse[static_cast<std::size_t>(q)])];
    sweep(L, false);
  }

  static void sweep(Level& L, bool forward) {
    const Index n = L.a.size();
    for (Index t = 0; t < n; ++t) {
      const auto s = static_cast<std::size_t>(forward ? t : n - 1 - t);
      double v = L.b[s];
      for (std::size_t ax = 0; ax < 3; ++ax) {
        const auto u = L.a.upper[3 * s + ax];
        if (u >= 0) v -= L.a.upper_coef[3 * s + ax] * L.x[static_cast<std::size_t>(u)];
        const auto lo = L.lower[3 * s + ax];
        if (lo >= 0) v -= L.a.upper_coef[3 * static_cast<std::size_t>(lo) + ax] * L.x[static_cast<std::size_t>(lo)];
      }
      L.x[s] = v / L.a.diag[s];
    }
  }

  static double dot(const double* x, const double* y, Index n) {
    double s = 0.0;
    for (Index c = 0; c < n; ++c) s += x[c] * y[c];
    return s;
  }

  Params prm_;
  std::vector<Level> levels_;
  std::vector<double> r_, z_, d_, q_, rowsum_;
};

}  // namespace cfddem::fluid

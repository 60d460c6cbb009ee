// SPDX-License-Identifier: MIT
/// @file cell_weights.hpp  Per-particle stencils (cells and weights) of a void-fraction model, and the
/// transfers that use them: conservative spreading to cells and consistent interpolation to particles.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/models/void_fraction/concepts.hpp>

#include <algorithm>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace cfddem::void_fraction {


/// Stencils of n particles in fixed-stride storage (stride = the model's max_cells). Storage grows
/// only when n or the stride grows, so a time loop with a steady particle count does not allocate.
class CellWeights {
 public:
  /// Computes every particle's stencil. x: positions (3 x n) [m], r: radii (n) [m].
  template <VoidFractionModel M>
  void build(const M& model, const StructuredCells& g, const Vec3Field& x, const ScalarField& r) {
    require(x.cols() == r.size(), "CellWeights::build", "positions and radii must have the same particle count");
    n_ = r.size();
    grid_size_ = g.size();
    const double r_max = n_ > 0 ? r.maxCoeff() : 0.0;
    stride_ = std::max<Index>(1, model.max_cells(g, r_max));
    const auto need = static_cast<std::size_t>(n_ * stride_);
    if (cells_.size() < need) {
      cells_.resize(need);
      weights_.resize(need);
    }
    if (count_.size() < static_cast<std::size_t>(n_)) count_.resize(static_cast<std::size_t>(n_));
    // Locals, not members, inside the parallel loop: lets the compiler keep them in registers.
    Index* const cells = cells_.data();
    double* const weights = weights_.data();
    Index* const count = count_.data();
    const Index n = n_, stride = stride_;
    const double* const xd = x.data();
    const double* const rd = r.data();
#pragma omp parallel for schedule(static)
    for (Index p = 0; p < n; ++p) {
      const Vec3 xp(xd[3 * p], xd[3 * p + 1], xd[3 * p + 2]);
      count[p] = model.stencil(g, xp, rd[p], cells + p * stride, weights + p * stride);
    }
  }

  [[nodiscard]] Index size() const noexcept { return n_; }
  [[nodiscard]] Index count(Index p) const noexcept { return count_[static_cast<std::size_t>(p)]; }
  [[nodiscard]] const Index* cells(Index p) const noexcept { return cells_.data() + p * stride_; }
  [[nodiscard]] const double* weights(Index p) const noexcept { return weights_.data() + p * stride_; }
  /// Whether particle p is coupled (its centre lies in a fluid cell).
  [[nodiscard]] bool coupled(Index p) const noexcept { return count(p) > 0; }

  /// Consistent transfer: the value of a cell field at particle p, sum_c w_pc f_c (a constant field is
  /// reproduced exactly). Uncoupled particles get 0.
  [[nodiscard]] Vec3 interpolate(Index p, const Vec3Field& f) const noexcept {
    Vec3 v = Vec3::Zero();
    for (Index k = 0; k < count(p); ++k) v += weights(p)[k] * f.col(cells(p)[k]);
    return v;
  }
  [[nodiscard]] double interpolate(Index p, const ScalarField& f) const noexcept {
    double v = 0.0;
    for (Index k = 0; k < count(p); ++k) v += weights(p)[k] * f[cells(p)[k]];
    return v;
  }

  /// Conservative transfer: per_cell(c) = sum_p w_pc per_particle(p) (totals preserved to round-off for
  /// coupled particles). per_cell is resized to the grid and overwritten.
  /// Serial on purpose: with threads the additions into a cell would come in the order the threads
  /// reach it (atomics), so the sums and everything downstream would differ from run to run in the
  /// last bits; the serial pass is a few additions per particle (well under a millisecond for
  /// 10^4 particles), so the coupled run stays bitwise reproducible for a thread count.
  void spread(const Vec3Field& per_particle, Vec3Field& per_cell) const {
    CFDDEM_ASSERT(per_particle.cols() == n_);
    per_cell.setZero(3, grid_size_);
    for (Index p = 0; p < n_; ++p)
      for (Index k = 0; k < count(p); ++k) per_cell.col(cells(p)[k]) += weights(p)[k] * per_particle.col(p);
  }
  void spread(const ScalarField& per_particle, ScalarField& per_cell) const {
    CFDDEM_ASSERT(per_particle.size() == n_);
    per_cell.setZero(grid_size_);
    for (Index p = 0; p < n_; ++p)
      for (Index k = 0; k < count(p); ++k) per_cell[cells(p)[k]] += weights(p)[k] * per_particle[p];
  }

 private:
  Index n_ = 0, stride_ = 1, grid_size_ = 0;
  std::vector<Index> cells_;
  std::vector<double> weights_;
  std::vector<Index> count_;
};

}  // namespace cfddem::void_fraction

// SPDX-License-Identifier: MIT
/// @file averaging.hpp  Cell average of the particle velocity, U_s, from the void-fraction stencils.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/models/void_fraction/cell_weights.hpp>

namespace cfddem::void_fraction {

/// How particles are weighted in the cell average.
enum class AverageWeighting {
  volume,  ///< U_s,c = sum_p w_pc V_p v_p / sum_p w_pc V_p: the solid-phase (mass) average (default)
  number,  ///< U_s,c = sum_p w_pc v_p / sum_p w_pc: CFDEMcoupling's "dense" averaging (docs/reference.md 6, 10.4)
};

/// Dense averaging of particle velocities per cell. v: 3 x n [m/s], r: n [m]; us is resized to the
/// grid; cells without particles get 0. Uses work storage sized once (no allocation in a steady loop).
class VelocityAverage {
 public:
  explicit VelocityAverage(AverageWeighting w = AverageWeighting::volume) : weighting_(w) {}
  [[nodiscard]] AverageWeighting weighting() const noexcept { return weighting_; }

  void compute(const CellWeights& cw, const Vec3Field& v, const ScalarField& r, Vec3Field& us) {
    const Index n = cw.size();
    if (q_.cols() != n) {
      q_.resize(3, n);
      s_.resize(n);
    }
    for (Index p = 0; p < n; ++p) {
      const double m = weighting_ == AverageWeighting::volume ? r[p] * r[p] * r[p] : 1.0;  // 4/3 pi cancels
      s_[p] = m;
      q_.col(p) = m * v.col(p);
    }
    cw.spread(q_, us);
    cw.spread(s_, sum_);
    for (Index c = 0; c < us.cols(); ++c) {
      if (sum_[c] > 0.0) us.col(c) /= sum_[c];
    }
  }

 private:
  AverageWeighting weighting_;
  Vec3Field q_;
  ScalarField s_, sum_;
};

}  // namespace cfddem::void_fraction

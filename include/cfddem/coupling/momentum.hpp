// SPDX-License-Identifier: MIT
/// @file momentum.hpp  Momentum coupling: implicit (Ksl and the drag-weighted particle velocity per
/// cell) and explicit (force density per cell), both built with the void-fraction stencils.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/models/void_fraction/cell_weights.hpp>
#include <cfddem/models/void_fraction/structured_cells.hpp>

#include <string_view>

namespace cfddem::coupling {

using void_fraction::CellWeights;
using void_fraction::StructuredCells;

/// Implicit momentum coupling. From the particles' drag coefficients beta_p [kg/s] and velocities v_p:
///   K_sl,c = sum_p w_pc beta_p / V_c                          [kg/(m^3 s)]
///   U_s,c  = sum_p w_pc beta_p v_p / sum_p w_pc beta_p        [m/s]  (0 where no particle)
/// The fluid momentum equation gets K_sl (U_s - U) per unit volume, U implicit (matrix diagonal).
/// Exact conservation: if each particle's drag is F_p = beta_p (u_f,p - v_p) with
/// u_f,p = sum_c w_pc U_c (the same stencil), then sum_c V_c K_sl,c (U_s,c - U_c) = -sum_p F_p for any U,
/// so the momentum the fluid gets equals minus what the particles get, to round-off.
/// CFDEMcoupling instead forms K_sl = |F_c| / (|U_c - U_s,c| V_c) from magnitudes (docs/reference.md 8.1), which
/// conserves only when all slips in a cell are parallel; cfdem_ksl() gives that value for comparison.
/// How U_s averages the particle velocities in a cell.
enum class ParticleVelocityAverage {
  drag_weighted,   ///< sum w beta v / sum w beta (default: conserves momentum exactly, as above)
  count_weighted,  ///< sum w v / sum w: CFDEMcoupling's `dense` averaging (each particle weighs 1,
                   ///< whatever its drag); the fluid then gets K_sl (U_s - U), which differs from
                   ///< -sum F_p where the betas in a cell differ (balance() shows by how much)
};

class ImplicitCoupling {
 public:
  static constexpr std::string_view name = "implicit";
  /// Set before the coupling step (Coupler::momentum_coupling()).
  ParticleVelocityAverage average = ParticleVelocityAverage::drag_weighted;

  /// ksl (cells) and us (3 x cells) are resized and overwritten.
  void assemble(const StructuredCells& g, const CellWeights& cw, const ScalarField& beta, const Vec3Field& v,
                ScalarField& ksl, Vec3Field& us) {
    require(beta.size() == cw.size() && v.cols() == cw.size(), "ImplicitCoupling::assemble",
            "beta, v and the stencils must have the same particle count");
    const bool by_drag = average == ParticleVelocityAverage::drag_weighted;
    if (bv_.cols() != v.cols()) bv_.resize(3, v.cols());
    for (Index p = 0; p < v.cols(); ++p) bv_.col(p) = (by_drag ? beta[p] : 1.0) * v.col(p);
    cw.spread(bv_, us);
    cw.spread(beta, ksl);
    if (!by_drag) {
      if (ones_.size() != v.cols()) ones_.setOnes(v.cols());
      cw.spread(ones_, count_);
    }
    for (Index c = 0; c < g.size(); ++c) {
      if (ksl[c] > 0.0) {
        us.col(c) /= by_drag ? ksl[c] : count_[c];
        ksl[c] /= g.cell_volume(c);
      } else {
        us.col(c).setZero();
        ksl[c] = 0.0;
      }
    }
  }

  /// The force the particles exert on the fluid in cell c at fluid velocity u_c [N].
  [[nodiscard]] static Vec3 fluid_force(double ksl_c, const Vec3& us_c, const Vec3& u_c, double v_c) noexcept {
    return v_c * ksl_c * (us_c - u_c);
  }
  /// CFDEMcoupling-PUBLIC implicitCouple's K_sl from the cell's summed implicit force f_c [N]
  /// (magnitude ratio; 0 below a slip of 1e-15 m/s). For comparison only.
  [[nodiscard]] static double cfdem_ksl(const Vec3& f_c, const Vec3& u_c, const Vec3& us_c, double v_c) noexcept {
    const double slip = (u_c - us_c).norm();
    return slip > 1e-15 ? f_c.norm() / (slip * v_c) : 0.0;
  }

 private:
  Vec3Field bv_;
  ScalarField ones_, count_;
};

/// Explicit momentum coupling: the reaction of the particles' explicit forces F_p on the fluid,
///   f_c = -sum_p w_pc F_p / V_c   [N/m^3]
/// so sum_c V_c f_c = -sum_p F_p (to round-off) for coupled particles.
class ExplicitCoupling {
 public:
  static constexpr std::string_view name = "explicit";
  /// f_density (3 x cells) is resized and overwritten.
  void assemble(const StructuredCells& g, const CellWeights& cw, const Vec3Field& force, Vec3Field& f_density) const {
    require(force.cols() == cw.size(), "ExplicitCoupling::assemble", "forces and stencils must have the same particle count");
    cw.spread(force, f_density);
    for (Index c = 0; c < g.size(); ++c) {
      // Solid cells (volume 0) receive no stencil weight; they must hold 0, not 0 * (-1/0) = NaN,
      // which a smoothing pass over the field would otherwise carry into its norms.
      const double v = g.is_fluid(c) ? g.cell_volume(c) : 0.0;
      CFDDEM_ASSERT(v > 0.0 || f_density.col(c).isZero(0.0));
      if (v > 0.0) f_density.col(c) *= -1.0 / v;
      else f_density.col(c).setZero();
    }
  }
};

}  // namespace cfddem::coupling

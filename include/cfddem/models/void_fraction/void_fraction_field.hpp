// SPDX-License-Identifier: MIT
/// @file void_fraction_field.hpp  The conservative void-fraction transfer with its floor and report.
#pragma once

#include <cfddem/core/constants.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/models/void_fraction/cell_weights.hpp>
#include <cfddem/models/void_fraction/centre.hpp>

namespace cfddem::void_fraction {

/// What one void-fraction update did with the particle volume. Never silent: the coupler logs it.
struct VoidFractionReport {
  double particle_volume = 0.0;  ///< sum of 4/3 pi r^3 over all particles [m^3]
  double deposited = 0.0;        ///< volume now represented in the cells, sum (1 - eps_f) V_c [m^3]
  double lost_to_floor = 0.0;    ///< volume removed by the eps_min floor [m^3]
  double lost_outside = 0.0;     ///< volume of particles whose centre is in no fluid cell [m^3]
  Index floored_cells = 0;       ///< cells where the floor was hit
  Index uncoupled_particles = 0; ///< particles whose centre is in no fluid cell
  /// deposited + lost_to_floor + lost_outside == particle_volume to round-off.
  [[nodiscard]] bool lossless() const noexcept { return floored_cells == 0 && uncoupled_particles == 0; }
};

/// Void fraction by a model M: builds the stencils, deposits 4/3 pi r^3 w_pc into each cell,
/// eps_f = 1 - V_solid / V_c, then floors eps_f at eps_min (default 0.1, CFDEMcoupling's alphaMin);
/// the volume the floor discards is counted in the report (CFDEMcoupling discards it silently). The
/// floor is applied after all deposits, so the result does not depend on particle order.
template <VoidFractionModel M = Centre>
class VoidFractionField {
 public:
  struct Params {
    double eps_min = 0.1;  ///< floor of eps_f [-]
    void validate() const {
      require_in_range("VoidFractionField::Params", "eps_min", eps_min, "", 0.0, Bound::open, 1.0, Bound::open,
                       "the usual floor is 0.1 (CFDEMcoupling alphaMin)");
    }
  };
  VoidFractionField() : VoidFractionField(Params{}) {}
  explicit VoidFractionField(const Params& p, const M& model = M{}) : p_(p), model_(model) { p_.validate(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }
  [[nodiscard]] const M& model() const noexcept { return model_; }
  [[nodiscard]] const CellWeights& weights() const noexcept { return w_; }

  /// Recomputes stencils and eps_f (resized to g.size(); solid cells get 1). x: 3 x n [m], r: n [m].
  VoidFractionReport update(const StructuredCells& g, const Vec3Field& x, const ScalarField& r, ScalarField& eps_f) {
    const Index n = r.size();
    // (before the stencils: a NaN radius or position would reach float-to-integer casts there)
    if (!(x.allFinite() && r.allFinite() && (n == 0 || r.minCoeff() > 0.0)))
      for (Index p = 0; p < n; ++p)
        if (!(r[p] > 0.0 && r[p] < INFINITY) || !x.col(p).allFinite()) throw_non_finite_(p, x, r);
    w_.build(model_, g, x, r);
    if (vp_.size() != n) vp_.resize(n);
    VoidFractionReport rep;
    for (Index p = 0; p < n; ++p) {
      vp_[p] = 4.0 / 3.0 * pi * r[p] * r[p] * r[p];
      rep.particle_volume += vp_[p];
      if (!w_.coupled(p)) {
        rep.lost_outside += vp_[p];
        ++rep.uncoupled_particles;
      }
    }
    w_.spread(vp_, eps_f);  // solid volume per cell
    double deposited = 0.0, lost = 0.0;
    Index floored = 0;
#pragma omp parallel for reduction(+ : deposited, lost, floored) schedule(static)
    for (Index c = 0; c < g.size(); ++c) {
      if (!g.is_fluid(c)) {
        eps_f[c] = 1.0;
        continue;
      }
      const double vc = g.cell_volume(c);
      double e = 1.0 - eps_f[c] / vc;
      if (e < p_.eps_min) {
        lost += (p_.eps_min - e) * vc;
        e = p_.eps_min;
        ++floored;
      }
      deposited += (1.0 - e) * vc;
      eps_f[c] = e;
    }
    rep.deposited = deposited;
    rep.lost_to_floor = lost;
    rep.floored_cells = floored;
    return rep;
  }

 private:
  /// A NaN radius or position would give NaN eps_f (or, for the position, no stencil at all).
  [[noreturn]] static void throw_non_finite_(Index p, const Vec3Field& x, const ScalarField& r) {
    throw NumericalError("VoidFractionField::update: particle index " + std::to_string(p) + " has radius " +
                         cfddem::detail::format_value(r[p]) + " m and position (" + cfddem::detail::format_value(x(0, p)) +
                         ", " + cfddem::detail::format_value(x(1, p)) + ", " + cfddem::detail::format_value(x(2, p)) +
                         ") m: a non-finite (or non-positive) radius or position given to the void fraction");
  }
  Params p_;
  M model_;
  CellWeights w_;
  ScalarField vp_;
};

}  // namespace cfddem::void_fraction

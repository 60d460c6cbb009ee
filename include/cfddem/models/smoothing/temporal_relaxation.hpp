// SPDX-License-Identifier: MIT
/// @file temporal_relaxation.hpp  Temporal relaxation of a coupling field toward its previous value.
#pragma once

#include <cfddem/core/validate.hpp>
#include <cfddem/models/smoothing/concepts.hpp>

#include <algorithm>

namespace cfddem::smoothing {

/// f* = (f + gamma f_ref) / (1 + gamma) (CFDEMcoupling-PFM temporalSmoothing with Euler, docs/reference.md 7.2),
/// with f_ref the previous result of this object (the first call passes f through). One object per
/// field: it keeps that field's previous value (sized on first use). Conservative (a convex combination
/// of two fields with the same total) and bounded when both are.
class TemporalRelaxation {
 public:
  static constexpr std::string_view name = "temporal_relaxation";
  struct Params {
    double gamma = 0.5;  ///< relaxation weight of the previous value [-]
    void validate() const { require_non_negative("TemporalRelaxation::Params", "gamma", gamma, "", "0 disables it"); }
  };
  TemporalRelaxation() : TemporalRelaxation(Params{}) {}
  explicit TemporalRelaxation(const Params& p) : p_(p) { p_.validate(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }

  /// One relaxation against an explicit reference (stateless form).
  [[nodiscard]] static double relax(double f, double f_ref, double gamma) noexcept { return (f + gamma * f_ref) / (1.0 + gamma); }

  void smooth(const StructuredCells&, ScalarField& f) {
    if (prev_s_.size() == f.size()) f = (f + p_.gamma * prev_s_) / (1.0 + p_.gamma);
    prev_s_ = f;
  }
  void smooth(const StructuredCells&, Vec3Field& v) {
    if (prev_v_.cols() == v.cols()) v = (v + p_.gamma * prev_v_) / (1.0 + p_.gamma);
    prev_v_ = v;
  }
  void smooth_bounded(const StructuredCells& g, ScalarField& f, double lo, double hi) {
    smooth(g, f);
    f = f.cwiseMax(lo).cwiseMin(hi);
    prev_s_ = f;
  }

 private:
  Params p_;
  ScalarField prev_s_;
  Vec3Field prev_v_;
};
static_assert(SmoothingModel<TemporalRelaxation>);

}  // namespace cfddem::smoothing

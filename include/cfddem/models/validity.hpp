// SPDX-License-Identifier: MIT
/// @file validity.hpp  How a model reports that one evaluation left the range where it is the law as
/// published: a clamp of its input (eps_f beyond the law's bounds) or an extrapolation past the
/// range its correlation was fitted to (docs/models.md "Validity ranges", docs/stability.md).
///
/// A model with a stated range provides `unsigned validity(const Input&) const noexcept`, returning
/// a combination of the flags below from the same tests its force applies (a few compares, no
/// side effects: the hot kernels stay const and branch-light). The coupler evaluates it once per
/// particle and coupling step and counts the flags per model (coupling/validity_counts.hpp); a
/// model without validity() has no stated range and is not counted.
#pragma once

#include <cmath>
#include <concepts>

namespace cfddem::models {

/// Flags of one evaluation (0: inside the stated range, the law evaluated as written).
enum ValidityFlag : unsigned {
  within_range = 0u,
  clamped = 1u,       ///< an input was clamped to the model's bounds (eps_f below eps_min or above 1)
  extrapolated = 2u,  ///< evaluated as written outside the range the correlation was fitted to
};

/// Whether M states its validity range for inputs of type In.
template <class M, class In>
concept HasValidity = requires(const M m, const In& in) {
  { m.validity(in) } noexcept -> std::same_as<unsigned>;
};

/// clamped when eps_f < eps_min or eps_f > 1 (the clamp std::clamp(eps_f, eps_min, 1) changes it).
[[nodiscard]] inline unsigned eps_clamp_flag(double eps_f, double eps_min, double eps_max = 1.0) noexcept {
  return eps_f < eps_min || eps_f > eps_max ? clamped : within_range;
}
/// extrapolated when x lies outside [lo, hi].
[[nodiscard]] inline unsigned outside_flag(double x, double lo, double hi) noexcept {
  return x < lo || x > hi ? extrapolated : within_range;
}

}  // namespace cfddem::models

// SPDX-License-Identifier: MIT
/// @file convection.hpp  The convection schemes of the staggered solver (fluid::Piso) and the face
/// value of each higher-order scheme, which Piso applies by deferred correction on top of its
/// implicit upwind matrix (docs/fluid.md, "Equations and discretisation").
#pragma once

#include <cfddem/fluid/cartesian/van_leer.hpp>

namespace cfddem::fluid {

/// Convection scheme. New values go at the end: checkpoints hash the value.
enum class Convection {
  upwind,           ///< first order, bounded (the study's Gauss upwind)
  limited_linear,   ///< second order away from extrema, bounded: van Leer limiter, deferred correction
  /// OpenFOAM-equivalent upwind (diagnostic): Gauss upwind of the cell-centred velocity with the
  /// MAC face fluxes, as on a collocated grid, averaged from the two cells onto each staggered
  /// control volume; applied by deferred correction on top of the staggered upwind matrix, so
  /// the steady state is that of the collocated scheme. Not the answer to the OpenFOAM difference
  /// (docs/fluid.md): on the duct cavity it gives lower f/f0 than both `upwind` and icoFoam.
  collocated_upwind,
  /// second-order upwind (linear extrapolation from the two upwind values, OpenFOAM's linearUpwind),
  /// unlimited, deferred correction: second order everywhere and a smooth function of the field
  /// (no limiter switch), but not bounded
  linear_upwind,
};

/// Face value of the second-order upwind scheme: the line through the far-upwind value uu and the
/// upwind value uc, one cell apart, taken half a cell beyond uc: uc + (uc - uu) / 2 (Warming and
/// Beam 1976, AIAA J. 14, 1241). Exact for linear data; for smooth data the error is -3/8 u'' h^2.
[[nodiscard]] inline double linear_upwind_face(double uu, double uc) noexcept { return uc + 0.5 * (uc - uu); }

/// True for the schemes that Piso applies as a face-value deferred correction (uu, uc, ud below).
[[nodiscard]] constexpr bool uses_face_correction(Convection c) noexcept {
  return c == Convection::limited_linear || c == Convection::linear_upwind;
}

/// Face value of scheme @p c from the far-upwind, upwind and downwind values (uu, uc, ud); the
/// upwind value uc for the schemes without a face correction.
[[nodiscard]] inline double corrected_face_value(Convection c, double uu, double uc, double ud) noexcept {
  switch (c) {
    case Convection::limited_linear: return van_leer_face(uu, uc, ud);
    case Convection::linear_upwind: return linear_upwind_face(uu, uc);
    default: return uc;
  }
}

}  // namespace cfddem::fluid

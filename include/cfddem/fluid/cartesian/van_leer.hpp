// SPDX-License-Identifier: MIT
/// @file van_leer.hpp  The van Leer limited face value of the staggered solver's TVD convection
/// (fluid::Convection::limited_linear).
#pragma once

#include <cmath>

namespace cfddem::fluid {

/// Face value between the upwind cell value uc and the downwind one ud, with uu the value one
/// cell further upwind: uc + psi(r) (ud - uc) / 2 with r = (uc - uu) / (ud - uc) and the van Leer
/// limiter psi(r) = (r + |r|) / (1 + |r|) (van Leer 1974, J. Comput. Phys. 14, 361). psi(1) = 1 gives
/// the linear (central) face value on smooth monotone data, so the face value is second order
/// there; psi = 0 for r <= 0 (a local extremum) gives upwind; psi <= min(2 r, 2) keeps the value
/// between uc and ud (Sweby 1984, SIAM J. Numer. Anal. 21, 995: the TVD region). ud == uc
/// (to 1e-300) returns uc.
[[nodiscard]] inline double van_leer_face(double uu, double uc, double ud) noexcept {
  const double den = ud - uc;
  if (std::abs(den) < 1e-300) return uc;
  const double r = (uc - uu) / den;
  const double psi = (r + std::abs(r)) / (1.0 + std::abs(r));
  return uc + 0.5 * psi * den;
}

}  // namespace cfddem::fluid

// SPDX-License-Identifier: MIT
/// @file stokes.hpp  Stokes drag of an isolated sphere (for tests and creeping flow).
#pragma once

#include <cfddem/models/drag/concepts.hpp>

namespace cfddem::drag {

/// Stokes (1851): beta = 3 pi mu d, independent of slip and void fraction.
/// Re: not used (valid for Re_p = d |u_r| / nu << 1). Void fraction: ignored (no clamp needed).
struct Stokes {
  static constexpr std::string_view name = "stokes";
  [[nodiscard]] double beta(const DragInput& in) const noexcept { return stokes_beta(in.d, in.rho_f, in.nu); }
};
static_assert(DragLaw<Stokes>);

}  // namespace cfddem::drag

// SPDX-License-Identifier: MIT
/// @file concepts.hpp  The LiftLaw concept: an explicit force law perpendicular to the slip.
#pragma once

#include <cfddem/models/force/concepts.hpp>

namespace cfddem::lift {

using force::ForceInput;

/// A lift law is a ForceLaw (force(ForceInput) -> Vec3) that reads the slip u_r = u_f - u_p and the
/// fluid vorticity and/or the particle spin, which it declares with needs_vorticity / needs_spin.
///
/// Requirements (one per line):
template <class M>
concept LiftLaw = force::ForceLaw<M> &&                            // force(in) noexcept -> Vec3 [N]
                  (force::needs_vorticity_v<M> || force::needs_spin_v<M>);  // reads a rotation rate

}  // namespace cfddem::lift

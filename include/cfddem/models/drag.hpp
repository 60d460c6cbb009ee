// SPDX-License-Identifier: MIT
/// @file drag.hpp  Umbrella: the DragLaw concept and every drag law.
#pragma once

#include <cfddem/models/drag/beetstra.hpp>
#include <cfddem/models/drag/concepts.hpp>
#include <cfddem/models/drag/di_felice.hpp>
#include <cfddem/models/drag/gidaspow.hpp>
#include <cfddem/models/drag/koch_hill_ladd.hpp>
#include <cfddem/models/drag/schiller_naumann.hpp>
#include <cfddem/models/drag/stokes.hpp>
#include <cfddem/models/drag/sum.hpp>

#include <cfddem/core/type_list.hpp>

namespace cfddem::drag {
/// Every drag law, for property tests and benchmarks.
using AllDragLaws = TypeList<Stokes, SchillerNaumann, DiFelice, KochHillLadd, Gidaspow, Beetstra>;
}  // namespace cfddem::drag

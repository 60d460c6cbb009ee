// SPDX-License-Identifier: MIT
// Must NOT compile: checkpointing a composition whose DEM engine (a user's, here the DemEngine
// concept's placeholder) has no save_state / load_state; the coupler's static_assert names the part.
// The control (-DCFDDEM_COMPILE_FAIL_CONTROL) uses dem::Engine, which has them, and compiles.
#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/coupling/coupler.hpp>
#include <cfddem/dem/concepts.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/fluid/quiescent.hpp>
#include <cfddem/models/drag/schiller_naumann.hpp>
#include <cfddem/models/force/pressure_gradient.hpp>

namespace cf = cfddem;
#ifdef CFDDEM_COMPILE_FAIL_CONTROL
using Dem = cf::dem::Engine<>;
#else
using Dem = cf::dem::concept_check::PlaceholderDemEngine;
#endif
using FS = cf::coupling::ForceSet<cf::drag::SchillerNaumann, cf::force::PressureGradient<true>>;

void save(const cf::coupling::Coupler<cf::fluid::Quiescent, Dem, FS>& c, cf::checkpoint::Writer& w) { c.save_state(w); }

int main() {}

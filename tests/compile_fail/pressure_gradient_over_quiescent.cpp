// SPDX-License-Identifier: MIT
// Must NOT compile: force::PressureGradient<false> (a dynamic pressure) over fluid::Quiescent, whose
// pressure is the hydrostatic one: with force::Buoyancy the buoyancy would count twice. The control
// (-DCFDDEM_COMPILE_FAIL_CONTROL) uses PressureGradient<true> alone, as the message says.
#include <cfddem/coupling/coupler.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/fluid/quiescent.hpp>
#include <cfddem/models/drag/schiller_naumann.hpp>
#include <cfddem/models/force/buoyancy.hpp>
#include <cfddem/models/force/pressure_gradient.hpp>

namespace cf = cfddem;
#ifdef CFDDEM_COMPILE_FAIL_CONTROL
using Forces = cf::coupling::ForceSet<cf::drag::SchillerNaumann, cf::force::PressureGradient<true>>;
#else
using Forces = cf::coupling::ForceSet<cf::drag::SchillerNaumann, cf::force::PressureGradient<false>, cf::force::Buoyancy>;
#endif
using Sim = cf::coupling::Coupler<cf::fluid::Quiescent, cf::dem::Engine<>, Forces>;

int main() { return sizeof(Sim) > 0 ? 0 : 1; }

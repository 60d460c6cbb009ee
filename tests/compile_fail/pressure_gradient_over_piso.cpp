// SPDX-License-Identifier: MIT
// Must NOT compile: force::PressureGradient<true> assumes a pressure with the hydrostatic head, but
// fluid::Piso's pressure is dynamic (pressure_includes_hydrostatic = false): the beads would settle
// without buoyancy (0.2708 m/s instead of 0.197 in a user's first program). The coupler's static_assert
// says what to use instead. The control (-DCFDDEM_COMPILE_FAIL_CONTROL) uses that:
// PressureGradient<false> with Buoyancy.
#include <cfddem/coupling/coupler.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/models/drag/schiller_naumann.hpp>
#include <cfddem/models/force/buoyancy.hpp>
#include <cfddem/models/force/pressure_gradient.hpp>

namespace cf = cfddem;
#ifdef CFDDEM_COMPILE_FAIL_CONTROL
using Forces = cf::coupling::ForceSet<cf::drag::SchillerNaumann, cf::force::PressureGradient<false>, cf::force::Buoyancy>;
#else
using Forces = cf::coupling::ForceSet<cf::drag::SchillerNaumann, cf::force::PressureGradient<>>;
#endif
using Sim = cf::coupling::Coupler<cf::fluid::Piso, cf::dem::Engine<>, Forces>;

int main() { return sizeof(Sim) > 0 ? 0 : 1; }

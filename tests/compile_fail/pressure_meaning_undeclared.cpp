// SPDX-License-Identifier: MIT
// Must NOT compile: a pressure-gradient force over a fluid::Prescribed whose Field does not say what
// its pressure holds. The control (-DCFDDEM_COMPILE_FAIL_CONTROL) declares it.
#include <cfddem/coupling/coupler.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/fluid/prescribed.hpp>
#include <cfddem/models/drag/stokes.hpp>
#include <cfddem/models/force/buoyancy.hpp>
#include <cfddem/models/force/pressure_gradient.hpp>

namespace cf = cfddem;
struct Uniform {
#ifdef CFDDEM_COMPILE_FAIL_CONTROL
  static constexpr bool pressure_includes_hydrostatic = false;
#endif
  cf::Vec3 velocity(const cf::Vec3&, double) const { return cf::Vec3(0.0, 0.01, 0.0); }
  cf::Vec3 pressure_gradient(const cf::Vec3&, double) const { return cf::Vec3::Zero(); }
};
using Forces = cf::coupling::ForceSet<cf::drag::Stokes, cf::force::PressureGradient<false>, cf::force::Buoyancy>;
using Sim = cf::coupling::Coupler<cf::fluid::Prescribed<Uniform>, cf::dem::Engine<>, Forces>;

int main() { return sizeof(Sim) > 0 ? 0 : 1; }

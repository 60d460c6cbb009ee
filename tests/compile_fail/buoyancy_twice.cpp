// SPDX-License-Identifier: MIT
// Must NOT compile: Buoyancy together with a pressure gradient that includes the hydrostatic head
// counts buoyancy twice; ForceSet rejects it with a static_assert sentence. The control
// (-DCFDDEM_COMPILE_FAIL_CONTROL) uses the dynamic-pressure PressureGradient<false> and compiles.
#include <cfddem/coupling/force_set.hpp>
#include <cfddem/models/drag/stokes.hpp>
#include <cfddem/models/force/buoyancy.hpp>
#include <cfddem/models/force/pressure_gradient.hpp>

#ifdef CFDDEM_COMPILE_FAIL_CONTROL
constexpr bool hydrostatic = false;
#else
constexpr bool hydrostatic = true;
#endif

int main() {
  const cfddem::coupling::ForceSet<cfddem::drag::Stokes, cfddem::force::Buoyancy,
                                   cfddem::force::PressureGradient<hydrostatic>>
      set;
  return set.evaluate(cfddem::force::ForceInput{}).beta > 0.0 ? 0 : 1;
}

// SPDX-License-Identifier: MIT
// Must NOT compile: two drag laws side by side in one ForceSet would be summed (each is the whole
// drag: 2.67x too much in a user's first program). The control (-DCFDDEM_COMPILE_FAIL_CONTROL) asks
// for the sum explicitly with drag::Sum and compiles.
#include <cfddem/coupling/force_set.hpp>
#include <cfddem/models/drag/schiller_naumann.hpp>
#include <cfddem/models/drag/stokes.hpp>
#include <cfddem/models/drag/sum.hpp>
#include <cfddem/models/force/buoyancy.hpp>

#ifdef CFDDEM_COMPILE_FAIL_CONTROL
using Set = cfddem::coupling::ForceSet<cfddem::drag::Sum<cfddem::drag::Stokes, cfddem::drag::SchillerNaumann>,
                                       cfddem::force::Buoyancy>;
#else
using Set = cfddem::coupling::ForceSet<cfddem::drag::Stokes, cfddem::drag::SchillerNaumann, cfddem::force::Buoyancy>;
#endif

int main() {
  const Set set;
  return set.evaluate(cfddem::force::ForceInput{}).beta > 0.0 ? 0 : 1;
}

// SPDX-License-Identifier: MIT
// Must NOT compile: ForceSet only takes drag laws and force laws; a type with neither beta() nor
// force() is rejected with a sentence naming both concepts. The control
// (-DCFDDEM_COMPILE_FAIL_CONTROL) lists a force law.
#include <cfddem/coupling/force_set.hpp>
#include <cfddem/models/force/concepts.hpp>

#ifdef CFDDEM_COMPILE_FAIL_CONTROL
using Model = cfddem::force::NoOp;
#else
struct Model {
  double value() const { return 0.0; }
};
#endif

int main() {
  const cfddem::coupling::ForceSet<Model> set;
  return set.evaluate(cfddem::force::ForceInput{}).beta == 0.0 ? 0 : 1;
}

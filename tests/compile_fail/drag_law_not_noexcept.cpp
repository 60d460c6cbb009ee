// SPDX-License-Identifier: MIT
// Must NOT compile: a user's drag law whose beta() is not noexcept. ForceSet checks each model against
// the concept it looks like (a beta() member: drag::DragLaw), so the compiler names the requirement
// that fails (g++: "is not 'noexcept'", clang: "may throw an exception"), not only "not a model".
// The control (-DCFDDEM_COMPILE_FAIL_CONTROL) adds the noexcept and returns float, which is accepted
// (any arithmetic type convertible to double).
#include <cfddem/coupling/force_set.hpp>

#include <string_view>

namespace {
struct MyDrag {
  static constexpr std::string_view name = "my_drag";
#ifdef CFDDEM_COMPILE_FAIL_CONTROL
  float beta(const cfddem::drag::DragInput& in) const noexcept { return static_cast<float>(3.0 * 3.14159 * in.d); }
#else
  double beta(const cfddem::drag::DragInput& in) const { return 3.0 * 3.14159 * in.d; }
#endif
};
}  // namespace

int main() {
  const cfddem::coupling::ForceSet<MyDrag> set;
  return set.evaluate(cfddem::force::ForceInput{}).beta > 0.0 ? 0 : 1;
}

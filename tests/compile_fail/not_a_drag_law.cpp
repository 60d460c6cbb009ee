// SPDX-License-Identifier: MIT
// Must NOT compile: a type whose beta() is not noexcept and that has no name does not model DragLaw,
// and drag::force() says so with the concept's name. With -DCFDDEM_COMPILE_FAIL_CONTROL the same file
// uses a proper drag law and must compile (so the failure is the concept's, not a typo).
#include <cfddem/models/drag/concepts.hpp>

namespace {
#ifdef CFDDEM_COMPILE_FAIL_CONTROL
struct Candidate {
  static constexpr std::string_view name = "candidate";
  double beta(const cfddem::drag::DragInput&) const noexcept { return 1.0; }
};
#else
struct Candidate {
  double beta(const cfddem::drag::DragInput&) const { return 1.0; }  // no name, not noexcept
};
#endif
}  // namespace

int main() {
  const cfddem::drag::DragInput in;
  const cfddem::Vec3 f = cfddem::drag::force(Candidate{}, in);
  return f.x() > 0.0 ? 0 : 1;
}

// SPDX-License-Identifier: MIT
// Must NOT compile: a user's force law without the static name. ForceSet checks it against
// force::ForceLaw, and the compiler names the missing requirement M::name. The control
// (-DCFDDEM_COMPILE_FAIL_CONTROL) gives it the name.
#include <cfddem/coupling/force_set.hpp>

#include <string_view>

namespace {
struct MyForce {
#ifdef CFDDEM_COMPILE_FAIL_CONTROL
  static constexpr std::string_view name = "my_force";
#endif
  cfddem::Vec3 force(const cfddem::force::ForceInput& in) const noexcept { return in.particle_volume() * cfddem::Vec3::UnitX(); }
};
}  // namespace

int main() {
  const cfddem::coupling::ForceSet<MyForce> set;
  return set.evaluate(cfddem::force::ForceInput{}).force.x() > 0.0 ? 0 : 1;
}

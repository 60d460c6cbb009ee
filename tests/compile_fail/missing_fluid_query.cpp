// SPDX-License-Identifier: MIT
// Must NOT compile: a shear-lift law (needs_vorticity) over a user's fluid that has only the core
// FluidSolver requirements; the coupler names the missing query, vorticity_at(x). The control
// (-DCFDDEM_COMPILE_FAIL_CONTROL) gives the fluid that query and compiles: the other optional queries
// (pressure gradient, acceleration, viscous stress, locate) are not needed by this force set.
#include <cfddem/coupling/coupler.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/fluid/concepts.hpp>
#include <cfddem/models/drag/stokes.hpp>
#include <cfddem/models/lift/saffman_mei.hpp>

#include <span>
#include <string_view>

namespace cf = cfddem;
struct MyFluid {
  static constexpr std::string_view name = "my_fluid";
  cf::Vec3Field f3;
  [[nodiscard]] cf::fluid::CellGridView cells() const { return {}; }
  [[nodiscard]] cf::Vec3 velocity_at(const cf::Vec3&) const { return cf::Vec3::Zero(); }
#ifdef CFDDEM_COMPILE_FAIL_CONTROL
  [[nodiscard]] cf::Vec3 vorticity_at(const cf::Vec3&) const { return cf::Vec3::Zero(); }
#endif
  [[nodiscard]] double density() const { return 1000.0; }
  [[nodiscard]] double viscosity() const { return 1e-6; }
  std::span<double> void_fraction() { return {}; }
  std::span<double> exchange_coefficient() { return {}; }
  cf::Vec3Field& particle_velocity() { return f3; }
  cf::Vec3Field& force_density() { return f3; }
  void step(double) {}
  [[nodiscard]] double max_dt() const { return 1.0; }
  [[nodiscard]] double time() const { return 0.0; }
};
static_assert(cf::fluid::FluidSolver<MyFluid>);
using Forces = cf::coupling::ForceSet<cf::drag::Stokes, cf::lift::SaffmanMei>;
using Sim = cf::coupling::Coupler<MyFluid, cf::dem::Engine<>, Forces>;

int main() { return sizeof(Sim) > 0 ? 0 : 1; }

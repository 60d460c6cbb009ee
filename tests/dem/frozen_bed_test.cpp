// SPDX-License-Identifier: MIT
// dem::FrozenBed: a DemEngine whose particles stay put; driven by the coupler through a prescribed
// uniform upward flow with a uniform pressure gradient, its particles must not move, its clock must
// follow the coupler's, and the force it reports must be the drag law's beta(u) u plus -V_p grad p.
#include <cfddem/coupling.hpp>
#include <cfddem/dem/frozen_bed.hpp>
#include <cfddem/fluid/prescribed.hpp>
#include <cfddem/models/drag/schiller_naumann.hpp>
#include <cfddem/models/force/pressure_gradient.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {
/// U = (0, 0.01, 0) m/s, kinematic grad p = (0, -2, 0) m/s^2 everywhere.
struct UpFlow {
  Vec3 velocity(const Vec3&, double) const { return Vec3(0.0, 0.01, 0.0); }
  Vec3 pressure_gradient(const Vec3&, double) const { return Vec3(0.0, -2.0, 0.0); }
  static constexpr bool pressure_includes_hydrostatic = false;  // a dynamic pressure (PressureGradient<false>)
};
}  // namespace

TEST_CASE("FrozenBed stays put and reports the fluid's force", "[dem][frozen_bed]") {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(8e-3, 8e-3, 8e-3)};
  fluid::Prescribed<UpFlow>::Params fp;
  fp.cell_size = 4e-3;
  fp.nu = 1e-6;
  fp.rho = 1000.0;
  fluid::Prescribed<UpFlow> fl(s, UpFlow{}, fp);
  // two beads of 1 mm in different cells, far apart (void fraction near 1 in each cell)
  Vec3Field x(3, 2);
  x.col(0) = Vec3(2e-3, 2e-3, 2e-3);
  x.col(1) = Vec3(6e-3, 6e-3, 6e-3);
  const double r = 0.5e-3, vp = 4.0 / 3.0 * pi * r * r * r;
  dem::FrozenBed bed(x, ScalarField::Constant(2, r), ScalarField::Constant(2, 2500.0 * vp), 1e-3);
  using Forces = coupling::ForceSet<drag::SchillerNaumann, force::PressureGradient<false>>;
  coupling::CouplerParams cp;
  cp.dt_fluid = 2e-3;  // two bed steps per coupling
  cp.print_advice = false;
  coupling::Coupler<fluid::Prescribed<UpFlow>, dem::FrozenBed, Forces> c(fl, bed, cp);
  for (int k = 0; k < 5; ++k) c.step();
  CHECK(bed.positions() == x);
  CHECK(bed.velocities().isZero(0.0));
  CHECK(bed.step_count() == 10);
  CHECK_THAT(bed.time(), WithinRel(c.time(), 1e-12));
  // Schiller-Naumann at Re = d u / nu = 1e-3 * 0.01 / 1e-6 = 10: C_D = 2.4 (1 + 0.15 * 10^0.687)
  // = 2.4 * (1 + 0.15 * 4.8641) = 4.15107; F = C_D rho pi d^2 u^2 / 8 = 4.15107 * 1000 * pi * 1e-6 * 1e-4 / 8
  // = 1.63012e-7 N per bead (docs/reference.md 2.2); pressure-gradient force -V_p rho grad p =
  // 5.23599e-10 * 1000 * 2 = 1.047198e-6 N per bead, both upward.
  const Vec3 f = bed.total_fluid_force();
  CHECK_THAT(f.y(), WithinRel(2.0 * (1.63012e-7 + 1.047198e-6), 1e-5));
  CHECK(std::abs(f.x()) < 1e-18);
  CHECK_THAT(bed.total_drag().y(), WithinRel(2.0 * 1.63012e-7, 1e-5));
  REQUIRE_THROWS_WITH(dem::FrozenBed(x, ScalarField::Constant(2, r), ScalarField::Constant(1, 1.0), 1e-3),
                      Contains("one entry per particle"));
  REQUIRE_THROWS_WITH(dem::FrozenBed(x, ScalarField::Constant(2, -r), ScalarField::Constant(2, 1.0), 1e-3),
                      Contains("radius = -0.0005 m out of range"));
}

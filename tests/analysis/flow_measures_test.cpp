// SPDX-License-Identifier: MIT
// Pressure on planes, pressure drop and friction factor on a prescribed linear pressure field:
// p = 5 - 2 z (kinematic) in a 12-cell-long duct: between z = 0 and L the drop is 2 L exactly
// (linear layer interpolation and extrapolation reproduce linear fields), and
// f = 2 dp Dh / (L U^2) = 2 * 2 L * 0.02 / (L * 0.1^2) = 8.
#include <cfddem/analysis/friction_factor.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("pressure on planes and friction factor", "[analysis][friction]") {
  geometry::Scene s;
  const double a = 0.02, L = 0.03;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(a, a, L)};
  s.faces[4] = geometry::FaceKind::inlet;
  fluid::Piso::Params p;
  p.cell_size = a / 8;
  fluid::Inlet in;
  in.u_mean = 0.1;
  fluid::Piso f(s, in, p);
  f.set_pressure([](const Vec3& x) { return 5.0 - 2.0 * x.z(); });
  CHECK_THAT(analysis::mean_pressure_on_plane(f, 2, 0.0), WithinAbs(5.0, 1e-12));
  CHECK_THAT(analysis::mean_pressure_on_plane(f, 2, 0.0123), WithinAbs(5.0 - 2.0 * 0.0123, 1e-12));
  const double dp = analysis::pressure_drop(f, 2, 0.0, L);
  CHECK_THAT(dp, WithinAbs(2.0 * L, 1e-12));
  CHECK_THAT(analysis::friction_factor(dp, a, L, 0.1), WithinRel(8.0, 1e-12));
  CHECK_THROWS_AS(analysis::mean_pressure_on_plane(f, 2, 2.0 * L), InvalidArgument);
  CHECK_THROWS_AS(analysis::friction_factor(dp, a, L, 0.0), InvalidArgument);
  // with an outlet on the upper face the outlet plane returns the boundary value 0
  s.faces[5] = geometry::FaceKind::outlet;
  fluid::Piso g(s, in, p);
  g.set_pressure([](const Vec3& x) { return 5.0 - 2.0 * x.z(); });
  CHECK(analysis::mean_pressure_on_plane(g, 2, L) == 0.0);
}

// SPDX-License-Identifier: MIT
// fluid::InletSchedule and StartUp::scheduled: the factor is the piecewise-linear interpolation of
// the breakpoints, bad breakpoints are refused, and both solvers put exactly u_mean x factor(t) x
// area through a uniform inlet on the bottom face of a vertical column.
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/fluid/inlet_schedule.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

TEST_CASE("InletSchedule interpolates its breakpoints", "[fluid][inlet]") {
  const fluid::InletSchedule s({{1.0, 0.0}, {3.0, 1.0}, {4.0, 0.5}});
  CHECK(s(0.0) == 0.0);   // before the first breakpoint: its factor
  CHECK(s(2.0) == 0.5);   // halfway up
  CHECK(s(3.5) == 0.75);  // halfway down from 1 to 0.5
  CHECK(s(9.0) == 0.5);   // after the last: its factor
  CHECK(fluid::InletSchedule{}(123.0) == 1.0);
  REQUIRE_THROWS_WITH(fluid::InletSchedule({{0.0, 0.0}, {1.0, 1.5}}), Contains("factor of breakpoint 1 = 1.5 out of range [0, 1]"));
  REQUIRE_THROWS_WITH(fluid::InletSchedule({{0.0, 0.0}, {0.0, 1.0}}), Contains("time of breakpoint 1 = 0 s is not after"));
}

namespace {
template <class Fluid>
void check_scheduled_flow() {
  // column 8 x 16 x 8 mm, cells of 2 mm, inlet at the bottom (-y), outlet at the top (+y)
  geometry::Scene sc;
  sc.domain = geometry::Box{Vec3::Zero(), Vec3(8e-3, 16e-3, 8e-3)};
  sc.faces[2] = geometry::FaceKind::inlet;
  sc.faces[3] = geometry::FaceKind::outlet;
  fluid::Inlet in;
  in.shape = fluid::InletShape::uniform;
  in.u_mean = 0.02;
  in.start = fluid::StartUp::scheduled;
  in.schedule = fluid::InletSchedule({{0.0, 0.0}, {0.1, 1.0}, {0.2, 0.25}});
  typename Fluid::Params p;
  p.cell_size = 2e-3;
  p.nu = 1e-6;
  Fluid f(sc, in, p);
  const double area = 8e-3 * 8e-3, dt = 0.01;
  for (int k = 1; k <= 25; ++k) {
    f.step(dt);
    const double t = k * dt;
    const double factor = t <= 0.1 ? t / 0.1 : (t <= 0.2 ? 1.0 - 0.75 * (t - 0.1) / 0.1 : 0.25);
    INFO("t = " << t);
    CHECK_THAT(f.inlet_flow(), WithinRel(0.02 * factor * area, 1e-12));
  }
}
}  // namespace

TEST_CASE("both solvers follow a scheduled uniform inlet", "[fluid][inlet]") {
  check_scheduled_flow<fluid::Piso>();
  check_scheduled_flow<fluid::CollocatedPiso>();
}

// SPDX-License-Identifier: MIT
// Quiescent (hydrostatic, no solve) and Prescribed (analytic field) fluids.
#include <cfddem/fluid/prescribed.hpp>
#include <cfddem/fluid/quiescent.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;

namespace {
geometry::Scene unit_box() {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(0.01, 0.02, 0.01)};
  return s;
}
/// Solid-body rotation about z with angular speed w plus a uniform drift, growing linearly in time:
/// U = (1 + t) (-w y, w x, c). Vorticity (1 + t) (0, 0, 2 w); DU/Dt = dU/dt + (U.grad)U =
/// (-w y, w x, c) + (1 + t)^2 (-w^2 x, -w^2 y, 0).
struct Rotation {
  double w = 3.0, c = 0.1;
  Vec3 velocity(const Vec3& x, double t) const { return (1.0 + t) * Vec3(-w * x.y(), w * x.x(), c); }
  Vec3 pressure_gradient(const Vec3& x, double) const { return Vec3(w * w * x.x(), w * w * x.y(), 0.0); }
};
}  // namespace

TEST_CASE("quiescent fluid: zero velocity and hydrostatic pressure gradient", "[fluid][quiescent]") {
  fluid::Quiescent q(unit_box(), fluid::Quiescent::Params{0.001});
  const Vec3 x(0.004, 0.013, 0.002);
  CHECK(q.velocity_at(x).norm() == 0.0);
  // default gravity: the library's one, (0, -9.81, 0) m/s^2; p = g.x = -9.81 * 0.01 at y = 1 cm
  CHECK(q.gravity() == default_gravity());
  CHECK(q.pressure_gradient_at(x).y() == Approx(-9.81));
  CHECK(q.pressure_at(Vec3(0.0, 0.01, 0.0)) == Approx(-0.0981));
  CHECK(q.cells().size() == 10 * 20 * 10);
  q.step(0.1);
  CHECK(q.time() == Approx(0.1));
  CHECK_THROWS_AS(fluid::Quiescent(unit_box(), fluid::Quiescent::Params{-1.0}), InvalidArgument);
}

TEST_CASE("prescribed field: velocity, vorticity and material derivative", "[fluid][prescribed]") {
  fluid::Prescribed<Rotation> f(unit_box(), Rotation{}, fluid::Prescribed<Rotation>::Params{0.001});
  f.step(0.5);
  const Vec3 x(0.004, 0.013, 0.002);
  const double w = 3.0, s = 1.5;
  CHECK((f.velocity_at(x) - s * Vec3(-w * x.y(), w * x.x(), 0.1)).norm() < 1e-15);
  CHECK((f.vorticity_at(x) - Vec3(0.0, 0.0, 2.0 * w * s)).norm() < 1e-8);
  const Vec3 acc = Vec3(-w * x.y(), w * x.x(), 0.1) + s * s * Vec3(-w * w * x.x(), -w * w * x.y(), 0.0);
  CHECK((f.acceleration_at(x) - acc).norm() < 1e-8);
  CHECK(f.pressure_gradient_at(x).x() == Approx(w * w * x.x()));
}

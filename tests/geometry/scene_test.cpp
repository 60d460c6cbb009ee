// SPDX-License-Identifier: MIT
// Geometry of shared/scenes/duct-cavity.md: duct 1 Dh x 1 Dh, inlet channel 1.5 Dh, cavity 4 Dh long
// and 0.5 Dh deep, block z 1.5..2.5 Dh full height, outlet channel 3 Dh, total 8.5 Dh. The open fluid
// volume is 7.5 Dh^3 of channel without the block plus 2 Dh^3 of cavity = 9.5 Dh^3.
#include <cfddem/geometry/duct_cavity.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using namespace cfddem::geometry;
using Catch::Matchers::WithinRel;

TEST_CASE("box queries", "[geometry]") {
  const Box b{Vec3(0, 0, 0), Vec3(1, 2, 3)};
  CHECK(b.volume() == 6.0);
  CHECK(b.contains(Vec3(0.5, 1.0, 3.0)));
  CHECK_FALSE(b.contains(Vec3(-0.1, 1.0, 1.0)));
  CHECK(b.closest_point(Vec3(2, 1, 1)) == Vec3(1, 1, 1));            // face
  CHECK(b.closest_point(Vec3(2, 3, 1)) == Vec3(1, 2, 1));            // edge
  CHECK(b.closest_point(Vec3(-1, -1, -1)) == Vec3(0, 0, 0));         // corner
  CHECK(b.closest_point(Vec3(0.5, 0.5, 0.5)) == Vec3(0.5, 0.5, 0.5));  // inside
  CHECK(b.overlaps(Box{Vec3(0.5, 0.5, 0.5), Vec3(4, 4, 4)}));
  CHECK_FALSE(b.overlaps(Box{Vec3(1, 0, 0), Vec3(2, 1, 1)}));  // touching faces only
  CHECK_THROWS_AS((Box{Vec3(0, 0, 0), Vec3(1, 0, 1)}.validate()), InvalidArgument);
}

TEST_CASE("plane signed distance", "[geometry]") {
  const auto p = Plane::through(Vec3(0, 1, 0), Vec3(0, 2, 0));
  CHECK(p.normal == Vec3::UnitY());
  CHECK(p.signed_distance(Vec3(5, 3, 1)) == 2.0);
  CHECK(p.signed_distance(Vec3(5, 0, 1)) == -1.0);
  CHECK_THROWS_AS(Plane::through(Vec3::Zero(), Vec3::Zero()), InvalidArgument);
}

TEST_CASE("duct-cavity scene matches the scene description", "[geometry]") {
  const Scene s = duct_cavity();
  const double dh = 0.02;
  CHECK(s.domain.lo.isApprox(Vec3(-0.01, -0.01, -0.03)));
  CHECK(s.domain.hi.isApprox(Vec3(0.01, 0.02, 0.14)));
  CHECK(s.faces[4] == FaceKind::inlet);
  CHECK(s.faces[5] == FaceKind::outlet);
  CHECK(s.faces[2] == FaceKind::wall);
  // Open volume by midpoint sampling on a grid of 24 points per Dh (cell centres never hit a face).
  const int n = 24;
  const double h = dh / n;
  long open = 0;
  for (double x = s.domain.lo.x() + h / 2; x < s.domain.hi.x(); x += h)
    for (double y = s.domain.lo.y() + h / 2; y < s.domain.hi.y(); y += h)
      for (double z = s.domain.lo.z() + h / 2; z < s.domain.hi.z(); z += h)
        if (s.is_open(Vec3(x, y, z))) ++open;
  CHECK_THAT(open * h * h * h, WithinRel(9.5 * dh * dh * dh, 1e-9));
  // Points: in the cavity under the block (open), inside the block, inside the upstream floor.
  CHECK(s.is_open(Vec3(0.0, -0.005, 0.04)));
  CHECK(s.is_solid(Vec3(0.0, 0.01, 0.04)));
  CHECK(s.is_solid(Vec3(0.0, -0.005, -0.01)));
  CHECK(s.face_plane(3).signed_distance(Vec3(0, 0.015, 0)) == Approx(0.005));
  CHECK_THROWS_AS(duct_cavity(DuctCavityParams{.dh = -1.0}), InvalidArgument);
}

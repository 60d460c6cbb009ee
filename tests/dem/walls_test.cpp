// SPDX-License-Identifier: MIT
// WallSet from the duct-cavity scene: faces, outlet, solid boxes by closest point (face, edge,
// corner, inside), hand-computed distances.
#include <cfddem/dem/walls/wall_set.hpp>
#include <cfddem/geometry/duct_cavity.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using namespace cfddem::dem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("walls from the duct-cavity scene", "[dem][walls]") {
  const geometry::Scene s = geometry::duct_cavity();
  const WallSet w(s);
  CHECK(w.planes().size() == 5);  // -x, +x, -y, +y walls and the -z inlet
  CHECK(w.outlets().size() == 1);
  CHECK(w.boxes().size() == 3);   // floor upstream, floor downstream, block
  CHECK(w.size() == 8);
  CHECK(w.past_outlet(Vec3(0, 0.01, 0.1401)));
  CHECK_FALSE(w.past_outlet(Vec3(0, 0.01, 0.1399)));
  const int floor_down = 5 + 1, block = 5 + 2;
  // Above the downstream floor (y = 0 there): distance 1 mm, normal +y.
  const WallContact a = w.contact(floor_down, Vec3(0, 1e-3, 0.1));
  CHECK_THAT(a.gap, WithinRel(1e-3, 1e-12));
  CHECK_THAT(a.n.y(), WithinRel(1.0, 1e-12));
  // Edge of the downstream floor at (y = 0, z = 0.08), point 0.6 mm up and 0.8 mm upstream: 1 mm.
  const WallContact b = w.contact(floor_down, Vec3(0, 0.6e-3, 0.08 - 0.8e-3));
  CHECK_THAT(b.gap, WithinRel(1e-3, 1e-12));
  CHECK_THAT(b.n.y(), WithinRel(0.6, 1e-12));
  CHECK_THAT(b.n.z(), WithinRel(-0.8, 1e-12));
  // Corner of the block at (x = 0.01, y = 0, z = 0.03), point offset (+1, -2, -2) mm: 3 mm.
  const WallContact c = w.contact(block, Vec3(0.01 + 1e-3, -2e-3, 0.03 - 2e-3));
  CHECK_THAT(c.gap, WithinRel(3e-3, 1e-12));
  CHECK_THAT(c.n.x(), WithinAbs(1.0 / 3.0, 1e-12));
  CHECK_THAT(c.n.y(), WithinAbs(-2.0 / 3.0, 1e-12));
  // Centre inside the block, 0.2 mm below its floor face: pushed out through y = 0 (gap -0.2 mm).
  const WallContact d = w.contact(block, Vec3(0, 0.2e-3, 0.04));
  CHECK_THAT(d.gap, WithinRel(-0.2e-3, 1e-9));
  CHECK_THAT(d.n.y(), WithinRel(-1.0, 1e-12));
}

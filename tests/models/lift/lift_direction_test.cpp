// SPDX-License-Identifier: MIT
// Lift direction (issue 4): in the shear flow U_x = G y (G > 0, vorticity (0,0,-G)) a particle
// lagging the fluid (u_r = u_f - u_p along +x) is pushed toward the faster fluid (+y); one leading
// the fluid is pushed toward -y. Holds for Saffman-Mei and Loth-Dorgan at e in their positive-J*
// range (e = 0.316 here); CFDEMcoupling-PUBLIC's variant with a spin equal to the vorticity pushes
// the wrong way (docs/reference.md 10.2c), which is why it is not the default.
#include <cfddem/models/lift.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using namespace cfddem::lift;

namespace {
ForceInput shear(double slip_x) {
  ForceInput in;
  in.u_r = Vec3(slip_x, 0, 0);
  in.vorticity = Vec3(0, 0, -10.0);
  in.spin = Vec3(0, 0, -10.0);
  return in;
}
}  // namespace

TEMPLATE_TEST_CASE("a lagging particle moves toward the faster fluid", "[models][lift][direction]", SaffmanMei,
                   LothDorgan, LothDorganSecondOrder) {
  const TestType law{};
  CHECK(law.force(shear(0.01)).y() > 0.0);
  CHECK(law.force(shear(-0.01)).y() < 0.0);
  CHECK(std::abs(law.force(shear(0.01)).x()) < 1e-12 * law.force(shear(0.01)).norm());
}

TEST_CASE("CFDEMcoupling-PUBLIC Mei lift points the other way", "[models][lift][direction]") {
  CHECK(MeiCfdemPublic{}.force(shear(0.01)).y() < 0.0);
}

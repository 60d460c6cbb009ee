// SPDX-License-Identifier: MIT
// The LIGGGHTS set-up commands dem::Liggghts builds from a scene (no LIGGGHTS needed): walls for the
// wall and inlet faces, none for outlets, primitives for axis planes, STL meshes for solid boxes,
// the material table per type and per type pair.
#include <cfddem/dem/liggghts/scene_commands.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

using namespace cfddem;
using Catch::Matchers::Contains;

namespace {
bool has(const std::vector<std::string>& c, const std::string& s) { return std::find(c.begin(), c.end(), s) != c.end(); }
long count_prefix(const std::vector<std::string>& c, const std::string& p) {
  return std::count_if(c.begin(), c.end(), [&](const std::string& x) { return x.rfind(p, 0) == 0; });
}
}  // namespace

TEST_CASE("liggghts::scene_commands maps the scene, materials and parameters", "[liggghts]") {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(0.02, 0.04, 0.01)};
  s.faces[0] = geometry::FaceKind::inlet;
  s.faces[3] = geometry::FaceKind::outlet;
  s.planes.push_back(geometry::Plane{Vec3(0.0, 0.0, 0.004), Vec3(0.0, 0.0, 1.0)});
  s.solids.push_back(geometry::Box{Vec3(-1.0, -1.0, -1.0), Vec3(0.01, 0.005, 1.0)});
  dem::MaterialTable mt({Material{2500.0, 1e8, 0.23}, Material{1200.0, 2e8, 0.37}}, dem::Interaction{0.5, 0.3, 0.2, 0.0});
  mt.set_interaction(0, 1, dem::Interaction{0.6, 0.4, 0.1, 0.0});
  dem::EngineParams p;
  p.dt = 2e-6;
  p.skin = 1e-4;
  p.wall_type = 1;
  const auto c = dem::liggghts::scene_commands(s, mt, p, dem::liggghts::rolling_style<dem::rolling::Cdt>(), true, 4242);
  CHECK(has(c, "create_box 2 cfddem_box"));
  CHECK(has(c, "soft_particles yes"));  // LIGGGHTS' modulus range check off: cfddem checks its own inputs
  CHECK(has(c, "hard_particles yes"));
  // box widened by max(5 % of 0.04 m, 4 skins) = 2 mm
  CHECK(count_prefix(c, "region cfddem_box block -0.002 0.02") == 1);
  CHECK(has(c, "fix cfddem_youngsModulus all property/global youngsModulus peratomtype 100000000 200000000"));
  CHECK(has(c, "fix cfddem_coefficientRestitution all property/global coefficientRestitution peratomtypepair 2 0.5 0.59999999999999998 0.59999999999999998 0.5"));
  CHECK(has(c, "pair_style gran model hertz tangential history rolling_friction cdt"));
  CHECK(has(c, "timestep 1.9999999999999999e-06"));
  // 5 faces (the outlet is none), one plane, walls of type wall_type + 1 = 2
  CHECK(count_prefix(c, "fix cfddem_face") == 5);
  CHECK_FALSE(has(c, "fix cfddem_face3 all wall/gran model hertz tangential history rolling_friction cdt primitive type 2 yplane 0.040000000000000001"));
  CHECK(has(c, "fix cfddem_face0 all wall/gran model hertz tangential history rolling_friction cdt primitive type 2 xplane 0"));
  CHECK(has(c, "fix cfddem_plane0 all wall/gran model hertz tangential history rolling_friction cdt primitive type 2 zplane 0.0040000000000000001"));
  CHECK(count_prefix(c, "region cfddem_outlet3 block") == 1);
  CHECK(has(c, "fix cfddem_cfd_force all couple/cfd/force/implicit"));
  // the solid, clipped to 1 mm inside the LIGGGHTS box: 12 facets
  const auto stl = dem::liggghts::solid_file(4242, 0);
  std::ifstream f(stl);
  REQUIRE(f.good());
  std::string line;
  int facets = 0;
  while (std::getline(f, line)) facets += line.find("facet normal") != std::string::npos;
  CHECK(facets == 12);
  dem::liggghts::remove_scene_files(s, 4242);
  CHECK_FALSE(std::filesystem::exists(stl));
  // an oblique plane has no LIGGGHTS primitive
  s.planes.push_back(geometry::Plane::through(Vec3::Zero(), Vec3(1.0, 0.0, 1.0)));
  REQUIRE_THROWS_WITH(dem::liggghts::scene_commands(s, mt, p, "", false, 1), Contains("axis-aligned planes only"));
}

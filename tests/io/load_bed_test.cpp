// SPDX-License-Identifier: MIT
// Bed loading (io/load_bed.hpp): an engine's beads written as CSV and loaded into a fresh engine keep
// their ids, types, radii, positions and velocities bit for bit; every bad-file case is refused with
// the file line and the bead id; nothing is added on a refusal; the engine's later ids continue
// after the loaded ones.
#include <cfddem/dem/engine.hpp>
#include <cfddem/dem/insert/random.hpp>
#include <cfddem/io/load_bed.hpp>
#include <cfddem/io/particles_csv.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace cfddem;
using Catch::Matchers::Contains;

namespace {

std::string tmp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cfddem_load_bed_test_" + name)).string();
}

geometry::Scene box_scene() {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3(0, 0, 0), Vec3(0.02, 0.02, 0.02)};
  s.solids.push_back(geometry::Box{Vec3(0.015, 0.0, 0.0), Vec3(0.02, 0.005, 0.02)});  // a step on the floor
  return s;
}

dem::MaterialTable two_types() {
  return dem::MaterialTable({Material{2500.0, 6.3e10, 0.23}, Material{7800.0, 2.0e11, 0.3}}, dem::Interaction{});
}

dem::EngineParams params() {
  dem::EngineParams p;
  p.dt = 1e-7;
  p.skin = 2e-4;
  return p;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string p = tmp_path(name);
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST_CASE("a bed written and loaded keeps ids, types, radii and state bitwise", "[io][bed]") {
  dem::Engine<> a(box_scene(), two_types(), params());
  dem::Random rng(7);
  // 60 beads on a lattice with radii 0.3-0.45 mm, types alternating in irregular runs
  for (int i = 0; i < 60; ++i) {
    const Vec3 x(0.002 + 0.0025 * (i % 5), 0.007 + 0.0025 * ((i / 5) % 4), 0.002 + 0.0025 * (i / 20));
    a.add_particle((i / 7) % 2, 0.3e-3 + 0.15e-3 * rng.uniform(), x, Vec3(rng.uniform(-1, 1), 0.0, 0.1),
                   Vec3(0.0, rng.uniform(-10, 10), 0.0));
  }
  for (std::int64_t id : {3, 17, 40}) a.remove_particle(id);  // gaps in the ids
  a.step(20);  // reorders into cell order at the first build: file order != id order
  const std::string path = tmp_path("round_trip.csv");
  io::write_particles_csv(path, a.particles());

  dem::Engine<> b(box_scene(), two_types(), params());
  const io::BedLoadReport rep = io::load_bed(b, path);
  const dem::ParticleSet& pa = a.particles();
  const dem::ParticleSet& pb = b.particles();
  REQUIRE(rep.beads == 57);
  REQUIRE(pb.size() == pa.size());
  CHECK(rep.types_from_file);
  CHECK(rep.velocities_from_file);
  CHECK(rep.add_calls > 2);  // several runs of equal type
  for (Index i = 0; i < pa.size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    CHECK(pb.id[k] == pa.id[k]);
    CHECK(pb.type[k] == pa.type[k]);
    CHECK(pb.radius[i] == pa.radius[i]);
    CHECK(pb.mass[i] == pa.mass[i]);  // from the type's density
    CHECK(pb.x.col(i) == pa.x.col(i));
    CHECK(pb.v.col(i) == pa.v.col(i));
    CHECK(pb.omega.col(i) == pa.omega.col(i));
    CHECK(pb.index_of(pa.id[k]) == i);
  }
  CHECK(pb.index_of(3) == -1);  // a removed id stays absent
  CHECK(rep.min_id == 0);
  CHECK(rep.max_id == 59);
  // later beads get ids after the loaded ones (ids are never reused)
  CHECK(b.add_particle(0, 0.3e-3, Vec3(0.01, 0.018, 0.018)) == 60);
  // at rest when asked
  dem::Engine<> c(box_scene(), two_types(), params());
  io::BedLoadParams rest;
  rest.keep_velocities = false;
  io::load_bed(c, path, rest);
  CHECK(c.particles().v.isZero(0.0));
  CHECK(c.particles().omega.isZero(0.0));
  // the same ids into an engine that already handed them out: refused, nothing added
  REQUIRE_THROWS_WITH(io::load_bed(b, path), Contains("the engine has handed out ids up to 60 already, and ids are never reused"));
  CHECK(b.particle_count() == 58);
  std::remove(path.c_str());
}

TEST_CASE("a bed without type or velocity columns gets the default type, at rest", "[io][bed]") {
  const std::string p = write("plain.csv", "id,x,y,z,radius\n10,0.005,0.01,0.005,4e-4\n\n4,0.01,0.01,0.005,5e-4\n");
  dem::Engine<> e(box_scene(), two_types(), params());
  io::BedLoadParams bp;
  bp.default_type = 1;
  const io::BedLoadReport rep = io::load_bed(e, p, bp);
  REQUIRE(e.particle_count() == 2);
  CHECK(!rep.types_from_file);
  CHECK(e.particles().id[0] == 10);
  CHECK(e.particles().id[1] == 4);
  CHECK(e.particles().type[1] == 1);
  CHECK(e.particles().radius[1] == 5e-4);
  // mass of a steel bead: 7800 * 4/3 pi (5e-4)^3 = 4.0841e-6 kg
  CHECK_THAT(e.particles().mass[1], Catch::Matchers::WithinRel(4.0841e-6, 1e-4));
  CHECK(e.add_particle(0, 4e-4, Vec3(0.005, 0.015, 0.01)) == 11);
  std::remove(p.c_str());
}

TEST_CASE("every bad bed file is refused naming the line and the bead", "[io][bed]") {
  const std::string h = "id,x,y,z,radius\n";
  const std::string good = "1,0.005,0.01,0.005,4e-4\n2,0.01,0.01,0.005,4e-4\n";  // lines 2 and 3
  struct Case {
    const char* name;
    std::string text;
    const char* expect;
  };
  const std::vector<Case> cases = {
      {"nan_x", h + good + "3,nan,0.01,0.01,4e-4\n", "line 4 column 'x': 'nan' is not finite"},
      {"inf_y", h + good + "3,0.01,inf,0.01,4e-4\n", "line 4 column 'y': 'inf' is not finite"},
      {"negative_radius", h + good + "3,0.01,0.01,0.01,-1\n", "line 4 column 'radius': radius -1 m is not positive"},
      {"zero_radius", h + good + "3,0.01,0.01,0.01,0\n", "line 4 column 'radius': radius 0 m is not positive"},
      {"malformed", h + good + "3,0.01,0.0x1,0.01,4e-4\n", "line 4 column 'y': '0.0x1' is not a number"},
      {"missing_value", h + good + "3,0.01,0.01,0.01\n", "line 4 column 'radius': missing value"},
      {"missing_column", "id,x,y,radius\n1,0,0,1e-3\n", "has no column 'z'"},
      {"empty", h, "holds no bead"},
      {"outside", h + good + "3,0.01,0.01,0.03,4e-4\n", "line 4 (bead id 3): centre outside the domain box"},
      {"in_solid", h + good + "3,0.018,0.002,0.01,4e-4\n", "line 4 (bead id 3): centre inside a solid"},
      {"wall", h + good + "3,0.01,0.0002,0.01,4e-4\n", "line 4 (bead id 3): penetrates the wall of face 2 by 0.5"},
      {"solid_face", h + good + "3,0.0148,0.003,0.01,4e-4\n", "line 4 (bead id 3): penetrates solid box 0 by 0.5"},
      {"overlap", h + good + "3,0.0057,0.01,0.005,4e-4\n",
       "bed.csv line 4 (bead id 3): overlaps line 2 (bead id 1) by 0.25 of the smaller radius (accepted: 0.05"},
      {"duplicate", h + good + "\n2,0.01,0.015,0.005,4e-4\n", "bed.csv line 5 (bead id 2): id also used at line 3 (bead id 2)"},
      {"negative_id", h + good + "-3,0.01,0.015,0.005,4e-4\n", "line 4 (bead id -3): id is negative"},
      {"bad_type", "id,x,y,z,radius,type\n1,0.005,0.01,0.005,4e-4,0\n2,0.01,0.01,0.005,4e-4,2\n",
       "line 3 (bead id 2): type 2 is not a material type (accepted: 0 to 1)"},
      {"nan_velocity",
       "id,x,y,z,radius,vx,vy,vz,omegax,omegay,omegaz\n1,0.005,0.01,0.005,4e-4,0,nan,0,0,0,0\n",
       "line 2 column 'vy': 'nan' is not finite"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::string dir = tmp_path(c.name);
    std::filesystem::create_directories(dir);
    const std::string p = dir + "/bed.csv";
    std::ofstream(p) << c.text;
    dem::Engine<> e(box_scene(), two_types(), params());
    REQUIRE_THROWS_WITH(io::load_bed(e, p), Contains(c.expect));
    CHECK(e.particle_count() == 0);  // nothing added
    std::filesystem::remove_all(dir);
  }
  // a wider accepted overlap is named by the caller's setting, and must fit the engine's
  const std::string p = write("overlap_ok.csv", h + good + "3,0.0057,0.01,0.005,4e-4\n");
  dem::Engine<> e(box_scene(), two_types(), params());
  io::BedLoadParams wide;
  wide.check.overlap_max = 0.3;
  wide.check.overlap_name = "bed_overlap_max";
  REQUIRE_THROWS_WITH(io::load_bed(e, p, wide),
                      Contains("bed_overlap_max = 0.3 exceeds the engine's EngineParams::max_placement_overlap = 0.1"));
  dem::EngineParams loose = params();
  loose.max_placement_overlap = 0.3;
  loose.max_contact_overlap = 0.5;
  dem::Engine<> e2(box_scene(), two_types(), loose);
  CHECK(io::load_bed(e2, p, wide).beads == 3);
  std::remove(p.c_str());
  REQUIRE_THROWS_WITH(io::read_bed("bed.txt"), Contains("is not a bed file this library reads"));
  REQUIRE_THROWS_WITH(io::read_bed(tmp_path("no_such_bed.csv")), Contains("cannot open"));
  io::BedCheckParams bad;
  bad.overlap_max = 1.0;
  REQUIRE_THROWS_WITH(io::check_bed(io::ParticleTable{}, "x", box_scene(), bad), Contains("overlap_max = 1"));
}

TEST_CASE("given ids are checked before the engine changes anything", "[io][bed][dem]") {
  dem::Engine<> e(box_scene(), two_types(), params());
  e.add_particle(0, 0.4e-3, Vec3(0.005, 0.01, 0.005));  // id 0
  const double limit = e.limits().smallest;
  ScalarField r(1);
  r << 0.2e-3;  // a smaller bead would tighten the time-step limits if admitted
  Vec3Field x(3, 1);
  x.col(0) = Vec3(0.01, 0.015, 0.01);
  const std::vector<std::int64_t> used{0}, gap{1 + dem::ParticleSet::max_id_gap}, fine{100};
  REQUIRE_THROWS_WITH(e.add_particles(0, r, x, {}, {}, used), Contains("id 0 out of range [1, "));
  REQUIRE_THROWS_WITH(e.add_particles(0, r, x, {}, {}, gap), Contains("ids are stored densely"));
  const std::vector<std::int64_t> two{5, 5};
  ScalarField r2(2);
  r2 << 0.2e-3, 0.2e-3;
  Vec3Field x2(3, 2);
  x2.col(0) = Vec3(0.01, 0.015, 0.01);
  x2.col(1) = Vec3(0.005, 0.015, 0.01);
  REQUIRE_THROWS_WITH(e.add_particles(0, r2, x2, {}, {}, two), Contains("id 5 given twice"));
  REQUIRE_THROWS_WITH(e.add_particles(0, r2, x2, {}, {}, fine), Contains("id and position counts differ"));
  CHECK(e.limits().smallest == limit);  // unchanged by the refusals
  CHECK(e.particle_count() == 1);
  CHECK(e.add_particles(0, r, x, {}, {}, fine) == 100);
  CHECK(e.particles().index_of(100) == 1);
  CHECK(e.particles().index_of(50) == -1);
  CHECK(e.add_particle(0, 0.4e-3, Vec3(0.015, 0.015, 0.015)) == 101);
}

TEST_CASE("a checkpoint's DEM section loads as a bed: ids, types, radii and state bitwise", "[io][bed][checkpoint]") {
  dem::Engine<> a(box_scene(), two_types(), params());
  dem::Random rng(11);
  for (int i = 0; i < 40; ++i) {
    const Vec3 x(0.002 + 0.0025 * (i % 5), 0.007 + 0.0025 * ((i / 5) % 4), 0.002 + 0.005 * (i / 20));
    a.add_particle((i / 3) % 2, 0.3e-3 + 0.15e-3 * rng.uniform(), x, Vec3(rng.uniform(-1, 1), 0.0, 0.1));
  }
  a.remove_particle(5);
  a.step(20);
  const std::string path = tmp_path("bed.ckpt");
  checkpoint::Writer w;
  a.save_state(w);
  w.write_file(path);

  // into another configuration (a longer DEM step, so the restart's configuration check would refuse it)
  dem::EngineParams p2 = params();
  p2.dt = 1.5e-7;
  dem::Engine<> b(box_scene(), two_types(), p2);
  const io::BedLoadReport rep = io::load_bed(b, path);
  REQUIRE(rep.beads == 39);
  CHECK(rep.types_from_file);
  CHECK(rep.velocities_from_file);
  const dem::ParticleSet& pa = a.particles();
  const dem::ParticleSet& pb = b.particles();
  REQUIRE(pb.size() == pa.size());
  for (Index i = 0; i < pa.size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    CHECK(pb.id[k] == pa.id[k]);
    CHECK(pb.type[k] == pa.type[k]);
    CHECK(pb.radius[i] == pa.radius[i]);
    CHECK(pb.x.col(i) == pa.x.col(i));
    CHECK(pb.v.col(i) == pa.v.col(i));
    CHECK(pb.omega.col(i) == pa.omega.col(i));
  }
  CHECK(pb.index_of(5) == -1);

  // a checkpoint without a DEM section, and a damaged one, are refused by name
  const std::string nodem = tmp_path("nodem.ckpt");
  checkpoint::Writer w2;
  w2.begin_section("fall_record", "test::record", 1);
  w2.put("time", 0.5);
  w2.end_section();
  w2.write_file(nodem);
  CHECK_THROWS_WITH(io::read_bed(nodem), Contains("no section 'dem'") && Contains("fall_record:test::record"));
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('\x5a');
  }
  CHECK_THROWS_AS(io::read_bed(path), InvalidArgument);
  CHECK_THROWS_WITH(io::read_bed(tmp_path("bed.dat")), Contains("*.ckpt"));
  std::remove(path.c_str());
  std::remove(nodem.c_str());
}

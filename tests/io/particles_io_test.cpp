// SPDX-License-Identifier: MIT
// Particle CSV round trip (bitwise, 17 significant digits), reading the shared bed, bad files
// rejected with the line and column; VTK .vtp/.pvd well formed (python3's XML parser when present,
// plus a read-back of the numbers in C++).
#include <cfddem/dem/insert/random.hpp>
#include <cfddem/io/particles_csv.hpp>
#include <cfddem/io/particles_vtk.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

using namespace cfddem;
using namespace cfddem::io;
using Catch::Matchers::Contains;

namespace {

std::string tmp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cfddem_io_test_" + name)).string();
}

ParticleTable random_table(Index n, bool vel, bool type) {
  dem::Random rng(123);
  ParticleTable t;
  t.has_velocity = vel;
  t.has_type = type;
  t.x.resize(3, n);
  t.radius.resize(n);
  if (vel) {
    t.v.resize(3, n);
    t.omega.resize(3, n);
  }
  for (Index i = 0; i < n; ++i) {
    t.id.push_back(5 * i + 3);
    // values over many decades and both signs (subnormals too), including ones with no short decimal form
    t.x.col(i) = Vec3(rng.uniform(-1, 1), 1e-7 * rng.uniform(), 1e5 * rng.uniform(-1, 1));
    t.radius[i] = 1e-4 + 1e-3 * rng.uniform();
    if (vel) {
      t.v.col(i) = Vec3(rng.uniform(-1, 1), -1e-310 * rng.uniform(), 3.0);
      t.omega.col(i) = Vec3(1.0 / 3.0, rng.uniform(-1e3, 1e3), 0.0);
    }
    if (type) t.type.push_back(static_cast<int>(i % 3));
  }
  return t;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("particle CSV round trip is exact", "[io][csv]") {
  const bool vel = GENERATE(false, true);
  const bool type = GENERATE(false, true);
  const ParticleTable a = random_table(500, vel, type);
  const std::string p = tmp_path("roundtrip.csv");
  write_particles_csv(p, a);
  const ParticleTable b = read_particles_csv(p);
  REQUIRE(b.size() == 500);
  CHECK(b.has_velocity == vel);
  CHECK(b.has_type == type);
  CHECK(b.id == a.id);
  CHECK(b.x == a.x);  // bitwise
  CHECK(b.radius == a.radius);
  if (vel) {
    CHECK(b.v == a.v);
    CHECK(b.omega == a.omega);
  }
  if (type) CHECK(b.type == a.type);
  std::remove(p.c_str());
}

TEST_CASE("ParticleSet written and read back", "[io][csv]") {
  dem::ParticleSet ps;
  ps.add(0, 7e-4, 2500.0, Vec3(0.001, 0.002, 0.003), Vec3(0.1, 0.0, -0.2), Vec3(0, 5, 0));
  ps.add(1, 5e-4, 2500.0, Vec3(-0.001, 0.0, 1.0 / 7.0));
  const std::string p = tmp_path("set.csv");
  write_particles_csv(p, ps);
  const std::string text = slurp(p);
  CHECK(text.rfind("id,x,y,z,radius,vx,vy,vz,omegax,omegay,omegaz,type\n", 0) == 0);
  const ParticleTable t = read_particles_csv(p);
  REQUIRE(t.size() == 2);
  CHECK(t.x == ps.x);
  CHECK(t.v == ps.v);
  CHECK(t.omega == ps.omega);
  CHECK(t.type == ps.type);
  CHECK(t.id == ps.id);
  std::remove(p.c_str());
}

TEST_CASE("reads the shared settled bed", "[io][csv]") {
  const std::string p = std::string(CFDDEM_SHARED_DATA) + "/settled_cavity_full.csv";
  if (!std::filesystem::exists(p)) {
    WARN("shared data not found at " << p << "; skipped");
    return;
  }
  const ParticleTable t = read_particles_csv(p);
  // data/README.md: 7,000 spheres of radius 7.0e-4 m, ids 1..7000, in x 0..0.02, y -0.01..0.02, z 0.03..0.11
  REQUIRE(t.size() == 7000);
  CHECK(t.has_velocity);
  CHECK_FALSE(t.has_type);
  CHECK(t.id.front() == 1);
  CHECK(t.x(0, 0) == 5.8725988782171714e-03);  // first row of the file, parsed exactly
  CHECK(t.omega(2, 0) == 4.9897161640604509e-02);
  std::set<std::int64_t> ids(t.id.begin(), t.id.end());
  CHECK(ids.size() == 7000);
  for (Index i = 0; i < t.size(); ++i) {
    REQUIRE_THAT(t.radius[i], Catch::Matchers::WithinRel(7e-4, 1e-14));
    REQUIRE(t.x(0, i) > 0.0);
    REQUIRE(t.x(0, i) < 0.02);
    REQUIRE(t.x(1, i) > -0.01);
    REQUIRE(t.x(2, i) > 0.03);
    REQUIRE(t.x(2, i) < 0.11);
  }
}

TEST_CASE("bad CSV files are rejected naming the line and column", "[io][csv]") {
  const std::string p = tmp_path("bad.csv");
  {
    std::ofstream o(p);
    o << "id,x,y,radius\n1,0,0,1e-3\n";
  }
  REQUIRE_THROWS_WITH(read_particles_csv(p), Contains("has no column 'z'"));
  {
    std::ofstream o(p);
    o << "id,x,y,z,radius\n1,0,0,0,1e-3\n2,0,0.5x,0,1e-3\n";
  }
  REQUIRE_THROWS_WITH(read_particles_csv(p), Contains("line 3 column 'y': '0.5x' is not a number"));
  {
    std::ofstream o(p);
    o << "id,x,y,z,radius,vx\n1,0,0,0,1e-3,0\n";
  }
  REQUIRE_THROWS_WITH(read_particles_csv(p), Contains("only some of vx"));
  {
    std::ofstream o(p);
    o << "id,x,y,z,radius\n1,0,0,0\n";
  }
  REQUIRE_THROWS_WITH(read_particles_csv(p), Contains("line 2 column 'radius': missing value"));
  std::remove(p.c_str());
  REQUIRE_THROWS_WITH(read_particles_csv(tmp_path("does_not_exist.csv")), Contains("cannot open"));
}

TEST_CASE("VTK PolyData and PVD series are well formed", "[io][vtk]") {
  const ParticleTable t = random_table(50, true, true);
  const std::string dir = tmp_path("vtk");
  std::filesystem::create_directories(dir);
  PvdSeries series(dir + "/series.pvd");
  for (int k = 0; k < 3; ++k) {
    const std::string f = "particles_" + std::to_string(k) + ".vtp";
    write_particles_vtp(dir + "/" + f, t);
    series.add(0.1 * k, f);
  }
  CHECK(series.size() == 3);
  const std::string text = slurp(dir + "/particles_1.vtp");
  CHECK(text.find("NumberOfPoints=\"50\"") != std::string::npos);
  for (const char* name : {"\"radius\"", "\"velocity\"", "\"omega\"", "\"id\"", "\"type\"", "\"connectivity\"", "\"offsets\""})
    CHECK(text.find(std::string("Name=") + name) != std::string::npos);
  // read the Points block back: 50 x 3 numbers equal to the positions
  {
    const auto at = text.find("<Points>");
    REQUIRE(at != std::string::npos);
    std::istringstream s(text.substr(text.find('>', text.find("<DataArray", at)) + 1));
    for (Index i = 0; i < 50; ++i)
      for (int k = 0; k < 3; ++k) {
        double v = 0.0;
        s >> v;
        REQUIRE(v == t.x(k, i));
      }
  }
  // a real XML parser, when python3 is available (it is on the CI image)
  if (std::system("python3 -c 'import xml.etree.ElementTree' > /dev/null 2>&1") == 0) {
    const std::string check =
        "python3 -c \"import sys, xml.etree.ElementTree as E\n"
        "r = E.parse(sys.argv[1]).getroot(); p = r.find('PolyData/Piece')\n"
        "n = int(p.get('NumberOfPoints'))\n"
        "arrs = {a.get('Name'): a.text.split() for a in p.iter('DataArray')}\n"
        "assert r.get('type') == 'PolyData' and n == 50, 'header'\n"
        "assert len(arrs['radius']) == n and len(arrs['velocity']) == 3 * n and len(arrs['id']) == n, 'sizes'\n"
        "c = E.parse(sys.argv[2]).getroot(); d = c.findall('Collection/DataSet')\n"
        "assert len(d) == 3 and d[2].get('file') == 'particles_2.vtp', 'pvd'\n"
        "\" '" + dir + "/particles_1.vtp' '" + dir + "/series.pvd'";
    CHECK(std::system(check.c_str()) == 0);
  } else {
    WARN("python3 not found: XML well-formedness not checked by a parser");
  }
  std::filesystem::remove_all(dir);
}

// SPDX-License-Identifier: MIT
// The checkpoint container (core/checkpoint_archive.hpp) and the bad-file cases of
// docs/checkpoint.md: every defect gives an InvalidArgument naming what does not match, and nothing
// is loaded. The restart guarantee itself is checked in new processes by checkpoint_restart.cpp.
#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/coupling.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/fluid/quiescent.hpp>
#include <cfddem/io/checkpoint.hpp>
#include <cfddem/models.hpp>

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace cfddem;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("cfddem_ckpt_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

template <class Rolling = dem::rolling::None>
dem::Engine<dem::contact::HertzMindlin, Rolling> small_engine(double dt = 1e-5) {
  geometry::Scene scene;
  scene.domain = geometry::Box{Vec3::Zero(), Vec3(0.01, 0.01, 0.01)};
  dem::EngineParams ep;
  ep.dt = dt;
  ep.skin = 0.3e-3;
  dem::Engine<dem::contact::HertzMindlin, Rolling> e(scene, dem::MaterialTable({Material{2500.0, 5e6, 0.25}}), ep);
  return e;
}

/// An engine with three spheres in contact with each other and the floor, stepped a little.
std::vector<std::uint8_t> engine_image() {
  auto e = small_engine();
  e.add_particle(0, 1e-3, Vec3(0.005, 0.00099, 0.005));
  e.add_particle(0, 1e-3, Vec3(0.00699, 0.00099, 0.005));
  e.add_particle(0, 1e-3, Vec3(0.006, 0.0028, 0.005));
  e.step(50);
  checkpoint::Writer w;
  e.save_state(w);
  return w.bytes();
}

void load_image(const std::vector<std::uint8_t>& img, dem::Engine<>& e) {
  checkpoint::Reader r(img, "test.ckpt");
  e.load_state(r);
  r.finish();
}

}  // namespace

TEST_CASE("crc32 is the IEEE 802.3 CRC (zlib's)", "[io][checkpoint]") {
  // The standard check value of CRC-32/ISO-HDLC (the "123456789" test vector of every CRC catalogue).
  const char* s = "123456789";
  CHECK(checkpoint::crc32(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(s), 9)) == 0xCBF43926u);
  CHECK(checkpoint::crc32(std::span<const std::uint8_t>()) == 0u);
  // The eight-byte slicing against the bit-by-bit definition (shift register, polynomial 0xEDB88320)
  // for every length 0..99 and a running checksum continued over two pieces.
  auto bitwise = [](const std::vector<std::uint8_t>& d) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (const std::uint8_t b : d) {
      c ^= b;
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
  };
  std::vector<std::uint8_t> d;
  std::uint32_t x = 12345;
  for (int n = 0; n < 100; ++n) {
    INFO("length " << n);
    CHECK(checkpoint::crc32(d) == bitwise(d));
    const std::size_t half = d.size() / 2;
    CHECK(checkpoint::crc32(std::span<const std::uint8_t>(d).subspan(half),
                            checkpoint::crc32(std::span<const std::uint8_t>(d).first(half))) == bitwise(d));
    x = x * 1103515245u + 12345u;
    d.push_back(static_cast<std::uint8_t>(x >> 16));
  }
}

TEST_CASE("records round-trip exactly and are checked by name, type and size", "[io][checkpoint]") {
  checkpoint::Writer w;
  w.begin_section("a", "kind_a", 42);
  w.put("x", 0.1);
  w.put("n", std::int64_t{-7});
  w.put("v", std::vector<double>{1.0 / 3.0, -0.0, 1e-300});
  w.put_text("t", "hello");
  w.end_section();
  const auto img = w.bytes();
  {
    checkpoint::Reader r(img, "mem");
    CHECK(r.file_library_version() == library_version);
    CHECK(r.composition() == "a:kind_a");
    r.open_section("a", "kind_a", 42);
    CHECK(r.get<double>("x") == 0.1);
    CHECK(r.get<std::int64_t>("n") == -7);
    const auto v = r.get_vector<double>("v");
    REQUIRE(v.size() == 3);
    CHECK(v[0] == 1.0 / 3.0);
    CHECK(std::signbit(v[1]));
    CHECK(v[2] == 1e-300);
    CHECK(r.get_text("t") == "hello");
    r.close_section();
    r.finish();
  }
  {
    checkpoint::Reader r(img, "mem");
    r.open_section("a", "kind_a", 42);
    REQUIRE_THROWS_WITH(r.get<std::int64_t>("x"), Contains("record 'x': type f64 of 8 bytes in the file, i64 of 8 bytes expected"));
  }
  {
    checkpoint::Reader r(img, "mem");
    r.open_section("a", "kind_a", 42);
    REQUIRE_THROWS_WITH(r.get<double>("y"), Contains("record 'y' expected, found 'x'"));
  }
  {
    checkpoint::Reader r(img, "mem");
    r.open_section("a", "kind_a", 42);
    (void)r.get<double>("x");
    std::vector<double> two(2);
    (void)r.get<std::int64_t>("n");
    REQUIRE_THROWS_WITH(r.get_into("v", std::span<double>(two)), Contains("record 'v': 3 elements in the file, 2 expected"));
  }
  {
    checkpoint::Reader r(img, "mem");
    r.open_section("a", "kind_a", 42);
    (void)r.get<double>("x");
    REQUIRE_THROWS_WITH(r.close_section(), Contains("section 'a' has records this program does not read, from 'n' on"));
  }
  {
    checkpoint::Reader r(img, "mem");
    REQUIRE_THROWS_WITH(r.finish(), Contains("section 'a' (kind_a) was not read by this program"));
  }
}

TEST_CASE("a DEM checkpoint loads back into an engine of the same configuration", "[io][checkpoint][dem]") {
  auto a = small_engine();
  a.add_particle(0, 1e-3, Vec3(0.005, 0.00099, 0.005));
  a.add_particle(0, 1e-3, Vec3(0.00699, 0.00099, 0.005), Vec3(0.01, 0, 0));
  a.add_particle(0, 1e-3, Vec3(0.006, 0.0028, 0.005));
  a.remove_particle(0);  // ids stay valid across removal: 1 and 2 remain, the next id is 3
  a.step(30);
  checkpoint::Writer w;
  a.save_state(w);
  auto b = small_engine();
  checkpoint::Reader r(w.bytes(), "mem");
  b.load_state(r);
  r.finish();
  CHECK(b.particle_count() == 2);
  CHECK(b.particles().index_of(1) == a.particles().index_of(1));
  CHECK(b.particles().index_of(0) == -1);
  CHECK(b.particles().next_id() == 3);
  CHECK(b.time() == a.time());
  CHECK(b.step_count() == 30);
  CHECK(b.positions() == a.positions());
  CHECK(b.velocities() == a.velocities());
  CHECK(b.angular_velocities() == a.angular_velocities());
  // The next steps of both are the same (the contact histories came along).
  a.step(20);
  b.step(20);
  CHECK(b.positions() == a.positions());
  CHECK(b.angular_velocities() == a.angular_velocities());
}

TEST_CASE("bad checkpoint files give a clear error and load nothing", "[io][checkpoint]") {
  const auto good = engine_image();
  auto e = small_engine();
  e.add_particle(0, 1e-3, Vec3(0.005, 0.005, 0.005));
  auto untouched = [&e] {
    CHECK(e.particle_count() == 1);
    CHECK(e.time() == 0.0);
  };
  REQUIRE_NOTHROW(load_image(good, e));
  CHECK(e.particle_count() == 3);
  e = small_engine();
  e.add_particle(0, 1e-3, Vec3(0.005, 0.005, 0.005));

  SECTION("truncated") {
    for (const std::size_t keep : {std::size_t{5}, std::size_t{40}, good.size() / 2, good.size() - 1}) {
      INFO("kept " << keep << " of " << good.size() << " bytes");
      const std::vector<std::uint8_t> t(good.begin(), good.begin() + static_cast<long>(keep));
      REQUIRE_THROWS_WITH(load_image(t, e), Contains("checkpoint 'test.ckpt': truncated"));
      untouched();
    }
  }
  SECTION("a flipped byte in the state") {
    auto bad = good;
    bad[bad.size() - 100] ^= 0x10;  // inside the last section's payload
    REQUIRE_THROWS_WITH(load_image(bad, e), Contains("corrupted: section 'dem' checksum"));
    untouched();
  }
  SECTION("a flipped byte in the header") {
    auto bad = good;
    bad[17] ^= 0x01;  // a character of the library version string (bytes 16-20)
    REQUIRE_THROWS_WITH(load_image(bad, e), Contains("corrupted: file checksum"));
    untouched();
  }
  SECTION("bytes appended") {
    auto bad = good;
    bad.push_back(0);
    REQUIRE_THROWS_WITH(load_image(bad, e), Contains("corrupted: 1 bytes after the end of the last section"));
  }
  SECTION("another format version") {
    auto bad = good;
    const std::uint32_t v = checkpoint::format_version + 1;
    std::memcpy(bad.data() + 8, &v, 4);
    REQUIRE_THROWS_WITH(load_image(bad, e), Contains("format version " + std::to_string(v) + " in the file") &&
                                                Contains("reads version " + std::to_string(checkpoint::format_version) + " only"));
    untouched();
  }
  SECTION("not a checkpoint") {
    std::vector<std::uint8_t> bad(good.size(), 'x');
    REQUIRE_THROWS_WITH(load_image(bad, e), Contains("not a cfddem checkpoint"));
  }
  SECTION("another rolling law (wrong composition)") {
    auto epsd = small_engine<dem::rolling::Epsd>();
    checkpoint::Reader r(good, "test.ckpt");
    REQUIRE_THROWS_WITH(epsd.load_state(r), Contains("section 'dem' was written by 'dem::Engine<hertz_mindlin,none>', this "
                                                     "program has 'dem::Engine<hertz_mindlin,epsd>' (wrong composition"));
    CHECK(epsd.particle_count() == 0);
  }
  SECTION("another time step (wrong configuration)") {
    auto other = small_engine(2e-5);
    checkpoint::Reader r(good, "test.ckpt");
    REQUIRE_THROWS_WITH(other.load_state(r), Contains("section 'dem' configuration hash") &&
                                                 Contains("its parameters, grid, scene or materials differ"));
  }
  SECTION("a DEM checkpoint read by a coupler (missing parts)") {
    const geometry::Scene s = [] {
      geometry::Scene sc;
      sc.domain = geometry::Box{Vec3::Zero(), Vec3(0.01, 0.01, 0.01)};
      return sc;
    }();
    fluid::Quiescent::Params qp;
    qp.cell_size = 2.5e-3;
    fluid::Quiescent fl(s, qp);
    auto eng = small_engine();
    using FS = coupling::ForceSet<drag::SchillerNaumann, force::PressureGradient<true>>;
    coupling::CouplerParams cp;
    cp.dt_fluid = 1e-3;
    coupling::Coupler<fluid::Quiescent, dem::Engine<>, FS> c(fl, eng, cp);
    checkpoint::Reader r(good, "test.ckpt");
    REQUIRE_THROWS_WITH(c.load_state(r), Contains("no section 'coupler'") && Contains("the file holds dem:dem::Engine<hertz_mindlin,none>"));
  }
}

TEST_CASE("a coupled checkpoint names every part and refuses a partial read", "[io][checkpoint][coupling]") {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(0.01, 0.01, 0.01)};
  fluid::Quiescent::Params qp;
  qp.cell_size = 2.5e-3;
  fluid::Quiescent fl(s, qp);
  auto eng = small_engine();
  eng.add_particle(0, 0.5e-3, Vec3(0.005, 0.005, 0.005));
  using FS = coupling::ForceSet<drag::SchillerNaumann, force::PressureGradient<true>>;
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.print_advice = false;
  cp.override_advice = true;
  coupling::Coupler<fluid::Quiescent, dem::Engine<>, FS> c(fl, eng, cp);
  c.step();
  checkpoint::Writer w;
  c.save_state(w);
  const auto img = w.bytes();
  checkpoint::Reader r(img, "coupled.ckpt");
  CHECK(r.composition() ==
        "fluid:fluid::Quiescent; dem:dem::Engine<hertz_mindlin,none>; coupler:coupling::Coupler<quiescent,dem,"
        "schiller_naumann+pressure_gradient,divided,none,implicit,none>");
  // The fluid alone cannot take a coupled checkpoint: the DEM and coupler sections would be left unread.
  fluid::Quiescent f2(s, qp);
  REQUIRE_THROWS_WITH(io::read_checkpoint("no_such_file.ckpt", f2), Contains("cannot open the file"));
  const fs::path dir = temp_dir();
  io::write_checkpoint(dir / "coupled.ckpt", c);
  REQUIRE_THROWS_WITH(io::read_checkpoint(dir / "coupled.ckpt", f2), Contains("section 'dem' (dem::Engine<hertz_mindlin,none>) "
                                                                              "was not read by this program (wrong composition)"));
  // Another coupling step makes another coupler configuration.
  coupling::CouplerParams cp2 = cp;
  cp2.dt_fluid = 2e-3;
  fluid::Quiescent f3(s, qp);
  auto e3 = small_engine();
  coupling::Coupler<fluid::Quiescent, dem::Engine<>, FS> c3(f3, e3, cp2);
  REQUIRE_THROWS_WITH(io::read_checkpoint(dir / "coupled.ckpt", c3), Contains("section 'coupler' configuration hash"));
  fs::remove_all(dir);
}

TEST_CASE("the file is written to a temporary and renamed", "[io][checkpoint]") {
  const fs::path dir = temp_dir();
  const fs::path p = dir / "run.ckpt";
  checkpoint::Writer w;
  w.begin_section("a", "k", 1);
  w.put("x", 1.0);
  w.end_section();
  // A crash during an earlier write left a partial temporary: the next write replaces it.
  {
    std::ofstream junk(dir / "run.ckpt.tmp", std::ios::binary);
    junk << "partial";
  }
  w.write_file(p);
  CHECK(fs::exists(p));
  CHECK_FALSE(fs::exists(dir / "run.ckpt.tmp"));
  checkpoint::Reader r(p);
  r.open_section("a", "k", 1);
  CHECK(r.get<double>("x") == 1.0);
  // A directory that does not exist: the error names the path, and nothing is left behind.
  REQUIRE_THROWS_WITH(w.write_file(dir / "missing" / "run.ckpt"), Contains("cannot open") && Contains("missing/run.ckpt.tmp"));
  fs::remove_all(dir);
}

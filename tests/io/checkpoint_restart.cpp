// SPDX-License-Identifier: MIT
// The restart guarantee (docs/checkpoint.md), in separate processes: ctest runs this program three
// times per case,
//   full   <dir>: N steps, writes <dir>/<case>_full.ckpt;
//   first  <dir>: N/2 steps, writes <dir>/<case>_half.ckpt and exits;
//   second <dir>: builds the same composition in a new process (without particles), reads the half
//                 checkpoint, runs N/2 steps, writes <dir>/<case>_restarted.ckpt and compares it byte
//                 by byte with the full run's: every saved array (positions, velocities, spins,
//                 contact histories, fluid fields, coupler memory) must be bitwise the same.
// Cases: dem (Hertz-Mindlin, AVX2 lane path where available, 2 threads), dem_epsd (rolling
// history), dem_sleep (CDT rolling, resting beads on: the checkpoint holds resting beads), piso, piso_tvd (limited_linear convection), collocated (fluid::CollocatedPiso), and
// coupled (fluid::Piso + dem::Engine with the Basset history force and the regularised-Stokeslet
// undisturbed-velocity correction on). Every case crosses neighbour rebuilds and cell-order sorts.
#include <cfddem/coupling.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/dem/insert/random_insertion.hpp>
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/io/checkpoint.hpp>
#include <cfddem/models.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

using namespace cfddem;
namespace fs = std::filesystem;

namespace {

enum class Mode { full, first, second };

// ---- DEM: 300 soft spheres poured onto the floor of a 10 mm x 30 mm x 10 mm box ----
template <class Rolling>
dem::Engine<dem::contact::HertzMindlin, Rolling> make_engine(bool with_particles, double sleep_speed = 0.0) {
  geometry::Scene scene;
  scene.domain = geometry::Box{Vec3::Zero(), Vec3(0.01, 0.03, 0.01)};
  const double y_eff = 3.3e7;  // soft spheres: dt = 1e-5 s is 0.41 of the Rayleigh time (tests/dem/bed_settle_test.cpp)
  const Material glass{2500.0, youngs_modulus_for_self_effective(y_eff, 0.23), 0.23};
  dem::MaterialTable mats({glass, glass}, dem::Interaction{0.5, 0.4, 0.1, 0.3});
  dem::EngineParams ep;
  ep.dt = 1e-5;
  ep.skin = 0.35e-3;
  ep.max_dt_fraction = 0.5;
  ep.wall_type = 1;
  ep.reorder_every = 300;
  ep.particles_per_thread = 100;  // 300 particles: the two-thread force loop
  ep.sleep.speed = sleep_speed;
  ep.sleep.check_every = 500;
  dem::Engine<dem::contact::HertzMindlin, Rolling> e(scene, mats, ep);
  if (with_particles) {
    dem::Inserter ins(scene);
    dem::InsertParams ip;
    ip.region = geometry::Box{Vec3::Zero(), Vec3(0.01, 0.025, 0.01)};
    ip.count = 300;
    ip.radius = 0.7e-3;
    ip.seed = 14;
    ip.velocity = Vec3(0.05, 0.0, -0.03);
    ins.insert(e, ip);
  }
  return e;
}

/// With @p sleep, the pour runs until the bed rests (0.24 s; resting beads, dem/sleep.hpp, from
/// 1e-3 m/s): the checkpoint at the half holds resting beads and the second half wakes some.
template <class Rolling>
void run_dem(Mode mode, const fs::path& file_in, const fs::path& file_out, bool sleep = false) {
  const int n = sleep ? 24000 : 4000;
  auto e = make_engine<Rolling>(mode != Mode::second, sleep ? 1e-3 : 0.0);
  if (mode == Mode::second) io::read_checkpoint(file_in, e);
  const std::int64_t r0 = e.rebuild_count(), s0 = e.reorder_count();
  const dem::SleepCounts c0 = e.sleep_counts();
  if (mode == Mode::full) e.step(n);
  else e.step(n / 2);
  const dem::SleepCounts c1 = e.sleep_counts();
  std::printf("dem: t = %.6f s, %lld rebuilds and %lld sorts in this process, %s path; resting %lld at the start, %lld "
              "at the end, %lld wakes by contact\n",
              e.time(), static_cast<long long>(e.rebuild_count() - r0), static_cast<long long>(e.reorder_count() - s0),
              e.uses_simd() ? "AVX2 lane" : "scalar", static_cast<long long>(c0.asleep), static_cast<long long>(c1.asleep),
              static_cast<long long>(c1.woken_contact - c0.woken_contact));
  if (e.rebuild_count() - r0 < 2 || e.reorder_count() - s0 < 1) throw std::runtime_error("the case must cross rebuilds and sorts");
  if (sleep && mode == Mode::first && c1.asleep == 0) throw std::runtime_error("the half-way state must hold resting beads");
  if (sleep && mode == Mode::second && (c0.asleep == 0 || c1.woken_contact == c0.woken_contact))
    throw std::runtime_error("the second half must start with resting beads and wake some");
  io::write_checkpoint(file_out, e);
}

// ---- fluid: a duct 8 x 8 x 24 cells with an inlet, a moving void-fraction blob and a force density ----
geometry::Scene duct() {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(8e-3, 8e-3, 24e-3)};
  s.faces[4] = geometry::FaceKind::inlet;
  s.faces[5] = geometry::FaceKind::outlet;
  return s;
}
fluid::Inlet inlet() {
  fluid::Inlet in;
  in.u_mean = 0.02;
  in.ramp_time = 0.2;
  return in;
}
/// The coupling fields a coupler would hand over, as a function of time only (so the restarted run
/// sets the same ones): a blob of eps = 0.6 at its centre moving along the duct, and a transverse
/// force density on it.
template <class F>
void set_coupling_fields(F& f, double t) {
  const fluid::Grid& g = f.grid();
  const Vec3 c(4e-3, 4e-3, 4e-3 + 0.05 * t);
  auto eps = f.void_fraction();
  for (Index q = 0; q < g.size(); ++q) {
    const double r2 = (g.centre(q) - c).squaredNorm();
    const double w = std::exp(-r2 / (2.0 * 2e-3 * 2e-3));
    eps[static_cast<std::size_t>(q)] = 1.0 - 0.4 * w;
    f.force_density().col(q) = Vec3(50.0 * w, 0.0, 0.0);
  }
}
template <class F>
void run_fluid(F f, Mode mode, const fs::path& file_in, const fs::path& file_out) {
  constexpr int n = 20;
  constexpr double dt = 0.02;
  if (mode == Mode::second) io::read_checkpoint(file_in, f);
  const int steps = mode == Mode::full ? n : n / 2;
  for (int k = 0; k < steps; ++k) {
    set_coupling_fields(f, f.time());
    f.step(dt);
  }
  std::printf("fluid: t = %.4f s, %d pressure iterations in the last step\n", f.time(), f.last_pressure_iterations());
  io::write_checkpoint(file_out, f);
}
fluid::Piso make_piso(fluid::Convection conv) {
  fluid::Piso::Params p;
  p.cell_size = 1e-3;
  p.convection = conv;
  return fluid::Piso(duct(), inlet(), p);
}
fluid::CollocatedPiso make_collocated() {
  fluid::CollocatedPiso::Params p;
  p.cell_size = 1e-3;
  return fluid::CollocatedPiso(duct(), inlet(), p);
}

// ---- coupled: 40 glass spheres settling in water in a column, history force and correction on ----
using SN = drag::SchillerNaumann;
using Forces = coupling::ForceSet<SN, force::Buoyancy, force::PressureGradient<false>, force::VirtualMass>;
using CoupledType = coupling::Coupler<fluid::Piso, dem::Engine<>, Forces, void_fraction::Divided, smoothing::None,
                                      coupling::ImplicitCoupling, correction::RegularisedStokeslet>;

void run_coupled(Mode mode, const fs::path& file_in, const fs::path& file_out) {
  constexpr int n = 40;
  const double d = 1.4e-3, h = 2.0 * d;
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(6 * h, 12 * h, 6 * h)};
  s.faces[3] = geometry::FaceKind::outlet;
  fluid::Piso::Params pp;
  pp.cell_size = h;
  fluid::Piso fl(s, fluid::Inlet{}, pp);
  dem::EngineParams ep;
  ep.dt = 1e-5;
  ep.skin = 0.35e-3;
  ep.reorder_every = 500;
  dem::Engine<> eng(s, dem::MaterialTable({Material{2500.0, 5e6, 0.25}}), ep);
  if (mode != Mode::second) {
    dem::Inserter ins(s);
    dem::InsertParams ip;
    ip.region = geometry::Box{Vec3(0.0, 0.0, 0.0), Vec3(6 * h, 6 * h, 6 * h)};
    ip.count = 40;
    ip.radius = 0.5 * d;
    ip.seed = 7;
    ins.insert(eng, ip);
  }
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.history = true;
  cp.override_advice = true;
  cp.print_advice = false;
  CoupledType c(fl, eng, cp, Forces(SN{}, force::Buoyancy{}, {}, force::VirtualMass{}));
  if (mode == Mode::second) io::read_checkpoint(file_in, c);
  const std::int64_t s0 = eng.reorder_count();
  const int steps = mode == Mode::full ? n : n / 2;
  for (int k = 0; k < steps; ++k) c.step();
  std::printf("coupled: t = %.4f s, %ld coupling steps, %lld sorts in this process, lowest bead at y = %.6e m\n", c.time(),
              c.steps(), static_cast<long long>(eng.reorder_count() - s0), eng.positions().row(1).minCoeff());
  if (eng.reorder_count() - s0 < 1) throw std::runtime_error("the case must cross a sort (the coupler's id remap)");
  io::write_checkpoint(file_out, c);
}

std::vector<std::uint8_t> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Byte-compares two checkpoints; on a difference names the section and the first record that differ.
bool same_state(const fs::path& a, const fs::path& b) {
  const auto x = slurp(a), y = slurp(b);
  if (x == y) return true;
  std::printf("FAIL: %s (%zu bytes) and %s (%zu bytes) differ\n", a.c_str(), x.size(), b.c_str(), y.size());
  // Walk the section table and records of both (the layout of core/checkpoint_archive.hpp).
  auto u32 = [](const std::vector<std::uint8_t>& v, std::size_t& at) {
    std::uint32_t r;
    std::memcpy(&r, v.data() + at, 4);
    at += 4;
    return r;
  };
  auto u64 = [](const std::vector<std::uint8_t>& v, std::size_t& at) {
    std::uint64_t r;
    std::memcpy(&r, v.data() + at, 8);
    at += 8;
    return r;
  };
  auto str = [&](const std::vector<std::uint8_t>& v, std::size_t& at) {
    const auto n = u32(v, at);
    std::string s(reinterpret_cast<const char*>(v.data() + at), n);
    at += n;
    return s;
  };
  struct Rec {
    std::string section, name;
    std::vector<std::uint8_t> bytes;
  };
  auto records = [&](const std::vector<std::uint8_t>& v) {
    std::size_t at = 12;
    (void)str(v, at);
    const auto ns = u32(v, at);
    std::vector<std::pair<std::string, std::uint64_t>> secs;
    for (std::uint32_t s = 0; s < ns; ++s) {
      const std::string name = str(v, at);
      (void)str(v, at);
      (void)u64(v, at);
      const auto len = u64(v, at);
      (void)u32(v, at);
      secs.emplace_back(name, len);
    }
    std::vector<Rec> out;
    for (const auto& [name, len] : secs) {
      const std::size_t end = at + len;
      while (at < end) {
        const std::string rn = str(v, at);
        at += 1;
        const auto e = u32(v, at);
        const auto n = u64(v, at);
        out.push_back(Rec{name, rn, std::vector<std::uint8_t>(v.begin() + static_cast<long>(at), v.begin() + static_cast<long>(at + e * n))});
        at += e * n;
      }
    }
    return out;
  };
  const auto ra = records(x), rb = records(y);
  for (std::size_t i = 0; i < std::min(ra.size(), rb.size()); ++i)
    if (ra[i].name != rb[i].name || ra[i].bytes != rb[i].bytes) {
      std::printf("first difference: section '%s', record '%s'\n", ra[i].section.c_str(), ra[i].name.c_str());
      return false;
    }
  std::printf("the record lists differ in length (%zu, %zu)\n", ra.size(), rb.size());
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s dem|dem_epsd|dem_sleep|piso|piso_tvd|collocated|coupled full|first|second <dir>\n", argv[0]);
    return 2;
  }
  const std::string name = argv[1], m = argv[2];
  const fs::path dir = argv[3];
  const Mode mode = m == "full" ? Mode::full : m == "first" ? Mode::first : Mode::second;
  const fs::path half = dir / (name + "_half.ckpt"), full = dir / (name + "_full.ckpt"),
                 restarted = dir / (name + "_restarted.ckpt");
  const fs::path out = mode == Mode::full ? full : mode == Mode::first ? half : restarted;
  try {
    fs::create_directories(dir);
    if (name == "dem") run_dem<dem::rolling::None>(mode, half, out);
    else if (name == "dem_epsd") run_dem<dem::rolling::Epsd>(mode, half, out);
    else if (name == "dem_sleep") run_dem<dem::rolling::Cdt>(mode, half, out, true);
    else if (name == "piso") run_fluid(make_piso(fluid::Convection::upwind), mode, half, out);
    else if (name == "piso_tvd") run_fluid(make_piso(fluid::Convection::limited_linear), mode, half, out);
    else if (name == "collocated") run_fluid(make_collocated(), mode, half, out);
    else if (name == "coupled") run_coupled(mode, half, out);
    else {
      std::fprintf(stderr, "unknown case '%s'\n", name.c_str());
      return 2;
    }
  } catch (const std::exception& e) {
    std::printf("FAIL: %s\n", e.what());
    return 1;
  }
  if (mode != Mode::second) return 0;
  if (!same_state(full, restarted)) return 1;
  std::printf("bitwise identical: %s and %s (%zu bytes)\n", full.c_str(), restarted.c_str(),
              static_cast<std::size_t>(fs::file_size(full)));
  return 0;
}

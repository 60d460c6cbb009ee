// SPDX-License-Identifier: MIT
// Beds at the largest step the engine accepts (max_dt_fraction = 1, dt = limits().smallest): every
// normal-force mode and rolling law, e = 0.05 and 0.69, friction 0.4. 200 anchor glass beads
// (r = 0.7 mm) on a 6 x 6 lattice of 1.5 mm fall onto the floor of a 10 mm x 10 mm box and come to rest.
//
// Energy: E = kinetic (translation and rotation) + gravitational + Hertz normal elastic. The contacts
// only dissipate, so E may not rise, apart from the energy of the springs E leaves out (tangential
// and EPSD rolling springs, bounded by the caps: about (mu F_n)^2 / (2 k_t) ~ 3e-14 J per resting
// contact) and round-off; the test allows 1e-4 of the energy the bed dissipates. The old Coulomb reset
// (docs/dem.md) gained 3 J in the first bed, 2.7e5 times the energy dissipated. The kinetic energy can
// never exceed its initial value plus the potential energy released (a bound that an instability
// breaks first: the audit's clipped, calibrated, half-step bed at 0.6 of the Rayleigh time reached
// 5.8e5 J after 0.97 s, so the long runs last 1 s).
#include "contact_setup.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <string>

using namespace dem_test;
using HM = contact::HertzMindlin;

namespace {
struct BedRun {
  double dt = 0.0;
  std::string limit;
  double dissipated = 0.0;  ///< E(0) - E(end) [J]
  double max_rise = 0.0;    ///< largest E(t) - min_{s <= t} E(s) [J]
  double ke_excess = -INFINITY;  ///< largest KE(t) - (KE(0) + PE(0) - PE(t)) [J]
  double released = 0.0;    ///< PE(0) - PE(end) [J]
  double ke_end = 0.0;      ///< [J]
  int outside = 0;          ///< particles outside the box at the end
};

/// Pours the bed from @p drop above its resting height for @p duration seconds of physical time.
template <class Rolling>
BedRun pour(const HM::Params& cp, double e, double drop, double duration, std::uint64_t seed = 3) {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3(-5e-3, -5e-3, -5e-3), Vec3(5e-3, 65e-3, 5e-3)};
  const MaterialTable mt({glass, wall_mat}, Interaction{e, 0.4, 0.3, 0.3});
  EngineParams p = params(1e-9, 1.0);  // expected impact speed 1 m/s (a 5 cm fall: 0.99 m/s)
  p.gravity = cfddem::default_gravity();  // (0, -9.81, 0) m/s^2
  p.skin = 3e-4;
  p.reorder_every = 1000;
  {
    Engine<HM, Rolling> probe(s, mt, p, cp);
    probe.add_particle(0, r, Vec3::Zero());
    p.dt = probe.limits().smallest;
  }
  Engine<HM, Rolling> eng(s, mt, p, cp);
  std::mt19937_64 rng(seed);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; };
  for (int i = 0; i < 200; ++i) {
    const int ix = i % 6, iz = (i / 6) % 6, iy = i / 36;
    eng.add_particle(0, r, Vec3(-3.75e-3 + 1.5e-3 * ix, -4.2e-3 + drop + 1.5e-3 * iy, -3.75e-3 + 1.5e-3 * iz),
                     Vec3(u(), u(), u()) * 0.2);
  }
  BedRun b;
  b.dt = p.dt;
  b.limit = eng.limits().smallest_name;
  const double e0 = eng.total_energy(), ke0 = eng.kinetic_energy(), pe0 = eng.potential_energy();
  double e_min = e0;
  while (eng.time() < duration) {
    eng.step(100);
    const double en = eng.total_energy(), ke = eng.kinetic_energy(), pe = eng.potential_energy();
    REQUIRE(std::isfinite(en));
    b.max_rise = std::max(b.max_rise, en - e_min);
    e_min = std::min(e_min, en);
    b.ke_excess = std::max(b.ke_excess, ke - (ke0 + pe0 - pe));
  }
  b.dissipated = e0 - eng.total_energy();
  b.released = pe0 - eng.potential_energy();
  b.ke_end = eng.kinetic_energy();
  const auto& x = eng.positions();
  for (Index i = 0; i < eng.particle_count(); ++i)
    if (!s.domain.contains(Vec3(x.col(i)))) ++b.outside;
  return b;
}

void check_bounded(const BedRun& b) {
  INFO("dt " << b.dt << " s (" << b.limit << " limit), released " << b.released << " J, dissipated " << b.dissipated
             << " J, largest rise " << b.max_rise << " J, kinetic excess " << b.ke_excess << " J, final KE "
             << b.ke_end << " J");
  CHECK(b.outside == 0);
  CHECK(b.ke_excess <= 1e-9 * b.released);
  CHECK(b.released > 1e-4);  // the bed fell (200 m g x >= 2 cm = 1.4e-4 J and more)
}
}  // namespace

TEMPLATE_TEST_CASE("a poured bed at the largest accepted step never gains energy", "[dem][energy][bed]", rolling::None,
                   rolling::Cdt, rolling::Epsd) {
  const HM::Params modes[] = {HM::Params{}, HM::Params{true, contact::NormalDamping::pair_implicit, false, true},
                              HM::Params{false, contact::NormalDamping::pair_implicit, false, true},
                              HM::Params::liggghts()};
  const char* names[] = {"default", "tensile pair-implicit", "clipped uncalibrated", "liggghts"};
  for (int m = 0; m < 4; ++m) {
    for (const double e : {0.05, 0.69}) {
      CAPTURE(names[m], e);
      const BedRun b = pour<TestType>(modes[m], e, 0.02, 0.3);
      check_bounded(b);
      CHECK(b.max_rise <= 1e-4 * b.dissipated);
      CHECK(b.ke_end < 1e-3 * b.released);  // settled within 0.3 s
    }
  }
}

TEST_CASE("beds poured from 5 cm at the largest accepted step stay bounded for 1 s: pair-implicit dashpot",
          "[dem][energy][bed]") {
  for (const double e : {0.05, 0.69}) {
    CAPTURE(e);
    const BedRun b = pour<rolling::None>(HM::Params{}, e, 0.05, 1.0);
    CHECK(b.limit == "rayleigh");
    check_bounded(b);
    CHECK(b.ke_end < 1e-5 * b.released);
  }
}

TEST_CASE("beds poured from 5 cm at the largest accepted step stay bounded for 1 s: half-step dashpot",
          "[dem][energy][bed]") {
  const HM::Params audit{false, contact::NormalDamping::half_step, true, true};  // clipped, calibrated
  for (const HM::Params& cp : {audit, HM::Params::liggghts()}) {
    for (const double e : {0.05, 0.69}) {
      CAPTURE(cp.tensile, e);
      const BedRun b = pour<rolling::None>(cp, e, 0.05, 1.0);
      CHECK(b.limit == (e < 0.5 ? "damping" : "rayleigh"));
      check_bounded(b);
      CHECK(b.ke_end < 1e-5 * b.released);
    }
  }
}

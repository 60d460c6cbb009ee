// SPDX-License-Identifier: MIT
// dem::Liggghts against dem::Engine on the same scene, materials and parameters: a two-sphere
// collision, a sphere rolling on a wall with CDT, outlet deletion and ids, the coupled settling
// sphere; LIGGGHTS errors as cfddem exceptions. Serial (the 2-rank case: liggghts_mpi_test.cpp).
#include <cfddem/coupling.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/dem/liggghts.hpp>
#include <cfddem/fluid/quiescent.hpp>
#include <cfddem/models.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace cfddem;
using namespace cfddem::dem;  // contact::, rolling::
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// The LIGGGHTS anchor's sphere and material (docs/liggghts.md, "Cases"): d = 1.4 mm glass, Y* pp =
// 3.3e8 Pa, i.e. Y = 2 (1 - 0.23^2) 3.3e8 Pa, walls nu = 0.37.
constexpr double r_p = 0.7e-3;
const double y_part = 2.0 * (1.0 - 0.23 * 0.23) * 3.3e8;

dem::MaterialTable anchor_materials(double e) {
  dem::Interaction pp{e, 0.4, 1.0, 0.0}, pw{e, 0.4, 0.7, 0.0};
  dem::MaterialTable t({Material{2500.0, y_part, 0.23}, Material{2500.0, y_part, 0.37}}, pp);
  t.set_interaction(0, 1, pw);
  t.set_interaction(1, 1, pw);
  return t;
}

dem::EngineParams anchor_params(double dt, Vec3 g) {
  dem::EngineParams p;
  p.dt = dt;
  p.gravity = g;
  p.skin = r_p;
  p.wall_type = 1;
  p.expected_impact_speed = 0.26;
  return p;
}

geometry::Scene box(Vec3 lo, Vec3 hi) {
  geometry::Scene s;
  s.domain = geometry::Box{lo, hi};
  return s;
}

/// dem::Engine with LIGGGHTS' exact law (HertzMindlin::Params::liggghts()).
template <class Rolling>
dem::Engine<contact::HertzMindlin, Rolling> liggghts_law_engine(const geometry::Scene& s, const dem::MaterialTable& m,
                                                                 const dem::EngineParams& p) {
  return dem::Engine<contact::HertzMindlin, Rolling>(s, m, p, contact::HertzMindlin::Params::liggghts());
}

/// Head-on collision of case A: centres at -/+0.71 mm (gap 20 um), +/-0.13 m/s, no gravity, 2.5e-4 s.
/// Returns e = -(v2 - v1)_after / (v2 - v1)_before.
template <class E>
double collide(E& e, double dt) {
  e.add_particle(0, r_p, Vec3(-0.71e-3, 0, 0), Vec3(0.13, 0, 0));
  e.add_particle(0, r_p, Vec3(0.71e-3, 0, 0), Vec3(-0.13, 0, 0));
  e.step(static_cast<int>(std::ceil(2.5e-4 / dt)));
  return -(e.velocities()(0, 1) - e.velocities()(0, 0)) / -0.26;
}

}  // namespace

TEST_CASE("dem::Liggghts: two-sphere collision agrees with dem::Engine on LIGGGHTS' law", "[liggghts]") {
  const auto scene = box(Vec3::Constant(-4e-3), Vec3::Constant(4e-3));
  for (double dt : {1e-7, 4.3e-6}) {
    CAPTURE(dt);
    const auto m = anchor_materials(0.69);
    const auto p = anchor_params(dt, Vec3::Zero());
    dem::Liggghts<rolling::Cdt> lg(scene, m, p);
    auto en = liggghts_law_engine<rolling::Cdt>(scene, m, p);
    const double e_lg = collide(lg, dt), e_en = collide(en, dt);
    // same law, same integrator: only round-off (the force sums run in another order)
    CHECK_THAT(e_lg, WithinRel(e_en, 1e-9));
    CHECK_THAT(lg.positions()(0, 0), WithinAbs(en.positions()(0, 0), 1e-15));
    // The anchor's standalone LIGGGHTS 3.8 runs (same scripts' law): e = 0.689881 at 1e-7 s and
    // 0.677859 at 4.3e-6 s; the RK4 solution of the law gives 0.690000 as dt -> 0.
    CHECK_THAT(e_lg, WithinAbs(dt < 1e-6 ? 0.689881 : 0.677859, 2e-6));
    // cfddem's default law (clipped at zero, calibrated, implicit pair dashpot) comes closer to the
    // requested e at 4.3e-6 s (0.6859 against LIGGGHTS' 0.6779, docs/liggghts.md): part of LIGGGHTS'
    // 1.8 % shortfall is the tensile end of its damped contact.
    dem::Engine<> def(scene, m, p);
    const double e_def = collide(def, dt);
    CHECK_THAT(e_def, WithinAbs(0.69, dt < 1e-6 ? 1e-4 : 5e-3));
    if (dt > 1e-6) CHECK(e_def - e_lg > 0.005);
  }
}

TEST_CASE("dem::Liggghts: a sphere rolling on a wall with CDT slides as predicted and as dem::Engine", "[liggghts]") {
  // Case A2: the sphere starts just touching the floor y = 0 in pure rolling, v = 0.1 m/s, omega_z =
  // -v / r. The CDT wall torque mu_r m g r would need a friction force 0.5 m g > mu m g (mu_r = 0.7,
  // mu = 0.4), so it slides: dv/dt = -mu g = -3.924 m/s^2, d(omega r)/dt = (mu_r - mu) g / 0.4 =
  // 7.3575 m/s^2 (I = 0.4 m r^2), until omega = 0 at 13.6 ms.
  const auto scene = box(Vec3(-0.01, 0.0, -0.002), Vec3(0.05, 0.003, 0.002));
  const double g = 9.81, dt = 1e-6;
  const auto m = anchor_materials(0.69);
  const auto p = anchor_params(dt, Vec3(0.0, -g, 0.0));
  dem::Liggghts<rolling::Cdt> lg(scene, m, p);
  auto en = liggghts_law_engine<rolling::Cdt>(scene, m, p);
  lg.add_particle(0, r_p, Vec3(0.0, r_p, 0.0), Vec3(0.1, 0, 0), Vec3(0, 0, -0.1 / r_p));
  en.add_particle(0, r_p, Vec3(0.0, r_p, 0.0), Vec3(0.1, 0, 0), Vec3(0, 0, -0.1 / r_p));
  // settle the normal contact for 1 ms, then measure the slopes over 1..9 ms (two step() calls: the
  // second LIGGGHTS run continues the contact history, as in one run)
  lg.step(1000);
  en.step(1000);
  const double v1 = lg.velocities()(0, 0), w1 = lg.angular_velocities()(2, 0);
  lg.step(8000);
  en.step(8000);
  const double dvdt = (lg.velocities()(0, 0) - v1) / 8e-3;
  const double dwrdt = (lg.angular_velocities()(2, 0) - w1) * r_p / 8e-3;
  CHECK_THAT(dvdt, WithinRel(-0.4 * g, 1e-3));
  CHECK_THAT(dwrdt, WithinRel((0.7 - 0.4) * g / 0.4, 1e-3));
  CHECK_THAT(lg.velocities()(0, 0), WithinRel(en.velocities()(0, 0), 1e-9));
  CHECK_THAT(lg.angular_velocities()(2, 0), WithinRel(en.angular_velocities()(2, 0), 1e-9));
  CHECK_THAT(lg.positions()(1, 0), WithinAbs(en.positions()(1, 0), 1e-15));
}

TEST_CASE("dem::Liggghts: outlet deletion, removal and ids that are never reused", "[liggghts]") {
  auto scene = box(Vec3::Zero(), Vec3(0.02, 0.02, 0.02));
  scene.faces[2] = geometry::FaceKind::outlet;  // -y: particles falling through it are deleted
  auto p = anchor_params(4e-6, Vec3(0.0, -9.81, 0.0));
  p.expected_impact_speed = 1.0;
  dem::Liggghts<> lg(scene, anchor_materials(0.69), p);
  const auto a = lg.add_particle(0, r_p, Vec3(0.005, 0.002, 0.01));
  const auto b = lg.add_particle(0, r_p, Vec3(0.015, 0.015, 0.01));
  REQUIRE(lg.particle_count() == 2);
  CHECK(lg.ids()[0] == a);
  CHECK(lg.ids()[1] == b);
  CHECK_THAT(lg.masses()[0], WithinRel(2500.0 * 4.0 / 3.0 * M_PI * r_p * r_p * r_p, 1e-14));
  // free fall from y = 2 mm crosses y = 0 after sqrt(2 * 0.002 / g) = 20.2 ms; b is still falling
  lg.step(6000);  // 24 ms
  REQUIRE(lg.particle_count() == 1);
  CHECK(lg.ids()[0] == b);
  CHECK(lg.deleted_count() == 1);
  // b fell freely: y = 0.015 - g t^2 / 2 (velocity Verlet is exact for constant acceleration)
  CHECK_THAT(lg.positions()(1, 0), WithinAbs(0.015 - 0.5 * 9.81 * 0.024 * 0.024, 1e-12));
  // removing the newest particle and adding one gives a new id (LIGGGHTS would reuse the tag)
  lg.remove_particle(b);
  CHECK(lg.particle_count() == 0);
  const auto c = lg.add_particle(0, r_p, Vec3(0.01, 0.01, 0.01));
  CHECK(c > b);
  CHECK(lg.ids()[0] == c);
  CHECK(lg.delete_if([](const Vec3& x, Index) { return x[0] > 0.005; }) == 1);
  CHECK(lg.particle_count() == 0);
}

TEST_CASE("dem::Liggghts: solid boxes and planes of the scene are contact walls", "[liggghts]") {
  // A sphere dropped onto a solid box (a step of height 5 mm) comes to rest on its top face, as on
  // a domain face; the same as dem::Engine within the mesh wall's round-off.
  auto scene = box(Vec3::Zero(), Vec3(0.02, 0.02, 0.01));
  scene.solids.push_back(geometry::Box{Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.005, 0.02)});
  scene.planes.push_back(geometry::Plane{Vec3(0.018, 0.0, 0.0), Vec3(-1.0, 0.0, 0.0)});
  const auto m = anchor_materials(0.3);
  const auto p = anchor_params(4e-6, Vec3(0.0, -9.81, 0.0));
  dem::Liggghts<> lg(scene, m, p);
  auto en = liggghts_law_engine<rolling::None>(scene, m, p);
  for (const double x : {0.005, 0.017}) {  // on the box; on the floor against the plane x = 0.018
    lg.add_particle(0, r_p, Vec3(x, 0.008, 0.005));
    en.add_particle(0, r_p, Vec3(x, 0.008, 0.005));
  }
  lg.step(50000);  // 0.2 s
  en.step(50000);
  // resting: centre one radius (less the static overlap, < 1 um) above the top face
  CHECK_THAT(lg.positions()(1, 0), WithinAbs(0.005 + r_p, 1e-6));
  CHECK_THAT(lg.positions()(1, 1), WithinAbs(r_p, 1e-6));
  CHECK(lg.positions()(0, 1) < 0.018 - r_p + 1e-6);
  // dem::Engine may reorder its particles: compare the lower and the upper one
  CHECK_THAT(lg.positions().row(1).minCoeff(), WithinAbs(en.positions().row(1).minCoeff(), 1e-9));
  CHECK_THAT(lg.positions().row(1).maxCoeff(), WithinAbs(en.positions().row(1).maxCoeff(), 1e-9));
  CHECK(lg.velocities().norm() < 1e-3);
  // oblique planes have no LIGGGHTS primitive
  scene.planes.push_back(geometry::Plane::through(Vec3::Zero(), Vec3(1.0, 1.0, 0.0)));
  REQUIRE_THROWS_WITH(dem::Liggghts<>(scene, m, p), Contains("axis-aligned"));
}

TEST_CASE("dem::Liggghts: LIGGGHTS' own errors arrive as cfddem exceptions with its message", "[liggghts]") {
  const auto scene = box(Vec3::Constant(-4e-3), Vec3::Constant(4e-3));
  const auto p = anchor_params(1e-6, Vec3::Zero());
  // cfddem accepts e in (0, 1]; LIGGGHTS requires 0.05 < e <= 1 and would exit(1). It checks the
  // pair settings at the first run's set-up, which dem::Liggghts does when particles are added.
  {
    dem::Liggghts<> low_e(scene, anchor_materials(0.05), p);
    REQUIRE_THROWS_AS(low_e.add_particle(0, r_p, Vec3::Zero()), InvalidArgument);
  }
  {
    dem::Liggghts<> low_e(scene, anchor_materials(0.05), p);
    REQUIRE_THROWS_WITH(low_e.add_particle(0, r_p, Vec3::Zero()), Contains("0.05 < coefficientRestitution <= 1 required"));
  }
  // a command LIGGGHTS does not know; afterwards the instance refuses to go on
  dem::Liggghts<> lg(scene, anchor_materials(0.5), p);
  REQUIRE_THROWS_WITH(lg.command("fix cfddem_bad all no_such_style"), Contains("no_such_style"));
  REQUIRE_THROWS_WITH(lg.step(1), Contains("failed earlier"));
  // and the process is still alive: a new instance works
  dem::Liggghts<> again(scene, anchor_materials(0.5), p);
  again.add_particle(0, r_p, Vec3::Zero());
  again.step(10);
  CHECK(again.particle_count() == 1);
  // LIGGGHTS' units sanity range for Young's modulus, [5e6, 1e9] Pa, is not cfddem's: a 3.4e6 Pa wall
  // (duct_cavity's parametric acrylic) runs (soft_particles yes; without it: "youngsModulus >= 5e6
  // required for SI units")
  const dem::MaterialTable soft_wall({Material{2500.0, y_part, 0.23}, Material{1190.0, 3.4e6, 0.37}},
                                     dem::Interaction{0.5, 0.4, 0.0, 0.0});
  dem::Liggghts<> soft(scene, soft_wall, p);
  soft.add_particle(0, r_p, Vec3::Zero());
  soft.step(10);
  CHECK(soft.particle_count() == 1);
}

TEST_CASE("dem::Liggghts: coupled settling sphere (one-way, still water) as with dem::Engine", "[liggghts]") {
  // 1.4 mm glass sphere in water, Schiller-Naumann drag plus the still fluid's pressure gradient
  // (buoyancy); the coupler hands beta and u_f to the DEM's per-step implicit drag
  // (couple/cfd/force/implicit for LIGGGHTS). Reference: the isolated-particle ODE of the same forces.
  const double d = 1.4e-3, h = 4.0 * d, height = 0.1;
  geometry::Scene sc;
  sc.domain = geometry::Box{Vec3::Zero(), Vec3(4 * h, std::ceil((height + 0.03) / h) * h, 4 * h)};
  sc.faces[3] = geometry::FaceKind::outlet;
  dem::EngineParams ep;
  ep.dt = 1e-5;
  ep.skin = 0.25 * d;
  const dem::MaterialTable mt({Material{2500.0, 5e6, 0.25}});
  fluid::Quiescent::Params qp;
  qp.cell_size = h;
  using Forces = coupling::ForceSet<drag::SchillerNaumann, force::PressureGradient<true>>;
  coupling::CouplerParams cp;
  cp.dt_fluid = 5e-4;
  cp.expected_slip = 0.2;
  cp.override_advice = true;
  cp.print_advice = false;
  const Vec3 x0(2.13 * h, sc.domain.hi[1] - 0.01, 2.21 * h);
  auto fall = [&](auto& dem) {
    fluid::Quiescent fl(sc, qp);
    dem.add_particle(0, 0.5 * d, x0);
    coupling::Coupler<fluid::Quiescent, std::remove_reference_t<decltype(dem)>, Forces> c(fl, dem, cp);
    std::vector<double> t{0.0}, dist{0.0}, speed{0.0};
    auto obs = [&](const auto& cc) {
      t.push_back(cc.time());
      dist.push_back(x0[1] - cc.dem().positions()(1, 0));
      speed.push_back(-cc.dem().velocities()(1, 0));
    };
    auto stop = [&](const auto& cc) { return x0[1] - cc.dem().positions()(1, 0) > height; };
    c.initialize();
    coupling::run(c, 10.0, obs, stop);
    return coupling::fall_measures(t, dist, speed, height);
  };
  dem::Liggghts<> lg(sc, mt, ep);
  dem::Engine<> en(sc, mt, ep);
  const auto m_lg = fall(lg), m_en = fall(en);
  coupling::SettlingSetup o;
  o.d = d;
  o.fall_height = height;
  const auto m_ode = coupling::settle_isolated(Forces{}, o);
  // Same drag hook semantics (F = beta (u_f - v) with the velocity of each DEM step, the explicit
  // force frozen over the interval): measured identical to 10 significant digits.
  CHECK_THAT(m_lg.terminal_velocity, WithinRel(m_en.terminal_velocity, 1e-9));
  CHECK_THAT(m_lg.fall_time, WithinRel(m_en.fall_time, 1e-9));
  // against the isolated-particle ODE (RK4, 1e-5 s; measured: the coupled fall is 1.3e-4 shorter)
  CHECK_THAT(m_lg.terminal_velocity, WithinRel(m_ode.terminal_velocity, 1e-6));
  CHECK_THAT(m_lg.fall_time, WithinRel(m_ode.fall_time, 1e-3));
}

namespace {
/// Sets every particle's added-mass coefficient X = m_add / m to @p x.
template <class E>
void set_added_mass(E& e, double x) {
  e.added_mass_coefficient().setConstant(e.particle_count(), x);
}
}  // namespace

TEST_CASE("dem::Liggghts: a uniform added-mass ratio is LIGGGHTS' CAddRhoFluid, as dem::Engine's X", "[liggghts]") {
  // A sphere in vacuum under gravity only, X = m_add / m set in added_mass_coefficient(): the whole
  // force (here m g) is divided by m (1 + X), so dv/dt = g / (1 + X) and, velocity Verlet being exact
  // for a constant acceleration, after t: v = g t / (1 + X). Hand values (g = 9.81 m/s^2, 10 ms
  // per phase): X = 0.4: v1 = 0.0981 / 1.4 = 0.070071428571 m/s; then X = 0: v2 = v1 + 0.0981 =
  // 0.168171428571 m/s; then X = 1: v3 = v2 + 0.0981 / 2 = 0.217221428571 m/s. The drop over the
  // three phases: y0 - y = 0.5 g T^2 / 1.4 + v1 T + 0.5 g T^2 + v2 T + 0.5 g T^2 / 2 with T = 0.01 s:
  // 3.5036e-4 + 7.0071e-4 + 4.905e-4 + 1.68171e-3 + 2.4525e-4 = 3.46854e-3 m.
  const auto scene = box(Vec3(-0.01, 0.0, -0.01), Vec3(0.01, 0.05, 0.01));
  const double g = 9.81, dt = 4e-6, T = 0.01, y0 = 0.04;
  const auto m = anchor_materials(0.69);
  auto p = anchor_params(dt, Vec3(0.0, -g, 0.0));
  p.expected_impact_speed = 1.0;
  dem::Liggghts<> lg(scene, m, p);
  auto en = liggghts_law_engine<rolling::None>(scene, m, p);
  lg.add_particle(0, r_p, Vec3(0.0, y0, 0.0));
  en.add_particle(0, r_p, Vec3(0.0, y0, 0.0));
  const double v_hand[3] = {0.070071428571429, 0.168171428571429, 0.217221428571429};
  const double x_add[3] = {0.4, 0.0, 1.0};
  for (int k = 0; k < 3; ++k) {
    CAPTURE(k, x_add[k]);
    set_added_mass(lg, x_add[k]);
    set_added_mass(en, x_add[k]);
    lg.step(static_cast<int>(std::lround(T / dt)));
    en.step(static_cast<int>(std::lround(T / dt)));
    CHECK(lg.applied_added_mass_ratio() == x_add[k]);
    CHECK_THAT(-lg.velocities()(1, 0), WithinRel(v_hand[k], 1e-10));
    CHECK_THAT(-en.velocities()(1, 0), WithinRel(v_hand[k], 1e-10));
  }
  CHECK_THAT(y0 - lg.positions()(1, 0), WithinRel(3.46854e-3, 1e-5));
  CHECK_THAT(lg.positions()(1, 0), WithinAbs(en.positions()(1, 0), 1e-14));

  // A second sphere: X differing by round-off (1e-15 relative, as from separate volumes and masses)
  // is the same ratio; a physically different one is refused, naming both particles and values, and
  // the instance stays usable.
  const auto b = lg.add_particle(0, r_p, Vec3(0.005, y0, 0.0));
  lg.added_mass_coefficient() << 0.2, 0.2 * (1.0 + 1e-15);
  lg.step(10);
  CHECK(lg.applied_added_mass_ratio() == 0.2);
  lg.added_mass_coefficient() << 0.2, 0.4;
  REQUIRE_THROWS_AS(lg.step(10), InvalidArgument);
  REQUIRE_THROWS_WITH(lg.step(10), Contains("particle " + std::to_string(b) + " = 0.4") &&
                                       Contains("differs from particle 0's 0.2") &&
                                       Contains("one added-mass ratio") && Contains("dem_added_mass_ratio"));
  lg.added_mass_coefficient() << -0.1, -0.1;
  REQUIRE_THROWS_WITH(lg.step(10), Contains("out of range [0, inf)"));
  set_added_mass(lg, 0.0);
  lg.step(10);
  CHECK(lg.applied_added_mass_ratio() == 0.0);
  CHECK(lg.particle_count() == 2);
}

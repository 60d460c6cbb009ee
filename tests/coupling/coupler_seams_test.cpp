// SPDX-License-Identifier: MIT
// The coupler's seams: a fluid and a DEM written here (minimal stubs that model the concepts) run in
// the loop; the interval, the hooks (implicit drag, Crank-Nicolson form, added mass), the
// non-integer-interval error, the time-step advice with its refusal and expert override, and momentum
// conservation over a coupling step with the reference fluid.
//
// Crank-Nicolson reference: docs/reference.md 9.3 example (d = 1 mm, rho_p = 2500, m = 1.308997e-6 kg,
// K_p = 4.792967e-5 kg/s, dt = 1e-5 s, u_f = 0.01 m/s, v = 0): CN alpha = 0.5 gives f = 4.792528e-7 N;
// with X = 0.2, v^{N+1/2} = 1.525532e-6 m/s and (hand, python) f = K (u_f - alpha v^{N+1/2}) = 4.792601e-7 N.
#include "coupler_settling.hpp"

#include <catch2/catch.hpp>

#include <utility>

#include <string>

using namespace cfddem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// A uniform flow U0 with no solve: counts its steps.
class StubFluid {
 public:
  static constexpr std::string_view name = "stub_fluid";
  StubFluid(const geometry::Scene& s, double h, Vec3 u0)
      : grid_(s, fluid::Grid::Params{h}), u0_(u0), eps_(static_cast<std::size_t>(grid_.size()), 1.0),
        ksl_(static_cast<std::size_t>(grid_.size()), 0.0), us_(Vec3Field::Zero(3, grid_.size())),
        f_(Vec3Field::Zero(3, grid_.size())) {}
  [[nodiscard]] fluid::CellGridView cells() const noexcept { return grid_.view(); }
  [[nodiscard]] Index locate(const Vec3& x) const noexcept { return grid_.locate(x); }
  [[nodiscard]] Vec3 velocity_at(const Vec3&) const noexcept { return u0_; }
  [[nodiscard]] Vec3 pressure_gradient_at(const Vec3&) const noexcept { return Vec3::Zero(); }
  [[nodiscard]] Vec3 vorticity_at(const Vec3&) const noexcept { return Vec3::Zero(); }
  [[nodiscard]] Vec3 acceleration_at(const Vec3&) const noexcept { return Vec3::Zero(); }
  [[nodiscard]] double density() const noexcept { return 1000.0; }
  [[nodiscard]] double viscosity() const noexcept { return 1e-6; }
  [[nodiscard]] std::span<double> void_fraction() noexcept { return eps_; }
  [[nodiscard]] std::span<double> exchange_coefficient() noexcept { return ksl_; }
  [[nodiscard]] Vec3Field& particle_velocity() noexcept { return us_; }
  [[nodiscard]] Vec3Field& force_density() noexcept { return f_; }
  void step(double dt) {
    t_ += dt;
    ++steps;
  }
  [[nodiscard]] double max_dt() const noexcept { return INFINITY; }
  [[nodiscard]] double time() const noexcept { return t_; }
  int steps = 0;

 private:
  fluid::Grid grid_;
  Vec3 u0_;
  std::vector<double> eps_, ksl_;
  Vec3Field us_, f_;
  double t_ = 0.0;
};
static_assert(fluid::FluidSolver<StubFluid>);

/// Point particles without contacts, explicit Euler of m (1 + X) dv/dt = m g + beta (u_f - v) + F.
class StubDem {
 public:
  StubDem(double dt, Vec3 g) : dt_(dt), g_(g) {}
  void add(const Vec3& x, double r, double rho) {
    const Index n = x_.cols() + 1;
    x_.conservativeResize(3, n);
    x_.col(n - 1) = x;
    for (Vec3Field* f : {&v_, &w_, &uf_, &fc_, &tc_}) {
      f->conservativeResize(3, n);
      f->col(n - 1).setZero();
    }
    for (ScalarField* f : {&r_, &m_, &beta_, &x_add_}) {
      f->conservativeResize(n);
      (*f)[n - 1] = 0.0;
    }
    r_[n - 1] = r;
    m_[n - 1] = rho * 4.0 / 3.0 * pi * r * r * r;
    id_.push_back(n - 1);
  }
  [[nodiscard]] Index particle_count() const { return x_.cols(); }
  [[nodiscard]] const Vec3Field& positions() const { return x_; }
  [[nodiscard]] const Vec3Field& velocities() const { return v_; }
  [[nodiscard]] const Vec3Field& angular_velocities() const { return w_; }
  [[nodiscard]] const ScalarField& radii() const { return r_; }
  [[nodiscard]] const ScalarField& masses() const { return m_; }
  [[nodiscard]] std::span<const std::int64_t> ids() const { return id_; }
  ScalarField& coupling_beta() { return beta_; }
  Vec3Field& coupling_fluid_velocity() { return uf_; }
  Vec3Field& coupling_force() { return fc_; }
  Vec3Field& coupling_torque() { return tc_; }
  ScalarField& added_mass_coefficient() { return x_add_; }
  void step(int n) {
    step_calls.push_back(n);
    for (int s = 0; s < n; ++s) {
      for (Index p = 0; p < x_.cols(); ++p) {
        const Vec3 f = m_[p] * g_ + beta_[p] * (uf_.col(p) - v_.col(p)) + fc_.col(p);
        v_.col(p) += dt_ * f / (m_[p] * (1.0 + x_add_[p]));
        x_.col(p) += dt_ * v_.col(p);
      }
      t_ += dt_;
    }
  }
  [[nodiscard]] double dt() const { return dt_; }
  [[nodiscard]] double time() const { return t_; }
  [[nodiscard]] dem::TimeStepLimits limits() const { return {}; }
  Vec3Field& v() { return v_; }
  std::vector<int> step_calls;

 private:
  double dt_, t_ = 0.0;
  Vec3 g_;
  Vec3Field x_, v_, w_, uf_, fc_, tc_;
  std::vector<std::int64_t> id_;
  ScalarField r_, m_, beta_, x_add_;
};
static_assert(dem::DemEngine<StubDem>);

/// A drag law with a constant coefficient (docs/reference.md 9.3's K_p).
struct ConstantDrag {
  static constexpr std::string_view name = "constant";
  double k = 4.792967e-5;
  [[nodiscard]] double beta(const drag::DragInput&) const noexcept { return k; }
};
/// An added mass of X m for the 1 mm, 2500 kg/m^3 sphere (X = 0.2).
struct FixedAddedMass {
  static constexpr std::string_view name = "fixed_added_mass";
  [[nodiscard]] Vec3 force(const force::ForceInput&) const noexcept { return Vec3::Zero(); }
  [[nodiscard]] double added_mass(const force::ForceInput&) const noexcept { return 0.2 * 1.308997e-6; }
};

geometry::Scene box(double l) {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3::Constant(l)};
  return s;
}
}  // namespace

TEST_CASE("a stub fluid and a stub DEM run in the loop", "[coupling][coupler][seams]") {
  const auto s = box(8e-3);
  StubFluid fl(s, 2e-3, Vec3(0.01, 0.0, 0.0));
  StubDem dem(1e-5, Vec3::Zero());
  dem.add(Vec3(3.1e-3, 4.2e-3, 3.7e-3), 0.5e-3, 2500.0);
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.override_advice = true;
  using FS = coupling::ForceSet<ConstantDrag>;
  coupling::Coupler<StubFluid, StubDem, FS> c(fl, dem, cp);
  REQUIRE(c.interval() == 100);
  coupling::run(c, 0.05);
  CHECK(c.steps() == 50);
  CHECK(fl.steps == 50);
  REQUIRE(dem.step_calls.size() == 50);
  CHECK(dem.step_calls.front() == 100);
  // relaxation to the fluid velocity with tau_p = m / K = 0.02731 s (docs/reference.md 9.3): after 0.05 s,
  // v = 0.01 (1 - exp(-0.05 / 0.027311)) = 0.008397 m/s (explicit Euler at 1e-5 s: 1e-4 relative)
  CHECK_THAT(dem.velocities()(0, 0), WithinRel(0.01 * (1.0 - std::exp(-0.05 / (1.308997e-6 / 4.792967e-5))), 2e-3));
  CHECK_THAT(c.time(), WithinRel(0.05, 1e-12));
}

TEST_CASE("Crank-Nicolson drag and added mass through the DEM hooks (docs/reference.md 9.3)", "[coupling][coupler][seams]") {
  const auto s = box(8e-3);
  StubFluid fl(s, 2e-3, Vec3(0.01, 0.0, 0.0));
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.override_advice = true;
  cp.drag_update = coupling::DragUpdate::crank_nicolson;
  cp.crank_nicolson_alpha = 0.5;
  SECTION("X = 0") {
    StubDem dem(1e-5, Vec3::Zero());
    dem.add(Vec3(3.1e-3, 4.2e-3, 3.7e-3), 0.5e-3, 2500.0);
    coupling::Coupler<StubFluid, StubDem, coupling::ForceSet<ConstantDrag>> c(fl, dem, cp);
    c.initialize();
    const double f = dem.coupling_beta()[0] * (dem.coupling_fluid_velocity()(0, 0) - 0.0);
    CHECK_THAT(f, WithinRel(4.792528e-7, 1e-6));
    CHECK(dem.added_mass_coefficient()[0] == 0.0);
    CHECK_THAT(c.beta()[0], WithinRel(4.792967e-5, 1e-12));  // the law's coefficient is kept for output
  }
  SECTION("X = 0.2") {
    StubDem dem(1e-5, Vec3::Zero());
    dem.add(Vec3(3.1e-3, 4.2e-3, 3.7e-3), 0.5e-3, 2500.0);
    coupling::Coupler<StubFluid, StubDem, coupling::ForceSet<ConstantDrag, FixedAddedMass>> c(fl, dem, cp);
    c.initialize();
    CHECK_THAT(dem.added_mass_coefficient()[0], WithinRel(0.2, 1e-6));
    const double f = dem.coupling_beta()[0] * dem.coupling_fluid_velocity()(0, 0);
    CHECK_THAT(f, WithinRel(4.792601e-7, 1e-6));
  }
}

TEST_CASE("non-integer coupling interval is an error naming both steps", "[coupling][coupler][seams]") {
  const auto s = box(8e-3);
  StubFluid fl(s, 2e-3, Vec3::Zero());
  StubDem dem(1e-5, Vec3::Zero());
  coupling::CouplerParams cp;
  cp.dt_fluid = 1.5e-5;
  using C = coupling::Coupler<StubFluid, StubDem, coupling::ForceSet<ConstantDrag>>;
  CHECK_THROWS_WITH(C(fl, dem, cp), Contains("dt_fluid = 1.5e-05 s") && Contains("DEM step dt = 1e-05 s"));
  cp.dt_fluid = 5e-6;
  CHECK_THROWS_AS(C(fl, dem, cp), InvalidArgument);
  cp.dt_fluid = 3e-5;
  CHECK_NOTHROW(C(fl, dem, cp));
  cp.dt_fluid = -1.0;
  CHECK_THROWS_WITH(C(fl, dem, cp), Contains("Coupler::Params: dt_fluid"));
}

TEST_CASE("time-step advice refuses an unresolved particle response time unless overridden",
          "[coupling][coupler][advice]") {
  const auto s = box(8e-3);
  StubFluid fl(s, 2e-3, Vec3(0.01, 0.0, 0.0));
  coupling::CouplerParams cp;
  cp.dt_fluid = 0.02;  // T_c / tau_p = 0.02 / 0.02731 = 0.73 > 0.5
  using C = coupling::Coupler<StubFluid, StubDem, coupling::ForceSet<ConstantDrag>>;
  {
    StubDem dem(1e-5, Vec3::Zero());
    dem.add(Vec3(3.1e-3, 4.2e-3, 3.7e-3), 0.5e-3, 2500.0);
    C c(fl, dem, cp);
    CHECK_THROWS_WITH(c.initialize(), Contains("acceleration number") && Contains("REFUSED") && Contains("override_advice"));
  }
  {
    StubDem dem(1e-5, Vec3::Zero());
    dem.add(Vec3(3.1e-3, 4.2e-3, 3.7e-3), 0.5e-3, 2500.0);
    cp.override_advice = true;
    C c(fl, dem, cp);
    CHECK_NOTHROW(c.initialize());
    CHECK(c.advice().refused());
    // the table: T_c / tau_p = 0.02 / 0.0273107 = 0.7323; V_cell / V_p = 8e-9 / 5.236e-10 = 15.28
    CHECK_THAT(c.advice().rows[2].value, WithinRel(0.73231, 1e-4));
    CHECK_THAT(c.advice().rows[3].value, WithinRel(15.279, 1e-4));
  }
  {
    StubDem dem(1e-5, Vec3::Zero());
    dem.add(Vec3(3.1e-3, 4.2e-3, 3.7e-3), 0.5e-3, 2500.0);
    cp.override_advice = false;
    cp.dt_fluid = 1e-4;  // 0.0037: ok
    C c(fl, dem, cp);
    CHECK_NOTHROW(c.initialize());
    CHECK_FALSE(c.advice().refused());
    CHECK_FALSE(c.advice().warned());
  }
}

namespace {
/// A small Piso box with a non-uniform flow and several particles across cell faces.
template <class MC, class FS>
void momentum_balance_check(const FS& forces) {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(8e-3, 12e-3, 8e-3)};
  s.faces[3] = geometry::FaceKind::outlet;
  fluid::Piso::Params pp;
  pp.cell_size = 2e-3;
  fluid::Piso fl(s, fluid::Inlet{}, pp);
  fl.set_velocity([](const Vec3& x) { return Vec3(0.02 * x[1] / 12e-3, -0.01 * x[0] / 8e-3, 0.005); });
  auto eng = settling::engine(s);
  const double r = 0.6e-3;
  eng.add_particle(0, r, Vec3(2.05e-3, 3.9e-3, 4.0e-3), Vec3(0.01, -0.05, 0.0));
  eng.add_particle(0, r, Vec3(5.5e-3, 6.0e-3, 2.2e-3), Vec3(-0.02, 0.01, 0.03));
  eng.add_particle(0, r, Vec3(4.0e-3, 8.1e-3, 5.9e-3), Vec3(0.0, 0.0, -0.04));
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-4;
  cp.override_advice = true;
  coupling::Coupler<fluid::Piso, dem::Engine<>, FS, void_fraction::Divided, smoothing::None, MC> c(fl, eng, cp, forces);
  c.initialize();
  for (int k = 0; k < 4; ++k) {
    const auto& b = c.balance();
    INFO("coupling step " << k);
    CHECK(b.particle_force.norm() > 1e-8);  // a real exchange, not 0 = 0
    CHECK(b.momentum_error() < 1e-12);
    CHECK_THAT(b.fluid_impulse.norm(), WithinRel(b.particle_impulse.norm(), 1e-12));
    CHECK(b.volume_error() < 1e-12);
    CHECK_THAT(b.particle_volume, WithinRel(3.0 * 4.0 / 3.0 * pi * r * r * r, 1e-12));
    c.step();
  }
}
}  // namespace

TEST_CASE("momentum given to the fluid equals that taken from the particles, to round-off",
          "[coupling][coupler][conservation]") {
  using SN = drag::SchillerNaumann;
  SECTION("implicit coupling, drag and virtual mass (fluid-acceleration part and inertia reaction)") {
    using FS = coupling::ForceSet<SN, force::Buoyancy, force::PressureGradient<false>, force::VirtualMass>;
    momentum_balance_check<coupling::ImplicitCoupling>(FS(SN{}, force::Buoyancy{}, {}, force::VirtualMass{}));
  }
  SECTION("explicit coupling") {
    using FS = coupling::ForceSet<SN, force::Buoyancy, force::PressureGradient<false>>;
    momentum_balance_check<coupling::ExplicitCoupling>(FS(SN{}, force::Buoyancy{}, {}));
  }
}

namespace {
/// The smoothed-exchange cases: one particle, centre void fraction, constant-diffusion smoothing.
using SmoothedCoupler = coupling::Coupler<StubFluid, StubDem, coupling::ForceSet<ConstantDrag>, void_fraction::Centre,
                                          smoothing::ConstantDiffusion>;
/// The plain filter's response G to a unit value in cell c0, and the reference filter's H (x
/// component; c0 pinned with 1e5 at 1), as the coupler's implicit-force smoothing applies them.
std::pair<ScalarField, Vec3Field> filter_responses(const void_fraction::StructuredCells& g,
                                                   const smoothing::ConstantDiffusion::Params& sp, Index c0) {
  smoothing::ConstantDiffusion ref(sp);
  ScalarField G = ScalarField::Zero(g.size());
  G[c0] = 1.0;
  ref.smooth(g, G);
  Vec3Field H = Vec3Field::Zero(3, g.size());
  H(0, c0) = 1.0;
  ScalarField pin = ScalarField::Zero(g.size());
  pin[c0] = 1e5;
  ref.smooth_reference(g, H, pin);
  return {std::move(G), std::move(H)};
}
coupling::CouplerParams smoothed_params(coupling::SmoothedExchange mode) {
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.override_advice = true;
  cp.print_advice = false;
  cp.smoothed_exchange = mode;
  return cp;
}
}  // namespace

TEST_CASE("smoothed exchange: CFDEMcoupling's implicit-force smoothing follows its formula", "[coupling][coupler][seams]") {
  // One particle (centre void fraction: all its weight in its cell c0) moving along a uniform flow
  // U0 = 0.01 m/s: unsmoothed, K_sl = K / V_c0 and U_s = v in c0 and nothing elsewhere. With
  // SmoothedExchange::implicit_force (docs/reference.md 7.1, 8.1) the force density
  // K_sl (U_s - U) is smoothed as a vector, U_s by reference-field smoothing, then
  //   K_sl,c = K_sl,0 (U0 - v) G_c / (U0 - v H_c),   U_s,c = v H_c,
  // with G the plain filter's response to a unit value in c0 and H the reference filter's (pin 1e5
  // in c0). With SmoothedExchange::coefficient: K_sl,c = K_sl,0 G_c and U_s,c = v wherever G_c > 0.
  const auto s = box(8e-3);
  const double u0 = 0.01;
  smoothing::ConstantDiffusion::Params sp;
  sp.length = 2e-3;  // one cell
  const smoothing::ConstantDiffusion sm(sp);
  for (const auto mode : {coupling::SmoothedExchange::implicit_force, coupling::SmoothedExchange::coefficient}) {
    StubFluid fl(s, 2e-3, Vec3(u0, 0.0, 0.0));
    StubDem dem(1e-5, Vec3::Zero());
    dem.add(Vec3(3.1e-3, 4.2e-3, 3.7e-3), 0.5e-3, 2500.0);
    SmoothedCoupler c(fl, dem, smoothed_params(mode), {}, {}, sm);
    c.initialize();
    c.step();
    const double v = dem.velocities()(0, 0);  // the velocity the coupler used (the DEM moved first)
    REQUIRE(v > 0.0);
    REQUIRE(v < u0);
    const auto g = coupling::structured_cells(fl.cells());
    const Index c0 = fl.locate(dem.positions().col(0));
    const double ksl0 = ConstantDrag{}.k / g.cell_volume(c0);
    const auto [G, H] = filter_responses(g, sp, c0);
    const auto ksl = fl.exchange_coefficient();
    const Vec3Field& us = fl.particle_velocity();
    double far_ratio = 0.0;  // K_sl of the cell farthest from c0, against the coefficient mode's
    for (Index cell = 0; cell < g.size(); ++cell) {
      INFO("cell " << cell << ", mode " << static_cast<int>(mode));
      if (mode == coupling::SmoothedExchange::implicit_force) {
        const double expect = ksl0 * (u0 - v) * G[cell] / (u0 - v * H(0, cell));
        CHECK_THAT(ksl[static_cast<std::size_t>(cell)], WithinRel(expect, 1e-8));
        CHECK_THAT(us(0, cell), WithinAbs(v * H(0, cell), 1e-9 * v));  // both solves to CG tolerance 1e-12
        far_ratio = std::max(far_ratio, expect / (ksl0 * G[cell]));
      } else {
        CHECK_THAT(ksl[static_cast<std::size_t>(cell)], WithinRel(ksl0 * G[cell], 1e-8));
        CHECK_THAT(us(0, cell), WithinRel(v, 1e-8));
      }
    }
    CHECK(c.balance().ksl_capped_cells == 0);
    // The two modes differ where U_s is filled rather than measured: there the slip is larger, so the
    // implicit-force mode gives a smaller K_sl (ratio (U0 - v) / (U0 - v H) < 1 away from c0).
    if (mode == coupling::SmoothedExchange::implicit_force) CHECK(far_ratio <= 1.0 + 1e-9);
  }
}

TEST_CASE("smoothed exchange: implicit_force caps K_sl at the largest unsmoothed K_sl", "[coupling][coupler][seams]") {
  // The same single particle, now much faster than the flow (v = 50 U0 at the start, 48 U0 at the
  // coupling instant): where the filled U_s = v H_c comes close to U0 the cell slip vanishes and K_sl,0 (U0 - v) G_c / (U0 - v H_c) (previous case) has no
  // bound. The coupler caps it at the largest unsmoothed K_sl, K_sl,0 (docs/coupling.md), and counts
  // the capped cells; elsewhere the formula holds.
  const auto s = box(8e-3);
  const double u0 = 0.01;
  smoothing::ConstantDiffusion::Params sp;
  sp.length = 2e-3;
  StubFluid fl(s, 2e-3, Vec3(u0, 0.0, 0.0));
  StubDem dem(1e-5, Vec3::Zero());
  dem.add(Vec3(3.1e-3, 4.2e-3, 3.7e-3), 0.5e-3, 2500.0);
  dem.v().col(0) = Vec3(50.0 * u0, 0.0, 0.0);
  SmoothedCoupler c(fl, dem, smoothed_params(coupling::SmoothedExchange::implicit_force), {}, {},
                    smoothing::ConstantDiffusion(sp));
  c.initialize();
  c.step();
  const double v = dem.velocities()(0, 0);
  REQUIRE(v > u0);
  const auto g = coupling::structured_cells(fl.cells());
  const Index c0 = fl.locate(dem.positions().col(0));
  const double ksl0 = ConstantDrag{}.k / g.cell_volume(c0);
  const auto [G, H] = filter_responses(g, sp, c0);
  const auto ksl = fl.exchange_coefficient();
  Index above = 0;
  for (Index cell = 0; cell < g.size(); ++cell) {
    INFO("cell " << cell);
    const double formula = std::abs(ksl0 * (u0 - v) * G[cell] / (u0 - v * H(0, cell)));
    if (formula > ksl0 * (1.0 + 1e-6)) {
      ++above;
      CHECK_THAT(ksl[static_cast<std::size_t>(cell)], WithinRel(ksl0, 1e-12));
    } else if (formula < ksl0 * (1.0 - 1e-6)) {
      CHECK_THAT(ksl[static_cast<std::size_t>(cell)], WithinRel(formula, 1e-6));
    }
    CHECK(ksl[static_cast<std::size_t>(cell)] <= ksl0 * (1.0 + 1e-12));
  }
  REQUIRE(above > 0);  // the case does reach past the bound (9 cells here)
  CHECK(c.balance().ksl_capped_cells >= above);
}

TEST_CASE("smoothed exchange: implicit_force without a reference-field smoother is refused", "[coupling][coupler][seams]") {
  const auto s = box(8e-3);
  StubFluid fl(s, 2e-3, Vec3(0.01, 0.0, 0.0));
  StubDem dem(1e-5, Vec3::Zero());
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.smoothed_exchange = coupling::SmoothedExchange::implicit_force;
  using C = coupling::Coupler<StubFluid, StubDem, coupling::ForceSet<ConstantDrag>, void_fraction::Centre,
                              smoothing::TemporalRelaxation>;
  CHECK_THROWS_WITH(C(fl, dem, cp), Contains("smooth_reference") && Contains("temporal_relaxation"));
}

TEST_CASE("smoothed exchange: the balanced mode gives the fluid exactly the smoothed force", "[coupling][coupler][seams]") {
  // The particle crosses the flow (v has a y component, U0 is along x), so away from its cell the
  // filled U_s no longer makes the cell slip parallel to the smoothed force: implicit_force then
  // gives the fluid a force that differs from the particles' (balance().momentum_error() > 0);
  // implicit_force_balanced adds the difference as an explicit force density, and the two sums
  // agree to round-off, as they do without smoothing.
  const auto s = box(8e-3);
  smoothing::ConstantDiffusion::Params sp;
  sp.length = 2e-3;
  double err[2] = {};
  int k = 0;
  for (const auto mode : {coupling::SmoothedExchange::implicit_force, coupling::SmoothedExchange::implicit_force_balanced}) {
    StubFluid fl(s, 2e-3, Vec3(0.01, 0.0, 0.0));
    StubDem dem(1e-5, Vec3::Zero());
    dem.add(Vec3(3.1e-3, 4.2e-3, 3.7e-3), 0.5e-3, 2500.0);
    dem.v().col(0) = Vec3(0.0, 0.02, 0.0);
    SmoothedCoupler c(fl, dem, smoothed_params(mode), {}, {}, smoothing::ConstantDiffusion(sp));
    c.initialize();
    c.step();
    err[k++] = c.balance().momentum_error();
  }
  CHECK(err[0] > 1e-3);   // 0.70 here: the direction mismatch is not small
  CHECK(err[1] < 1e-12);  // exact to round-off
}

TEST_CASE("smoothed exchange: automatic picks the balanced mode where it can", "[coupling][coupler][seams]") {
  const auto s = box(8e-3);
  StubFluid fl(s, 2e-3, Vec3(0.01, 0.0, 0.0));
  StubDem dem(1e-5, Vec3::Zero());
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  REQUIRE(cp.smoothed_exchange == coupling::SmoothedExchange::automatic);
  coupling::Coupler<StubFluid, StubDem, coupling::ForceSet<ConstantDrag>, void_fraction::Centre,
                    smoothing::ConstantDiffusion>
      with_reference(fl, dem, cp);
  CHECK(with_reference.smoothed_exchange() == coupling::SmoothedExchange::implicit_force_balanced);
  coupling::Coupler<StubFluid, StubDem, coupling::ForceSet<ConstantDrag>, void_fraction::Centre,
                    smoothing::TemporalRelaxation>
      without(fl, dem, cp);
  CHECK(without.smoothed_exchange() == coupling::SmoothedExchange::coefficient);
  coupling::Coupler<StubFluid, StubDem, coupling::ForceSet<ConstantDrag>, void_fraction::Centre,
                    smoothing::ConstantDiffusion, coupling::ExplicitCoupling>
      explicit_coupling(fl, dem, cp);
  CHECK(explicit_coupling.smoothed_exchange() == coupling::SmoothedExchange::coefficient);
}

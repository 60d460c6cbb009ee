// SPDX-License-Identifier: MIT
// Sampling per force model (coupling/fluid_sampling.hpp, docs/coupling.md "Sampling per force
// model"): with a prescribed linear flow and a particle off its cell centre, a model sampled at the
// cell sees the cell-centre values and one sampled at the point the values at the particle; the drag
// law's sampling decides the u_f the DEM gets and whether the momentum bookkeeping closes; a model
// sampled as the coupler-wide setting computes bitwise what it computes unwrapped.
//
// Hand values. Cubic domain 0..0.01 m, cells of h = 2.5 mm (4 per axis), water (rho 1000 kg/m^3,
// nu 1.002e-6 m^2/s), a sphere of r = 0.5 mm (V = 4/3 pi r^3 = 5.235988e-10 m^3) at rest at
// x = (4.0, 6.1, 5.7) mm, in cell (1, 2, 2) whose centre is x_c = (3.75, 6.25, 6.25) mm.
//   U(x)          = (0.01 + 2 y, 0, 0.02 + 3 x) m/s:   U(x)  = (0.0222, 0, 0.032),  U(x_c) = (0.0225, 0, 0.03125)
//   grad p / rho  = (0.5 + 40 z, 0, 0) m/s^2:          0.728 at x,  0.75 at x_c
//   DU/Dt = (U.grad) U (steady) = (0, 0, 3 U_x):       0.0666 at x, 0.0675 at x_c
// Trilinear void fraction (cloud in cell): the centre-cell coordinates s = x / h - 1/2 = (1.1, 1.94,
// 1.78), t = (0.1, 0.94, 0.78); all 8 cells around are inside, so the stencil reproduces the linear
// U exactly (u_stencil = U(x)). The holding cell's weight is (1 - 0.1) 0.94 0.78 = 0.65988, so its
// eps_f = 1 - 0.65988 V / h^3 (h^3 = 1.5625e-8 m^3); the stencil eps_f at the particle is
// sum_c w_c (1 - w_c V / h^3) = 1 - V / h^3 prod_a (t_a^2 + (1 - t_a)^2) = 1 - 0.82 0.8872 0.6568 V / h^3.
#include <cfddem/coupling.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/fluid/prescribed.hpp>
#include <cfddem/models.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace cfddem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using coupling::Sampled;
using coupling::Sampling;

namespace {
struct Linear {
  static constexpr bool pressure_includes_hydrostatic = false;  // no gravity here: a dynamic pressure
  Vec3 velocity(const Vec3& x, double) const { return Vec3(0.01 + 2.0 * x.y(), 0.0, 0.02 + 3.0 * x.x()); }
  Vec3 pressure_gradient(const Vec3& x, double) const { return Vec3(0.5 + 40.0 * x.z(), 0.0, 0.0); }
};
using Fluid = fluid::Prescribed<Linear>;
using Engine = dem::Engine<>;
using PG = force::PressureGradient<false>;

constexpr double h = 2.5e-3, r = 0.5e-3, rho = 1000.0, nu = 1.002e-6;
const double vol = 4.0 / 3.0 * pi * r * r * r;
const Vec3 x_p(4.0e-3, 6.1e-3, 5.7e-3);
const Vec3 u_at_x(0.0222, 0.0, 0.032), u_at_centre(0.0225, 0.0, 0.03125);
constexpr double gp_at_x = 0.728, gp_at_centre = 0.75, acc_at_x = 0.0666, acc_at_centre = 0.0675;
const double eps_cell = 1.0 - 0.65988 * vol / (h * h * h);
const double eps_stencil = 1.0 - 0.82 * 0.8872 * 0.6568 * vol / (h * h * h);

/// The fluid, an engine without gravity holding the one sphere at x_p (at rest), and the coupler.
template <class Forces>
struct Case {
  geometry::Scene scene = [] {
    geometry::Scene s;
    s.domain = geometry::Box{Vec3::Zero(), Vec3(0.01, 0.01, 0.01)};
    return s;
  }();
  Fluid fl{scene, Linear{}, [] {
              Fluid::Params fp;
              fp.cell_size = h;
              fp.nu = nu;
              fp.rho = rho;
              return fp;
            }()};
  Engine eng = [this] {
    dem::EngineParams ep;
    ep.dt = 1e-5;
    ep.gravity.setZero();
    ep.skin = 1e-4;
    Engine e(scene, dem::MaterialTable({Material{2500.0, 1e7, 0.3}}, dem::Interaction{0.5, 0.3, 0.0, 0.0}), ep);
    e.add_particle(0, r, x_p);
    return e;
  }();
  coupling::Coupler<Fluid, Engine, Forces, void_fraction::Trilinear> c;
  explicit Case(coupling::Interpolation interp = coupling::Interpolation::stencil) : c(fl, eng, params(interp)) {}
  static coupling::CouplerParams params(coupling::Interpolation interp) {
    coupling::CouplerParams cp;
    cp.dt_fluid = 1e-3;
    cp.interpolation = interp;
    cp.print_advice = false;
    cp.override_advice = true;
    return cp;
  }
};

void check_vec(const Vec3& got, const Vec3& want, double tol) {
  for (int a = 0; a < 3; ++a) CHECK_THAT(got[a], WithinAbs(want[a], tol));
}
}  // namespace

TEST_CASE("a cell-sampled model sees the cell-centre values, a point-sampled one those at the particle",
          "[coupling][sampling]") {
  using PgCell = Sampled<PG, Sampling::cell>;
  using PgPoint = Sampled<PG, Sampling::point>;
  using VmCell = Sampled<force::VirtualMass, Sampling::cell>;
  using Forces = coupling::ForceSet<drag::Stokes, PgCell, PgPoint, VmCell, force::VirtualMass>;
  Case<Forces> k;
  k.c.initialize();

  const force::ForceInput in_cell = k.c.model_input<PgCell>(0);
  check_vec(in_cell.u_r, u_at_centre, 1e-15);
  CHECK_THAT(in_cell.eps_f, WithinRel(eps_cell, 1e-12));
  check_vec(in_cell.grad_p, Vec3(rho * gp_at_centre, 0.0, 0.0), 1e-12);
  check_vec(k.c.model_input<VmCell>(0).fluid_acceleration, Vec3(0.0, 0.0, acc_at_centre), 1e-10);

  const force::ForceInput in_point = k.c.model_input<PgPoint>(0);
  check_vec(in_point.u_r, u_at_x, 1e-15);
  CHECK_THAT(in_point.eps_f, WithinRel(eps_stencil, 1e-12));  // eps_f: the stencil's, in every sampling but cell
  check_vec(in_point.grad_p, Vec3(rho * gp_at_x, 0.0, 0.0), 1e-12);

  // the unwrapped models follow CouplerParams::interpolation (stencil): u_stencil = U(x) here
  const force::ForceInput in_uniform = k.c.particle_input(0);
  check_vec(in_uniform.u_r, u_at_x, 1e-15);
  CHECK_THAT(in_uniform.eps_f, WithinRel(eps_stencil, 1e-12));
  check_vec(in_uniform.fluid_acceleration, Vec3(0.0, 0.0, acc_at_x), 1e-10);
  check_vec(k.c.model_input<force::VirtualMass>(0).fluid_acceleration, Vec3(0.0, 0.0, acc_at_x), 1e-10);

  // The DEM's explicit force: -V rho (0.75 + 0.728) along x, C_add rho V (0.0675 + 0.0666) along z.
  const Vec3 f_want(-vol * rho * (gp_at_centre + gp_at_x), 0.0, 0.5 * rho * vol * (acc_at_centre + acc_at_x));
  check_vec(k.eng.coupling_force().col(0), f_want, 1e-18);
  // the breakdown evaluates each model with its own input: drag, PG cell, PG point, VM cell, VM, ..., total
  const coupling::ForceBreakdown b = coupling::force_breakdown(k.c);
  REQUIRE(b.names.size() == 6);
  check_vec(b.forces[1].col(0), Vec3(-vol * rho * gp_at_centre, 0.0, 0.0), 1e-19);
  check_vec(b.forces[2].col(0), Vec3(-vol * rho * gp_at_x, 0.0, 0.0), 1e-19);
  check_vec(b.forces[3].col(0), Vec3(0.0, 0.0, 0.5 * rho * vol * acc_at_centre), 1e-19);
  check_vec(b.forces[4].col(0), Vec3(0.0, 0.0, 0.5 * rho * vol * acc_at_x), 1e-19);
  // a checkpoint of this composition is another composition than the unwrapped one
  CHECK_THAT(decltype(k.c)::checkpoint_kind(), Contains("pressure_gradient@cell+pressure_gradient@point"));
}

TEST_CASE("the drag law's sampling decides u_f and whether the momentum bookkeeping closes", "[coupling][sampling]") {
  // Stokes: beta = 3 pi rho nu d = 3 pi 1000 1.002e-6 1e-3 kg/s, whatever the input. The sphere is at
  // rest, so the particles' drag is beta u_f, and the fluid gets -sum_c w_c beta U_c = -beta U(x)
  // (K_sl spread with the trilinear weights).
  const double beta = 3.0 * pi * rho * nu * 2.0 * r;
  auto run = [&](auto forces, const Vec3& u_f) {
    Case<decltype(forces)> k;
    k.c.initialize();
    check_vec(k.c.fluid_velocity().col(0), u_f, 1e-15);
    check_vec(k.eng.coupling_fluid_velocity().col(0), u_f, 1e-15);
    check_vec(k.c.balance().particle_force, beta * u_f, 1e-18);
    check_vec(k.c.balance().fluid_force, -beta * u_at_x, 1e-18);
    return k.c.balance().momentum_error();
  };
  // stencil: the pairing with the spreading conserves momentum to round-off
  CHECK(run(coupling::ForceSet<Sampled<drag::Stokes, Sampling::stencil>>{}, u_at_x) < 1e-13);
  CHECK(run(coupling::ForceSet<drag::Stokes>{}, u_at_x) < 1e-13);
  // cell: the DEM's drag uses U(x_c), the fluid loses beta U(x): error |U(x_c) - U(x)| / |U(x_c)| =
  // |(0.0003, 0, -0.00075)| / |(0.0225, 0, 0.03125)| = 8.07775e-4 / 3.85072e-2 = 0.0209773
  const double err_cell = std::hypot(0.0003, 0.00075) / std::hypot(0.0225, 0.03125);
  CHECK_THAT(run(coupling::ForceSet<Sampled<drag::Stokes, Sampling::cell>>{}, u_at_centre), WithinRel(err_cell, 1e-9));
  // point closes here only because the trilinear stencil reproduces a linear field (u_stencil = U(x))
  CHECK(run(coupling::ForceSet<Sampled<drag::Stokes, Sampling::point>>{}, u_at_x) < 1e-13);

  // with a cell-sampled drag the other models still follow CouplerParams::interpolation
  using Forces = coupling::ForceSet<Sampled<drag::Stokes, Sampling::cell>, lift::SaffmanMei>;
  Case<Forces> k;
  k.c.initialize();
  check_vec(k.c.particle_input(0).u_r, u_at_x, 1e-15);
  check_vec(k.c.model_input<Sampled<drag::Stokes, Sampling::cell>>(0).u_r, u_at_centre, 1e-15);
}

TEST_CASE("a model sampled as the coupler-wide setting computes bitwise what it computes unwrapped",
          "[coupling][sampling]") {
  // The study's kinds of models, unwrapped and each wrapped with the coupler-wide sampling, over
  // coupling steps in which the sphere is dragged along by the flow.
  using Lift = lift::LothDorganSecondOrder;
  using Plain = coupling::ForceSet<drag::KochHillLadd, PG, force::VirtualMass, Lift, force::Viscous>;
  auto compare = [](auto wrapped, coupling::Interpolation interp) {
    Case<Plain> a(interp);
    Case<decltype(wrapped)> b(interp);
    a.c.initialize();
    b.c.initialize();
    for (int s = 0; s < 5; ++s) {
      a.c.step();
      b.c.step();
      CAPTURE(s);
      CHECK(a.eng.positions() == b.eng.positions());
      CHECK(a.eng.velocities() == b.eng.velocities());
      CHECK(a.c.beta() == b.c.beta());
      CHECK(a.c.fluid_velocity() == b.c.fluid_velocity());
      CHECK(a.c.explicit_force() == b.c.explicit_force());
      CHECK(a.c.balance().fluid_force == b.c.balance().fluid_force);
    }
    CHECK(a.eng.velocities().col(0).norm() > 1e-3);  // the sphere has moved with the flow
  };
  compare(coupling::ForceSet<Sampled<drag::KochHillLadd, Sampling::stencil>, Sampled<PG, Sampling::stencil>,
                             Sampled<force::VirtualMass, Sampling::stencil>, Sampled<Lift, Sampling::stencil>,
                             Sampled<force::Viscous, Sampling::stencil>>{},
          coupling::Interpolation::stencil);
  compare(coupling::ForceSet<Sampled<drag::KochHillLadd, Sampling::point>, Sampled<PG, Sampling::point>,
                             Sampled<force::VirtualMass, Sampling::point>, Sampled<Lift, Sampling::point>,
                             Sampled<force::Viscous, Sampling::point>>{},
          coupling::Interpolation::point);
}

TEST_CASE("a sampling no model asks for has no storage", "[coupling][sampling]") {
  STATIC_REQUIRE(sizeof(coupling::detail::ModelInputs<coupling::ForceSet<drag::Stokes, PG>>) ==
                 sizeof(force::ForceInput));
  STATIC_REQUIRE(sizeof(coupling::detail::ModelInputs<coupling::ForceSet<drag::Stokes, Sampled<PG, Sampling::cell>>>) ==
                 2 * sizeof(force::ForceInput));
  STATIC_REQUIRE(!coupling::detail::SetSampling<coupling::ForceSet<drag::Stokes, Sampled<PG, Sampling::cell>>>::
                     uniform_pressure_gradient);  // grad p is then not queried at x at all
  STATIC_REQUIRE(std::is_empty_v<Sampled<drag::Stokes, Sampling::cell>>);
  STATIC_REQUIRE(drag::DragLaw<Sampled<drag::KochHillLadd, Sampling::cell>>);
  STATIC_REQUIRE(force::ForceLaw<Sampled<PG, Sampling::cell>>);
  const Sampled<drag::KochHillLadd, Sampling::cell> khl(drag::KochHillLadd::Params{drag::KochHillLaddForm::paper, 0.4});
  CHECK(khl.params().eps_min == 0.4);
}

// SPDX-License-Identifier: MIT
// Momentum coupling. References: docs/reference.md 8.1: the Koch-Hill-Ladd particle of 2.1 (eps = 0.7,
// K_p = 4.792967e-5 kg/s) alone in an 8e-9 m^3 cell with slip 0.01 gives K_sl = 5991.208 kg/(m^3 s);
// docs/reference.md 8.3: one cell, implicit Euler of the coupling term only, alpha = 0.93455, dt = 1e-3,
// K_sl/rho = 5.9912, U0 = 0.02, Us = 0.01 -> U1 = (alpha U0/dt + K Us/rho)/(alpha/dt + K/rho) = 0.0199363.
// Conservation: sum_c V_c K_c (Us_c - U_c) = -sum_p beta_p (u_f,p - v_p) for any U when u_f,p uses the
// same stencil (algebra in momentum.hpp), checked to round-off on a random multi-cell configuration,
// and over one implicit coupling step.
#include <cfddem/coupling/momentum.hpp>
#include <cfddem/models/drag/koch_hill_ladd.hpp>
#include <cfddem/models/void_fraction.hpp>

#include <catch2/catch.hpp>

#include <random>

using namespace cfddem;
using namespace cfddem::coupling;
using namespace cfddem::void_fraction;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("implicit coupling: docs/reference.md 8.1 and 8.3 single-cell values", "[coupling][momentum]") {
  StructuredCells g;
  g.h = Vec3::Constant(2e-3);
  Vec3Field x = Vec3Field::Constant(3, 1, 1e-3);
  CellWeights w;
  w.build(Centre{}, g, x, ScalarField::Constant(1, 0.5e-3));
  ScalarField beta = ScalarField::Constant(1, 4.792967e-5);
  Vec3Field v = Vec3Field::Zero(3, 1);
  ScalarField ksl;
  Vec3Field us;
  ImplicitCoupling ic;
  ic.assemble(g, w, beta, v, ksl, us);
  CHECK_THAT(ksl[0], WithinRel(5991.208, 1e-6));
  CHECK_THAT(ksl[0] / 1000.0, WithinRel(5.991208, 1e-6));
  // One particle: CFDEM's magnitude ratio agrees.
  const Vec3 u_c(0.01, 0, 0);
  CHECK_THAT(ImplicitCoupling::cfdem_ksl(beta[0] * (u_c - v.col(0)), u_c, us.col(0), 8e-9), WithinRel(ksl[0], 1e-12));
  const double alpha = 0.93455, dt = 1e-3, k = 5.9912, u0 = 0.02, us0 = 0.01;
  CHECK_THAT((alpha * u0 / dt + k * us0) / (alpha / dt + k), WithinRel(0.0199363, 1e-6));
}

TEST_CASE("implicit coupling conserves momentum exactly", "[coupling][momentum]") {
  StructuredCells g;
  g.h = Vec3::Constant(2e-3);
  g.n = {5, 4, 3};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(0.0, 10e-3), uy(0.0, 8e-3), uz(0.0, 6e-3), vel(-0.1, 0.1);
  const Index n = 200;
  Vec3Field x(3, n), v(3, n);
  ScalarField r = ScalarField::Constant(n, 0.6e-3);
  for (Index p = 0; p < n; ++p) {
    x.col(p) = Vec3(ux(rng), uy(rng), uz(rng));
    v.col(p) = Vec3(vel(rng), vel(rng), vel(rng));
  }
  VoidFractionField<Divided> vf;
  ScalarField eps;
  vf.update(g, x, r, eps);
  const CellWeights& w = vf.weights();
  Vec3Field u(3, g.size());
  for (Index c = 0; c < g.size(); ++c) u.col(c) = Vec3(vel(rng), vel(rng), vel(rng));
  // Drag coefficients at each particle's interpolated state.
  const drag::KochHillLadd khl;
  ScalarField beta(n);
  Vec3Field f(3, n);
  for (Index p = 0; p < n; ++p) {
    drag::DragInput in;
    in.d = 2.0 * r[p];
    in.eps_f = w.interpolate(p, eps);
    in.u_r = w.interpolate(p, u) - v.col(p);
    beta[p] = khl.beta(in);
    f.col(p) = beta[p] * in.u_r;
  }
  ScalarField ksl;
  Vec3Field us;
  ImplicitCoupling ic;
  ic.assemble(g, w, beta, v, ksl, us);
  Vec3 fluid = Vec3::Zero(), particles = f.rowwise().sum(), scale = f.cwiseAbs().rowwise().sum();
  for (Index c = 0; c < g.size(); ++c) fluid += ImplicitCoupling::fluid_force(ksl[c], us.col(c), u.col(c), g.cell_volume(c));
  for (int a = 0; a < 3; ++a) CHECK_THAT(fluid[a] + particles[a], WithinAbs(0.0, 1e-13 * scale[a]));

  SECTION("over one implicit coupling step") {
    // Each cell: rho eps V (U1 - U0) / dt = V K (Us - U1); particles get beta (u_f(U1) - v) dt.
    const double rho = 1000.0, dt = 1e-3;
    Vec3Field u1(3, g.size());
    Vec3 fluid_dp = Vec3::Zero();
    for (Index c = 0; c < g.size(); ++c) {
      const double a = rho * eps[c] / dt;
      u1.col(c) = (a * u.col(c) + ksl[c] * us.col(c)) / (a + ksl[c]);
      fluid_dp += rho * eps[c] * g.cell_volume(c) * (u1.col(c) - u.col(c));
    }
    Vec3 particle_dp = Vec3::Zero();
    for (Index p = 0; p < n; ++p) particle_dp += dt * beta[p] * (w.interpolate(p, u1) - v.col(p));
    const Vec3 mag = fluid_dp.cwiseAbs() + particle_dp.cwiseAbs();
    for (int a = 0; a < 3; ++a) CHECK_THAT(fluid_dp[a] + particle_dp[a], WithinAbs(0.0, 1e-12 * mag[a]));
  }
}

TEST_CASE("CFDEM's magnitude-ratio Ksl does not conserve with crossing slips", "[coupling][momentum]") {
  // Two particles at rest-frame velocities (-0.01,0,0) and (0,-0.01,0) in one cell with U = 0,
  // beta = 1e-5 and 3e-5: drag on the particles F = (1e-7, 0, 0) + (0, 3e-7, 0), so the fluid must get
  // (-1e-7, -3e-7, 0), which the beta-weighted U_s gives. Hand calculation of CFDEM's form: number-
  // averaged U_s = (-0.005, -0.005, 0), |F_c| = 3.162278e-7, |U - U_s| = 7.071068e-3, K V = 4.472136e-5,
  // fluid force (-2.236068e-7, -2.236068e-7, 0): imbalance |(-1.236068e-7, 0.763932e-7)| / |F_c| = 45.95 %.
  StructuredCells g;
  g.h = Vec3::Constant(1e-2);
  Vec3Field x = Vec3Field::Constant(3, 2, 5e-3);
  CellWeights w;
  w.build(Centre{}, g, x, ScalarField::Constant(2, 1e-4));
  Vec3Field v(3, 2);
  v.col(0) = Vec3(-0.01, 0, 0);
  v.col(1) = Vec3(0, -0.01, 0);
  ScalarField beta(2);
  beta << 1e-5, 3e-5;
  ScalarField ksl;
  Vec3Field us;
  ImplicitCoupling ic;
  ic.assemble(g, w, beta, v, ksl, us);
  const Vec3 u_c = Vec3::Zero();
  const Vec3 fluid = ImplicitCoupling::fluid_force(ksl[0], us.col(0), u_c, 1e-6);
  CHECK_THAT(fluid.x(), WithinRel(-1e-7, 1e-12));
  CHECK_THAT(fluid.y(), WithinRel(-3e-7, 1e-12));
  // CFDEM: Us is number-averaged (-0.005, -0.005, 0); K = |F_c| / (|U - Us| V).
  const Vec3 us_num(-0.005, -0.005, 0);
  const Vec3 f_c = beta[0] * (u_c - v.col(0)) + beta[1] * (u_c - v.col(1));
  const double k_cfdem = ImplicitCoupling::cfdem_ksl(f_c, u_c, us_num, 1e-6);
  const Vec3 fluid_cfdem = 1e-6 * k_cfdem * (us_num - u_c);
  const double error = (fluid_cfdem + f_c).norm() / f_c.norm();
  WARN("CFDEM magnitude-ratio Ksl: momentum imbalance " << error * 100.0 << " % of the drag in this cell");
  CHECK_THAT(error, WithinRel(0.459506, 1e-5));
}

TEST_CASE("explicit coupling returns minus the particle forces", "[coupling][momentum]") {
  StructuredCells g;
  g.h = Vec3::Constant(1e-3);
  g.n = {4, 4, 4};
  Vec3Field x(3, 3);
  x.col(0) = Vec3(0.5e-3, 0.5e-3, 0.5e-3);
  x.col(1) = Vec3(2.0e-3, 2.0e-3, 2.0e-3);
  x.col(2) = Vec3(3.1e-3, 1.2e-3, 0.9e-3);
  CellWeights w;
  w.build(Divided{}, g, x, ScalarField::Constant(3, 0.4e-3));
  Vec3Field f(3, 3);
  f << 1e-6, -2e-6, 3e-7, 0, 5e-7, -1e-6, 2e-6, 2e-6, 2e-6;
  Vec3Field density;
  ExplicitCoupling{}.assemble(g, w, f, density);
  const Vec3 total = density.rowwise().sum() * 1e-9;
  const Vec3 expect = -f.rowwise().sum();
  for (int a = 0; a < 3; ++a) CHECK_THAT(total[a], WithinAbs(expect[a], 1e-20));
}

TEST_CASE("implicit coupling: drag-weighted and count-weighted (CFDEMcoupling dense) U_s", "[coupling][momentum]") {
  // Two particles in one 2 mm cell (centre void fraction: weight 1 each), beta = 1e-5 and 3e-5 kg/s,
  // v = (0.1, 0, 0) and (0, 0.2, 0) m/s. Drag-weighted: U_s = (1e-6, 6e-6, 0) / 4e-5 = (0.025, 0.15, 0);
  // count-weighted: U_s = (0.1, 0.2, 0) / 2 = (0.05, 0.1, 0); K_sl = 4e-5 / 8e-9 = 5000 in both.
  StructuredCells g;
  g.h = Vec3::Constant(2e-3);
  Vec3Field x = Vec3Field::Constant(3, 2, 1e-3);
  CellWeights w;
  w.build(Centre{}, g, x, ScalarField::Constant(2, 0.3e-3));
  ScalarField beta(2);
  beta << 1e-5, 3e-5;
  Vec3Field v(3, 2);
  v << 0.1, 0.0, 0.0, 0.2, 0.0, 0.0;
  ScalarField ksl;
  Vec3Field us;
  ImplicitCoupling ic;
  ic.assemble(g, w, beta, v, ksl, us);
  CHECK_THAT(ksl[0], WithinRel(5000.0, 1e-12));
  CHECK_THAT(us(0, 0), WithinRel(0.025, 1e-12));
  CHECK_THAT(us(1, 0), WithinRel(0.15, 1e-12));
  ic.average = ParticleVelocityAverage::count_weighted;
  ic.assemble(g, w, beta, v, ksl, us);
  CHECK_THAT(ksl[0], WithinRel(5000.0, 1e-12));
  CHECK_THAT(us(0, 0), WithinRel(0.05, 1e-12));
  CHECK_THAT(us(1, 0), WithinRel(0.1, 1e-12));
  CHECK(us(2, 0) == 0.0);
}

TEST_CASE("explicit coupling: solid cells hold 0, not NaN", "[coupling][momentum]") {
  // A solid cell has fluid volume 0; -f / V there used to be 0 * (-1/0) = NaN, harmless to the fluid
  // (it skips solid cells) but fatal to a smoothing pass, whose norms it poisoned.
  StructuredCells g;
  g.h = Vec3::Constant(1e-3);
  g.n = {4, 1, 1};
  const std::uint8_t fluid[4] = {1, 1, 0, 1};
  const double volume[4] = {1e-9, 1e-9, 0.0, 1e-9};
  g.fluid = fluid;
  g.volume = volume;
  Vec3Field x(3, 1);
  x.col(0) = Vec3(0.5e-3, 0.5e-3, 0.5e-3);
  CellWeights w;
  w.build(Centre{}, g, x, ScalarField::Constant(1, 0.2e-3));
  Vec3Field f(3, 1);
  f.col(0) = Vec3(1e-6, 0.0, -2e-6);
  Vec3Field density;
  ExplicitCoupling{}.assemble(g, w, f, density);
  CHECK(density.allFinite());
  CHECK(density.col(2).isZero(0.0));
  CHECK_THAT(density(0, 0), WithinRel(-1e-6 / 1e-9, 1e-14));
}

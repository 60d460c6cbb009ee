// SPDX-License-Identifier: MIT
// The PISO solver: discrete divergence after every step, rest under gravity, the one-cell Ksl
// exact solution of docs/reference.md 8.3, interpolation of linear fields, start-up against the analytic
// transient series, and the bad-input errors. Coarse grids and few steps: the full duct cases are
// examples/duct_flow and bench/fluid.
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/geometry/duct_cavity.hpp>

#include <catch2/catch.hpp>

#include "parallel_duct_step.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace cfddem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
geometry::Scene box(double lx, double ly, double lz) {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(lx, ly, lz)};
  return s;
}
/// Square duct of side a along z with both ends outlets (p = 0): flow driven by a body force only.
geometry::Scene open_duct(double a, double length) {
  auto s = box(a, a, length);
  s.faces[4] = geometry::FaceKind::outlet;
  s.faces[5] = geometry::FaceKind::outlet;
  return s;
}
fluid::Inlet duct_inlet(double u) {
  fluid::Inlet in;
  in.u_mean = u;
  return in;
}
/// Mean axial velocity of the first interior w layer.
double mean_w(const fluid::Piso& s) {
  const auto w = s.face_velocity(2);
  const auto fd = s.face_counts(2);
  double sum = 0.0;
  for (Index j = 0; j < fd[1]; ++j)
    for (Index i = 0; i < fd[0]; ++i) sum += w[static_cast<std::size_t>(i + fd[0] * (j + fd[1] * 1))];
  return sum / double(fd[0] * fd[1]);
}
}  // namespace

TEST_CASE("divergence of the corrected velocity stays below 1e-10 after every step", "[fluid][piso]") {
  // duct-cavity scene at 8 cells per Dh (4864 cells), exponential start-up, and a void fraction that
  // changes in time (so d eps/dt enters continuity); both pressure preconditioners
  for (auto solver : {fluid::PressureSolver::multigrid, fluid::PressureSolver::mic}) {
    const auto scene = geometry::duct_cavity();
    fluid::Piso::Params p;
    p.cell_size = 0.02 / 8;
    p.nu = 1.0023e-6;
    p.pressure_solver = solver;
    auto in = duct_inlet(0.0250575);
    in.start = fluid::StartUp::exponential;
    in.ramp_time = 0.5;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ue(0.8, 0.9);
    p.max_courant = 1e3;
    fluid::Piso s(scene, in, p);
    const double dt = 0.05;
    for (int k = 0; k < 8; ++k) {
      auto eps = s.void_fraction();
      for (double& e : eps) e = ue(rng);
      s.step(dt);
      INFO("step " << k << " solver " << int(solver));
      CHECK(s.last_divergence() < 1e-10);
    }
    CHECK(s.inlet_flow() > 0.0);
  }
}

namespace {
/// Walls all round, outlet (p = 0) on top; model A with eps = 0.6, Ksl = 5991.2 kg/(m^3 s) and
/// gravity carried by the fluid (force density rho eps g): eps grad p = eps g, so the rest state has
/// p = g.(x - x_top) = 9.80665 (y_top - y) and U = 0.
fluid::Piso resting_box() {
  auto scene = box(0.01, 0.01, 0.01);
  scene.faces[3] = geometry::FaceKind::outlet;
  fluid::Piso::Params p;
  p.cell_size = 0.01 / 6;
  fluid::Piso s(scene, duct_inlet(1.0), p);
  for (double& e : s.void_fraction()) e = 0.6;
  for (double& k : s.exchange_coefficient()) k = 5991.2;
  s.force_density().row(1).setConstant(1000.0 * 0.6 * -9.80665);
  s.initialize_void_fraction();
  return s;
}
double max_speed(const fluid::Piso& s) {
  double m = 0.0;
  for (int d = 0; d < 3; ++d)
    for (double u : s.face_velocity(d)) m = std::max(m, std::abs(u));
  return m;
}
double max_hydrostatic_error(const fluid::Piso& s) {
  double m = 0.0;
  const auto& g = s.grid();
  for (Index c = 0; c < g.size(); ++c)
    m = std::max(m, std::abs(s.pressure()[static_cast<std::size_t>(c)] / (9.80665 * (0.01 - g.centre(c).y())) - 1.0));
  return m;
}
}  // namespace

TEST_CASE("fluid at rest with eps < 1 and Ksl stays exactly at rest", "[fluid][piso]") {
  auto s = resting_box();
  s.set_pressure([](const Vec3& x) { return 9.80665 * (0.01 - x.y()); });
  for (int k = 0; k < 5; ++k) s.step(0.01);
  CHECK(max_speed(s) < 1e-15);
  CHECK(max_hydrostatic_error(s) < 1e-12);
  CHECK_THAT(s.pressure_gradient_at(Vec3(0.005, 0.005, 0.005)).y(), WithinRel(-9.80665, 1e-12));
}

TEST_CASE("fluid started with p = 0 under gravity finds the hydrostatic pressure", "[fluid][piso]") {
  auto s = resting_box();
  s.step(0.01);
  const double u1 = max_speed(s);
  CHECK(max_hydrostatic_error(s) < 1e-3);
  for (int k = 0; k < 40; ++k) s.step(0.01);
  CHECK(max_speed(s) < 0.05 * u1);  // the splitting transient decays like exp(-Ksl t / (rho eps)) = exp(-4)
  CHECK(max_hydrostatic_error(s) < 1e-7);
}

TEST_CASE("uniform slip decays at the rate Ksl implies (docs/reference.md 8.3 one-cell example)", "[fluid][piso]") {
  // alpha = 0.93455, dt = 1e-3, Ksl/rho = 5.9912, U0 = 0.02, Us = 0.01:
  // U1 = (alpha U0/dt + K Us) / (alpha/dt + K) = 0.0199363005; ten steps of the same recurrence:
  // 0.0193809576 (hand recurrence in python). Viscosity negligible so the walls do not act.
  // eps held at 0.93455 with U_s = 0.01 m/s, as in the reference example (no d eps/dt): the finite
  // difference sees no change (the particle flux would read the U_s that these beads never follow)
  fluid::Piso::Params p;
  p.cell_size = 0.01 / 4;
  p.nu = 1e-15;
  p.void_fraction_rate = fluid::VoidFractionRate::finite_difference;
  fluid::Piso s(open_duct(0.01, 0.01), duct_inlet(1.0), p);
  for (double& e : s.void_fraction()) e = 0.93455;
  for (double& k : s.exchange_coefficient()) k = 5991.2;  // kg/(m^3 s), rho = 1000
  s.particle_velocity().row(2).setConstant(0.01);
  s.initialize_void_fraction();
  s.set_velocity([](const Vec3&) { return Vec3(0.0, 0.0, 0.02); });
  s.step(1e-3);
  CHECK_THAT(mean_w(s), WithinAbs(0.0199363005, 1e-9));
  for (int k = 1; k < 10; ++k) s.step(1e-3);
  for (std::size_t f = 0; f < s.face_velocity(2).size(); ++f)
    if (s.face_is_interior(2, Index(f))) REQUIRE_THAT(s.face_velocity(2)[f], WithinAbs(0.0193809576, 1e-9));
  CHECK(std::abs(s.velocity_at(Vec3(0.004, 0.006, 0.005)).x()) < 1e-14);
}

TEST_CASE("point queries reproduce linear fields exactly", "[fluid][piso]") {
  const double h = 0.001, L = 0.012;
  fluid::Piso::Params p;
  p.cell_size = h;
  fluid::Piso s(box(L, L, L), duct_inlet(1.0), p);
  Eigen::Matrix3d A;  // U = A x + b
  A << 0.3, -1.2, 0.5, 0.7, 0.1, -0.4, -0.2, 0.9, 0.6;
  const Vec3 b(0.01, -0.02, 0.03), gp(2.0, -3.0, 0.5);
  s.set_velocity([&](const Vec3& x) { return Vec3(A * x + b); });
  s.set_pressure([&](const Vec3& x) { return gp.dot(x) + 1.0; });
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> inner(1.5 * h, L - 1.5 * h), core(2.5 * h, L - 2.5 * h),
      any(0.0, L);
  const Vec3 curl(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1));
  for (int t = 0; t < 200; ++t) {
    const Vec3 x(inner(rng), inner(rng), inner(rng));
    REQUIRE((s.velocity_at(x) - (A * x + b)).norm() < 1e-13);
    const Vec3 y(any(rng), any(rng), any(rng));
    REQUIRE((s.pressure_gradient_at(y) - gp).norm() < 1e-9);  // everywhere, walls included
    const Vec3 z(core(rng), core(rng), core(rng));
    REQUIRE((s.vorticity_at(z) - curl).norm() < 1e-11);
    // steady field: DU/Dt = (U.grad) U = A U
    REQUIRE((s.acceleration_at(z) - A * (A * z + b)).norm() < 1e-12);
  }
}

TEST_CASE("duct start-up under a body force follows the analytic transient series", "[fluid][piso]") {
  // -lap u = G/nu on the square of side a, started from rest: the section mean is
  //   U(t) = (G a^2 / nu) (64/pi^6) sum_{n,m odd} (1 - exp(-pi^2 (n^2+m^2) nu t / a^2)) / (n^2 m^2 (n^2+m^2)).
  // Implicit Euler with nu dt / h^2 = 0.1 fixed: error O(h^2) in space and time (the two have
  // opposite signs at early times, so compare at t nu / a^2 = 0.1 and 0.3, where the flow is 86 %
  // and 99.7 % developed); the error must fall by more than 2.5x from 8 to 16 cells and be
  // below 0.5 % at 16.
  const double a = 0.01, nu = 1e-6, G = 1e-4;
  auto analytic = [&](double t) {
    double s = 0.0;
    for (int n = 1; n < 400; n += 2)
      for (int m = 1; m < 400; m += 2) {
        const double q = double(n) * n + double(m) * m;
        s += (1.0 - std::exp(-pi * pi * q * nu * t / (a * a))) / (double(n) * n * double(m) * m * q);
      }
    return G * a * a / nu * 64.0 / std::pow(pi, 6) * s;
  };
  const double t1 = 0.1 * a * a / nu, t2 = 0.3 * a * a / nu;
  std::array<double, 2> err{};
  int idx = 0;
  for (int n : {8, 16}) {
    fluid::Piso::Params p;
    p.cell_size = a / n;
    p.nu = nu;
    p.momentum_max_sweeps = 200;
    p.momentum_tol = 1e-10;
    fluid::Piso s(open_duct(a, 4 * a / n), duct_inlet(1.0), p);
    s.force_density().row(2).setConstant(1000.0 * G);
    const double dt = 0.1 * p.cell_size * p.cell_size / nu;
    double e = 0.0;
    while (s.time() < t2 - 0.5 * dt) {
      s.step(dt);
      if (std::abs(s.time() - t1) < 0.5 * dt || std::abs(s.time() - t2) < 0.5 * dt) {
        e = std::max(e, std::abs(mean_w(s) / analytic(s.time()) - 1.0));
      }
    }
    err[static_cast<std::size_t>(idx++)] = e;
  }
  INFO("relative errors " << err[0] << " (8 cells) " << err[1] << " (16 cells)");
  CHECK(err[1] < 0.005);
  CHECK(err[0] / err[1] > 2.5);
}

TEST_CASE("bad input gives clear errors", "[fluid][piso]") {
  const auto duct = geometry::straight_duct(0.02, 8.0);
  fluid::Piso::Params p;
  p.cell_size = 0.003;  // 6.67 cells across
  REQUIRE_THROWS_WITH(fluid::Piso(duct, duct_inlet(0.02), p), Catch::Contains("the cells would not be cubic"));
  p.cell_size = 0.02 / 3;
  REQUIRE_THROWS_WITH(fluid::Piso(duct, duct_inlet(0.02), p),
                      Catch::Contains("3 cells across the inlet, fewer than min_cells_across = 4"));
  p.cell_size = 0.02 / 4;
  p.nu = -1e-6;
  REQUIRE_THROWS_WITH(fluid::Piso(duct, duct_inlet(0.02), p),
                      Catch::Contains("Piso::Params: nu = -1e-06 m^2/s out of range"));
  p.nu = 1e-6;
  REQUIRE_THROWS_WITH(fluid::Piso(duct, duct_inlet(-0.02), p), Catch::Contains("Inlet: u_mean = -0.02 m/s"));
  p.max_courant = 0.5;
  fluid::Piso s(duct, duct_inlet(0.02), p);
  REQUIRE_THROWS_WITH(s.step(1.0), Catch::Contains("above max_courant = 0.5"));
  REQUIRE_THROWS_AS(s.step(-1.0), InvalidArgument);
  CHECK(s.max_dt() > 0.0);
  CHECK_NOTHROW(s.step(0.9 * s.max_dt()));
}

TEST_CASE("limited-linear convection stays bounded on the duct-cavity start-up", "[fluid][piso]") {
  // Sudden start at Re 500, 8 cells per Dh, dt = 2 dx / U. The converged fields (docs/fluid.md)
  // peak near 2.7 U_avg on the centre plane; an unbounded scheme overshoots far beyond the
  // inlet-to-slot acceleration. Bound checked: every face speed below 4 U_avg at every step.
  fluid::Piso::Params p;
  p.cell_size = 0.02 / 8;
  p.nu = 1.0023e-6;
  p.convection = fluid::Convection::limited_linear;
  p.max_courant = 100.0;
  const double u = 500.0 * p.nu / 0.02;
  fluid::Inlet in = duct_inlet(u);
  in.start = fluid::StartUp::sudden;
  fluid::Piso s(geometry::duct_cavity(), in, p);
  for (int k = 0; k < 30; ++k) {
    s.step(2.0 * p.cell_size / u);
    double m = 0.0;
    for (int d = 0; d < 3; ++d)
      for (double v : s.face_velocity(d)) m = std::max(m, std::abs(v));
    INFO("step " << k);
    REQUIRE(m < 4.0 * u);
    REQUIRE(s.last_divergence() < 1e-10);
  }
}

TEST_CASE("model B carries the pressure without eps: rest state p = eps g (y_top - y)", "[fluid][piso]") {
  // Model B momentum: eps dU/dt = -grad p + div(nu grad U) + Ksl/rho (Us - U) + f/rho. With
  // f = rho eps g the rest state needs grad p = eps g, i.e. p = 0.6 * 9.80665 (y_top - y); the
  // pressure equation coefficient is eps r_A instead of eps^2 r_A (docs/reference.md 8.3).
  auto scene = box(0.01, 0.01, 0.01);
  scene.faces[3] = geometry::FaceKind::outlet;
  fluid::Piso::Params p;
  p.cell_size = 0.01 / 6;
  p.model = fluid::ModelType::B;
  fluid::Piso s(scene, duct_inlet(1.0), p);
  for (double& e : s.void_fraction()) e = 0.6;
  for (double& k : s.exchange_coefficient()) k = 5991.2;  // damps the splitting transient
  s.force_density().row(1).setConstant(1000.0 * 0.6 * -9.80665);
  s.initialize_void_fraction();
  for (int k = 0; k < 60; ++k) s.step(0.01);
  const auto& g = s.grid();
  double err = 0.0;
  for (Index c = 0; c < g.size(); ++c)
    err = std::max(err, std::abs(s.pressure()[static_cast<std::size_t>(c)] / (0.6 * 9.80665 * (0.01 - g.centre(c).y())) - 1.0));
  CHECK(err < 1e-7);
  double m = 0.0;
  for (int d = 0; d < 3; ++d)
    for (double u : s.face_velocity(d)) m = std::max(m, std::abs(u));
  CHECK(m < 1e-6);
}

TEST_CASE("collocated-upwind convection: no convection in parallel flow, bounded on the cavity start-up", "[fluid][piso]") {
  // (1) Parallel flow w(x, y) (the inlet profile copied onto every w face of a straight duct) has
  // no convection in either scheme: MAC upwind sees u_P - u_N = 0 along z and no transverse flux,
  // and the collocated term sum_in |F| (U_P - U_nb) vanishes cell by cell, also at the inlet
  // (U_nb = inlet face value) and the outlet (zero gradient). So one step of each gives the same
  // field; a spurious boundary term of the option would show here.
  const double dh = 0.02, nu = 1.0023e-6, u = 500.0 * nu / dh;
  fluid::Piso::Params p;
  p.cell_size = dh / 8;
  p.nu = nu;
  fluid::Inlet in = duct_inlet(u);
  in.start = fluid::StartUp::sudden;
  CHECK(test::parallel_duct_step_difference(p, in, dh, u, fluid::Convection::upwind, fluid::Convection::collocated_upwind) < 1e-12 * u);
  // (2) Duct-cavity sudden start, Re 500, 8 cells per Dh, dt = 2 dx / U (deferred correction at
  // Courant ~ 8 in the slot): bounded (every face speed below 4 U_avg, as for limited_linear) and
  // divergence-free after every step. After 30 steps (t U / Dh = 7.5) the flow differs from the
  // staggered upwind one: the option is active.
  std::vector<double> dp;
  for (auto conv : {fluid::Convection::upwind, fluid::Convection::collocated_upwind}) {
    p.convection = conv;
    p.max_courant = 100.0;
    fluid::Piso s(geometry::duct_cavity(), in, p);
    for (int k = 0; k < 30; ++k) {
      s.step(2.0 * p.cell_size / u);
      double m = 0.0;
      for (int d = 0; d < 3; ++d)
        for (double v : s.face_velocity(d)) m = std::max(m, std::abs(v));
      INFO("step " << k);
      REQUIRE(m < 4.0 * u);
      REQUIRE(s.last_divergence() < 1e-10);
    }
    dp.push_back(s.pressure()[static_cast<std::size_t>(s.grid().index(4, 6, 0))]);
  }
  CHECK(std::abs(dp[1] / dp[0] - 1.0) > 0.01);
}

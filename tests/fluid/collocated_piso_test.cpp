// SPDX-License-Identifier: MIT
// CollocatedPiso (icoFoam's discretisation): the developed duct against the exact discrete 2-D
// solution with the half-cell wall gradient, divergence of the face fluxes after every step (also
// with eps changing in time), rest stays rest, the implicit Ksl slip decay (also the docs/reference.md 8.3
// one-cell example with eps < 1), uniform eps in model A, interpolation of linear fields, the
// bad-input errors, the same fields bit for bit with 1, 2 and 3 OpenMP threads, and a continuation
// start that ends at the fixed point of the target dt. The duct-cavity comparison with OpenFOAM itself is bench/fluid/compare_openfoam.sh.
#include <cfddem/analysis/continuation_start.hpp>
#include <cfddem/analysis/friction_factor.hpp>
#include <cfddem/analysis/steady_state.hpp>
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/geometry/duct_cavity.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace cfddem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
geometry::Scene box(double lx, double ly, double lz) {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(lx, ly, lz)};
  return s;
}
fluid::Inlet uniform_inlet(double u) {
  fluid::Inlet in;
  in.u_mean = u;
  return in;
}

/// Exact solution of the cell-centred 2-D problem -lap_h phi = 1 on n x n cells of the unit square
/// with the wall half a cell from the first centres (wall term 2 phi_P / h^2, OpenFOAM's
/// deltaCoeff 2/h): the discrete developed duct flow of the collocated scheme. Dense LDLT of the
/// n^2 system, independent of the solver under test.
Eigen::VectorXd discrete_duct_phi(int n) {
  const double h = 1.0 / n;
  const int m = n * n;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int r = i + n * j;
      const int di[4] = {-1, 1, 0, 0}, dj[4] = {0, 0, -1, 1};
      for (int s = 0; s < 4; ++s) {
        const int a = i + di[s], b = j + dj[s];
        if (a < 0 || b < 0 || a >= n || b >= n) {
          A(r, r) += 2.0 / (h * h);
        } else {
          A(r, r) += 1.0 / (h * h);
          A(r, a + n * b) -= 1.0 / (h * h);
        }
      }
    }
  return A.ldlt().solve(Eigen::VectorXd::Ones(m));
}
}  // namespace

TEST_CASE("collocated duct: f Re equals the exact discrete developed solution (half-cell walls)", "[fluid][collocated]") {
  // The developed flow of the collocated scheme is w = (G / nu) phi with -lap_h phi = 1 (above), so
  // f Re = 2 Dh^2 / mean(phi), mean in units of Dh^2. At 12 cells: mean(phi) = 0.0360744 gives
  // f Re = 55.441, -2.58 % from the continuum 56.908 (python3 SOR of the same 144 equations to
  // 1e-16: 0.036074365, 55.44103; the OpenFOAM anchor's own 2-D check gave 55.44). The 3-D run starts from that profile (inlet and interior) and is marched to a
  // steady state; its interior pressure gradient must give the discrete value to 1e-3. Re = 50
  // keeps the disturbance of the inlet cell (zero-gradient p there) short.
  const int n = 12;
  const Eigen::VectorXd phi = discrete_duct_phi(n);
  const double mean_phi = phi.mean();
  const double f_re_discrete = 2.0 / mean_phi;
  REQUIRE_THAT(f_re_discrete / analysis::square_duct_f_re - 1.0, WithinAbs(-0.026, 0.002));

  const double dh = 0.02, nu = 1.0023e-6, re = 50.0, u = re * nu / dh, h = dh / n;
  auto profile = [&](const Vec3& x) {
    const int i = std::clamp(static_cast<int>(std::floor((x.x() + 0.5 * dh) / h)), 0, n - 1);  // x in [-Dh/2, Dh/2]
    const int j = std::clamp(static_cast<int>(std::floor(x.y() / h)), 0, n - 1);
    return u * phi[i + n * j] / mean_phi;
  };
  fluid::Inlet in;
  in.shape = fluid::InletShape::user;
  in.user_profile = profile;
  in.start = fluid::StartUp::sudden;
  fluid::CollocatedPiso::Params p;
  p.cell_size = h;
  p.nu = nu;
  const double length = 4.0;  // Dh
  fluid::CollocatedPiso s(geometry::straight_duct(dh, length), in, p);
  s.set_velocity([&](const Vec3& x) { return Vec3(0.0, 0.0, profile(x)); });
  const double dt = 1.0 * h / u;
  const double z1 = (1.5 * n + 0.5) * h, z2 = (3.0 * n + 0.5) * h;  // cell-centre planes
  double g_old = 0.0, g = 0.0;
  int k = 0;
  for (; k < 3000; ++k) {
    s.step(dt);
    REQUIRE(s.last_divergence() < 1e-10);
    g = analysis::pressure_drop(s, 2, z1, z2) / (z2 - z1);
    if (k > 20 && std::abs(g - g_old) < 1e-10 * g) break;
    g_old = g;
  }
  INFO("steps " << k + 1);
  const double f_re = 2.0 * g * dh * dh / (u * nu);
  CHECK_THAT(f_re, WithinRel(f_re_discrete, 1e-3));
  CHECK_THAT(f_re / analysis::square_duct_f_re - 1.0, WithinAbs(-0.026, 0.003));
  // the interior stays the discrete developed profile
  CHECK_THAT(s.velocity_at(Vec3((5 + 0.5) * h - 0.5 * dh, (7 + 0.5) * h, 2.0 * dh + 0.5 * h)).z(),
             WithinRel(u * phi[5 + n * 7] / mean_phi, 1e-3));
}

TEST_CASE("collocated duct from the series inlet: f Re approaches the discrete value downstream", "[fluid][collocated]") {
  // The fully developed inlet (converged series sampled at the face centres, as OpenFOAM's anchor)
  // is not the discrete developed profile, so the flow adjusts over the first Dh (this is why the
  // anchor's inlet-to-outlet f Re, 53.26 at 12 cells and Re 500, lies below the 2-D value 55.44).
  // At Re 50 the adjustment is short: f Re over windows of 0.5 Dh must rise monotonically towards
  // the discrete 55.441 from below and be within 0.5 % of it by 3 Dh.
  const int n = 12;
  const Eigen::VectorXd phi = discrete_duct_phi(n);
  const double f_re_discrete = 2.0 / phi.mean();
  const double dh = 0.02, nu = 1.0023e-6, re = 50.0, u = re * nu / dh, h = dh / n;
  fluid::Inlet in;
  in.u_mean = u;
  in.start = fluid::StartUp::sudden;
  fluid::CollocatedPiso::Params p;
  p.cell_size = h;
  p.nu = nu;
  fluid::CollocatedPiso s(geometry::straight_duct(dh, 4.0), in, p);
  std::vector<double> w_in(static_cast<std::size_t>(n * n), 0.0);
  for (const auto& cw : s.inlet_speeds()) {
    const auto a = s.grid().ijk(cw.first);
    w_in[static_cast<std::size_t>(a[0] + n * a[1])] = cw.second;
  }
  s.set_velocity([&](const Vec3& x) {
    const int i = std::clamp(static_cast<int>(std::floor((x.x() + 0.5 * dh) / h)), 0, n - 1);
    const int j = std::clamp(static_cast<int>(std::floor(x.y() / h)), 0, n - 1);
    return Vec3(0.0, 0.0, w_in[static_cast<std::size_t>(i + n * j)]);
  });
  const double dt = h / u;
  auto window_f_re = [&](double z_dh) {
    const double z1 = (z_dh * n + 0.5) * h, z2 = z1 + 0.5 * dh;
    return 2.0 * analysis::pressure_drop(s, 2, z1, z2) / (z2 - z1) * dh * dh / (u * nu);
  };
  double g_old = 0.0;
  for (int k = 0; k < 2000; ++k) {
    s.step(dt);
    const double g = window_f_re(2.0);
    if (k > 20 && std::abs(g - g_old) < 1e-10 * g) break;
    g_old = g;
  }
  const double f1 = window_f_re(1.0), f2 = window_f_re(2.0), f3 = window_f_re(3.0);
  INFO("f Re over [1, 1.5], [2, 2.5], [3, 3.5] Dh: " << f1 << ", " << f2 << ", " << f3);
  CHECK(f1 < f2);
  CHECK(f2 < f3);
  CHECK(f3 < f_re_discrete);
  CHECK_THAT(f3, WithinRel(f_re_discrete, 5e-3));
}

TEST_CASE("collocated: face-flux divergence below 1e-10 after every step", "[fluid][collocated]") {
  // duct-cavity scene at 8 cells per Dh (4864 cells, blocked cavity and block), exponential
  // start-up, both pressure preconditioners; the divergence is recomputed from the fluxes
  for (auto solver : {fluid::PressureSolver::multigrid, fluid::PressureSolver::mic}) {
    fluid::CollocatedPiso::Params p;
    p.cell_size = 0.02 / 8;
    p.nu = 1.0023e-6;
    p.pressure_solver = solver;
    auto in = uniform_inlet(0.0250575);
    in.shape = fluid::InletShape::fully_developed_duct;
    in.start = fluid::StartUp::exponential;
    in.ramp_time = 0.5;
    fluid::CollocatedPiso s(geometry::duct_cavity(), in, p);
    const double dt = 0.5 * p.cell_size / in.u_mean;
    for (int k = 0; k < 25; ++k) {
      s.step(dt);
      REQUIRE(s.last_divergence() < 1e-10);
      REQUIRE(s.flux_divergence() < 1e-10);
    }
    // mass balance: what enters leaves (the outflow is the sum of the outlet fluxes)
    const auto phi = s.face_flux();
    double out = 0.0;
    for (std::size_t f = static_cast<std::size_t>(s.interior_face_count()); f < phi.size(); ++f) out += phi[f];
    CHECK_THAT(out, WithinAbs(0.0, 1e-8 * s.inlet_flow()));
    CHECK(s.inlet_flow() > 0.0);
  }
}

TEST_CASE("collocated: the fields do not depend on the OpenMP thread count, bit for bit", "[fluid][collocated]") {
  // 8 cells per Dh: 4864 fluid cells, above parallel_min_cells, so the loops of step() are
  // parallel. Model A with eps and Ksl changing every step (every term of the step is non-trivial);
  // the same 8 steps with 1, 2 and 3 threads (3: uneven static partitions), with and without the
  // cellLimited grad p, must give identical p, phi and U (each value is computed by the same operations on any thread; the reductions are
  // maxima). Without OpenMP there is nothing to compare.
#ifndef _OPENMP
  WARN("built without OpenMP: thread-count independence not tested");
#else
  auto run = [](int threads, fluid::GradientLimiter lim) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    fluid::CollocatedPiso::Params p;
    p.cell_size = 0.02 / 8;
    p.nu = 1.0023e-6;
    p.gradient_limiter = lim;  // cellLimited: per-cell work on the Gauss grad p, no reduction
    auto in = uniform_inlet(0.0250575);
    in.shape = fluid::InletShape::fully_developed_duct;
    in.start = fluid::StartUp::sudden;
    fluid::CollocatedPiso s(geometry::duct_cavity(), in, p);
    REQUIRE(s.grid().fluid_count() >= fluid::CollocatedPiso::parallel_min_cells);
    const double dt = 0.11 * p.cell_size / in.u_mean;
    for (int k = 0; k < 8; ++k) {
      auto e = s.void_fraction();
      auto ksl = s.exchange_coefficient();
      for (Index c = 0; c < s.grid().size(); ++c) {
        const Vec3 x = s.grid().centre(c);
        e[static_cast<std::size_t>(c)] = 0.9 + 0.02 * std::sin(300.0 * x.x() + 200.0 * x.z() + 0.3 * k);
        ksl[static_cast<std::size_t>(c)] = 50.0 * (1.0 + std::cos(400.0 * x.y()));
      }
      s.particle_velocity().setConstant(0.001);
      if (k == 0) s.initialize_void_fraction();
      s.step(dt);
    }
    std::vector<double> out(s.face_flux().begin(), s.face_flux().end());
    out.insert(out.end(), s.pressure().begin(), s.pressure().end());
    for (Index c = 0; c < s.grid().size(); ++c)
      if (s.grid().is_fluid(c))
        for (int d = 0; d < 3; ++d) out.push_back(s.cell_velocity(c)[d]);
    omp_set_num_threads(before);
    return out;
  };
  for (auto lim : {fluid::GradientLimiter::none, fluid::GradientLimiter::cell_limited}) {
    const auto one = run(1, lim);
    for (int threads : {2, 3}) {
      const auto many = run(threads, lim);
      REQUIRE(many.size() == one.size());
      std::size_t differ = 0;
      for (std::size_t i = 0; i < one.size(); ++i) differ += many[i] != one[i] ? 1 : 0;
      INFO(threads << " threads, limiter " << int(lim));
      CHECK(differ == 0);
    }
  }
#endif
}

TEST_CASE("collocated: a continuation start reaches the fixed point of the target dt", "[fluid][collocated]") {
  // The collocated steady state depends on dt (rAU and ddtCorr): on the duct-cavity scene at 4
  // cells per Dh (608 fluid cells), Re 500, the steady dP at dt = 1 dx/U differs from the one at
  // the anchor's dt = 0.11 dx/U by several per cent. A run that starts with 1 dx/U steps and
  // switches to 0.11 dx/U once dP holds 1e-4 over 1 Dh/U must end at the 0.11 dx/U fixed point (to
  // the 1e-9 steady band), not at the start's, and in fewer steps than the plain run.
  const double u = 0.0250575, dh = 0.02;
  fluid::CollocatedPiso::Params p;
  p.cell_size = dh / 4;
  p.nu = 1.0023e-6;
  p.max_courant = 10.0;
  auto in = uniform_inlet(u);
  in.shape = fluid::InletShape::fully_developed_duct;
  in.start = fluid::StartUp::sudden;
  const geometry::Scene scene = geometry::duct_cavity();
  const double z_in = scene.domain.lo.z(), z_out = scene.domain.hi.z();
  struct Result {
    double dp;
    long steps;
  };
  auto run = [&](double dt, double dt_start) {
    fluid::CollocatedPiso s(scene, in, p);
    analysis::ContinuationStart sched(analysis::ContinuationStart::Params{dt, dt_start, 1e-4, dh / u});
    analysis::SteadyStateDetector det(analysis::SteadyStateDetector::Params{5.0 * dh / u, 1e-9});
    for (int k = 0; k < 20000; ++k) {
      const bool start = sched.in_start();
      s.step(sched.dt());
      const double dp = analysis::pressure_drop(s, 2, z_in, z_out);
      if (start) {
        sched.add(s.time(), dp);
        continue;
      }
      if (det.add(s.time(), dp)) return Result{dp, s.steps()};
    }
    FAIL("no steady state within 20000 steps");
    return Result{0.0, 0};
  };
  const double h_over_u = p.cell_size / u;
  const Result plain = run(0.11 * h_over_u, 0.0);
  const Result big = run(1.0 * h_over_u, 0.0);
  const Result cont = run(0.11 * h_over_u, 1.0 * h_over_u);
  INFO("dP plain " << plain.dp << " (" << plain.steps << " steps), large dt " << big.dp << ", continuation "
                   << cont.dp << " (" << cont.steps << " steps)");
  CHECK(std::abs(big.dp / plain.dp - 1.0) > 1e-2);    // the two dt have different fixed points
  CHECK(std::abs(cont.dp / plain.dp - 1.0) < 1e-7);   // the continuation ends at the target dt's
  CHECK(cont.steps < plain.steps);
}

TEST_CASE("collocated: fluid at rest stays at rest, with Ksl, Us = 0 and a non-uniform eps", "[fluid][collocated]") {
  auto sc = box(0.01, 0.01, 0.01);
  sc.faces[3] = geometry::FaceKind::outlet;  // p = 0 on top
  fluid::CollocatedPiso::Params p;
  p.cell_size = 0.001;
  fluid::CollocatedPiso s(sc, uniform_inlet(1.0), p);
  std::fill(s.exchange_coefficient().begin(), s.exchange_coefficient().end(), 2000.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> eps(0.4, 1.0);
  for (double& e : s.void_fraction()) e = eps(rng);  // constant in time: no d eps/dt source
  s.initialize_void_fraction();
  for (int k = 0; k < 10; ++k) s.step(0.01);
  for (Index c = 0; c < s.grid().size(); ++c) {
    REQUIRE(s.cell_velocity(c).norm() == 0.0);
    REQUIRE(s.pressure()[static_cast<std::size_t>(c)] == 0.0);
  }
}

TEST_CASE("collocated: a uniform slip decays at the rate implicit Ksl implies", "[fluid][collocated]") {
  // All six faces are outlets (p = 0, zero-gradient U), so a uniform U has no shear, no net
  // convection and no pressure. With K = Ksl/rho, implicit Euler in every cell:
  //   U^{n+1} = (U^n / dt + K Us) / (1 / dt + K),  so  U^n - Us = (U^0 - Us) / (1 + K dt)^n.
  // K = 0.5 1/s, dt = 0.1 s: after 10 steps the factor is 1.05^-10 = 0.613913254 (exp(-0.5) = 0.6065
  // is the continuous decay).
  auto sc = box(0.06, 0.06, 0.06);
  for (auto& f : sc.faces) f = geometry::FaceKind::outlet;
  fluid::CollocatedPiso::Params p;
  p.cell_size = 0.01;
  p.rho = 1000.0;
  fluid::CollocatedPiso s(sc, uniform_inlet(1.0), p);
  const Vec3 u0(0.01, -0.02, 0.005), us(0.03, 0.01, -0.01);
  s.set_velocity([&](const Vec3&) { return u0; });
  std::fill(s.exchange_coefficient().begin(), s.exchange_coefficient().end(), 500.0);
  s.particle_velocity().colwise() = us;
  for (int k = 0; k < 10; ++k) s.step(0.1);
  const double factor = std::pow(1.05, -10.0);
  REQUIRE_THAT(factor, WithinRel(0.613913254, 1e-9));
  const Vec3 expect = us + factor * (u0 - us);
  for (Index c = 0; c < s.grid().size(); ++c) {
    REQUIRE((s.cell_velocity(c) - expect).norm() < 1e-14);
    REQUIRE(std::abs(s.pressure()[static_cast<std::size_t>(c)]) < 1e-15);
  }
  // the explicit force density adds f/rho dt / (1 + K dt) per step on top
  s.force_density().colwise() = Vec3(0.0, 0.0, 50.0);  // f/rho = 0.05 m/s^2
  const Vec3 before = s.cell_velocity(0);
  s.step(0.1);
  const Vec3 after = (before / 0.1 + 0.5 * us + Vec3(0.0, 0.0, 0.05)) / (1.0 / 0.1 + 0.5);
  CHECK((s.cell_velocity(0) - after).norm() < 1e-14);
}

TEST_CASE("collocated: docs/reference.md 8.3 one-cell example with eps < 1 (models A and B)", "[fluid][collocated]") {
  // alpha = 0.93455, dt = 1e-3, Ksl/rho = 5.9912, U0 = 0.02, Us = 0.01 (docs/reference.md 8.3):
  // U1 = (alpha U0/dt + K Us) / (alpha/dt + K) = 0.0199363005; ten steps of the same recurrence:
  // 0.0193809576 (hand recurrence in python). The box has outlets on all faces, so a uniform U
  // feels neither walls nor pressure, in both models.
  for (auto model : {fluid::ModelType::A, fluid::ModelType::B}) {
    auto sc = box(0.01, 0.01, 0.01);
    for (auto& f : sc.faces) f = geometry::FaceKind::outlet;
    fluid::CollocatedPiso::Params p;
    p.cell_size = 0.01 / 4;
    p.model = model;
    p.void_fraction_rate = fluid::VoidFractionRate::finite_difference;  // eps held fixed, as the example
    fluid::CollocatedPiso s(sc, uniform_inlet(1.0), p);
    for (double& e : s.void_fraction()) e = 0.93455;
    for (double& k : s.exchange_coefficient()) k = 5991.2;  // kg/(m^3 s), rho = 1000
    s.particle_velocity().row(2).setConstant(0.01);
    s.set_velocity([](const Vec3&) { return Vec3(0.0, 0.0, 0.02); });
    s.initialize_void_fraction();
    s.step(1e-3);
    for (Index c = 0; c < s.grid().size(); ++c) REQUIRE_THAT(s.cell_velocity(c).z(), WithinAbs(0.0199363005, 1e-10));
    for (int k = 1; k < 10; ++k) s.step(1e-3);
    for (Index c = 0; c < s.grid().size(); ++c) {
      REQUIRE_THAT(s.cell_velocity(c).z(), WithinAbs(0.0193809576, 1e-10));
      REQUIRE(std::abs(s.cell_velocity(c).x()) + std::abs(s.cell_velocity(c).y()) < 1e-15);
    }
    // the superficial flux is eps U h^2
    CHECK_THAT(s.face_flux()[0], WithinAbs(0.0, 1e-18));  // an x face: no x velocity
  }
}

TEST_CASE("collocated: divergence with d eps/dt below 1e-10 when eps changes every step", "[fluid][collocated]") {
  // duct-cavity at 8 cells per Dh, random eps in [0.6, 1] redrawn every step, so continuity
  // d eps/dt + div(eps U) = 0 carries a large source; models A and B
  for (auto model : {fluid::ModelType::A, fluid::ModelType::B}) {
    fluid::CollocatedPiso::Params p;
    p.cell_size = 0.02 / 8;
    p.nu = 1.0023e-6;
    p.model = model;
    p.max_courant = 1e3;  // the eps changes drive local cell Courant numbers of about 30
    auto in = uniform_inlet(0.0250575);
    in.start = fluid::StartUp::exponential;
    in.ramp_time = 0.5;
    fluid::CollocatedPiso s(geometry::duct_cavity(), in, p);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> eps(0.6, 1.0);
    const double dt = 0.5 * p.cell_size / in.u_mean;
    for (int k = 0; k < 15; ++k) {
      for (double& e : s.void_fraction()) e = eps(rng);
      s.step(dt);
      REQUIRE(s.last_divergence() < 1e-10);
      REQUIRE(s.flux_divergence() < 1e-10);
    }
  }
}

TEST_CASE("collocated model A: a uniform eps < 1 gives the eps = 1 flow", "[fluid][collocated]") {
  // Model A with eps uniform and constant: every term of momentum and continuity carries the same
  // factor eps (the pressure and viscous terms too), so the interstitial U and p are those of
  // eps = 1 up to round-off; the fluxes are eps times larger. Duct-cavity, 8 cells per Dh, 20 steps.
  auto run = [](double eps) {
    fluid::CollocatedPiso::Params p;
    p.cell_size = 0.02 / 8;
    p.nu = 1.0023e-6;
    auto in = uniform_inlet(0.0250575);
    in.start = fluid::StartUp::sudden;
    fluid::CollocatedPiso s(geometry::duct_cavity(), in, p);
    for (double& e : s.void_fraction()) e = eps;
    s.initialize_void_fraction();
    for (int k = 0; k < 20; ++k) s.step(0.11 * p.cell_size / in.u_mean);
    return s;
  };
  const auto a = run(1.0), b = run(0.6);
  double du = 0.0, dp = 0.0, pmax = 0.0;
  for (Index c = 0; c < a.grid().size(); ++c) {
    if (!a.grid().is_fluid(c)) continue;
    du = std::max(du, (a.cell_velocity(c) - b.cell_velocity(c)).norm());
    dp = std::max(dp, std::abs(a.pressure()[static_cast<std::size_t>(c)] - b.pressure()[static_cast<std::size_t>(c)]));
    pmax = std::max(pmax, std::abs(a.pressure()[static_cast<std::size_t>(c)]));
  }
  CHECK(du < 1e-9 * 0.0250575);
  CHECK(dp < 1e-8 * pmax);
  CHECK_THAT(b.inlet_flow(), WithinRel(0.6 * a.inlet_flow(), 1e-12));
}

TEST_CASE("collocated: point queries reproduce linear fields exactly", "[fluid][collocated]") {
  const double h = 0.001, L = 0.012;
  fluid::CollocatedPiso::Params p;
  p.cell_size = h;
  fluid::CollocatedPiso s(box(L, L, L), uniform_inlet(1.0), p);
  Eigen::Matrix3d A;  // U = A x + b
  A << 0.3, -1.2, 0.5, 0.7, 0.1, -0.4, -0.2, 0.9, 0.6;
  const Vec3 b(0.01, -0.02, 0.03), gp(2.0, -3.0, 0.5);
  s.set_velocity([&](const Vec3& x) { return Vec3(A * x + b); });
  s.set_pressure([&](const Vec3& x) { return gp.dot(x) + 1.0; });
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> inner(0.5 * h, L - 0.5 * h), core(1.5 * h, L - 1.5 * h), any(0.0, L);
  const Vec3 curl(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1));
  for (int t = 0; t < 200; ++t) {
    const Vec3 x(inner(rng), inner(rng), inner(rng));
    REQUIRE((s.velocity_at(x) - (A * x + b)).norm() < 1e-13);  // between the cell centres
    const Vec3 y(any(rng), any(rng), any(rng));
    REQUIRE((s.pressure_gradient_at(y) - gp).norm() < 1e-9);  // everywhere, walls included
    const Vec3 z(core(rng), core(rng), core(rng));
    REQUIRE((s.vorticity_at(z) - curl).norm() < 1e-11);
    REQUIRE((s.acceleration_at(z) - A * (A * z + b)).norm() < 1e-12);  // steady: (U.grad) U = A U
    REQUIRE(s.locate(x) == s.grid().index(Index(x.x() / h), Index(x.y() / h), Index(x.z() / h)));
  }
  // a wall: the mirrored ghost makes U vanish on it
  CHECK(s.velocity_at(Vec3(0.0, 0.5 * L, 0.5 * L)).norm() < 1e-14);
}

TEST_CASE("collocated: bad input is refused with a clear message", "[fluid][collocated]") {
  fluid::CollocatedPiso::Params p;
  p.cell_size = 0.003;  // 0.01 / 0.003 is not a whole number
  REQUIRE_THROWS_AS(fluid::CollocatedPiso(box(0.01, 0.01, 0.01), uniform_inlet(1.0), p), InvalidArgument);
  p.cell_size = 0.001;
  p.nu = -1.0;
  REQUIRE_THROWS_WITH(fluid::CollocatedPiso(box(0.01, 0.01, 0.01), uniform_inlet(1.0), p),
                      Catch::Contains("CollocatedPiso::Params: nu = -1"));
  p.nu = 1e-6;
  p.cell_size = 0.02 / 3;
  REQUIRE_THROWS_WITH(fluid::CollocatedPiso(geometry::straight_duct(0.02, 2.0), uniform_inlet(0.02), p),
                      Catch::Contains("cells across the inlet"));
  p.cell_size = 0.02 / 4;
  p.max_courant = 1.0;
  auto in = uniform_inlet(0.02);
  in.start = fluid::StartUp::sudden;
  fluid::CollocatedPiso s(geometry::straight_duct(0.02, 2.0), in, p);
  REQUIRE_THROWS_WITH(s.step(2.0 * p.cell_size / 0.02), Catch::Contains("above max_courant = 1"));
  s.void_fraction()[5] = 1.5;
  REQUIRE_THROWS_WITH(s.step(0.1 * p.cell_size / 0.02), Catch::Contains("void_fraction()[5] = 1.5 out of range (0, 1]"));
  s.void_fraction()[5] = 0.0;
  REQUIRE_THROWS_AS(s.step(0.1 * p.cell_size / 0.02), InvalidArgument);
  // the OpenFOAM-criterion option needs the multigrid solver
  fluid::CollocatedPiso::Params q;
  q.cell_size = 0.02 / 4;
  q.openfoam_final_tol = 1e-7;
  q.pressure_solver = fluid::PressureSolver::mic;
  REQUIRE_THROWS_WITH(fluid::CollocatedPiso(geometry::straight_duct(0.02, 2.0), in, q), Catch::Contains("needs pressure_solver = multigrid"));
  q.pressure_solver = fluid::PressureSolver::multigrid;
  q.openfoam_final_tol = -1.0;
  REQUIRE_THROWS_WITH(fluid::CollocatedPiso(geometry::straight_duct(0.02, 2.0), in, q), Catch::Contains("openfoam_final_tol = -1"));
}

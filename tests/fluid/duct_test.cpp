// SPDX-License-Identifier: MIT
// Square-duct friction: f Re = 56.9083 (docs/reference.md 12) for fully developed laminar flow.
// (1) Inlet-driven straight duct at 12 cells per Dh with the fully developed inlet: f Re within 1 %
//     (the pressure drop between two interior planes; a 4 Dh duct keeps the test short; the 8.5 Dh
//     inlet-to-outlet case of the benchmark is examples/duct_flow).
// (2) Order of the wall closure over 8 / 12 / 16 cells per Dh on the body-force-driven duct (no
//     entrance effect): the quadratic ghost value is second order, the half-cell closure first order
//     in the wall shear; Richardson extrapolation of the three grids recovers 56.908.
#include <cfddem/analysis/friction_factor.hpp>
#include <cfddem/analysis/richardson.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/geometry/duct_cavity.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace cfddem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
double body_force_f_re(int n, fluid::WallClosure wall) {
  const double a = 0.02, nu = 1e-6, G = 1e-4;
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(a, a, 2.0 * a / n)};
  s.faces[4] = s.faces[5] = geometry::FaceKind::outlet;
  fluid::Piso::Params p;
  p.cell_size = a / n;
  p.nu = nu;
  p.wall = wall;
  p.momentum_max_sweeps = 400;
  p.momentum_tol = 1e-12;
  p.max_courant = 1e9;  // implicit steps far past the convective limit (there is no convection)
  fluid::Inlet in;
  in.u_mean = 1.0;
  fluid::Piso f(s, in, p);
  f.force_density().row(2).setConstant(1000.0 * G);
  const double dt = 0.05 * a * a / nu;  // implicit: march to steady state in big steps
  for (int k = 0; k < 30; ++k) f.step(dt);
  const auto w = f.face_velocity(2);
  double sum = 0.0;
  for (Index q = 0; q < n * n; ++q) sum += w[static_cast<std::size_t>(q + n * n)];  // layer k = 1
  const double u = sum / double(n * n);
  return 2.0 * G * a * a / (u * nu);  // f Re = 2 G a^2 / (U nu)
}
}  // namespace

TEST_CASE("straight duct with fully developed inlet: f Re within 1 % at 12 cells per Dh", "[fluid][duct]") {
  const double dh = 0.02, nu = 1.0023e-6, re = 500.0, u = re * nu / dh;
  fluid::Piso::Params p;
  p.cell_size = dh / 12;
  p.nu = nu;
  fluid::Inlet in;
  in.u_mean = u;
  in.start = fluid::StartUp::sudden;
  fluid::Piso s(geometry::straight_duct(dh, 4.0), in, p);
  const auto w_in = s.face_velocity(2);
  std::vector<double> prof(w_in.begin(), w_in.begin() + 144);
  s.set_velocity([&](const Vec3& x) {
    const auto i = static_cast<std::size_t>((x.x() + 0.01) / p.cell_size);
    const auto j = static_cast<std::size_t>(x.y() / p.cell_size);
    return Vec3(0.0, 0.0, prof[i + 12 * j]);
  });
  const double dt = 2.0 * p.cell_size / u;
  double fre_prev = 0.0, fre = 0.0;
  for (int k = 0; k < 60; ++k) {
    s.step(dt);
    fre_prev = fre;
    const double dp = analysis::pressure_drop(s, 2, 1.0 * dh, 3.5 * dh);
    fre = analysis::friction_factor(dp, dh, 2.5 * dh, u) * re;
  }
  INFO("f Re = " << fre);
  CHECK(std::abs(fre - fre_prev) < 1e-4 * fre);  // steady
  CHECK_THAT(fre, WithinRel(analysis::square_duct_f_re, 0.01));
  CHECK_THAT(s.inlet_flow(), WithinRel(u * dh * dh, 1e-12));  // the sampled profile carries the exact flux
  // wall shear balances the pressure gradient in fully developed flow: tau P L = dp A, P = 4 dh
  const double tau = analysis::mean_wall_shear(s, 2, 1.0 * dh, 3.5 * dh);
  CHECK_THAT(tau * 4.0 * dh * 2.5 * dh, WithinRel(analysis::pressure_drop(s, 2, 1.0 * dh, 3.5 * dh) * dh * dh, 0.02));
}

TEST_CASE("wall closure converges at its order over 8 / 12 / 16 cells per Dh", "[fluid][duct]") {
  const double ref = analysis::square_duct_f_re;
  const double q8 = body_force_f_re(8, fluid::WallClosure::quadratic);
  const double q12 = body_force_f_re(12, fluid::WallClosure::quadratic);
  const double q16 = body_force_f_re(16, fluid::WallClosure::quadratic);
  INFO("quadratic: " << q8 << " " << q12 << " " << q16);
  CHECK(std::abs(q12 / ref - 1.0) < 0.01);
  const auto g = analysis::richardson_gci(q8, q12, q16, 1.0 / 8, 1.0 / 12, 1.0 / 16);
  CHECK(g.order > 1.7);
  CHECK(g.order < 2.5);
  CHECK_THAT(g.extrapolated, WithinRel(ref, 2e-3));
  const double h8 = body_force_f_re(8, fluid::WallClosure::half_cell);
  const double h12 = body_force_f_re(12, fluid::WallClosure::half_cell);
  const double h16 = body_force_f_re(16, fluid::WallClosure::half_cell);
  INFO("half cell: " << h8 << " " << h12 << " " << h16);
  // cell-centred half-cell closure on the 2-D problem: -2.6 % at 12 cells (the OpenFOAM anchor's 2-D check)
  CHECK_THAT(h12 / ref - 1.0, WithinAbs(-0.026, 0.004));
  const auto gh = analysis::richardson_gci(h8, h12, h16, 1.0 / 8, 1.0 / 12, 1.0 / 16);
  CHECK_THAT(gh.extrapolated, WithinRel(ref, 5e-3));
}

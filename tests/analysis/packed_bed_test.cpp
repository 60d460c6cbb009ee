// SPDX-License-Identifier: MIT
// Packed-bed correlations and bed measures (analysis/packed_bed.hpp) against hand-worked values.
// The reference bed throughout: 1.4 mm glass (2500 kg/m^3) in water (1000 kg/m^3, mu 1e-3 Pa s),
// g = 9.81 m/s^2.
#include <cfddem/analysis/packed_bed.hpp>
#include <cfddem/models/drag/beetstra.hpp>
#include <cfddem/models/drag/di_felice.hpp>
#include <cfddem/models/drag/gidaspow.hpp>
#include <cfddem/models/drag/koch_hill_ladd.hpp>

#include <catch2/catch.hpp>

#include <random>

using namespace cfddem;
using namespace cfddem::analysis;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
BedMaterials glass_in_water() { return BedMaterials{1.4e-3, 2500.0, 1000.0, 1e-3, 9.81}; }
}  // namespace

TEST_CASE("Archimedes number and Wen & Yu's minimum fluidisation velocity", "[analysis][packed_bed]") {
  const BedMaterials m = glass_in_water();
  // Ar = d^3 rho_f (rho_p - rho_f) g / mu^2 = 2.744e-9 * 1000 * 1500 * 9.81 / 1e-6 = 40377.96
  CHECK_THAT(archimedes_number(m), WithinRel(40377.96, 1e-9));
  // Re_mf = sqrt(33.7^2 + 0.0408 * 40377.96) - 33.7 = sqrt(1135.69 + 1647.42) - 33.7
  //       = sqrt(2783.11) - 33.7 = 52.7552 - 33.7 = 19.0552
  CHECK_THAT(wen_yu_re_mf(40377.96), WithinRel(19.0552, 2e-5));
  // u_mf = Re_mf mu / (rho_f d) = 19.0552e-3 / 1.4 = 0.0136109 m/s
  CHECK_THAT(wen_yu_u_mf(m), WithinRel(0.0136109, 2e-5));
  // small Ar: Re_mf -> 0.0408 Ar / (2 * 33.7) (the cancellation-free form keeps the digits)
  CHECK_THAT(wen_yu_re_mf(1e-6), WithinRel(0.0408e-6 / 67.4, 1e-8));
}

TEST_CASE("Ergun's pressure gradient and its minimum fluidisation velocity", "[analysis][packed_bed]") {
  const BedMaterials m = glass_in_water();
  // eps 0.4, u 5 mm/s: viscous 150 * 1e-3 * 0.36 * 0.005 / (0.064 * 1.96e-6) = 2.7e-4 / 1.2544e-7 = 2152.42 Pa/m
  //                    inertial 1.75 * 1000 * 0.6 * 2.5e-5 / (0.064 * 1.4e-3) = 0.02625 / 8.96e-5 = 292.97 Pa/m
  CHECK_THAT(ergun_pressure_gradient(0.005, 0.4, m), WithinRel(2152.42 + 292.97, 1e-5));
  CHECK(ergun_pressure_gradient(0.0, 0.4, m) == 0.0);
  // u_mf at eps 0.4: a u^2 + b u = c with a = 1.75 * 1000 * 0.6 / (0.064 * 1.4e-3) = 11718.75,
  // b = 150e-3 * 0.36 / (0.064 * 1.96e-6) = 430484.7, c = 0.6 * 1500 * 9.81 = 8829:
  // u = (-b + sqrt(b^2 + 4 a c)) / (2 a) = (-430484.7 + sqrt(1.85317e11 + 4.13859e8)) / 23437.5 = 0.0146594 m/s
  CHECK_THAT(ergun_u_mf(0.4, m), WithinRel(0.0146594, 2e-5));
  CHECK_THAT(ergun_pressure_gradient(ergun_u_mf(0.4, m), 0.4, m), WithinRel(8829.0, 1e-12));
}

TEST_CASE("Terminal velocity and Richardson & Zaki's exponent", "[analysis][packed_bed]") {
  const BedMaterials m = glass_in_water();
  // 18 Re (1 + 0.15 Re^0.687) = 40377.96: at Re = 275.98, Re^0.687 = exp(0.687 ln 275.98) = exp(3.8605) = 47.49,
  // 18 * 275.98 * (1 + 7.124) = 4967.6 * 8.124 = 40357 (within the 4-digit working): Re_t = 275.98
  CHECK_THAT(terminal_reynolds(40377.96), WithinRel(275.98, 2e-4));
  CHECK_THAT(terminal_velocity(m), WithinRel(0.275982 / 1.4, 2e-4));  // u_t = Re_t mu / (rho_f d) = 0.19713 m/s
  // Stokes range: 18 Re (1 + 0.15 Re^0.687) -> 18 Re: Ar = 1.8e-3 gives Re_t just below 1e-4
  CHECK_THAT(terminal_reynolds(1.8e-3), WithinRel(1e-4, 2e-3));
  // Newton range: (3/4) 0.44 Re^2 = Ar, Ar = 3.3e7 gives Re = 1e4
  CHECK_THAT(terminal_reynolds(3.3e7), WithinRel(1e4, 1e-12));

  // The branches of the table (d/D = 0.05):
  CHECK_THAT(richardson_zaki_exponent(0.1, 0.05), WithinRel(4.65 + 19.5 * 0.05, 1e-12));                 // 5.625
  CHECK_THAT(richardson_zaki_exponent(0.5, 0.05), WithinRel((4.35 + 0.875) * std::pow(0.5, -0.03), 1e-12)); // 5.334
  CHECK_THAT(richardson_zaki_exponent(10.0, 0.05), WithinRel((4.45 + 0.9) * std::pow(10.0, -0.1), 1e-12)); // 4.2497
  // Re_t = 275.98: n = 4.45 * 275.98^-0.1 = 4.45 * exp(-0.1 * 5.6203) = 4.45 * 0.57003 = 2.5366
  CHECK_THAT(richardson_zaki_exponent(275.98, 0.05), WithinRel(2.5366, 1e-4));
  CHECK(richardson_zaki_exponent(600.0, 0.05) == 2.39);

  // The law in a 28 mm column: u_i = u_t 10^-(1.4/28) = 0.19713 * 0.89125 = 0.17569 m/s
  const RichardsonZaki rz = richardson_zaki(m, 0.028);
  CHECK_THAT(rz.n, WithinRel(2.5366, 2e-4));
  CHECK_THAT(rz.u_i, WithinRel(0.17569, 3e-4));
  // at eps 0.5: u = 0.17569 * 0.5^2.5366 = 0.17569 * exp(-2.5366 * 0.693147) = 0.17569 * 0.17236 = 0.030282 m/s
  CHECK_THAT(rz.velocity(0.5), WithinRel(0.030282, 5e-4));
  CHECK_THAT(rz.void_fraction(rz.velocity(0.5)), WithinRel(0.5, 1e-12));
  REQUIRE_THROWS_WITH(rz.void_fraction(0.2), Contains("u = 0.2 m/s out of range"));
}

TEST_CASE("What each drag law predicts for a uniform bed", "[analysis][packed_bed]") {
  const BedMaterials m = glass_in_water();
  // Gidaspow's dense branch is Ergun divided by phi per bead: the uniform bed gives Ergun exactly.
  for (double u : {1e-4, 0.003, 0.007})
    for (double eps : {0.36, 0.4, 0.45})
      CHECK_THAT(uniform_bed_pressure_gradient(drag::Gidaspow{}, u, eps, m),
                 WithinRel(ergun_pressure_gradient(u, eps, m), 1e-12));
  // Koch-Hill-Ladd at Re -> 0 and phi >= 0.4: K = 3 pi mu d eps^2 * 10 phi / eps^3, so
  // dp/L = phi K / (V_p eps^2) u = 180 mu phi^2 u / (eps^3 d^2): the Carman-Kozeny 180 against Ergun's 150.
  const double u0 = 1e-7;
  CHECK_THAT(uniform_bed_pressure_gradient(drag::KochHillLadd{}, u0, 0.4, m) / ergun_pressure_gradient(u0, 0.4, m),
             WithinRel(180.0 / 150.0, 1e-6));
  // Beetstra at Re -> 0: F = 10 phi / eps^2 + eps^2 (1 + 1.5 sqrt(phi)), K = 3 pi mu d eps F,
  // dp/L = 18 mu phi F u / (eps d^2); at eps 0.4: F = 37.5 + 0.16 (1 + 1.5 * 0.774597) = 37.845904,
  // dp/L / u = 18e-3 * 0.6 * 37.845904 / (0.4 * 1.96e-6) = 0.40873575 / 7.84e-7 = 521346.6 Pa s/m^2
  CHECK_THAT(uniform_bed_pressure_gradient(drag::Beetstra{}, u0, 0.4, m) / u0, WithinRel(521346.6, 1e-6));
  // Di Felice: K = (1/8) C_D rho pi d^2 eps^(2 - chi) |u_r| with Re = eps d |u_r| / nu = d u / nu;
  // at u = 5 mm/s: Re = 7, C_D = (0.63 + 4.8 / sqrt 7)^2 = (0.63 + 1.814229)^2 = 5.974258,
  // chi = 3.7 - 0.65 exp(-(1.5 - log10 7)^2 / 2) = 3.7 - 0.65 exp(-0.1684) = 3.175459 (as the drag tests),
  // dp/L = phi K u / (V_p eps^2) with |u_r| = u / eps = 0.0125 m/s at eps 0.4:
  // K = 0.125 * 5.974258 * 1000 * pi * 1.96e-6 * 0.4^(2 - 3.175459) * 0.0125 = 5.7485e-5 * 2.93590 ... evaluated:
  const double chi = 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(7.0), 2) / 2.0);
  const double cd = std::pow(0.63 + 4.8 / std::sqrt(7.0), 2);
  const double k = 0.125 * cd * 1000.0 * pi * 1.96e-6 * std::pow(0.4, 2.0 - chi) * 0.0125;
  const double vp = pi * 2.744e-9 / 6.0;
  CHECK_THAT(uniform_bed_pressure_gradient(drag::DiFelice{}, 0.005, 0.4, m),
             WithinRel(0.6 * k * 0.005 / (vp * 0.16), 1e-9));
  REQUIRE_THROWS_WITH(uniform_bed_pressure_gradient(drag::Gidaspow{}, 0.01, 1.0, m), Contains("eps = 1 out of range"));
}

TEST_CASE("Buoyant weight and input checks", "[analysis][packed_bed]") {
  const BedMaterials m = glass_in_water();
  // 1000 beads of V_p = 1.43676e-9 m^3 over 28 x 28 mm: 1.43676e-6 * 1500 * 9.81 / 7.84e-4 = 26.967 Pa
  const double vs = 1000.0 * pi * 2.744e-9 / 6.0;
  CHECK_THAT(buoyant_weight_per_area(vs, 7.84e-4, m), WithinRel(26.967, 1e-4));
  BedMaterials light = m;
  light.rho_p = 900.0;
  REQUIRE_THROWS_WITH(wen_yu_u_mf(light), Contains("rho_p = 900 kg/m^3 out of range"));
  REQUIRE_THROWS_WITH(ergun_pressure_gradient(-1.0, 0.4, m), Contains("u = -1 m/s"));
}

TEST_CASE("Sphere segments, layer void fraction and bed height", "[analysis][packed_bed]") {
  // a whole sphere in a layer: 4/3 pi r^3; half a sphere: 2/3 pi r^3; a cap of height r/2:
  // pi h^2 (3 r - h) / 3 = pi r^3 (1/4)(5/2)/3 = 5 pi r^3 / 24
  const double r = 1.0;
  CHECK_THAT(sphere_slab_volume(0.0, r, -2.0, 2.0), WithinRel(4.0 / 3.0 * pi, 1e-14));
  CHECK_THAT(sphere_slab_volume(0.0, r, 0.0, 5.0), WithinRel(2.0 / 3.0 * pi, 1e-14));
  CHECK_THAT(sphere_slab_volume(0.0, r, 0.5, 5.0), WithinRel(5.0 * pi / 24.0, 1e-14));
  CHECK(sphere_slab_volume(0.0, r, 1.5, 5.0) == 0.0);

  // Simple cubic packing of spheres of diameter a in a column of a x a cells: solid fraction pi/6.
  const double a = 1e-3;
  const int nx = 6, ny = 10, nz = 6;
  Vec3Field x(3, nx * ny * nz);
  ScalarField rad = ScalarField::Constant(nx * ny * nz, 0.5 * a);
  int p = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) x.col(p++) = Vec3((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a);
  const double area = nx * nz * a * a;
  CHECK_THAT(layer_void_fraction(x, rad, 1, 0.0, ny * a, area), WithinRel(1.0 - pi / 6.0, 1e-12));
  CHECK_THAT(layer_void_fraction(x, rad, 1, 2.0 * a, 3.0 * a, area), WithinRel(1.0 - pi / 6.0, 1e-12));
  // a layer through the sphere centres only, |y - c| < a/4: per sphere pi ((a/2)^2 (a/2) - (a/4)^3/3) * ...
  // = 2 pi (r^2 z - z^3/3) at z = a/4, r = a/2: 2 pi a^3 (1/16 - 1/192) = 2 pi a^3 (11/192) = 11 pi a^3 / 96
  // per cell volume a^2 * a/2: solid fraction 11 pi / 48
  CHECK_THAT(layer_void_fraction(x, rad, 1, 4.25 * a, 4.75 * a, area), WithinRel(1.0 - 11.0 * pi / 48.0, 1e-12));
  const std::vector<double> prof = solid_fraction_profile(x, rad, 1, 0.0, ny * a, ny, area);
  for (double v : prof) CHECK_THAT(v, WithinRel(pi / 6.0, 1e-12));
  // height: the profile in bins of a/4 is symmetric about each sphere row and zero above 10 a;
  // the top row's bins above its centre fall through half the median, at 10 a minus a fraction of a bin
  const double h = bed_height(x, rad, 1, 0.0, area, 0.25 * a);
  CHECK(h > 9.7 * a);
  CHECK(h <= 10.0 * a);
  REQUIRE_THROWS_WITH(layer_void_fraction(x, rad, 1, 1.0, 0.0, area), Contains("hi > lo"));
}

TEST_CASE("Wall void-fraction profile of a lattice", "[analysis][packed_bed]") {
  // Simple cubic packing of spheres of diameter a in a box of 6 a: every ring of width a/2 from the
  // walls is a union of quarter cells (cell corner to sphere centre lines), each holding a quarter
  // sphere, so every ring has solid fraction pi/6 exactly; the lattice estimate (spacing a/40,
  // >= 1.6e5 points per ring) agrees to the sampling error, a few 1e-3.
  const double a = 1e-3;
  const int n = 6;
  Vec3Field x(3, n * n * n);
  ScalarField rad = ScalarField::Constant(n * n * n, 0.5 * a);
  int p = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) x.col(p++) = Vec3((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a);
  const WallProfile w = wall_void_fraction_profile(x, rad, 1, Vec3::Zero(), Vec3(n * a, n * a, n * a), a, 5.0 * a,
                                                   0.5 * a, a / 40.0);
  REQUIRE(w.distance.size() == 6);
  for (std::size_t b = 0; b < w.distance.size(); ++b) {
    CHECK_THAT(w.distance[b], WithinRel((b + 0.5) * 0.5 * a, 1e-12));
    CHECK_THAT(w.void_fraction[b], WithinAbs(1.0 - pi / 6.0, 4e-3));
  }
  // One sphere of diameter a touching the wall x = 0, centred 2a from the other walls, in a 4a cube:
  // the ring 0..a/2 from the walls holds the half x < a/2 of it, the ring a/2..a the other half.
  Vec3Field one(3, 1);
  one.col(0) = Vec3(0.5 * a, 2.0 * a, 2.0 * a);
  const ScalarField r1 = ScalarField::Constant(1, 0.5 * a);
  const WallProfile w1 = wall_void_fraction_profile(one, r1, 1, Vec3::Zero(), Vec3(4 * a, 4 * a, 4 * a), 0.0, 4.0 * a,
                                                    0.5 * a, a / 50.0);
  // solid in ring 0: half the sphere, pi a^3 / 12, over the ring volume 4a * (16 - 9) a^2 = 28 a^3
  CHECK_THAT(1.0 - w1.void_fraction[0], WithinRel(pi / 12.0 / 28.0, 1e-2));
  // ring 1 (a/2..a): the other half over 4a * (9 - 4) a^2 = 20 a^3
  CHECK_THAT(1.0 - w1.void_fraction[1], WithinRel(pi / 12.0 / 20.0, 1e-2));
  CHECK(w1.void_fraction[2] == 1.0);
}

TEST_CASE("u_mf from a pressure-drop curve", "[analysis][packed_bed]") {
  // A synthetic defluidisation curve: dp = 2000 u + 50000 u^2 [Pa] below the plateau 40 Pa, 40 above.
  // The branch meets the plateau at 50000 u^2 + 2000 u - 40 = 0: u = (-2000 + sqrt(4e6 + 8e6)) / 1e5
  // = (-2000 + 3464.10162) / 1e5 = 0.0146410162 m/s.
  std::vector<double> u, dp;
  for (int k = 1; k <= 40; ++k) {
    const double v = 0.0008 * k;
    u.push_back(v);
    dp.push_back(std::min(40.0, 2000.0 * v + 50000.0 * v * v));
  }
  CHECK_THAT(u_mf_from_curve(u, dp, 40.0), WithinRel(0.0146410162, 1e-8));
  REQUIRE_THROWS_WITH(u_mf_from_curve({0.01}, {1.0}, 40.0), Contains("fewer than two fixed-bed points"));
}

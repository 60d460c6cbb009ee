// SPDX-License-Identifier: MIT
// Square-duct profile (docs/reference.md 12): mean series 0.0351443, centre 0.0736714, centre/mean 2.096256,
// f Re = 2 / 0.0351443 = 56.9083. The pointwise double series is checked against an independent
// single-series solution of -lap u = 1 on the unit square (separation of variables in x):
//   u(x, y) = x (1 - x) / 2 - sum_{n odd} 4 / (pi^3 n^3) sin(n pi x) cosh(n pi (y - 1/2)) / cosh(n pi / 2),
// which converges like exp(-n pi / 2) away from y = 0, 1. Its section mean, integrated by
// composite Gauss-Legendre quadrature, checks the series mean the profile is scaled by.
#include <cfddem/fluid/inlet_profile.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>

using namespace cfddem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
double single_series(double x, double y) {
  double s = 0.5 * x * (1.0 - x);
  for (int n = 1; n < 400; n += 2) {
    const double a = n * pi * (y - 0.5), b = n * pi * 0.5;
    // cosh(a)/cosh(b) without overflow
    const double ratio = std::exp(std::abs(a) - b) * (1.0 + std::exp(-2.0 * std::abs(a))) / (1.0 + std::exp(-2.0 * b));
    s -= 4.0 / (std::pow(pi, 3) * n * n * n) * std::sin(n * pi * x) * ratio;
  }
  return s;
}
// 5-point Gauss-Legendre on [0, 1] split into m panels
double integrate_square(int m) {
  const std::array<double, 5> xg{-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  const std::array<double, 5> wg{0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
  double s = 0.0;
  const double hp = 1.0 / m;
  for (int i = 0; i < m; ++i)
    for (int a = 0; a < 5; ++a)
      for (int j = 0; j < m; ++j)
        for (int b = 0; b < 5; ++b) {
          const double x = hp * (i + 0.5 + 0.5 * xg[static_cast<std::size_t>(a)]);
          const double y = hp * (j + 0.5 + 0.5 * xg[static_cast<std::size_t>(b)]);
          s += wg[static_cast<std::size_t>(a)] * wg[static_cast<std::size_t>(b)] * 0.25 * hp * hp * single_series(x, y);
        }
  return s;
}
}  // namespace

TEST_CASE("duct series mean and centre value are converged", "[fluid][inlet]") {
  const fluid::DuctProfile prof;
  CHECK_THAT(prof.series_mean(), WithinRel(0.0351443, 2e-6));
  CHECK_THAT(prof.unscaled(0.5, 0.5), WithinRel(0.0736714, 2e-6));
  CHECK_THAT(prof(0.5, 0.5), WithinRel(2.096256, 1e-6));  // centre / mean
  CHECK_THAT(2.0 / prof.series_mean(), WithinRel(56.9083, 2e-6));
}

TEST_CASE("double series agrees with the independent single series pointwise", "[fluid][inlet]") {
  const fluid::DuctProfile prof;
  for (double x : {0.5, 0.25, 0.1, 0.04})
    for (double y : {0.5, 0.3, 0.08}) CHECK_THAT(prof.unscaled(x, y), WithinAbs(single_series(x, y), 2e-8));
  CHECK(prof(0.0, 0.3) == 0.0);
  CHECK(prof(1.2, 0.3) == 0.0);
}

TEST_CASE("scaled profile has section mean 1 to 1e-8", "[fluid][inlet]") {
  const fluid::DuctProfile prof;
  const double mean_single = integrate_square(16);
  CHECK_THAT(mean_single / prof.series_mean(), WithinAbs(1.0, 1e-8));
}

TEST_CASE("duct profile rejects a truncation at zero terms", "[fluid][inlet]") {
  CHECK_THROWS_AS(fluid::DuctProfile(0), InvalidArgument);
}

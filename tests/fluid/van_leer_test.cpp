// SPDX-License-Identifier: MIT
// The van Leer limited face value of the staggered solver's TVD convection: hand values (linear
// data, an extremum, a steep front), boundedness between the two cells (Sweby's TVD region), the
// limiter's symmetry psi(r) / r = psi(1 / r), and the order on smooth data: the error of the face
// value is -h^2 f'' / 8 to leading order (derivation below), second order, where upwind is first.
#include <cfddem/fluid/cartesian/van_leer.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using cfddem::fluid::van_leer_face;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("van Leer face: hand values", "[fluid][tvd]") {
  CHECK(van_leer_face(0.0, 1.0, 2.0) == 1.5);  // linear data: r = 1, psi = 1, the midpoint
  CHECK(van_leer_face(1.0, 2.0, 1.0) == 2.0);  // extremum at the upwind cell: r = -1, psi = 0, upwind
  CHECK(van_leer_face(3.0, 3.0, 5.0) == 3.0);  // flat upwind side: r = 0, psi = 0
  CHECK(van_leer_face(0.0, 1.0, 1.0) == 1.0);  // ud == uc
  // steep front behind: r = (1 - 0) / (1.001 - 1) = 1000, psi = 2000 / 1001, face = 1 + psi / 2 * 0.001
  CHECK_THAT(van_leer_face(0.0, 1.0, 1.001), WithinAbs(1.0 + 0.5 * (2000.0 / 1001.0) * 0.001, 1e-15));
  // r = 3: psi = 6 / 4 = 1.5, face = 0 + 0.75 * 1 (uu = -3, uc = 0, ud = 1)
  CHECK_THAT(van_leer_face(-3.0, 0.0, 1.0), WithinAbs(0.75, 1e-15));
}

TEST_CASE("van Leer face: bounded between the two cells, symmetric limiter", "[fluid][tvd]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 10000; ++k) {
    const double uu = u(rng), uc = u(rng), ud = u(rng);
    const double f = van_leer_face(uu, uc, ud);
    REQUIRE(f >= std::min(uc, ud) - 1e-15);
    REQUIRE(f <= std::max(uc, ud) + 1e-15);
  }
  // psi(r) = 2 (f - uc) / (ud - uc); psi(r) / r = psi(1 / r) (van Leer's limiter is symmetric)
  auto psi = [](double r) { return 2.0 * (van_leer_face(1.0 - r, 1.0, 2.0) - 1.0); };  // uc - uu = r, ud - uc = 1
  for (double r : {0.1, 0.5, 2.0, 7.0}) CHECK_THAT(psi(r) / r, WithinRel(psi(1.0 / r), 1e-12));
}

TEST_CASE("van Leer face: second order on smooth data, with the hand-derived error constant", "[fluid][tvd]") {
  // Cells at x - h, x, x + h carry f = sin, flow towards +x, the face is at x + h/2. With
  // r = 1 - h f''/f' + O(h^2) and psi'(1) = 1/2, psi = 1 - h f'' / (2 f') + O(h^2), so
  // face = f + h f'/2 + h^2 f''/4 - h^2 f''/4 + O(h^3), while f(x + h/2) = f + h f'/2 + h^2 f''/8:
  // the error is -h^2 f''/8 = h^2 sin(x) / 8. Upwind (the value f(x)) errs by h f'/2: first order.
  const double x = 0.3;
  auto err = [&](double h) { return van_leer_face(std::sin(x - h), std::sin(x), std::sin(x + h)) - std::sin(x + 0.5 * h); };
  auto err_up = [&](double h) { return std::sin(x) - std::sin(x + 0.5 * h); };
  const double h = 0.02;
  const double order = std::log2(err(2.0 * h) / err(h));
  const double order_up = std::log2(err_up(2.0 * h) / err_up(h));
  INFO("orders: van Leer " << order << ", upwind " << order_up);
  CHECK_THAT(order, WithinAbs(2.0, 0.1));
  CHECK_THAT(order_up, WithinAbs(1.0, 0.05));
  CHECK_THAT(err(h), WithinRel(h * h * std::sin(x) / 8.0, 0.05));
}

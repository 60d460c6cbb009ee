// SPDX-License-Identifier: MIT
// The particle-flux void-fraction rate (fluid/cartesian/void_fraction_rate.hpp): the face fluxes of
// (1 - eps) U_s worked out by hand on a row of cells, none through a blocked cell or the boundary,
// the sum over the cells 0; and against the finite difference of a void-fraction wave translating
// with the particles, where the two must agree to the discretisation error.
#include <cfddem/fluid/cartesian/void_fraction_rate.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numeric>
#include <vector>

using namespace cfddem;

namespace {
fluid::CellGridView row_view(std::vector<std::uint8_t>& mask, double h) {
  fluid::CellGridView g;
  g.cell_size = h;
  g.counts = {static_cast<Index>(mask.size()), 1, 1};
  g.fluid = mask;
  return g;
}
}  // namespace

TEST_CASE("particle_flux_rate: face fluxes of (1 - eps) U_s on a row of cells") {
  std::vector<std::uint8_t> mask = {1, 1, 1, 0, 1};
  const double h = 0.5;  // face area 0.25 m^2
  const fluid::CellGridView g = row_view(mask, h);
  const std::vector<double> eps = {0.5, 0.8, 1.0, 1.0, 0.6};
  Vec3Field us = Vec3Field::Zero(3, 5);
  us.col(0) = Vec3(1.0, 5.0, 0.0);  // the y and z components cross no face (one cell thick)
  us.col(1) = Vec3(2.0, 0.0, 0.0);
  us.col(4) = Vec3(-3.0, 0.0, 0.0);
  std::vector<double> out;
  fluid::particle_flux_rate(g, eps, us, {}, out);  // no outlets
  // face 0|1: 0.5 (0.5 x 1 + 0.2 x 2) 0.25 = 0.1125 m^3/s out of cell 0 into cell 1;
  // face 1|2: 0.5 (0.2 x 2 + 0) 0.25 = 0.05; faces 2|3 and 3|4 touch the blocked cell 3: none
  REQUIRE(out.size() == 5);
  CHECK(out[0] == Approx(0.1125).epsilon(1e-14));
  CHECK(out[1] == Approx(-0.1125 + 0.05).epsilon(1e-14));
  CHECK(out[2] == Approx(-0.05).epsilon(1e-14));
  CHECK(out[3] == 0.0);
  CHECK(out[4] == 0.0);  // its flux -3 (1 - 0.6) points at the blocked cell
  CHECK(std::abs(std::accumulate(out.begin(), out.end(), 0.0)) < 1e-15);
  // both ends outlets, the cell's own (1 - eps) U_s . n through them: at +x, cell 4's
  // (1 - 0.6) (-3) x 0.25 = -0.3 m^3/s (its solid moves in through the outlet); at -x, cell 0's
  // solid enters through it at 0.5 x 1 x 0.25 = 0.125 m^3/s: 0.1125 - 0.125
  fluid::particle_flux_rate(g, eps, us, {true, true, false, false, false, false}, out);
  CHECK(out[4] == Approx(-0.3).epsilon(1e-14));
  CHECK(out[0] == Approx(0.1125 - 0.125).epsilon(1e-14));
  CHECK(out[1] == Approx(-0.0625).epsilon(1e-14));
}

TEST_CASE("particle_flux_rate agrees with the finite difference of a translating void-fraction wave") {
  // eps(x, t) = 0.7 - 0.2 cos(2 pi (x - c t) / L) on a periodic-free row of 64 cells (L = 1 m), the
  // solid moving at U_s = c: d eps/dt = div((1 - eps) c) exactly. Compare the flux form with
  // (eps(t + dt) - eps(t)) / dt over a short dt away from the two end cells (no flux at the ends).
  const int n = 64;
  const double L = 1.0, h = L / n, c = 0.1, dt = 1e-4;
  const double pi = std::acos(-1.0);
  std::vector<std::uint8_t> mask(n, 1);
  const fluid::CellGridView g = row_view(mask, h);
  auto eps_at = [&](double x, double t) { return 0.7 - 0.2 * std::cos(2.0 * pi * (x - c * t) / L); };
  std::vector<double> eps(n), eps1(n);
  Vec3Field us = Vec3Field::Zero(3, n);
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) * h;
    eps[i] = eps_at(x, 0.0);
    eps1[i] = eps_at(x, dt);
    us(0, i) = c;
  }
  std::vector<double> out;
  fluid::particle_flux_rate(g, eps, us, {}, out);
  double worst = 0.0, scale = 0.0;
  for (int i = 1; i + 1 < n; ++i) {
    const double fd = (eps1[i] - eps[i]) / dt * h * h * h;  // V d eps/dt
    worst = std::max(worst, std::abs(out[i] - fd));
    scale = std::max(scale, std::abs(fd));
  }
  // central face interpolation: second order, error (2 pi h / L)^2 / 6 of the amplitude ~ 1.6e-3
  CHECK(worst / scale < 3e-3);
}

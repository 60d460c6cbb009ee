// SPDX-License-Identifier: MIT
// The staggered solver's convection schemes (fluid/cartesian/convection.hpp): the second-order
// upwind face value (hand values, order and error constant on smooth data), the dispatch of each
// scheme to its face value, and fluid::Piso with Convection::linear_upwind: no convection in
// parallel duct flow (one step equal to upwind's), divergence-free on the duct-cavity start-up, and
// different from upwind there (the option is active).
#include <cfddem/fluid/cartesian/convection.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/geometry/duct_cavity.hpp>

#include <catch2/catch.hpp>

#include "parallel_duct_step.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace cfddem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("linear upwind face: hand values, unbounded at an extremum", "[fluid][convection]") {
  CHECK(fluid::linear_upwind_face(0.0, 1.0) == 1.5);   // linear data 0, 1, (2): the midpoint 1.5
  CHECK(fluid::linear_upwind_face(-3.0, 0.0) == 1.5);  // the line through (-1, -3) and (0, 0) at 1/2
  // extremum at the upwind cell (1, 2, 1): the extrapolation gives 2.5, above both neighbours
  // (van Leer gives the upwind value 2 there): the scheme is not bounded
  CHECK(fluid::linear_upwind_face(1.0, 2.0) == 2.5);
  CHECK(fluid::van_leer_face(1.0, 2.0, 1.0) == 2.0);
}

TEST_CASE("linear upwind face: second order on smooth data, with the hand-derived error constant", "[fluid][convection]") {
  // Cells at x - h and x carry f, the face is at x + h/2. f(x) - f(x - h) = h f' - h^2 f''/2 + O(h^3),
  // so the face value is f + h f'/2 - h^2 f''/4 + O(h^3); f(x + h/2) = f + h f'/2 + h^2 f''/8 + O(h^3):
  // the error is -3 h^2 f''/8, for f = sin: +3 h^2 sin(x)/8.
  const double x = 0.3;
  auto err = [&](double h) { return fluid::linear_upwind_face(std::sin(x - h), std::sin(x)) - std::sin(x + 0.5 * h); };
  const double h = 0.02;
  CHECK_THAT(std::log2(err(2.0 * h) / err(h)), WithinAbs(2.0, 0.05));
  CHECK_THAT(err(h), WithinRel(3.0 * h * h * std::sin(x) / 8.0, 0.03));
}

TEST_CASE("convection schemes: which ones correct the face value, and with what", "[fluid][convection]") {
  using fluid::Convection;
  CHECK_FALSE(fluid::uses_face_correction(Convection::upwind));
  CHECK_FALSE(fluid::uses_face_correction(Convection::collocated_upwind));
  CHECK(fluid::uses_face_correction(Convection::limited_linear));
  CHECK(fluid::uses_face_correction(Convection::linear_upwind));
  for (const auto& [uu, uc, ud] : {std::array{0.1, 0.7, 0.9}, std::array{1.0, 2.0, 1.0}, std::array{-3.0, 0.0, 1.0}}) {
    CHECK(fluid::corrected_face_value(Convection::limited_linear, uu, uc, ud) == fluid::van_leer_face(uu, uc, ud));
    CHECK(fluid::corrected_face_value(Convection::linear_upwind, uu, uc, ud) == fluid::linear_upwind_face(uu, uc));
    CHECK(fluid::corrected_face_value(Convection::upwind, uu, uc, ud) == uc);
  }
}

TEST_CASE("Piso with linear-upwind convection: parallel flow unchanged, the cavity start-up divergence-free and different from upwind",
          "[fluid][convection][piso]") {
  const double dh = 0.02, nu = 1.0023e-6, u = 500.0 * nu / dh;
  fluid::Piso::Params p;
  p.cell_size = dh / 8;
  p.nu = nu;
  fluid::Inlet in;
  in.u_mean = u;
  in.start = fluid::StartUp::sudden;
  // (1) The inlet profile w(x, y) copied onto every w face of a straight duct: along z the two
  // upwind values are equal, so the correction uc + (uc - uu)/2 - uc is 0 on every face, including
  // the first one (far-upwind value: the inlet face) and the outlet; one step equals upwind's.
  CHECK(test::parallel_duct_step_difference(p, in, dh, u, fluid::Convection::upwind, fluid::Convection::linear_upwind) < 1e-12 * u);
  // (2) Duct-cavity sudden start, Re 500, dt = 0.5 dx / U: finite and divergence-free after every
  // step; after 60 steps (t U / Dh = 3.75) the pressure differs from upwind's by more than 1 %.
  std::vector<double> pr;
  for (auto conv : {fluid::Convection::upwind, fluid::Convection::linear_upwind}) {
    p.convection = conv;
    fluid::Piso s(geometry::duct_cavity(), in, p);
    for (int k = 0; k < 60; ++k) {
      s.step(0.5 * p.cell_size / u);
      double m = 0.0;
      for (int d = 0; d < 3; ++d)
        for (double v : s.face_velocity(d)) m = std::max(m, std::abs(v));
      INFO("step " << k);
      REQUIRE(std::isfinite(m));
      REQUIRE(s.last_divergence() < 1e-10);
    }
    pr.push_back(s.pressure()[static_cast<std::size_t>(s.grid().index(4, 6, 0))]);
  }
  CHECK(std::abs(pr[1] / pr[0] - 1.0) > 0.01);
}

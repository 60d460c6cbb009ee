// SPDX-License-Identifier: MIT
// Reference values: docs/reference.md section 11 (the LIGGGHTS anchor spheres:
// r = 0.7 mm, rho = 2500, Y = 6.25086e8 Pa, nu = 0.23; head-on impact at v = 0.26 m/s):
//   Rayleigh time 7.546e-6 s (hand: G = Y / 2.46 = 2.54100e8, sqrt(rho/G) = 3.13667e-3,
//     pi r sqrt(rho/G) = 6.89788e-6, / (0.1631*0.23 + 0.8766 = 0.914113) = 7.54598e-6 s);
//   undamped Hertz contact time 36.318 us, largest overlap 3.208 um;
//   damped contact time (fine RK4 of the law, the anchor's independent script): 37.911 us for
//   e = 0.69 and 64.555 us for e = 0.0501, and the law returns the input e exactly as dt -> 0.
#include <cfddem/core/time_step.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using Catch::Matchers::WithinRel;

namespace {
const double y_glass = 2.0 * (1.0 - 0.23 * 0.23) * 3.3e8;
const Material glass{2500.0, y_glass, 0.23};
const double r = 7e-4;
const double m = 2500.0 * 4.0 / 3.0 * pi * r * r * r;
const double m_eff = 0.5 * m, r_eff = 0.5 * r, y_eff = 3.3e8;
}  // namespace

TEST_CASE("Rayleigh time of the anchor's glass spheres", "[core][time_step]") {
  CHECK_THAT(rayleigh_time(r, glass), WithinRel(7.54598e-6, 1e-5));
  CHECK_THROWS_AS(rayleigh_time(-r, glass), InvalidArgument);
}

TEST_CASE("undamped Hertz contact time and overlap", "[core][time_step]") {
  CHECK_THAT(m_eff, WithinRel(1.79594e-6, 1e-5));
  CHECK_THAT(hertz_contact_time(m_eff, r_eff, y_eff, 0.26), WithinRel(36.318e-6, 2e-4));
  CHECK_THAT(hertz_max_overlap(m_eff, r_eff, y_eff, 0.26), WithinRel(3.208e-6, 3e-4));
  // Scaling t_c ~ v^(-1/5): ten times faster gives 10^(-0.2) = 0.630957 times the duration.
  CHECK_THAT(hertz_contact_time(m_eff, r_eff, y_eff, 2.6) / hertz_contact_time(m_eff, r_eff, y_eff, 0.26),
             WithinRel(0.63095734448, 1e-9));
}

TEST_CASE("two-body integration of the damped Hertz law", "[core][time_step]") {
  SECTION("e = 1 reproduces the analytic undamped contact") {
    const auto c = integrate_hertz_collision(m_eff, r_eff, y_eff, 1.0, 0.26);
    CHECK_THAT(c.duration, WithinRel(hertz_contact_time(m_eff, r_eff, y_eff, 0.26), 1e-5));
    CHECK_THAT(c.restitution, WithinRel(1.0, 1e-6));
    CHECK_THAT(c.max_overlap, WithinRel(hertz_max_overlap(m_eff, r_eff, y_eff, 0.26), 1e-5));
  }
  SECTION("damped contacts last longer and return the input restitution (tensile end allowed)") {
    const auto a = integrate_hertz_collision(m_eff, r_eff, y_eff, 0.69, 0.26);
    CHECK_THAT(a.duration, WithinRel(37.911e-6, 3e-4));
    CHECK_THAT(a.restitution, WithinRel(0.69, 1e-5));
    const auto b = integrate_hertz_collision(m_eff, r_eff, y_eff, 0.0501, 0.26);
    CHECK_THAT(b.duration, WithinRel(64.555e-6, 3e-4));
    CHECK_THAT(b.restitution, WithinRel(0.0501, 1e-4));
  }
  SECTION("clipping the tensile force ends the contact earlier and returns a little more energy") {
    const auto free_end = integrate_hertz_collision(m_eff, r_eff, y_eff, 0.69, 0.26, false);
    const auto clipped = integrate_hertz_collision(m_eff, r_eff, y_eff, 0.69, 0.26, true);
    CHECK(clipped.duration < free_end.duration);
    CHECK(clipped.restitution > free_end.restitution);
  }
  CHECK_THROWS_AS(integrate_hertz_collision(m_eff, r_eff, y_eff, 0.0, 0.26), InvalidArgument);
  CHECK_THROWS_AS(integrate_hertz_collision(m_eff, r_eff, y_eff, 1.2, 0.26), InvalidArgument);
}

TEST_CASE("Courant number and time step", "[core][time_step]") {
  CHECK_THAT(courant_number(0.0622, 4.3e-3, 0.02 / 12), WithinRel(0.0622 * 4.3e-3 * 600.0, 1e-12));
  CHECK_THAT(courant_time_step(2.0, 0.01, 0.5), WithinRel(2.5e-3, 1e-14));
  CHECK(std::isinf(courant_time_step(0.0, 0.01, 0.5)));
  CHECK_THROWS_AS(courant_time_step(1.0, 0.0, 0.5), InvalidArgument);
}

// SPDX-License-Identifier: MIT
// Piso::step and CollocatedPiso::step must not allocate (COMMON performance rule): count global operator new calls around
// steps of a developed duct-cavity flow (the throwing paths, which build messages, are not taken),
// and forbid Eigen's own heap allocations (EIGEN_RUNTIME_NO_MALLOC, with eigen_assert throwing so
// it works in optimised builds too).
#include <stdexcept>
#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x) \
  do {                  \
    if (!(x)) throw std::runtime_error("Eigen assertion: " #x); \
  } while (false)
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/geometry/duct_cavity.hpp>

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "../support/count_new.hpp"

using cfddem_test::g_news;

using namespace cfddem;

namespace {
/// Five steps of @p s after a first one make no heap allocation (operator new nor Eigen), and the
/// flow is under way (the duct's downstream velocity is positive).
template <class Solver>
void check_steps_do_not_allocate(Solver& s, double dt) {
  s.step(dt);  // first step outside the count
  const long before = g_news.load();
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 5; ++k) s.step(dt);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(g_news.load() == before);
  CHECK(s.velocity_at(Vec3(0.0, 0.01, -0.02)).z() > 0.0);
}
}  // namespace

TEST_CASE("a PISO step does not allocate", "[fluid][piso][performance]") {
  for (auto lim : {fluid::GradientLimiter::none, fluid::GradientLimiter::cell_limited}) {
    for (auto conv : {fluid::Convection::limited_linear, fluid::Convection::linear_upwind, fluid::Convection::collocated_upwind}) {
      fluid::Piso::Params p;
      p.cell_size = 0.02 / 8;
      p.nu = 1.0023e-6;
      p.convection = conv;
      p.gradient_limiter = lim;  // the step computes the (limited) query fields too
      fluid::Inlet in;
      in.u_mean = 0.025;
      fluid::Piso s(geometry::duct_cavity(), in, p);
      check_steps_do_not_allocate(s, 2.0 * p.cell_size / in.u_mean);
    }
  }
}

TEST_CASE("a collocated PISO step does not allocate", "[fluid][collocated][performance]") {
  for (auto lim : {fluid::GradientLimiter::none, fluid::GradientLimiter::cell_limited}) {
    fluid::CollocatedPiso::Params p;
    p.cell_size = 0.02 / 8;
    p.nu = 1.0023e-6;
    p.gradient_limiter = lim;  // the limited Gauss grad p of the predictor and correctors
    fluid::Inlet in;
    in.u_mean = 0.025;
    fluid::CollocatedPiso s(geometry::duct_cavity(), in, p);
    check_steps_do_not_allocate(s, 0.5 * p.cell_size / in.u_mean);
  }
}

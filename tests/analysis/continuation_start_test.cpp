// SPDX-License-Identifier: MIT
// ContinuationStart: the switch from dt_start to dt happens at the first sample whose trailing
// window holds the band, computed by hand for v(t) = 1 + exp(-t); no start phase when dt_start = 0;
// bad parameters are refused. The fluid-level check (a CollocatedPiso run with a continuation start
// reaches the fixed point of the target dt) is in tests/fluid/collocated_piso_test.cpp.
#include <cfddem/analysis/continuation_start.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace cfddem;
using analysis::ContinuationStart;

TEST_CASE("continuation start: switches once the value holds its band over the window", "[analysis]") {
  // v(t) = 1 + e^-t, samples every 0.125 s (exact in binary), band 1e-3 over 1 s. On a decreasing
  // v the widest deviation in the window [t - 1, t] is v(t - 1) - v(t) = e^-t (e - 1), so the band
  // holds from e^-t (e - 1) / (1 + e^-t) < 1e-3, i.e. t > ln((e - 1 - 1e-3) / 1e-3) = 7.4484 s.
  // The first sample after that is t = 7.5 s, the 60th start step.
  ContinuationStart s(ContinuationStart::Params{0.01, 0.125, 1e-3, 1.0});
  CHECK(s.in_start());
  CHECK(s.dt() == 0.125);
  double t = 0.0;
  int switched_at = -1;
  for (int k = 1; k <= 100; ++k) {
    const double dt = s.dt();
    t += dt;
    if (s.add(t, 1.0 + std::exp(-t))) {
      switched_at = k;
      break;
    }
  }
  CHECK(switched_at == 60);
  CHECK(t == 7.5);
  CHECK(s.start_steps() == 60);
  CHECK_FALSE(s.in_start());
  CHECK(s.dt() == 0.01);
  CHECK_FALSE(s.add(t + 0.01, 5.0));  // after the switch the schedule stays at dt
  CHECK(s.dt() == 0.01);
  CHECK(s.start_steps() == 60);
}

TEST_CASE("continuation start: dt_start = 0 means the target dt from the first step", "[analysis]") {
  ContinuationStart s(ContinuationStart::Params{0.02, 0.0, 1e-4, 0.0});
  CHECK_FALSE(s.in_start());
  CHECK(s.dt() == 0.02);
  for (int k = 1; k <= 10; ++k) CHECK_FALSE(s.add(0.02 * k, 1.0));
  CHECK(s.start_steps() == 0);
}

TEST_CASE("continuation start: bad parameters are refused with a clear message", "[analysis]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(ContinuationStart(ContinuationStart::Params{0.0, 0.1, 1e-4, 1.0}), Contains("dt"));
  CHECK_THROWS_WITH(ContinuationStart(ContinuationStart::Params{0.01, -0.1, 1e-4, 1.0}), Contains("dt_start"));
  CHECK_THROWS_WITH(ContinuationStart(ContinuationStart::Params{0.01, 0.1, 1e-4, 0.0}), Contains("start_window"));
  CHECK_THROWS_WITH(ContinuationStart(ContinuationStart::Params{0.01, 0.1, 0.0, 1.0}), Contains("start_tol"));
}

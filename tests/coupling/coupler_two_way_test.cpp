// SPDX-License-Identifier: MIT
// Two-way coupled settling with the reference fluid solver (fluid::Piso) in a short column of fixed
// cross-section (18.67 mm square: 4 x 4 cells at d/dx = 0.3, 8 x 8 at 0.6, 12 x 12 at 0.9; open top; released
// near the centre of the middle cell column for every d/dx), timed
// over 0.06 m, against the isolated-particle ODE for the same forces (coupling/isolated_particle.hpp):
// without correction the particle's own momentum source speeds up the fluid at the particle and the
// sphere falls too fast, more so at larger d/dx; the undisturbed-velocity correction removes most of it.
// The errors are printed (WARN) for the report. The column's return flow (displaced water going up,
// (pi/4) (d/W)^2 v = 0.44 % of v) is physics the ODE does not have; it slows the sphere slightly.
#include "coupler_settling.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

using namespace cfddem;
using SN = drag::SchillerNaumann;
using FS = coupling::ForceSet<SN, force::Buoyancy, force::PressureGradient<false>>;

namespace {
constexpr double height = 0.06, width = 0.0186667;

struct TwoWay {
  double fall_time = 0.0;
  double wake = 0.0;  ///< mean fluid velocity along gravity at the particle, before correction, second half [m/s]
};

template <class Correction>
TwoWay two_way(double dpdx) {
  const double h = settling::d / dpdx;
  const int n = static_cast<int>(std::lround(width / h));
  const geometry::Scene s = settling::column(h, n, height);
  fluid::Piso fl(s, fluid::Inlet{}, settling::water(h, 1e-9, 1e-6));
  auto eng = settling::engine(s);
  eng.add_particle(0, 0.5 * settling::d, settling::release(s, h));
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.override_advice = true;  // V_cell / V_p = 2.6 at d/dx = 0.9 (warned, below CFDEMcoupling's 3)
  coupling::Coupler<fluid::Piso, dem::Engine<>, FS, void_fraction::Divided, smoothing::None, coupling::ImplicitCoupling,
                    Correction>
      c(fl, eng, cp, FS(SN{}, force::Buoyancy{}, {}));
  const double y0 = eng.positions()(1, 0);
  std::vector<double> t{0.0}, dist{0.0}, speed{0.0};
  double wake = 0.0;
  int nw = 0;
  auto rec = [&](const auto& cc) {
    t.push_back(cc.time());
    dist.push_back(y0 - cc.dem().positions()(1, 0));
    speed.push_back(-cc.dem().velocities()(1, 0));
    if (dist.back() > 0.5 * height) {
      wake -= cc.interpolated_velocity()(1, 0);
      ++nw;
    }
  };
  auto stop = [&](const auto& cc) { return y0 - cc.dem().positions()(1, 0) > height; };
  coupling::run(c, 100.0, rec, stop);
  return TwoWay{coupling::fall_measures(t, dist, speed, height).fall_time, wake / nw};
}
}  // namespace

TEST_CASE("two-way settling: self-induced error grows with d/dx, the correction removes it",
          "[coupling][coupler][two_way]") {
  const double ode = coupling::settle_isolated(FS(SN{}, force::Buoyancy{}, {}), settling::ode_setup(height)).fall_time;
  const TwoWay u3 = two_way<correction::None>(0.3), u6 = two_way<correction::None>(0.6),
               u9 = two_way<correction::None>(0.9);
  const TwoWay c3 = two_way<correction::RegularisedStokeslet>(0.3), c6 = two_way<correction::RegularisedStokeslet>(0.6),
               c9 = two_way<correction::RegularisedStokeslet>(0.9);
  auto err = [&](const TwoWay& r) { return r.fall_time / ode - 1.0; };
  char msg[400];
  std::snprintf(msg, sizeof msg,
                "fall-time error vs ODE over 0.06 m, d/dx 0.3 / 0.6 / 0.9: uncorrected %+.3f / %+.3f / %+.3f %%, "
                "corrected %+.3f / %+.3f / %+.3f %%; downward fluid velocity at the particle (uncorrected) "
                "%.3g / %.3g / %.3g m/s",
                100 * err(u3), 100 * err(u6), 100 * err(u9), 100 * err(c3), 100 * err(c6), 100 * err(c9), u3.wake,
                u6.wake, u9.wake);
  WARN(msg);
  // The disturbance the particle sees (its own wake) grows with d/dx over the whole sweep, and the
  // sphere falls too fast, more so from 0.3 to 0.6. At 0.9 the fall-time error is reported, not
  // asserted: the self-induced pressure gradient (about 2 % of the submerged weight there, pushing
  // up) takes back part of what the wake gives (docs/coupling.md).
  CHECK(u6.wake > u3.wake);
  CHECK(u9.wake > u6.wake);
  CHECK(err(u6) < err(u3));
  CHECK(err(u3) < 0.0);
  CHECK(err(u6) < -0.005);
  CHECK(err(u9) < -0.005);
  // the correction removes most of the error where it is clear of the return flow...
  CHECK(std::abs(err(c3)) < 0.5 * std::abs(err(u3)));
  CHECK(std::abs(err(c6)) < 0.5 * std::abs(err(u6)));
  CHECK(std::abs(err(c9)) < 0.5 * std::abs(err(u9)));
  // ... and keeps it within 2 % of the ODE up to d/dx = 0.9
  CHECK(std::abs(err(c3)) < 0.02);
  CHECK(std::abs(err(c6)) < 0.02);
  CHECK(std::abs(err(c9)) < 0.02);
}

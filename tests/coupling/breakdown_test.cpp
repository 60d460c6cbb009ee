// SPDX-License-Identifier: MIT
// No silent breakdown in the coupling (docs/stability.md): an own drag law returning NaN or a
// negative beta, a NaN particle position, and NaN force inputs end in a NumericalError naming the
// coupling step, the time, the particle id and the value, before the DEM receives the bad data;
// clamps and extrapolations of the force models are counted per model; a dense bed at the
// void-fraction floor runs without tripping any check.
#include "coupler_settling.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace cfddem;
using Catch::Matchers::Contains;
using SN = drag::SchillerNaumann;

namespace {
/// Stokes drag until the slip exceeds @p u_bad, then NaN (an own law with a bug in a branch).
struct NaNAboveSlip {
  static constexpr std::string_view name = "nan_above_slip";
  double u_bad = 0.05;
  [[nodiscard]] double beta(const drag::DragInput& in) const noexcept {
    return in.u_r.norm() > u_bad ? std::numeric_limits<double>::quiet_NaN() : drag::stokes_beta(in.d, in.rho_f, in.nu);
  }
};
/// A sign error: -3 pi mu d.
struct NegativeStokes {
  static constexpr std::string_view name = "negative_stokes";
  [[nodiscard]] double beta(const drag::DragInput& in) const noexcept { return -drag::stokes_beta(in.d, in.rho_f, in.nu); }
};

fluid::Quiescent quiescent(const geometry::Scene& s, double h) {
  fluid::Quiescent::Params qp;
  qp.cell_size = h;
  qp.nu = settling::nu;
  qp.rho = settling::rho_f;
  qp.gravity = settling::gravity;
  return fluid::Quiescent(s, qp);
}
coupling::CouplerParams params(double dt_fluid = 1e-3) {
  coupling::CouplerParams cp;
  cp.dt_fluid = dt_fluid;
  cp.override_advice = true;
  cp.print_advice = false;
  return cp;
}
}  // namespace

TEST_CASE("a drag law returning NaN is reported with the particle, step and value", "[coupling][breakdown]") {
  const double h = 4.0 * settling::d;
  const geometry::Scene s = settling::column(h, 4, 0.1);
  auto fl = quiescent(s, h);
  auto eng = settling::engine(s);
  eng.add_particle(0, 0.5 * settling::d, settling::release(s, h));
  using FS = coupling::ForceSet<NaNAboveSlip, force::Buoyancy>;
  coupling::Coupler<fluid::Quiescent, dem::Engine<>, FS> c(fl, eng, params(), FS(NaNAboveSlip{}, force::Buoyancy{}));
  c.initialize();
  try {
    for (int k = 0; k < 1000; ++k) c.step();
    FAIL("no NumericalError");
  } catch (const NumericalError& e) {
    CHECK_THAT(e.what(), Contains("Coupler: coupling step") && Contains("particle 0") &&
                             Contains("drag coefficient beta = nan kg/s"));
  }
  // The falling sphere passed 0.05 m/s (Stokes terminal speed 2.1 m/s here: it accelerates at about
  // 5.9 m/s^2, so within some 10 ms), and the DEM never received the NaN.
  CHECK(c.time() < 0.05);
  CHECK(eng.positions().allFinite());
  CHECK(eng.velocities().allFinite());
}

TEST_CASE("a negative drag coefficient is reported at the first coupling", "[coupling][breakdown]") {
  const double h = 4.0 * settling::d;
  const geometry::Scene s = settling::column(h, 4, 0.1);
  auto fl = quiescent(s, h);
  auto eng = settling::engine(s);
  eng.add_particle(0, 0.5 * settling::d, settling::release(s, h));
  using FS = coupling::ForceSet<NegativeStokes>;
  coupling::Coupler<fluid::Quiescent, dem::Engine<>, FS> c(fl, eng, params());
  REQUIRE_THROWS_AS(c.initialize(), NumericalError);
  // 3 pi mu d = 3 pi 1000 1.002e-6 1.4e-3 = 9.424778 x 1.4028e-6 = 1.322108e-5 kg/s
  REQUIRE_THROWS_WITH(c.initialize(), Contains("coupling step 0") && Contains("particle 0") &&
                                          Contains("beta = -1.32211e-05 kg/s"));
}

TEST_CASE("a NaN position is reported, not taken as uncoupled", "[coupling][breakdown]") {
  // The coupler's own check (before the void fraction's stencils and their float-to-integer casts).
  Vec3Field x = Vec3Field::Zero(3, 3);
  x(1, 2) = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::int64_t> ids{4, 7, 9};
  REQUIRE_THROWS_WITH(coupling::check_positions(x, ids, coupling::CheckContext{12, 0.5}),
                      Contains("coupling step 12 (t = 0.5 s)") && Contains("particle 9") &&
                          Contains("non-finite position (0, nan, 0) m"));
  // In a coupled run the DEM's drift scan reports it first, also naming the particle.
  const double h = 4.0 * settling::d;
  const geometry::Scene s = settling::column(h, 4, 0.1);
  auto fl = quiescent(s, h);
  auto eng = settling::engine(s);
  eng.add_particle(0, 0.5 * settling::d, settling::release(s, h));
  using FS = coupling::ForceSet<SN, force::Buoyancy>;
  coupling::Coupler<fluid::Quiescent, dem::Engine<>, FS> c(fl, eng, params(), FS(SN{}, force::Buoyancy{}));
  c.step();
  eng.state().v(0, 0) = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(c.step(), Contains("particle 0 has a non-finite state"));
}

TEST_CASE("ForceSet::compute reports a NaN diameter or void fraction", "[coupling][breakdown]") {
  const coupling::ForceSet<drag::DiFelice> fs;
  ScalarField d = ScalarField::Constant(3, 1e-3), eps = ScalarField::Constant(3, 0.5);
  Vec3Field ur = Vec3Field::Constant(3, 3, 0.01);
  coupling::ParticleInputs in;
  in.d = &d;
  in.eps_f = &eps;
  in.u_r = &ur;
  coupling::ParticleOutputs out;
  REQUIRE_NOTHROW(fs.compute(in, out));
  eps[1] = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(fs.compute(in, out), Contains("particle index 1") && Contains("eps_f = nan"));
  eps[1] = 0.5;
  d[2] = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_AS(fs.compute(in, out), NumericalError);
  REQUIRE_THROWS_WITH(fs.compute(in, out), Contains("particle index 2") && Contains("d = nan m"));
}

TEST_CASE("clamps and extrapolations are counted per model", "[coupling][breakdown][validity]") {
  // Cells of 1.5 mm around a 1.4 mm sphere with the centre void fraction: the sphere's cell has
  // eps_f = 1 - (pi/6) 1.4^3 / 1.5^3 = 1 - 1.43676 / 3.375 = 0.574287, below Di Felice's clamp set to
  // 0.6, so every coupled evaluation is clamped. Magnus' fit ends at Re_p = 140, i.e. a fall speed of
  // 140 nu / d = 0.1002 m/s, which the sphere passes on its way to its terminal speed.
  const double h = 1.5e-3;
  const geometry::Scene s = settling::column(h, 6, 0.1);
  auto fl = quiescent(s, h);
  auto eng = settling::engine(s);
  eng.add_particle(0, 0.5 * settling::d, settling::release(s, h) , Vec3::Zero(), Vec3(0, 0, 50.0));
  using FS = coupling::ForceSet<drag::DiFelice, force::Buoyancy, lift::Magnus>;
  const drag::DiFelice df(drag::DiFelice::Params{drag::DiFeliceExponent::di_felice, 0.6});
  coupling::Coupler<fluid::Quiescent, dem::Engine<>, FS, void_fraction::Centre> c(fl, eng, params(1e-3),
                                                                                   FS(df, force::Buoyancy{}, {}));
  c.initialize();
  long fast = 0;  // coupling steps with Re_p = d |v| / nu >= 140 at the coupling instant
  for (int k = 0; k < 80; ++k) {
    c.step();
    if (settling::d * eng.velocities().col(0).norm() / settling::nu >= 140.0) ++fast;
    CHECK(c.balance().clamped_evaluations == 1);
  }
  const auto& m = c.validity().counts();
  CHECK(m[0].name == "di_felice");
  CHECK(m[0].evaluations == 81);  // initialize + 80 steps, one coupled sphere
  CHECK(m[0].clamped == 81);
  CHECK(m[0].extrapolated == 0);  // eps_f = 0.574 lies inside the fit's [0.4, 1], Re_p < 1e4
  CHECK_FALSE(m[1].stated);        // buoyancy states no range
  REQUIRE(fast > 0);
  CHECK(fast < 80);
  CHECK(m[2].extrapolated == fast);
  CHECK(m[2].clamped == 0);
  CHECK_THAT(c.validity().report(), Contains("di_felice") && Contains("magnus") && Contains("no stated range"));
  WARN("validity report after " << c.steps() << " coupling steps:\n" << c.validity().report());
}

TEST_CASE("a dense bed at the void-fraction floor does not trip the checks", "[coupling][breakdown]") {
  // One 1.4 mm bead per 1.5 mm cell (a simple cubic bed, no overlaps) with the centre void
  // fraction: eps_f = 0.574287 per bead cell (above), below the floor eps_min = 0.6, so every bead's
  // cell sits at the floor. The bed rests on the floor under gravity in still water.
  const double h = 1.5e-3;
  const geometry::Scene s = settling::column(h, 6, 0.02);
  auto fl = quiescent(s, h);
  auto eng = settling::engine(s);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 6; ++k)
        eng.add_particle(0, 0.5 * settling::d, Vec3((i + 0.5) * h, 0.5 * settling::d + j * h, (k + 0.5) * h));
  auto cp = params(1e-3);
  cp.eps_min = 0.6;
  using FS = coupling::ForceSet<drag::DiFelice, force::Buoyancy>;
  coupling::Coupler<fluid::Quiescent, dem::Engine<>, FS, void_fraction::Centre> c(fl, eng, cp, FS(drag::DiFelice{}, force::Buoyancy{}));
  REQUIRE_NOTHROW(c.initialize());
  for (int k = 0; k < 30; ++k) REQUIRE_NOTHROW(c.step());
  CHECK(c.balance().lost_to_floor > 0.0);            // the floor was hit ...
  CHECK(c.balance().clamped_evaluations == 0);      // ... but Di Felice (eps_min 0.1) clamps nothing at 0.6
  CHECK(c.validity().counts()[0].extrapolated == 0);  // eps_f = 0.6 is inside its fit [0.4, 1], Re_p tiny
  CHECK(eng.particle_count() == 144);
  CHECK(eng.positions().allFinite());
}

// SPDX-License-Identifier: MIT
// Beads settling in a box whose six faces are walls, through the Coupler, with both PISO solvers
// (staggered fluid::Piso and collocated fluid::CollocatedPiso). A closed box has no pressure
// boundary, so its pressure is fixed only up to a constant (fluid/cartesian/pressure_level.hpp):
// the solvers project the pressure right-hand side onto the range of the singular matrix and give
// the pressure volume mean zero. Checked every coupling step: the fluid volume is conserved (the
// compatibility defect the projection removes is round-off, the cell divergence is at the solver
// tolerance, the fluid volume sum eps V plus the particle volume is the box volume), the pressure
// is finite with mean zero; at the end, the beads fall at the hand-computed terminal speed.
//
// Terminal speed (Schiller-Naumann drag and buoyancy, the force set used): a 1.4 mm glass sphere
// (rho_p = 2500 kg/m^3) in water (rho_f = 1000 kg/m^3, nu = 1.002e-6 m^2/s), g = 9.81 m/s^2, at rest
// once 3 pi mu d v (1 + 0.15 Re^0.687) = (rho_p - rho_f) g pi d^3 / 6 = 2.1142e-5 N with
// Re = v d / nu. Bisection on v: v_t = 0.19703 m/s, Re = 275.3, 1 + 0.15 Re^0.687 = 8.116; the
// response time m / beta = 3.592e-6 kg / 1.0730e-4 kg/s = 0.0335 s. By t = 0.2 s (6 response times)
// the speed is within 0.1 % of v_t; the test averages the speed over t in [0.2, 0.25] s.
// Tolerance 2 %: the coupled run differs from the isolated sphere by (a) the bead's own momentum
// source in its cell (uncorrected self-induced velocity: the sphere falls faster, -0.4 % in fall time at
// d / dx = 0.3 in an open column, docs/coupling.md "Run time versus error"),
// (b) the return flow the closed box forces, N V_p v / (A h) = 4 * 1.437e-9 / (7.84e-4 * 4.667e-3)
// = 0.16 % of v averaged over the beads' cell layer, (c) the coupling lag (T_c / tau_p = 0.03).
// Measured: +0.46 % (Piso) and +0.80 % (CollocatedPiso) above v_t.
#include "coupler_settling.hpp"

#include <cfddem/fluid/cartesian/collocated_piso.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace cfddem;
using SN = drag::SchillerNaumann;
using FS = coupling::ForceSet<SN, force::Buoyancy>;

namespace {
constexpr double v_terminal = 0.19703;  // hand calculation in the file comment [m/s]
constexpr double h = settling::d / 0.3;  // d / dx = 0.3
constexpr int nx = 6, ny = 18;

geometry::Scene closed_box() {  // six walls (the Scene default)
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(nx * h, ny * h, nx * h)};
  return s;
}
template <class F>
typename F::Params water() {
  typename F::Params p;
  p.cell_size = h;
  p.nu = settling::nu;
  p.rho = settling::rho_f;
  return p;
}

struct Result {
  double speed = 0.0;            ///< mean fall speed of the beads over t in [0.2, 0.25] s [m/s]
  double max_divergence = 0.0;   ///< largest last_divergence() over the steps [-]
  double max_defect = 0.0;       ///< largest pressure_level().last_defect() over the steps [-]
  double max_volume_error = 0.0; ///< |sum eps V + V_particles - V_box| / V_box, largest [-]
  double max_mean_p = 0.0;       ///< largest |mean p| / max |p| over the steps [-]
  bool finite = true;
};

template <class F>
Result settle() {
  const geometry::Scene s = closed_box();
  F fl(s, fluid::Inlet{}, water<F>());
  REQUIRE(fl.pressure_level().closed_regions() == 1);
  auto eng = settling::engine(s);
  for (const double x : {1.5 * h, 4.5 * h})  // four beads, each in its own cell column
    for (const double z : {1.5 * h, 4.5 * h}) eng.add_particle(0, 0.5 * settling::d, Vec3(x + 0.1 * h, ny * h - 0.01, z - 0.1 * h));
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.print_advice = false;
  coupling::Coupler<F, dem::Engine<>, FS> c(fl, eng, cp, FS(SN{}, force::Buoyancy{}));
  c.initialize();
  const double v_box = s.domain.volume();
  Result r;
  double sum_v = 0.0;
  int nv = 0;
  while (c.time() < 0.25 - 1e-9) {
    c.step();
    r.max_divergence = std::max(r.max_divergence, fl.last_divergence());
    r.max_defect = std::max(r.max_defect, fl.pressure_level().last_defect());
    const fluid::CellGridView cv = fl.cells();
    double fluid_volume = 0.0;
    for (std::size_t q = 0; q < cv.volume.size(); ++q) fluid_volume += fl.void_fraction()[q] * cv.volume[q];
    r.max_volume_error = std::max(r.max_volume_error, std::abs(fluid_volume + c.balance().particle_volume - v_box) / v_box);
    double mean = 0.0, pmax = 0.0;
    for (const double p : fl.pressure()) {
      r.finite = r.finite && std::isfinite(p);
      mean += p;
      pmax = std::max(pmax, std::abs(p));
    }
    mean /= static_cast<double>(fl.pressure().size());
    r.max_mean_p = std::max(r.max_mean_p, pmax > 0.0 ? std::abs(mean) / pmax : 0.0);
    if (c.time() > 0.2 - 1e-9) {
      for (Index p = 0; p < eng.particle_count(); ++p) sum_v -= eng.velocities()(1, p);
      nv += static_cast<int>(eng.particle_count());
    }
  }
  r.speed = sum_v / nv;
  return r;
}

template <class F>
void check(const char* name) {
  const Result r = settle<F>();
  char msg[300];
  std::snprintf(msg, sizeof msg,
                "%s closed box: fall speed %.5f m/s (%+.3f %% vs %.5f), max divergence %.2g, max defect %.2g, "
                "max volume error %.2g, max |mean p| / max |p| %.2g",
                name, r.speed, 100.0 * (r.speed / v_terminal - 1.0), v_terminal, r.max_divergence, r.max_defect,
                r.max_volume_error, r.max_mean_p);
  WARN(msg);
  CHECK(r.finite);
  CHECK(r.max_mean_p < 1e-12);
  // the particle volume is conserved by the void fraction (Divided), so what the projection removes
  // is round-off of the cancelling face fluxes (measured 2.5e-12 staggered, 1.1e-13 collocated); a
  // first fluid step that saw eps jump from 1 to the beads' value would give about 1
  CHECK(r.max_defect < 1e-10);
  CHECK(r.max_volume_error < 1e-13);
  CHECK(r.max_divergence < 1e-9);     // the solvers' criterion is pressure_tol = 2e-11 of U h^2
  CHECK(std::abs(r.speed / v_terminal - 1.0) < 0.02);
}
}  // namespace

TEST_CASE("closed box with settling beads, staggered PISO", "[coupling][closed_box]") { check<fluid::Piso>("Piso"); }

TEST_CASE("closed box with settling beads, collocated PISO", "[coupling][closed_box]") {
  check<fluid::CollocatedPiso>("CollocatedPiso");
}

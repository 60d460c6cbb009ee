// SPDX-License-Identifier: MIT
// Parts of the coupler: transfers (consistent reproduces constants, conservative preserves totals),
// the regularised-impulse kernel of the correction (centre value, divergence free, steady Stokeslet
// limit) and its self-induced pressure gradient, the advice table, and the observers (CSV and VTK series written, null observer skipped).
//
// Hand references:
// - centre of a projected Gaussian impulse: u = (2/3) J / (rho (2 pi)^(3/2) sigma^3); J = 1e-6 N s,
//   rho = 1000, sigma = 1e-3 m: (2/3) 1e-9 / (15.7496 e-9) = 0.0423291 m/s.
// - steady regularised Stokeslet at its centre (Balachandar et al. 2019, Stokes limit):
//   sqrt(2/pi) F / (6 pi mu sigma); F = 1e-6 N, mu = 1e-3 Pa s, sigma = 1e-3 m: 0.0423291 m/s
//   (the same number: the time integral of the diffusing blob, by hand 1/(3 sqrt 2 pi^1.5) F/(mu sigma)).
#include "coupler_settling.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

using namespace cfddem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("transfers: consistent and conservative with the void-fraction stencils", "[coupling][transfer]") {
  void_fraction::StructuredCells g;
  g.h = Vec3::Constant(1e-3);
  g.n = {5, 5, 5};
  Vec3Field x(3, 4);
  x << 1.2e-3, 2.5e-3, 3.99e-3, 2.0e-3, 2.2e-3, 1.01e-3, 3.3e-3, 2.0e-3, 2.7e-3, 4.5e-3, 1.5e-3, 2.0e-3;
  ScalarField r = ScalarField::Constant(4, 0.3e-3);
  void_fraction::CellWeights w;
  w.build(void_fraction::Divided{}, g, x, r);
  Vec3Field cell = Vec3Field::Zero(3, g.size());
  for (Index c = 0; c < g.size(); ++c) cell.col(c) = Vec3(0.1, -0.2, 0.3);
  Vec3Field at_p;
  coupling::interpolate_to_particles(w, cell, at_p);
  for (Index p = 0; p < 4; ++p) CHECK((at_p.col(p) - Vec3(0.1, -0.2, 0.3)).norm() < 1e-15);
  Vec3Field q(3, 4), per_cell;
  q << 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12;
  coupling::spread_to_cells(w, q, per_cell);
  CHECK((per_cell.rowwise().sum() - q.rowwise().sum()).norm() < 1e-12);
}

TEST_CASE("regularised impulse kernel", "[coupling][correction]") {
  const Vec3 J(0.0, 0.0, 1e-6);
  const double sigma = 1e-3, rho = 1000.0;
  CHECK_THAT(correction::regularised_impulse_velocity(J, Vec3::Zero(), sigma, rho)[2], WithinRel(0.0423291, 1e-5));
  // continuous across the small-r switch
  CHECK_THAT(correction::regularised_impulse_velocity(J, Vec3(0.0, 0.0, 1.01e-3 * std::sqrt(2.0) * sigma), sigma, rho)[2],
             WithinRel(0.0423291, 1e-4));
  // divergence free (central differences at a few points)
  const double e = 1e-6;
  for (const Vec3& s : {Vec3(0.5e-3, 0.2e-3, 0.8e-3), Vec3(-1.5e-3, 0.7e-3, -0.3e-3), Vec3(0.1e-3, 2.5e-3, 1.0e-3)}) {
    double div = 0.0;
    for (int a = 0; a < 3; ++a) {
      Vec3 dp = s, dm = s;
      dp[a] += e;
      dm[a] -= e;
      div += (correction::regularised_impulse_velocity(J, dp, sigma, rho)[a] -
              correction::regularised_impulse_velocity(J, dm, sigma, rho)[a]) / (2.0 * e);
    }
    CHECK(std::abs(div) < 1e-6 * 0.0423291 / sigma);
  }
  // far field: the potential dipole J (3 rhat rhat - I) / (4 pi rho r^3); on the axis 2 J / (4 pi rho r^3)
  const double rr = 10.0 * sigma;
  CHECK_THAT(correction::regularised_impulse_velocity(J, Vec3(0.0, 0.0, rr), sigma, rho)[2],
             WithinRel(2.0 * 1e-6 / (4.0 * pi * rho * rr * rr * rr), 1e-6));
  // a resting particle with a steady force F = J: the sum of the diffusing blobs tends to the steady
  // regularised Stokeslet sqrt(2/pi) F / (6 pi mu sigma0). Truncated at `memory` T the missing tail is
  // int_T^inf (2 nu tau)^(-3/2) d tau * nu sigma0 = sigma0 / (sqrt(2) sqrt(nu T)) relative (hand).
  // sigma0 = 1 mm, nu = 1e-6, T = 200 s: 5.0 %; dt = 0.2 s against sigma0^2 / nu = 1 s (midpoint ages).
  correction::RegularisedStokeslet::Params p;
  p.sigma_over_h = 1.0;
  p.memory = 200.0;
  p.displacement = false;
  correction::RegularisedStokeslet c(p);
  const double dt = 0.2, nu = 1e-6, h = 1e-3;
  double t = 0.0;
  Vec3 u = Vec3::Zero();
  for (int k = 0; k < 1001; ++k) {
    c.begin(correction::Context{rho, nu, h, dt, t}, 1);
    u = c.self_velocity(0, correction::ParticleState{Vec3::Zero(), 0.0, 1.0});
    c.record(0, J * dt);
    t += dt;
  }
  const double F = 1e-6, steady = std::sqrt(2.0 / pi) * F / (6.0 * pi * rho * nu * h);
  const double tail = h / (std::sqrt(2.0) * std::sqrt(nu * 200.0));
  CHECK_THAT(steady, WithinRel(0.0423291, 1e-5));
  CHECK_THAT(u[2], WithinRel(steady * (1.0 - tail), 0.02));
}

TEST_CASE("self-induced pressure gradient of the regularised force", "[coupling][correction]") {
  // Independent reference: the pressure of a Gaussian force blob F g(r) solves lap p = div(F g), so
  // p = F . grad psi with lap psi = g, i.e. p(x) = (F . x) / (4 pi r^3) [erf(a r) - (2 a r / sqrt(pi))
  // exp(-a^2 r^2)], a = 1 / (sqrt(2) sigma). Its gradient at the centre by central differences must
  // equal what the correction subtracts, g(0) F / 3 for the force of the last step.
  const double h = 2e-3, sigma = 0.76 * h, dt = 1e-3, rho = 1000.0;
  const Vec3 F(0.2e-5, -2.1e-5, 0.7e-5);  // force the particle gave the fluid [N]
  auto pressure = [&](const Vec3& x) {
    const double r = x.norm(), a = 1.0 / (std::sqrt(2.0) * sigma);
    return F.dot(x) / (4.0 * pi * r * r * r) * (std::erf(a * r) - 2.0 * a * r / std::sqrt(pi) * std::exp(-a * a * r * r));
  };
  Vec3 fd;
  const double e = 1e-2 * sigma;
  for (int k = 0; k < 3; ++k) {
    Vec3 d = Vec3::Zero();
    d[k] = e;
    fd[k] = (pressure(d) - pressure(-d)) / (2.0 * e);
  }
  correction::RegularisedStokeslet c;  // pressure_sigma_over_h = 0.76 by default
  c.begin(correction::Context{rho, 1e-6, h, dt, 0.0}, 1);
  CHECK(c.self_pressure_gradient(0).norm() == 0.0);  // nothing recorded yet
  c.record(0, F * dt);
  c.begin(correction::Context{rho, 1e-6, h, dt, dt}, 1);
  const Vec3 gp = c.self_pressure_gradient(0);
  CHECK((gp - fd).norm() < 1e-3 * fd.norm());
  // by hand: g(0) / 3 = 1 / (3 (2 pi)^1.5 sigma^3) = 1 / (3 * 15.7496 * 3.5118e-9 m^3) = 6.0266e6 m^-3
  CHECK_THAT(gp[1], WithinRel(-2.1e-5 * 6.0266e6, 1e-4));
  correction::RegularisedStokeslet::Params off;
  off.pressure_gradient = false;
  correction::RegularisedStokeslet c_off(off);
  c_off.begin(correction::Context{rho, 1e-6, h, dt, 0.0}, 1);
  c_off.record(0, F * dt);
  CHECK(c_off.self_pressure_gradient(0).norm() == 0.0);
}

TEST_CASE("observers write their series; the null observer is skipped", "[coupling][observer]") {
  STATIC_REQUIRE(coupling::is_noop_observer_v<coupling::NullObserver>);
  STATIC_REQUIRE_FALSE(coupling::is_noop_observer_v<coupling::CsvTimeSeries>);
  const auto dir = std::filesystem::temp_directory_path() / "cfddem_coupler_observer_test";
  std::filesystem::create_directories(dir);
  const double h = 4.0 * settling::d;
  const geometry::Scene s = settling::column(h, 4, 0.02);
  fluid::Piso::Params pp;
  pp.cell_size = h;
  fluid::Piso fl(s, fluid::Inlet{}, pp);
  auto eng = settling::engine(s);
  eng.add_particle(0, 0.5 * settling::d, settling::release(s, h));
  using FS = coupling::ForceSet<drag::SchillerNaumann, force::Buoyancy, force::PressureGradient<false>>;
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.override_advice = true;
  coupling::Coupler<fluid::Piso, dem::Engine<>, FS> c(fl, eng, cp, FS(drag::SchillerNaumann{}, force::Buoyancy{}, {}));
  {
    coupling::Observers obs(coupling::CsvTimeSeries((dir / "series.csv").string()),
                            coupling::VtkSeries(dir.string(), "t", 5));
    const auto r = coupling::run(c, 0.01, obs);
    CHECK(r.steps == 10);
  }
  std::ifstream csv(dir / "series.csv");
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  CHECK(lines == 1 + 11);  // header + initialisation + 10 steps
  CHECK(std::filesystem::exists(dir / "t_particles.pvd"));
  CHECK(std::filesystem::exists(dir / "t_particles_1.vtp"));
  CHECK(std::filesystem::exists(dir / "t_fluid.pvd"));
  CHECK(std::filesystem::exists(dir / "t_fluid_2.vtr"));
  // ParaView opens the series with the coupling arrays (when pvpython is installed)
  if (std::system("command -v pvpython > /dev/null 2>&1") == 0) {
    const std::string cmd = "pvpython " CFDDEM_SOURCE_DIR "/tests/io/check_paraview.py '" + dir.string() +
                            "' --point id,radius,force_drag,force_total --cell p,U,U_s > /dev/null";
    CHECK(std::system(cmd.c_str()) == 0);
  } else {
    WARN("pvpython not found: the observer's series were not opened in ParaView");
  }
  std::filesystem::remove_all(dir);
}

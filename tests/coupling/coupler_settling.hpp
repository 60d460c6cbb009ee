// SPDX-License-Identifier: MIT
// Shared set-up of the coupler tests: one 1.4 mm glass sphere settling in water
// (scenes/settling-sphere.md) in a column with an open top, with short fall heights.
#pragma once

#include <cfddem/coupling.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/fluid/quiescent.hpp>
#include <cfddem/models.hpp>

#include <cmath>
#include <vector>

namespace settling {
using namespace cfddem;

inline constexpr double d = 1.4e-3, rho_p = 2500.0, rho_f = 1000.0, nu = 1.002e-6, g = 9.81;
/// Every part (engine, fluid::Quiescent, force::Buoyancy, the ODE) keeps its default gravity, the
/// library's one cfddem::default_gravity() = (0, -g, 0); this is it, for reading directions.
inline const Vec3 gravity = default_gravity();
static_assert(g == standard_gravity);

/// Column of n_cross x n_cross cells of edge h and height >= height + 0.02 m, open top.
inline geometry::Scene column(double h, int n_cross, double height) {
  geometry::Scene s;
  const int ny = static_cast<int>(std::ceil((height + 0.02) / h));
  s.domain = geometry::Box{Vec3::Zero(), Vec3(n_cross * h, ny * h, n_cross * h)};
  s.faces[3] = geometry::FaceKind::outlet;
  return s;
}

/// fluid::Piso parameters for water in the column: cells of edge h, the given solver tolerances.
inline fluid::Piso::Params water(double h, double pressure_tol, double momentum_tol) {
  fluid::Piso::Params pp;
  pp.cell_size = h;
  pp.nu = nu;
  pp.rho = rho_f;
  pp.pressure_tol = pressure_tol;
  pp.momentum_tol = momentum_tol;
  return pp;
}

/// A soft glass sphere engine (Young's modulus 5 MPa: no contacts happen before the sphere has fallen
/// the timed height, and the soft material lets dt = 1e-5 s pass the Rayleigh check).
inline dem::Engine<> engine(const geometry::Scene& s, double dt_dem = 1e-5, double skin = 0.35e-3) {
  dem::EngineParams ep;
  ep.dt = dt_dem;
  ep.skin = skin;
  return dem::Engine<>(s, dem::MaterialTable({Material{rho_p, 5e6, 0.25}}), ep);
}

/// Release point: 0.01 m below the top, near the centre of the middle cell column (0.13 h and
/// 0.21 h off its centre), at the same place relative to the grid for every cell size: the
/// disturbance a particle sees depends on where it sits in its cell (about 5x smaller at
/// d/dx = 0.9 when it straddles a face, because its force is then spread over four cell columns).
inline Vec3 release(const geometry::Scene& s, double h) {
  const Vec3 hi = s.domain.hi;
  auto centre = [&](int a, double off) { return (static_cast<double>(std::lround(hi[a] / h) / 2) + 0.5 + off) * h; };
  return Vec3(centre(0, 0.13), hi[1] - 0.01, centre(2, 0.21));
}

/// The benchmarks' bed: a 14 x 5 x 14 simple cubic block of 980 beads, 1.5 mm apart, resting on the
/// floor of an 8 x 8-cell column of 2.8 mm cells (d/dx = 0.5).
template <class E>
void add_cubic_bed(E& e) {
  for (int i = 0; i < 14; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 14; ++k)
        e.add_particle(0, 0.5 * d, Vec3(0.9e-3 + 1.5e-3 * i, 0.5 * d + 1.5e-3 * j, 0.9e-3 + 1.5e-3 * k));
}
/// The coupler parameters the benchmarks on that bed use: coupling step 1 ms, the advice not printed.
inline coupling::CouplerParams bench_coupler_params() {
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.override_advice = true;
  cp.print_advice = false;
  return cp;
}

/// Runs @p c until the sphere (index 0) has fallen @p height; returns its fall measures.
template <class C>
coupling::FallMeasures fall(C& c, double height) {
  const double y0 = c.dem().positions()(1, 0);
  std::vector<double> t{0.0}, dist{0.0}, speed{0.0};
  auto rec = [&](const auto& cc) {
    t.push_back(cc.time());
    dist.push_back(y0 - cc.dem().positions()(1, 0));
    speed.push_back(-cc.dem().velocities()(1, 0));
  };
  auto stop = [&](const auto& cc) { return y0 - cc.dem().positions()(1, 0) > height; };
  c.initialize();
  coupling::run(c, 100.0, rec, stop);
  return coupling::fall_measures(t, dist, speed, height);
}

inline coupling::SettlingSetup ode_setup(double height) {
  coupling::SettlingSetup s;
  s.d = d;
  s.rho_p = rho_p;
  s.rho_f = rho_f;
  s.nu = nu;
  s.fall_height = height;
  return s;
}

}  // namespace settling

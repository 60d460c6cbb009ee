// SPDX-License-Identifier: MIT
// dem::Liggghts on all ranks of MPI_COMM_WORLD (ctest runs it under mpirun -np 2) against a serial
// instance on rank 0: a lattice of touching spheres drifting across the ranks' boundary under an
// implicit drag while it falls onto the floor. Also runs (trivially) on one rank.
#define CATCH_CONFIG_RUNNER
#include <cfddem/dem/liggghts.hpp>

#include <catch2/catch.hpp>

#include <mpi.h>

#include <cmath>

using namespace cfddem;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double r_p = 0.7e-3;

/// A 24 x 3 x 2 lattice of spheres 1.5 mm apart (0.1 mm gaps), the lowest 0.3 mm above the floor:
/// the columns land on the floor and on each other within 20 ms. The box is 4 cm long in x, so
/// LIGGGHTS splits it along x.
template <class E>
void fill(E& e) {
  Vec3Field x(3, 24 * 2 * 3);
  Index k = 0;
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 3; ++j)
      for (int l = 0; l < 2; ++l) x.col(k++) = Vec3(0.002 + 0.0015 * i, 0.001 + 0.0015 * j, 0.002 + 0.0015 * l);
  e.add_particles(0, ScalarField::Constant(x.cols(), r_p), x);
}

/// Fluid drag towards u_f = (0.05, 0, 0) m/s with relaxation time tau = m / beta = 20 ms, handed over
/// every 100 steps as the coupler does, and a uniform added mass X = 0.2 (the fix redefinition runs
/// on every rank: LIGGGHTS' note about it crashed rank 1 before its screen was set).
template <class E>
void couple(E& e) {
  const Index n = e.particle_count();
  e.added_mass_coefficient().setConstant(n, 0.2);
  for (Index i = 0; i < n; ++i) {
    e.coupling_beta()[i] = e.masses()[i] / 0.02;
    e.coupling_fluid_velocity().col(i) = Vec3(0.05, 0.0, 0.0);
  }
}

}  // namespace

TEST_CASE("dem::Liggghts: 1 and N ranks give the same bed", "[liggghts][mpi]") {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(0.04, 0.01, 0.005)};
  s.faces[1] = geometry::FaceKind::outlet;  // +x: the drifting beads leave
  dem::Interaction in{0.5, 0.4, 0.0, 0.0};
  const dem::MaterialTable mt({Material{2500.0, 5e7, 0.25}}, in);
  dem::EngineParams p;
  p.dt = 5e-6;
  p.skin = r_p;
  p.expected_impact_speed = 0.3;
  dem::Liggghts<> par(s, mt, p, MPI_COMM_WORLD);
  if (!par.is_root()) {
    par.serve();
    return;
  }
  dem::Liggghts<> ser(s, mt, p);
  fill(par);
  fill(ser);
  for (int k = 0; k < 40; ++k) {  // 4000 steps, 20 ms
    couple(par);
    couple(ser);
    par.step(100);
    ser.step(100);
  }
  // every rank holds some of the bed (LIGGGHTS splits the box along x)
  for (int r = 0; r < par.ranks(); ++r) CHECK(par.particles_per_rank()[static_cast<std::size_t>(r)] > 0);
  REQUIRE(par.particle_count() == ser.particle_count());
  REQUIRE(par.particle_count() > 0);
  CHECK(par.deleted_count() == ser.deleted_count());
  for (Index i = 0; i < par.particle_count(); ++i) CHECK(par.ids()[static_cast<std::size_t>(i)] == ser.ids()[static_cast<std::size_t>(i)]);
  // Across ranks the force sums could run in another order (ghost atoms): round-off only, amplified
  // by the contacts over 4000 steps; 1e-10 m is 1.4e-7 of a radius. (Measured on 2 ranks: 0, bitwise.)
  const double dx = (par.positions() - ser.positions()).cwiseAbs().maxCoeff();
  const double dv = (par.velocities() - ser.velocities()).cwiseAbs().maxCoeff();
  INFO("ranks " << par.ranks() << ", max |dx| " << dx << " m, max |dv| " << dv << " m/s");
  CHECK(dx < 1e-10);
  CHECK(dv < 1e-7);
  // and the beds moved: falling (gravity) and drifting (drag towards +x)
  CHECK(par.velocities().row(0).mean() > 0.01);
  WARN("ranks " << par.ranks() << ": " << par.particle_count() << " beads, max |dx| " << dx << " m, max |dv| " << dv
                << " m/s against the serial instance");
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  Catch::Session session;
  if (rank != 0) session.configData().reporterName = "compact";  // one full report, from rank 0
  int rc = session.applyCommandLine(argc, argv);
  if (rc == 0) rc = session.run();
  int worst = rc;
  MPI_Allreduce(&rc, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return worst;
}

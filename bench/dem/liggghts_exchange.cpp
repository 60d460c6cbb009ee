// SPDX-License-Identifier: MIT
// liggghts_exchange: what keeping the fluid on one rank costs dem::Liggghts. For N beads in a loose
// lattice falling under gravity and a drag hook (beta, u_f set every interval, as the coupler does),
// the wall time per DEM step spent in LIGGGHTS' run and in the gather / scatter to rank 0, for
// intervals of 1 and 10 DEM steps. Run on 1 rank, or under mpirun -np 2 (docs/liggghts.md).
//   liggghts_exchange [N ...]   (default 1000 7000 28000)
#include <cfddem/dem/liggghts.hpp>

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace cfddem;

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  std::vector<long> sizes;
  for (int a = 1; a < argc; ++a) sizes.push_back(std::atol(argv[a]));
  if (sizes.empty()) sizes = {1000, 7000, 28000};
  const double r = 0.7e-3, pitch = 1.6e-3;
  for (const long n : sizes) {
    const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n))));
    geometry::Scene s;
    s.domain = geometry::Box{Vec3::Zero(), Vec3::Constant(side * pitch + 2 * r)};
    dem::EngineParams p;
    p.dt = 4.3e-6;
    p.skin = r;
    p.expected_impact_speed = 0.5;
    const dem::MaterialTable mt({Material{2500.0, 2.0 * (1.0 - 0.23 * 0.23) * 3.3e8, 0.23}});
    for (const int interval : {1, 10}) {
      dem::Liggghts<> lg(s, mt, p, MPI_COMM_WORLD);
      if (!lg.is_root()) {
        lg.serve();
        continue;
      }
      Vec3Field x(3, n);
      for (long k = 0; k < n; ++k)
        x.col(k) = Vec3(r + pitch * (0.5 + k % side), r + pitch * (0.5 + (k / side) % side),
                        r + pitch * (0.5 + k / (side * side)));
      lg.add_particles(0, ScalarField::Constant(n, r), x);
      const int steps = 200;
      for (int k = 0; k < steps / interval; ++k) {
        for (Index i = 0; i < lg.particle_count(); ++i) {
          lg.coupling_beta()[i] = lg.masses()[i] / 0.02;
          lg.coupling_fluid_velocity().col(i) = Vec3(0.01, 0.0, 0.0);
        }
        lg.step(interval);
      }
      std::printf("ranks %d  N %6ld  interval %2d  run %.3g s/step  exchange %.3g s/step  exchange/run %.3f\n",
                  lg.ranks(), n, interval, lg.run_seconds() / steps, lg.exchange_seconds() / steps,
                  lg.exchange_seconds() / lg.run_seconds());
    }
  }
  MPI_Finalize();
  return 0;
}

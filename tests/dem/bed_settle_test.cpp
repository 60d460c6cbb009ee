// SPDX-License-Identifier: MIT
// A settled bed: 1,000 glass spheres (d = 1.4 mm) inserted at random (seeded, non-overlapping) into a
// 14 mm x 14 mm column and poured under gravity with dem::Engine (Hertz-Mindlin, e 0.5, mu 0.4, no
// rolling resistance) until they rest. Checks: kinetic energy below a stated threshold, no particle
// lost or outside the domain, overlaps small, and the packing fraction of the bulk (two diameters away
// from the walls, the floor and the free surface) in the random-packing range 0.55 .. 0.64.
//
// Softer spheres than glass (E* = 3.3e7 Pa) so that dt = 1e-5 s (0.41 of the Rayleigh time
// pi r sqrt(rho/G) / (0.1631 nu + 0.8766) = 2.4e-5 s) keeps the run short; the packing of frictional
// spheres does not depend on the stiffness while overlaps stay small (checked below).
#include <cfddem/dem/engine.hpp>
#include <cfddem/dem/insert/random_insertion.hpp>
#include <cfddem/dem/neighbor/cell_list.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace cfddem;
using namespace cfddem::dem;

namespace {

// Solid fraction of the box b sampled on a regular grid of m^3 points (cell-list lookup).
double solid_fraction(const ParticleSet& ps, const geometry::Box& b, int m) {
  const double r_max = ps.radius.maxCoeff();
  CellList cl;
  cl.build(ps.x, CellGrid::covering(ps.x, 2.0 * r_max));
  const CellGrid& g = cl.grid();
  Index inside = 0;
  for (int a = 0; a < m; ++a)
    for (int c = 0; c < m; ++c)
      for (int e = 0; e < m; ++e) {
        const Vec3 f((a + 0.5) / m, (c + 0.5) / m, (e + 0.5) / m);
        const Vec3 p = b.lo + f.cwiseProduct(b.hi - b.lo);
        const Index cx = g.coord(p, 0), cy = g.coord(p, 1), cz = g.coord(p, 2);
        bool hit = false;
        for (Index z = std::max<Index>(0, cz - 1); !hit && z <= std::min(g.dims[2] - 1, cz + 1); ++z)
          for (Index y = std::max<Index>(0, cy - 1); !hit && y <= std::min(g.dims[1] - 1, cy + 1); ++y)
            for (Index x = std::max<Index>(0, cx - 1); !hit && x <= std::min(g.dims[0] - 1, cx + 1); ++x) {
              const Index cell = g.linear(x, y, z);
              for (Index s = cl.start()[static_cast<std::size_t>(cell)]; s < cl.start()[static_cast<std::size_t>(cell) + 1]; ++s) {
                const Index i = cl.order()[static_cast<std::size_t>(s)];
                if ((ps.x.col(i) - p).squaredNorm() < ps.radius[i] * ps.radius[i]) {
                  hit = true;
                  break;
                }
              }
            }
        inside += hit ? 1 : 0;
      }
  return static_cast<double>(inside) / (static_cast<double>(m) * m * m);
}

}  // namespace

TEST_CASE("1000 spheres poured into a box come to rest in a random packing", "[dem][bed]") {
#ifdef _OPENMP
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
#endif
  const double r = 0.7e-3, d = 2.0 * r, side = 0.014;
  geometry::Scene scene;
  scene.domain = geometry::Box{Vec3(0, 0, 0), Vec3(side, 0.06, side)};
  const double y_eff = 3.3e7;
  const Material glass{2500.0, youngs_modulus_for_self_effective(y_eff, 0.23), 0.23};
  const Material wall{2500.0, youngs_modulus_for_self_effective(y_eff, 0.23), 0.23};
  MaterialTable mats({glass, wall}, Interaction{0.5, 0.4, 0.0, 0.0});
  EngineParams ep;
  ep.dt = 1e-5;
  ep.skin = 0.5 * r;
  ep.expected_impact_speed = 1.0;  // a 4 cm fall: 0.89 m/s
  ep.max_dt_fraction = 0.5;
  ep.wall_type = 1;
  Engine<contact::HertzMindlin, rolling::None> engine(scene, mats, ep);

  Inserter ins(scene);
  InsertParams ip;
  ip.region = geometry::Box{Vec3(0, 0, 0), Vec3(side, 0.04, side)};  // 0.18 solid fraction: one round
  ip.count = 1000;
  ip.radius = r;
  ip.type = 0;
  ip.seed = 2024;
  ip.clearance = 0.01 * r;
  REQUIRE(ins.insert(engine, ip) == 1000);

  // Pour: at least 0.15 s (the fall from 4 cm takes 0.09 s), then until KE < 1e-9 J, at most 0.6 s.
  // 1e-9 J over 1000 spheres of 3.59e-6 kg is a mean speed of 0.75 mm/s; the potential energy
  // released is about 1000 * m g * 14 mm = 5e-4 J, so the bed keeps less than 2e-6 of it as motion.
  const double ke_rest = 1e-9;
  while (engine.time() < 0.6) {
    engine.step(1000);
    if (engine.time() > 0.15 && engine.kinetic_energy() < ke_rest) break;
  }
  const ParticleSet& ps = engine.particles();
  INFO("settled after " << engine.time() << " s, KE " << engine.kinetic_energy() << " J");
  CHECK(engine.kinetic_energy() < ke_rest);
  CHECK(ps.size() == 1000);  // none lost
  CHECK(engine.deleted_count() == 0);
  double max_overlap = 0.0;
  for (Index i = 0; i < ps.size(); ++i) {
    REQUIRE(scene.domain.contains(ps.x.col(i)));  // none outside the domain
    for (int k = 0; k < 3; ++k) {
      max_overlap = std::max(max_overlap, scene.domain.lo[k] + r - ps.x(k, i));
      max_overlap = std::max(max_overlap, ps.x(k, i) + r - scene.domain.hi[k]);
    }
  }
  for (Index i = 0; i < ps.size(); ++i)
    for (Index j = i + 1; j < ps.size(); ++j)
      max_overlap = std::max(max_overlap, ps.radius[i] + ps.radius[j] - (ps.x.col(i) - ps.x.col(j)).norm());
  // Static load at the bottom of a ~12 mm column: Hertz overlap (3 F / (4 E* sqrt(R*)))^(2/3) with
  // F ~ 10 m g = 3.5e-4 N and R* = r (floor) gives 0.45 micrometre; allow 1 % of d = 14 micrometres
  // (measured: 1.8 micrometres, force chains carry more than the mean).
  CHECK(max_overlap < 0.01 * d);

  // Bulk packing fraction: bed height from the 90th percentile of the centre heights; sample the box
  // two diameters inside the walls, above the floor and below that height.
  std::vector<double> ys;
  for (Index i = 0; i < ps.size(); ++i) ys.push_back(ps.x(1, i));
  std::sort(ys.begin(), ys.end());
  const double h90 = ys[static_cast<std::size_t>(0.9 * static_cast<double>(ys.size()))];
  const geometry::Box bulk{Vec3(2 * d, 2 * d, 2 * d), Vec3(side - 2 * d, h90 - 2 * d, side - 2 * d)};
  REQUIRE(bulk.hi.y() - bulk.lo.y() > 2 * d);
  const double phi = solid_fraction(ps, bulk, 40);
  INFO("bulk solid fraction " << phi << " in y " << bulk.lo.y() << " .. " << bulk.hi.y() << " m");
  // Measured (g++ 12 Release, 1 thread, seed 2024): phi = 0.606 (KE 9.1e-10 J after 0.24 s) with the
  // engine of 077a8f9 and 0.591 (KE 9.8e-10 J after 0.20 s) with the engine of 20:18 UTC; the pour is
  // chaotic, so any change in the force arithmetic changes the packing within this range. 3-4 s run.
  CHECK(phi > 0.55);
  CHECK(phi < 0.64);
#ifdef _OPENMP
  omp_set_num_threads(saved);
#endif
}

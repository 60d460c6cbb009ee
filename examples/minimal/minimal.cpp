// SPDX-License-Identifier: MIT
// The README's minimal example: pour 300 glass beads into a small box and let them settle.
#include <cfddem/dem.hpp>

#include <cstdio>

int main() {
  using namespace cfddem;
  const double r = 0.7e-3;  // bead radius [m]
  // The scene gives the effective pair modulus E* = 3.3e8 Pa; derive the bead's own modulus.
  const Material glass{2500.0, youngs_modulus_for_self_effective(3.3e8, 0.23), 0.23};
  const Material acrylic{1190.0, youngs_modulus_for_effective(3e6, 0.37, glass), 0.37};
  dem::MaterialTable materials({glass, acrylic}, dem::Interaction{.restitution = 0.69, .friction = 0.4,
                                                                  .rolling_friction = 0.7});

  geometry::Scene box;  // a closed 10 x 30 x 10 mm box; every face is a wall
  box.domain = geometry::Box{Vec3(0, 0, 0), Vec3(0.01, 0.03, 0.01)};

  dem::EngineParams params;
  params.dt = 4.3e-6;                  // [s]
  params.skin = 0.5 * r;               // Verlet skin [m]
  params.expected_impact_speed = 0.5;  // [m/s], for the collision-time limit
  params.wall_type = 1;                // the walls are acrylic
  dem::Engine<dem::contact::HertzMindlin, dem::rolling::Cdt> engine(box, materials, params);

  dem::Inserter inserter(box);
  inserter.insert(engine, {.region = geometry::Box{Vec3(0, 0.01, 0), Vec3(0.01, 0.03, 0.01)},
                           .count = 300, .radius = r, .type = 0, .seed = 42});
  const auto limits = engine.limits();
  std::printf("dt = %.3g s = %.2f of the %s limit\n", params.dt, params.dt / limits.smallest,
              limits.smallest_name.c_str());

  for (int k = 0; k < 10; ++k) {  // 0.3 s of settling
    engine.step(7000);
    std::printf("t = %.3f s  kinetic energy %.3e J\n", engine.time(), engine.kinetic_energy());
  }
  const auto contacts = engine.contact_counts();
  std::printf("%lld particles, %.2f contacts per particle\n", static_cast<long long>(engine.particle_count()),
              (2.0 * contacts.particle_pairs + contacts.wall) / engine.particle_count());
  return engine.particle_count() == 300 ? 0 : 1;
}

// SPDX-License-Identifier: MIT
// Links the installed cfddem::liggghts: a sphere falls freely for 10 ms through dem::Liggghts.
// Reference: y = y0 - g t^2 / 2 (velocity Verlet is exact for a constant acceleration):
// 0.05 - 0.5 * 9.81 * 0.01^2 = 0.0495095 m.
#include <cfddem/dem/liggghts.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace cfddem;
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(0.02, 0.06, 0.02)};
  const dem::MaterialTable mt({Material{2500.0, 1e8, 0.25}}, dem::Interaction{0.5, 0.4, 0.0, 0.0});
  dem::EngineParams p;
  p.dt = 4e-6;
  p.skin = 7e-4;
  p.gravity = Vec3(0.0, -9.81, 0.0);
  dem::Liggghts<> lg(s, mt, p);
  lg.add_particle(0, 7e-4, Vec3(0.01, 0.05, 0.01));
  lg.step(2500);
  const double y = lg.positions()(1, 0), want = 0.05 - 0.5 * 9.81 * 0.01 * 0.01;
  std::printf("liggghts_consumer: y = %.12f m after 10 ms (free fall: %.12f m)\n", y, want);
  return std::abs(y - want) < 1e-12 ? 0 : 1;
}

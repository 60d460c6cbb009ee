// SPDX-License-Identifier: MIT
// The README's minimal example: time-step limits of the duct-cavity glass beads.
#include <cfddem/core.hpp>

#include <cstdio>

int main() {
  using namespace cfddem;
  const double r = 0.7e-3;  // bead radius [m]
  // The scene gives the effective pair modulus E* = 3.3e8 Pa; derive the bead's own modulus.
  const Material glass{2500.0, youngs_modulus_for_self_effective(3.3e8, 0.23), 0.23};
  const double m = glass.density * 4.0 / 3.0 * pi * r * r * r;
  const double m_eff = effective_mass(m, m), r_eff = effective_radius(r, r);
  const double y_eff = effective_youngs_modulus(glass, glass);
  const auto hit = integrate_hertz_collision(m_eff, r_eff, y_eff, 0.69, 0.26);
  std::printf("Rayleigh time      %.4g s\n", rayleigh_time(r, glass));
  std::printf("Hertz contact time %.4g s\n", hertz_contact_time(m_eff, r_eff, y_eff, 0.26));
  std::printf("damped contact     %.4g s, restitution %.4f\n", hit.duration, hit.restitution);
  return hit.restitution > 0.68 && hit.restitution < 0.70 ? 0 : 1;
}

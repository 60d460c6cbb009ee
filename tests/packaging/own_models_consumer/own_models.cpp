// SPDX-License-Identifier: MIT
// A user's first coupled program, outside the cfddem tree: its own drag law and its own fluid (a
// uniform upward flow) plugged into cfddem's ForceSet and Coupler, 200 glass beads settling in water
// in a small closed box, with cfddem's DEM engine and force::Buoyancy. Every part keeps its default
// gravity, cfddem::default_gravity() = (0, -9.81, 0) m/s^2, so the coupler's gravity check passes.
//
// Hand value (Stokes drag, the user's law): a bead of d = 80 um, rho_p = 2500 kg/m^3 in water
// (rho_f = 1000 kg/m^3, nu = 1e-6 m^2/s, mu = 1e-3 Pa s) reaches the slip speed where drag balances
// weight minus buoyancy,
//   3 pi mu d v_t = (rho_p - rho_f) g pi d^3 / 6   =>   v_t = (rho_p - rho_f) g d^2 / (18 mu)
//   v_t = 1500 * 9.81 * (80e-6)^2 / (18 * 1e-3) = 1500 * 9.81 * 6.4e-9 / 0.018 = 5.232e-3 m/s,
// relative to the fluid; with the fluid rising at U = 2e-3 m/s the beads move at U - v_t =
// -3.232e-3 m/s (down). Re_p = v_t d / nu = 0.42 (Stokes' law is the user's choice here). The
// relaxation time is tau = m / beta = rho_p d^2 / (18 mu) = 2500 * 6.4e-9 / 0.018 = 0.889 ms, so
// after 10 ms = 11.3 tau the transient has decayed to exp(-11.3) = 1.3e-5 of v_t. The beads start
// 0.6 mm apart (7.5 d) and move together, so no contacts happen. Checked: every bead within 1e-4 of
// the hand value (the transient left is 1.3e-5), no sideways drift, momentum balance to round-off.
#include <cfddem/coupling.hpp>
#include <cfddem/dem.hpp>
#include <cfddem/fluid/concepts.hpp>
#include <cfddem/fluid/grid.hpp>
#include <cfddem/models/force/buoyancy.hpp>

#include <cmath>
#include <cstdio>
#include <span>
#include <string_view>
#include <vector>

namespace user {

/// The user's drag law: Stokes drag, beta = 3 pi rho_f nu d [kg/s].
struct MyStokes {
  static constexpr std::string_view name = "my_stokes";
  [[nodiscard]] double beta(const cfddem::drag::DragInput& in) const noexcept {
    return 3.0 * cfddem::pi * in.rho_f * in.nu * in.d;
  }
};

/// The user's fluid: a uniform velocity everywhere, unaffected by the particles (one-way), with only
/// the core FluidSolver requirements (no pressure-gradient, vorticity or acceleration queries: the
/// force set reads none). Its pressure is dynamic: it carries no gravity.
class UniformFlow {
 public:
  static constexpr std::string_view name = "uniform_flow";
  static constexpr bool pressure_includes_hydrostatic = false;
  UniformFlow(const cfddem::geometry::Scene& scene, double cell_size, const cfddem::Vec3& u, double rho, double nu)
      : grid_(scene, cfddem::fluid::Grid::Params{cell_size}), u_(u), rho_(rho), nu_(nu),
        eps_(static_cast<std::size_t>(grid_.size()), 1.0), ksl_(static_cast<std::size_t>(grid_.size()), 0.0),
        us_(cfddem::Vec3Field::Zero(3, grid_.size())), f_(cfddem::Vec3Field::Zero(3, grid_.size())) {}
  [[nodiscard]] cfddem::fluid::CellGridView cells() const { return grid_.view(); }
  [[nodiscard]] cfddem::Vec3 velocity_at(const cfddem::Vec3&) const { return u_; }
  [[nodiscard]] double density() const { return rho_; }
  [[nodiscard]] double viscosity() const { return nu_; }
  std::span<double> void_fraction() { return eps_; }
  std::span<double> exchange_coefficient() { return ksl_; }
  cfddem::Vec3Field& particle_velocity() { return us_; }
  cfddem::Vec3Field& force_density() { return f_; }
  void step(double dt) { t_ += dt; }
  [[nodiscard]] double max_dt() const { return INFINITY; }
  [[nodiscard]] double time() const { return t_; }

 private:
  cfddem::fluid::Grid grid_;
  cfddem::Vec3 u_;
  double rho_, nu_;
  std::vector<double> eps_, ksl_;
  cfddem::Vec3Field us_, f_;
  double t_ = 0.0;
};
static_assert(cfddem::fluid::FluidSolver<UniformFlow>);

}  // namespace user

int main() {
  using namespace cfddem;
  constexpr double d = 80e-6, rho_p = 2500.0, rho_f = 1000.0, nu = 1e-6, u_up = 2e-3;
  geometry::Scene box;  // closed 4 x 8 x 4 mm box
  box.domain = geometry::Box{Vec3::Zero(), Vec3(4e-3, 8e-3, 4e-3)};

  user::UniformFlow fluid(box, 1e-3, Vec3(0.0, u_up, 0.0), rho_f, nu);
  // A soft glass (Young's modulus 5 MPa) lets the DEM step be 2 us; no contacts happen anyway.
  dem::EngineParams ep;
  ep.dt = 2e-6;
  ep.skin = 0.5 * d;
  ep.expected_impact_speed = 0.01;
  dem::Engine<> engine(box, dem::MaterialTable({Material{rho_p, 5e6, 0.25}}), ep);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 5; ++k) engine.add_particle(0, 0.5 * d, Vec3(0.8e-3 + 0.6e-3 * i, 3.0e-3 + 0.6e-3 * j, 0.8e-3 + 0.6e-3 * k));

  using Forces = coupling::ForceSet<user::MyStokes, force::Buoyancy>;
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-4;  // 50 DEM steps, tau / 8.9
  cp.print_advice = false;
  coupling::Coupler<user::UniformFlow, dem::Engine<>, Forces> sim(fluid, engine, cp);
  sim.initialize();
  while (sim.time() < 10e-3 - 1e-12) sim.step();

  const double v_t = (rho_p - rho_f) * standard_gravity * d * d / (18.0 * rho_f * nu);  // 5.232e-3 m/s
  const double expected = u_up - v_t;                                                    // -3.232e-3 m/s
  const Vec3Field& v = engine.velocities();
  double worst = 0.0, drift = 0.0;
  for (Index p = 0; p < v.cols(); ++p) {
    worst = std::max(worst, std::abs(v(1, p) / expected - 1.0));
    drift = std::max({drift, std::abs(v(0, p)), std::abs(v(2, p))});
  }
  std::printf("%lld beads, t = %.4f s: v_y = %.6e m/s (hand %.6e), worst relative error %.2e, sideways %.1e m/s; "
              "momentum balance error %.1e\n",
              static_cast<long long>(engine.particle_count()), sim.time(), v(1, 0), expected, worst, drift,
              sim.balance().momentum_error());
  const bool ok = engine.particle_count() == 200 && worst < 1e-4 && drift < 1e-9 && sim.balance().momentum_error() < 1e-10;
  return ok ? 0 : 1;
}

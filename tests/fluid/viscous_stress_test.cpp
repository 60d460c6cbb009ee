// SPDX-License-Identifier: MIT
// The viscous-stress query (fluid::ViscousStressQuery): (1/rho) div tau = nu lap U at a point, for
// force::Viscous (CFDEMcoupling viscForce, docs/reference.md 4.2), and the force it gives through the coupler.
//
// Hand reference (docs/reference.md 4.2 example): U_x = 100 y^2 gives lap U_x = 200 1/(m s); with
// mu = rho nu = 1e-3 Pa s, div tau = (0.2, 0, 0) N/m^3, and on a 1 mm sphere
// F = V_p div tau = (pi/6) 1e-9 m^3 * 0.2 N/m^3 = 1.047198e-10 N along x.
#include <cfddem/coupling/coupler.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/fluid/prescribed.hpp>
#include <cfddem/fluid/quiescent.hpp>
#include <cfddem/models.hpp>

#include <catch2/catch.hpp>

using namespace cfddem;
using Catch::Matchers::WithinRel;

namespace {
struct Parabola {  // U = (100 y^2, 0, 0), no pressure gradient
  Vec3 velocity(const Vec3& x, double) const { return Vec3(100.0 * x.y() * x.y(), 0.0, 0.0); }
  Vec3 pressure_gradient(const Vec3&, double) const { return Vec3::Zero(); }
};
geometry::Scene closed_box(double l) {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3::Constant(l)};
  return s;
}
}  // namespace

TEST_CASE("viscous-stress query: nu lap U of a parabolic field", "[fluid][viscous_stress]") {
  const double nu = 1e-6;
  // Piso: the 7-point Laplacian of the cell-centred U is exact for a quadratic field away from the
  // walls (the wall ghosts mirror U, so the first cell sees the half-cell closure instead).
  fluid::Piso::Params pp;
  pp.cell_size = 1e-3;
  pp.nu = nu;
  fluid::Piso piso(closed_box(0.01), fluid::Inlet{}, pp);
  piso.set_velocity([](const Vec3& x) { return Parabola{}.velocity(x, 0.0); });
  const Vec3 inner(0.0047, 0.0052, 0.0061);  // between centres that are >= 2 cells from every wall
  CHECK_THAT(piso.viscous_stress_divergence_at(inner).x(), WithinRel(nu * 200.0, 1e-9));
  CHECK(std::abs(piso.viscous_stress_divergence_at(inner).y()) < 1e-15);
  // a linear field has none
  piso.set_velocity([](const Vec3& x) { return Vec3(3.0 * x.y() + 1.0, -2.0 * x.z(), x.x()); });
  CHECK(piso.viscous_stress_divergence_at(inner).norm() < 1e-12);

  // CollocatedPiso: the same stencil on its cell-centred U
  fluid::CollocatedPiso::Params cq;
  cq.cell_size = 1e-3;
  cq.nu = nu;
  fluid::CollocatedPiso col(closed_box(0.01), fluid::Inlet{}, cq);
  col.set_velocity([](const Vec3& x) { return Parabola{}.velocity(x, 0.0); });
  CHECK_THAT(col.viscous_stress_divergence_at(inner).x(), WithinRel(nu * 200.0, 1e-9));
  col.set_velocity([](const Vec3& x) { return Vec3(3.0 * x.y() + 1.0, -2.0 * x.z(), x.x()); });
  CHECK(col.viscous_stress_divergence_at(inner).norm() < 1e-12);

  fluid::Prescribed<Parabola> pres(closed_box(0.01), Parabola{}, fluid::Prescribed<Parabola>::Params{1e-3, nu});
  CHECK_THAT(pres.viscous_stress_divergence_at(Vec3(0.001, 0.003, 0.007)).x(), WithinRel(nu * 200.0, 1e-6));

  fluid::Quiescent q(closed_box(0.01), fluid::Quiescent::Params{1e-3});
  CHECK(q.viscous_stress_divergence_at(inner).norm() == 0.0);
}

TEST_CASE("force::Viscous through the coupler: docs/reference.md 4.2 example", "[fluid][viscous_stress][coupling]") {
  const double l = 0.01;
  fluid::Prescribed<Parabola>::Params fp{1e-3, 1e-6};
  fp.rho = 1000.0;
  fluid::Prescribed<Parabola> fl(closed_box(l), Parabola{}, fp);
  dem::EngineParams ep;
  ep.dt = 1e-5;
  ep.gravity = Vec3::Zero();
  ep.skin = 1e-4;
  dem::Engine<> eng(closed_box(l), dem::MaterialTable({Material{2500.0, 5e6, 0.25}}), ep);
  eng.add_particle(0, 0.5e-3, Vec3(0.005, 0.004, 0.005));
  using FS = coupling::ForceSet<force::Viscous>;
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-4;
  cp.override_advice = true;
  cp.print_advice = false;
  coupling::Coupler<fluid::Prescribed<Parabola>, dem::Engine<>, FS> c(fl, eng, cp, FS(force::Viscous{}));
  c.initialize();
  CHECK_THAT(c.explicit_force()(0, 0), WithinRel(1.047198e-10, 1e-5));
  CHECK(std::abs(c.explicit_force()(1, 0)) < 1e-20);
  // the fluid's own stress: not handed back to the fluid as a source
  CHECK(c.force_density().norm() == 0.0);
}

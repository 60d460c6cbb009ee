// SPDX-License-Identifier: MIT
// The derived query fields (fluid::DerivedQueries, fluid/cartesian/velocity_derivatives.hpp): both
// Cartesian solvers keep only the fields asked for, a field switched off reads NaN (never stale), one
// switched on again is valid at once, the flow itself does not depend on the selection, and the coupler
// asks for exactly what its force models read.
//
// Hand values: for the divergence-free linear field U = (3y + 1, -2z, x), grad U = [[0, 3, 0], [0, 0, -2],
// [1, 0, 0]] (rows U_i, columns x_j), so curl U = (dUz/dy - dUy/dz, dUx/dz - dUz/dx, dUy/dx - dUx/dy)
// = (0 + 2, 0 - 1, 0 - 3) = (2, -1, -3) and, with no time term after set_velocity, DU/Dt = (grad U) U =
// (3 (-2z), -2 x, 3y + 1); lap U = 0. Central differences are exact for a linear field away from walls.
#include <cfddem/coupling/coupler.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/models.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace cfddem;

namespace {
geometry::Scene closed_box(double l) {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3::Constant(l)};
  return s;
}
Vec3 linear(const Vec3& x) { return Vec3(3.0 * x.y() + 1.0, -2.0 * x.z(), x.x()); }
bool all_nan(const Vec3& v) { return std::isnan(v.x()) && std::isnan(v.y()) && std::isnan(v.z()); }

template <class Fluid>
Fluid make(double cell) {
  typename Fluid::Params p;
  p.cell_size = cell;
  p.nu = 1e-6;
  return Fluid(closed_box(0.01), fluid::Inlet{}, p);
}

template <class Fluid>
void check_selection() {
  Fluid f = make<Fluid>(1e-3);
  f.set_velocity(linear);
  const Vec3 x(0.0047, 0.0052, 0.0061);  // >= 2 cells from every wall
  const Vec3 curl(2.0, -1.0, -3.0), acc(-6.0 * x.z(), -2.0 * x.x(), 3.0 * x.y() + 1.0);
  CHECK((f.vorticity_at(x) - curl).norm() < 1e-10);
  CHECK((f.acceleration_at(x) - acc).norm() < 1e-10);
  CHECK(f.viscous_stress_divergence_at(x).norm() < 1e-12);

  f.set_derived_queries(fluid::DerivedQueries{false, true, false});
  CHECK(all_nan(f.vorticity_at(x)));
  CHECK(all_nan(f.viscous_stress_divergence_at(x)));
  CHECK((f.acceleration_at(x) - acc).norm() < 1e-10);
  f.set_velocity([](const Vec3& y) -> Vec3 { return 2.0 * linear(y); });  // a new state: still NaN, not stale
  CHECK(all_nan(f.vorticity_at(x)));

  f.set_derived_queries(fluid::DerivedQueries{});  // on again: valid at once, for the present state
  CHECK((f.vorticity_at(x) - 2.0 * curl).norm() < 1e-10);
  CHECK(f.viscous_stress_divergence_at(x).norm() < 1e-12);
}

/// The same closed-box flow stepped with every derived field and with none: the velocity and the
/// pressure gradient at the probes are bitwise the same (the step never reads the derived fields).
template <class Fluid>
void check_flow_independent() {
  Fluid all = make<Fluid>(1e-3), none = make<Fluid>(1e-3);
  none.set_derived_queries(fluid::DerivedQueries{false, false, false});
  for (Fluid* f : {&all, &none}) {
    f->set_velocity(linear);
    for (int s = 0; s < 4; ++s) f->step(1e-3);
  }
  for (const Vec3& x : {Vec3(0.0047, 0.0052, 0.0061), Vec3(0.0011, 0.0093, 0.0025)}) {
    CHECK((all.velocity_at(x) - none.velocity_at(x)).norm() == 0.0);
    CHECK((all.pressure_gradient_at(x) - none.pressure_gradient_at(x)).norm() == 0.0);
    CHECK(all.vorticity_at(x).allFinite());
    CHECK(all_nan(none.vorticity_at(x)));
  }
}

template <class Forces>
fluid::DerivedQueries asked_by() {
  const geometry::Scene s = closed_box(0.01);
  fluid::Piso::Params pp;
  pp.cell_size = 1e-3;
  fluid::Piso fl(s, fluid::Inlet{}, pp);
  dem::EngineParams ep;
  ep.dt = 1e-5;
  dem::Engine<> eng(s, dem::MaterialTable({Material{2500.0, 5e6, 0.25}}), ep);
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.print_advice = false;
  coupling::Coupler<fluid::Piso, dem::Engine<>, Forces> c(fl, eng, cp);
  return fl.derived_queries();
}
}  // namespace

TEST_CASE("derived queries: only the fields asked for, NaN otherwise", "[fluid][derived_queries]") {
  SECTION("Piso") { check_selection<fluid::Piso>(); }
  SECTION("CollocatedPiso") { check_selection<fluid::CollocatedPiso>(); }
}

TEST_CASE("derived queries: the flow does not depend on the selection", "[fluid][derived_queries]") {
  SECTION("Piso") { check_flow_independent<fluid::Piso>(); }
  SECTION("CollocatedPiso") { check_flow_independent<fluid::CollocatedPiso>(); }
}

TEST_CASE("derived queries: the coupler asks for what its force models read", "[fluid][derived_queries][coupling]") {
  using Base = coupling::ForceSet<drag::SchillerNaumann, force::Buoyancy, force::PressureGradient<false>>;
  const fluid::DerivedQueries drag_only = asked_by<Base>();
  CHECK_FALSE(drag_only.any());
  const fluid::DerivedQueries lift =
      asked_by<coupling::ForceSet<drag::SchillerNaumann, force::Buoyancy, force::PressureGradient<false>, lift::SaffmanMei>>();
  CHECK(lift.vorticity);
  CHECK_FALSE(lift.acceleration);
  CHECK_FALSE(lift.laplacian);
  const fluid::DerivedQueries vm =
      asked_by<coupling::ForceSet<drag::SchillerNaumann, force::Buoyancy, force::PressureGradient<false>, force::VirtualMass>>();
  CHECK(vm.acceleration);
  CHECK_FALSE(vm.vorticity);
  const fluid::DerivedQueries visc =
      asked_by<coupling::ForceSet<drag::SchillerNaumann, force::Buoyancy, force::PressureGradient<false>, force::Viscous>>();
  CHECK(visc.laplacian);
  CHECK_FALSE(visc.vorticity);
}

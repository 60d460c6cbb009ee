// SPDX-License-Identifier: MIT
// ForceSet<Models...>: sums, compile-time input flags, only the needed inputs gathered, empty models
// cost no storage, no-op models skipped, the buoyancy double count rejected (compile_fail/).
#include <cfddem/coupling/force_set.hpp>
#include <cfddem/models.hpp>

#include <catch2/catch.hpp>

#include <type_traits>

using namespace cfddem;
using namespace cfddem::coupling;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
using Study = ForceSet<drag::KochHillLadd, lift::LothDorgan, force::PressureGradient<>, force::Viscous, force::VirtualMass>;

force::ForceInput sample_input() {
  force::ForceInput in;
  in.u_r = Vec3(0.01, 0, 0);
  in.eps_f = 0.7;
  in.vorticity = Vec3(0, 0, -10);
  in.grad_p = Vec3(0, 0, -9810.0);
  in.div_tau = Vec3(0.2, 0, 0);
  in.fluid_acceleration = Vec3(1, 0, 0);
  return in;
}

// A sampler that counts calls and offers only the always-needed accessors plus vorticity.
struct CountingSampler {
  mutable int vorticity_calls = 0;
  double d(Index) const { return 1e-3; }
  Vec3 u_r(Index) const { return Vec3(0.01, 0, 0); }
  double eps_f(Index) const { return 0.7; }
  double rho_f(Index) const { return 1000.0; }
  double nu(Index) const { return 1e-6; }
  Vec3 vorticity(Index) const {
    ++vorticity_calls;
    return Vec3(0, 0, -10);
  }
};
}  // namespace

TEST_CASE("ForceSet sums its models", "[coupling][force_set]") {
  const Study set;
  const force::ForceInput in = sample_input();
  const ParticleForces r = set.evaluate(in);
  drag::DragInput di;
  di.u_r = in.u_r;
  di.eps_f = 0.7;
  CHECK_THAT(r.beta, WithinRel(4.792967e-5, 1e-6));  // docs/reference.md 2.1
  const Vec3 expected = lift::LothDorgan{}.force(in) + force::PressureGradient<>{}.force(in) +
                        force::Viscous{}.force(in) + force::VirtualMass{}.force(in);
  CHECK_THAT((r.force - expected).norm(), WithinAbs(0.0, 1e-20));
  CHECK_THAT(r.force.z(), WithinRel(5.136504e-6, 1e-6));                        // docs/reference.md 4.1
  CHECK_THAT(r.force.x(), WithinRel(1.047198e-10 + 2.617994e-7, 1e-6));          // docs/reference.md 4.2 + 4.3
  CHECK_THAT(r.force.y(), WithinRel(3.469215e-9, 1e-6));                         // docs/reference.md 3.3
  CHECK_THAT(r.added_mass, WithinRel(2.617994e-7, 1e-6));
  CHECK(set.get<0>().params().form == drag::KochHillLaddForm::paper);
}

TEST_CASE("ForceSet flags are the union of its models' needs", "[coupling][force_set]") {
  STATIC_REQUIRE(Study::needs_vorticity);
  STATIC_REQUIRE_FALSE(Study::needs_spin);
  STATIC_REQUIRE(Study::needs_pressure_gradient);
  STATIC_REQUIRE(Study::needs_viscous_stress);
  STATIC_REQUIRE(Study::needs_fluid_acceleration);
  STATIC_REQUIRE(Study::has_added_mass);
  using DragOnly = ForceSet<drag::SchillerNaumann>;
  STATIC_REQUIRE_FALSE(DragOnly::needs_vorticity || DragOnly::needs_spin || DragOnly::needs_pressure_gradient ||
                       DragOnly::needs_viscous_stress || DragOnly::needs_fluid_acceleration || DragOnly::has_added_mass);
  STATIC_REQUIRE(ForceSet<lift::Magnus>::needs_spin);
  STATIC_REQUIRE_FALSE(ForceSet<lift::Magnus>::has_drag);
}

TEST_CASE("ForceSet gathers only the inputs its models need", "[coupling][force_set]") {
  CountingSampler s;
  // The drag-only set compiles with a sampler lacking spin, grad_p, ...: those accessors are never named.
  const auto in_drag = ForceSet<drag::SchillerNaumann>::gather(s, 0);
  CHECK(s.vorticity_calls == 0);
  CHECK(in_drag.vorticity.norm() == 0.0);
  const auto in_lift = ForceSet<drag::SchillerNaumann, lift::SaffmanMei>::gather(s, 0);
  CHECK(s.vorticity_calls == 1);
  CHECK(in_lift.vorticity.z() == -10.0);
}

TEST_CASE("ForceSet batch compute reads only the needed arrays", "[coupling][force_set]") {
  const Index n = 4;
  ScalarField d = ScalarField::Constant(n, 1e-3), eps = ScalarField::Constant(n, 0.7);
  Vec3Field ur = Vec3Field::Zero(3, n);
  ur.row(0).setConstant(0.01);
  ParticleInputs in;
  in.d = &d;
  in.u_r = &ur;
  in.eps_f = &eps;
  ParticleOutputs out;
  ForceSet<drag::KochHillLadd, force::NoOp>{}.compute(in, out);  // vorticity etc. are null: not read
  for (Index p = 0; p < n; ++p) CHECK_THAT(out.beta[p], WithinRel(4.792967e-5, 1e-6));
  CHECK(out.force.norm() == 0.0);
  REQUIRE_THROWS_WITH(Study{}.compute(in, out),
                      Catch::Contains("ForceSet::compute") && Catch::Contains("vorticity (missing or wrong size)"));
  Vec3Field w = Vec3Field::Zero(3, n), gp = w, dt = w, acc = w;
  w.row(2).setConstant(-10.0);
  in.vorticity = &w;
  in.grad_p = &gp;
  in.div_tau = &dt;
  in.fluid_acceleration = &acc;
  Study{}.compute(in, out);
  CHECK_THAT(out.force(1, 3), WithinRel(3.469215e-9, 1e-6));
  CHECK_THAT(out.added_mass[2], WithinRel(2.617994e-7, 1e-6));
}

TEST_CASE("ForceSet: empty models take no storage, no-op models change nothing", "[coupling][force_set]") {
  STATIC_REQUIRE(std::is_empty_v<ForceSet<drag::Stokes, force::NoOp, lift::SaffmanMei>>);
  STATIC_REQUIRE(sizeof(ForceSet<drag::SchillerNaumann, force::NoOp>) == sizeof(ForceSet<drag::SchillerNaumann>));
  STATIC_REQUIRE(sizeof(ForceSet<drag::SchillerNaumann>) == sizeof(drag::SchillerNaumann));
  STATIC_REQUIRE(sizeof(ForceSet<drag::KochHillLadd, force::PressureGradient<>, force::NoOp, lift::Magnus>) ==
                 sizeof(drag::KochHillLadd));
  const force::ForceInput in = sample_input();
  const auto a = ForceSet<drag::DiFelice>{}.evaluate(in);
  const auto b = ForceSet<drag::DiFelice, force::NoOp>{}.evaluate(in);
  CHECK(a.beta == b.beta);
  CHECK(a.force == b.force);
}

TEST_CASE("ForceSet keeps model parameters", "[coupling][force_set]") {
  using Set = ForceSet<drag::Gidaspow, force::Buoyancy, force::PressureGradient<false>>;
  const Set set(drag::Gidaspow(drag::Gidaspow::Params{0.8, 1.0, false, 0.1}), force::Buoyancy(force::Buoyancy::Params{Vec3(0, -9.81, 0)}),
                force::PressureGradient<false>{});
  CHECK_FALSE(set.get<0>().params().cd_cap);
  force::ForceInput in;
  const auto r = set.evaluate(in);
  CHECK_THAT(r.force.y(), WithinRel(5.136504e-6, 1e-6));
}

#include <cfddem/coupling/force_sets.hpp>

TEST_CASE("named force sets list the models they say", "[coupling][force_set]") {
  using cfddem::coupling::DuctCavityForces;
  using cfddem::coupling::SettlingForces;
  STATIC_REQUIRE(DuctCavityForces::size == 4);
  STATIC_REQUIRE(DuctCavityForces::needs_vorticity);          // Mei lift
  STATIC_REQUIRE(DuctCavityForces::needs_pressure_gradient);  // model A pressure force
  STATIC_REQUIRE(SettlingForces<>::size == 3);
  STATIC_REQUIRE_FALSE(SettlingForces<>::needs_vorticity);    // nothing gathers vorticity for it
}

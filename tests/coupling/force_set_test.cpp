// SPDX-License-Identifier: MIT
// ForceSet<Models...>: sums, compile-time input flags, only the needed inputs gathered, empty models
// cost no storage, no-op models skipped, models set by type, drag::Sum, a user's float-returning
// drag law; the refusals (buoyancy twice, two drag laws, a model missing a requirement) are
// compile-fail tests (tests/compile_fail/).
#include <cfddem/coupling/force_set.hpp>
#include <cfddem/models.hpp>

#include <catch2/catch.hpp>

#include <type_traits>

using namespace cfddem;
using namespace cfddem::coupling;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
/// A user's drag law returning float (any arithmetic type is accepted): Stokes, 3 pi rho nu d.
struct FloatStokes {
  static constexpr std::string_view name = "float_stokes";
  [[nodiscard]] float beta(const drag::DragInput& in) const noexcept {
    return static_cast<float>(3.0 * pi * in.rho_f * in.nu * in.d);
  }
};
static_assert(drag::DragLaw<FloatStokes>);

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
  STATIC_REQUIRE(DuctCavityForces::size == 6);
  STATIC_REQUIRE(DuctCavityForces::needs_vorticity);          // Mei lift
  STATIC_REQUIRE(DuctCavityForces::needs_pressure_gradient);  // model A pressure force
  STATIC_REQUIRE(DuctCavityForces::needs_viscous_stress);     // the study's viscForce
  // a fluid without gravity: the dynamic-pressure gradient plus Archimedes
  STATIC_REQUIRE(DuctCavityForces::contains<force::PressureGradient<false>>);
  STATIC_REQUIRE(DuctCavityForces::contains<force::Buoyancy>);
  STATIC_REQUIRE_FALSE(DuctCavityForces::contains<force::PressureGradient<true>>);
  STATIC_REQUIRE(SettlingForces<>::size == 3);
  STATIC_REQUIRE_FALSE(SettlingForces<>::needs_vorticity);    // nothing gathers vorticity for it
}

TEST_CASE("ForceSet: one model's parameters by type, the others default", "[coupling][force_set]") {
  using Set = ForceSet<drag::Gidaspow, force::Buoyancy, force::PressureGradient<false>>;
  const force::Buoyancy moon(force::Buoyancy::Params{Vec3(0, -1.62, 0)});
  const Set only_buoyancy(moon);
  CHECK(only_buoyancy.get<force::Buoyancy>().params().gravity == Vec3(0, -1.62, 0));
  CHECK(only_buoyancy.get<drag::Gidaspow>().params().cd_cap == drag::Gidaspow::Params{}.cd_cap);
  CHECK(&only_buoyancy.get<force::Buoyancy>() == &only_buoyancy.get<1>());  // by type or by index: one object
  const Set any_order(moon, drag::Gidaspow(drag::Gidaspow::Params{0.8, 1.0, false, 0.1}));
  CHECK_FALSE(any_order.get<drag::Gidaspow>().params().cd_cap);
  CHECK(any_order.get<force::Buoyancy>().params().gravity.y() == -1.62);
  Set assigned;
  assigned.get<force::Buoyancy>() = moon;
  // rho_f V_p g with V_p = pi (1 mm)^3 / 6 = 5.235988e-10 m^3: 1000 * 5.235988e-10 * 1.62 = 8.482300e-7 N
  CHECK_THAT(assigned.evaluate(force::ForceInput{}).force.y(), WithinRel(8.482300e-7, 1e-6));
  STATIC_REQUIRE(Set::contains<force::Buoyancy>);
  STATIC_REQUIRE_FALSE(Set::contains<drag::Stokes>);
}

TEST_CASE("drag::Sum: more than one drag law only when the sum is asked for", "[coupling][force_set][drag]") {
  const force::ForceInput in = sample_input();
  // Stokes: 3 pi rho nu d = 3 pi 1000 1e-6 1e-3 = 9.424778e-6 kg/s
  const auto twice = ForceSet<drag::Sum<drag::Stokes, drag::Stokes>>{}.evaluate(in);
  CHECK_THAT(twice.beta, WithinRel(2.0 * 9.424778e-6, 1e-6));
  const double sn = drag::SchillerNaumann{}.beta(drag_input(in));
  const auto mixed = ForceSet<drag::Sum<drag::Stokes, drag::SchillerNaumann>, force::NoOp>{}.evaluate(in);
  CHECK_THAT(mixed.beta, WithinRel(9.424778e-6 + sn, 1e-6));
  STATIC_REQUIRE(drag::DragLaw<drag::Sum<drag::Stokes, drag::Gidaspow, drag::DiFelice>>);
  // each law keeps its parameters
  const drag::Sum<drag::Stokes, drag::Gidaspow> s(drag::Stokes{}, drag::Gidaspow(drag::Gidaspow::Params{0.8, 1.0, false, 0.1}));
  CHECK_FALSE(s.get<1>().params().cd_cap);
}

TEST_CASE("a user's drag law may return float", "[coupling][force_set][drag]") {
  const force::ForceInput in = sample_input();
  const auto r = ForceSet<FloatStokes>{}.evaluate(in);
  CHECK_THAT(r.beta, WithinRel(9.424778e-6, 1e-6));  // float precision, 3 pi rho nu d as above
  CHECK_THAT(drag::force(FloatStokes{}, drag_input(in)).x(), WithinRel(9.424778e-6 * 0.01, 1e-6));
}

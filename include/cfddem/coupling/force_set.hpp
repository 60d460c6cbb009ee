// SPDX-License-Identifier: MIT
/// @file force_set.hpp  ForceSet<Models...>: the compile-time list of fluid-particle force models.
/// Drag laws add to the implicit coefficient beta, the others to the explicit force; each model's
/// declared inputs (needs_vorticity, needs_spin, ...) are the only ones gathered.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/coupling/finiteness_check.hpp>
#include <cfddem/models/drag/concepts.hpp>
#include <cfddem/models/force/concepts.hpp>

#include <cstddef>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

namespace cfddem::coupling {

/// What a force set gives for one particle.
struct ParticleForces {
  double beta = 0.0;                 ///< implicit coefficient, drag F = beta (u_f - u_p) [kg/s]
  Vec3 force = Vec3::Zero();         ///< sum of the explicit forces [N]
  double added_mass = 0.0;           ///< particle-inertia added mass for the DEM [kg]
};

/// Per-particle inputs of a batch, as structure of arrays (one column / entry per particle). The
/// optional arrays may stay null when no model of the set needs them (ForceSet::needs_* say which);
/// compute() throws InvalidArgument naming a needed array that is missing or of the wrong size.
struct ParticleInputs {
  const ScalarField* d = nullptr;                  ///< diameters [m] (required)
  const Vec3Field* u_r = nullptr;                  ///< slip u_f - u_p [m/s] (required)
  const ScalarField* eps_f = nullptr;              ///< fluid fraction at the particle [-] (required)
  double rho_f = 1000.0;                           ///< fluid density [kg/m^3]
  double nu = 1e-6;                                ///< kinematic viscosity [m^2/s]
  const ScalarField* volume = nullptr;             ///< particle volumes [m^3] (optional: pi d^3 / 6)
  const Vec3Field* vorticity = nullptr;            ///< fluid vorticity [1/s]
  const Vec3Field* spin = nullptr;                 ///< particle angular velocity [rad/s]
  const Vec3Field* grad_p = nullptr;               ///< pressure gradient [Pa/m]
  const Vec3Field* div_tau = nullptr;              ///< viscous stress divergence [N/m^3]
  const Vec3Field* fluid_acceleration = nullptr;   ///< Du_f/Dt [m/s^2]
};

/// Per-particle outputs of a batch; compute() resizes them (no reallocation at a fixed count).
struct ParticleOutputs {
  ScalarField beta;        ///< [kg/s]
  Vec3Field force;         ///< explicit force [N]
  ScalarField added_mass;  ///< [kg] (only written when a model has added mass)
};

/// The drag law's share of a particle's force input (diameter, slip, void fraction, fluid).
[[nodiscard]] inline drag::DragInput drag_input(const force::ForceInput& in) noexcept {
  drag::DragInput di;
  di.d = in.d;
  di.u_r = in.u_r;
  di.eps_f = in.eps_f;
  di.rho_f = in.rho_f;
  di.nu = in.nu;
  return di;
}

namespace detail {
template <std::size_t I, class M>
struct Slot {
  [[no_unique_address]] M model;
};
template <class Seq, class... Ms>
struct Slots;
template <std::size_t... I, class... Ms>
struct Slots<std::index_sequence<I...>, Ms...> : Slot<I, Ms>... {
  Slots() = default;
  explicit Slots(const Ms&... ms) : Slot<I, Ms>{ms}... {}
};

/// How many of Ts are M.
template <class M, class... Ts>
inline constexpr std::size_t count_of_v = (std::size_t{0} + ... + (std::is_same_v<M, Ts> ? 1 : 0));

/// The argument of type M among @p given, or a default M.
template <class M, class... Given>
[[nodiscard]] M model_or_default(const Given&... given) {
  if constexpr (count_of_v<M, Given...> == 1) return std::get<const M&>(std::forward_as_tuple(given...));
  else return M{};
}

/// What a model looks like it is meant to be, before checking it against that concept.
template <class M>
concept HasBetaMember = requires { &M::beta; } || requires(const M& m, const drag::DragInput& in) { m.beta(in); };
template <class M>
concept HasForceMember = requires { &M::force; } || requires(const M& m, const force::ForceInput& in) { m.force(in); };

// A model is checked against the concept it looks like (a beta() member: DragLaw, a force() member:
// ForceLaw) by calling a function constrained on that concept: the compiler then names the
// requirement the model misses (a missing noexcept, the return type, the name), as it does for
// Coupler's FluidSolver and DemEngine parameters.
template <drag::DragLaw M>
constexpr bool model_satisfies_DragLaw() { return true; }
template <force::ForceLaw M>
constexpr bool model_satisfies_ForceLaw() { return true; }
template <class>
inline constexpr bool always_false_v = false;

template <class M>
constexpr bool check_model() {
  if constexpr (HasBetaMember<M>) {
    return model_satisfies_DragLaw<M>();
  } else if constexpr (HasForceMember<M>) {
    return model_satisfies_ForceLaw<M>();
  } else {
    static_assert(always_false_v<M>,
                  "ForceSet: every model must satisfy cfddem::drag::DragLaw (a beta(const drag::DragInput&)) or "
                  "cfddem::force::ForceLaw (a force(const force::ForceInput&); lift laws are ForceLaws): this model "
                  "has neither beta() nor force()");
    return false;
  }
}
}  // namespace detail

/// A compile-time list of force models. Each model is a drag::DragLaw (adds to beta) or a
/// force::ForceLaw (lift laws included; adds to the explicit force); a model that fails its concept
/// is reported with the requirement it misses. At most one drag law (drag::Sum<A, B> for a sum). A
/// model left out costs nothing: no storage (empty models occupy no bytes, [[no_unique_address]]),
/// no branch, no input gathered; models declaring is_noop are skipped at compile time. Loops over
/// the models are fold expressions. Basset history is not listed here (it has per-particle state):
/// see force::BassetHistory.
///
/// Construction: ForceSet() (every model default), ForceSet(m1, m2, ...) (every model, in list
/// order), or ForceSet(some models, any order, by type), the others default:
///   DuctCavityForces f(drag::KochHillLadd(p));   f.get<force::VirtualMass>() = force::VirtualMass(q);
template <class... Ms>
class ForceSet : private detail::Slots<std::index_sequence_for<Ms...>, Ms...> {
  static_assert((detail::check_model<Ms>() && ...));
  static_assert(((drag::DragLaw<Ms> ? 1 : 0) + ... + 0) <= 1,
                "ForceSet: more than one drag law: their coefficients would be summed, and each already is the "
                "whole drag. List one drag law, or wrap the laws in drag::Sum<A, B> if a sum is really meant");
  static_assert(((force::provides_buoyancy_v<Ms> ? 1 : 0) + ... + 0) <= 1,
                "ForceSet: buoyancy counted twice: force::Buoyancy together with force::PressureGradient<true> "
                "(a pressure that includes the hydrostatic head). Use PressureGradient<false> with Buoyancy, or drop "
                "Buoyancy");
  using Base = detail::Slots<std::index_sequence_for<Ms...>, Ms...>;

 public:
  static constexpr std::size_t size = sizeof...(Ms);
  static constexpr bool needs_vorticity = (force::needs_vorticity_v<Ms> || ...);
  static constexpr bool needs_spin = (force::needs_spin_v<Ms> || ...);
  static constexpr bool needs_pressure_gradient = (force::needs_pressure_gradient_v<Ms> || ...);
  static constexpr bool needs_viscous_stress = (force::needs_viscous_stress_v<Ms> || ...);
  static constexpr bool needs_fluid_acceleration = (force::needs_fluid_acceleration_v<Ms> || ...);
  static constexpr bool has_added_mass = (force::has_added_mass_v<Ms> || ...);
  static constexpr bool has_drag = (drag::DragLaw<Ms> || ...);

  ForceSet() = default;
  /// Every model, in list order.
  explicit ForceSet(const Ms&... ms) : Base(ms...) {}
  /// Some models, in any order, each given once by its type; the others are default-constructed.
  template <class... Given>
    requires(sizeof...(Given) > 0 && sizeof...(Given) <= sizeof...(Ms) &&
             ((detail::count_of_v<Given, Ms...> == 1) && ...) && ((detail::count_of_v<Given, Given...> == 1) && ...))
  explicit ForceSet(const Given&... given) : Base(detail::model_or_default<Ms>(given...)...) {}

  /// The I-th model.
  template <std::size_t I>
  [[nodiscard]] const auto& get() const noexcept {
    using M = std::tuple_element_t<I, std::tuple<Ms...>>;
    return static_cast<const detail::Slot<I, M>&>(*this).model;
  }
  template <std::size_t I>
  [[nodiscard]] auto& get() noexcept {
    using M = std::tuple_element_t<I, std::tuple<Ms...>>;
    return static_cast<detail::Slot<I, M>&>(*this).model;
  }
  /// The model of type M (listed once): forces.get<drag::KochHillLadd>().params(), or assign a new
  /// model to change its parameters, forces.get<drag::KochHillLadd>() = drag::KochHillLadd(p) (the
  /// constructor validates them and computes the derived constants).
  template <class M>
    requires(detail::count_of_v<M, Ms...> >= 1)
  [[nodiscard]] const M& get() const noexcept {
    static_assert(detail::count_of_v<M, Ms...> == 1, "ForceSet::get<M>(): M is listed more than once; use get<I>()");
    return get<index_of<M>()>();
  }
  template <class M>
    requires(detail::count_of_v<M, Ms...> >= 1)
  [[nodiscard]] M& get() noexcept {
    static_assert(detail::count_of_v<M, Ms...> == 1, "ForceSet::get<M>(): M is listed more than once; use get<I>()");
    return get<index_of<M>()>();
  }
  /// Whether the set lists M.
  template <class M>
  static constexpr bool contains = detail::count_of_v<M, Ms...> > 0;

  /// Calls f(model) for each model, in list order (for checks over the whole set, e.g. gravity).
  template <class F>
  void for_each(F&& f) const {
    [&]<std::size_t... I>(std::index_sequence<I...>) { (f(get<I>()), ...); }(std::index_sequence_for<Ms...>{});
  }

  /// All models for one particle. Fields of `in` that no model needs are not read.
  [[nodiscard]] ParticleForces evaluate(const force::ForceInput& in) const noexcept {
    ParticleForces out;
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (add<I>(in, out), ...);
    }(std::index_sequence_for<Ms...>{});
    return out;
  }

  /// Gathers one particle's input from a sampler, calling only the accessors some model needs:
  /// s.d(p), s.u_r(p), s.eps_f(p), s.rho_f(p), s.nu(p) always; s.vorticity(p), s.spin(p), s.grad_p(p),
  /// s.div_tau(p), s.fluid_acceleration(p) only under the matching needs_* flag (a sampler need not
  /// even declare the others), s.volume(p) if the sampler has it.
  template <class Sampler>
  [[nodiscard]] static force::ForceInput gather(const Sampler& s, Index p) {
    force::ForceInput in;
    in.d = s.d(p);
    in.u_r = s.u_r(p);
    in.eps_f = s.eps_f(p);
    in.rho_f = s.rho_f(p);
    in.nu = s.nu(p);
    if constexpr (requires { s.volume(p); }) in.volume = s.volume(p);
    if constexpr (needs_vorticity) in.vorticity = s.vorticity(p);
    if constexpr (needs_spin) in.spin = s.spin(p);
    if constexpr (needs_pressure_gradient) in.grad_p = s.grad_p(p);
    if constexpr (needs_viscous_stress) in.div_tau = s.div_tau(p);
    if constexpr (needs_fluid_acceleration) in.fluid_acceleration = s.fluid_acceleration(p);
    return in;
  }

  /// Batch over all particles (OpenMP). Reads only the arrays the set needs.
  void compute(const ParticleInputs& in, ParticleOutputs& out) const {
    require(in.d && in.u_r && in.eps_f, "ForceSet::compute", "ParticleInputs d, u_r and eps_f are required");
    const Index n = in.d->size();
    check(in.u_r, n, true, "u_r");
    require(in.eps_f->size() == n, "ForceSet::compute", "ParticleInputs::eps_f has the wrong size");
    if (in.volume) require(in.volume->size() == n, "ForceSet::compute", "ParticleInputs::volume has the wrong size");
    check(in.vorticity, n, needs_vorticity, "vorticity");
    check(in.spin, n, needs_spin, "spin");
    check(in.grad_p, n, needs_pressure_gradient, "grad_p");
    check(in.div_tau, n, needs_viscous_stress, "div_tau");
    check(in.fluid_acceleration, n, needs_fluid_acceleration, "fluid_acceleration");
    out.beta.resize(n);
    out.force.resize(3, n);
    if constexpr (has_added_mass) out.added_mass.resize(n);
#pragma omp parallel for schedule(static)
    for (Index p = 0; p < n; ++p) {
      force::ForceInput fi;
      fi.d = (*in.d)[p];
      fi.u_r = in.u_r->col(p);
      fi.eps_f = (*in.eps_f)[p];
      fi.rho_f = in.rho_f;
      fi.nu = in.nu;
      if (in.volume) fi.volume = (*in.volume)[p];
      if constexpr (needs_vorticity) fi.vorticity = in.vorticity->col(p);
      if constexpr (needs_spin) fi.spin = in.spin->col(p);
      if constexpr (needs_pressure_gradient) fi.grad_p = in.grad_p->col(p);
      if constexpr (needs_viscous_stress) fi.div_tau = in.div_tau->col(p);
      if constexpr (needs_fluid_acceleration) fi.fluid_acceleration = in.fluid_acceleration->col(p);
      const ParticleForces r = evaluate(fi);
      out.beta[p] = r.beta;
      out.force.col(p) = r.force;
      if constexpr (has_added_mass) out.added_mass[p] = r.added_mass;
    }
    check_force_batch(out.beta, out.force, *in.d, *in.eps_f, *in.u_r);  // NumericalError on NaN or beta < 0
  }

 private:
  static void check(const Vec3Field* f, Index n, bool needed, const char* what) {
    if (!needed || (f != nullptr && f->cols() == n)) return;  // the message is built only on failure
    require(false, "ForceSet::compute",
            std::string("a model of the set needs ParticleInputs::") + what + " (missing or wrong size)");
  }
  template <std::size_t I>
  void add(const force::ForceInput& in, ParticleForces& out) const noexcept {
    using M = std::tuple_element_t<I, std::tuple<Ms...>>;
    const M& m = get<I>();
    if constexpr (force::is_noop_v<M>) {
      (void)m;
    } else if constexpr (drag::DragLaw<M>) {
      out.beta += static_cast<double>(m.beta(drag_input(in)));
    } else {
      out.force += m.force(in);
      if constexpr (force::has_added_mass_v<M>) out.added_mass += static_cast<double>(m.added_mass(in));
    }
  }
  template <class M>
  static constexpr std::size_t index_of() {
    constexpr bool match[] = {std::is_same_v<M, Ms>...};
    std::size_t i = 0;
    while (!match[i]) ++i;
    return i;
  }
};

}  // namespace cfddem::coupling

// SPDX-License-Identifier: MIT
/// @file fluid_sampling.hpp  How a force model samples the fluid at a particle: the coupler-wide
/// Interpolation, and Sampled<M, S>, which gives one model of a ForceSet its own sampling (the cell
/// holding the particle, the void-fraction stencil, or the fluid's value at the particle), as
/// CFDEMcoupling's per-model switch `interpolation` does (docs/coupling.md "Sampling per force model").
///
/// A model that is not wrapped follows CouplerParams::interpolation, so a ForceSet without Sampled
/// models gathers exactly what it gathered before. A sampling no model of the set asks for is never
/// formed: its ForceInput has no storage (compile time), and the fluid fields of the uniform input
/// are queried only when a model that reads that input needs them.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/coupling/force_set.hpp>
#include <cfddem/models/drag/concepts.hpp>
#include <cfddem/models/force/concepts.hpp>
#include <cfddem/models/void_fraction/cell_weights.hpp>
#include <cfddem/models/void_fraction/structured_cells.hpp>

#include <concepts>
#include <type_traits>

namespace cfddem::coupling {

/// How the fluid velocity reaches a particle for the models that follow the coupler-wide setting
/// (CouplerParams::interpolation). eps_f comes from the stencil, the other fields (vorticity, grad p,
/// DU/Dt, div tau) from the fluid's queries at the particle centre, in both.
enum class Interpolation {
  stencil,  ///< sum_c w_pc U_c with the void-fraction weights (consistent; pairs with the spreading, so momentum is conserved to round-off)
  point,    ///< the fluid's own velocity_at(x) (trilinear for fluid::Piso; CFDEMcoupling's interpolation on)
};

/// A model's own sampling of the fluid (Sampled<M, S>).
enum class Sampling {
  /// The values of the fluid cell holding the particle centre: U_c (the fluid's velocity at the cell
  /// centre, as the stencil interpolation combines), the cell's eps_f (after the floor and the
  /// smoothing, as the fluid gets it), and vorticity, grad p, DU/Dt, div tau from the fluid's queries
  /// at the cell centre. CFDEMcoupling with `interpolation` off (its default): U[cellI],
  /// voidfraction[cellI], gradP[cellI], DDtU[cellI], divTau[cellI]. For fluid::Piso and
  /// fluid::CollocatedPiso, whose fields are cell-centred and whose queries interpolate trilinearly
  /// between cell centres, the query at the centre is the cell's own value to round-off.
  cell,
  /// u_f and eps_f through the void-fraction stencil, the other fields at the particle centre
  /// (Interpolation::stencil for this model).
  stencil,
  /// u_f from the fluid's velocity_at(x), eps_f through the stencil, the other fields at the
  /// particle centre (Interpolation::point for this model; CFDEMcoupling's `interpolation` on, whose
  /// cellPointFace / cellPoint interpolation the fluid's trilinear query stands for).
  point,
};

/// Model M with its own sampling S: everything of M (name, inputs, parameters, validity, gravity)
/// is inherited, only the fluid values it is handed change. For a drag law the sampling also decides
/// the u_f the DEM's implicit drag uses. Only Sampling::stencil pairs the drag's u_f with the
/// spreading of K_sl, U_s, so only it conserves momentum to round-off (CouplingBalance); cell and
/// point do not (the difference is beta (u_f - u_stencil) per particle). A model sampled like the
/// coupler-wide setting computes what it would unwrapped.
///   ForceSet<drag::KochHillLadd, Sampled<force::PressureGradient<false>, Sampling::cell>, force::Buoyancy>
template <class M, Sampling S>
struct Sampled : M {
  static constexpr Sampling sampling = S;
  using M::M;  // Sampled<drag::KochHillLadd, S>(KochHillLadd::Params{...})
  Sampled() = default;
  explicit Sampled(const M& m) : M(m) {}
};

/// Whether model M samples the fluid itself (a Sampled<M, S>).
template <class M>
inline constexpr bool is_sampled_v = requires {
  { M::sampling } -> std::convertible_to<Sampling>;
};

namespace detail {
template <class M, Sampling S>
[[nodiscard]] consteval bool sampled_as() {
  if constexpr (is_sampled_v<M>) return M::sampling == S;
  else return false;
}
template <class M, Sampling S>
inline constexpr bool sampled_as_v = sampled_as<M, S>();

template <class Forces>
struct SetSampling;
/// What the models of a ForceSet ask for. The uniform input (models that follow
/// CouplerParams::interpolation) also carries the fields at x that stencil- and point-sampled models
/// share with it; cell-sampled models get theirs at the cell centre.
template <class... Ms>
struct SetSampling<ForceSet<Ms...>> {
  static constexpr bool any = (is_sampled_v<Ms> || ...);
  template <Sampling S>
  static constexpr bool uses = (sampled_as_v<Ms, S> || ...);
  template <class M>
  static constexpr bool at_x = !sampled_as_v<M, Sampling::cell>;
  static constexpr bool uniform_vorticity = ((force::needs_vorticity_v<Ms> && at_x<Ms>) || ...);
  static constexpr bool uniform_pressure_gradient = ((force::needs_pressure_gradient_v<Ms> && at_x<Ms>) || ...);
  static constexpr bool uniform_fluid_acceleration = ((force::needs_fluid_acceleration_v<Ms> && at_x<Ms>) || ...);
  static constexpr bool uniform_viscous_stress = ((force::needs_viscous_stress_v<Ms> && at_x<Ms>) || ...);
  static constexpr bool cell_vorticity = ((force::needs_vorticity_v<Ms> && !at_x<Ms>) || ...);
  static constexpr bool cell_pressure_gradient = ((force::needs_pressure_gradient_v<Ms> && !at_x<Ms>) || ...);
  static constexpr bool cell_fluid_acceleration = ((force::needs_fluid_acceleration_v<Ms> && !at_x<Ms>) || ...);
  static constexpr bool cell_viscous_stress = ((force::needs_viscous_stress_v<Ms> && !at_x<Ms>) || ...);
  /// The drag law has its own sampling (then it, not CouplerParams::interpolation, decides u_f).
  static constexpr bool drag_sampled = ((drag::DragLaw<Ms> && is_sampled_v<Ms>) || ...);
  [[nodiscard]] static consteval Sampling drag_sampling() {
    Sampling s = Sampling::stencil;
    ((drag::DragLaw<Ms> && is_sampled_v<Ms> ? (s = sampling_of<Ms>(), 0) : 0), ...);
    return s;
  }

 private:
  template <class M>
  [[nodiscard]] static consteval Sampling sampling_of() {
    if constexpr (is_sampled_v<M>) return M::sampling;
    else return Sampling::stencil;
  }
};

/// An unused sampling's slot: one empty type per slot, so that [[no_unique_address]] lets them all
/// share the storage of the uniform input (two empty members of one type would need distinct addresses).
template <Sampling S>
struct NoInput {};
template <class Info, Sampling S>
using InputSlot = std::conditional_t<Info::template uses<S>, force::ForceInput, NoInput<S>>;

/// One particle's inputs: the uniform one and one per sampling the set uses (no storage otherwise).
template <class Forces>
struct ModelInputs {
  using Info = SetSampling<Forces>;
  explicit ModelInputs(const force::ForceInput& u) : uniform(u) {}
  force::ForceInput uniform;
  [[no_unique_address]] InputSlot<Info, Sampling::cell> cell;
  [[no_unique_address]] InputSlot<Info, Sampling::stencil> stencil;
  [[no_unique_address]] InputSlot<Info, Sampling::point> point;
  /// The input model M reads.
  template <class M>
  [[nodiscard]] const force::ForceInput& of() const noexcept {
    if constexpr (sampled_as_v<M, Sampling::cell>) return cell;
    else if constexpr (sampled_as_v<M, Sampling::stencil>) return stencil;
    else if constexpr (sampled_as_v<M, Sampling::point>) return point;
    else return uniform;
  }
};
/// The input of model M from either one input for all or a ModelInputs.
template <class M>
[[nodiscard]] inline const force::ForceInput& input_of(const force::ForceInput& in) noexcept {
  return in;
}
template <class M, class Forces>
[[nodiscard]] const force::ForceInput& input_of(const ModelInputs<Forces>& in) noexcept {
  return in.template of<M>();
}
}  // namespace detail

/// The fluid as the coupler holds it at a coupling instant, and the samplings formed from it. Views:
/// every referenced object must outlive the sampler.
template <class Fluid>
struct FluidSampler {
  const Fluid& fluid;
  const void_fraction::StructuredCells& g;
  const void_fraction::CellWeights& w;
  const Vec3Field& u_cells;      ///< fluid velocity at every fluid cell centre [m/s]
  const ScalarField& eps_cells;  ///< eps_f per cell, as handed to the fluid [-]

  /// The fluid cell holding x. A coupled particle's centre lies in a fluid cell (the
  /// VoidFractionModel contract), so the fallback to a stencil cell only keeps the read in bounds.
  [[nodiscard]] Index cell(Index p, const Vec3& x) const noexcept {
    const Index c = g.locate(x);
    CFDDEM_ASSERT(c >= 0);
    return c >= 0 ? c : w.cells(p)[0];
  }
  /// The fluid velocity at particle p (centre x) under sampling S [m/s].
  template <Sampling S>
  [[nodiscard]] Vec3 velocity(Index p, const Vec3& x) const {
    if constexpr (S == Sampling::cell) return u_cells.col(cell(p, x));
    else if constexpr (S == Sampling::stencil) return w.interpolate(p, u_cells);
    else return Vec3(fluid.velocity_at(x));
  }
  /// Under the coupler-wide setting.
  [[nodiscard]] Vec3 velocity(Interpolation i, Index p, const Vec3& x) const {
    return i == Interpolation::stencil ? w.interpolate(p, u_cells) : Vec3(fluid.velocity_at(x));
  }
  /// The velocity the drag law reads (its own sampling, else the coupler-wide one).
  template <class Forces>
  [[nodiscard]] Vec3 drag_velocity(Interpolation i, Index p, const Vec3& x) const {
    using Info = detail::SetSampling<Forces>;
    if constexpr (Info::drag_sampled) return velocity<Info::drag_sampling()>(p, x);
    else return velocity(i, p, x);
  }

  /// Fills the sampled inputs of @p in from its uniform input (whose diameter, volume, fluid
  /// properties and spin they share): slip (u_S - u_self) - v, and for Sampling::cell the cell's eps_f
  /// and the fields its models read at the cell centre (grad p less @p grad_p_self, the correction's
  /// estimate of the particle's own pressure gradient [Pa/m]).
  template <class Forces>
  void fill(detail::ModelInputs<Forces>& in, Index p, const Vec3& x, const Vec3& u_self, const Vec3& v,
            const Vec3& grad_p_self) const {
    using Info = detail::SetSampling<Forces>;
    if constexpr (Info::template uses<Sampling::stencil>) {
      in.stencil = in.uniform;
      in.stencil.u_r = (velocity<Sampling::stencil>(p, x) - u_self) - v;
    }
    if constexpr (Info::template uses<Sampling::point>) {
      in.point = in.uniform;
      in.point.u_r = (velocity<Sampling::point>(p, x) - u_self) - v;
    }
    if constexpr (Info::template uses<Sampling::cell>) {
      force::ForceInput& c = in.cell;
      c = in.uniform;
      const Index k = cell(p, x);
      c.u_r = (Vec3(u_cells.col(k)) - u_self) - v;
      c.eps_f = eps_cells[k];
      const Vec3 xc = g.centre(k % g.n[0], (k / g.n[0]) % g.n[1], k / (g.n[0] * g.n[1]));
      if constexpr (Info::cell_vorticity) c.vorticity = fluid.vorticity_at(xc);
      if constexpr (Info::cell_pressure_gradient)
        c.grad_p = c.rho_f * fluid.pressure_gradient_at(xc) - grad_p_self;
      if constexpr (Info::cell_fluid_acceleration) c.fluid_acceleration = fluid.acceleration_at(xc);
      if constexpr (Info::cell_viscous_stress) c.div_tau = c.rho_f * fluid.viscous_stress_divergence_at(xc);
    } else {
      (void)grad_p_self;
    }
  }
};

}  // namespace cfddem::coupling

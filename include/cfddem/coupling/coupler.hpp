// SPDX-License-Identifier: MIT
/// @file coupler.hpp  Coupler<Fluid, Dem, Forces, VoidFraction, Smoothing, MomentumCoupling,
/// Correction>: the generic CFD-DEM coupling loop over any FluidSolver and any DemEngine.
///
/// One coupling step (CFDEMcoupling's order, docs/reference.md 9.2; docs/coupling.md):
///  1. the DEM runs `interval` = dt_fluid / dt_dem steps over [t, t + T_c] with the coupling data
///     of the previous coupling: implicit drag beta (u_f - v_now) recomputed with the particle's
///     current velocity every DEM step (beta and u_f frozen), explicit forces frozen, the
///     particle-inertia part of added mass as the effective mass m (1 + X);
///  2. locate the particles in cells, void fraction (the model's stencils), smoothing of eps_f;
///  3. per particle: the fluid velocity interpolated with the same stencils (consistent transfer;
///     optionally the undisturbed-velocity correction subtracts the particle's own disturbance),
///     eps_f at the particle, the inputs the force models declare (a Sampled<M, S> model gets its
///     own sampling, fluid_sampling.hpp), the forces (drag -> beta, the rest explicit; the Basset
///     history if enabled) and the new DEM coupling data;
///  4. the fluid-side fields: K_sl and U_s (implicit coupling) and the explicit force density,
///     spread with the same stencils (conservative transfer), then smoothed;
///  5. the fluid advances one step with the new eps_f, K_sl, U_s and force density;
///  6. (refresh_dem_data, default) the particles' coupling data of step 3 are evaluated again with
///     the fluid at t + T_c (same positions, stencils and eps_f), and those go to the DEM.
/// So the fluid step [t, t + T_c] uses particle data at t + T_c, and the DEM interval
/// [t + T_c, t + 2 T_c] uses fluid data from t + T_c (lag T_c / 2 at its midpoint). Without step 6
/// (CFDEMcoupling's order) that interval uses the fluid data of step 3, from t (lag 3 T_c / 2):
/// against a dense bed, where the fluid's continuity with d eps/dt makes the pressure gradient and
/// the fluid acceleration respond to the particles' own motion, that extra interval of lag in the
/// explicit pressure-gradient and virtual-mass forces (and in u_f) drives a period-2 oscillation
/// that grows at coupling intervals with T_c / tau_p ~ 0.2 (duct-cavity sudden start, 1000 x 4.3e-6 s).
///
/// Which forces the fluid feels back (model A momentum balance): drag (through K_sl), and every
/// explicit force whose model neither provides buoyancy nor reads the pressure gradient or the
/// viscous stress (those are the fluid's own stresses, already in its -eps grad p and viscous
/// terms): lift, virtual mass (its fluid-acceleration part plus the reaction m_add dv/dt of the
/// particle-inertia part), Basset history.
///
/// Data are structure-of-arrays held by the coupler and sized when the particle count changes; a
/// steady loop does not allocate. Per-particle state kept from one coupling step to the next (Basset
/// history, correction memory, previous velocity for the added-mass reaction) follows the particle
/// by the DEM's stable ids: when the ids at the indices change (the DEM reordered, removed or
/// inserted particles) the coupler moves that state to the new indices (allocating then only), and
/// a new particle starts without history.
#pragma once

#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/core/error.hpp>
#include <cfddem/core/gravity.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/coupling/composition_checks.hpp>
#include <cfddem/coupling/finiteness_check.hpp>
#include <cfddem/coupling/fluid_sampling.hpp>
#include <cfddem/coupling/force_set.hpp>
#include <cfddem/coupling/momentum.hpp>
#include <cfddem/coupling/particle_remap.hpp>
#include <cfddem/coupling/runaway_check.hpp>
#include <cfddem/coupling/start_checks.hpp>
#include <cfddem/coupling/time_step_advice.hpp>
#include <cfddem/coupling/transfer.hpp>
#include <cfddem/coupling/undisturbed_velocity.hpp>
#include <cfddem/coupling/validity_counts.hpp>
#include <cfddem/dem/concepts.hpp>
#include <cfddem/fluid/concepts.hpp>
#include <cfddem/fluid/void_fraction_rate.hpp>
#include <cfddem/models/drag/concepts.hpp>
#include <cfddem/models/force/basset.hpp>
#include <cfddem/models/force/concepts.hpp>
#include <cfddem/models/smoothing/concepts.hpp>
#include <cfddem/models/smoothing/none.hpp>
#include <cfddem/models/void_fraction/concepts.hpp>
#include <cfddem/models/void_fraction/divided.hpp>
#include <cfddem/models/void_fraction/void_fraction_field.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

namespace cfddem::coupling {

/// How the DEM applies the implicit drag within the interval.
enum class DragUpdate {
  current_velocity,  ///< F = beta (u_f - v_now) every DEM step (LIGGGHTS fix couple/cfd/force/implicit)
  crank_nicolson,    ///< LIGGGHTS' CrankNicolson alpha form (docs/reference.md 9.3), applied through the same hook
};

/// What the smoothing model smooths on the fluid side of the implicit coupling (docs/coupling.md).
enum class SmoothedExchange {
  /// implicit_force_balanced where the smoothing model offers smooth_reference(), else coefficient.
  automatic,
  /// K_sl and K_sl U_s, each as a field (U_s = smoothed K_sl U_s / smoothed K_sl): conserves
  /// sum V K_sl and sum V K_sl U_s, so the fluid's drag sink keeps the particles' total.
  coefficient,
  /// CFDEMcoupling-PUBLIC cfdemSolverPiso (docs/reference.md 7.1, 8.1): the implicit force density
  /// f_c = K_sl,c (U_s,c - U_c) smoothed as a vector, U_s by reference-field smoothing (measured
  /// cells kept, empty cells filled), then K_sl = |f_c| / |U_c - U_s,c| (0 below a slip of 1e-15 m/s,
  /// capped at 1e10 kg/(m^3 s) as CFDEMcoupling's KslLimit and, cfddem's addition, at the largest
  /// unsmoothed K_sl of the step, which the ratio of a small force and a small slip in a cell without
  /// beads can exceed by orders of magnitude (docs/coupling.md); capped cells are counted in
  /// CouplingBalance::ksl_capped_cells). The sink is then along the cell slip, not along f_c, so
  /// momentum is conserved only where the two are parallel (balance() shows the difference).
  implicit_force,
  /// implicit_force plus the remainder f_c - K_sl,c (U_s,c - U_c) as an explicit force density, so
  /// at the coupling instant the fluid gets exactly the smoothed force (momentum conserved to
  /// round-off, as sum V f is); the implicit part keeps the sink's stabilising K_sl.
  implicit_force_balanced,
};

/// Coupler settings (SI).
struct CouplerParams {
  double dt_fluid = 1e-4;       ///< fluid step = coupling time T_c [s]; an integer multiple of the DEM step
  /// How the models that do not sample the fluid themselves (Sampled<M, S>, fluid_sampling.hpp) get u_f.
  Interpolation interpolation = Interpolation::stencil;
  DragUpdate drag_update = DragUpdate::current_velocity;
  /// CN weight alpha in [0, 1]. The CN drag of docs/reference.md 9.3, k = beta dt / (2 m (1 + X)),
  ///   f = beta (u_f - [(1 - alpha) v + alpha v^{N+1/2}]),  v^{N+1/2} = (v + k (u_f - (1 - alpha) v)) / (1 + alpha k),
  /// simplifies to f = beta / (1 + alpha k) (u_f - v): the coupler hands the DEM beta / (1 + alpha k).
  double crank_nicolson_alpha = 0.5;
  double eps_min = 0.1;         ///< void-fraction floor (CFDEMcoupling alphaMin)
  /// Re-evaluate the DEM's coupling data (beta, u_f, explicit forces, X) with the fluid after its
  /// step (file comment, step 6): one more force evaluation per coupling step (no DEM, fluid or
  /// smoothing work). false: CFDEMcoupling's order, the DEM one interval further behind the fluid.
  bool refresh_dem_data = true;
  /// Added mass the DEM integrates with, as X = m_add / m (its kicks use m (1 + X)), and the
  /// fluid's reaction X m dv/dt: negative (default) takes m_add from the force models (the virtual-
  /// mass force's C_add rho_f V_p, consistent with the force); X >= 0 sets it for every particle
  /// apart from the force's coefficient, as LIGGGHTS's CAddRhoFluid (C_add rho_f / rho_p) does.
  double dem_added_mass_ratio = -1.0;
  /// Fields the smoothing acts on (only with a smoothing model and implicit momentum coupling; the
  /// implicit_force modes need a model with smooth_reference(), such as smoothing::ConstantDiffusion;
  /// automatic picks implicit_force_balanced, which conserves momentum, wherever it can).
  SmoothedExchange smoothed_exchange = SmoothedExchange::automatic;
  bool history = false;         ///< add the Basset history force (explicit, frozen over the interval)
  double history_window = 0.0;  ///< exact window of the history [s] (0: 10 coupling steps)
  /// Slip speed for the particle response time of the advice [m/s]; 0 uses each particle's slip at
  /// initialisation (at rest that is the Stokes time, which is optimistic for fast particles).
  double expected_slip = 0.0;
  bool override_advice = false;  ///< run even when the time-step advice refuses (experts)
  bool print_advice = true;      ///< print the advice table to stderr at initialize()
  AdviceBounds advice_bounds{};
  double interval_tolerance = 1e-9;  ///< allowed relative mismatch of dt_fluid / dt_dem from an integer
  /// Every coupling step, a particle faster than this factor x (fastest fluid + its terminal slip
  /// under its net weight + the larger of the fastest particle at the start and the DEM's expected
  /// impact speed) is a runaway: NumericalError
  /// (runaway_check.hpp, docs/stability.md "Runaway particles"). 0 disables the check.
  double runaway_speed_factor = 3.0;

  void validate() const {
    constexpr std::string_view o = "Coupler::Params";
    require_positive(o, "dt_fluid", dt_fluid, "s");
    require_in_range(o, "crank_nicolson_alpha", crank_nicolson_alpha, "", 0.0, Bound::closed, 1.0, Bound::closed);
    require_in_range(o, "eps_min", eps_min, "", 0.0, Bound::open, 1.0, Bound::open, "the usual floor is 0.1");
    require(std::isfinite(dem_added_mass_ratio), o, "dem_added_mass_ratio must be finite (negative: from the force models)");
    require_non_negative(o, "history_window", history_window, "s");
    require_non_negative(o, "expected_slip", expected_slip, "m/s");
    require_in_range(o, "interval_tolerance", interval_tolerance, "", 0.0, Bound::open, 1e-3, Bound::closed);
    require_non_negative(o, "runaway_speed_factor", runaway_speed_factor, "", "3 by default; 0 disables the check");
  }
};

/// Wall time spent in the parts of the coupling steps so far [s] (steady_clock; a few clock reads
/// per coupling step). void_fraction covers locating the particles, the stencils, eps_f and its
/// smoothing; forces covers interpolation, the force models and the spreading (with its smoothing)
/// of the fluid-side fields.
struct CouplerTimings {
  double dem = 0.0, void_fraction = 0.0, forces = 0.0, fluid = 0.0;
  [[nodiscard]] double total() const noexcept { return dem + void_fraction + forces + fluid; }
};

/// Conservation bookkeeping of the last coupling (exposed to observers and tests).
struct CouplingBalance {
  double time = 0.0;                    ///< coupling instant [s]
  long step = 0;                        ///< coupling steps done
  /// Sum over coupled particles of the coupling forces the fluid feels back (drag with the DEM's
  /// beta and the frozen u_f at the particles' velocities at the coupling instant, plus the reacted
  /// explicit forces) [N].
  Vec3 particle_force = Vec3::Zero();
  /// sum_c V_c (K_sl,c (U_s,c - U_c) + f_c) with the fluid's cell velocities U_c at the same
  /// instant: the force the fluid receives [N]. Equals -particle_force to round-off with stencil
  /// interpolation and drag-weighted U_s, without smoothing or with SmoothedExchange::
  /// implicit_force_balanced (to the smoothing solver's tolerance); not with `coefficient` (it keeps
  /// sum V K_sl U_s, not sum V K_sl U_c for a non-uniform U) nor `implicit_force`.
  Vec3 fluid_force = Vec3::Zero();
  /// Momentum given to the fluid and taken from the particles over the coming step, (fluid_force,
  /// -particle_force) times T_c [N s].
  Vec3 fluid_impulse = Vec3::Zero(), particle_impulse = Vec3::Zero();
  double particle_volume = 0.0;        ///< sum of the particle volumes [m^3]
  double deposited_volume = 0.0;       ///< sum_c (1 - eps_f) V_c after the floor [m^3]
  double lost_to_floor = 0.0;          ///< removed by eps_min [m^3]
  double lost_outside = 0.0;           ///< particles outside every fluid cell [m^3]
  Index uncoupled_particles = 0;
  /// Cells whose K_sl reached its cap, 1e10 kg/(m^3 s) or the largest unsmoothed K_sl (the
  /// SmoothedExchange::implicit_force modes only).
  Index ksl_capped_cells = 0;
  /// Force-model evaluations of this coupling step with a clamped input, resp. outside the fitted
  /// range (all models; per model and cumulative: Coupler::validity(), docs/stability.md).
  Index clamped_evaluations = 0, extrapolated_evaluations = 0;
  /// |fluid_force + particle_force| / max(|particle_force|, 1e-300).
  [[nodiscard]] double momentum_error() const noexcept {
    return (fluid_force + particle_force).norm() / std::max(particle_force.norm(), 1e-300);
  }
  /// (particle_volume - deposited - lost_to_floor - lost_outside) / particle_volume.
  [[nodiscard]] double volume_error() const noexcept {
    return particle_volume > 0.0
               ? std::abs(particle_volume - deposited_volume - lost_to_floor - lost_outside) / particle_volume
               : 0.0;
  }
};

namespace detail {
template <class FS>
struct ForceSetModels;
template <class... Ms>
struct ForceSetModels<ForceSet<Ms...>> {
  using type = std::tuple<Ms...>;
  static constexpr std::size_t size = sizeof...(Ms);
};
/// Whether the fluid feels the reaction of model M (see the file comment).
template <class M>
inline constexpr bool reacts_on_fluid_v = !drag::DragLaw<M> && !force::provides_buoyancy_v<M> &&
                                          !force::needs_pressure_gradient_v<M> && !force::needs_viscous_stress_v<M> &&
                                          !force::is_noop_v<M>;
template <class MC>
inline constexpr bool is_implicit_coupling_v =
    requires(MC m, const StructuredCells& g, const CellWeights& w, const ScalarField& b, const Vec3Field& v,
             ScalarField& k, Vec3Field& u) { m.assemble(g, w, b, v, k, u); };
template <class MC>
inline constexpr bool is_explicit_coupling_v =
    requires(const MC m, const StructuredCells& g, const CellWeights& w, const Vec3Field& f, Vec3Field& fd) {
      m.assemble(g, w, f, fd);
    };
/// One particle's forces split by where they go.
struct SplitForces {
  double beta = 0.0;               ///< implicit drag coefficient [kg/s]
  Vec3 force = Vec3::Zero();       ///< all explicit forces (to the DEM) [N]
  Vec3 reacted = Vec3::Zero();     ///< the explicit forces the fluid feels back [N]
  double added_mass = 0.0;         ///< [kg]
};
}  // namespace detail

template <fluid::FluidSolver Fluid, dem::DemEngine Dem, class Forces,
          void_fraction::VoidFractionModel VoidFraction = void_fraction::Divided,
          smoothing::SmoothingModel Smoothing = smoothing::None, class MomentumCoupling = ImplicitCoupling,
          correction::UndisturbedVelocityCorrection Correction = correction::None>
class Coupler {
  using Models = detail::ForceSetModels<Forces>;
  using Sampling_ = detail::SetSampling<Forces>;  // which models sample the fluid themselves
  // the fluid's optional queries and pressure meaning against the force models (composition_checks.hpp)
  static_assert(detail::CompositionCheck<Fluid, Forces>::value);
  static_assert(detail::is_implicit_coupling_v<MomentumCoupling> || detail::is_explicit_coupling_v<MomentumCoupling>,
                "Coupler: MomentumCoupling must be coupling::ImplicitCoupling or coupling::ExplicitCoupling (or "
                "provide the same assemble())");

 public:
  using Params = CouplerParams;
  using FluidType = Fluid;
  using DemType = Dem;
  using ForcesType = Forces;
  using CorrectionType = Correction;
  static constexpr bool implicit_momentum = detail::is_implicit_coupling_v<MomentumCoupling>;

  /// The coupler drives @p fluid and @p dem, which must outlive it (the user keeps them and may read
  /// them between steps). Throws InvalidArgument on bad parameters or a non-integer dt_fluid / dt_dem
  /// (naming both steps).
  Coupler(Fluid& fluid, Dem& dem, const Params& p = Params{}, const Forces& forces = Forces{},
          const VoidFraction& vf = VoidFraction{}, const Smoothing& smoothing = Smoothing{},
          const Correction& correction = Correction{})
      : fluid_(fluid),
        dem_(dem),
        p_((p.validate(), p)),
        forces_(forces),
        vff_(typename void_fraction::VoidFractionField<VoidFraction>::Params{p.eps_min}, vf),
        smoothing_(smoothing),
        correction_(correction) {
    const double ddem = static_cast<double>(dem_.dt());
    require_positive("Coupler", "DEM dt", ddem, "s");
    const double ratio = p_.dt_fluid / ddem;
    const double n = std::round(ratio);
    if (n < 1.0 || std::abs(ratio - n) > p_.interval_tolerance * std::max(1.0, ratio))
      throw InvalidArgument("Coupler::Params: dt_fluid = " + cfddem::detail::format_value(p_.dt_fluid) +
                            " s is not an integer multiple of the DEM step dt = " + cfddem::detail::format_value(ddem) +
                            " s (ratio " + cfddem::detail::format_value(ratio) + "); choose dt_fluid = n * " +
                            cfddem::detail::format_value(ddem) + " s with an integer n >= 1");
    interval_ = static_cast<int>(n);
    constexpr bool has_reference = requires(Smoothing& sm, const void_fraction::StructuredCells& g, Vec3Field& v,
                                            const ScalarField& pin) { sm.smooth_reference(g, v, pin, &v); };
    exchange_ = p_.smoothed_exchange;
    if (exchange_ == SmoothedExchange::automatic)
      exchange_ = implicit_momentum && has_reference ? SmoothedExchange::implicit_force_balanced
                                                     : SmoothedExchange::coefficient;
    if (exchange_ != SmoothedExchange::coefficient && !smoothing::is_noop_v<Smoothing>) {
      if (!implicit_momentum || !has_reference)
        throw InvalidArgument(std::string("Coupler::Params: smoothed_exchange = implicit_force(_balanced) needs implicit momentum "
                                          "coupling and a smoothing model with smooth_reference() "
                                          "(smoothing::ConstantDiffusion); this composition has ") +
                              std::string(MomentumCoupling::name) + " coupling and " + std::string(Smoothing::name) +
                              " smoothing");
    }
    t_ = static_cast<double>(fluid_.time());
    // pay only for what the force models read: the fluid skips the derived fields no model queries
    if constexpr (fluid::DerivedQuerySelection<Fluid>)
      fluid_.set_derived_queries(fluid::DerivedQueries{Forces::needs_vorticity, Forces::needs_fluid_acceleration,
                                                       Forces::needs_viscous_stress});
    if (p_.history) {
      force::BassetHistory::Params hp;
      hp.dt = p_.dt_fluid;
      hp.window = p_.history_window > 0.0 ? p_.history_window : 10.0 * p_.dt_fluid;
      hp.memory = std::max(10.0, hp.window);
      basset_.emplace(hp);
    }
  }

  // ---- the loop ----

  /// Brings the parts to one consistent start and computes the coupling data for it (steps 2-4
  /// without a fluid step), gathers the time-step advice and refuses out-of-bounds settings (unless
  /// override_advice). Refuses (InvalidArgument) a composition whose DEM, fluid and force models do
  /// not all use the same gravity (core/gravity.hpp, naming both vectors), DEM and fluid clocks that
  /// differ, a DEM domain (when the engine has a scene()) reaching outside the fluid grid, and
  /// particles in no fluid cell (coupling/start_checks.hpp). Hands the first eps_f to the fluid as
  /// its start state (fluid::VoidFractionStart: no d eps/dt over the first fluid step), so the user
  /// need not. Called by the first step() if the user did not. Postcondition: initialized().
  void initialize() {
    check_gravity_();
    check_start_clocks(static_cast<double>(fluid_.time()), static_cast<double>(dem_.time()), static_cast<double>(dem_.dt()));
    if constexpr (requires { dem_.scene().domain; }) check_fluid_covers_dem_domain(dem_.scene().domain, fluid_.cells());
    couple_();
    const void_fraction::CellWeights& w = vff_.weights();
    check_particles_coupled(static_cast<Index>(dem_.particle_count()), [&w](Index p) { return w.coupled(p); }, dem_.ids(),
                            dem_.positions(), fluid_.cells());
    if constexpr (fluid::VoidFractionStart<Fluid>) fluid_.initialize_void_fraction();
    build_advice_();
    if (p_.print_advice) std::fputs(advice_.table().c_str(), stderr);
    enforce(advice_, p_.override_advice);
    initialized_ = true;
  }
  /// Largest fluid step the fluid admits now [s] (the coupler's dt() must not exceed it).
  [[nodiscard]] double max_dt() const { return static_cast<double>(fluid_.max_dt()); }
  /// One coupling step: DEM interval, coupling data, one fluid step. Precondition (checked): dt() <=
  /// max_dt() (the fluid throws otherwise).
  void step() {
    if (!initialized_) initialize();
    const auto t0 = Clock::now();
    dem_.step(interval_);
    timings_.dem += seconds_since_(t0);
    t_ += p_.dt_fluid;
    couple_();
    const auto t1 = Clock::now();
    fluid_.step(p_.dt_fluid);
    timings_.fluid += seconds_since_(t1);
    if (p_.refresh_dem_data) {
      const auto t2 = Clock::now();
      refresh_dem_data_();
      timings_.forces += seconds_since_(t2);
    }
    ++steps_;
  }

  // ---- state ----
  [[nodiscard]] bool initialized() const noexcept { return initialized_; }
  [[nodiscard]] double time() const noexcept { return t_; }
  [[nodiscard]] double dt() const noexcept { return p_.dt_fluid; }
  [[nodiscard]] long steps() const noexcept { return steps_; }
  /// DEM steps per coupling step.
  [[nodiscard]] int interval() const noexcept { return interval_; }
  [[nodiscard]] const Params& params() const noexcept { return p_; }
  /// What the smoothing acts on (CouplerParams::smoothed_exchange with `automatic` resolved).
  [[nodiscard]] SmoothedExchange smoothed_exchange() const noexcept { return exchange_; }
  [[nodiscard]] Fluid& fluid() noexcept { return fluid_; }
  [[nodiscard]] const Fluid& fluid() const noexcept { return fluid_; }
  [[nodiscard]] Dem& dem() noexcept { return dem_; }
  [[nodiscard]] const Dem& dem() const noexcept { return dem_; }
  [[nodiscard]] const Forces& forces() const noexcept { return forces_; }
  [[nodiscard]] const Correction& correction() const noexcept { return correction_; }
  /// The smoothing model (to time or tune it between steps; its parameters act from the next coupling).
  [[nodiscard]] Smoothing& smoothing() noexcept { return smoothing_; }
  [[nodiscard]] const Smoothing& smoothing() const noexcept { return smoothing_; }
  [[nodiscard]] const CouplingBalance& balance() const noexcept { return balance_; }
  /// Per force model: evaluations outside its stated validity range so far (report() prints them).
  [[nodiscard]] const ValidityCounts<Forces>& validity() const noexcept { return validity_; }
  [[nodiscard]] const TimeStepAdvice& advice() const noexcept { return advice_; }
  [[nodiscard]] const CouplerTimings& timings() const noexcept { return timings_; }
  /// The momentum-coupling policy (to set its options, e.g. ImplicitCoupling::average).
  [[nodiscard]] MomentumCoupling& momentum_coupling() noexcept { return momentum_; }
  /// Per-particle data of the last coupling (index = DEM index then).
  [[nodiscard]] const ScalarField& beta() const noexcept { return beta_; }                 ///< drag coefficient [kg/s]
  [[nodiscard]] const Vec3Field& fluid_velocity() const noexcept { return u_f_; }          ///< u_f handed to the DEM [m/s]
  [[nodiscard]] const Vec3Field& interpolated_velocity() const noexcept { return u_int_; } ///< before correction [m/s]
  [[nodiscard]] const Vec3Field& self_velocity() const noexcept { return u_self_; }        ///< correction estimate [m/s]
  [[nodiscard]] const Vec3Field& explicit_force() const noexcept { return f_exp_; }        ///< [N]
  [[nodiscard]] const ScalarField& particle_void_fraction() const noexcept { return eps_p_; }
  /// Whether particle @p p lies in a fluid cell at the last coupling (uncoupled ones have zero data).
  /// Whether particle @p p was coupled at the last coupling step (false for one the coupler has not
  /// spread yet: after a restart the weights are rebuilt by the first step).
  [[nodiscard]] bool coupled(Index p) const { return p < vff_.weights().size() && vff_.weights().coupled(p); }
  /// The force-model input of particle @p p (of the models that follow CouplerParams::interpolation)
  /// for its current position and velocity and its u_f, eps_f of the last coupling, with the
  /// fluid's fields now: read-only, for per-model output
  /// (coupling/force_breakdown.hpp). Between step() calls with refresh_dem_data (the default) it is
  /// the input the DEM's explicit forces were computed from; without, the fluid has stepped since.
  [[nodiscard]] force::ForceInput particle_input(Index p) const { return particle_inputs_(p).uniform; }
  /// The input model M of the force set reads, as particle_input(): its own sampling for a
  /// Sampled<M, S> (fluid_sampling.hpp), particle_input(p) otherwise. Precondition: coupled(p).
  template <class M>
  [[nodiscard]] force::ForceInput model_input(Index p) const {
    return particle_inputs_(p).template of<M>();
  }
  /// Cell fields of the last coupling (before the copy into the fluid).
  [[nodiscard]] const ScalarField& void_fraction() const noexcept { return eps_; }
  [[nodiscard]] const ScalarField& exchange_coefficient() const noexcept { return ksl_; }
  [[nodiscard]] const Vec3Field& force_density() const noexcept { return fdens_; }
  [[nodiscard]] const Vec3Field& cell_particle_velocity() const noexcept { return us_; }  ///< U_s [m/s]

  // ---- checkpoint (coupler_state_io.hpp, docs/checkpoint.md) ----
  /// Writes the fluid's, the DEM's, the correction's and the coupler's sections (the complete state).
  void save_state(checkpoint::Writer& w) const;
  /// Reads them back into parts built with the same configuration (throws InvalidArgument naming
  /// any mismatch; after a failed load the parts must be rebuilt).
  void load_state(checkpoint::Reader& r);
  /// The composition's policy names (the kind of section "coupler").
  [[nodiscard]] static std::string checkpoint_kind();
  /// The coupler's parameters a saved state is valid with.
  [[nodiscard]] std::uint64_t config_hash() const;

 private:
  Fluid& fluid_;
  Dem& dem_;
  Params p_;
  Forces forces_;
  void_fraction::VoidFractionField<VoidFraction> vff_;
  [[no_unique_address]] Smoothing smoothing_;
  [[no_unique_address]] Correction correction_;
  [[no_unique_address]] MomentumCoupling momentum_;
  ExplicitCoupling explicit_;
  std::optional<force::BassetHistory> basset_;
  force::BassetHistory::State basset_state_;
  int interval_ = 1;
  double t_ = 0.0;
  long steps_ = 0;
  bool initialized_ = false, have_v_prev_ = false;
  IdTracker ids_;
  CouplingBalance balance_;
  ValidityCounts<Forces> validity_;
  TimeStepAdvice advice_;
  double v0_max_ = -1.0;  ///< fastest particle at the first coupling (runaway bound), -1 before it
  double gravity_norm_ = 0.0;  ///< |g| of the composition (0 if no part declares one)
  CouplerTimings timings_;
  using Clock = std::chrono::steady_clock;
  static double seconds_since_(Clock::time_point t0) noexcept {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }
  // cell fields
  ScalarField eps_, ksl_;
  Vec3Field u_cells_, us_, fdens_, ksl_us_;
  ScalarField eps_s_, ksl_s_;   // last smoothed fields (warm starts)
  Vec3Field ksl_us_s_, fdens_s_;
  Vec3Field fimp_, fimp_s_, us_ref_s_;  // SmoothedExchange::implicit_force: force density, warm starts
  ScalarField pin_;                     // its reference-field mask (1e5 in cells with particles)
  Index ksl_capped_ = 0;
  SmoothedExchange exchange_ = SmoothedExchange::coefficient;  // smoothed_exchange with automatic resolved
  // particle fields
  ScalarField d_, vol_, eps_p_, beta_, beta_dem_, m_add_;
  Vec3Field u_int_, u_self_, u_f_, f_exp_, f_react_, v_fs_, v_prev_, f_bas_;

  /// Smooths @p f, warm-starting from its last smoothed value @p last when the model can (the fields
  /// change little from one coupling step to the next), and keeps the result in @p last.
  template <class F>
  void smooth_(const void_fraction::StructuredCells& g, F& f, F& last) {
    if constexpr (requires { smoothing_.smooth(g, f, last); }) {
      if (last.size() == f.size()) smoothing_.smooth(g, f, last);
      else smoothing_.smooth(g, f);
      last = f;
    } else {
      smoothing_.smooth(g, f);
    }
  }

  /// SmoothedExchange::implicit_force (CouplerParams): CFDEMcoupling's smoothing of the implicit
  /// exchange. ksl_ and us_ hold the unsmoothed K_sl and U_s on entry and the smoothed ones on exit.
  void smooth_implicit_force_(const void_fraction::StructuredCells& g) {
    if constexpr (requires(Vec3Field& v, const ScalarField& pin) { smoothing_.smooth_reference(g, v, pin, &v); }) {
      constexpr double pinned = 1e5;     // CFDEMcoupling's NLarge
      constexpr double ksl_limit = 1e10;  // CFDEMcoupling's KslLimit [kg/(m^3 s)]
      const Index n = g.size();
      fimp_.resize(3, n);
      pin_.resize(n);
      double k_max = 0.0;  // the largest unsmoothed K_sl: no cell's smoothed K_sl may exceed it
      for (Index c = 0; c < n; ++c) {
        fimp_.col(c) = ksl_[c] * (us_.col(c) - u_cells_.col(c));
        pin_[c] = ksl_[c] > 0.0 ? pinned : 0.0;
        k_max = std::max(k_max, ksl_[c]);
      }
      smooth_(g, fimp_, fimp_s_);
      smoothing_.smooth_reference(g, us_, pin_, us_ref_s_.cols() == n ? &us_ref_s_ : nullptr);
      us_ref_s_ = us_;
      const double cap = std::min(ksl_limit, k_max);
      for (Index c = 0; c < n; ++c) {
        const double slip = (u_cells_.col(c) - us_.col(c)).norm();
        double k = g.is_fluid(c) && slip > 1e-15 ? fimp_.col(c).norm() / slip : 0.0;
        if (k > cap) {
          k = cap;
          ++ksl_capped_;
        }
        ksl_[c] = k;
      }
    } else {
      throw InvalidArgument(std::string("Coupler: smoothed_exchange = implicit_force needs a smoothing model with "
                                        "smooth_reference() (smoothing::ConstantDiffusion); ") +
                            std::string(Smoothing::name) + " has none");
    }
  }
  /// Sizes the per-step particle arrays (recomputed every coupling step, nothing to keep).
  void resize_(Index n) {
    if (beta_.size() == n) return;
    for (ScalarField* f : {&d_, &vol_, &eps_p_, &beta_, &beta_dem_, &m_add_}) f->setZero(n);
    for (Vec3Field* f : {&u_int_, &u_self_, &u_f_, &f_exp_, &f_react_, &v_fs_, &f_bas_}) f->setZero(3, n);
    validity_.resize(n);
  }
  /// The finiteness and bounds check of the particles' coupling data (finiteness_check.hpp).
  void check_particles_() const {
    check_particle_data(ParticleCouplingData{&vff_.weights(), &beta_, &f_exp_, &u_int_, &u_f_, &eps_p_}, dem_.ids(),
                        CheckContext{steps_, t_});
  }
  /// The runaway bound (runaway_check.hpp) with the fluid's fastest cell at this coupling instant;
  /// the fastest particle of the first call (initialize) is the bound's start speed.
  void check_speeds_(const Vec3Field& v, const ScalarField& m) {
    if (!(p_.runaway_speed_factor > 0.0)) return;
    if (v0_max_ < 0.0) {
      v0_max_ = v.cols() > 0 ? v.colwise().norm().maxCoeff() : 0.0;
      std::optional<Vec3> g = gravity_of(dem_);  // (check_gravity_ made every declared one equal)
      if (!g) g = gravity_of(fluid_);
      forces_.for_each([&](const auto& fm) {
        if (!g) g = gravity_of(fm);
      });
      gravity_norm_ = g ? g->norm() : 0.0;
    }
    SpeedBound b;
    b.factor = p_.runaway_speed_factor;
    b.fluid_max = u_cells_.cols() > 0 ? u_cells_.colwise().norm().maxCoeff() : 0.0;
    b.initial_max = v0_max_;
    if constexpr (requires { dem_.params().expected_impact_speed; })
      b.impact_speed = static_cast<double>(dem_.params().expected_impact_speed);
    b.gravity = gravity_norm_;
    b.rho_f = static_cast<double>(fluid_.density());
    check_particle_speeds(v, m, vol_, beta_, dem_.ids(), b, CheckContext{steps_, t_});
  }
  /// Moves the state kept across coupling steps to the current indices when the DEM's ids changed.
  void follow_particles_(Index n) {
    if (!ids_.update(dem_.ids())) return;
    const std::span<const Index> old = ids_.old_index_of_new();
    require(static_cast<Index>(old.size()) == n, "Coupler", "the DEM's ids() must hold particle_count() entries");
    // previous velocity: a new particle gets its current one (no added-mass reaction at its first step)
    Vec3Field vp(3, n);
    for (Index i = 0; i < n; ++i) vp.col(i) = old[i] >= 0 ? Vec3(v_prev_.col(old[i])) : Vec3(dem_.velocities().col(i));
    v_prev_ = std::move(vp);
    if (basset_) {
      if (basset_state_.size() == 0) basset_state_ = basset_->make_state(n);
      else basset_state_.remap(old);
    }
    if constexpr (!correction::is_noop_v<Correction>) correction_.remap(old);
  }

  template <std::size_t I, class In>
  void add_model_(const In& ins, detail::SplitForces& out) const noexcept {
    using M = std::tuple_element_t<I, typename Models::type>;
    const M& m = forces_.template get<I>();
    const force::ForceInput& in = detail::input_of<M>(ins);
    if constexpr (force::is_noop_v<M>) {
      (void)m;
    } else if constexpr (drag::DragLaw<M>) {
      out.beta += static_cast<double>(m.beta(drag_input(in)));
    } else {
      const Vec3 f = m.force(in);
      out.force += f;
      if constexpr (detail::reacts_on_fluid_v<M>) out.reacted += f;
      if constexpr (force::has_added_mass_v<M>) out.added_mass += static_cast<double>(m.added_mass(in));
    }
  }
  /// The added mass the DEM integrates with (CouplerParams::dem_added_mass_ratio).
  [[nodiscard]] double dem_added_mass_(const detail::SplitForces& s, double m) const noexcept {
    return p_.dem_added_mass_ratio >= 0.0 ? p_.dem_added_mass_ratio * m : s.added_mass;
  }
  /// Every model for one particle; @p in: one force::ForceInput for all, or detail::ModelInputs.
  template <class In>
  [[nodiscard]] detail::SplitForces evaluate_(const In& in) const noexcept {
    detail::SplitForces out;
    [&]<std::size_t... I>(std::index_sequence<I...>) { (add_model_<I>(in, out), ...); }(
        std::make_index_sequence<Models::size>{});
    return out;
  }

  /// The force-model input of particle p for slip u_r (fluid fields sampled at its centre x).
  [[nodiscard]] force::ForceInput input_(Index p, const Vec3& x, const Vec3& u_r) const {
    force::ForceInput in;
    in.d = d_[p];
    in.volume = vol_[p];
    in.u_r = u_r;
    in.eps_f = eps_p_[p];
    in.rho_f = static_cast<double>(fluid_.density());
    in.nu = static_cast<double>(fluid_.viscosity());
    if constexpr (Sampling_::uniform_vorticity) in.vorticity = fluid_.vorticity_at(x);
    if constexpr (Forces::needs_spin) in.spin = dem_.angular_velocities().col(p);
    if constexpr (Sampling_::uniform_pressure_gradient) {
      in.grad_p = in.rho_f * fluid_.pressure_gradient_at(x);
      if constexpr (!correction::is_noop_v<Correction>) in.grad_p -= correction_.self_pressure_gradient(p);
    }
    if constexpr (Sampling_::uniform_fluid_acceleration) in.fluid_acceleration = fluid_.acceleration_at(x);
    if constexpr (Sampling_::uniform_viscous_stress) in.div_tau = in.rho_f * fluid_.viscous_stress_divergence_at(x);
    return in;
  }
  /// The samplings of the fluid over the cell fields of the last coupling (fluid_sampling.hpp).
  [[nodiscard]] FluidSampler<Fluid> sampler_(const void_fraction::StructuredCells& g) const noexcept {
    return FluidSampler<Fluid>{fluid_, g, vff_.weights(), u_cells_, eps_};
  }
  /// Every model's input for particle p at x with velocity v, own disturbance us and the drag's
  /// u_f = uf: the uniform one (CouplerParams::interpolation) and those of the Sampled models.
  [[nodiscard]] detail::ModelInputs<Forces> inputs_(const FluidSampler<Fluid>& fs, Index p, const Vec3& x, const Vec3& v,
                                                    const Vec3& uf, const Vec3& us) const {
    (void)fs;
    Vec3 ur = uf - v;  // the drag's slip; the others' differs only when the drag samples itself
    if constexpr (Sampling_::drag_sampled) ur = (fs.velocity(p_.interpolation, p, x) - us) - v;
    detail::ModelInputs<Forces> in{input_(p, x, ur)};
    if constexpr (Sampling_::any) {
      Vec3 gp = Vec3::Zero();
      if constexpr (!correction::is_noop_v<Correction> && Sampling_::cell_pressure_gradient)
        gp = correction_.self_pressure_gradient(p);
      fs.fill(in, p, x, us, v, gp);
    }
    return in;
  }
  /// inputs_() at the particle's current position and velocity with its u_f of the last coupling.
  [[nodiscard]] detail::ModelInputs<Forces> particle_inputs_(Index p) const {
    const void_fraction::StructuredCells g = structured_cells(fluid_.cells());
    return inputs_(sampler_(g), p, dem_.positions().col(p), dem_.velocities().col(p), u_f_.col(p), u_self_.col(p));
  }

  void couple_() {
    const auto t_vf = Clock::now();
    const void_fraction::StructuredCells g = structured_cells(fluid_.cells());
    const Index n = static_cast<Index>(dem_.particle_count());
    follow_particles_(n);
    resize_(n);
    const Vec3Field& x = dem_.positions();
    const Vec3Field& v = dem_.velocities();
    const ScalarField& r = dem_.radii();
    const ScalarField& m = dem_.masses();
    const double rho = static_cast<double>(fluid_.density());
    const double nu = static_cast<double>(fluid_.viscosity());
    const double tc = p_.dt_fluid;
    check_positions(x, dem_.ids(), CheckContext{steps_, t_});

    // 2. void fraction (+ smoothing)
    const void_fraction::VoidFractionReport rep = vff_.update(g, x, r, eps_);
    if constexpr (!smoothing::is_noop_v<Smoothing>) {
      if constexpr (requires { smoothing_.smooth_bounded(g, eps_, 0.0, 1.0, eps_s_); }) {
        if (eps_s_.size() == eps_.size()) smoothing_.smooth_bounded(g, eps_, p_.eps_min, 1.0, eps_s_);
        else smoothing_.smooth_bounded(g, eps_, p_.eps_min, 1.0);
        eps_s_ = eps_;
      } else {
        smoothing_.smooth_bounded(g, eps_, p_.eps_min, 1.0);
      }
    }
    const void_fraction::CellWeights& w = vff_.weights();
    sample_cell_velocity(fluid_, g, u_cells_);  // the stencil interpolation and the bookkeeping read it
    interpolate_to_particles(w, eps_, eps_p_, 1.0);
    const auto t_forces = Clock::now();
    timings_.void_fraction += std::chrono::duration<double>(t_forces - t_vf).count();

    // 3. forces
    if constexpr (!correction::is_noop_v<Correction>)
      correction_.begin(correction::Context{rho, nu, g.h[0], tc, static_cast<double>(fluid_.time())}, n);
    const bool cn = p_.drag_update == DragUpdate::crank_nicolson;
    const double ddem = static_cast<double>(dem_.dt());
    const bool vprev = have_v_prev_;
    const FluidSampler<Fluid> fs = sampler_(g);
#pragma omp parallel for schedule(static)
    for (Index p = 0; p < n; ++p) {
      d_[p] = 2.0 * r[p];
      vol_[p] = 4.0 / 3.0 * pi * r[p] * r[p] * r[p];
      if (!w.coupled(p)) {
        beta_[p] = beta_dem_[p] = m_add_[p] = 0.0;
        u_int_.col(p).setZero();
        u_self_.col(p).setZero();
        u_f_.col(p).setZero();
        f_exp_.col(p).setZero();
        f_react_.col(p).setZero();
        v_fs_.col(p) = v.col(p);
        continue;
      }
      const Vec3 xp = x.col(p), vp = v.col(p);
      const Vec3 ui = fs.template drag_velocity<Forces>(p_.interpolation, p, xp);
      u_int_.col(p) = ui;
      Vec3 us = Vec3::Zero();
      if constexpr (!correction::is_noop_v<Correction>)
        us = correction_.self_velocity(p, correction::ParticleState{vp - ui, vol_[p], eps_p_[p]});
      u_self_.col(p) = us;
      const Vec3 uf = ui - us;
      u_f_.col(p) = uf;
      const detail::ModelInputs<Forces> in = inputs_(fs, p, xp, vp, uf, us);
      detail::SplitForces s = evaluate_(in);
      validity_.record(forces_, p, in);
      if (basset_) {  // with the drag's slip
        const Vec3 fb = basset_->advance(basset_state_, p, uf - vp, d_[p], in.uniform.rho_f, in.uniform.nu);
        f_bas_.col(p) = fb;  // kept for refresh_dem_data_()
        s.force += fb;
        s.reacted += fb;
      }
      const double m_add = store_dem_data_(p, s, m[p], cn, ddem);
      Vec3 react = s.reacted;
      if (vprev) react += m_add * (vp - v_prev_.col(p)) / tc;  // reaction of -m_add dv/dt
      f_react_.col(p) = react;
      v_fs_.col(p) = vp + us;  // beta (u_i - (v + u_self)) = beta (u_f - v): exact balance with the correction
      if constexpr (!correction::is_noop_v<Correction>)
        correction_.record(p, -(beta_dem_[p] * (uf - vp) + react) * tc);
    }
    check_particles_();
    check_speeds_(v, m);
    const auto [clamped, extrapolated] = validity_.tally(w);
    hand_to_dem_();  // DEM coupling data for the next interval
    v_prev_ = v;
    have_v_prev_ = true;

    // bookkeeping, particle side: what the fluid must get back (drag with the DEM's coefficient)
    CouplingBalance bal;
    bal.time = t_;
    bal.step = steps_;
    for (Index p = 0; p < n; ++p)
      if (w.coupled(p)) bal.particle_force += beta_dem_[p] * (u_f_.col(p) - v.col(p)) + f_react_.col(p);

    // 4. fluid-side fields
    if constexpr (implicit_momentum) {
      momentum_.assemble(g, w, beta_dem_, v_fs_, ksl_, us_);
      explicit_.assemble(g, w, f_react_, fdens_);
    } else {
      for (Index p = 0; p < n; ++p) f_react_.col(p) += beta_dem_[p] * (u_f_.col(p) - v.col(p));
      momentum_.assemble(g, w, f_react_, fdens_);
      ksl_.setZero(g.size());
      us_.setZero(3, g.size());
    }
    ksl_capped_ = 0;
    if constexpr (!smoothing::is_noop_v<Smoothing>) {
      if (implicit_momentum && exchange_ != SmoothedExchange::coefficient) {
        smooth_implicit_force_(g);
        smooth_(g, fdens_, fdens_s_);
        if (exchange_ == SmoothedExchange::implicit_force_balanced)
          for (Index c = 0; c < g.size(); ++c) fdens_.col(c) += fimp_.col(c) - ksl_[c] * (us_.col(c) - u_cells_.col(c));
      } else {
        ksl_us_.resize(3, g.size());
        for (Index c = 0; c < g.size(); ++c) ksl_us_.col(c) = ksl_[c] * us_.col(c);
        smooth_(g, ksl_, ksl_s_);
        smooth_(g, ksl_us_, ksl_us_s_);
        for (Index c = 0; c < g.size(); ++c) us_.col(c) = ksl_[c] > 0.0 ? Vec3(ksl_us_.col(c) / ksl_[c]) : Vec3::Zero();
        smooth_(g, fdens_, fdens_s_);
      }
    }

    // bookkeeping, fluid side (before the fluid step, with the same U_c the particles saw)
    for (Index c = 0; c < g.size(); ++c) {
      if (!g.is_fluid(c)) continue;
      bal.fluid_force += g.cell_volume(c) * (ksl_[c] * (us_.col(c) - u_cells_.col(c)) + fdens_.col(c));
    }
    bal.fluid_impulse = bal.fluid_force * tc;
    bal.particle_impulse = -bal.particle_force * tc;
    bal.particle_volume = rep.particle_volume;
    bal.deposited_volume = rep.deposited;
    bal.lost_to_floor = rep.lost_to_floor;
    bal.lost_outside = rep.lost_outside;
    bal.uncoupled_particles = rep.uncoupled_particles;
    bal.ksl_capped_cells = ksl_capped_;
    bal.clamped_evaluations = clamped;
    bal.extrapolated_evaluations = extrapolated;
    balance_ = bal;
    check_cell_fields(eps_, ksl_, CheckContext{steps_, t_});

    // 5. hand the fields to the fluid (its step follows)
    copy_to(eps_, fluid_.void_fraction());
    copy_to(ksl_, fluid_.exchange_coefficient());
    fluid_.particle_velocity() = us_;
    fluid_.force_density() = fdens_;
    timings_.forces += seconds_since_(t_forces);
  }

  /// Step 6 of the file comment: the particles' coupling data for the coming DEM interval from the
  /// fluid after its step, with the positions, stencils, eps_f and correction estimate of couple_()
  /// (the particles have not moved since). The Basset force of couple_() is reused (its history is
  /// advanced once per coupling step). The fluid-side fields and the balance stay those of couple_();
  /// beta(), fluid_velocity(), interpolated_velocity() and explicit_force() then hold what the DEM uses.
  void refresh_dem_data_() {
    const void_fraction::StructuredCells g = structured_cells(fluid_.cells());
    const Index n = static_cast<Index>(dem_.particle_count());
    const Vec3Field& x = dem_.positions();
    const Vec3Field& v = dem_.velocities();
    const ScalarField& m = dem_.masses();
    const void_fraction::CellWeights& w = vff_.weights();
    sample_cell_velocity(fluid_, g, u_cells_);
    const bool cn = p_.drag_update == DragUpdate::crank_nicolson;
    const double ddem = static_cast<double>(dem_.dt());
    const FluidSampler<Fluid> fs = sampler_(g);
#pragma omp parallel for schedule(static)
    for (Index p = 0; p < n; ++p) {
      if (!w.coupled(p)) continue;  // couple_() zeroed its data
      const Vec3 xp = x.col(p), vp = v.col(p), us = u_self_.col(p);
      const Vec3 ui = fs.template drag_velocity<Forces>(p_.interpolation, p, xp);
      u_int_.col(p) = ui;
      const Vec3 uf = ui - us;
      u_f_.col(p) = uf;
      detail::SplitForces s = evaluate_(inputs_(fs, p, xp, vp, uf, us));
      if (basset_) s.force += f_bas_.col(p);
      (void)store_dem_data_(p, s, m[p], cn, ddem);
    }
    check_particles_();
    hand_to_dem_();
  }

  /// The per-particle results of one force evaluation that the DEM receives; returns the added mass.
  double store_dem_data_(Index p, const detail::SplitForces& s, double m, bool cn, double ddem) noexcept {
    const double m_add = dem_added_mass_(s, m);
    beta_[p] = s.beta;
    beta_dem_[p] = cn ? s.beta / (1.0 + p_.crank_nicolson_alpha * s.beta * ddem / (2.0 * m * (1.0 + m_add / m)))
                      : s.beta;
    m_add_[p] = m_add;
    f_exp_.col(p) = s.force;
    return m_add;
  }
  /// Copies beta, u_f, the explicit forces and X = m_add / m into the DEM's coupling arrays.
  void hand_to_dem_() {
    const Index n = static_cast<Index>(dem_.particle_count());
    const ScalarField& m = dem_.masses();
    ScalarField& b = dem_.coupling_beta();
    Vec3Field& uf = dem_.coupling_fluid_velocity();
    Vec3Field& fe = dem_.coupling_force();
    Vec3Field& te = dem_.coupling_torque();
    ScalarField& xa = dem_.added_mass_coefficient();
    require(b.size() == n && uf.cols() == n && fe.cols() == n && te.cols() == n && xa.size() == n, "Coupler",
            "the DEM's coupling arrays must hold particle_count() entries");
    for (Index p = 0; p < n; ++p) {
      b[p] = beta_dem_[p];
      uf.col(p) = u_f_.col(p);
      fe.col(p) = f_exp_.col(p);
      te.col(p).setZero();
      xa[p] = m_add_[p] / m[p];
    }
  }

  /// Every part that uses gravity (the DEM, the fluid, each force model) must use the same vector.
  void check_gravity_() const {
    GravityCheck g("Coupler");
    g.add("the DEM engine", dem_).add("the fluid '" + std::string(Fluid::name) + "'", fluid_);
    forces_.for_each([&](const auto& m) {
      g.add("the force model '" + std::string(std::remove_cvref_t<decltype(m)>::name) + "'", m);
    });
  }

  void build_advice_() {
    AdviceInput in;
    const auto lim = dem_.limits();
    const dem::TimeStepLimits L = lim;
    in.dt_dem = static_cast<double>(dem_.dt());
    in.dem_limit = L.smallest;
    in.dem_limit_name = L.smallest_name;
    in.dt_fluid = p_.dt_fluid;
    in.fluid_max_dt = static_cast<double>(fluid_.max_dt());
    const Index n = static_cast<Index>(dem_.particle_count());
    const fluid::CellGridView cv = fluid_.cells();
    double vmin = INFINITY;
    for (std::size_t c = 0; c < cv.volume.size(); ++c)
      if (cv.volume[c] > 0.0) vmin = std::min(vmin, cv.volume[c]);
    in.cell_volume_min = std::isfinite(vmin) ? vmin : 0.0;
    double tau = INFINITY, vpmax = 0.0, dsum = 0.0, chi = INFINITY;
    const Vec3Field& x = dem_.positions();
    const double rho_f = static_cast<double>(fluid_.density());
    for (Index p = 0; p < n; ++p) {
      vpmax = std::max(vpmax, vol_[p]);
      if (vol_[p] > 0.0) chi = std::min(chi, dem_.masses()[p] / (vol_[p] * rho_f));
      dsum += d_[p];
      double b = beta_[p];
      if (p_.expected_slip > 0.0) b = evaluate_(input_(p, x.col(p), Vec3(p_.expected_slip, 0.0, 0.0))).beta;
      if (b > 0.0) tau = std::min(tau, (dem_.masses()[p] + m_add_[p]) / b);
    }
    in.tau_p_min = tau;
    in.density_ratio_min = std::isfinite(chi) ? chi : NAN;
    in.particle_volume_max = vpmax;
    in.d_mean = n > 0 ? dsum / static_cast<double>(n) : 0.0;
    if constexpr (requires { smoothing_.params().length; }) in.smoothing_length = smoothing_.params().length;
    if constexpr (requires { { fluid_.void_fraction_rate() } -> std::same_as<fluid::VoidFractionRate>; })
      in.finite_difference_rate = fluid_.void_fraction_rate() == fluid::VoidFractionRate::finite_difference;
    advice_ = advise(in, p_.advice_bounds);
  }
};

}  // namespace cfddem::coupling

#include <cfddem/coupling/coupler_state_io.hpp>  // the definitions of save_state / load_state

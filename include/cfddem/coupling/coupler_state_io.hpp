// SPDX-License-Identifier: MIT
/// @file coupler_state_io.hpp  Coupler::save_state / load_state: one call for the complete state of
/// a coupled simulation (docs/checkpoint.md).
///
/// Writes the fluid's section ("fluid"), the DEM's ("dem"), the correction's ("correction", when the
/// composition has one) and the coupler's own ("coupler": the composition's policy names and
/// parameters, the clock and step counter, the per-particle memory kept from one coupling step to
/// the next, i.e. the Basset histories, the previous velocities and the ids they belong to, and the
/// cell and particle fields of the last coupling, including the smoothing's warm starts). Each part
/// saves its own state through its save_state / load_state members (checkpoint::Checkpointable); a
/// composition with a part that has none does not compile when checkpointed (the static_assert
/// names the part). Per-run diagnostics (timings, the validity tallies, the time-step advice) are
/// not saved: they restart from zero in the restarted run.
#pragma once

#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/coupling/coupler.hpp>

#include <string>
#include <string_view>

namespace cfddem::coupling {

namespace detail {
template <class T>
std::string policy_name() {
  std::string s = "unnamed";
  if constexpr (requires { T::name; }) s = std::string(T::name);
  if constexpr (is_sampled_v<T>)  // a model with its own sampling (fluid_sampling.hpp) is another composition
    s += T::sampling == Sampling::cell ? "@cell" : T::sampling == Sampling::stencil ? "@stencil" : "@point";
  return s;
}
template <class FS>
struct ForceNames;
template <class... Ms>
struct ForceNames<ForceSet<Ms...>> {
  static std::string get() {
    std::string s;
    ((s += (s.empty() ? "" : "+") + policy_name<Ms>()), ...);
    return s;
  }
};
}  // namespace detail

template <fluid::FluidSolver Fluid, dem::DemEngine Dem, class Forces, void_fraction::VoidFractionModel VoidFraction,
          smoothing::SmoothingModel Smoothing, class MomentumCoupling, correction::UndisturbedVelocityCorrection Correction>
std::string Coupler<Fluid, Dem, Forces, VoidFraction, Smoothing, MomentumCoupling, Correction>::checkpoint_kind() {
  return "coupling::Coupler<" + detail::policy_name<Fluid>() + ",dem," + detail::ForceNames<Forces>::get() + "," +
         detail::policy_name<VoidFraction>() + "," + detail::policy_name<Smoothing>() + "," +
         detail::policy_name<MomentumCoupling>() + "," + detail::policy_name<Correction>() + ">";
}

template <fluid::FluidSolver Fluid, dem::DemEngine Dem, class Forces, void_fraction::VoidFractionModel VoidFraction,
          smoothing::SmoothingModel Smoothing, class MomentumCoupling, correction::UndisturbedVelocityCorrection Correction>
std::uint64_t Coupler<Fluid, Dem, Forces, VoidFraction, Smoothing, MomentumCoupling, Correction>::config_hash() const {
  checkpoint::ConfigHash h;
  h.add(p_.dt_fluid).add(p_.interpolation).add(p_.drag_update).add(p_.crank_nicolson_alpha).add(p_.eps_min);
  h.add(p_.refresh_dem_data).add(p_.dem_added_mass_ratio).add(exchange_).add(p_.history).add(p_.history_window);
  h.add(interval_);
  return h.value();
}

template <fluid::FluidSolver Fluid, dem::DemEngine Dem, class Forces, void_fraction::VoidFractionModel VoidFraction,
          smoothing::SmoothingModel Smoothing, class MomentumCoupling, correction::UndisturbedVelocityCorrection Correction>
void Coupler<Fluid, Dem, Forces, VoidFraction, Smoothing, MomentumCoupling, Correction>::save_state(checkpoint::Writer& w) const {
  static_assert(checkpoint::Checkpointable<Fluid>,
                "Coupler::save_state: the fluid solver has no save_state(checkpoint::Writer&) const / "
                "load_state(checkpoint::Reader&) members, so this composition cannot be checkpointed (docs/checkpoint.md)");
  static_assert(checkpoint::Checkpointable<Dem>,
                "Coupler::save_state: the DEM engine has no save_state(checkpoint::Writer&) const / "
                "load_state(checkpoint::Reader&) members, so this composition cannot be checkpointed (docs/checkpoint.md)");
  static_assert(correction::is_noop_v<Correction> || checkpoint::Checkpointable<Correction>,
                "Coupler::save_state: the undisturbed-velocity correction has no save_state / load_state members, so this "
                "composition cannot be checkpointed (docs/checkpoint.md)");
  fluid_.save_state(w);
  dem_.save_state(w);
  if constexpr (!correction::is_noop_v<Correction>) correction_.save_state(w);
  w.begin_section("coupler", checkpoint_kind(), config_hash());
  w.put("time", t_);
  w.put("steps", static_cast<std::int64_t>(steps_));
  w.put("initialized", initialized_);
  w.put("have_v_prev", have_v_prev_);
  w.put("ids_initialised", ids_.initialised());
  w.put("ids", ids_.last());
  w.put("v_prev", v_prev_);
  w.put("basset", basset_.has_value());
  if (basset_) basset_state_.save(w);
  for (const auto& [name, f] : {std::pair<const char*, const ScalarField*>{"eps", &eps_}, {"ksl", &ksl_}, {"eps_smoothed", &eps_s_},
                                {"ksl_smoothed", &ksl_s_}, {"pin", &pin_}, {"d", &d_}, {"volume", &vol_}, {"eps_particle", &eps_p_},
                                {"beta", &beta_}, {"beta_dem", &beta_dem_}, {"added_mass", &m_add_}})
    w.put(name, *f);
  for (const auto& [name, f] :
       {std::pair<const char*, const Vec3Field*>{"u_cells", &u_cells_}, {"us", &us_}, {"force_density", &fdens_},
        {"ksl_us", &ksl_us_}, {"ksl_us_smoothed", &ksl_us_s_}, {"force_density_smoothed", &fdens_s_},
        {"implicit_force", &fimp_}, {"implicit_force_smoothed", &fimp_s_}, {"us_reference_smoothed", &us_ref_s_},
        {"u_interpolated", &u_int_}, {"u_self", &u_self_}, {"u_f", &u_f_}, {"f_explicit", &f_exp_},
        {"f_reacted", &f_react_}, {"v_fs", &v_fs_}, {"f_basset", &f_bas_}})
    w.put(name, *f);
  w.end_section();
}

template <fluid::FluidSolver Fluid, dem::DemEngine Dem, class Forces, void_fraction::VoidFractionModel VoidFraction,
          smoothing::SmoothingModel Smoothing, class MomentumCoupling, correction::UndisturbedVelocityCorrection Correction>
void Coupler<Fluid, Dem, Forces, VoidFraction, Smoothing, MomentumCoupling, Correction>::load_state(checkpoint::Reader& r) {
  static_assert(checkpoint::Checkpointable<Fluid> && checkpoint::Checkpointable<Dem> &&
                    (correction::is_noop_v<Correction> || checkpoint::Checkpointable<Correction>),
                "Coupler::load_state: a part of this composition has no save_state / load_state (docs/checkpoint.md)");
  // The coupler's own section first (the composition check), then the parts.
  r.open_section("coupler", checkpoint_kind(), config_hash());
  const double t = r.get<double>("time");
  const auto steps = r.get<std::int64_t>("steps");
  const bool initialized = r.get<bool>("initialized");
  const bool have_v_prev = r.get<bool>("have_v_prev");
  const bool ids_init = r.get<bool>("ids_initialised");
  const std::vector<std::int64_t> ids = r.get_vector<std::int64_t>("ids");
  Vec3Field v_prev;
  r.get_field("v_prev", v_prev);
  const bool has_basset = r.get<bool>("basset");
  if (has_basset != basset_.has_value())
    throw InvalidArgument("checkpoint '" + r.source() + "': the file's coupler " + (has_basset ? "has" : "has no") +
                          " Basset history, this program's " + (basset_ ? "has" : "has none"));
  force::BassetHistory::State bs;
  if (basset_) bs.load(r, *basset_);
  auto sc = [&r](const char* n) {
    ScalarField f;
    r.get_field(n, f);
    return f;
  };
  auto vc = [&r](const char* n) {
    Vec3Field f;
    r.get_field(n, f);
    return f;
  };
  ScalarField eps = sc("eps"), ksl = sc("ksl"), eps_s = sc("eps_smoothed"), ksl_s = sc("ksl_smoothed"), pin = sc("pin"),
              d = sc("d"), vol = sc("volume"), eps_p = sc("eps_particle"), beta = sc("beta"), beta_dem = sc("beta_dem"),
              m_add = sc("added_mass");
  Vec3Field u_cells = vc("u_cells"), us = vc("us"), fdens = vc("force_density"), ksl_us = vc("ksl_us"),
            ksl_us_s = vc("ksl_us_smoothed"), fdens_s = vc("force_density_smoothed"), fimp = vc("implicit_force"),
            fimp_s = vc("implicit_force_smoothed"), us_ref_s = vc("us_reference_smoothed"), u_int = vc("u_interpolated"),
            u_self = vc("u_self"), u_f = vc("u_f"), f_exp = vc("f_explicit"), f_react = vc("f_reacted"), v_fs = vc("v_fs"),
            f_bas = vc("f_basset");
  r.close_section();
  fluid_.load_state(r);
  dem_.load_state(r);
  if constexpr (!correction::is_noop_v<Correction>) correction_.load_state(r);
  // All parts read: take the coupler's state.
  t_ = t;
  steps_ = static_cast<long>(steps);
  initialized_ = initialized;
  have_v_prev_ = have_v_prev;
  ids_.restore(ids_init, ids);
  v_prev_ = std::move(v_prev);
  if (basset_) basset_state_ = std::move(bs);
  eps_ = std::move(eps), ksl_ = std::move(ksl), eps_s_ = std::move(eps_s), ksl_s_ = std::move(ksl_s), pin_ = std::move(pin);
  d_ = std::move(d), vol_ = std::move(vol), eps_p_ = std::move(eps_p), beta_ = std::move(beta);
  beta_dem_ = std::move(beta_dem), m_add_ = std::move(m_add);
  u_cells_ = std::move(u_cells), us_ = std::move(us), fdens_ = std::move(fdens), ksl_us_ = std::move(ksl_us);
  ksl_us_s_ = std::move(ksl_us_s), fdens_s_ = std::move(fdens_s), fimp_ = std::move(fimp), fimp_s_ = std::move(fimp_s);
  us_ref_s_ = std::move(us_ref_s), u_int_ = std::move(u_int), u_self_ = std::move(u_self), u_f_ = std::move(u_f);
  f_exp_ = std::move(f_exp), f_react_ = std::move(f_react), v_fs_ = std::move(v_fs), f_bas_ = std::move(f_bas);
  validity_.resize(beta_.size());
}

}  // namespace cfddem::coupling

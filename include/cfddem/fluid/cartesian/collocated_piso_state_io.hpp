// SPDX-License-Identifier: MIT
/// @file collocated_piso_state_io.hpp  CollocatedPiso::save_state / load_state: the fluid state of
/// fluid::CollocatedPiso in a checkpoint section "fluid" (docs/checkpoint.md).
///
/// Saved: what the next step reads: U and U^old, the fluxes phi and phi^old, the face void
/// fractions now and at the last step, the void fraction at the last three levels, V d eps/dt and
/// the momentum consistency term (kept while eps is steady), the pressure (compact and per grid
/// cell) and its Gauss gradient, the inlet values, ddtCorr, the coupling fields, the counters and
/// flags, and the clock. The query fields are recomputed on the first query, as after any step.
#pragma once

#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/fluid/cartesian/piso_state_io.hpp>

#include <cstring>
#include <string>

namespace cfddem::fluid {

inline std::uint64_t CollocatedPiso::config_hash() const {
  checkpoint::ConfigHash h;
  checkpoint_io::add_grid_and_inlet(h, grid_, inlet_);
  const Params& p = prm_;
  h.add(p.nu).add(p.rho).add(p.n_correctors).add(p.pressure_solver).add(p.momentum_max_sweeps).add(p.momentum_tol);
  h.add(p.pressure_tol).add(p.pressure_rel_tol).add(p.openfoam_final_tol).add(p.ddt_corr).add(p.model).add(static_cast<int>(p.void_fraction_rate));
  if (p.gradient_limiter != GradientLimiter::none) h.add(static_cast<int>(p.gradient_limiter)).add(p.limiter_coefficient);
  return h.value();
}

inline void CollocatedPiso::save_state(checkpoint::Writer& w) const {
  auto put3 = [&w](std::string_view name, const Eigen::Matrix<double, 3, Eigen::Dynamic>& m) {
    w.put(name, std::span<const double>(m.data(), static_cast<std::size_t>(m.size())));
  };
  w.begin_section("fluid", "fluid::CollocatedPiso", config_hash());
  w.put("time", t_);
  w.put("steps", static_cast<std::int64_t>(steps_));
  put3("u", u_);
  put3("u_old", u_old_);
  w.put("phi", phi_);
  w.put("phi_old", phi_old_);
  w.put("eps_face", epsf_);
  w.put("eps_face_old", epsf_old_);
  w.put("eps", eps_);
  w.put("eps_old", eps_old_);
  w.put("eps_old_old", eps_oo_);
  w.put("deps", deps_);
  w.put("dcons", dcons_);
  w.put("p", p_);
  w.put("p_grid", p_grid_);
  put3("grad_p", gradp_);
  w.put("inlet_values", ubv_);
  w.put("ddt_corr", ddtc_);
  w.put("ksl", ksl_);
  w.put("us", us_);
  w.put("force_density", force_);
  w.put("eps_same_steps", eps_same_steps_);
  w.put("gradp_current", gradp_current_);
  w.put("rate", rate_);
  w.put("rate_valid", rate_valid_);
  w.put("query_dt", query_dt_);
  w.put("last_divergence", last_div_);
  w.put("last_pressure_iterations", last_piters_);
  w.put("last_momentum_sweeps", last_sweeps_);
  w.end_section();
}

inline void CollocatedPiso::load_state(checkpoint::Reader& r) {
  r.open_section("fluid", "fluid::CollocatedPiso", config_hash());
  auto get3 = [&r](std::string_view name, Eigen::Matrix<double, 3, Eigen::Dynamic>& m) {
    r.get_into(name, std::span<double>(m.data(), static_cast<std::size_t>(m.size())));
  };
  auto same = [&r](std::string_view name, std::vector<double>& v) { r.get_into(name, std::span<double>(v)); };
  // Read everything into a copy first: a failure leaves this solver as it was.
  CollocatedPiso s = *this;
  s.t_ = r.get<double>("time");
  s.steps_ = static_cast<long>(r.get<std::int64_t>("steps"));
  get3("u", s.u_);
  get3("u_old", s.u_old_);
  same("phi", s.phi_);
  same("phi_old", s.phi_old_);
  same("eps_face", s.epsf_);
  same("eps_face_old", s.epsf_old_);
  same("eps", s.eps_);
  same("eps_old", s.eps_old_);
  same("eps_old_old", s.eps_oo_);
  same("deps", s.deps_);
  same("dcons", s.dcons_);
  same("p", s.p_);
  same("p_grid", s.p_grid_);
  get3("grad_p", s.gradp_);
  same("inlet_values", s.ubv_);
  same("ddt_corr", s.ddtc_);
  same("ksl", s.ksl_);
  checkpoint_io::get_same_size(r, "us", s.us_);
  checkpoint_io::get_same_size(r, "force_density", s.force_);
  s.eps_same_steps_ = r.get<int>("eps_same_steps");
  s.gradp_current_ = r.get<bool>("gradp_current");
  s.rate_ = r.get<double>("rate");
  s.rate_valid_ = r.get<bool>("rate_valid");
  s.query_dt_ = r.get<double>("query_dt");
  s.last_div_ = r.get<double>("last_divergence");
  s.last_piters_ = r.get<int>("last_pressure_iterations");
  s.last_sweeps_ = r.get<int>("last_momentum_sweeps");
  r.close_section();
  // Copy the values into the existing arrays (the coupler and the user hold spans of eps_ and ksl_).
  auto copy = [](const std::vector<double>& from, std::vector<double>& to) { std::copy(from.begin(), from.end(), to.begin()); };
  t_ = s.t_;
  steps_ = s.steps_;
  u_ = s.u_;
  u_old_ = s.u_old_;
  copy(s.phi_, phi_);
  copy(s.phi_old_, phi_old_);
  copy(s.epsf_, epsf_);
  copy(s.epsf_old_, epsf_old_);
  copy(s.eps_, eps_);
  copy(s.eps_old_, eps_old_);
  copy(s.eps_oo_, eps_oo_);
  copy(s.deps_, deps_);
  copy(s.dcons_, dcons_);
  copy(s.p_, p_);
  copy(s.p_grid_, p_grid_);
  gradp_ = s.gradp_;
  copy(s.ubv_, ubv_);
  copy(s.ddtc_, ddtc_);
  copy(s.ksl_, ksl_);
  us_ = s.us_;
  force_ = s.force_;
  eps_same_steps_ = s.eps_same_steps_;
  gradp_current_ = s.gradp_current_;
  rate_ = s.rate_;
  rate_valid_ = s.rate_valid_;
  last_div_ = s.last_div_;
  last_piters_ = s.last_piters_;
  last_sweeps_ = s.last_sweeps_;
  update_cell_fields(s.query_dt_);  // the query fields are recomputed from the loaded state on first use
}

}  // namespace cfddem::fluid

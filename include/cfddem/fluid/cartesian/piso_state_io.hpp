// SPDX-License-Identifier: MIT
/// @file piso_state_io.hpp  Piso::save_state / load_state: the fluid state of fluid::Piso in a
/// checkpoint section "fluid" (docs/checkpoint.md).
///
/// Saved: every field the next step reads (face velocities, pressure and the pressure solver's
/// start vector, void fraction now and at the last step, face void fractions, the coupling fields
/// K_sl, U_s and the force density) and the cell-centred query fields with their previous level
/// (the acceleration query is their difference), the clock and the step counter. The matrices are
/// assembled anew by every step and are not saved.
#pragma once

#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>

#include <string>

namespace cfddem::fluid {

namespace checkpoint_io {
/// The grid and inlet part of a fluid's configuration hash: cell counts, origin, cell size, the
/// fluid-cell mask and the inlet's shape, mean speed, start-up and ramp.
inline void add_grid_and_inlet(checkpoint::ConfigHash& h, const Grid& g, const Inlet& in) {
  for (int d = 0; d < 3; ++d) h.add(static_cast<std::int64_t>(g.counts()[static_cast<std::size_t>(d)]));
  h.add(g.origin()).add(g.cell_size());
  for (Index c = 0; c < g.size(); ++c) h.add(static_cast<std::uint8_t>(g.is_fluid(c)));
  h.add(in.shape).add(in.u_mean).add(in.start).add(in.ramp_time).add(in.rescale_to_mean);
}
template <std::size_t N, class T>
void put_arrays(checkpoint::Writer& w, std::string_view name, const std::array<std::vector<T>, N>& a) {
  for (std::size_t d = 0; d < N; ++d) w.put(std::string(name) + "_" + std::to_string(d), a[d]);
}
template <std::size_t N, class T>
void get_arrays(checkpoint::Reader& r, std::string_view name, std::array<std::vector<T>, N>& a) {
  for (std::size_t d = 0; d < N; ++d) r.get_into(std::string(name) + "_" + std::to_string(d), std::span<T>(a[d]));
}
/// Reads a Vec3Field of exactly f.cols() columns.
inline void get_same_size(checkpoint::Reader& r, std::string_view name, Vec3Field& f) {
  r.get_into(name, std::span<double>(f.data(), static_cast<std::size_t>(f.size())));
}
}  // namespace checkpoint_io

inline std::uint64_t Piso::config_hash() const {
  checkpoint::ConfigHash h;
  checkpoint_io::add_grid_and_inlet(h, grid_, inlet_);
  const Params& p = prm_;
  h.add(p.nu).add(p.rho).add(p.model).add(p.convection).add(p.wall).add(p.pressure_solver).add(p.n_correctors);
  h.add(p.momentum_max_sweeps).add(p.momentum_tol).add(p.pressure_tol).add(p.pressure_rel_tol).add(static_cast<int>(p.void_fraction_rate));
  if (p.gradient_limiter != GradientLimiter::none) h.add(static_cast<int>(p.gradient_limiter)).add(p.limiter_coefficient);
  return h.value();
}

inline void Piso::save_state(checkpoint::Writer& w) const {
  w.begin_section("fluid", "fluid::Piso", config_hash());
  w.put("time", t_);
  w.put("steps", static_cast<std::int64_t>(steps_));
  checkpoint_io::put_arrays(w, "u", u_);
  checkpoint_io::put_arrays(w, "eps_face", epsf_);
  w.put("p", p_);
  w.put("p_unknowns", pc_);
  w.put("eps", eps_);
  w.put("eps_old", eps_old_);
  w.put("ksl", ksl_);
  w.put("us", us_);
  w.put("force_density", force_);
  w.put("u_cell", uc_);
  w.put("u_cell_old", uc_old_);
  w.put("grad_p", gradp_);
  w.put("vorticity", vort_);
  w.put("dudt", dudt_);
  w.put("lap_u", lapu_);
  w.put("last_divergence", last_div_);
  w.put("last_pressure_iterations", last_piters_);
  w.put("last_momentum_sweeps", last_sweeps_);
  w.end_section();
}

inline void Piso::load_state(checkpoint::Reader& r) {
  r.open_section("fluid", "fluid::Piso", config_hash());
  // Read into a copy and swap in at the end: a failure leaves this solver as it was.
  Piso s = *this;
  s.t_ = r.get<double>("time");
  s.steps_ = static_cast<long>(r.get<std::int64_t>("steps"));
  checkpoint_io::get_arrays(r, "u", s.u_);
  checkpoint_io::get_arrays(r, "eps_face", s.epsf_);
  r.get_into("p", std::span<double>(s.p_));
  r.get_into("p_unknowns", std::span<double>(s.pc_));
  r.get_into("eps", std::span<double>(s.eps_));
  r.get_into("eps_old", std::span<double>(s.eps_old_));
  r.get_into("ksl", std::span<double>(s.ksl_));
  checkpoint_io::get_same_size(r, "us", s.us_);
  checkpoint_io::get_same_size(r, "force_density", s.force_);
  checkpoint_io::get_same_size(r, "u_cell", s.uc_);
  checkpoint_io::get_same_size(r, "u_cell_old", s.uc_old_);
  checkpoint_io::get_same_size(r, "grad_p", s.gradp_);
  checkpoint_io::get_same_size(r, "vorticity", s.vort_);
  checkpoint_io::get_same_size(r, "dudt", s.dudt_);
  checkpoint_io::get_same_size(r, "lap_u", s.lapu_);
  s.last_div_ = r.get<double>("last_divergence");
  s.last_piters_ = r.get<int>("last_pressure_iterations");
  s.last_sweeps_ = r.get<int>("last_momentum_sweeps");
  r.close_section();
  // Copy the values (not the objects): the coupler and the user hold spans of eps_ and ksl_.
  t_ = s.t_;
  steps_ = s.steps_;
  u_ = s.u_;
  epsf_ = s.epsf_;
  std::copy(s.p_.begin(), s.p_.end(), p_.begin());
  std::copy(s.pc_.begin(), s.pc_.end(), pc_.begin());
  std::copy(s.eps_.begin(), s.eps_.end(), eps_.begin());
  std::copy(s.eps_old_.begin(), s.eps_old_.end(), eps_old_.begin());
  std::copy(s.ksl_.begin(), s.ksl_.end(), ksl_.begin());
  us_ = s.us_;
  force_ = s.force_;
  uc_ = s.uc_;
  uc_old_ = s.uc_old_;
  gradp_ = s.gradp_;
  vort_ = s.vort_;
  dudt_ = s.dudt_;
  lapu_ = s.lapu_;
  last_div_ = s.last_div_;
  last_piters_ = s.last_piters_;
  last_sweeps_ = s.last_sweeps_;
}

}  // namespace cfddem::fluid

// SPDX-License-Identifier: MIT
/// @file passive_state_io.hpp  The checkpoint state of a fluid whose flow does not evolve
/// (fluid::Quiescent, fluid::Prescribed): its clock and the coupling fields the coupler last handed
/// it, in section "fluid" (docs/checkpoint.md), and the configuration hash it is valid with.
#pragma once

#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/fluid/grid.hpp>

#include <algorithm>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace cfddem::fluid::passive_state {

/// The coupling fields of a passive fluid to load into (references to its members).
struct PassiveState {
  double& t;
  std::vector<double>& eps;
  std::vector<double>& ksl;
  Vec3Field& us;
  Vec3Field& force;
};

/// Grid, viscosity and density: what a saved state is valid with.
[[nodiscard]] inline std::uint64_t passive_config_hash(const Grid& g, double nu, double rho) {
  checkpoint::ConfigHash h;
  for (const Index n : g.counts()) h.add(static_cast<std::int64_t>(n));
  h.add(g.origin()).add(g.cell_size()).add(nu).add(rho);
  return h.value();
}

inline void save_passive(checkpoint::Writer& w, std::string_view kind, std::uint64_t hash, double t,
                         const std::vector<double>& eps, const std::vector<double>& ksl, const Vec3Field& us,
                         const Vec3Field& force) {
  w.begin_section("fluid", kind, hash);
  w.put("time", t);
  w.put("eps", eps);
  w.put("ksl", ksl);
  w.put("us", us);
  w.put("force_density", force);
  w.end_section();
}

/// Reads everything before changing anything; the void fraction and K_sl are copied in place (the
/// coupler holds spans of them).
inline void load_passive(checkpoint::Reader& r, std::string_view kind, std::uint64_t hash, const PassiveState& s) {
  r.open_section("fluid", kind, hash);
  const double t = r.get<double>("time");
  std::vector<double> eps(s.eps.size()), ksl(s.ksl.size());
  Vec3Field us(3, s.us.cols()), force(3, s.force.cols());
  r.get_into("eps", std::span<double>(eps));
  r.get_into("ksl", std::span<double>(ksl));
  r.get_into("us", std::span<double>(us.data(), static_cast<std::size_t>(us.size())));
  r.get_into("force_density", std::span<double>(force.data(), static_cast<std::size_t>(force.size())));
  r.close_section();
  s.t = t;
  std::copy(eps.begin(), eps.end(), s.eps.begin());
  std::copy(ksl.begin(), ksl.end(), s.ksl.begin());
  s.us = us;
  s.force = force;
}

}  // namespace cfddem::fluid::passive_state

// SPDX-License-Identifier: MIT
/// @file time_step_advice.hpp  Time-step advice before a coupled run: the DEM limits, the fluid's
/// Courant limit, the acceleration number (coupling time over particle response time), the
/// cell-to-particle volume ratio and the smoothing length over the particle size, as a short table;
/// settings out of bounds are refused unless an expert overrides (after CFDEMcoupling's
/// checkCouplingInterval, docs/reference.md 9.4, without its tau_p bug; each row's criterion and
/// source: docs/coupling.md).
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/validate.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace cfddem::coupling {

/// The quantities the advice judges (SI). NaN or a non-positive limit means "not available".
struct AdviceInput {
  double dt_dem = 0.0;                ///< DEM step [s]
  double dem_limit = 0.0;             ///< smallest DEM time-step limit (Rayleigh / Hertz / collision / damping) [s]
  std::string dem_limit_name = "none";
  double dt_fluid = 0.0;              ///< fluid (coupling) step [s]
  double fluid_max_dt = INFINITY;     ///< the fluid's largest admissible dt now (Courant) [s]
  double tau_p_min = INFINITY;        ///< smallest particle response time m_eff / beta [s]
  double cell_volume_min = 0.0;       ///< smallest fluid cell volume [m^3]
  double particle_volume_max = 0.0;   ///< largest particle volume [m^3]
  double smoothing_length = 0.0;      ///< smoothing length [m] (0 without smoothing)
  double d_mean = 0.0;                ///< mean particle diameter [m]
  /// The fluid's continuity takes d eps/dt as the finite difference (fluid::VoidFractionRate), which
  /// beds of light beads do not survive at short coupling intervals (docs/stability.md).
  bool finite_difference_rate = false;
  double density_ratio_min = NAN;     ///< smallest rho_p / rho_f over the particles [-]
};

/// Where "ok" ends ("warn") and where the coupler refuses ("refuse"). One rule for every row: a
/// warning means "outside what the engine admits by default or what this project has validated"
/// (so the library's own examples run without one), a refusal "where the scheme is known or
/// expected to break". docs/coupling.md ("Time-step advice") gives each row's criterion and source.
struct AdviceBounds {
  /// dt_dem / smallest DEM limit: warn above dem::EngineParams::max_dt_fraction's default 0.6 (the
  /// engine refuses above its own max_dt_fraction; more than 0.6 means the user raised it), refuse
  /// above the limit itself.
  double dem_fraction_warn = 0.6;
  double dem_fraction_refuse = 1.0;
  /// T_c / tau_p: warn above 0.2, beyond the largest ratio validated in a dense bed (duct cavity,
  /// 0.176, docs/validation.md "Stability"; single-particle settling is first order in T_c, -0.05 %
  /// at 0.06: docs/coupling.md "Run time versus error"); refuse above 0.5.
  double acceleration_warn = 0.2;
  double acceleration_refuse = 0.5;
  double volume_ratio_warn = 3.0;       ///< V_cell / V_p below this warns (CFDEMcoupling's checkCouplingInterval)
  double volume_ratio_refuse = 1.0;     ///< and below this refuses (one particle fills its cell)
  /// L / d: warn above 4, beyond the largest validated smoothing length (the duct-cavity study's
  /// 0.005 m = 3.6 d, docs/validation.md); refuse above 10.
  double smoothing_warn = 4.0;
  double smoothing_refuse = 10.0;
  /// chi^2 T_c / tau_p with the finite-difference d eps/dt (chi the smallest rho_p / rho_f): refuse
  /// below 1e-3, warn below 3e-3. An empirical bound, fitted to the duct-cavity stability map
  /// (docs/stability.md): the beds that broke down or shot beads out at 3-10 x the fluid speed lay
  /// at 1e-4 to 6e-4, the ones with passing spikes at 1e-3 to 2e-3, the clean ones above 2.5e-3 (chi
  /// 10 at one DEM step per fluid step: 4.1e-3). The particle-flux rate, the default, ran every case.
  double fd_rate_warn = 3e-3;
  double fd_rate_refuse = 1e-3;
};

enum class AdviceLevel { ok, warn, refuse };

/// One line of the table.
struct AdviceRow {
  std::string name;
  double value = 0.0;
  double warn = 0.0, refuse = 0.0;  ///< the bounds used
  bool upper = true;                ///< true: larger values are worse
  AdviceLevel level = AdviceLevel::ok;
  std::string remedy;
};

/// The advice table.
struct TimeStepAdvice {
  std::vector<AdviceRow> rows;
  [[nodiscard]] bool refused() const noexcept {
    for (const auto& r : rows)
      if (r.level == AdviceLevel::refuse) return true;
    return false;
  }
  [[nodiscard]] bool warned() const noexcept {
    for (const auto& r : rows)
      if (r.level == AdviceLevel::warn) return true;
    return false;
  }
  /// Fixed-width text table, one row per criterion.
  [[nodiscard]] std::string table() const {
    std::string s = "criterion                          value       warn      refuse    verdict\n";
    char buf[256];
    for (const auto& r : rows) {
      const char* v = r.level == AdviceLevel::ok ? "ok" : (r.level == AdviceLevel::warn ? "WARN" : "REFUSED");
      char value[32];
      if (std::isfinite(r.value)) std::snprintf(value, sizeof value, "%10.4g", r.value);
      else std::snprintf(value, sizeof value, "%10s", "n/a");
      std::snprintf(buf, sizeof buf, "%-32s %s %s%9.3g %s%9.3g  %s%s%s\n", r.name.c_str(), value,
                    r.upper ? ">" : "<", r.warn, r.upper ? ">" : "<", r.refuse, v,
                    r.level == AdviceLevel::ok ? "" : ": ", r.level == AdviceLevel::ok ? "" : r.remedy.c_str());
      s += buf;
    }
    return s;
  }
};

namespace detail {
inline AdviceRow judge(std::string name, double value, double warn, double refuse, bool upper, std::string remedy) {
  AdviceRow r{std::move(name), value, warn, refuse, upper, AdviceLevel::ok, std::move(remedy)};
  if (!std::isfinite(value)) return r;
  const bool bad_r = upper ? value > refuse : value < refuse;
  const bool bad_w = upper ? value > warn : value < warn;
  r.level = bad_r ? AdviceLevel::refuse : (bad_w ? AdviceLevel::warn : AdviceLevel::ok);
  return r;
}
}  // namespace detail

/// Builds the table. Criteria without data (no particles, no DEM limit, no drag) are listed with value
/// NaN and pass; the table prints them as "n/a".
[[nodiscard]] inline TimeStepAdvice advise(const AdviceInput& in, const AdviceBounds& b = {}) {
  TimeStepAdvice a;
  const double nan = std::nan("");
  a.rows.push_back(detail::judge("DEM dt / " + in.dem_limit_name + " time", in.dem_limit > 0.0 ? in.dt_dem / in.dem_limit : nan,
                                 b.dem_fraction_warn, b.dem_fraction_refuse, true,
                                 "lower the DEM step to at most " + cfddem::detail::format_value(b.dem_fraction_warn) +
                                     " x " + cfddem::detail::format_value(in.dem_limit) + " s"));
  // a fluid at rest admits any step (max_dt infinite): the ratio is 0, not "no data"
  a.rows.push_back(detail::judge("fluid dt / fluid max dt (Courant)",
                                 in.fluid_max_dt > 0.0 ? in.dt_fluid / in.fluid_max_dt : nan, 1.0, 1.0, true,
                                 "lower the fluid step to at most " + cfddem::detail::format_value(in.fluid_max_dt) + " s"));
  a.rows.push_back(detail::judge("acceleration number T_c / tau_p",
                                 std::isfinite(in.tau_p_min) && in.tau_p_min > 0.0 ? in.dt_fluid / in.tau_p_min : nan,
                                 b.acceleration_warn, b.acceleration_refuse, true,
                                 "lower the fluid step to at most " +
                                     cfddem::detail::format_value(b.acceleration_warn * in.tau_p_min) +
                                     " s (the coupling interval must resolve the particle response time)"));
  a.rows.push_back(detail::judge("V_cell / V_particle",
                                 in.particle_volume_max > 0.0 ? in.cell_volume_min / in.particle_volume_max : nan,
                                 b.volume_ratio_warn, b.volume_ratio_refuse, false,
                                 "coarsen the grid or use a spreading void-fraction model (divided, gaussian)"));
  a.rows.push_back(detail::judge("smoothing length / d_mean",
                                 in.d_mean > 0.0 ? in.smoothing_length / in.d_mean : nan, b.smoothing_warn,
                                 b.smoothing_refuse, true,
                                 "shorten the smoothing length to at most " +
                                     cfddem::detail::format_value(b.smoothing_warn * in.d_mean) + " m"));
  const double chi2 = in.density_ratio_min * in.density_ratio_min;
  a.rows.push_back(detail::judge("FD d eps/dt: chi^2 T_c / tau_p",
                                 in.finite_difference_rate && std::isfinite(in.tau_p_min) && in.tau_p_min > 0.0 &&
                                         std::isfinite(chi2)
                                     ? chi2 * in.dt_fluid / in.tau_p_min
                                     : nan,
                                 b.fd_rate_warn, b.fd_rate_refuse, false,
                                 "use the fluid's particle-flux void-fraction rate (VoidFractionRate::particle_flux) "
                                 "or a fluid step of at least " +
                                     cfddem::detail::format_value(b.fd_rate_warn * in.tau_p_min / chi2) + " s"));
  return a;
}

/// Throws InvalidArgument with the table when @p a refuses and @p override_refusal is false.
inline void enforce(const TimeStepAdvice& a, bool override_refusal) {
  if (!a.refused() || override_refusal) return;
  throw InvalidArgument("Coupler: time-step advice refuses these settings (set Coupler::Params::"
                        "override_advice = true to run anyway, at your own risk):\n" + a.table());
}

}  // namespace cfddem::coupling

// SPDX-License-Identifier: MIT
/// @file finiteness_check.hpp  The coupler's per-coupling-step check of its data (docs/stability.md):
/// every particle position finite before the void fraction; after the force evaluation, per
/// coupled particle, the drag coefficient beta finite and >= 0, the explicit force, the
/// interpolated fluid velocity and the fluid velocity handed to the DEM finite, eps_f at the
/// particle in (0, 1] (to round-off, 1e-12); per cell, eps_f in (0, 1] and K_sl finite and >= 0. A failure is a
/// NumericalError naming the coupling step, the time, the particle id (or cell) and the value.
///
/// Cost: one pass over the arrays with compares and a logical and, no branch per particle; the
/// message is built only on failure (then a second pass finds the first offender).
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/models/void_fraction/cell_weights.hpp>

#include <cmath>
#include <cstdint>
#include <span>
#include <string>

namespace cfddem::coupling {

/// Where the check runs: the coupling step (done so far) and the coupling time [s].
struct CheckContext {
  long step = 0;
  double time = 0.0;
};

namespace detail {
inline std::string vec_str(const Vec3& v) { return cfddem::detail::format_vec(v); }
inline std::string where(const CheckContext& c) {
  return "Coupler: coupling step " + std::to_string(c.step) + " (t = " + cfddem::detail::format_value(c.time) + " s)";
}
/// x - x is 0 only for a finite x (NaN and inf give NaN).
inline bool finite3(const double* v) noexcept { return (v[0] - v[0]) + (v[1] - v[1]) + (v[2] - v[2]) == 0.0; }
}  // namespace detail

/// Every position finite (before the void fraction: a NaN position must be reported, not left to a
/// float-to-integer cast in a stencil). Throws NumericalError naming the particle id.
inline void check_positions(const Vec3Field& x, std::span<const std::int64_t> ids, const CheckContext& c) {
  if (x.allFinite()) return;
  for (Index p = 0; p < x.cols(); ++p)
    if (!x.col(p).allFinite())
      throw NumericalError(detail::where(c) + ": particle " + std::to_string(ids[static_cast<std::size_t>(p)]) +
                           " has a non-finite position " + detail::vec_str(x.col(p)) + " m");
}

/// The per-particle coupling data of one force evaluation.
struct ParticleCouplingData {
  const void_fraction::CellWeights* weights = nullptr;  ///< stencils (coupled particles only are checked)
  const ScalarField* beta = nullptr;                    ///< drag coefficient [kg/s]
  const Vec3Field* force = nullptr;                     ///< explicit forces [N]
  const Vec3Field* u_interpolated = nullptr;            ///< interpolated fluid velocity [m/s]
  const Vec3Field* u_fluid = nullptr;                   ///< fluid velocity handed to the DEM [m/s]
  const ScalarField* eps = nullptr;                     ///< eps_f at the particle [-]
};

/// Throws NumericalError for the first coupled particle with a non-finite or negative beta, a
/// non-finite force or velocity, or eps_f outside (0, 1].
inline void check_particle_data(const ParticleCouplingData& d, std::span<const std::int64_t> ids,
                                const CheckContext& c) {
  const void_fraction::CellWeights& w = *d.weights;
  const Index n = w.size();
  const double* beta = d.beta->data();
  const double* f = d.force->data();
  const double* ui = d.u_interpolated->data();
  const double* uf = d.u_fluid->data();
  const double* eps = d.eps->data();
  // eps_f at a particle is a weighted sum of cell values <= 1 whose weights sum to 1 to round-off.
  constexpr double eps_round_off = 1.0 + 1e-12;
  auto ok = [&](Index p) {
    return !w.coupled(p) || ((beta[p] >= 0.0) & (beta[p] < INFINITY) & detail::finite3(f + 3 * p) &
                             detail::finite3(ui + 3 * p) & detail::finite3(uf + 3 * p) & (eps[p] > 0.0) &
                             (eps[p] <= eps_round_off));
  };
  bool all = true;
  for (Index p = 0; p < n; ++p) all &= ok(p);
  if (all) return;
  for (Index p = 0; p < n; ++p) {
    if (ok(p)) continue;
    const std::string who = detail::where(c) + ": particle " + std::to_string(ids[static_cast<std::size_t>(p)]);
    if (!(beta[p] >= 0.0 && beta[p] < INFINITY))
      throw NumericalError(who + ": drag coefficient beta = " + cfddem::detail::format_value(beta[p]) +
                           " kg/s (must be finite and >= 0; a drag law returned it at eps_f = " +
                           cfddem::detail::format_value(eps[p]) + ", fluid velocity " +
                           detail::vec_str(d.u_fluid->col(p)) + " m/s)");
    if (!detail::finite3(f + 3 * p))
      throw NumericalError(who + ": explicit force " + detail::vec_str(d.force->col(p)) + " N is not finite");
    if (!detail::finite3(ui + 3 * p) || !detail::finite3(uf + 3 * p))
      throw NumericalError(who + ": interpolated fluid velocity " + detail::vec_str(d.u_interpolated->col(p)) +
                           " m/s (handed to the DEM: " + detail::vec_str(d.u_fluid->col(p)) + " m/s) is not finite");
    throw NumericalError(who + ": void fraction at the particle eps_f = " + cfddem::detail::format_value(eps[p]) +
                         " is outside (0, 1]");
  }
}

/// Cell fields: eps_f in (0, 1] and K_sl finite and >= 0 (K_sl may be empty: explicit coupling).
inline void check_cell_fields(const ScalarField& eps, const ScalarField& ksl, const CheckContext& c) {
  auto ok = [&](Index k) {
    return (eps[k] > 0.0) & (eps[k] <= 1.0) & (k >= ksl.size() || ((ksl[k] >= 0.0) & (ksl[k] < INFINITY)));
  };
  bool all = true;
  for (Index k = 0; k < eps.size(); ++k) all &= ok(k);
  if (all) return;
  for (Index k = 0; k < eps.size(); ++k) {
    if (ok(k)) continue;
    throw NumericalError(detail::where(c) + ": cell " + std::to_string(k) + ": eps_f = " +
                         cfddem::detail::format_value(eps[k]) + " (must be in (0, 1]), K_sl = " +
                         cfddem::detail::format_value(k < ksl.size() ? ksl[k] : 0.0) +
                         " kg/(m^3 s) (must be finite and >= 0)");
  }
}

/// A batch of force evaluations (ForceSet::compute): beta finite and >= 0 and the force finite for
/// every particle; otherwise NumericalError naming the particle index, the result and the inputs
/// that produced it (a NaN diameter or eps_f passes through every law as NaN).
inline void check_force_batch(const ScalarField& beta, const Vec3Field& force, const ScalarField& d,
                              const ScalarField& eps, const Vec3Field& u_r) {
  auto ok = [&](Index p) { return (beta[p] >= 0.0) & (beta[p] < INFINITY) & detail::finite3(force.data() + 3 * p); };
  bool all = true;
  for (Index p = 0; p < beta.size(); ++p) all &= ok(p);
  if (all) return;
  for (Index p = 0; p < beta.size(); ++p)
    if (!ok(p))
      throw NumericalError("ForceSet::compute: particle index " + std::to_string(p) + ": beta = " +
                           cfddem::detail::format_value(beta[p]) + " kg/s, force = " + detail::vec_str(force.col(p)) +
                           " N (must be finite, beta >= 0) from d = " + cfddem::detail::format_value(d[p]) +
                           " m, eps_f = " + cfddem::detail::format_value(eps[p]) + ", u_r = " +
                           detail::vec_str(u_r.col(p)) + " m/s");
}

}  // namespace cfddem::coupling

// SPDX-License-Identifier: MIT
/// @file continuation_start.hpp  Time-step schedule for steady-state runs of a solver whose steady
/// state depends on dt: large steps first, the target dt once the monitored value has settled.
///
/// Why: a collocated PISO solver with Rhie-Chow fluxes and ddtCorr (fluid::CollocatedPiso, icoFoam)
/// has a steady state that is the fixed point of the step at *its* dt (rAU and ddtCorr contain dt;
/// at the anchor's N = 12 cavity, f/f0 moves by about 0.5 % per factor 2 in dt). Running the whole
/// transient at that small dt only to reach the fixed point spends most steps on the start-up. A
/// continuation start steps at dt_start (implicit convection keeps it stable) until the monitored
/// value holds within start_tol over start_window, then switches to dt for good. The answer is
/// the fixed point of the step at dt: what changes is the way there, not the steady state (the
/// transient record is no longer time-accurate). A solver whose steady state does not depend on dt
/// (the staggered fluid::Piso) needs no continuation: give it the large dt directly.
#pragma once

#include <cfddem/analysis/steady_state.hpp>
#include <cfddem/core/validate.hpp>

#include <cstddef>

namespace cfddem::analysis {

/// The schedule: dt() is dt_start until add() has seen the monitored value hold its band, then dt.
class ContinuationStart {
 public:
  struct Params {
    double dt = 0.0;           ///< target time step, the one whose fixed point is wanted [s]
    double dt_start = 0.0;     ///< start time step [s]; 0 = no start phase (dt from the first step)
    double start_tol = 1e-4;   ///< relative band the monitored value must hold to end the start
    double start_window = 0.0; ///< time span it must hold that band [s]; > 0 when dt_start > 0
    void validate() const {
      require_positive("ContinuationStart::Params", "dt", dt, "s");
      require_non_negative("ContinuationStart::Params", "dt_start", dt_start, "s");
      if (dt_start > 0.0) {
        require_positive("ContinuationStart::Params", "start_tol", start_tol, "");
        require_positive("ContinuationStart::Params", "start_window", start_window, "s");
      }
    }
  };

  explicit ContinuationStart(const Params& p)
      : prm_((p.validate(), p)),
        // without a start phase the detector is never asked: any valid band will do
        settle_(SteadyStateDetector::Params{p.dt_start > 0.0 ? p.start_window : 1.0, p.dt_start > 0.0 ? p.start_tol : 1.0}),
        in_start_(p.dt_start > 0.0) {}

  /// The time step to take next [s].
  [[nodiscard]] double dt() const noexcept { return in_start_ ? prm_.dt_start : prm_.dt; }
  /// Whether the next step is still a start step.
  [[nodiscard]] bool in_start() const noexcept { return in_start_; }
  /// Number of start steps taken (the step count at the switch once it happened).
  [[nodiscard]] std::size_t start_steps() const noexcept { return start_steps_; }

  /// Records the monitored value v at time t after a step taken with dt(). Returns true exactly at
  /// the step that ends the start phase (the next dt() is the target dt).
  bool add(double t, double v) {
    if (!in_start_) return false;
    ++start_steps_;
    if (!settle_.add(t, v)) return false;
    in_start_ = false;
    return true;
  }

 private:
  Params prm_;
  SteadyStateDetector settle_;
  bool in_start_;
  std::size_t start_steps_ = 0;
};

}  // namespace cfddem::analysis

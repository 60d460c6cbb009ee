// SPDX-License-Identifier: MIT
/// @file basset.hpp  Basset (Boussinesq-Basset) history force: an exact window of recent steps plus
/// an exponential-sum tail, with the state owned by the caller.
#pragma once

#include <cfddem/core/constants.hpp>
#include <cfddem/core/error.hpp>
#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/core/remap_blocks.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>

#include <cmath>
#include <span>
#include <string_view>
#include <vector>

namespace cfddem::force {

/// Boussinesq-Basset history force (docs/reference.md 4.4b):
///   F_B(t) = 3/2 d^2 sqrt(pi rho_f mu) int_{-inf}^{t} (du_r/dtau) / sqrt(t - tau) dtau,  u_r = u_f - u_p.
/// Method (van Hinsberg, ten Thije Boonkkamp & Clercx 2011, J. Comput. Phys. 230, 1465): the recent
/// window t - T_w < tau < t is integrated exactly for a slip that is piecewise linear in time (du_r/dt
/// constant over each step), weights 2 (sqrt((k+1) dt) - sqrt(k dt)); the older part uses the kernel
/// 1/sqrt(s) ~ sum_i w_i exp(-s_i s) for s >= T_w, each term updated by one multiply per step (O(1)
/// memory and time per particle). The w_i, s_i here are not van Hinsberg's fitted table: they are the
/// trapezoidal rule with step h in x = ln s of 1/sqrt(t) = pi^(-1/2) int exp(x/2 - e^x t) dx
/// (Beylkin & Monzon 2010 style), which is accurate to 2.2e-4 relative on [T_w, 1e4 T_w] for h = 1;
/// memory older than `memory` fades faster than 1/sqrt(t).
/// Without tail (tail = false) it is the finite-window method (Dorgan & Loth 2007 style).
/// The time step is fixed per State. Off by default: list nothing, pay nothing. Not a ForceLaw (it has
/// state): the coupler calls advance() once per particle per coupling step, after the slip is known.
class BassetHistory {
 public:
  static constexpr std::string_view name = "basset_history";
  struct Params {
    double dt = 1e-4;       ///< coupling time step the history is sampled at [s]
    double window = 1e-3;   ///< exact window length T_w [s] (rounded up to whole steps)
    double memory = 10.0;   ///< time up to which the tail follows 1/sqrt(t) to about 2e-4 [s]
    bool tail = true;       ///< false: finite window only
    double log_step = 1.0;  ///< quadrature step h in ln s (smaller is more accurate and costlier)
    void validate() const {
      require_positive("BassetHistory::Params", "dt", dt, "s");
      require_in_range("BassetHistory::Params", "window", window, "s", dt, Bound::closed, INFINITY, Bound::open,
                       "the window holds at least one step");
      require_in_range("BassetHistory::Params", "memory", memory, "s", window, Bound::closed, INFINITY, Bound::open,
                       "memory must be at least the window");
      require_in_range("BassetHistory::Params", "log_step", log_step, "", 0.0, Bound::open, 2.0, Bound::closed,
                       "1.0 gives about 2e-4 relative accuracy");
    }
  };

  /// History of n particles: owned by the caller (the law keeps no hidden state), sized once.
  class State {
   public:
    State() = default;
    [[nodiscard]] Index size() const noexcept { return n_; }
    /// Forget particle p's history (new particle in the slot): its slip is taken as 0 before now.
    void reset(Index p) noexcept {
      steps_[static_cast<std::size_t>(p)] = 0;
      for (Index c = 0; c < 3 * nw_; ++c) g_[idx(3 * nw_ * p + c)] = 0.0;
      for (Index c = 0; c < 3 * m_; ++c) y_[idx(3 * m_ * p + c)] = 0.0;
      for (Index c = 0; c < 3; ++c) u_prev_[idx(3 * p + c)] = 0.0;
    }

    /// Moves the histories to new particle indices (the DEM reordered, removed or added particles):
    /// particle i gets the history of old index old_index_of_new[i], a fresh one where that is -1.
    void remap(std::span<const Index> old_index_of_new) {
      const auto nw = static_cast<std::size_t>(nw_), m = static_cast<std::size_t>(m_);
      remap_blocks(g_, 3 * nw, old_index_of_new, 0.0);
      remap_blocks(y_, 3 * m, old_index_of_new, 0.0);
      remap_blocks(u_prev_, 3, old_index_of_new, 0.0);
      remap_blocks(steps_, 1, old_index_of_new, 0LL);
      n_ = static_cast<Index>(old_index_of_new.size());
    }

    /// Writes the histories as records of the open checkpoint section (the coupler's).
    void save(checkpoint::Writer& w) const {
      w.put("basset_sizes", std::vector<std::int64_t>{n_, nw_, m_});
      w.put("basset_rate_ring", g_);
      w.put("basset_tail_modes", y_);
      w.put("basset_last_slip", u_prev_);
      w.put("basset_steps", steps_);
    }
    /// Reads what save() wrote for the model @p law. Throws InvalidArgument when its window or tail
    /// modes differ from the file's (another history_window or dt_fluid than the run that wrote it).
    void load(checkpoint::Reader& r, const BassetHistory& law) {
      const std::vector<std::int64_t> sz = r.get_vector<std::int64_t>("basset_sizes");
      require(sz.size() == 3, "checkpoint '" + r.source() + "'", "basset_sizes must hold 3 values");
      require(sz[0] == 0 || (sz[1] == law.window_steps() && sz[2] == law.tail_modes()), "checkpoint '" + r.source() + "'",
              "Basset history with " + std::to_string(sz[1]) + " window steps and " + std::to_string(sz[2]) +
                  " tail modes in the file, " + std::to_string(law.window_steps()) + " and " +
                  std::to_string(law.tail_modes()) + " in this program");
      State s;
      s.n_ = sz[0];
      s.nw_ = sz[1];
      s.m_ = sz[2];
      s.g_ = r.get_vector<double>("basset_rate_ring");
      s.y_ = r.get_vector<double>("basset_tail_modes");
      s.u_prev_ = r.get_vector<double>("basset_last_slip");
      s.steps_ = r.get_vector<long long>("basset_steps");
      const auto n = static_cast<std::size_t>(s.n_);
      require(s.g_.size() == 3 * n * static_cast<std::size_t>(s.nw_) && s.y_.size() == 3 * n * static_cast<std::size_t>(s.m_) &&
                  s.u_prev_.size() == 3 * n && s.steps_.size() == n,
              "checkpoint '" + r.source() + "'", "the Basset history arrays do not match their sizes");
      *this = std::move(s);
    }

   private:
    friend class BassetHistory;
    static std::size_t idx(Index i) noexcept { return static_cast<std::size_t>(i); }
    Index n_ = 0, nw_ = 0, m_ = 0;
    std::vector<double> g_;       // ring buffer of du_r/dt per step: 3 nw per particle
    std::vector<double> y_;       // tail modes: 3 m per particle
    std::vector<double> u_prev_;  // last slip: 3 per particle
    std::vector<long long> steps_;
  };

  BassetHistory() : BassetHistory(Params{}) {}
  explicit BassetHistory(const Params& p) : p_(p) {
    p_.validate();
    nw_ = static_cast<Index>(std::ceil(p_.window / p_.dt - 1e-9));
    const double t_w = static_cast<double>(nw_) * p_.dt;
    c_.resize(static_cast<std::size_t>(nw_));
    for (Index k = 0; k < nw_; ++k) {
      c_[static_cast<std::size_t>(k)] =
          2.0 * (std::sqrt(static_cast<double>(k + 1) * p_.dt) - std::sqrt(static_cast<double>(k) * p_.dt));
    }
    if (p_.tail) {
      // Truncation: the modes below s_min would add 2 sqrt(s_min t / pi) relative at t = memory.
      const double tol = 1e-4;
      const double s_min = (tol * std::sqrt(pi) / 2.0) * (tol * std::sqrt(pi) / 2.0) / p_.memory;
      const double s_max = 40.0 / t_w;
      const double x0 = std::log(s_min);
      const auto m = static_cast<Index>(std::ceil((std::log(s_max) - x0) / p_.log_step)) + 1;
      for (Index i = 0; i < m; ++i) {
        const double s = std::exp(x0 + static_cast<double>(i) * p_.log_step);
        const double w = p_.log_step * std::exp(0.5 * (x0 + static_cast<double>(i) * p_.log_step)) / std::sqrt(pi);
        decay_.push_back(std::exp(-s * p_.dt));
        // Step of constant g that left the window: int over the step of w exp(-s (t - tau)) dtau.
        inject_.push_back(w * std::exp(-s * t_w) * (-std::expm1(-s * p_.dt)) / s);
      }
    }
  }
  [[nodiscard]] const Params& params() const noexcept { return p_; }
  [[nodiscard]] Index window_steps() const noexcept { return nw_; }
  [[nodiscard]] Index tail_modes() const noexcept { return static_cast<Index>(decay_.size()); }

  /// A zeroed history for n particles (allocates; call outside the time loop).
  [[nodiscard]] State make_state(Index n) const {
    require(n >= 0, "BassetHistory::make_state", "particle count must be >= 0");
    State s;
    s.n_ = n;
    s.nw_ = nw_;
    s.m_ = tail_modes();
    s.g_.assign(static_cast<std::size_t>(3 * nw_ * n), 0.0);
    s.y_.assign(static_cast<std::size_t>(3 * s.m_ * n), 0.0);
    s.u_prev_.assign(static_cast<std::size_t>(3 * n), 0.0);
    s.steps_.assign(static_cast<std::size_t>(n), 0);
    return s;
  }

  /// Advances particle p's history by one step dt to the new slip u_r [m/s] and returns the Basset
  /// force on the particle [N]. d [m], rho_f [kg/m^3], nu [m^2/s]. Precondition: s came from this
  /// model's make_state and 0 <= p < s.size(). Particles are independent (OpenMP over p is safe).
  Vec3 advance(State& s, Index p, const Vec3& u_r, double d, double rho_f, double nu) const noexcept {
    CFDDEM_ASSERT(s.nw_ == nw_ && s.m_ == tail_modes() && p >= 0 && p < s.n_);
    const auto up = static_cast<std::size_t>(p);
    const long long n = ++s.steps_[up];  // this is step n, covering (t_{n-1}, t_n]
    double* g = s.g_.data() + 3 * nw_ * p;
    double* y = s.y_.data() + 3 * s.m_ * p;
    double* u0 = s.u_prev_.data() + 3 * p;
    const Index slot = static_cast<Index>((n - 1) % nw_);
    const bool leaving = n > nw_;  // the slot still holds step n - nw, which now leaves the window
    for (Index c = 0; c < 3; ++c) {
      const double g_old = g[3 * slot + c];
      for (Index i = 0; i < s.m_; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        double& yi = y[3 * i + c];
        yi = decay_[ui] * yi + (leaving ? inject_[ui] * g_old : 0.0);
      }
      g[3 * slot + c] = (u_r[c] - u0[c]) / p_.dt;
      u0[c] = u_r[c];
    }
    Vec3 integral = Vec3::Zero();
    const Index filled = n < nw_ ? static_cast<Index>(n) : nw_;
    for (Index k = 0; k < filled; ++k) {  // k steps back from the newest
      const Index sl = (slot - k + nw_) % nw_;
      const double ck = c_[static_cast<std::size_t>(k)];
      integral += ck * Vec3(g[3 * sl], g[3 * sl + 1], g[3 * sl + 2]);
    }
    for (Index i = 0; i < s.m_; ++i) integral += Vec3(y[3 * i], y[3 * i + 1], y[3 * i + 2]);
    return 1.5 * d * d * std::sqrt(pi * rho_f * rho_f * nu) * integral;
  }

 private:
  Params p_;
  Index nw_ = 1;
  std::vector<double> c_, decay_, inject_;
};

}  // namespace cfddem::force

// SPDX-License-Identifier: MIT
/// @file contact_rows.hpp  dem::ContactRows: the engine's force loop over its neighbour rows (pair
/// and wall contacts of a run of rows, one contact at a time or four at a time in AVX2 lanes), with
/// resting beads (dem/sleep.hpp) left out.
///
/// A view of the engine's arrays and lists, built once per force evaluation. Rows are particle
/// indices; row i lists its neighbours j > i (VerletList). Forces go into F, torques into T, both
/// bodies of a pair. With Sleep, a touching pair of two resting beads and a resting bead's wall
/// contacts are not evaluated (their history stays as it is; the engine renews their stamps when a
/// bead wakes, so they continue rather than start anew); a touching pair of a resting and a moving
/// bead whose relative speed exceeds the wake speed marks the resting bead to wake.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/dem/contact/hertz_mindlin.hpp>
#include <cfddem/dem/contact/lane_scratch.hpp>
#include <cfddem/dem/contact/pair_lanes.hpp>
#include <cfddem/dem/contact/v3.hpp>
#include <cfddem/dem/neighbor/contact_history.hpp>
#include <cfddem/dem/neighbor/wall_list.hpp>
#include <cfddem/dem/rolling/rolling_input.hpp>
#include <cfddem/dem/walls/wall_set.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace cfddem::dem {

/// Geometry of one touching pair (pass 1b of ContactRows::rows).
struct PairGeometry {
  V3 n;
  double delta, r_eff, m_eff, ci, cj;
};

template <class Contact, class Rolling, class History>
struct ContactRows {
  using Lanes = contact::LaneScratch<typename Contact::History>;
  /// Touching pairs handed to the lane kernel at a time (whole rows: a chunk ends after the row that
  /// reaches it, so its capacity is lane_chunk + the longest row).
  static constexpr std::size_t lane_chunk = 128;

  const Contact& law;
  const Rolling& rolling_law;
  const WallSet& walls;
  PairHistory<History>& pair_hist;
  WallHistory<History>& wall_hist;
  const Index* off_;        ///< VerletList offsets
  const Index* nb_;         ///< VerletList neighbours
  const Index* wall_off_;   ///< WallList offsets
  const int* wall_ids_;     ///< WallList walls
  const contact::PairCoefficients* coeff_;  ///< type_count^2, row-major
  int ntypes_;
  int wall_type_;
  const double* X_;
  const double* V_;
  const double* W_;
  const double* R_;
  const double* M_;
  const int* type_;
  double dt_;
  std::int64_t eval;        ///< this evaluation's history stamp
  const std::uint8_t* asleep_ = nullptr;  ///< per bead, 1 = resting (Sleep only)
  std::uint8_t* wake_ = nullptr;          ///< per bead, set to 1 to wake it (Sleep only)
  std::uint8_t* any_wake_ = nullptr;      ///< set to 1 when some bead is marked (Sleep only)
  double wake_speed2_ = 0.0;              ///< squared wake speed [m^2/s^2]
  /// The sums of particles j >= far_from go to F_far / T_far instead of the F / T given to rows()
  /// (a thread's contributions to particles another thread owns; by default all go to F / T).
  Index far_from = std::numeric_limits<Index>::max();
  double* F_far = nullptr;
  double* T_far = nullptr;

  /// Pair and wall contacts of rows [i0, i1): forces into F, torques into T (both bodies).
  /// Raw pointers and V3 keep the kernel in registers (see contact/v3.hpp).
  template <bool Sleep>
  CFDDEM_DEM_HOT double rows(Index i0, Index i1, double* Fp, double* Tp, Index* touch, PairGeometry* geo) const {
    const Index* off = off_;
    const Index* nb = nb_;
    const int ntypes = ntypes_;
    const double dt = dt_;
    const History zero = pair_hist.zero();
    const double* X = X_;
    const double* V = V_;
    const double* W = W_;
    const double* R = R_;
    const double* M = M_;
    const int* type = type_;
    const std::uint8_t* S = asleep_;
    double max_delta = 0.0;
    for (Index i = i0; i < i1; ++i) {
      const V3 xi = V3::load(X + 3 * i);
      const double ri = R[i], mi = M[i];
      const contact::PairCoefficients* crow = coeff_ + static_cast<std::size_t>(type[i] * ntypes);
      // Pass 1, branch-free: compact the touching slots of row i (two thirds of the listed pairs of a
      // settled bed do not touch, and an unpredictable branch per pair cost more than the test).
      Index nt_row = 0;
      for (Index k = off[i], k1 = off[i + 1]; k < k1; ++k) {
        const Index j = nb[k];
        const V3 d = xi - V3::load(X + 3 * j);
        const double rs = ri + R[j];
        const bool touching = norm2(d) < rs * rs;
        touch[nt_row] = k;
        if constexpr (Sleep) {
          nt_row += touching && !(S[i] & S[j]) ? 1 : 0;
        } else {
          nt_row += touching ? 1 : 0;
        }
      }
      // Pass 1b: the geometry of the row's touching pairs (sqrt and division chains of different
      // contacts overlap here; in the kernel loop they sat on the critical path of each contact).
      for (Index q = 0; q < nt_row; ++q) {
        const Index j = nb[touch[q]];
        const V3 d = V3::load(X + 3 * i) - V3::load(X + 3 * j);
        const double rj = R[j];
        const double rs = ri + rj;
        const double dist = std::sqrt(norm2(d));
        const double delta = rs - dist;
        const double mj = M[j], ms = mi + mj;
        // One division for 1/dist, R* = r_i r_j / (r_i + r_j) and m* = m_i m_j / (m_i + m_j).
        const double inv = 1.0 / (dist * rs * ms);
        max_delta = std::max(max_delta, delta);
        if constexpr (Sleep) mark_wake_(i, j);
        geo[q] = PairGeometry{(rs * ms * inv) * d, delta, ri * rj * dist * ms * inv, mi * mj * dist * rs * inv,
                              ri - 0.5 * delta, rj - 0.5 * delta};
      }
      // Pass 2: the contact kernels of the touching pairs. Row i's force and torque are summed in
      // the output arrays (not in registers) and its v, omega re-read per contact: the kernel
      // needs every register, and keeping row values live made GCC spill (measured with callgrind).
      for (Index q = 0; q < nt_row; ++q) {
        const Index k = touch[q];
        const Index j = nb[k];
        const double rj = R[j];
        const double mj = M[j];
        History& h = pair_hist[k];
        if (h.touched != eval - 1) h = zero;
        h.touched = eval;
        const PairGeometry& g = geo[q];
        const V3 nrm = g.n;
        const double delta = g.delta, ci = g.ci, cj = g.cj;
        const contact::PairCoefficients& c = crow[type[j]];
        const contact::ContactInput in{nrm,
                                       delta,
                                       g.r_eff,
                                       g.m_eff,
                                       ci,
                                       cj,
                                       V3::load(V + 3 * i) - V3::load(V + 3 * j),
                                       ci * V3::load(W + 3 * i) + cj * V3::load(W + 3 * j)};
        const contact::ContactOutput out = law.evaluate(c, in, h.t, dt);
        const bool near = j < far_from;
        double* Fj = (near ? Fp : F_far) + 3 * j;
        double* Tj = (near ? Tp : T_far) + 3 * j;
        out.force_i.add_to(Fp + 3 * i);
        out.force_i.sub_from(Fj);
        (ci * out.n_cross_ft).sub_from(Tp + 3 * i);
        (cj * out.n_cross_ft).sub_from(Tj);
        if constexpr (Rolling::enabled) {
          const rolling::RollingInput rin{nrm, V3::load(W + 3 * i) - V3::load(W + 3 * j), out.k_n, delta, out.f_n, in.r_eff, ri, ci,
                                          mi * ri * ri, mj * rj * rj, c.mu_r, c.eta_r, dt};
          const V3 tr = rolling_law.template torque<false>(rin, h.r);
          tr.sub_from(Tp + 3 * i);
          tr.add_to(Tj);
        }
      }
      wall_row_<Sleep>(i, Fp, Tp, max_delta);
    }
    return max_delta;
  }

  /// Wall contacts of particle @p i, added to its force and torque after its pair contacts.
  template <bool Sleep>
  CFDDEM_DEM_INLINE void wall_row_(Index i, double* Fp, double* Tp, double& max_delta_io) const {
    const Index* woff = wall_off_;
    const Index w0 = woff[i], w1 = woff[i + 1];
    if (w0 == w1) return;
    if constexpr (Sleep)
      if (asleep_[i]) return;
    double max_delta = max_delta_io;  // (a local: the history stores could alias the reference)
    const int* wl = wall_ids_;
    const double dt = dt_;
    const History zero = wall_hist.zero();
    const double* V = V_;
    const double* W = W_;
    const V3 xi = V3::load(X_ + 3 * i);
    const double ri = R_[i], mi = M_[i];
    const contact::PairCoefficients& cw =
        coeff_[static_cast<std::size_t>(type_[i] * ntypes_ + wall_type_)];
    V3 fi{}, tqi{};
    for (Index k = w0; k < w1; ++k) {
      const WallContact wc = walls.contact(wl[k], xi.eigen());
      const double delta = ri - wc.gap;
      if (delta <= 0.0) continue;
      max_delta = std::max(max_delta, delta);
      History& h = wall_hist[k];
      if (h.touched != eval - 1) h = zero;
      h.touched = eval;
      const double ci = ri - 0.5 * delta;
      const V3 wi = V3::load(W + 3 * i);
      const V3 n(wc.n);
      const contact::ContactInput in{n, delta, ri, mi, ci, 0.0, V3::load(V + 3 * i), ci * wi};
      const contact::ContactOutput out = law.evaluate(cw, in, h.t, dt);
      fi += out.force_i;
      tqi -= ci * out.n_cross_ft;
      if constexpr (Rolling::enabled) {
        const rolling::RollingInput rin{n, wi, out.k_n, delta, out.f_n, ri, ri, ci, mi * ri * ri, 0.0, cw.mu_r, cw.eta_r, dt};
        tqi -= rolling_law.template torque<true>(rin, h.r);
      }
    }
    max_delta_io = max_delta;
    fi.add_to(Fp + 3 * i);
    tqi.add_to(Tp + 3 * i);
  }

  /// The lane path of contacts_rows_ (same contributions in the same order per particle, hence
  /// bitwise the same sums): the touching pairs of a run of rows are compacted into @p s, evaluated
  /// by contact::pair_forces_add_avx2 four at a time and added to F and T pair by pair in list
  /// order; then the rows' wall contacts. A row's force is complete once its own pairs are added (later
  /// rows only touch particles j > row), so deferring its walls to the end of the chunk keeps the
  /// order of every particle's additions.
  template <bool Sleep>
  double lane_rows(Index i0, Index i1, double* Fp, double* Tp, Lanes& s) const {
    const Index* off = off_;
    const Index* nb = nb_;
    const int ntypes = ntypes_;
    const History zero = pair_hist.zero();
    const double* X = X_;
    const double* R = R_;
    const int* type = type_;
    Index* si = s.i.data();
    Index* sj = s.j.data();
    Index* sk = s.k.data();
    contact::PairBatch b;
    b.x = X;
    b.v = V_;
    b.w = W_;
    b.r = R;
    b.m = M_;
    b.i = si;
    b.j = sj;
    b.c = s.c.data();
    b.xi = s.xi.data();
    b.dt = dt_;
    b.far_from = far_from;
    b.F_far = F_far;
    b.T_far = T_far;
    double max_delta = 0.0;
    b.max_delta = &max_delta;
    for (Index i = i0; i < i1;) {
      // Compact the touching pairs of rows [row0, i) (branch-free, as contacts_rows_' pass 1).
      const Index row0 = i;
      std::size_t c = 0;
      if constexpr (Sleep)
        i = compact_awake_(i, i1, si, sk, c);
      else
        i = contact::compact_touching(X, R, off, nb, i, i1, lane_chunk, si, sk, c);
      // Histories (zeroed when new), coefficients, kernel and sums, then the rows' walls.
      const std::int64_t ev = eval;  // (a local: the history writes could alias the member)
      for (std::size_t q = 0; q < c; ++q) {
        const Index k = sk[q];
        const Index j = nb[k];
        sj[q] = j;
        if constexpr (Sleep) mark_wake_(si[q], j);
        if (q + 8 < c) CFDDEM_PREFETCH_WRITE(&pair_hist[sk[q + 8]]);  // its stamp is read next
        History& h = pair_hist[k];
        if (h.touched != ev - 1) h = zero;
        h.touched = ev;
        s.xi[q] = &h.t;
        s.c[q] = coeff_ + static_cast<std::size_t>(type[si[q]] * ntypes + type[j]);
      }
      b.n = c;
#if CFDDEM_PAIR_LANES_AVX2
      contact::pair_forces_add_avx2<Rolling::enabled>(law, b, Fp, Tp);
#else  // (lanes_ is false without the AVX2 kernel; this keeps the function well-formed)
      const std::size_t S = s.stride;
      contact::pair_forces_scalar<Rolling::enabled>(law, b, s.out.data(), S);
      const double* o = s.out.data();
      for (std::size_t q = 0; q < c; ++q) {
        const bool near = sj[q] < far_from;
        double* fi = Fp + 3 * si[q];
        double* fj = (near ? Fp : F_far) + 3 * sj[q];
        double* ti = Tp + 3 * si[q];
        double* tj = (near ? Tp : T_far) + 3 * sj[q];
        for (int a = 0; a < 3; ++a) {
          const double f = o[(contact::out_force + a) * S + q];
          fi[a] += f;
          fj[a] -= f;
        }
        for (int a = 0; a < 3; ++a) {
          ti[a] -= o[(contact::out_torque_i + a) * S + q];
          tj[a] -= o[(contact::out_torque_j + a) * S + q];
        }
        if constexpr (Rolling::enabled)
          for (int a = 0; a < 3; ++a) {
            const double tr = o[(contact::out_rolling + a) * S + q];
            ti[a] -= tr;
            tj[a] += tr;
          }
      }
#endif
      lane_walls_<Sleep>(row0, i, Fp, Tp, s, max_delta);
    }
    return max_delta;
  }

  /// The lane path of walls_row_ for rows [r0, r1): the touching wall contacts are compacted in row
  /// order, evaluated four at a time by contact::wall_forces_avx2, and each row's contributions are
  /// summed in order into a zero V3 that is then added to the row, as walls_row_ does (so the sums
  /// are bitwise the same).
  template <bool Sleep>
  void lane_walls_(Index r0, Index r1, double* Fp, double* Tp, Lanes& s, double& max_delta_io) const {
    const Index* woff = wall_off_;
    if (woff[r0] == woff[r1]) return;
    double max_delta = max_delta_io;  // (a local: the stores below could alias the reference)
    const int* wl = wall_ids_;
    const History zero = wall_hist.zero();
    const double* X = X_;
    const double* R = R_;
    const int* type = type_;
    const int ntypes = ntypes_;
    const std::size_t S = s.wstride;
    double* nx = s.wn.data();
    double* ny = nx + S;
    double* nz = ny + S;
    std::size_t c = 0;
    for (Index r = r0; r < r1; ++r) {
      if constexpr (Sleep)
        if (asleep_[r]) continue;
      for (Index k = woff[r]; k < woff[r + 1]; ++k) {
        const WallContact wc = walls.contact(wl[k], V3::load(X + 3 * r).eigen());
        const double delta = R[r] - wc.gap;
        if (delta <= 0.0) continue;
        max_delta = std::max(max_delta, delta);
        History& h = wall_hist[k];
        if (h.touched != eval - 1) h = zero;
        h.touched = eval;
        s.wi[c] = r;
        nx[c] = wc.n[0];
        ny[c] = wc.n[1];
        nz[c] = wc.n[2];
        s.wd[c] = delta;
        s.wxi[c] = &h.t;
        s.wc[c] = coeff_ + static_cast<std::size_t>(type[r] * ntypes + wall_type_);
        ++c;
      }
    }
    max_delta_io = max_delta;
    const double* o = s.wout.data();
    if (c > 0) {
      contact::WallBatch b;
      b.v = V_;
      b.w = W_;
      b.r = R;
      b.m = M_;
      b.i = s.wi.data();
      b.nx = nx;
      b.ny = ny;
      b.nz = nz;
      b.delta = s.wd.data();
      b.c = s.wc.data();
      b.xi = s.wxi.data();
      b.n = c;
      b.dt = dt_;
#if CFDDEM_PAIR_LANES_AVX2
      contact::wall_forces_avx2<Rolling::enabled>(law, b, s.wout.data(), S);
#else  // (lanes_ is false without the AVX2 kernel; this keeps the function well-formed)
      contact::wall_forces_scalar<Rolling::enabled>(law, b, s.wout.data(), S);
#endif
    }
    auto lane3 = [o, S](int comp, std::size_t q) {
      return V3{o[static_cast<std::size_t>(comp) * S + q], o[static_cast<std::size_t>(comp + 1) * S + q],
                o[static_cast<std::size_t>(comp + 2) * S + q]};
    };
    std::size_t q = 0;
    for (Index r = r0; r < r1; ++r) {
      if (woff[r] == woff[r + 1]) continue;
      V3 fi{}, tqi{};
      for (; q < c && s.wi[q] == r; ++q) {
        fi += lane3(contact::out_force, q);
        tqi -= lane3(contact::out_torque_i, q);
        if constexpr (Rolling::enabled) tqi -= lane3(contact::out_rolling, q);
      }
      fi.add_to(Fp + 3 * r);
      tqi.add_to(Tp + 3 * r);
    }
  }

 private:
  /// Marks the resting bead of a touching pair with one resting bead to wake when the pair's
  /// relative speed (the moving bead's speed: the resting one has v = 0) exceeds the wake speed.
  /// Threads may mark the same bead: relaxed stores of the same value.
  CFDDEM_DEM_INLINE void mark_wake_(Index i, Index j) const noexcept {
    const std::uint8_t si = asleep_[i], sj = asleep_[j];
    if (si == sj) return;
    const V3 dv = V3::load(V_ + 3 * i) - V3::load(V_ + 3 * j);
    if (norm2(dv) > wake_speed2_) {
      std::atomic_ref<std::uint8_t>(wake_[si ? i : j]).store(1, std::memory_order_relaxed);
      std::atomic_ref<std::uint8_t>(*any_wake_).store(1, std::memory_order_relaxed);
    }
  }
  /// contact::compact_touching without the pairs of two resting beads (branch-free; no stores but
  /// the compacted slots, so the count stays in a register).
  Index compact_awake_(Index i0, Index i1, Index* si, Index* sk, std::size_t& c_io) const noexcept {
    const std::uint8_t* S = asleep_;
    std::size_t c = c_io;
    Index i = i0;
    while (i < i1) {
      const V3 xi = V3::load(X_ + 3 * i);
      const double ri = R_[i];
      const std::uint8_t s_i = S[i];
      for (Index k = off_[i], k1 = off_[i + 1]; k < k1; ++k) {
        const Index j = nb_[k];
        const V3 d = xi - V3::load(X_ + 3 * j);
        const double rs = ri + R_[j];
        si[c] = i;
        sk[c] = k;
        c += (norm2(d) < rs * rs) & !(s_i & S[j]) ? 1 : 0;
      }
      ++i;
      if (c >= lane_chunk) break;
    }
    c_io = c;
    return i;
  }
};

}  // namespace cfddem::dem

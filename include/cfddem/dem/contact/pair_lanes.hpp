// SPDX-License-Identifier: MIT
/// @file pair_lanes.hpp  Batched particle-particle kernel of the Hertz-Mindlin law (+ optional CDT
/// rolling torque): n touching pairs in, per-pair forces and torques out (structure of arrays), the
/// tangential histories updated in place. Two implementations with identical arithmetic:
///
/// - pair_forces_scalar: one pair at a time through HertzMindlin::evaluate and Cdt::torque (the
///   reference, compiled everywhere);
/// - pair_forces_avx2 / pair_forces_add_avx2: four pairs per AVX2 lane group (x86-64, GCC or clang;
///   chosen at run time with avx2_available()). Positions, velocities and spins are gathered with
///   3-wide masked loads and a 4x4 transpose; the law's branches (clipping, Coulomb cap, zero spin)
///   become blends. Up to 16 groups at a time run a first phase (distance, normal, R*, m*, the
///   square roots) and then the rest of the law, so that the square-root and division latencies of
///   different groups overlap. The _add_ variant adds the results straight into force and torque
///   arrays, pair by pair in the engine's order. Every lane performs the same IEEE operations in the
///   same order as the scalar code (no FMA: the functions are compiled for "avx2" only, which does
///   not include FMA), so the results are bitwise equal to the scalar kernel's
///   (tests/dem/pair_lanes_test.cpp checks it on random contacts, Coulomb-capped ones included, and
///   whole engine trajectories).
///
/// Why: on the settled case-B bed the per-contact chain of square roots and divisions (four roots,
/// two divisions per pair) is latency-bound when evaluated one contact at a time; in lanes the
/// engine pays each latency once per four contacts (docs/dem_performance.md has the figures).
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/dem/contact/hertz_mindlin.hpp>
#include <cfddem/dem/contact/v3.hpp>
#include <cfddem/dem/rolling/cdt.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

/// Whether the AVX2 lane kernel is compiled (x86-64 with GCC or clang; -DCFDDEM_NO_SIMD turns it off).
#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && !defined(CFDDEM_NO_SIMD)
#define CFDDEM_PAIR_LANES_AVX2 1
#include <immintrin.h>
#else
#define CFDDEM_PAIR_LANES_AVX2 0
#endif

namespace cfddem::dem::contact {

/// Inputs of a batch of n touching particle pairs (all arrays indexed by the pair q < n).
struct PairBatch {
  const double* x = nullptr;  ///< positions, 3 doubles per particle [m]
  const double* v = nullptr;  ///< velocities [m/s]
  const double* w = nullptr;  ///< angular velocities [rad/s]
  const double* r = nullptr;  ///< radii [m]
  const double* m = nullptr;  ///< masses [kg]
  const Index* i = nullptr;   ///< first particle of pair q
  const Index* j = nullptr;   ///< second particle (the normal points from j to i)
  const PairCoefficients* const* c = nullptr;  ///< type-pair constants of pair q
  V3* const* xi = nullptr;    ///< tangential spring of pair q (read and updated)
  std::size_t n = 0;          ///< number of pairs (every pair must overlap: delta > 0)
  double dt = 0.0;            ///< time step [s]
  /// Overlap check (dem/state_checks.hpp): when non-null, *max_delta is raised to the largest
  /// overlap delta of the batch (one max per four pairs).
  double* max_delta = nullptr;
  /// pair_forces_add_avx2 only: the sums of particles j >= far_from go to F_far / T_far instead
  /// of F / T (a thread's contributions to particles another thread owns; the default sends all
  /// to F / T).
  Index far_from = std::numeric_limits<Index>::max();
  double* F_far = nullptr;
  double* T_far = nullptr;
};

/// Output components: out[comp * stride + q] for pair q.
enum PairOutComponent : int {
  out_force = 0,       ///< 0..2: force on i (-force on j) [N]
  out_torque_i = 3,    ///< 3..5: c_i n x F_t (subtract from the torque of i) [N m]
  out_torque_j = 6,    ///< 6..8: c_j n x F_t (subtract from the torque of j) [N m]
  out_rolling = 9,     ///< 9..11: CDT torque T_r (-T_r on i, +T_r on j) [N m]; zero without rolling
  out_components = 12
};

/// Reference kernel: the engine's per-contact arithmetic (pass 1b geometry, HertzMindlin::evaluate,
/// Cdt::torque) for each pair in turn. @p WithCdt adds the CDT rolling torque.
template <bool WithCdt>
inline void pair_forces_scalar(const HertzMindlin& law, const PairBatch& b, double* out, std::size_t stride) noexcept {
  const rolling::Cdt cdt;
  for (std::size_t q = 0; q < b.n; ++q) {
    const Index i = b.i[q], j = b.j[q];
    const double ri = b.r[i], rj = b.r[j], mi = b.m[i], mj = b.m[j];
    const V3 d = V3::load(b.x + 3 * i) - V3::load(b.x + 3 * j);
    const double rs = ri + rj;
    const double dist = std::sqrt(norm2(d));
    const double delta = rs - dist;
    const double ms = mi + mj;
    const double inv = 1.0 / (dist * rs * ms);
    const V3 nrm = (rs * ms * inv) * d;
    const double r_eff = ri * rj * dist * ms * inv, m_eff = mi * mj * dist * rs * inv;
    if (b.max_delta) *b.max_delta = std::max(*b.max_delta, delta);
    const double ci = ri - 0.5 * delta, cj = rj - 0.5 * delta;
    const PairCoefficients& c = *b.c[q];
    const ContactInput in{nrm,
                          delta,
                          r_eff,
                          m_eff,
                          ci,
                          cj,
                          V3::load(b.v + 3 * i) - V3::load(b.v + 3 * j),
                          ci * V3::load(b.w + 3 * i) + cj * V3::load(b.w + 3 * j)};
    const ContactOutput o = law.evaluate(c, in, *b.xi[q], b.dt);
    const V3 ti = ci * o.n_cross_ft, tj = cj * o.n_cross_ft;
    V3 tr{};
    if constexpr (WithCdt) {
      rolling::NoHistory h;
      const rolling::RollingInput rin{nrm, V3::load(b.w + 3 * i) - V3::load(b.w + 3 * j), o.k_n, delta, o.f_n, r_eff, ri, ci,
                                      mi * ri * ri, mj * rj * rj, c.mu_r, c.eta_r, b.dt};
      tr = cdt.torque<false>(rin, h);
    }
    const double vals[out_components] = {o.force_i.x, o.force_i.y, o.force_i.z, ti.x, ti.y, ti.z,
                                         tj.x,        tj.y,        tj.z,        tr.x, tr.y, tr.z};
    for (int k = 0; k < out_components; ++k) out[static_cast<std::size_t>(k) * stride + q] = vals[k];
  }
}

/// Inputs of a batch of n touching particle-wall contacts: particle i[q] against a wall whose unit
/// normal (nx, ny, nz)[q] points from the wall to the particle centre, with overlap delta[q] > 0.
/// The outputs use the pair layout: out_force (on the particle), out_torque_i (c_i n x F_t, to
/// subtract) and out_rolling (CDT torque, to subtract); out_torque_j is not written.
struct WallBatch {
  const double* v = nullptr;   ///< velocities, 3 doubles per particle [m/s]
  const double* w = nullptr;   ///< angular velocities [rad/s]
  const double* r = nullptr;   ///< radii [m]
  const double* m = nullptr;   ///< masses [kg]
  const Index* i = nullptr;    ///< particle of contact q
  const double* nx = nullptr;  ///< wall normal of contact q, x component (likewise ny, nz)
  const double* ny = nullptr;
  const double* nz = nullptr;
  const double* delta = nullptr;               ///< overlap of contact q [m]
  const PairCoefficients* const* c = nullptr;  ///< particle-wall constants of contact q
  V3* const* xi = nullptr;                     ///< tangential spring of contact q (read and updated)
  std::size_t n = 0;
  double dt = 0.0;  ///< time step [s]
};

/// Reference wall kernel: the engine's scalar wall arithmetic (HertzMindlin::evaluate with
/// R* = r_i, m* = m_i, c_j = 0; Cdt::torque<true>, whose lever is R* = r_i) for each contact in turn.
template <bool WithCdt>
inline void wall_forces_scalar(const HertzMindlin& law, const WallBatch& b, double* out, std::size_t stride) noexcept {
  const rolling::Cdt cdt;
  for (std::size_t q = 0; q < b.n; ++q) {
    const Index i = b.i[q];
    const double ri = b.r[i], mi = b.m[i], delta = b.delta[q];
    const V3 nrm{b.nx[q], b.ny[q], b.nz[q]};
    const double ci = ri - 0.5 * delta;
    const V3 wi = V3::load(b.w + 3 * i);
    const PairCoefficients& c = *b.c[q];
    const ContactInput in{nrm, delta, ri, mi, ci, 0.0, V3::load(b.v + 3 * i), ci * wi};
    const ContactOutput o = law.evaluate(c, in, *b.xi[q], b.dt);
    const V3 ti = ci * o.n_cross_ft;
    V3 tr{};
    if constexpr (WithCdt) {
      rolling::NoHistory h;
      const rolling::RollingInput rin{nrm, wi, o.k_n, delta, o.f_n, ri, ri, ci, mi * ri * ri, 0.0, c.mu_r, c.eta_r, b.dt};
      tr = cdt.torque<true>(rin, h);
    }
    const double vals[9] = {o.force_i.x, o.force_i.y, o.force_i.z, ti.x, ti.y, ti.z, tr.x, tr.y, tr.z};
    for (int k = 0; k < 3; ++k) {
      out[static_cast<std::size_t>(out_force + k) * stride + q] = vals[k];
      out[static_cast<std::size_t>(out_torque_i + k) * stride + q] = vals[3 + k];
      out[static_cast<std::size_t>(out_rolling + k) * stride + q] = vals[6 + k];
    }
  }
}

/// Branch-free compaction of touching listed pairs (the engine's pass 1): appends slot k and row i
/// of every listed pair (i, nb[k]) of rows i0, i0 + 1, ... with |x_i - x_j|^2 < (r_i + r_j)^2 to
/// (si, sk) at position c, and stops after the row that brings c to @p limit or more, or at @p i1.
/// Returns the next row. si and sk must hold limit + (longest row) entries.
inline Index compact_touching(const double* X, const double* R, const Index* off, const Index* nb, Index i0,
                                     Index i1, std::size_t limit, Index* si, Index* sk, std::size_t& c) noexcept {
  Index i = i0;
  while (i < i1) {
    const V3 xi = V3::load(X + 3 * i);
    const double ri = R[i];
    for (Index k = off[i], k1 = off[i + 1]; k < k1; ++k) {
      const Index j = nb[k];
      const V3 d = xi - V3::load(X + 3 * j);
      const double rs = ri + R[j];
      si[c] = i;
      sk[c] = k;
      c += norm2(d) < rs * rs ? 1 : 0;
    }
    ++i;
    if (c >= limit) break;
  }
  return i;
}

#if CFDDEM_PAIR_LANES_AVX2

/// Whether this CPU runs the AVX2 kernel (checked once).
[[nodiscard]] inline bool avx2_available() noexcept {
  static const bool has = [] {
    __builtin_cpu_init();  // (needed when first called from a static initialiser)
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return has;
}

namespace detail {
#define CFDDEM_AVX2_INLINE __attribute__((target("avx2"), always_inline)) inline

struct L3 {
  __m256d x, y, z;
};

/// Lanes (p[3 a_0 + c], ..., p[3 a_3 + c]) for c = 0, 1, 2: four masked 3-wide loads (never past a
/// particle's last component) and a 4x4 transpose.
CFDDEM_AVX2_INLINE L3 gather3(const double* p, const Index* a) noexcept {
  const __m256i m3 = _mm256_set_epi64x(0, -1, -1, -1);
  const __m256d r0 = _mm256_maskload_pd(p + 3 * a[0], m3), r1 = _mm256_maskload_pd(p + 3 * a[1], m3);
  const __m256d r2 = _mm256_maskload_pd(p + 3 * a[2], m3), r3 = _mm256_maskload_pd(p + 3 * a[3], m3);
  const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);  // x0 x1 z0 z1 | y0 y1 . .
  const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
  return L3{_mm256_permute2f128_pd(t0, t2, 0x20), _mm256_permute2f128_pd(t1, t3, 0x20),
            _mm256_permute2f128_pd(t0, t2, 0x31)};
}
CFDDEM_AVX2_INLINE L3 gather3p(V3* const* p) noexcept {
  const __m256i m3 = _mm256_set_epi64x(0, -1, -1, -1);
  const __m256d r0 = _mm256_maskload_pd(&p[0]->x, m3), r1 = _mm256_maskload_pd(&p[1]->x, m3);
  const __m256d r2 = _mm256_maskload_pd(&p[2]->x, m3), r3 = _mm256_maskload_pd(&p[3]->x, m3);
  const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
  const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
  return L3{_mm256_permute2f128_pd(t0, t2, 0x20), _mm256_permute2f128_pd(t1, t3, 0x20),
            _mm256_permute2f128_pd(t0, t2, 0x31)};
}
CFDDEM_AVX2_INLINE __m256d gather1(const double* p, const Index* a) noexcept {
  return _mm256_set_pd(p[a[3]], p[a[2]], p[a[1]], p[a[0]]);
}
CFDDEM_AVX2_INLINE __m256d field(const PairCoefficients* const* c, std::size_t off, bool same) noexcept {
  auto get = [off](const PairCoefficients* p) {
    return *reinterpret_cast<const double*>(reinterpret_cast<const char*>(p) + off);
  };
  if (same) return _mm256_set1_pd(get(c[0]));
  return _mm256_set_pd(get(c[3]), get(c[2]), get(c[1]), get(c[0]));
}
CFDDEM_AVX2_INLINE __m256d dot3(const L3& a, const L3& b) noexcept {  // (ax bx + ay by) + az bz, as V3 dot
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(a.x, b.x), _mm256_mul_pd(a.y, b.y)), _mm256_mul_pd(a.z, b.z));
}
CFDDEM_AVX2_INLINE L3 scale(__m256d s, const L3& a) noexcept {
  return L3{_mm256_mul_pd(s, a.x), _mm256_mul_pd(s, a.y), _mm256_mul_pd(s, a.z)};
}
CFDDEM_AVX2_INLINE L3 sub(const L3& a, const L3& b) noexcept {
  return L3{_mm256_sub_pd(a.x, b.x), _mm256_sub_pd(a.y, b.y), _mm256_sub_pd(a.z, b.z)};
}
CFDDEM_AVX2_INLINE L3 add(const L3& a, const L3& b) noexcept {
  return L3{_mm256_add_pd(a.x, b.x), _mm256_add_pd(a.y, b.y), _mm256_add_pd(a.z, b.z)};
}
CFDDEM_AVX2_INLINE L3 cross(const L3& a, const L3& b) noexcept {
  return L3{_mm256_sub_pd(_mm256_mul_pd(a.y, b.z), _mm256_mul_pd(a.z, b.y)),
            _mm256_sub_pd(_mm256_mul_pd(a.z, b.x), _mm256_mul_pd(a.x, b.z)),
            _mm256_sub_pd(_mm256_mul_pd(a.x, b.y), _mm256_mul_pd(a.y, b.x))};
}
CFDDEM_AVX2_INLINE L3 blend(const L3& a, const L3& b, __m256d m) noexcept {  // m ? b : a
  return L3{_mm256_blendv_pd(a.x, b.x, m), _mm256_blendv_pd(a.y, b.y, m), _mm256_blendv_pd(a.z, b.z, m)};
}
CFDDEM_AVX2_INLINE void store3(double* out, std::size_t stride, std::size_t q, const L3& a) noexcept {
  _mm256_storeu_pd(out + q, a.x);
  _mm256_storeu_pd(out + stride + q, a.y);
  _mm256_storeu_pd(out + 2 * stride + q, a.z);
}
/// Writes lane l of @p a to *p[l] (two-wide and scalar stores: the 4th double after a V3 belongs to
/// someone else).
CFDDEM_AVX2_INLINE void scatter3p(V3* const* p, const L3& a, int lanes) noexcept {
  const __m256d t0 = _mm256_unpacklo_pd(a.x, a.y), t1 = _mm256_unpackhi_pd(a.x, a.y);  // x0 y0 x2 y2 | x1 y1 x3 y3
  alignas(32) double z[4];
  _mm256_store_pd(z, a.z);
  _mm_storeu_pd(&p[0]->x, _mm256_castpd256_pd128(t0));
  p[0]->z = z[0];
  if (lanes > 1) {
    _mm_storeu_pd(&p[1]->x, _mm256_castpd256_pd128(t1));
    p[1]->z = z[1];
  }
  if (lanes > 2) {
    _mm_storeu_pd(&p[2]->x, _mm256_extractf128_pd(t0, 1));
    p[2]->z = z[2];
  }
  if (lanes > 3) {
    _mm_storeu_pd(&p[3]->x, _mm256_extractf128_pd(t1, 1));
    p[3]->z = z[3];
  }
}
}  // namespace detail

namespace detail {
/// Results of one lane group.
struct GroupOut {
  L3 force, torque_i, torque_j, rolling;
};

/// Particle indices of the group at q0 (lanes past b.n repeat pair b.n - 1).
CFDDEM_AVX2_INLINE int group_indices(const PairBatch& b, std::size_t q0, Index* I, Index* J) noexcept {
  const int lanes = b.n - q0 >= 4 ? 4 : static_cast<int>(b.n - q0);
  for (int l = 0; l < 4; ++l) {
    const std::size_t q = q0 + static_cast<std::size_t>(l < lanes ? l : lanes - 1);
    I[l] = b.i[q];
    J[l] = b.j[q];
  }
  return lanes;
}

/// What the first phase computes for a group: everything up to the square roots (engine pass 1b
/// plus sqrt(R* delta), sqrt(sqrt(R* delta) m*) and |omega_rel|).
struct Geo {
  L3 n, os, wr;
  __m256d delta, r_eff, m_eff, ci, cj, sq, sqm, w2, sw;
};

template <bool WithCdt>
CFDDEM_AVX2_INLINE void pair_geometry_avx2(const PairBatch& b, std::size_t q0, Geo& g) noexcept {
  const __m256d half = _mm256_set1_pd(0.5), one = _mm256_set1_pd(1.0), zero = _mm256_setzero_pd();
  Index I[4], J[4];
  group_indices(b, q0, I, J);
  const __m256d ri = gather1(b.r, I), rj = gather1(b.r, J), mi = gather1(b.m, I), mj = gather1(b.m, J);
  const L3 d = sub(gather3(b.x, I), gather3(b.x, J));
  const __m256d rs = _mm256_add_pd(ri, rj);
  const __m256d dist = _mm256_sqrt_pd(dot3(d, d));
  g.delta = _mm256_sub_pd(rs, dist);
  const __m256d ms = _mm256_add_pd(mi, mj);
  const __m256d inv = _mm256_div_pd(one, _mm256_mul_pd(_mm256_mul_pd(dist, rs), ms));
  g.n = scale(_mm256_mul_pd(_mm256_mul_pd(rs, ms), inv), d);
  g.r_eff = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(ri, rj), dist), ms), inv);
  g.m_eff = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(mi, mj), dist), rs), inv);
  g.ci = _mm256_sub_pd(ri, _mm256_mul_pd(half, g.delta));
  g.cj = _mm256_sub_pd(rj, _mm256_mul_pd(half, g.delta));
  const L3 wi = gather3(b.w, I), wj = gather3(b.w, J);
  g.os = add(scale(g.ci, wi), scale(g.cj, wj));
  g.sq = _mm256_sqrt_pd(_mm256_mul_pd(g.r_eff, g.delta));
  g.sqm = _mm256_sqrt_pd(_mm256_mul_pd(g.sq, g.m_eff));
  if constexpr (WithCdt) {
    g.wr = sub(wi, wj);
    g.w2 = dot3(g.wr, g.wr);
    g.sw = _mm256_sqrt_pd(_mm256_blendv_pd(one, g.w2, _mm256_cmp_pd(g.w2, zero, _CMP_GT_OQ)));
  }
}

/// The rest of the law for the group at q0 (its history is read and written here). With @p Wall,
/// lane l is particle I[l] against a wall: v_rel = v_i and R* = r_i (also the CDT lever, Cdt::torque<true>).
template <bool WithCdt, bool Wall = false>
CFDDEM_AVX2_INLINE GroupOut pair_finish_avx2(const HertzMindlin::Params& p, const PairBatch& b, std::size_t q0,
                                             const Geo& g, Index* I, Index* J) noexcept {
  const __m256d dt = _mm256_set1_pd(b.dt), hdt = _mm256_set1_pd(0.5 * b.dt);
  const __m256d zero = _mm256_setzero_pd(), mone = _mm256_set1_pd(-1.0);
  const __m256d sign = _mm256_set1_pd(-0.0);
  const int lanes = group_indices(b, q0, I, J);
  const PairCoefficients* C[4];
  V3* H[4];
  for (int l = 0; l < 4; ++l) {
    const std::size_t q = q0 + static_cast<std::size_t>(l < lanes ? l : lanes - 1);
    C[l] = b.c[q];
    H[l] = b.xi[q];
  }
  const bool same = C[0] == C[1] && C[0] == C[2] && C[0] == C[3];
  const __m256d kn_s = field(C, offsetof(PairCoefficients, kn_s), same);
  const __m256d gn_s = field(C, offsetof(PairCoefficients, gn_s), same);
  const __m256d kt_s = field(C, offsetof(PairCoefficients, kt_s), same);
  const __m256d gt_s = field(C, offsetof(PairCoefficients, gt_s), same);
  const __m256d mu = field(C, offsetof(PairCoefficients, mu), same);
  const L3& n = g.n;
  L3 vr;
  if constexpr (Wall)
    vr = gather3(b.v, I);
  else
    vr = sub(gather3(b.v, I), gather3(b.v, J));

  // Normal force (HertzMindlin::evaluate).
  __m256d k_n = _mm256_mul_pd(kn_s, g.sq);
  const __m256d gamma_n = _mm256_mul_pd(gn_s, g.sqm);
  const __m256d v_n = dot3(vr, n);
  __m256d f_n = _mm256_sub_pd(_mm256_mul_pd(k_n, g.delta), _mm256_mul_pd(gamma_n, v_n));
  if (p.damping == NormalDamping::pair_implicit) {
    const __m256d s = _mm256_div_pd(g.m_eff, _mm256_add_pd(g.m_eff, _mm256_mul_pd(hdt, gamma_n)));
    f_n = _mm256_mul_pd(f_n, s);
    k_n = _mm256_mul_pd(k_n, s);
  }
  if (!p.tensile) f_n = _mm256_blendv_pd(f_n, zero, _mm256_cmp_pd(f_n, zero, _CMP_LT_OQ));  // std::max(f_n, 0)

  // Tangential spring with history and Coulomb cap.
  const __m256d k_t = _mm256_mul_pd(kt_s, g.sq);
  const L3 v_t = add(sub(vr, scale(v_n, n)), cross(n, g.os));
  L3 xi = gather3p(H);
  xi = add(xi, scale(dt, v_t));
  xi = sub(xi, scale(dot3(xi, n), n));
  L3 f_t = scale(_mm256_xor_pd(k_t, sign), xi);
  const __m256d f_cap = _mm256_mul_pd(mu, _mm256_andnot_pd(sign, f_n));
  const __m256d fc2 = _mm256_mul_pd(f_cap, f_cap);
  const __m256d gamma_t = _mm256_mul_pd(gt_s, g.sqm);
  const L3 gv = scale(gamma_t, v_t);
  if (p.cap_total_tangential) {
    f_t = sub(f_t, gv);
    const __m256d f2 = dot3(f_t, f_t);
    const __m256d capped = _mm256_cmp_pd(f2, fc2, _CMP_GT_OQ);
    if (_mm256_movemask_pd(capped) != 0) {
      const L3 ftc = scale(_mm256_div_pd(f_cap, _mm256_sqrt_pd(f2)), f_t);
      const L3 xic = scale(_mm256_div_pd(mone, k_t), ftc);
      f_t = blend(f_t, ftc, capped);
      xi = blend(xi, xic, capped);
    }
  } else {
    const __m256d ft2 = dot3(f_t, f_t);
    const __m256d capped = _mm256_cmp_pd(ft2, fc2, _CMP_GT_OQ);
    const L3 ftd = sub(f_t, gv);
    if (_mm256_movemask_pd(capped) != 0) {
      const L3 ftc = scale(_mm256_div_pd(f_cap, _mm256_sqrt_pd(ft2)), f_t);
      const L3 xic = scale(_mm256_div_pd(mone, k_t), ftc);
      f_t = blend(ftd, ftc, capped);
      xi = blend(xi, xic, capped);
    } else {
      f_t = ftd;
    }
  }
  scatter3p(H, xi, lanes);
  GroupOut o;
  o.force = add(scale(f_n, n), f_t);
  const L3 nxft = cross(n, f_t);
  o.torque_i = scale(g.ci, nxft);
  o.torque_j = scale(g.cj, nxft);
  if constexpr (WithCdt) {  // rolling::Cdt::torque<false>
    const __m256d mu_r = field(C, offsetof(PairCoefficients, mu_r), same);
    const __m256d spinning = _mm256_cmp_pd(g.w2, zero, _CMP_GT_OQ);
    const __m256d s = _mm256_div_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(mu_r, k_n), g.delta), g.r_eff), g.sw);
    L3 t = scale(s, g.wr);
    t = sub(t, scale(dot3(t, n), n));
    o.rolling = blend(L3{zero, zero, zero}, t, spinning);
  } else {
    o.rolling = L3{zero, zero, zero};
  }
  return o;
}

/// The four (x, y) pairs and z values of a lane vector, lane l at xy[l], z[l].
struct Rows {
  __m128d xy[4];
  alignas(32) double z[4];
};
CFDDEM_AVX2_INLINE void rows(const L3& a, Rows& r) noexcept {
  const __m256d t0 = _mm256_unpacklo_pd(a.x, a.y), t1 = _mm256_unpackhi_pd(a.x, a.y);  // x0 y0 x2 y2 | x1 y1 x3 y3
  r.xy[0] = _mm256_castpd256_pd128(t0);
  r.xy[1] = _mm256_castpd256_pd128(t1);
  r.xy[2] = _mm256_extractf128_pd(t0, 1);
  r.xy[3] = _mm256_extractf128_pd(t1, 1);
  _mm256_store_pd(r.z, a.z);
}
CFDDEM_AVX2_INLINE void add_row(double* p, const Rows& r, int l) noexcept {
  _mm_storeu_pd(p, _mm_add_pd(_mm_loadu_pd(p), r.xy[l]));
  p[2] += r.z[l];
}
CFDDEM_AVX2_INLINE void sub_row(double* p, const Rows& r, int l) noexcept {
  _mm_storeu_pd(p, _mm_sub_pd(_mm_loadu_pd(p), r.xy[l]));
  p[2] -= r.z[l];
}

/// Groups per phase: the first phase (square roots and divisions) runs over up to this many groups
/// before the second, so that the latency chains of different groups overlap.
inline constexpr std::size_t lane_groups = 16;

template <bool WithCdt, bool Add>
CFDDEM_AVX2_INLINE void pair_driver_avx2(const HertzMindlin& law, const PairBatch& b, double* out, std::size_t stride,
                                         double* F, double* T) noexcept {
  Geo geo[lane_groups];
  __m256d max_delta = _mm256_setzero_pd();  // (lanes past b.n repeat pair n - 1: harmless for a max)
  for (std::size_t base = 0; base < b.n; base += 4 * lane_groups) {
    const std::size_t end = b.n - base > 4 * lane_groups ? base + 4 * lane_groups : b.n;
    std::size_t g = 0;
    for (std::size_t q0 = base; q0 < end; q0 += 4, ++g) {
      pair_geometry_avx2<WithCdt>(b, q0, geo[g]);
      max_delta = _mm256_max_pd(max_delta, geo[g].delta);
    }
    g = 0;
    for (std::size_t q0 = base; q0 < end; q0 += 4, ++g) {
      Index I[4], J[4];
      const GroupOut o = pair_finish_avx2<WithCdt>(law.params(), b, q0, geo[g], I, J);
      if constexpr (Add) {
        Rows f, ti, tj, tr;
        rows(o.force, f);
        rows(o.torque_i, ti);
        rows(o.torque_j, tj);
        if constexpr (WithCdt) rows(o.rolling, tr);
        const int lanes = b.n - q0 >= 4 ? 4 : static_cast<int>(b.n - q0);
        for (int l = 0; l < lanes; ++l) {
          const bool near = J[l] < b.far_from;
          double* Fi = F + 3 * I[l];
          double* Fj = (near ? F : b.F_far) + 3 * J[l];
          double* Ti = T + 3 * I[l];
          double* Tj = (near ? T : b.T_far) + 3 * J[l];
          add_row(Fi, f, l);
          sub_row(Fj, f, l);
          sub_row(Ti, ti, l);
          sub_row(Tj, tj, l);
          if constexpr (WithCdt) {
            sub_row(Ti, tr, l);
            add_row(Tj, tr, l);
          }
        }
      } else {
        store3(out + out_force * stride, stride, q0, o.force);
        store3(out + out_torque_i * stride, stride, q0, o.torque_i);
        store3(out + out_torque_j * stride, stride, q0, o.torque_j);
        store3(out + out_rolling * stride, stride, q0, o.rolling);
      }
    }
  }
  if (b.max_delta) {
    alignas(32) double e[4];
    _mm256_store_pd(e, max_delta);
    *b.max_delta = std::max({*b.max_delta, e[0], e[1], e[2], e[3]});
  }
}

CFDDEM_AVX2_INLINE __m256d lanes_at(const double* a, const std::size_t* Q) noexcept {
  return _mm256_set_pd(a[Q[3]], a[Q[2]], a[Q[1]], a[Q[0]]);
}

/// Geo of the wall group at q0 (lanes past b.n repeat contact b.n - 1): what walls_row_ / the scalar
/// wall kernel compute before HertzMindlin::evaluate (R* = r_i, m* = m_i, c_j = 0, omega_rel = omega_i).
template <bool WithCdt>
CFDDEM_AVX2_INLINE void wall_geometry_avx2(const WallBatch& b, std::size_t q0, Geo& g, Index* I) noexcept {
  const __m256d half = _mm256_set1_pd(0.5), one = _mm256_set1_pd(1.0), zero = _mm256_setzero_pd();
  const int lanes = b.n - q0 >= 4 ? 4 : static_cast<int>(b.n - q0);
  std::size_t Q[4];
  for (int l = 0; l < 4; ++l) {
    Q[l] = q0 + static_cast<std::size_t>(l < lanes ? l : lanes - 1);
    I[l] = b.i[Q[l]];
  }
  g.n = L3{lanes_at(b.nx, Q), lanes_at(b.ny, Q), lanes_at(b.nz, Q)};
  g.delta = lanes_at(b.delta, Q);
  g.r_eff = gather1(b.r, I);
  g.m_eff = gather1(b.m, I);
  g.ci = _mm256_sub_pd(g.r_eff, _mm256_mul_pd(half, g.delta));
  g.cj = zero;
  const L3 wi = gather3(b.w, I);
  g.os = scale(g.ci, wi);
  g.sq = _mm256_sqrt_pd(_mm256_mul_pd(g.r_eff, g.delta));
  g.sqm = _mm256_sqrt_pd(_mm256_mul_pd(g.sq, g.m_eff));
  if constexpr (WithCdt) {
    g.wr = wi;
    g.w2 = dot3(g.wr, g.wr);
    g.sw = _mm256_sqrt_pd(_mm256_blendv_pd(one, g.w2, _mm256_cmp_pd(g.w2, zero, _CMP_GT_OQ)));
  }
}

template <bool WithCdt>
CFDDEM_AVX2_INLINE void wall_driver_avx2(const HertzMindlin& law, const WallBatch& w, double* out,
                                         std::size_t stride) noexcept {
  PairBatch b;  // what pair_finish_avx2 reads for a wall group (j is never used with Wall)
  b.v = w.v;
  b.i = w.i;
  b.j = w.i;
  b.c = w.c;
  b.xi = w.xi;
  b.n = w.n;
  b.dt = w.dt;
  Geo geo[lane_groups];
  for (std::size_t base = 0; base < w.n; base += 4 * lane_groups) {
    const std::size_t end = w.n - base > 4 * lane_groups ? base + 4 * lane_groups : w.n;
    std::size_t g = 0;
    Index I[4], J[4];
    for (std::size_t q0 = base; q0 < end; q0 += 4, ++g) wall_geometry_avx2<WithCdt>(w, q0, geo[g], I);
    g = 0;
    for (std::size_t q0 = base; q0 < end; q0 += 4, ++g) {
      const GroupOut o = pair_finish_avx2<WithCdt, true>(law.params(), b, q0, geo[g], I, J);
      store3(out + out_force * stride, stride, q0, o.force);
      store3(out + out_torque_i * stride, stride, q0, o.torque_i);
      store3(out + out_rolling * stride, stride, q0, o.rolling);
    }
  }
}
}  // namespace detail

/// The AVX2 wall kernel: same contract and (bitwise) same results as wall_forces_scalar; @p out as
/// for pair_forces_avx2 (stride >= n rounded up to a multiple of 4).
template <bool WithCdt>
__attribute__((target("avx2"))) void wall_forces_avx2(const HertzMindlin& law, const WallBatch& b, double* out,
                                                      std::size_t stride) noexcept {
  detail::wall_driver_avx2<WithCdt>(law, b, out, stride);
}

/// The AVX2 kernel: same contract and (bitwise) same results as pair_forces_scalar. Call only when
/// avx2_available(). @p out must hold out_components * stride doubles with stride >= n rounded up
/// to a multiple of 4 (the last group's unused lanes are written with copies of pair n - 1).
template <bool WithCdt>
__attribute__((target("avx2"))) void pair_forces_avx2(const HertzMindlin& law, const PairBatch& b, double* out,
                                                       std::size_t stride) noexcept {
  detail::pair_driver_avx2<WithCdt, false>(law, b, out, stride, nullptr, nullptr);
}

/// The AVX2 kernel adding its results straight into force and torque arrays (3 doubles per
/// particle), pair by pair in order: for pair q, F_i += F, F_j -= F, T_i -= c_i n x F_t,
/// T_j -= c_j n x F_t, then (with CDT) T_i -= T_r, T_j += T_r: the engine's scalar order, so the
/// sums are bitwise those of the scalar loop.
template <bool WithCdt>
__attribute__((target("avx2"))) void pair_forces_add_avx2(const HertzMindlin& law, const PairBatch& b, double* F,
                                                           double* T) noexcept {
  detail::pair_driver_avx2<WithCdt, true>(law, b, nullptr, 0, F, T);
}

#undef CFDDEM_AVX2_INLINE

#else
[[nodiscard]] inline bool avx2_available() noexcept { return false; }
#endif

}  // namespace cfddem::dem::contact

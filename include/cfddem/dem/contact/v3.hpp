// SPDX-License-Identifier: MIT
/// @file v3.hpp  A plain 3-vector of doubles for the contact kernels' hot path.
///
/// Why not Vec3 (Eigen) here: with the baseline x86-64 target (SSE2), Eigen packs 3-vectors into one
/// 2-wide and one scalar lane and spills the temporaries of a contact kernel through memory; the
/// scalar struct lets the compiler keep everything in registers (the pair loop ran 2.8x fewer
/// instructions per contact when rewritten this way, measured with callgrind on the case-B bed).
/// Outside the kernels the engine's data stays in Vec3Field; V3 converts from and to Vec3.
#pragma once

#include <cfddem/core/types.hpp>

#include <cmath>

/// Forces inlining of the small per-contact kernels (at -O2 GCC kept HertzMindlin::evaluate out of
/// line, which cost ~40 instructions per contact in call and struct passing).
#if defined(__GNUC__) || defined(__clang__)
#define CFDDEM_DEM_INLINE __attribute__((always_inline)) inline
#else
#define CFDDEM_DEM_INLINE inline
#endif

/// Prefetch for writing (a hint only; nothing where the compiler has no such builtin).
#if defined(__GNUC__) || defined(__clang__)
#define CFDDEM_PREFETCH_WRITE(p) __builtin_prefetch((p), 1)
#else
#define CFDDEM_PREFETCH_WRITE(p) ((void)(p))
#endif

/// Runtime-dispatched AVX clone of the hot particle loops (GCC on x86-64 Linux, through an ifunc:
/// the AVX version runs where the CPU has AVX, the baseline version elsewhere). The VEX three-operand
/// form saves the register copies of two-operand SSE2 (the pair loop runs ~17 % fewer instructions,
/// callgrind on the case-B bed). No FMA and no reassociation, so both versions give bitwise identical
/// results. Off for clang (clang 14 emits duplicate ifunc resolvers for inline functions used in two
/// translation units) and with -DCFDDEM_NO_TARGET_CLONES.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(CFDDEM_NO_TARGET_CLONES)
#define CFDDEM_DEM_HOT __attribute__((target_clones("avx", "default")))
#else
#define CFDDEM_DEM_HOT
#endif

namespace cfddem::dem {

struct V3 {
  double x = 0.0, y = 0.0, z = 0.0;

  V3() = default;
  constexpr V3(double a, double b, double c) noexcept : x(a), y(b), z(c) {}
  /// From three consecutive doubles (a column of a Vec3Field).
  [[nodiscard]] static V3 load(const double* p) noexcept { return {p[0], p[1], p[2]}; }
  explicit V3(const Vec3& v) noexcept : x(v[0]), y(v[1]), z(v[2]) {}
  [[nodiscard]] Vec3 eigen() const { return Vec3(x, y, z); }
  void add_to(double* p) const noexcept {
    p[0] += x;
    p[1] += y;
    p[2] += z;
  }
  void sub_from(double* p) const noexcept {
    p[0] -= x;
    p[1] -= y;
    p[2] -= z;
  }
  [[nodiscard]] bool is_zero() const noexcept { return x == 0.0 && y == 0.0 && z == 0.0; }

  friend V3 operator+(const V3& a, const V3& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend V3 operator-(const V3& a, const V3& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend V3 operator-(const V3& a) noexcept { return {-a.x, -a.y, -a.z}; }
  friend V3 operator*(double s, const V3& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
  friend V3 operator*(const V3& a, double s) noexcept { return {s * a.x, s * a.y, s * a.z}; }
  V3& operator+=(const V3& b) noexcept {
    x += b.x;
    y += b.y;
    z += b.z;
    return *this;
  }
  V3& operator-=(const V3& b) noexcept {
    x -= b.x;
    y -= b.y;
    z -= b.z;
    return *this;
  }
  V3& operator*=(double s) noexcept {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
};

[[nodiscard]] inline double dot(const V3& a, const V3& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
[[nodiscard]] inline double norm2(const V3& a) noexcept { return dot(a, a); }
[[nodiscard]] inline V3 cross(const V3& a, const V3& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace cfddem::dem

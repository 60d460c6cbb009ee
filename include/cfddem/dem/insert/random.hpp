// SPDX-License-Identifier: MIT
/// @file random.hpp  Seeded, platform-independent random numbers for insertion: std::mt19937_64 (its
/// output sequence is fixed by the standard) with our own conversion to double, so results do not
/// depend on a standard library's distributions.
#pragma once

#include <cfddem/core/types.hpp>

#include <cstdint>
#include <random>

namespace cfddem::dem {

/// A seed for a second, independent stream of the same user seed (positions and diameters drawn
/// with one seed would otherwise share their sequence): the splitmix64 finaliser of seed + stream
/// times the golden-ratio constant (Steele, Lea and Flood, OOPSLA 2014).
[[nodiscard]] constexpr std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t stream) noexcept {
  std::uint64_t z = seed + (stream + 1) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Uniform random numbers in [0, 1) and in boxes, identical on every platform for a given seed.
class Random {
 public:
  explicit Random(std::uint64_t seed) : gen_(seed) {}
  /// Uniform in [0, 1): the top 53 bits of one 64-bit draw times 2^-53.
  double uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform in the box [lo, hi) (x, then y, then z drawn).
  Vec3 uniform(const Vec3& lo, const Vec3& hi) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = uniform(lo[k], hi[k]);
    return p;
  }
  /// Raw 64-bit draw.
  std::uint64_t bits() { return gen_(); }

 private:
  std::mt19937_64 gen_;
};

}  // namespace cfddem::dem

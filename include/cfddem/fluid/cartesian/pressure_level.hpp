// SPDX-License-Identifier: MIT
/// @file pressure_level.hpp  The pressure level of closed regions: fluid regions that no pressure
/// boundary (outlet) touches, such as a box whose six faces are walls.
///
/// Walls and inlets give the pressure equation Neumann conditions, so in a region bounded only by
/// them the pressure matrix A is singular: A 1_R = 0 for the indicator 1_R of the region, and the
/// pressure is fixed only up to a constant. A x = b then has a solution only if b is orthogonal to
/// that null space (sum_R b = 0: the fluid volume entering the region equals the volume leaving it,
/// the discrete form of the Gauss compatibility condition of the pure Neumann problem), and
/// conjugate gradients with a symmetric positive definite preconditioner converge on such a
/// consistent singular system (Kaasschieter 1988, J. Comput. Appl. Math. 24, 265-275). The standard
/// treatment of the singular Neumann problem (Bochev and Lehoucq 2005, SIAM Review 47, 50-66:
/// project the data onto the range, then pick the solution by a side condition) is used:
///  - project(): b -= mean_R(b) in each closed region, the orthogonal projection onto range(A)
///    (A is symmetric and the cells are cubes of one size, so the unweighted mean). In exact
///    arithmetic a closed region's sum is zero already (walls carry no flux, and sum_R d eps/dt = 0
///    when the particle volume is conserved); what is removed is round-off plus any volume the
///    void-fraction model failed to conserve, reported by last_defect();
///  - fix(): x -= mean_R(x) after the solve, so the kinematic pressure of each closed region has
///    volume mean zero (a documented level: docs/fluid.md). Only differences of p act on the fluid
///    and the particles, so the level changes no velocity and no force.
/// Why not a reference cell (OpenFOAM's pRefCell, a Dirichlet value in one cell): it makes A
/// definite but degrades its conditioning (the pinned cell's row is the only one that "sees" the
/// level), and a compatibility defect then becomes a point source of volume at that cell instead of
/// a uniform round-off-sized one. The projection keeps the matrix, its preconditioners and their
/// iteration counts as they are for open domains.
/// Regions with an outlet are untouched (their matrix is definite): project() and fix() do nothing
/// there, so open-domain results are bit for bit those without this header.
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/fluid/cartesian/pressure_solver.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace cfddem::fluid {

class PressureLevel {
 public:
  /// Finds the connected regions of the unknowns of @p a (linked by its upper neighbours) and marks
  /// as closed every region none of whose unknowns has fixed[q] != 0 (a cell with an outlet face).
  void setup(const SevenPointMatrix& a, const std::vector<std::uint8_t>& fixed) {
    const Index n = a.size();
    std::vector<std::int32_t> root(static_cast<std::size_t>(n));
    std::iota(root.begin(), root.end(), 0);
    auto find = [&](std::int32_t q) {
      while (root[static_cast<std::size_t>(q)] != q) q = root[static_cast<std::size_t>(q)] = root[static_cast<std::size_t>(root[static_cast<std::size_t>(q)])];
      return q;
    };
    for (Index q = 0; q < n; ++q)
      for (std::size_t ax = 0; ax < 3; ++ax) {
        const auto u = a.upper[3 * static_cast<std::size_t>(q) + ax];
        if (u < 0) continue;
        const auto r1 = find(static_cast<std::int32_t>(q)), r2 = find(u);
        if (r1 != r2) root[static_cast<std::size_t>(std::max(r1, r2))] = std::min(r1, r2);
      }
    std::vector<std::uint8_t> open(static_cast<std::size_t>(n), 0);
    for (Index q = 0; q < n; ++q)
      if (fixed[static_cast<std::size_t>(q)]) open[static_cast<std::size_t>(find(static_cast<std::int32_t>(q)))] = 1;
    region_.assign(static_cast<std::size_t>(n), -1);
    std::vector<std::int32_t> id(static_cast<std::size_t>(n), -1);
    regions_ = 0;
    for (Index q = 0; q < n; ++q) {
      const auto r = static_cast<std::size_t>(find(static_cast<std::int32_t>(q)));
      if (open[r]) continue;
      if (id[r] < 0) id[r] = regions_++;
      region_[static_cast<std::size_t>(q)] = id[r];
    }
    count_.assign(static_cast<std::size_t>(regions_), 0.0);
    for (const auto r : region_)
      if (r >= 0) count_[static_cast<std::size_t>(r)] += 1.0;
    sum_.assign(static_cast<std::size_t>(regions_), 0.0);
    abs_.assign(static_cast<std::size_t>(regions_), 0.0);
  }

  /// Number of closed regions (0: every region has an outlet and nothing is done).
  [[nodiscard]] int closed_regions() const noexcept { return regions_; }
  /// Closed region of unknown q, -1 when its region has an outlet.
  [[nodiscard]] std::int32_t region_of(Index q) const noexcept { return region_[static_cast<std::size_t>(q)]; }

  /// Removes the mean of @p b in every closed region (no allocation).
  void project(double* b) {
    if (regions_ == 0) return;
    region_sums(b, true);
    defect_ = 0.0;
    for (std::size_t r = 0; r < sum_.size(); ++r) {
      defect_ = std::max(defect_, abs_[r] > 0.0 ? std::abs(sum_[r]) / abs_[r] : 0.0);
      sum_[r] /= count_[r];
    }
    subtract(b);
  }
  /// Sets the mean of @p x in every closed region to zero (no allocation).
  void fix(double* x) {
    if (regions_ == 0) return;
    region_sums(x, false);
    for (std::size_t r = 0; r < sum_.size(); ++r) sum_[r] /= count_[r];
    subtract(x);
  }
  /// |sum_R b| / sum_R |b| of the last project(), the largest over the closed regions: the relative
  /// compatibility defect removed (round-off, about 1e-16 to 1e-13, when the fluid volume of the
  /// region is conserved; 0 without closed regions).
  [[nodiscard]] double last_defect() const noexcept { return defect_; }

 private:
  void region_sums(const double* v, bool with_abs) {
    std::fill(sum_.begin(), sum_.end(), 0.0);
    if (with_abs) std::fill(abs_.begin(), abs_.end(), 0.0);
    for (std::size_t q = 0; q < region_.size(); ++q) {
      const auto r = region_[q];
      if (r < 0) continue;
      sum_[static_cast<std::size_t>(r)] += v[q];
      if (with_abs) abs_[static_cast<std::size_t>(r)] += std::abs(v[q]);
    }
  }
  void subtract(double* v) const {
    for (std::size_t q = 0; q < region_.size(); ++q)
      if (region_[q] >= 0) v[q] -= sum_[static_cast<std::size_t>(region_[q])];
  }

  std::vector<std::int32_t> region_;
  std::vector<double> count_, sum_, abs_;
  std::int32_t regions_ = 0;
  double defect_ = 0.0;
};

}  // namespace cfddem::fluid

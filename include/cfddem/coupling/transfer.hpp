// SPDX-License-Identifier: MIT
/// @file transfer.hpp  Transfers between the fluid grid and the particles: consistent
/// (interpolating) fluid -> particle, conservative (sum-preserving) particle -> cell, both through the
/// void-fraction model's stencils, plus the grid description the particle-side models work on.
///
/// preCICE's vocabulary: a consistent transfer reproduces a constant field exactly (weights sum to
/// 1 per particle); a conservative one preserves totals (each particle's value is shared among its
/// cells with weights summing to 1). Using the same weights both ways is what makes the implicit
/// momentum coupling conserve momentum to round-off (coupling/momentum.hpp).
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/fluid/grid.hpp>
#include <cfddem/models/void_fraction/cell_weights.hpp>
#include <cfddem/models/void_fraction/structured_cells.hpp>

#include <span>

namespace cfddem::coupling {

/// The particle-side grid view of a fluid solver's cells (no copy: the fluid owns the arrays).
/// Precondition: @p v stays alive (it views the solver's storage) while the result is used.
[[nodiscard]] inline void_fraction::StructuredCells structured_cells(const fluid::CellGridView& v) noexcept {
  void_fraction::StructuredCells g;
  g.origin = v.origin;
  g.h = Vec3::Constant(v.cell_size);
  g.n = v.counts;
  g.fluid = v.fluid.empty() ? nullptr : v.fluid.data();
  g.volume = v.volume.empty() ? nullptr : v.volume.data();
  return g;
}

/// Consistent transfer of a cell vector field to every particle: out.col(p) = sum_c w_pc f.col(c).
/// Uncoupled particles (no stencil) get 0. @p out is resized to (3, n) (no allocation at a fixed n).
inline void interpolate_to_particles(const void_fraction::CellWeights& w, const Vec3Field& f, Vec3Field& out) {
  const Index n = w.size();
  if (out.cols() != n) out.resize(3, n);
#pragma omp parallel for schedule(static)
  for (Index p = 0; p < n; ++p) out.col(p) = w.interpolate(p, f);
}

/// Consistent transfer of a cell scalar field (e.g. eps_f); uncoupled particles get @p outside.
inline void interpolate_to_particles(const void_fraction::CellWeights& w, const ScalarField& f, ScalarField& out,
                                     double outside = 1.0) {
  const Index n = w.size();
  if (out.size() != n) out.resize(n);
#pragma omp parallel for schedule(static)
  for (Index p = 0; p < n; ++p) out[p] = w.coupled(p) ? w.interpolate(p, f) : outside;
}

/// Conservative transfer of per-particle vectors to cells: per_cell.col(c) = sum_p w_pc q.col(p), so
/// sum_c per_cell = sum over coupled particles of q to round-off.
inline void spread_to_cells(const void_fraction::CellWeights& w, const Vec3Field& q, Vec3Field& per_cell) {
  w.spread(q, per_cell);
}
/// Conservative transfer of per-particle scalars to cells.
inline void spread_to_cells(const void_fraction::CellWeights& w, const ScalarField& q, ScalarField& per_cell) {
  w.spread(q, per_cell);
}

/// Samples a solver's interpolated velocity at every fluid cell centre (the cell values the stencil
/// interpolation combines; blocked cells get 0). @p u is resized to (3, cells).
template <class Fluid>
void sample_cell_velocity(const Fluid& fluid, const void_fraction::StructuredCells& g, Vec3Field& u) {
  const Index nc = g.size();
  if (u.cols() != nc) u.resize(3, nc);
#pragma omp parallel for schedule(static)
  for (Index c = 0; c < nc; ++c) {
    if (!g.is_fluid(c)) {
      u.col(c).setZero();
      continue;
    }
    const Index i = c % g.n[0], j = (c / g.n[0]) % g.n[1], k = c / (g.n[0] * g.n[1]);
    u.col(c) = fluid.velocity_at(g.centre(i, j, k));
  }
}

/// Copies an Eigen scalar field into a solver's span (sizes must match).
inline void copy_to(const ScalarField& from, std::span<double> to) {
  require(static_cast<Index>(to.size()) == from.size(), "coupling::copy_to", "cell field sizes differ");
  for (Index c = 0; c < from.size(); ++c) to[static_cast<std::size_t>(c)] = from[c];
}

}  // namespace cfddem::coupling

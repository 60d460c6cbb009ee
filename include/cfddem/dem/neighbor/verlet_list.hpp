// SPDX-License-Identifier: MIT
/// @file verlet_list.hpp  Verlet half neighbour list with a skin, in CSR layout, built from a cell list.
///
/// Usage from an engine (one list per particle set):
///
///     VerletList list(VerletList::Params{.skin = 7e-4});
///     PairHistory<Vec3> xi;                                  // one slot per listed pair
///     if (list.needs_rebuild(x)) { list.build(x, radius, id); xi.update(list); }
///     for (Index i = 0; i < n; ++i)                          // parallel over i, static schedule
///       for (Index k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
///         const Index j = list.neighbors()[k];               // j > i: each pair once
///         Vec3& h = xi[k];                                   // that pair's history slot
///       }
///
/// A pair (i, j) is listed when |x_i - x_j| < r_i + r_j + skin at build time. The list stays complete
/// for touching pairs while no particle has moved more than skin / 2 since the build, which is what
/// needs_rebuild() checks. After adding, removing or reordering particles call invalidate() (or
/// just build()); pair histories survive because they are carried by the pair of ids.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/neighbor/cell_list.hpp>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <span>
#include <string>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace cfddem::dem {

/// Key of a contact in a history store: (smaller id, larger id) for a particle pair, (particle id,
/// wall index) for a wall contact. Ordered lexicographically.
struct ContactKey {
  std::int64_t a = 0;
  std::int64_t b = 0;
  friend bool operator==(const ContactKey&, const ContactKey&) = default;
  friend bool operator<(const ContactKey& l, const ContactKey& r) noexcept {
    return l.a < r.a || (l.a == r.a && l.b < r.b);
  }
};

namespace detail {
/// Fills @p slots with 0..keys.size()-1 ordered by key. LSD radix sort on the packed 64-bit key
/// (a << 32 | b) when every id fits in 32 bits (the usual case: O(P), a few passes, no comparator),
/// std::sort otherwise. Runs at rebuild time only. @p scratch is reused between calls.
struct SortScratch {
  std::vector<std::pair<std::uint64_t, Index>> items;
  std::vector<std::size_t> count;
};
inline void sort_slots_by_key(const std::vector<ContactKey>& keys, std::vector<Index>& slots, SortScratch& scratch) {
  const std::size_t np = keys.size();
  slots.resize(np);
  bool packable = true;
  for (const ContactKey& k : keys)
    packable = packable && k.a >= 0 && k.b >= 0 && k.a < (std::int64_t{1} << 32) && k.b < (std::int64_t{1} << 32);
  if (!packable) {
    std::iota(slots.begin(), slots.end(), Index{0});
    std::sort(slots.begin(), slots.end(), [&keys](Index l, Index r) {
      return keys[static_cast<std::size_t>(l)] < keys[static_cast<std::size_t>(r)];
    });
    return;
  }
  scratch.items.resize(2 * np);
  auto* a = scratch.items.data();
  auto* b = scratch.items.data() + np;
  std::uint64_t all_or = 0, all_and = ~std::uint64_t{0};
  for (std::size_t k = 0; k < np; ++k) {
    const std::uint64_t key = (static_cast<std::uint64_t>(keys[k].a) << 32) | static_cast<std::uint64_t>(keys[k].b);
    a[k] = {key, static_cast<Index>(k)};
    all_or |= key;
    all_and &= key;
  }
  std::vector<std::size_t>& count = scratch.count;
  count.resize(65537);
  for (int shift = 0; shift < 64; shift += 16) {
    if ((((all_or ^ all_and) >> shift) & 0xffffu) == 0) continue;  // this digit is the same everywhere
    std::fill(count.begin(), count.end(), 0);
    for (std::size_t k = 0; k < np; ++k) ++count[((a[k].first >> shift) & 0xffffu) + 1];
    for (std::size_t d = 0; d < 65536; ++d) count[d + 1] += count[d];
    for (std::size_t k = 0; k < np; ++k) b[count[(a[k].first >> shift) & 0xffffu]++] = a[k];  // stable
    std::swap(a, b);
  }
  for (std::size_t k = 0; k < np; ++k) slots[k] = a[k].second;
}
}  // namespace detail

class VerletList {
 public:
  struct Params {
    double skin = 0.0;  ///< Verlet skin [m], >= 0 (0 rebuilds whenever anything moves)
    void validate() const { require_non_negative("VerletList::Params", "skin", skin, "m", "use a skin of about 0.1 to 1 particle radius"); }
  };

  VerletList() : VerletList(Params{}) {}
  explicit VerletList(const Params& p) : p_(p) { p_.validate(); }

  [[nodiscard]] double skin() const noexcept { return p_.skin; }

  /// True when the list was never built, was invalidated, the particle count changed, or some
  /// particle moved more than skin / 2 since the last build. O(N), parallel, no allocation.
  [[nodiscard]] bool needs_rebuild(const Vec3Field& x) const {
    if (!valid_ || x.cols() != x0_.cols()) return true;
    return max_displacement_sq(x) > 0.25 * p_.skin * p_.skin;
  }
  /// Square of the largest displacement since the last build [m^2] (0 before the first build).
  [[nodiscard]] double max_displacement_sq(const Vec3Field& x) const {
    const Index n = std::min<Index>(x.cols(), x0_.cols());
    double m = 0.0;
#ifdef _OPENMP
#pragma omp parallel for schedule(static) reduction(max : m) if (n > 200000)
#endif
    for (Index i = 0; i < n; ++i) m = std::max(m, (x.col(i) - x0_.col(i)).squaredNorm());
    return m;
  }
  /// Forces the next needs_rebuild() to return true (after add / remove / reorder).
  void invalidate() noexcept { valid_ = false; }

  /// Builds the half list (each pair once, listed under the smaller index, neighbours of a row in
  /// increasing index). Deterministic for any thread count. @p id are the particles' stable ids
  /// (for the history keys). Throws InvalidArgument on mismatched sizes or a non-positive radius.
  void build(const Vec3Field& x, const ScalarField& radius, std::span<const std::int64_t> id) {
    const Index n = x.cols();
    require(radius.size() == n && static_cast<Index>(id.size()) == n, "VerletList::build",
            "x, radius and id must have the same length (" + std::to_string(n) + ", " +
                std::to_string(radius.size()) + ", " + std::to_string(id.size()) + ")");
    double r_max = 0.0;
    for (Index i = 0; i < n; ++i) {
      if (!(radius[i] > 0.0))
        throw InvalidArgument("VerletList::build: radius[" + std::to_string(i) + "] = " +
                              cfddem::detail::format_value(radius[i]) + " m out of range (0, inf)");
      r_max = std::max(r_max, radius[i]);
    }
    const double cell = std::max(2.0 * r_max + p_.skin, 1e-300);
    cells_.build(x, CellGrid::covering(x, cell));
    const CellGrid& g = cells_.grid();
    const auto& start = cells_.start();
    const auto& order = cells_.order();

    int nthreads = 1;
#ifdef _OPENMP
    nthreads = n > 2048 ? omp_get_max_threads() : 1;
#endif
    if (static_cast<int>(local_.size()) < nthreads) local_.resize(static_cast<std::size_t>(nthreads));
    offsets_.resize(static_cast<std::size_t>(n) + 1);
    offsets_[0] = 0;
    const double skin = p_.skin;

    // Each thread lists a contiguous block of rows into its own buffer; blocks are concatenated in
    // thread order, so the result equals the serial one.
#ifdef _OPENMP
#pragma omp parallel num_threads(nthreads)
#endif
    {
      int t = 0;
#ifdef _OPENMP
      t = omp_get_thread_num();
#endif
      const Index i0 = n * t / nthreads, i1 = n * (t + 1) / nthreads;
      std::vector<Index>& buf = local_[static_cast<std::size_t>(t)];
      buf.clear();
      for (Index i = i0; i < i1; ++i) {
        const Vec3 xi = x.col(i);
        const double ri = radius[i];
        const Index cx = g.coord(xi, 0), cy = g.coord(xi, 1), cz = g.coord(xi, 2);
        const std::size_t row_begin = buf.size();
        for (Index dz = -1; dz <= 1; ++dz) {
          const Index z = cz + dz;
          if (z < 0 || z >= g.dims[2]) continue;
          for (Index dy = -1; dy <= 1; ++dy) {
            const Index y = cy + dy;
            if (y < 0 || y >= g.dims[1]) continue;
            for (Index dx = -1; dx <= 1; ++dx) {
              const Index xx = cx + dx;
              if (xx < 0 || xx >= g.dims[0]) continue;
              const Index c = g.linear(xx, y, z);
              for (Index s = start[static_cast<std::size_t>(c)]; s < start[static_cast<std::size_t>(c) + 1]; ++s) {
                const Index j = order[static_cast<std::size_t>(s)];
                if (j <= i) continue;
                const double cut = ri + radius[j] + skin;
                if ((x.col(j) - xi).squaredNorm() < cut * cut) buf.push_back(j);
              }
            }
          }
        }
        std::sort(buf.begin() + static_cast<std::ptrdiff_t>(row_begin), buf.end());
        offsets_[static_cast<std::size_t>(i) + 1] = static_cast<Index>(buf.size() - row_begin);
      }
    }
    for (Index i = 0; i < n; ++i) offsets_[static_cast<std::size_t>(i) + 1] += offsets_[static_cast<std::size_t>(i)];
    const auto np = static_cast<std::size_t>(offsets_[static_cast<std::size_t>(n)]);
    neighbors_.resize(np);
    {
      std::size_t pos = 0;
      for (int t = 0; t < nthreads; ++t) {
        const auto& b = local_[static_cast<std::size_t>(t)];
        std::copy(b.begin(), b.end(), neighbors_.begin() + static_cast<std::ptrdiff_t>(pos));
        pos += b.size();
      }
    }
    // History keys, and the slots sorted by key (for the merge in ContactHistory::update).
    keys_.resize(np);
    for (Index i = 0; i < n; ++i)
      for (Index k = offsets_[static_cast<std::size_t>(i)]; k < offsets_[static_cast<std::size_t>(i) + 1]; ++k) {
        const std::int64_t a = id[static_cast<std::size_t>(i)];
        const std::int64_t b = id[static_cast<std::size_t>(neighbors_[static_cast<std::size_t>(k)])];
        keys_[static_cast<std::size_t>(k)] = a < b ? ContactKey{a, b} : ContactKey{b, a};
      }
    detail::sort_slots_by_key(keys_, sorted_slots_, sort_scratch_);
    x0_ = x;
    valid_ = true;
    ++build_count_;
  }

  /// CSR row offsets, size size() + 1: the neighbours of i are neighbors()[offsets()[i] .. offsets()[i+1]).
  [[nodiscard]] const std::vector<Index>& offsets() const noexcept { return offsets_; }
  /// Neighbour indices (all > their row's index); position k is the pair's history slot.
  [[nodiscard]] const std::vector<Index>& neighbors() const noexcept { return neighbors_; }
  /// Number of listed pairs.
  [[nodiscard]] Index num_pairs() const noexcept { return static_cast<Index>(neighbors_.size()); }
  /// Number of particles at the last build.
  [[nodiscard]] Index size() const noexcept { return offsets_.empty() ? 0 : static_cast<Index>(offsets_.size()) - 1; }
  /// History key of slot k: (smaller id, larger id).
  [[nodiscard]] const std::vector<ContactKey>& keys() const noexcept { return keys_; }
  /// Slots in increasing key order.
  [[nodiscard]] const std::vector<Index>& sorted_slots() const noexcept { return sorted_slots_; }
  /// Number of builds so far (a history store uses it to check it is up to date).
  [[nodiscard]] std::uint64_t build_count() const noexcept { return build_count_; }
  /// The cell list of the last build (cell size = largest diameter + skin).
  [[nodiscard]] const CellList& cells() const noexcept { return cells_; }

 private:
  Params p_;
  bool valid_ = false;
  std::uint64_t build_count_ = 0;
  Vec3Field x0_;
  CellList cells_;
  std::vector<Index> offsets_, neighbors_, sorted_slots_;
  std::vector<ContactKey> keys_;
  std::vector<std::vector<Index>> local_;
  detail::SortScratch sort_scratch_;
};

}  // namespace cfddem::dem

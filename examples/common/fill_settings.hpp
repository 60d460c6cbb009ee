// SPDX-License-Identifier: MIT
// The fill settings both coupled examples read from their configuration (entries `particles`,
// `seed`, `fill_rounds`, `fill_settle_time`): random insertion into a region, then settling rounds
// (dem::fill_bed).
#pragma once

#include "configuration.hpp"

#include <cfddem/dem/insert/bed_fill.hpp>
#include <cfddem/dem/insert/size_distribution.hpp>
#include <cfddem/geometry/box.hpp>

#include <algorithm>
#include <cstdint>

namespace cfddem::examples {

/// Insertion of `particles` beads of @p radius [m] into @p region with `seed`, a clearance of 2 % of
/// the radius between beads, up to 400 attempts per bead (beads that find no room are left out, not
/// an error: the fill reports the count), then `fill_rounds` rounds of up to `fill_settle_time` [s].
inline dem::FillParams fill_params(const Configuration& c, const geometry::Box& region, double radius) {
  dem::FillParams fp;
  fp.insert.region = region;
  fp.insert.count = static_cast<Index>(c.integer_value("particles"));
  fp.insert.radius = radius;
  fp.insert.seed = static_cast<std::uint64_t>(c.integer_value("seed"));
  fp.insert.clearance = 0.02 * radius;
  fp.insert.max_attempts = 400 * fp.insert.count + 100000;
  fp.insert.require_all = false;
  fp.rounds = c.int_value("fill_rounds");
  fp.settle.max_time = c.num("fill_settle_time");
  fp.settle.min_time = std::min(fp.settle.min_time, fp.settle.max_time);
  return fp;
}

/// The same with diameters drawn from @p diameters (one per bead in insertion order, from a stream
/// of `seed` independent of the positions'); the clearance is 2 % of the mean radius.
inline dem::FillParams fill_params(const Configuration& c, const geometry::Box& region,
                                   const dem::SizeDistribution& diameters) {
  const double r_mean = 0.5 * dem::mean_of(diameters);
  dem::FillParams fp = fill_params(c, region, r_mean);
  fp.insert.radii = dem::sample_radii(diameters, fp.insert.count, dem::derived_seed(fp.insert.seed, 1));
  return fp;
}

}  // namespace cfddem::examples

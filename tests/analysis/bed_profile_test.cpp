// SPDX-License-Identifier: MIT
// Bed measures on hand-made particle sets whose answers are worked out here.
//
// The shaped bed follows the top position line of an eroded duct-cavity bed (Dh units, z from the
// upstream cavity edge, heights from the channel floor): -0.25 upstream of the block (z < 1.5),
// -0.37 under it (1.5 <= z < 2.5), then a straight rise of slope 1.06 through (2.55, -0.26) and
// (3.05, 0.27), a flatter rise to the crest (3.35, 0.29) and a fall to 0.10 at the cavity end.
// With 40 bins of 0.1 Dh (centres 0.05, 0.15, ...) the flank search from the block face z = 2.5
// finds the trough at the bin centred on 2.55 (-0.26) and the crest at 3.35 (0.29): rise 0.55, band
// [-0.26 + 0.055, -0.26 + 0.495] = [-0.205, 0.235], which holds the bins at 2.65, 2.75, 2.85, 2.95
// (heights -0.154, -0.048, 0.058, 0.164, all on the straight part; 3.05 at 0.27 lies above the
// band). The fit is exact on a straight line: slope 1.06, angle atan(1.06) = 46.66834 degrees. A
// fit from the crest to the cavity end (the other flank) would give a negative slope instead.
#include <cfddem/analysis/bed_profile.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace cfddem;
using namespace cfddem::analysis;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double dh = 0.02, rad = 0.7e-3;

double profile(double z) {  // top position line [Dh] at z [Dh]
  if (z < 1.5) return -0.25;
  if (z < 2.5) return -0.37;
  if (z <= 3.05) return -0.26 + 1.06 * (z - 2.55);
  if (z <= 3.35) return 0.27 + (0.29 - 0.27) * (z - 3.05) / 0.3;
  return 0.29 + (0.10 - 0.29) * (z - 3.35) / 0.65;
}

struct Set {
  std::vector<Vec3> x;
  std::vector<double> r;
  void add(double xx, double top, double z, double rr = rad) {  // top and z in metres
    x.emplace_back(xx, top - rr, z);
    r.push_back(rr);
  }
  [[nodiscard]] Vec3Field positions() const {
    Vec3Field p(3, static_cast<Index>(x.size()));
    for (std::size_t i = 0; i < x.size(); ++i) p.col(static_cast<Index>(i)) = x[i];
    return p;
  }
  [[nodiscard]] ScalarField radii() const {
    ScalarField s(static_cast<Index>(r.size()));
    for (std::size_t i = 0; i < r.size(); ++i) s[static_cast<Index>(i)] = r[i];
    return s;
  }
};

TopLineParams central_band() {
  TopLineParams p;
  p.band_half_width = 0.1 * dh;
  p.start = 0.0;
  p.end = 4.0 * dh;
  p.bins = 40;
  return p;
}

/// The shaped bed: in each bin a column of beads in the band whose highest top follows profile(),
/// beads below it, and lower beads outside the band (all centres inside the cavity); one bead outside the band is the highest of
/// all (top 0.31 Dh at z = 3.35 Dh); one bead sits downstream of the cavity (z = 5 Dh, top 0.5 Dh).
Set shaped_bed() {
  Set s;
  for (int b = 0; b < 40; ++b) {
    const double zc = (b + 0.5) * 0.1;  // [Dh]
    const double top = profile(zc) * dh;
    s.add(0.03 * dh, top, zc * dh);
    for (int k = 1; k < 4; ++k) s.add(-0.05 * dh, top - 0.8 * k * rad, (zc + 0.02) * dh);  // overlapping: geometry only
    s.add(0.3 * dh, top - 0.05 * dh, zc * dh);   // outside the band, lower
    s.add(-0.45 * dh, top - 2.0 * rad, zc * dh);
  }
  s.add(0.3 * dh, 0.31 * dh, 3.35 * dh);  // outside the band: the highest bead in the cavity region
  s.add(0.0, 0.5 * dh, 5.0 * dh);         // downstream of the cavity
  return s;
}
}  // namespace

TEST_CASE("top position line: highest top per bin in the band, NaN where empty", "[analysis][bed]") {
  Set s;
  s.add(0.0, 0.004, 0.001);      // bin 0, top 4 mm
  s.add(0.001, 0.006, 0.0015);   // bin 0, top 6 mm (the highest)
  s.add(0.005, 0.010, 0.0012);   // outside the band (|x| > 2 mm): ignored
  s.add(0.0, 0.002, 0.021);      // bin 10 (z in [0.020, 0.022))
  s.add(0.0, 0.009, 0.090);      // beyond the end: ignored
  TopLineParams p = central_band();
  p.band_half_width = 0.002;
  const TopLine t = top_position_line(s.positions(), s.radii(), p);
  REQUIRE(t.top.size() == 40);
  CHECK_THAT(t.centre[0], WithinAbs(0.001, 1e-15));
  CHECK_THAT(t.top[0], WithinAbs(0.006, 1e-15));
  CHECK(t.count[0] == 2);
  CHECK_THAT(t.top[10], WithinAbs(0.002, 1e-15));
  CHECK(std::isnan(t.top[1]));
  CHECK(t.count[1] == 0);
}

TEST_CASE("the shaped bed: top line, flank incline, highest bead, counts", "[analysis][bed]") {
  const Set s = shaped_bed();
  const Vec3Field x = s.positions();
  const ScalarField r = s.radii();
  const TopLine t = top_position_line(x, r, central_band());
  for (std::size_t b = 0; b < 40; ++b) CHECK_THAT(t.top[b] / dh, WithinAbs(profile((b + 0.5) * 0.1), 1e-12));

  const Flank f = rising_flank(t, FlankParams{2.5 * dh});
  REQUIRE(f.found);
  CHECK_THAT(f.trough_along / dh, WithinAbs(2.55, 1e-12));
  CHECK_THAT(f.trough_top / dh, WithinAbs(-0.26, 1e-12));
  CHECK_THAT(f.crest_along / dh, WithinAbs(3.35, 1e-12));
  CHECK_THAT(f.crest_top / dh, WithinAbs(0.29, 1e-12));
  CHECK(f.bins_fitted == 4);
  CHECK_THAT(f.slope, WithinRel(1.06, 1e-9));
  CHECK_THAT(f.angle_deg, WithinAbs(46.66834, 1e-5));

  // Highest bead of the cavity region (z 0..4 Dh, whole width and height): the one outside the band.
  const geometry::Box cavity_region{Vec3(-0.5 * dh, -0.5 * dh, 0.0), Vec3(0.5 * dh, dh, 4.0 * dh)};
  const HighestParticle h = highest_particle(x, r, cavity_region);
  CHECK_THAT(h.top / dh, WithinAbs(0.31, 1e-12));
  CHECK_THAT(h.along / dh, WithinAbs(3.35, 1e-12));
  // 40 bins x 6 beads + the highest; the downstream bead is outside.
  CHECK(count_in_box(x, cavity_region) == 241);
  CHECK(x.cols() == 242);
}

TEST_CASE("rising flank: none on a falling line, gaps skipped, bad bands refused", "[analysis][bed]") {
  TopLine t;
  for (int b = 0; b < 10; ++b) {
    t.centre.push_back(0.01 * b);
    t.top.push_back(0.05 - 0.001 * b);  // falls downstream: the crest is the first bin
    t.count.push_back(1);
  }
  CHECK_FALSE(rising_flank(t).found);
  // A rise 0 .. 0.09 with slope 1 and one empty bin in it: the fit skips the gap.
  for (int b = 0; b < 10; ++b) t.top[static_cast<std::size_t>(b)] = 0.01 * b;
  t.top[4] = std::nan("");
  const Flank f = rising_flank(t);
  REQUIRE(f.found);
  CHECK_THAT(f.slope, WithinRel(1.0, 1e-12));
  CHECK_THAT(f.angle_deg, WithinAbs(45.0, 1e-10));
  CHECK_THROWS_AS(rising_flank(t, FlankParams{0.0, 0.5, 0.4}), InvalidArgument);
}

TEST_CASE("simple cubic count of the duct cavity: 0.5 x 4 x 1 Dh with d = 0.07 Dh", "[analysis][bed]") {
  // (0.5 / 0.07) (4 / 0.07) (1 / 0.07) = 2 / 0.07^3 = 5830.904
  CHECK_THAT(simple_cubic_count(0.5 * dh, 4 * dh, dh, 0.07 * dh), WithinRel(5830.9038, 1e-7));
  CHECK_THROWS_AS(simple_cubic_count(0.0, 1, 1, 1), InvalidArgument);
}

TEST_CASE("top position line refuses bad input", "[analysis][bed]") {
  Set s;
  s.add(0.0, 0.001, 0.001);
  Vec3Field x = s.positions();
  ScalarField r = s.radii();
  TopLineParams p = central_band();
  p.bins = 0;
  CHECK_THROWS_AS(top_position_line(x, r, p), InvalidArgument);
  x(1, 0) = std::nan("");
  CHECK_THROWS_AS(top_position_line(x, r, central_band()), InvalidArgument);
  CHECK_THROWS_AS(top_position_line(s.positions(), ScalarField(2), central_band()), InvalidArgument);
}

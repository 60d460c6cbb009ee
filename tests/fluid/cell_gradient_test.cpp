// SPDX-License-Identifier: MIT
// OpenFOAM's cellLimited gradient limiter (fluid/cartesian/cell_gradient.hpp; docs/fluid.md,
// "Cell-limited gradients"): factor = min over the six faces of min(1, dmax / d) (d > 0) or
// min(1, dmin / d) (d < 0), d = g . (x_f - x_P) = +-(h/2) g_axis, dmax = max - phi_P and
// dmin = min - phi_P over the cell and its six side values, both widened by (1/k - 1)(dmax - dmin).
// Every expected value below is worked out by hand in the comment next to it; the inputs are
// binary fractions, so most of them are exact in floating point.
#include <cfddem/fluid/cartesian/cell_gradient.hpp>
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

using namespace cfddem;
using fluid::GradientLimiter;
using fluid::SideKind;

namespace {
/// The extrapolated face values phi_P + g . (x_f - x_P) of the six faces (side order -x, +x, ...).
std::array<double, 6> face_values(double phi_p, const Vec3& g, double h) {
  std::array<double, 6> f{};
  for (int s = 0; s < 6; ++s) f[static_cast<std::size_t>(s)] = phi_p + (s & 1 ? 0.5 : -0.5) * h * g[s / 2];
  return f;
}
}  // namespace

TEST_CASE("cellLimited: a linear field keeps its exact gradient (factor 1)", "[fluid][gradient]") {
  // phi = 2 + x + y/2 + z/4 on cells of h = 1 around the centre phi_P = 2: side values 1, 3 (x),
  // 1.5, 2.5 (y), 1.75, 2.25 (z); g = (1, 0.5, 0.25). dmax = 3 - 2 = 1, dmin = 1 - 2 = -1; the face
  // changes are +-0.5, +-0.25, +-0.125, so every ratio (1 / 0.5 = 2, ...) exceeds 1: factor 1.
  const std::array<double, 6> nb{1.0, 3.0, 1.5, 2.5, 1.75, 2.25};
  CHECK(fluid::cell_limited_factor(2.0, nb, Vec3(1.0, 0.5, 0.25), 1.0, 1.0) == 1.0);

  // The same field through CellGradients on a row of three cells along x (cell 1 in the middle,
  // the other sides taken as interior neighbours holding the linear field's values): the Gauss
  // gradient of the middle cell is exact and is not limited.
  // field indices: 0, 1, 2 = the row (phi 1, 2, 3); 3..6 = cell 1's y and z neighbours
  const std::vector<double> phi{1.0, 2.0, 3.0, 1.5, 2.5, 1.75, 2.25};
  std::vector<SideKind> kinds(18, SideKind::zero_gradient);
  std::vector<std::int32_t> nbi{0, 0, 0, 0, 0, 0, 0, 2, 3, 4, 5, 6, 2, 2, 2, 2, 2, 2};
  for (int s = 0; s < 6; ++s) kinds[static_cast<std::size_t>(6 + s)] = SideKind::interior;
  kinds[1] = SideKind::interior;  // cell 0's +x side: cell 1
  nbi[1] = 1;
  kinds[12] = SideKind::interior;  // cell 2's -x side: cell 1
  nbi[12] = 1;
  fluid::CellGradients grads;
  grads.setup(kinds, nbi, 1.0, GradientLimiter::cell_limited, 1.0);
  std::vector<double> g(9, 0.0);
  grads.gauss(phi.data(), 1, g.data());
  // Gauss: ((2 + 3)/2 - (1 + 2)/2) / 1 = 1, ((2 + 2.5)/2 - (1.5 + 2)/2) = 0.5, (2.125 - 1.875) = 0.25
  CHECK(g[3] == 1.0);
  CHECK(g[4] == 0.5);
  CHECK(g[5] == 0.25);
  const Vec3 q = grads.face_difference(phi.data(), 1, 1);  // ((3 - 2) + (2 - 1)) / 2 = 1, and so on
  CHECK(q == Vec3(1.0, 0.5, 0.25));
}

TEST_CASE("cellLimited: a local extremum and a steep one-sided change are limited into the neighbours' range",
          "[fluid][gradient]") {
  SECTION("a step: the cell at its foot is a local minimum, its gradient goes to 0") {
    // 1-D step 0, [0], 1 along x (h = 1), flat in y and z: Gauss g_x = (1 - 0) / 2 = 0.5.
    // dmax = 1, dmin = 0. Face -x: d = -0.25, dmin / d = 0 -> factor 0; face +x: 1 / 0.25 = 4 -> 1.
    const std::array<double, 6> nb{0.0, 1.0, 0.0, 0.0, 0.0, 0.0};
    CHECK(fluid::cell_limited_factor(0.0, nb, Vec3(0.5, 0.0, 0.0), 1.0, 1.0) == 0.0);
  }
  SECTION("a steep rise: the gradient is cut so the low face value meets the minimum") {
    // x: 0, [0.2], 4 (h = 1): g_x = (4 - 0) / 2 = 2. dmax = 3.8, dmin = -0.2.
    // -x: d = -1, -0.2 / -1 = 0.2; +x: d = 1, 3.8 -> 1. factor 0.2, limited g_x = 0.4.
    // Face values 0.2 - 0.2 = 0 (= the minimum) and 0.2 + 0.2 = 0.4 <= 4.
    const std::array<double, 6> nb{0.0, 4.0, 0.2, 0.2, 0.2, 0.2};
    const double f = fluid::cell_limited_factor(0.2, nb, Vec3(2.0, 0.0, 0.0), 1.0, 1.0);
    CHECK_THAT(f, Catch::WithinRel(0.2, 1e-15));
    const auto fv = face_values(0.2, f * Vec3(2.0, 0.0, 0.0), 1.0);
    CHECK_THAT(fv[0], Catch::WithinAbs(0.0, 1e-16));
    CHECK_THAT(fv[1], Catch::WithinRel(0.4, 1e-15));
  }
  SECTION("one scalar factor for all components: the y direction limits the x component too") {
    // phi_P = 1; x: 0, 2 (g_x = 1); y: 0, 10 (g_y = 5); z flat. max 10, min 0: dmax = 9, dmin = -1.
    // -x: d = -0.5 -> 2 -> 1; +x: d = 0.5 -> 18 -> 1; -y: d = -2.5 -> -1 / -2.5 = 0.4; +y: 9 / 2.5
    // = 3.6 -> 1. factor 0.4: g = (0.4, 2, 0). Face values: 0.8, 1.2, 0 (= min), 2; all in [0, 10].
    const std::array<double, 6> nb{0.0, 2.0, 0.0, 10.0, 1.0, 1.0};
    const Vec3 g(1.0, 5.0, 0.0);
    const double f = fluid::cell_limited_factor(1.0, nb, g, 1.0, 1.0);
    CHECK_THAT(f, Catch::WithinRel(0.4, 1e-15));
    const auto fv = face_values(1.0, f * g, 1.0);
    const std::array<double, 6> expect{0.8, 1.2, 0.0, 2.0, 1.0, 1.0};
    for (std::size_t s = 0; s < 6; ++s) {
      INFO("face " << s);
      CHECK_THAT(fv[s], Catch::WithinAbs(expect[s], 1e-15));
      CHECK(fv[s] >= 0.0 - 1e-15);
      CHECK(fv[s] <= 10.0);
    }
  }
  SECTION("no change across a face (|d| <= 1e-15) does not limit") {
    // g = 0: every d is 0, OpenFOAM skips the face: factor 1 even at an extremum.
    const std::array<double, 6> nb{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    CHECK(fluid::cell_limited_factor(1.0, nb, Vec3::Zero(), 1.0, 1.0) == 1.0);
  }
}

TEST_CASE("cellLimited: the coefficient k widens the bounds by (1/k - 1)(max - min); k = 0 does not limit",
          "[fluid][gradient]") {
  // The step of the previous case: phi_P = 0, x: 0, 1, g_x = 0.5, h = 1; dmax - dmin = 1.
  const std::array<double, 6> nb{0.0, 1.0, 0.0, 0.0, 0.0, 0.0};
  const Vec3 g(0.5, 0.0, 0.0);
  CHECK(fluid::cell_limited_factor(0.0, nb, g, 1.0, 1.0) == 0.0);  // strict
  // k = 0.9: widen 1/0.9 - 1 = 1/9; -x: (-1/9) / (-0.25) = 4/9; +x: (1 + 1/9) / 0.25 > 1 -> 4/9
  CHECK_THAT(fluid::cell_limited_factor(0.0, nb, g, 1.0, 0.9), Catch::WithinRel(4.0 / 9.0, 1e-14));
  // k = 0.5: widen 1; -x: -1 / -0.25 = 4 -> 1; +x: 2 / 0.25 = 8 -> 1: not limited
  CHECK(fluid::cell_limited_factor(0.0, nb, g, 1.0, 0.5) == 1.0);
  // k = 0 (below OpenFOAM's 1e-15): the gradient unlimited
  CHECK(fluid::cell_limited_factor(0.0, nb, g, 1.0, 0.0) == 1.0);
}

TEST_CASE("cellLimited on the Gauss gradient with zero-gradient and fixed-zero boundary faces", "[fluid][gradient]") {
  // A row of three cells along x, h = 1, p = 5, 4.5, 1; cell 0's -x side a wall (zero gradient:
  // face value p_P), cell 2's +x side an outlet (fixed value 0), every y and z side a wall.
  const std::vector<double> p{5.0, 4.5, 1.0};
  std::vector<SideKind> kinds(18, SideKind::zero_gradient);
  std::vector<std::int32_t> nb{0, 1, 0, 0, 0, 0, 0, 2, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2};
  kinds[1] = kinds[6] = kinds[7] = kinds[12] = SideKind::interior;
  kinds[13] = SideKind::fixed_zero;
  auto gauss = [&](GradientLimiter lim, double k) {
    fluid::CellGradients gr;
    gr.setup(kinds, nb, 1.0, lim, k);
    std::vector<double> g(9, 0.0);
    for (std::size_t q = 0; q < 3; ++q) gr.gauss(p.data(), q, g.data());
    return g;
  };
  const auto g0 = gauss(GradientLimiter::none, 1.0);
  // Gauss: cell 0 ((5 + 4.5)/2 - 5) = -0.25; cell 1 ((4.5 + 1)/2 - (5 + 4.5)/2) = -2; cell 2 (0 - 2.75) = -2.75
  CHECK(g0[0] == -0.25);
  CHECK(g0[3] == -2.0);
  CHECK(g0[6] == -2.75);
  const auto g1 = gauss(GradientLimiter::cell_limited, 1.0);
  // cell 0: side values 5 (wall), 4.5, 5 (walls): dmax = 0, dmin = -0.5. -x: d = +0.125 -> 0 / 0.125 = 0:
  // the wall cell is the local maximum, OpenFOAM's limiter zeroes its gradient (face value 5 + 0 = 5).
  CHECK(g1[0] == 0.0);
  // cell 1: side values 5, 1, 4.5 (walls): dmax = 0.5, dmin = -3.5. -x: d = +1 -> 0.5; +x: d = -1 -> 3.5
  // -> 1. factor 0.5: g = -1, face values 4.5 + 0.5 = 5 (= max) and 4.5 - 0.5 = 4 in [1, 5].
  CHECK(g1[3] == -1.0);
  // cell 2: side values 4.5, 0 (outlet), 1 (walls): dmax = 3.5, dmin = -1. -x: d = 1.375 -> 3.5/1.375 > 1;
  // +x: d = -1.375 -> -1 / -1.375 = 8/11. g = -2.75 * 8/11 = -2; face values 1 + 1 = 2 and 1 - 1 = 0 (= min).
  CHECK_THAT(g1[6], Catch::WithinRel(-2.0, 1e-15));
  // k = 0: unlimited, bit for bit the Gauss gradient
  CHECK(gauss(GradientLimiter::cell_limited, 0.0) == g0);
}

TEST_CASE("cellLimited on a velocity gradient: one factor per velocity component", "[fluid][gradient]") {
  // g(i, j) = dU_i/dx_j, h = 1, U_P = (0, 0, 0). U_x: side values -1, 1 in z (linear, g(0, 2) = 1):
  // factor 1. U_z: side values 0, 1 in x (a step, g(2, 0) = 0.5): factor 0 (as in the step case).
  // A scalar limiter (the minimum) would zero U_x's row too; OpenFOAM's vector limiter does not.
  Eigen::Matrix3d g = Eigen::Matrix3d::Zero();
  g(0, 2) = 1.0;
  g(2, 0) = 0.5;
  std::array<Vec3, 6> nb;
  for (auto& v : nb) v = Vec3::Zero();
  nb[4] = Vec3(-1.0, 0.0, 0.0);
  nb[5] = Vec3(1.0, 0.0, 0.0);
  nb[1] = Vec3(0.0, 0.0, 1.0);
  const Eigen::Matrix3d r = fluid::cell_limited_velocity_gradient(g, Vec3::Zero(), nb, 1.0, 1.0);
  CHECK(r(0, 2) == 1.0);
  CHECK(r(2, 0) == 0.0);
  CHECK(r.cwiseAbs().sum() == 1.0);
}

namespace {
geometry::Scene closed_box(double l) {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3::Constant(l)};
  return s;
}
template <class Fluid>
Fluid box_fluid(GradientLimiter lim, double k) {
  typename Fluid::Params p;
  p.cell_size = 1e-3;
  p.gradient_limiter = lim;
  p.limiter_coefficient = k;
  return Fluid(closed_box(0.01), fluid::Inlet{}, p);
}
}  // namespace

TEMPLATE_TEST_CASE("limited queries: a pressure step and a velocity step", "[fluid][gradient]", fluid::Piso,
                   fluid::CollocatedPiso) {
  // 10^3 cells of 1 mm. The step sits between the cell centres x = 4.5 and 5.5 mm; the query points
  // are cell centres, where the trilinear query returns the cell's own value.
  const Vec3 foot(0.0045, 0.0045, 0.0045), top(0.0055, 0.0045, 0.0045);
  auto step = [](const Vec3& x) { return x.x() > 0.005 ? 1.0 : 0.0; };
  SECTION("pressure: the cells on either side of the step are extrema, limited to 0 for k = 1") {
    // face-difference gradient at the foot: ((1 - 0) / h + (0 - 0) / h) / 2 = 500 /m; cellLimited:
    // the foot is the minimum of its neighbours (0, 1 and four 0), d(-x) = -0.25 < dmin = 0: factor 0.
    // k = 0.5 widens dmin to -1: -1 / -0.25 = 4, factor 1.
    for (auto [lim, k, expect] : {std::tuple{GradientLimiter::none, 1.0, 500.0}, std::tuple{GradientLimiter::cell_limited, 1.0, 0.0},
                                  std::tuple{GradientLimiter::cell_limited, 0.5, 500.0}}) {
      TestType f = box_fluid<TestType>(lim, k);
      f.set_pressure(step);
      INFO("limiter " << int(lim) << " k " << k);
      CHECK_THAT(f.pressure_gradient_at(foot).x(), Catch::WithinRel(expect, 1e-12));
      CHECK_THAT(f.pressure_gradient_at(top).x(), Catch::WithinRel(expect, 1e-12));
    }
  }
  SECTION("velocity: curl U from the limited gradient, one factor per component") {
    // U = (z - 5 mm, 0, step(x)): dUx/dz = 1 (linear: factor 1), dUz/dx = 500 at the foot (the step:
    // factor 0). curl_y = dUx/dz - dUz/dx = 1 - 500 unlimited, 1 - 0 limited.
    for (auto [lim, expect] : {std::pair{GradientLimiter::none, -499.0}, std::pair{GradientLimiter::cell_limited, 1.0}}) {
      TestType f = box_fluid<TestType>(lim, 1.0);
      f.set_velocity([&](const Vec3& x) { return Vec3(x.z() - 0.005, 0.0, step(x)); });
      INFO("limiter " << int(lim));
      CHECK_THAT(f.vorticity_at(foot).y(), Catch::WithinRel(expect, 1e-9));
      CHECK_THAT(f.vorticity_at(foot).x(), Catch::WithinAbs(0.0, 1e-9));
      CHECK_THAT(f.vorticity_at(foot).z(), Catch::WithinAbs(0.0, 1e-9));
    }
  }
}

TEMPLATE_TEST_CASE("gradient limiter parameters out of range are refused", "[fluid][gradient]", fluid::Piso,
                   fluid::CollocatedPiso) {
  typename TestType::Params p;
  p.cell_size = 1e-3;
  p.gradient_limiter = GradientLimiter::cell_limited;
  p.limiter_coefficient = 1.5;
  REQUIRE_THROWS_AS(p.validate(), InvalidArgument);
  REQUIRE_THROWS_WITH(p.validate(), Catch::Contains("limiter_coefficient = 1.5 out of range [0, 1]"));
  p.limiter_coefficient = -0.1;
  REQUIRE_THROWS_WITH(p.validate(), Catch::Contains("limiter_coefficient = -0.1 out of range [0, 1]"));
  p.limiter_coefficient = NAN;
  REQUIRE_THROWS_AS(p.validate(), InvalidArgument);
  p.limiter_coefficient = 1.0;
  p.gradient_limiter = static_cast<GradientLimiter>(7);
  REQUIRE_THROWS_WITH(p.validate(), Catch::Contains("gradient_limiter = 7 is not a GradientLimiter"));
  p.gradient_limiter = GradientLimiter::cell_limited;
  for (double k : {0.0, 0.5, 1.0}) {
    p.limiter_coefficient = k;
    CHECK_NOTHROW(p.validate());
  }
}

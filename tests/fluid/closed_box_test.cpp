// SPDX-License-Identifier: MIT
// Both PISO solvers in a box whose six faces are walls (no outlet: the pressure matrix is singular,
// fluid/cartesian/pressure_level.hpp): the level is fixed (volume mean of p zero), a uniform body
// force is balanced by a linear pressure with the fluid at rest, a rotational force drives a flow
// that stays divergence-free, and a void-fraction change that conserves the fluid volume leaves
// only a round-off compatibility defect while one that does not is reported (defect 1), not thrown.
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/fluid/cartesian/pressure_level.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

using namespace cfddem;

namespace {
constexpr double h = 2e-3, rho = 1000.0;

geometry::Scene closed_box() {  // 8 x 6 x 4 cells, all faces walls (the Scene default)
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(8 * h, 6 * h, 4 * h)};
  return s;
}
template <class F>
F make_fluid(const geometry::Scene& s, fluid::PressureSolver solver,
             fluid::VoidFractionRate rate = fluid::VoidFractionRate::particle_flux) {
  typename F::Params p;
  p.cell_size = h;
  p.rho = rho;
  p.pressure_solver = solver;
  p.void_fraction_rate = rate;
  return F(s, fluid::Inlet{}, p);
}
struct PressureStats {
  double mean = 0.0, max_abs = 0.0;
  bool finite = true;
};
template <class F>
PressureStats stats(const F& f) {
  PressureStats r;
  const auto p = f.pressure();
  for (const double v : p) {
    r.finite = r.finite && std::isfinite(v);
    r.mean += v;
    r.max_abs = std::max(r.max_abs, std::abs(v));
  }
  r.mean /= static_cast<double>(p.size());
  return r;
}
/// Largest |U| at the cell centres [m/s].
template <class F>
double max_speed(const F& f) {
  const fluid::CellGridView c = f.cells();
  double m = 0.0;
  for (Index k = 0; k < c.counts[2]; ++k)
    for (Index j = 0; j < c.counts[1]; ++j)
      for (Index i = 0; i < c.counts[0]; ++i)
        m = std::max(m, f.velocity_at(c.origin + h * Vec3(i + 0.5, j + 0.5, k + 0.5)).norm());
  return m;
}
}  // namespace

TEMPLATE_TEST_CASE("closed box: a uniform body force is balanced by a linear pressure of mean zero", "[fluid][closed_box]",
                   fluid::Piso, fluid::CollocatedPiso) {
  const geometry::Scene s = closed_box();
  for (const auto solver : {fluid::PressureSolver::multigrid, fluid::PressureSolver::mic}) {
    TestType f = make_fluid<TestType>(s, solver);
    REQUIRE(f.pressure_level().closed_regions() == 1);
    // f / rho = a: at rest the fluid needs grad p = a (kinematic, model A with eps = 1), so
    // p = a . (x - x_mean), the volume mean of p being the documented level 0.
    const Vec3 a(0.3, -2.0, 0.5);
    for (Index c = 0; c < f.force_density().cols(); ++c) f.force_density().col(c) = rho * a;
    for (int n = 0; n < 5; ++n) f.step(1e-3);
    const PressureStats st = stats(f);
    REQUIRE(st.finite);
    CHECK(std::abs(st.mean) < 1e-12 * st.max_abs);
    CHECK(f.last_divergence() < 1e-6);
    // Exact balance is a property of the staggered grid only: the collocated solver's Gauss gradient
    // takes p_P on the wall faces, so in wall cells it sees half the gradient that balances the
    // force and a wall current develops (why OpenFOAM's buoyant solvers put body forces in the face
    // flux); there the test checks the level and the divergence above only.
    if constexpr (!std::is_same_v<TestType, fluid::Piso>) continue;
    const fluid::CellGridView cv = f.cells();
    const Vec3 centre(4 * h, 3 * h, 2 * h);
    double err = 0.0, pmax = 0.0;
    for (Index k = 0; k < cv.counts[2]; ++k)
      for (Index j = 0; j < cv.counts[1]; ++j)
        for (Index i = 0; i < cv.counts[0]; ++i) {
          const double exact = a.dot(h * Vec3(i + 0.5, j + 0.5, k + 0.5) - centre);
          err = std::max(err, std::abs(f.pressure()[static_cast<std::size_t>(cv.index(i, j, k))] - exact));
          pmax = std::max(pmax, std::abs(exact));
        }
    CHECK(err < 1e-6 * pmax);
    // the pressure took up the impulse |a| dt = 2.1e-3 m/s of every step: what is left is of the
    // order of the predictor's and the pressure solve's tolerances (measured 4e-9 m/s)
    CHECK(max_speed(f) < 1e-5 * a.norm() * 1e-3);
  }
}

TEMPLATE_TEST_CASE("closed box: a rotational force drives a divergence-free flow with the level fixed", "[fluid][closed_box]",
                   fluid::Piso, fluid::CollocatedPiso) {
  const geometry::Scene s = closed_box();
  TestType f = make_fluid<TestType>(s, fluid::PressureSolver::multigrid);
  const fluid::CellGridView cv = f.cells();
  // f / rho = A (-(y - y_c), x - x_c, 0) plus a gradient part (which only the pressure balances)
  const double A = 50.0;
  for (Index k = 0; k < cv.counts[2]; ++k)
    for (Index j = 0; j < cv.counts[1]; ++j)
      for (Index i = 0; i < cv.counts[0]; ++i) {
        const Vec3 x = h * Vec3(i + 0.5, j + 0.5, k + 0.5) - Vec3(4 * h, 3 * h, 2 * h);
        f.force_density().col(cv.index(i, j, k)) = rho * (A * Vec3(-x[1], x[0], 0.0) + Vec3(0.0, -9.81, 0.0));
      }
  for (int n = 0; n < 20; ++n) {
    f.step(1e-3);
    const PressureStats st = stats(f);
    REQUIRE(st.finite);
    CHECK(std::abs(st.mean) < 1e-12 * st.max_abs);
    CHECK(f.last_divergence() < 1e-6);  // relative to U_scale h^2, the solvers' own criterion
    CHECK(f.pressure_level().last_defect() < 1e-12);
  }
  CHECK(max_speed(f) > 1e-4);  // it moves: A r dt = 50 * 4e-3 * 1e-3 = 2e-4 m/s per step at the rim
}

TEMPLATE_TEST_CASE("closed box: void-fraction changes, volume-conserving or not", "[fluid][closed_box]", fluid::Piso,
                   fluid::CollocatedPiso) {
  // eps is set by hand here, without particle velocities: the finite-difference d eps/dt (the
  // particle-flux rate, the default, reads U_s, which these changes do not have)
  const geometry::Scene s = closed_box();
  TestType f = make_fluid<TestType>(s, fluid::PressureSolver::multigrid, fluid::VoidFractionRate::finite_difference);
  const fluid::CellGridView cv = f.cells();
  const auto a = static_cast<std::size_t>(cv.index(2, 3, 1)), b = static_cast<std::size_t>(cv.index(5, 2, 2));
  // conserving: a particle's volume moves from cell a to cell b (sum of eps unchanged)
  f.void_fraction()[a] = 0.9;
  f.initialize_void_fraction();
  f.step(1e-3);
  f.void_fraction()[a] = 1.0;
  f.void_fraction()[b] = 0.9;
  f.step(1e-3);
  CHECK(f.pressure_level().last_defect() < 1e-12);
  CHECK(f.last_divergence() < 1e-6);
  CHECK(max_speed(f) > 0.0);
  // not conserving: eps drops in one cell of a fluid at rest with no force, so the right-hand side
  // is -(d eps/dt) V in that cell alone and its sum over the box is all of it: defect 1. The
  // solver spreads it uniformly (projection) and keeps going; the pressure stays finite, mean 0.
  typename TestType::Params gp;
  gp.cell_size = h;
  gp.n_correctors = 1;  // the second corrector's right-hand side would also carry the first's H
  gp.void_fraction_rate = fluid::VoidFractionRate::finite_difference;
  TestType g(s, fluid::Inlet{}, gp);
  g.void_fraction()[a] = 0.9;
  g.step(1e-3);
  CHECK_THAT(g.pressure_level().last_defect(), Catch::Matchers::WithinAbs(1.0, 1e-12));
  const PressureStats st = stats(g);
  REQUIRE(st.finite);
  CHECK(std::abs(st.mean) < 1e-12 * st.max_abs);
}

TEST_CASE("PressureLevel: closed regions are the connected regions without a fixed unknown", "[fluid][closed_box]") {
  // 1-D chain of 6 unknowns linked along x, cut between 2 and 3: regions {0,1,2} and {3,4,5}
  fluid::SevenPointMatrix m;
  m.resize(6);
  for (int q : {0, 1, 3, 4}) m.upper[static_cast<std::size_t>(3 * q)] = q + 1;
  fluid::PressureLevel lv;
  lv.setup(m, {0, 0, 0, 0, 1, 0});  // unknown 4 has an outlet: the second region is open
  REQUIRE(lv.closed_regions() == 1);
  CHECK(lv.region_of(0) == 0);
  CHECK(lv.region_of(2) == 0);
  CHECK(lv.region_of(3) == -1);
  std::vector<double> b{1.0, 2.0, 6.0, 5.0, 7.0, 9.0};
  lv.project(b.data());  // mean 3 removed from the closed region only; |sum| / sum|b| = 9 / 9
  CHECK(b == std::vector<double>{-2.0, -1.0, 3.0, 5.0, 7.0, 9.0});
  CHECK(lv.last_defect() == 1.0);
  std::vector<double> x{4.0, 5.0, 9.0, 1.0, 1.0, 1.0};
  lv.fix(x.data());  // mean 6
  CHECK(x == std::vector<double>{-2.0, -1.0, 3.0, 1.0, 1.0, 1.0});
}

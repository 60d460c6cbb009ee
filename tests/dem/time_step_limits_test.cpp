// SPDX-License-Identifier: MIT
// The damping limit of the time step (dem/time_step_limits.hpp, derivation in docs/dem.md).
//
// Linearised contact m* x'' = -S_n x - gamma_n x', h = omega dt, omega^2 = S_n / m*, damping ratio
// zeta = gamma_n / (2 sqrt(S_n m*)). The engine's velocity Verlet (force at the drifted position with
// the half-step velocity) maps (x_n, u = v_{n+1/2} dt) to
//   x_{n+1} = x_n + u,   u' = u - (h^2 x_{n+1} + 2 zeta h u) / s,
// s = 1 for the half-step dashpot and s = 1 + zeta h for the pair-implicit one (the force divided by
// 1 + dt gamma_n / (2 m*)). Jury's conditions on det = 1 - 2 zeta h / s, trace = 2 - (h^2 + 2 zeta h) / s
// give, for one contact: half_step h <= 2 (sqrt(1 + zeta^2) - zeta), pair_implicit h <= 2.
// A ring of equal masses and contacts (a chain without ends) has a fastest mode with h^2 -> 2 h^2 and
// zeta h -> 2 zeta h (Laplacian eigenvalue 4 against 2 for one pair): half_step then needs
// h <= 2 (sqrt(zeta^2 + 1/2) - zeta), the engine's half_step limit, and pair_implicit
// h <= sqrt(zeta^2 + 2) - zeta (documented, not enforced).
// Reference numbers (hand, python3): anchor glass r = 0.7 mm, rho = 2500, Y*pp = 3.3e8 Pa, pair
// m* = m/2, R* = r/2, v = 1 m/s: t_c = 2 x 1.471638 delta_max / v = 2.774069e-5 s, omega_max t_c =
// sqrt(15/8) 2 x 1.471638 = 4.030246; LIGGGHTS damping e = 0.05: zeta = -sqrt(5/6) beta =
// 0.6299784, chain h = 0.6341106, limit 4.364664e-6 s; pair-implicit: 2 t_c / 4.030246 = 1.376625e-5 s.
#include "contact_setup.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

using namespace dem_test;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {
/// Spectral radius of the one-step map of N equal masses (N = 2: one free pair; N even > 2: a ring),
/// contact stiffness and damping from h and zeta defined with the pair's m* = m / 2.
double spectral_radius(int n, double h, double zeta, contact::NormalDamping form) {
  Eigen::MatrixXd lap = Eigen::MatrixXd::Zero(n, n);  // graph Laplacian of the contacts
  auto link = [&](int a, int b) {
    lap(a, a) += 1.0;
    lap(b, b) += 1.0;
    lap(a, b) -= 1.0;
    lap(b, a) -= 1.0;
  };
  if (n == 2)
    link(0, 1);
  else
    for (int i = 0; i < n; ++i) link(i, (i + 1) % n);
  // The common translation (Laplacian eigenvalue 0) is a defective eigenvalue 1 of the step, which
  // an eigensolver returns as 1 +- 1e-8: restrict the map to the n - 1 relative coordinates (an
  // orthonormal basis Q of the vectors with zero sum; for the pair, the overlap).
  Eigen::MatrixXd basis = Eigen::MatrixXd::Identity(n, n);
  basis.col(0).setConstant(1.0);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis);
  const Eigen::MatrixXd q = (qr.householderQ() * Eigen::MatrixXd::Identity(n, n)).rightCols(n - 1);
  const Eigen::MatrixXd lr = q.transpose() * lap * q;
  const int k = n - 1;
  const double s = form == contact::NormalDamping::pair_implicit ? 1.0 + zeta * h : 1.0;
  // With m = 2 m*: S dt^2 / m = h^2 / 2 and gamma dt / m = zeta h.
  const Eigen::MatrixXd kx = (0.5 * h * h / s) * lr, cu = (zeta * h / s) * lr;
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(k, k);
  Eigen::MatrixXd a(2 * k, 2 * k);
  a.topLeftCorner(k, k) = id;                           // x' = x + u
  a.topRightCorner(k, k) = id;
  a.bottomLeftCorner(k, k) = -kx;                        // u' = u - kx (x + u) - cu u
  a.bottomRightCorner(k, k) = id - kx - cu;
  return Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues().cwiseAbs().maxCoeff();
}
}  // namespace

TEST_CASE("damping stability limits: the closed forms against the spectral radius of the step", "[dem][time_step]") {
  using contact::NormalDamping;
  for (const double zeta : {0.0, 0.107, 0.63, 1.776, 3.0}) {
    CAPTURE(zeta);
    const double pair_half = 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta);
    const double ring_half = dem::damping_stability_limit(zeta, NormalDamping::half_step);
    const double ring_pi = std::sqrt(zeta * zeta + 2.0) - zeta;
    CHECK_THAT(ring_half, WithinRel(2.0 * (std::sqrt(zeta * zeta + 0.5) - zeta), 1e-15));
    CHECK(dem::damping_stability_limit(zeta, NormalDamping::pair_implicit) == 2.0);
    // Bounded (radius 1 up to round-off: undamped and at the edge the eigenvalues are on the circle)
    // just below each limit, growing just above.
    const double eps = 1e-9;
    CHECK(spectral_radius(2, 0.999 * pair_half, zeta, NormalDamping::half_step) <= 1.0 + eps);
    CHECK(spectral_radius(2, 1.001 * pair_half, zeta, NormalDamping::half_step) > 1.0 + 1e-6);
    CHECK(spectral_radius(2, 0.999 * 2.0, zeta, NormalDamping::pair_implicit) <= 1.0 + eps);
    CHECK(spectral_radius(2, 1.001 * 2.0, zeta, NormalDamping::pair_implicit) > 1.0 + 1e-6);
    CHECK(spectral_radius(8, 0.999 * ring_half, zeta, NormalDamping::half_step) <= 1.0 + eps);
    CHECK(spectral_radius(8, 1.001 * ring_half, zeta, NormalDamping::half_step) > 1.0 + 1e-6);
    CHECK(spectral_radius(8, 0.999 * ring_pi, zeta, NormalDamping::pair_implicit) <= 1.0 + eps);
    CHECK(spectral_radius(8, 1.001 * ring_pi, zeta, NormalDamping::pair_implicit) > 1.0 + 1e-6);
  }
  CHECK_THAT(dem::hertz_peak_omega_contact_time, WithinRel(std::sqrt(15.0 / 8.0) * 2.0 * 1.4716375921623530, 1e-15));
}

TEST_CASE("the engine reports the damping limit and refuses a step beyond it", "[dem][time_step]") {
  using HM = contact::HertzMindlin;
  EngineParams p = params(1e-7, 1.0);
  p.max_dt_fraction = 0.6;
  {  // the default law (pair-implicit): 2 t_c / 4.030246, the Rayleigh time stays the smallest
    Engine<> eng(box_scene(), table(Interaction{0.69, 0.4, 0.0, 0.0}), p);
    eng.add_particle(0, r, Vec3::Zero());
    const TimeStepLimits L = eng.limits();
    CHECK_THAT(L.damping, WithinRel(1.376625e-5, 1e-5));
    CHECK(L.smallest_name == "rayleigh");
    // The duct-cavity study's step with the default fraction: 4.3e-6 <= 0.6 x 7.546e-6 and <= 0.6 x 1.377e-5.
    EngineParams q = p;
    q.dt = 4.3e-6;
    q.reference_radius = r;
    CHECK_NOTHROW(Engine<>(box_scene(), table(Interaction{0.05, 0.4, 0.0, 0.0}), q));
  }
  {  // LIGGGHTS' law, e = 0.05: the chain limit of the half-step dashpot
    Engine<> eng(box_scene(), table(Interaction{0.05, 0.4, 0.0, 0.0}), p, HM::Params::liggghts());
    eng.add_particle(0, r, Vec3::Zero());
    const TimeStepLimits L = eng.limits();
    CHECK_THAT(L.damping, WithinRel(4.364664e-6, 1e-5));
    CHECK_THAT(L.damping_ratio, WithinRel(0.6299784, 1e-6));
    CHECK(L.smallest == L.damping);
    CHECK(L.smallest_name == "damping");
  }
  // The audit's bed: clipped, calibrated, half-step dashpot, e = 0.05 at 0.6 of the Rayleigh time (the
  // default fraction admits that against the Rayleigh time; the bed blew up after 0.97 s).
  const HM::Params audit{false, contact::NormalDamping::half_step, true, true};
  EngineParams q = params(0.6 * 7.545981e-6, 1.0);
  q.max_dt_fraction = 0.6;
  Engine<> eng(box_scene(), table(Interaction{0.05, 0.4, 0.0, 0.0}), q, audit);
  REQUIRE_THROWS_WITH(eng.add_particle(0, r, Vec3::Zero()),
                      Contains("damping limit") && Contains("half_step") && Contains("zeta = 1.77") &&
                          Contains("lower dt") && Contains("NormalDamping::pair_implicit") &&
                          Contains("raise EngineParams::max_dt_fraction"));
  q.max_dt_fraction = 1.0;  // refused at any fraction: the limit (1.87e-6 s) is below the step
  Engine<> eng1(box_scene(), table(Interaction{0.05, 0.4, 0.0, 0.0}), q, audit);
  REQUIRE_THROWS_WITH(eng1.add_particle(0, r, Vec3::Zero()), Contains("damping limit"));
  // The same step with the pair-implicit dashpot is admitted.
  Engine<> ok(box_scene(), table(Interaction{0.05, 0.4, 0.0, 0.0}), q, HM::Params{});
  CHECK_NOTHROW(ok.add_particle(0, r, Vec3::Zero()));
}

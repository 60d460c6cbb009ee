// SPDX-License-Identifier: MIT
// The per-step kernels of the models do not allocate once sized (COMMON performance rule): global
// operator new is counted (std::vector) and Eigen's own heap use is caught with
// EIGEN_RUNTIME_NO_MALLOC, whose check goes through eigen_assert, redefined here to count.
#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_eigen{0};
}  // namespace
#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x) ((x) ? void(0) : void(++g_eigen))

#include <cfddem/coupling/force_set.hpp>
#include <cfddem/coupling/momentum.hpp>
#include <cfddem/models.hpp>

#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "../support/count_new.hpp"

using cfddem_test::g_news;

using namespace cfddem;

namespace {
struct Forbid {  // forbids Eigen heap allocation within its scope and records the counters
  long news0, eigen0;
  Forbid() : news0(g_news.load()), eigen0(g_eigen.load()) { Eigen::internal::set_is_malloc_allowed(false); }
  ~Forbid() { Eigen::internal::set_is_malloc_allowed(true); }
  long news() const { return g_news.load() - news0; }
  long eigen() const { return g_eigen.load() - eigen0; }
};
}  // namespace

TEST_CASE("model kernels do not allocate after the first call", "[models][performance]") {
  void_fraction::StructuredCells g;
  g.h = Vec3::Constant(2e-3);
  g.n = {8, 8, 8};
  const Index n = 500;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(0.0, 16e-3), vel(-0.1, 0.1);
  Vec3Field pos(3, n), v(3, n);
  for (Index p = 0; p < n; ++p) {
    pos.col(p) = Vec3(x(rng), x(rng), x(rng));
    v.col(p) = Vec3(vel(rng), vel(rng), vel(rng));
  }
  const ScalarField r = ScalarField::Constant(n, 0.4e-3);
  void_fraction::VoidFractionField<void_fraction::Divided> vf;
  void_fraction::VelocityAverage avg;
  smoothing::ConstantDiffusion cd(smoothing::ConstantDiffusion::Params{2e-3});
  coupling::ImplicitCoupling ic;
  const coupling::ExplicitCoupling ec;
  const coupling::ForceSet<drag::KochHillLadd, lift::SaffmanMei> forces;
  const force::BassetHistory basset;
  auto history = basset.make_state(n);
  ScalarField eps, ksl;
  Vec3Field us, us_beta, fd, vort = Vec3Field::Constant(3, n, 1.0), ur = v;
  ScalarField d = 2.0 * r;
  coupling::ParticleInputs in;
  in.d = &d;
  in.u_r = &ur;
  in.eps_f = &eps;
  in.vorticity = &vort;
  coupling::ParticleOutputs out;
  ScalarField eps_p(n);
  in.eps_f = &eps_p;
  auto one_step = [&] {
    vf.update(g, pos, r, eps);
    for (Index p = 0; p < n; ++p) eps_p[p] = vf.weights().interpolate(p, eps);
    avg.compute(vf.weights(), v, r, us);
    cd.smooth_bounded(g, eps, 0.1, 1.0);
    cd.smooth(g, us);
    forces.compute(in, out);
    ic.assemble(g, vf.weights(), out.beta, v, ksl, us_beta);
    ec.assemble(g, vf.weights(), out.force, fd);
    for (Index p = 0; p < n; ++p) (void)basset.advance(history, p, ur.col(p), d[p], 1000.0, 1e-6);
  };
  one_step();  // sizes every buffer
  const Forbid guard;
  for (int k = 0; k < 3; ++k) {
    pos.array() += 1e-5;  // particles move a little
    one_step();
  }
  CHECK(guard.news() == 0);
  CHECK(guard.eigen() == 0);
  CHECK(out.beta.minCoeff() > 0.0);
}

TEST_CASE("the allocation detector sees both kinds of allocation", "[models][performance]") {
  const Forbid probe;
  const ScalarField t = ScalarField::Zero(100);
  const std::vector<int> w(10, 1);
  CHECK(probe.eigen() > 0);
  CHECK(probe.news() > 0);
  CHECK(t.size() + static_cast<Index>(w.size()) == 110);
}

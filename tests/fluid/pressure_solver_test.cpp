// SPDX-License-Identifier: MIT
// The two pressure solvers on a variable-coefficient 7-point matrix over a masked box (a blocked
// sub-box, one Dirichlet face): each solution is checked against the matrix itself (residual), the
// two against each other, and the multigrid iteration count against the grid size (it must not
// grow like MIC's does).
#include <cfddem/fluid/cartesian/multigrid.hpp>
#include <cfddem/fluid/cartesian/pressure_solver.hpp>

#include <catch2/catch.hpp>

#include <random>

using namespace cfddem;

namespace {
struct System {
  fluid::SevenPointMatrix a;
  std::vector<std::array<Index, 3>> ijk;
  std::vector<double> b;
};
System make_system(Index n, unsigned seed, double coef_lo = 0.5, double coef_hi = 2.0) {
  // box n x n x 2n cells, the block x, y < n/2 and n/2 <= z < n is solid; Dirichlet (p = 0 beyond
  // the face) on z = 2n; face coefficients uniform in [coef_lo, coef_hi]
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coef(coef_lo, coef_hi), rhs(-1.0, 1.0);
  auto solid = [&](Index i, Index j, Index k) { return i < n / 2 && j < n / 2 && k >= n / 2 && k < n; };
  std::vector<std::int32_t> id(static_cast<std::size_t>(n * n * 2 * n), -1);
  auto flat = [&](Index i, Index j, Index k) { return static_cast<std::size_t>(i + n * (j + n * k)); };
  System s;
  for (Index k = 0; k < 2 * n; ++k)
    for (Index j = 0; j < n; ++j)
      for (Index i = 0; i < n; ++i)
        if (!solid(i, j, k)) {
          id[flat(i, j, k)] = static_cast<std::int32_t>(s.ijk.size());
          s.ijk.push_back({i, j, k});
        }
  const Index m = static_cast<Index>(s.ijk.size());
  s.a.resize(m);
  for (Index q = 0; q < m; ++q) {
    const auto c = s.ijk[static_cast<std::size_t>(q)];
    for (int ax = 0; ax < 3; ++ax) {
      auto u = c;
      u[static_cast<std::size_t>(ax)] += 1;
      const Index lim = ax == 2 ? 2 * n : n;
      if (u[static_cast<std::size_t>(ax)] >= lim || solid(u[0], u[1], u[2])) continue;
      const auto uq = id[flat(u[0], u[1], u[2])];
      const double k = coef(rng);
      s.a.upper[static_cast<std::size_t>(3 * q + ax)] = uq;
      s.a.upper_coef[static_cast<std::size_t>(3 * q + ax)] = -k;
      s.a.diag[static_cast<std::size_t>(q)] += k;
      s.a.diag[static_cast<std::size_t>(uq)] += k;
    }
    if (c[2] == 2 * n - 1) s.a.diag[static_cast<std::size_t>(q)] += 2.0 * coef(rng);
    s.b.push_back(rhs(rng));
  }
  return s;
}
double max_residual(const fluid::SevenPointMatrix& a, const std::vector<double>& x, const std::vector<double>& b) {
  std::vector<double> y(b.size());
  fluid::PcgMic::apply_matrix(a, x.data(), y.data());
  double r = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) r = std::max(r, std::abs(b[i] - y[i]));
  return r;
}
double max_abs(const std::vector<double>& x) {
  double m = 0.0;
  for (const double v : x) m = std::max(m, std::abs(v));
  return m;
}

double max_difference(const std::vector<double>& x, const std::vector<double>& y) {
  double m = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) m = std::max(m, std::abs(x[i] - y[i]));
  return m;
}
}  // namespace

TEST_CASE("MIC-PCG and multigrid-PCG solve the same masked variable-coefficient system", "[fluid][pressure]") {
  std::array<int, 2> mg_iters{}, mic_iters{};
  int idx = 0;
  for (Index n : {8, 16}) {
    auto s = make_system(n, 5u + unsigned(n));
    const auto m = s.b.size();
    std::vector<double> x1(m, 0.0), x2(m, 0.0);
    fluid::PcgMic mic(s.a.size());
    mic.factor(s.a);
    mic_iters[static_cast<std::size_t>(idx)] = mic.solve(s.a, s.b.data(), x1.data(), 1e-12, 0.0);
    fluid::PcgMultigrid mg;
    mg.setup(s.ijk, s.a);
    mg.update(s.a);
    CHECK(mg.levels() >= 3);
    mg_iters[static_cast<std::size_t>(idx)] = mg.solve(s.a, s.b.data(), x2.data(), 1e-12, 0.0);
    CHECK(max_residual(s.a, x1, s.b) <= 1e-12);
    CHECK(max_residual(s.a, x2, s.b) <= 1e-12);
    CHECK(max_difference(x1, x2) <= 1e-9 * max_abs(x1));
    ++idx;
  }
  INFO("MIC iterations " << mic_iters[0] << " -> " << mic_iters[1] << ", multigrid " << mg_iters[0] << " -> " << mg_iters[1]);
  CHECK(mic_iters[1] > mic_iters[0]);                 // MIC grows with the grid
  CHECK(mg_iters[1] <= mg_iters[0] + 4);              // multigrid barely does
  CHECK(mg_iters[1] < mic_iters[1]);
}

TEST_CASE("multigrid fast kernels: the same preconditioner as the default kernels", "[fluid][pressure]") {
  // Params::fast only reorders the floating-point work (padded links, inverse diagonal, the chained
  // x-link in a register, four partial dot sums): the iterates agree with the default kernels to
  // round-off, so the iteration counts agree too (within one at a tolerance crossing) and both reach
  // the same residual target.
  for (Index n : {8, 16}) {
    auto s = make_system(n, 11u + unsigned(n));
    const auto m = s.b.size();
    std::vector<double> x1(m, 0.0), x2(m, 0.0);
    fluid::PcgMultigrid slow;
    fluid::PcgMultigrid::Params fp;
    fp.fast = true;
    fluid::PcgMultigrid fast(fp);
    slow.setup(s.ijk, s.a);
    slow.update(s.a);
    fast.setup(s.ijk, s.a);
    fast.update(s.a);
    const int i1 = slow.solve(s.a, s.b.data(), x1.data(), 1e-12, 0.0);
    const int i2 = fast.solve(s.a, s.b.data(), x2.data(), 1e-12, 0.0);
    CHECK(max_residual(s.a, x2, s.b) <= 1e-12);
    CHECK(std::abs(i1 - i2) <= 1);
    // one preconditioner application from the same residual: the same z to round-off
    std::vector<double> z1(m, 0.0), z2(m, 0.0);
    slow.vcycle(s.b.data(), z1.data());
    fast.vcycle(s.b.data(), z2.data());
    double dz = 0.0, zmax = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      dz = std::max(dz, std::abs(z1[i] - z2[i]));
      zmax = std::max(zmax, std::abs(z1[i]));
    }
    CHECK(dz <= 1e-12 * zmax);
    // relative stop and the early return when the guess already meets the target
    std::vector<double> x3 = x2;
    CHECK(fast.solve(s.a, s.b.data(), x3.data(), 1e-10, 0.0) == 0);
    std::vector<double> x4(m, 0.0);
    const int i4 = fast.solve(s.a, s.b.data(), x4.data(), 0.0, 0.05);
    CHECK(i4 >= 1);
    CHECK(i4 < i2);
  }
}

TEST_CASE("multigrid K-cycle with flexible CG: the same solution in fewer iterations", "[fluid][pressure]") {
  // Params::kcycle replaces each plain coarse visit below the finest level by up to two CG steps
  // preconditioned by the next level's cycle. The preconditioner is then nonlinear, so the outer CG
  // uses the flexible beta; the solution must still meet the residual target, agree with the
  // V-cycle solution, and take fewer outer iterations than the V-cycle (measured 2026-12-14 on this
  // system: see the INFO line). The coefficients vary by +-10 %, as rAU h does in the collocated
  // pressure equation (1/a_P, dominated by V/dt).
  std::array<int, 3> k_iters{};
  int idx = 0;
  for (Index n : {8, 16, 24}) {
    auto s = make_system(n, 23u + unsigned(n), 0.9, 1.1);
    const auto m = s.b.size();
    fluid::PcgMultigrid::Params vp;
    vp.fast = true;
    fluid::PcgMultigrid::Params kp = vp;
    kp.kcycle = true;
    fluid::PcgMultigrid v(vp), k(kp);
    v.setup(s.ijk, s.a);
    v.update(s.a);
    k.setup(s.ijk, s.a);
    k.update(s.a);
    std::vector<double> x1(m, 0.0), x2(m, 0.0);
    const int iv = v.solve(s.a, s.b.data(), x1.data(), 1e-12, 0.0);
    const int ik = k.solve(s.a, s.b.data(), x2.data(), 1e-12, 0.0);
    INFO("n = " << n << ": V-cycle " << iv << " iterations, K-cycle " << ik);
    CHECK(max_residual(s.a, x2, s.b) <= 1e-12);
    CHECK(max_difference(x1, x2) <= 1e-9 * max_abs(x1));
    CHECK(ik <= iv);
    if (n > 8) CHECK(ik < iv);  // n = 8 has only one level between the finest and the coarsest
    k_iters[static_cast<std::size_t>(idx++)] = ik;
    // the relative stop works as with the V-cycle
    std::vector<double> x3(m, 0.0);
    CHECK(k.solve(s.a, s.b.data(), x3.data(), 0.0, 0.05) < ik);
  }
  CHECK(k_iters[2] <= k_iters[1] + 2);  // grid-independent
}

TEST_CASE("multigrid solve_normalised stops at OpenFOAM's normalised residual", "[fluid][pressure]") {
  // lduMatrix::solver::normFactor (v1912): x_ref = mean of the initial x, A x_ref = row sums * x_ref,
  // normFactor = sum (|A x0 - A x_ref| + |b - A x_ref|) + 1e-20; converged when
  // sum |b - A x| / normFactor < tol. Recomputed here from the matrix with the default kernels.
  auto s = make_system(12, 41u, 0.9, 1.1);
  const auto m = s.b.size();
  fluid::PcgMultigrid::Params kp;
  kp.fast = true;
  kp.kcycle = true;
  fluid::PcgMultigrid mg(kp);
  mg.setup(s.ijk, s.a);
  mg.update(s.a);
  std::mt19937 rng(3u);
  std::uniform_real_distribution<double> u(0.0, 2.0);
  std::vector<double> x0(m);
  for (auto& v : x0) v = u(rng);  // a guess with a non-zero mean, so that x_ref matters
  std::vector<double> ones(m, 1.0), rows(m), ax0(m), ax(m);
  fluid::PcgMic::apply_matrix(s.a, ones.data(), rows.data());
  fluid::PcgMic::apply_matrix(s.a, x0.data(), ax0.data());
  double xref = 0.0;
  for (double v : x0) xref += v;
  xref /= double(m);
  double nf = 1e-20;
  for (std::size_t i = 0; i < m; ++i) nf += std::abs(ax0[i] - rows[i] * xref) + std::abs(s.b[i] - rows[i] * xref);
  for (double tol : {1e-3, 1e-7}) {
    std::vector<double> x = x0;
    const int it = mg.solve_normalised(s.b.data(), x.data(), tol);
    fluid::PcgMic::apply_matrix(s.a, x.data(), ax.data());
    double r1 = 0.0;
    for (std::size_t i = 0; i < m; ++i) r1 += std::abs(s.b[i] - ax[i]);
    INFO("tol " << tol << ": " << it << " iterations, normalised residual " << r1 / nf);
    CHECK(it >= 1);
    CHECK(r1 / nf < tol);
    CHECK(r1 / nf > 1e-3 * tol);  // it stops at the criterion, not far below it
  }
}

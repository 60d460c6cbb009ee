// SPDX-License-Identifier: MIT
// A coupling step does not allocate once warmed up (docs/ARCHITECTURE.md: no per-step allocation in the hot
// path): global operator new is counted and Eigen's heap use caught with EIGEN_RUNTIME_NO_MALLOC (its
// check goes through eigen_assert, redefined here to count), as in tests/models/no_allocation_test.cpp.
// Covers the coupler with fluid::Piso and dem::Engine (their steps included), virtual mass, the Basset
// history and the regularised-Stokeslet correction, and fluid::Quiescent. The DEM gets a wide skin so
// that its neighbour-list rebuild (which may allocate, the engine's business) does not fall in the
// measured steps.
#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_eigen{0};
}  // namespace
#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x) ((x) ? void(0) : void(++g_eigen))

#include "coupler_settling.hpp"

#include <catch2/catch.hpp>

#include "../support/count_new.hpp"

using cfddem_test::g_news;

using namespace cfddem;

namespace {
struct Forbid {
  long news0, eigen0;
  Forbid() : news0(g_news.load()), eigen0(g_eigen.load()) { Eigen::internal::set_is_malloc_allowed(false); }
  ~Forbid() { Eigen::internal::set_is_malloc_allowed(true); }
  long news() const { return g_news.load() - news0; }
  long eigen() const { return g_eigen.load() - eigen0; }
};
}  // namespace

TEST_CASE("a warmed-up coupling step does not allocate", "[coupling][coupler][performance]") {
  using SN = drag::SchillerNaumann;
  const double h = 2.0 * settling::d;
  const geometry::Scene s = settling::column(h, 6, 0.02);
  SECTION("Piso + Engine, virtual mass, history, correction") {
    fluid::Piso::Params pp;
    pp.cell_size = h;
    fluid::Piso fl(s, fluid::Inlet{}, pp);
    auto eng = settling::engine(s, 1e-5, 5e-3);
    eng.add_particle(0, 0.5 * settling::d, settling::release(s, h));
    using FS = coupling::ForceSet<SN, force::Buoyancy, force::PressureGradient<false>, force::VirtualMass>;
    coupling::CouplerParams cp;
    cp.dt_fluid = 1e-3;
    cp.history = true;
    cp.override_advice = true;
    coupling::Coupler<fluid::Piso, dem::Engine<>, FS, void_fraction::Divided, smoothing::None, coupling::ImplicitCoupling,
                      correction::RegularisedStokeslet>
        c(fl, eng, cp, FS(SN{}, force::Buoyancy{}, {}, force::VirtualMass{}));
    for (int k = 0; k < 3; ++k) c.step();
    Forbid f;
    for (int k = 0; k < 5; ++k) c.step();
    CHECK(f.news() == 0);
    CHECK(f.eigen() == 0);
  }
  SECTION("Quiescent + Engine") {
    fluid::Quiescent::Params qp;
    qp.cell_size = h;
    fluid::Quiescent fl(s, qp);
    auto eng = settling::engine(s, 1e-5, 5e-3);
    eng.add_particle(0, 0.5 * settling::d, settling::release(s, h));
    using FS = coupling::ForceSet<SN, force::PressureGradient<true>>;
    coupling::CouplerParams cp;
    cp.dt_fluid = 1e-3;
    cp.override_advice = true;
    coupling::Coupler<fluid::Quiescent, dem::Engine<>, FS> c(fl, eng, cp);
    for (int k = 0; k < 3; ++k) c.step();
    Forbid f;
    for (int k = 0; k < 5; ++k) c.step();
    CHECK(f.news() == 0);
    CHECK(f.eigen() == 0);
  }
}

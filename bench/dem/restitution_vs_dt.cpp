// SPDX-License-Identifier: MIT
// Restitution versus time step: the head-on collision of LIGGGHTS anchor case A (two spheres
// r = 0.7 mm, rho = 2500, Y* = 3.3e8 Pa, v_rel = 0.26 m/s, 20 um gap, no gravity) run through
// dem::Engine for three treatments of the damped normal contact:
//   default   clipped normal force, damping calibrated for the clipped law, pair-implicit dashpot
//   tens+pi   tensile end (LIGGGHTS law, beta(e)), pair-implicit dashpot
//   liggghts  tensile end, beta(e), half-step dashpot (LIGGGHTS 3.8 exactly)
// for e in {0.05, 0.0501, 0.69, 0.9}, at dt = t_c / N (t_c = damped contact time from
// integrate_hertz_collision) and at the anchor's absolute dt values. The LIGGGHTS 3.8 figures of the
// same case (docs/dem.md, "e versus dt") are printed next to the liggghts column where they exist.
// At coarse dt the result depends on where the first touch falls inside a step; a last table
// sweeps that phase (10 gaps 20 um + k v dt / 10) and prints the range of e per treatment.
// Usage: restitution_vs_dt [--csv FILE]   (prints Markdown tables)
//   --csv FILE: the t_c/dt sweep for e = 0.05 and 0.69 as bench/runtime_error_csv.hpp's CSV. Scene
//   two_sphere_collision: the restitution error |e/e_target - 1| of each treatment; scene
//   two_sphere_contact_time: for the two tensile treatments, the contact time error against
//   integrate_hertz_collision (RK4, the same tensile law and beta(e)). Run time: the CPU time of the
//   stepping loop of one collision (2.5e-4 s of physical time; the engine's set-up and its first step,
//   which builds the lists and scratch while the beads are still 20 um apart, excluded; two beads run on
//   one thread), the median of 9 repetitions.
#include "runtime_error_csv.hpp"

#include <cfddem/dem.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using namespace cfddem;
using namespace cfddem::dem;

namespace {
struct Out {
  double e = NAN, tc = NAN;
  double cpu = NAN;  ///< [s] CPU time of the stepping loop
  bool refused = false;  ///< the engine refused dt (its damping limit, docs/dem.md)
};

Out collide(double e, double dt, const contact::HertzMindlin::Params& cp, double extra_gap = 0.0) {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.01)};
  const double y = youngs_modulus_for_self_effective(3.3e8, 0.23);
  MaterialTable mt({Material{2500.0, y, 0.23}}, Interaction{e, 0.0, 0.0, 0.0});
  EngineParams p;
  p.dt = dt;
  p.gravity.setZero();
  p.skin = 1e-4;
  p.expected_impact_speed = 0.26;
  p.max_dt_fraction = 1.0;
  Engine<> eng(s, mt, p, cp);
  try {
    eng.add_particle(0, 7e-4, Vec3(-0.71e-3 - 0.5 * extra_gap, 0, 0), Vec3(0.13, 0, 0));
  } catch (const InvalidArgument&) {
    Out o;
    o.refused = true;
    return o;
  }
  eng.add_particle(0, 7e-4, Vec3(0.71e-3 + 0.5 * extra_gap, 0, 0), Vec3(-0.13, 0, 0));
  const auto& P = eng.particles();
  // Contact time from the linearly interpolated zero crossings of the overlap (as the anchor).
  auto overlap = [&] { return 1.4e-3 - (P.x.col(1) - P.x.col(0)).norm(); };
  double prev = overlap(), t_on = NAN, t_off = NAN;
  const int steps = static_cast<int>(2.5e-4 / dt) + 1;
  double t0 = 0.0;
  for (int n = 0; n < steps; ++n) {
    if (n == 1) t0 = bench::cpu_seconds();  // after the first step (lists and scratch set up; 20 um apart)
    eng.step();
    const double d = overlap();
    const double t = eng.time();
    if (prev <= 0.0 && d > 0.0 && std::isnan(t_on)) t_on = t - dt * d / (d - prev);
    if (prev > 0.0 && d <= 0.0 && std::isnan(t_off)) t_off = t - dt * d / (d - prev);
    prev = d;
  }
  const double cpu = bench::cpu_seconds() - t0;
  return {(P.v(0, 1) - P.v(0, 0)) / 0.26, t_off - t_on, cpu};
}
}  // namespace

int main(int argc, char** argv) {
  std::string csv_path;
  for (int k = 1; k < argc; ++k) {
    if (std::string(argv[k]) == "--csv" && k + 1 < argc) {
      csv_path = argv[++k];
    } else {
      std::fprintf(stderr, "usage: restitution_vs_dt [--csv FILE]\n");
      return 2;
    }
  }
  bench::RuntimeErrorCsv csv(csv_path);
  const double m = 2500.0 * 4.0 / 3.0 * pi * std::pow(7e-4, 3);
  const contact::HertzMindlin::Params def{};
  const contact::HertzMindlin::Params tens_pi{true, contact::NormalDamping::pair_implicit, false};
  const contact::HertzMindlin::Params lig = contact::HertzMindlin::Params::liggghts();
  // LIGGGHTS 3.8's measurements of the same case (docs/dem.md, "e versus dt"; dt -> e); 0.0501 stands in for 0.05.
  const std::map<double, double> anchor_069{{1e-7, 0.689881}, {2e-7, 0.689653}, {5e-7, 0.688715}, {1e-6, 0.688322},
                                            {2e-6, 0.684053}, {4.3e-6, 0.677859}, {5e-6, 0.693196}};
  const std::map<double, double> anchor_005{{1e-7, 0.049532}, {2e-7, 0.048873}, {5e-7, 0.047001}, {1e-6, 0.043633},
                                            {2e-6, 0.038229}, {4.3e-6, 0.023869}, {5e-6, 0.022187}};
  for (double e : {0.05, 0.0501, 0.69, 0.9}) {
    const double tc = integrate_hertz_collision(0.5 * m, 3.5e-4, 3.3e8, e, 0.26).duration;
    std::printf("\n### e = %g (t_c = %.3f us from integrate_hertz_collision)\n\n", e, tc * 1e6);
    std::printf("| dt | t_c/dt | e default | err | e tens+pi | err | e liggghts | err | LIGGGHTS 3.8 |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    std::vector<double> dts;
    const double tc_tensile = integrate_hertz_collision(0.5 * m, 3.5e-4, 3.3e8, e, 0.26, false).duration;
    for (double nn : {10.0, 15.0, 20.0, 30.0, 50.0, 100.0, 200.0, 650.0}) {
      dts.push_back(tc / nn);
      if (e != 0.05 && e != 0.69) continue;  // the CSV: the study's two values (0.0501: the anchor's stand-in)
      // the median CPU time of 9 repetitions (one collision is 25 to 1,700 steps: tens of microseconds)
      auto median_of_9 = [&](const contact::HertzMindlin::Params& cp) {
        std::vector<Out> v;
        for (int k = 0; k < 9; ++k) v.push_back(collide(e, tc / nn, cp));
        std::sort(v.begin(), v.end(), [](const Out& a, const Out& b) { return a.cpu < b.cpu; });
        return v[4];
      };
      const Out r[3] = {median_of_9(def), median_of_9(tens_pi), median_of_9(lig)};
      const char* name[3] = {"default", "tens+pi", "liggghts"};
      char conf[96];
      for (int q = 0; q < 3; ++q) {
        if (r[q].refused) continue;  // the engine's damping limit: no run
        std::snprintf(conf, sizeof conf, "%s | e=%g", name[q], e);  // colour by treatment, line style by e
        csv.row("two_sphere_collision", conf, "tc_over_dt", nn, std::abs(r[q].e / e - 1.0), r[q].cpu);
        if (q == 0) continue;  // the clipped law's damping is calibrated for e: no RK4 contact time of its own
        csv.row("two_sphere_contact_time", conf, "tc_over_dt", nn, std::abs(r[q].tc / tc_tensile - 1.0), r[q].cpu);
      }
    }
    for (double d : {1e-7, 1e-6, 2e-6, 4.3e-6, 5e-6}) dts.push_back(d);
    for (double dt : dts) {
      const Out a = collide(e, dt, def), b = collide(e, dt, tens_pi), c = collide(e, dt, lig);
      std::string anchor = "";
      const auto& tab = e == 0.69 ? anchor_069 : anchor_005;
      if (e == 0.69 || e == 0.0501) {
        const auto it = tab.find(dt);
        if (it != tab.end()) anchor = std::to_string(it->second);
      }
      auto cell = [e](const Out& o) {
        char buf[64];
        if (o.refused)
          std::snprintf(buf, sizeof buf, "refused | ");
        else
          std::snprintf(buf, sizeof buf, "%.4f | %+.1f%%", o.e, 100 * (o.e / e - 1));
        return std::string(buf);
      };
      std::printf("| %.3g | %.1f | %s | %s | %s | %s |\n", dt, tc / dt, cell(a).c_str(), cell(b).c_str(), cell(c).c_str(),
                  anchor.c_str());
    }
  }
  std::printf("\n### Phase sensitivity: range of e over 10 first-touch phases\n\n");
  std::printf("| e | t_c/dt | default min..max | tens+pi min..max | liggghts min..max |\n|---|---|---|---|---|\n");
  for (double e : {0.05, 0.69, 0.9}) {
    const double tc = integrate_hertz_collision(0.5 * m, 3.5e-4, 3.3e8, e, 0.26).duration;
    for (double nn : {15.0, 50.0}) {
      const double dt = tc / nn;
      double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
      for (int k = 0; k < 10; ++k) {
        const double g = 0.26 * dt * k / 10.0;
        const double v[3] = {collide(e, dt, def, g).e, collide(e, dt, tens_pi, g).e, collide(e, dt, lig, g).e};
        for (int q = 0; q < 3; ++q) {
          lo[q] = std::min(lo[q], v[q]);
          hi[q] = std::max(hi[q], v[q]);
        }
      }
      std::printf("| %g | %.0f | %.4f..%.4f (%+.1f..%+.1f%%) | %.4f..%.4f (%+.1f..%+.1f%%) | %.4f..%.4f (%+.1f..%+.1f%%) |\n", e, nn,
                  lo[0], hi[0], 100 * (lo[0] / e - 1), 100 * (hi[0] / e - 1), lo[1], hi[1], 100 * (lo[1] / e - 1),
                  100 * (hi[1] / e - 1), lo[2], hi[2], 100 * (lo[2] / e - 1), 100 * (hi[2] / e - 1));
    }
  }
  return 0;
}

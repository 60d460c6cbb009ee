// SPDX-License-Identifier: MIT
// The N-cells/Dh duct-cavity (Re 500, dt = 0.11 dx/U, the OpenFOAM anchor's) with fluid::CollocatedPiso,
// run twice in one invocation: the default last corrector (largest cell divergence < 2e-11 U h^2,
// the criterion) and, for information only, OpenFOAM's own pFinal rule (GAMG normalised
// residual 1e-7, relTol 0; Params::openfoam_final_tol). The same loop and steady-state measure as
// examples/duct_flow (inlet-to-outlet dP each step, t_ss = first time after which dP stays within
// 1e-4 of its final value, wall time at t_ss), so the default row reproduces duct_flow
// --arrangement collocated --case cavity --re 500 --courant 0.11 --t-end T --steady-tol 1e-15.
// Usage: collocated_criterion [cells_per_dh = 12] [t_end = 30]
#include <cfddem/analysis/friction_factor.hpp>
#include <cfddem/analysis/steady_state.hpp>
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/geometry/duct_cavity.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace cfddem;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 12;
  const double t_end = argc > 2 ? std::atof(argv[2]) : 30.0;
  const double nu = 1.0023e-6, dh = 0.02, re = 500.0, u_avg = re * nu / dh, length = 8.5 * dh;
  const geometry::Scene scene = geometry::duct_cavity();
  const double z_in = scene.domain.lo.z(), z_out = scene.domain.hi.z();
  for (double of_tol : {0.0, 1e-7}) {
    fluid::CollocatedPiso::Params p;
    p.cell_size = dh / n;
    p.nu = nu;
    p.max_courant = 10.0;
    p.openfoam_final_tol = of_tol;
    fluid::Inlet in;
    in.u_mean = u_avg;
    in.start = fluid::StartUp::sudden;
    fluid::CollocatedPiso s(scene, in, p);
    const double dt = 0.11 * p.cell_size / u_avg;
    std::vector<double> dps, times, wall_at;
    long piters = 0;
    double max_div = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    while (s.time() < t_end - 0.5 * dt) {
      s.step(dt);
      piters += s.last_pressure_iterations();
      max_div = std::max(max_div, s.last_divergence());
      dps.push_back(analysis::pressure_drop(s, 2, z_in, z_out));
      times.push_back(s.time());
      wall_at.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    const std::size_t iss = analysis::steady_index(dps, 1e-4);
    const double dp_cell = analysis::mean_pressure_on_plane(s, 2, z_in + 0.5 * p.cell_size);
    const double f_cell = analysis::friction_factor(dp_cell, dh, length, u_avg) * re / analysis::square_duct_f_re;
    std::printf("%s: N = %d, %ld steps, f/f0 (first cell) %.7f, t_ss(1e-4) %.4f s after %zu steps, wall to t_ss %.3f s, "
                "wall total %.3f s, CG iterations %ld (%.2f per step), largest divergence %.3g U h^2\n",
                of_tol > 0.0 ? "OpenFOAM pFinal rule (normalised residual 1e-7)" : "default (divergence < 2e-11 U h^2)", n,
                s.steps(), f_cell, iss < times.size() ? times[iss] : -1.0, iss + 1, iss < wall_at.size() ? wall_at[iss] : -1.0,
                wall_at.empty() ? 0.0 : wall_at.back(), piters, double(piters) / double(s.steps()), max_div);
    std::fflush(stdout);
  }
}

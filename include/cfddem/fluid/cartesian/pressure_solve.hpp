// SPDX-License-Identifier: MIT
/// @file pressure_solve.hpp  The pressure solve of the PISO solvers (fluid::Piso, fluid::CollocatedPiso):
/// the chosen conjugate-gradient preconditioner (multigrid.hpp or pressure_solver.hpp) and the level
/// of closed regions (pressure_level.hpp), behind one setup / prepare / solve interface.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/fluid/cartesian/multigrid.hpp>
#include <cfddem/fluid/cartesian/pressure_level.hpp>
#include <cfddem/fluid/cartesian/pressure_solver.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <cstdint>
#include <vector>

namespace cfddem::fluid {

/// Preconditioner of the conjugate-gradient pressure solve.
enum class PressureSolver {
  multigrid,  ///< one V-cycle of 2x2x2 aggregation multigrid (grid-independent iteration count)
  mic,        ///< modified incomplete Cholesky MIC(0)
};

class PressureSolve {
 public:
  PressureSolve() = default;
  PressureSolve(PressureSolver kind, const PcgMultigrid::Params& mg) : kind_(kind), mg_(mg) {}

  /// Builds the solver for the structure of @p a, whose unknowns sit at the integer cell
  /// coordinates @p ijk; fixed[q] != 0 marks unknowns with a pressure boundary (an outlet face).
  void setup(const std::vector<std::array<Index, 3>>& ijk, const SevenPointMatrix& a, const std::vector<std::uint8_t>& fixed) {
    pcg_.resize(a.size());
    if (kind_ == PressureSolver::multigrid) mg_.setup(ijk, a);
    level_.setup(a, fixed);
  }
  /// Takes the coefficients of @p a (same structure as at setup).
  void prepare(const SevenPointMatrix& a) {
    if (kind_ == PressureSolver::multigrid) mg_.update(a);
    else pcg_.factor(a);
  }
  /// Solves a x = b from the guess in x (stopping rule of PcgMic::solve); in closed regions b is
  /// first projected onto the range of a and x is then given mean zero (pressure_level.hpp).
  int solve(const SevenPointMatrix& a, double* b, double* x, double abs_tol, double rel_tol) {
    level_.project(b);
    abs_tol = std::max(abs_tol, roundoff_floor(a, b, x));
    const int it = kind_ == PressureSolver::multigrid ? mg_.solve(a, b, x, abs_tol, rel_tol)
                                                      : pcg_.solve(a, b, x, abs_tol, rel_tol);
    level_.fix(x);
    return it;
  }
  /// The same with OpenFOAM's normalised-residual stopping rule (multigrid with fast kernels only).
  int solve_normalised(double* b, double* x, double tol) {
    level_.project(b);
    const int it = mg_.solve_normalised(b, x, tol);
    level_.fix(x);
    return it;
  }
  [[nodiscard]] const PressureLevel& level() const noexcept { return level_; }

  /// The smallest max-norm residual solve() asks for: one machine epsilon of max|b| + ||a||_inf max|x|
  /// (||a||_inf <= 2 max diag for this diagonally dominant matrix), the scale of the rounding error
  /// of b - a x itself (the normwise backward error, Higham, Accuracy and Stability of Numerical
  /// Algorithms, 2nd ed., sec. 7.1). The divergence target of the PISO solvers is relative to the
  /// flow's velocity; for a fluid at rest in equilibrium with a body force (u at round-off, the
  /// pressure carrying the force) it falls far below this scale, and conjugate gradients then
  /// iterate on rounding noise until they break down (d.Ad <= 0, "matrix not positive definite").
  /// Ordinary targets lie above it and are unchanged.
  [[nodiscard]] static double roundoff_floor(const SevenPointMatrix& a, const double* b, const double* x) noexcept {
    double bmax = 0.0, xmax = 0.0, dmax = 0.0;
    for (Index q = 0; q < a.size(); ++q) {
      const auto s = static_cast<std::size_t>(q);
      bmax = std::max(bmax, std::abs(b[s]));
      xmax = std::max(xmax, std::abs(x[s]));
      dmax = std::max(dmax, a.diag[s]);
    }
    return std::numeric_limits<double>::epsilon() * (bmax + 2.0 * dmax * xmax);
  }

 private:
  PressureSolver kind_ = PressureSolver::multigrid;
  PcgMic pcg_;
  PcgMultigrid mg_;
  PressureLevel level_;
};

}  // namespace cfddem::fluid

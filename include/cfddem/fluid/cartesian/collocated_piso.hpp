// SPDX-License-Identifier: MIT
/// @file collocated_piso.hpp  icoFoam's discretisation on a uniform Cartesian grid: collocated
/// (cell-centred) U and p, face fluxes phi, PISO with the Rhie-Chow-type ddtCorr of OpenFOAM v1912.
///
/// Built so that a user can run the same discretisation as OpenFOAM's icoFoam (Euler, Gauss
/// upwind, Gauss linear uncorrected, PISO with 2 correctors) and verify code-to-code on the same
/// grid; fluid::Piso (staggered MAC) stays the default policy (docs/fluid.md, "Collocated
/// arrangement"). Cells of edge h, volume V = h^3, face area h^2; fluxes phi_f = U_f . S_f [m^3/s]
/// point from the lower to the upper cell (interior faces) or out of the domain (boundary faces).
///
/// One step of dt (OpenFOAM v1912, icoFoam.C with fvm/fvc operators spelled out):
/// - UEqn = ddt(U) + div(phi, U) - laplacian(nu, U), with phi from the previous step:
///     a_P U_P - sum_N a_N U_N = b_P, a_P = V/dt + sum_f max(F_f, 0) + sum_f D_f + boundary terms,
///     a_N = max(-F_f, 0) + nu h,  b_P = V/dt U_P^old + boundary sources,
///   F_f the outward flux of the cell. Interior faces: D_f = nu h (|S_f| |d|^-1 = h^2 / h).
///   Walls (domain walls and blocked cells): no flux, D = 2 nu h on the diagonal (wall half a cell
///   away: deltaCoeff 2/h), value 0. Inlet (fixedValue U_b): diagonal + 2 nu h, source
///   2 nu h U_b - F_b U_b (the boundary value is convected, not upwinded). Outlet (zeroGradient U):
///   diagonal + F_b, no diffusion.
/// - Momentum predictor: a_P U_P - sum a_N U_N = b_P - V grad p, grad p Gauss linear
///   (grad p)_P = (1/V) sum_f p_f S_f, p_f the mean of the two cells, p_P on walls and inlet
///   (zeroGradient), 0 on the outlet; with gradient_limiter = cell_limited this grad p (predictor
///   and correctors alike, as OpenFOAM's fvc::grad(p)) is cellLimited (cell_gradient.hpp).
///   Solved by red-black Gauss-Seidel to momentum_tol.
/// - n_correctors times (rAU_P = V / a_P fixed within the step; H from the current U):
///     HbyA_P = (b_P + sum a_N U_N) / a_P
///     phiHbyA_f = interpolate(HbyA)_f . S_f + interpolate(rAU)_f ddtCorr_f
///     ddtCorr_f = c_f (phi_f^old - interpolate(U^old)_f . S_f) / dt,
///     c_f = 1 - min(|phi_f^old - interpolate(U^old)_f . S_f| / (|phi_f^old| + 1e-15), 1)
///   (ddtScheme::fvcDdtPhiCoeff, the standard, non-experimental form), c_f = 0 on fixed-value
///   faces (inlet; walls carry no flux), the formula on the outlet with U_b = U_P. Inlet faces of
///   phiHbyA carry the inlet flux U_b . S_f, outlet faces HbyA_P . S_f + rAU_P ddtCorr_f.
///     laplacian(interpolate(rAU), p) = div(phiHbyA): interior coefficient rAU_f h (rAU_f the
///     mean), outlet 2 h rAU_P with p = 0 on the face, walls and inlet zeroGradient;
///     phi = phiHbyA - rAU_f h (p_N - p_P) (outlet: - 2 h rAU_P (0 - p_P));
///     U_P = HbyA_P - rAU_P (grad p)_P (Gauss linear as above); outlet U_b = U_P.
///   Conjugate gradients with the aggregation multigrid (default) or MIC(0) preconditioner, warm
///   started: first correctors to relative reduction pressure_rel_tol (OpenFOAM's p relTol), the
///   last until the largest cell divergence of phi is below pressure_tol U_scale h^2.
/// The steady state is a fixed point of this step, so it depends on dt through rAU and ddtCorr
/// (as OpenFOAM's does) and not on the solver tolerances.
///
/// Volume-averaged form (docs/reference.md 8.3, CFDEMcoupling's cfdemSolverPiso in spirit), fluid fraction
/// eps per cell, eps_f on faces (two-cell mean; the cell value on boundary faces), phi the
/// superficial flux eps_f U_f . S_f:
///   ddt(eps U) + div(phi, U) - laplacian(eps_f nu, U) = -eps grad p - Ksl/rho (U - Us) + f/rho  (A)
///   model B: laplacian(nu, U) and -grad p;  continuity: V d eps/dt + sum_f phi_f = 0.
/// Ksl is implicit (in a_P and so in rAU), Ksl Us and f in b_P (so in H). The diagonal also loses
/// V/dt ((eps - eps^old) - (eps^old - eps^oldold)), CFDEMcoupling's -Sp(ddt(eps)) - Sp(div(phi))
/// with the discrete continuity of phi^old in place of div(phi^old). The correctors use
///   phi = eps_f [mean(HbyA) . S_f + mean(eps rAU) ddtCorr] - mean(g eps rAU) h (p_N - p_P),
///   U = HbyA - rAU g grad p, g = eps (A) or 1 (B), ddtCorr from the interstitial phi^old / eps_f^old,
/// and the pressure equation laplacian(mean(g eps rAU), p) = div(eps_f phiHbyA) + V d eps/dt.
/// With eps = 1 every factor is exactly 1.0 and every extra term exactly 0.0 in floating point, so
/// the step is icoFoam's above, bit for bit. The CFDEMcoupling dev2 viscous term is not included.
///
/// Queries: U, grad p, curl U and DU/Dt at cell centres with ghost values (mirrored U at walls,
/// 2 U_b - U across inlets, copies elsewhere), trilinear; grad p for the queries is the mean of the
/// available face differences (one-sided at walls, p = 0 half a cell out at outlets), which
/// reproduces linear p up to walls (the solver's own Gauss gradient does not, next to walls).
/// No allocation inside step(). OpenMP: the loops of step() outside the pressure solver from
/// parallel_min_cells (4000) fluid cells, the pressure solver from its own parallel_min_work; the
/// fields are the same bit for bit for any thread count (tests/fluid/collocated_piso_test.cpp).
#pragma once

#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/fluid/boundary.hpp>
#include <cfddem/fluid/cartesian/cell_gradient.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/fluid/cartesian/padded_field.hpp>
#include <cfddem/fluid/cartesian/void_fraction_rate.hpp>
#include <cfddem/fluid/cartesian/pressure_solve.hpp>
#include <cfddem/fluid/cartesian/velocity_derivatives.hpp>
#include <cfddem/fluid/concepts.hpp>
#include <cfddem/fluid/grid.hpp>
#include <cfddem/fluid/inlet_profile.hpp>
#include <cfddem/geometry/scene.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cfddem::fluid {

class CollocatedPiso {
 public:
  static constexpr std::string_view name = "collocated_piso";
  static constexpr bool pressure_includes_hydrostatic = false;  ///< p is dynamic: the fluid carries no gravity
  /// The cell and face loops of step() outside the pressure solver run with OpenMP from this many
  /// fluid cells on (each loop is a few microseconds of work per thousand cells, so two threads
  /// pay from a few thousand cells on). The results do not depend on the thread count: every cell
  /// and face value is computed by the same operations whichever thread does it, and the only
  /// reductions are maxima (exact in any order). The pressure solver has its own threshold.
  static constexpr Index parallel_min_cells = 4000;

  struct Params {
    double cell_size = 0.0;         ///< cubic cell edge h [m]; every domain extent must be a multiple of it
    double nu = 1.002e-6;           ///< kinematic viscosity [m^2/s]
    double rho = 1000.0;            ///< density [kg/m^3]
    int n_correctors = 2;           ///< PISO pressure corrections per step (icoFoam nCorrectors)
    double max_courant = 10.0;      ///< user limit on the cell Courant number dt/(2V) sum_f |phi_f|
    PressureSolver pressure_solver = PressureSolver::multigrid;
    int momentum_max_sweeps = 200;  ///< red-black Gauss-Seidel sweeps of the predictor at most
    double momentum_tol = 1e-10;    ///< predictor stops when the largest change per sweep < tol * U_scale
    double pressure_tol = 2e-11;    ///< last corrector: largest cell divergence < tol * U_scale * h^2
    double pressure_rel_tol = 0.05; ///< other correctors: residual reduction factor (OpenFOAM relTol)
    /// > 0 (diagnostic, multigrid only): the last corrector stops at OpenFOAM's normalised residual
    /// below this value instead of at pressure_tol (the anchor's pFinal: 1e-7, relTol 0), which does
    /// not guarantee the divergence the default reaches; 0 (default) keeps the divergence criterion.
    double openfoam_final_tol = 0.0;
    bool ddt_corr = true;           ///< icoFoam's ddtCorr; false drops it (diagnostic, checkerboard-prone)
    ModelType model = ModelType::A; ///< eps in the pressure and viscous terms (A) or not (B)
    /// d eps/dt in continuity (void_fraction_rate.hpp): the particle flux div((1 - eps) U_s)
    /// (default; CFDEMcoupling's "a"), the finite difference ("b"; unstable for light beads at short
    /// coupling intervals, docs/stability.md), or none (CFDEMcoupling's default)
    VoidFractionRate void_fraction_rate = VoidFractionRate::particle_flux;
    int min_cells_across = 4;       ///< refuse inlets narrower than this many cells
    /// grad p (momentum equation and queries) and curl U (queries): Gauss linear as is, or OpenFOAM's
    /// cellLimited Gauss linear with coefficient k in [0, 1] (docs/fluid.md, "Cell-limited gradients")
    GradientLimiter gradient_limiter = GradientLimiter::none;
    double limiter_coefficient = 1.0;  ///< cellLimited's k in [0, 1]: 1 strict, 0 no limiting

    void validate() const {
      constexpr std::string_view o = "CollocatedPiso::Params";
      validate_gradient_limiter(o, gradient_limiter, limiter_coefficient);
      require_positive(o, "cell_size", cell_size, "m");
      require_positive(o, "nu", nu, "m^2/s", "the viscosity must be positive");
      require_positive(o, "rho", rho, "kg/m^3");
      require_in_range(o, "n_correctors", n_correctors, "", 1, Bound::closed, 10, Bound::closed);
      require_positive(o, "max_courant", max_courant, "");
      require_in_range(o, "momentum_max_sweeps", momentum_max_sweeps, "", 1, Bound::closed, 1e5, Bound::closed);
      require_positive(o, "momentum_tol", momentum_tol, "");
      require_in_range(o, "pressure_tol", pressure_tol, "", 0.0, Bound::open, 1e-3, Bound::closed);
      require_in_range(o, "pressure_rel_tol", pressure_rel_tol, "", 0.0, Bound::closed, 1.0, Bound::open);
      require_in_range(o, "min_cells_across", min_cells_across, "", 1, Bound::closed, 1e6, Bound::closed);
      require_in_range(o, "openfoam_final_tol", openfoam_final_tol, "", 0.0, Bound::closed, 1.0, Bound::open);
      require(openfoam_final_tol == 0.0 || pressure_solver == PressureSolver::multigrid, o,
              "openfoam_final_tol > 0 needs pressure_solver = multigrid");
    }
  };

  /// Builds the grid over @p scene (InvalidArgument for non-cubic cells, inlets narrower than
  /// min_cells_across, bad parameters). Starts at rest with p = 0 and the inlet value at t = 0.
  CollocatedPiso(const geometry::Scene& scene, const Inlet& inlet, const Params& p)
      : prm_((p.validate(), p)), grid_(scene, Grid::Params{p.cell_size}), inlet_(inlet) {
    if (std::find(scene.faces.begin(), scene.faces.end(), geometry::FaceKind::inlet) != scene.faces.end()) inlet.validate();
    setup_cells();
    setup_inlets();
    setup_pressure();
    const Index nc = grid_.size();
    eps_.assign(static_cast<std::size_t>(nc), 1.0);
    eps_old_ = eps_;
    eps_oo_ = eps_;
    ksl_.assign(static_cast<std::size_t>(nc), 0.0);
    us_ = Vec3Field::Zero(3, nc);
    force_ = Vec3Field::Zero(3, nc);
    p_grid_.assign(static_cast<std::size_t>(nc), 0.0);
    const Index np = (grid_.count(0) + 2) * (grid_.count(1) + 2) * (grid_.count(2) + 2);
    uc_ = Vec3Field::Zero(3, np);
    gq_ = uc_;
    vort_ = uc_;
    dudt_ = uc_;
    lapu_ = uc_;
    setup_ghosts();
    update_face_eps();
    std::copy(epsf_.begin(), epsf_.end(), epsf_old_.begin());
    apply_inlet(0.0);
    flux_from_velocity();
    update_cell_fields(0.0);
  }

  // ---------------------------------------------------------------- FluidSolver interface
  [[nodiscard]] CellGridView cells() const noexcept { return grid_.view(); }
  /// The d eps/dt its continuity uses (Params::void_fraction_rate; read by the coupler's advice).
  [[nodiscard]] VoidFractionRate void_fraction_rate() const noexcept { return prm_.void_fraction_rate; }
  [[nodiscard]] const Grid& grid() const noexcept { return grid_; }
  [[nodiscard]] Index locate(const Vec3& x) const noexcept { return grid_.locate(x); }
  [[nodiscard]] Vec3 velocity_at(const Vec3& x) const noexcept { return trilinear(query(uc_), x); }
  [[nodiscard]] Vec3 pressure_gradient_at(const Vec3& x) const noexcept { return trilinear(query(gq_), x); }
  [[nodiscard]] Vec3 vorticity_at(const Vec3& x) const noexcept { return trilinear(query(vort_), x); }
  [[nodiscard]] Vec3 acceleration_at(const Vec3& x) const noexcept { return trilinear(query(dudt_), x); }
  /// nu lap U at x [m/s^2] (fluid::ViscousStressQuery): 7-point Laplacian of the cell-centred U with
  /// the ghost values (mirrored at walls: the half-cell closure the solver itself uses), trilinear.
  [[nodiscard]] Vec3 viscous_stress_divergence_at(const Vec3& x) const noexcept { return prm_.nu * trilinear(query(lapu_), x); }
  /// Keeps only the derived fields @p q asks for (fluid::DerivedQueries; the coupler calls it with
  /// what its force models read); the others read NaN from now on.
  void set_derived_queries(const DerivedQueries& q) {
    derived_ = q;
    poison_unused(derived_, vort_, dudt_, lapu_);
    query_state_.ready.store(false, std::memory_order_release);  // recomputed on the next query
  }
  [[nodiscard]] const DerivedQueries& derived_queries() const noexcept { return derived_; }
  [[nodiscard]] double density() const noexcept { return prm_.rho; }
  [[nodiscard]] double viscosity() const noexcept { return prm_.nu; }
  [[nodiscard]] std::span<double> void_fraction() noexcept { return eps_; }
  [[nodiscard]] std::span<double> exchange_coefficient() noexcept { return ksl_; }
  [[nodiscard]] std::span<const double> void_fraction() const noexcept { return eps_; }
  [[nodiscard]] std::span<const double> exchange_coefficient() const noexcept { return ksl_; }
  [[nodiscard]] Vec3Field& particle_velocity() noexcept { return us_; }
  [[nodiscard]] Vec3Field& force_density() noexcept { return force_; }
  [[nodiscard]] double time() const noexcept { return t_; }
  [[nodiscard]] long steps() const noexcept { return steps_; }

  /// OpenFOAM's cell Courant number: dt / (2 V) max_cell sum_faces |phi_f|.
  [[nodiscard]] double courant_number(double dt) const noexcept { return dt * max_cell_rate(); }
  /// Largest dt the user's max_courant allows for the current field (and the full inlet value).
  [[nodiscard]] double max_dt() const noexcept {
    const double s = std::max(max_cell_rate(), inlet_peak_ / grid_.cell_size());
    return s > 0.0 ? prm_.max_courant / s : INFINITY;
  }

  /// Advances one step of @p dt [s] with the void fraction, Ksl, Us and force density as set now
  /// (d eps/dt from the previous step's eps). Throws InvalidArgument for dt <= 0, dt above the
  /// Courant limit or eps outside (0, 1] in a fluid cell; NumericalError for a non-finite field.
  void step(double dt) {
    require_positive("CollocatedPiso::step", "dt", dt, "s");
    const double co = dt * std::max(max_cell_rate(), inlet_peak_ * inlet_.ramp_factor(t_ + dt, ramp_time_) / grid_.cell_size());
    if (co > prm_.max_courant)
      throw InvalidArgument("CollocatedPiso::step: dt = " + cfddem::detail::format_value(dt) + " s gives Courant number " +
                            cfddem::detail::format_value(co) + " above max_courant = " + cfddem::detail::format_value(prm_.max_courant) +
                            "; use dt <= " + cfddem::detail::format_value(dt * prm_.max_courant / co) + " s or raise max_courant");
    // eps as in the last three steps (eps = eps^old = eps^oldold, eps_f = eps_f^old, d eps/dt and
    // the consistency term exactly 0.0): the eps work of the step would recompute the same values
    eps_same_steps_ = check_void_fraction() ? eps_same_steps_ + 1 : 0;
    const bool eps_steady = eps_same_steps_ >= 3;
    const double t_new = t_ + dt;
    // swaps, not copies: the predictor's first sweep reads U^old (solve_momentum), every phi_ face
    // is rewritten before it is read (apply_inlet: inlet faces; correct_fields: the others), and
    // update_face_eps rewrites every epsf_
    u_.swap(u_old_);
    phi_.swap(phi_old_);
    if (!eps_steady) {
      epsf_.swap(epsf_old_);
      update_face_eps();
      void_fraction_rate(dt);
    }
    apply_inlet(t_new);  // boundary values at the new time; the matrix still uses phi^old
    if (!gradp_current_) gauss_gradient();  // else: the last corrector's, from the same p
    assemble_momentum(dt);                  // also packs b - V grad p for the predictor
    last_sweeps_ = solve_momentum();
    build_pressure_matrix();
    prepare_pressure_solver();
    ddt_correction(dt);
    const double us = velocity_scale(u_);
    const double h = grid_.cell_size();
    last_piters_ = 0;
    gradp_current_ = false;
    for (int corr = 0; corr < prm_.n_correctors; ++corr) {
      const bool final_corr = corr + 1 == prm_.n_correctors;
      pressure_rhs();  // HbyA, phiHbyA and div(phiHbyA)
      if (final_corr && prm_.openfoam_final_tol > 0.0) last_piters_ += psolve_.solve_normalised(rhs_.data(), p_.data(), prm_.openfoam_final_tol);
      else last_piters_ += solve_pressure(prm_.pressure_tol * us * h * h, final_corr ? 0.0 : prm_.pressure_rel_tol);
      correct_fields();  // phi, grad p and U
    }
    gradp_current_ = true;
    double rate = 0.0;
    last_div_ = divergence_and_rate(rate);
    if (!std::isfinite(last_div_))
      throw NumericalError("CollocatedPiso::step: non-finite field at step " + std::to_string(steps_ + 1) +
                           ", t = " + cfddem::detail::format_value(t_new) + " s");
    if (!eps_steady) {
      eps_oo_.swap(eps_old_);  // eps_ itself stays in place: the user holds spans of it
      std::copy(eps_.begin(), eps_.end(), eps_old_.begin());
    }
    t_ = t_new;
    ++steps_;
    scatter_pressure();
    update_cell_fields(dt);
    rate_ = rate;  // phi is fixed until the next step: courant_number and its check reuse it
    rate_valid_ = true;
  }

  // ---------------------------------------------------------------- state access
  /// Takes the current void fraction as the previous levels too (no d eps/dt in the next step) and
  /// the fluxes as eps_f interpolate(U).S_f: call after setting the initial eps field.
  void initialize_void_fraction() {
    (void)check_void_fraction();
    eps_same_steps_ = 0;  // the consistency term of the last step is not 0 in general
    std::copy(eps_.begin(), eps_.end(), eps_old_.begin());
    std::copy(eps_.begin(), eps_.end(), eps_oo_.begin());
    update_face_eps();
    std::copy(epsf_.begin(), epsf_.end(), epsf_old_.begin());
    std::fill(deps_.begin(), deps_.end(), 0.0);
    apply_inlet(t_);
    flux_from_velocity();
  }
  /// Sets U in every fluid cell from @p f (at the cell centre) and the fluxes to
  /// eps_f interpolate(U).S_f (inlet faces keep the inlet flux): OpenFOAM's createPhi. The pressure
  /// is left as is.
  void set_velocity(const std::function<Vec3(const Vec3&)>& f) {
    for (Index q = 0; q < m_; ++q) u_.col(q) = f(grid_.centre(cells_[static_cast<std::size_t>(q)]));
    flux_from_velocity();
    update_cell_fields(0.0);
  }
  /// Sets the kinematic pressure of every fluid cell from @p f (for tests of the queries).
  void set_pressure(const std::function<double(const Vec3&)>& f) {
    for (Index q = 0; q < m_; ++q) p_[static_cast<std::size_t>(q)] = f(grid_.centre(cells_[static_cast<std::size_t>(q)]));
    gradp_current_ = false;
    scatter_pressure();
    update_cell_fields(0.0);
  }
  /// Kinematic pressure per grid cell [m^2/s^2] (0 in blocked cells).
  [[nodiscard]] std::span<const double> pressure() const noexcept { return p_grid_; }
  /// Cell-centred velocity of fluid cell @p c (flat grid index).
  [[nodiscard]] Vec3 cell_velocity(Index c) const {
    const auto a = grid_.ijk(c);
    return query(uc_).col(pad(a[0], a[1], a[2]));
  }
  /// The inlet faces: (flat index of the fluid cell behind the face, full normal speed into the
  /// domain [m/s] before the start-up factor).
  [[nodiscard]] std::vector<std::pair<Index, double>> inlet_speeds() const {
    std::vector<std::pair<Index, double>> r;
    for (Index f = nfi_; f < nf_; ++f)
      if (fkind_[static_cast<std::size_t>(f - nfi_)] == side_inlet)
        r.emplace_back(cells_[static_cast<std::size_t>(fo_[static_cast<std::size_t>(f)])], ub_[static_cast<std::size_t>(f - nfi_)]);
    return r;
  }
  /// Superficial face fluxes eps_f U_f . S_f [m^3/s]: interior faces first (from the lower to the
  /// upper cell), then the inlet and outlet faces (outward).
  [[nodiscard]] std::span<const double> face_flux() const noexcept { return phi_; }
  [[nodiscard]] Index interior_face_count() const noexcept { return nfi_; }
  /// Largest |sum of outward face fluxes + V d eps/dt| over the fluid cells, relative to
  /// U_scale h^2, computed from the current (superficial) fluxes and the last step's d eps/dt.
  [[nodiscard]] double flux_divergence() const noexcept {
    double mx = 0.0;
#ifdef _OPENMP
#pragma omp parallel for reduction(max : mx) schedule(static) if(m_ >= parallel_min_work)
#endif
    for (Index q = 0; q < m_; ++q) mx = std::max(mx, std::abs(cell_outflow(phi_, q) + deps_[static_cast<std::size_t>(q)]));
    const double h = grid_.cell_size();
    return mx / (velocity_scale() * h * h);
  }
  /// Largest cell divergence after the last step, relative to U_scale h^2.
  [[nodiscard]] double last_divergence() const noexcept { return last_div_; }
  [[nodiscard]] int last_pressure_iterations() const noexcept { return last_piters_; }
  /// Closed regions (no outlet) and the compatibility defect of the last solve (pressure_level.hpp).
  [[nodiscard]] const PressureLevel& pressure_level() const noexcept { return psolve_.level(); }
  [[nodiscard]] int last_momentum_sweeps() const noexcept { return last_sweeps_; }
  [[nodiscard]] double ramp_time() const noexcept { return ramp_time_; }
  [[nodiscard]] double inlet_width() const noexcept { return inlet_width_; }
  [[nodiscard]] const Params& params() const noexcept { return prm_; }
  void save_state(checkpoint::Writer& w) const;  ///< the state to / from section "fluid" (collocated_piso_state_io.hpp)
  void load_state(checkpoint::Reader& r);
  [[nodiscard]] std::uint64_t config_hash() const;  ///< what a saved state is valid with (grid, inlet, parameters)
  /// Volumetric flow into the domain through the inlet faces at the current time [m^3/s].
  [[nodiscard]] double inlet_flow() const noexcept {
    double s = 0.0;
    for (Index f = nfi_; f < nf_; ++f)
      if (fkind_[static_cast<std::size_t>(f - nfi_)] == side_inlet) s -= phi_[static_cast<std::size_t>(f)];
    return s;
  }

 private:
  enum : std::uint8_t { side_interior = 0, side_wall = 1, side_inlet = 2, side_outlet = 3 };

  [[nodiscard]] Index pad(Index i, Index j, Index k) const noexcept { return padded_index(grid_, i, j, k); }
  /// Sum of the outward fluxes of compact cell q over its sides in side order, branch-free: walls
  /// have weight 0 (and point at face 0), so the sum is that of skipping them.
  [[nodiscard]] double cell_outflow(const std::vector<double>& fl, Index q) const noexcept {
    const double* w = &sw6_[static_cast<std::size_t>(6 * q)];
    const std::int32_t* f = &sf6_[static_cast<std::size_t>(6 * q)];
    const double* v = fl.data();
    double s = 0.0;
    for (int k = 0; k < 6; ++k) s += w[k] * v[f[k]];
    return s;
  }
  /// Outward flux of compact cell q through its side k (a face must exist there).
  [[nodiscard]] double out_flux(const std::vector<double>& fl, Index q, int k) const noexcept {
    const auto f = static_cast<std::size_t>(sface_[static_cast<std::size_t>(6 * q + k)]);
    if (static_cast<Index>(f) < nfi_) return (k & 1) ? fl[f] : -fl[f];  // upper side: q is the owner
    return fl[f];
  }

  void setup_cells() {
    const auto n = grid_.counts();
    const Index nc = grid_.size();
    cmap_.assign(static_cast<std::size_t>(nc), -1);
    m_ = 0;
    for (Index c = 0; c < nc; ++c)
      if (grid_.is_fluid(c)) cmap_[static_cast<std::size_t>(c)] = static_cast<std::int32_t>(m_++);
    cells_.resize(static_cast<std::size_t>(m_));
    for (Index c = 0; c < nc; ++c)
      if (cmap_[static_cast<std::size_t>(c)] >= 0) cells_[static_cast<std::size_t>(cmap_[static_cast<std::size_t>(c)])] = static_cast<std::int32_t>(c);
    const auto sm = static_cast<std::size_t>(m_);
    nb_.assign(6 * sm, -1);
    side_.assign(6 * sm, side_wall);
    sface_.assign(6 * sm, -1);
    // interior faces: owner = lower cell, one per (cell, +axis) pair
    fo_.clear();
    fn_.clear();
    fa_.clear();
    fs_.clear();
    for (Index q = 0; q < m_; ++q) {
      const auto a = grid_.ijk(cells_[static_cast<std::size_t>(q)]);
      for (int ax = 0; ax < 3; ++ax) {
        std::array<Index, 3> b = a;
        b[static_cast<std::size_t>(ax)] += 1;
        if (!grid_.is_fluid(b[0], b[1], b[2])) continue;
        const auto nq = cmap_[static_cast<std::size_t>(grid_.index(b[0], b[1], b[2]))];
        const auto f = static_cast<std::int32_t>(fo_.size());
        fo_.push_back(static_cast<std::int32_t>(q));
        fn_.push_back(nq);
        fa_.push_back(static_cast<std::uint8_t>(ax));
        fs_.push_back(1);
        const auto so = static_cast<std::size_t>(6 * q + 2 * ax + 1), sn = static_cast<std::size_t>(6 * nq + 2 * ax);
        nb_[so] = nq;
        nb_[sn] = static_cast<std::int32_t>(q);
        side_[so] = side_[sn] = side_interior;
        sface_[so] = sface_[sn] = f;
      }
    }
    nfi_ = static_cast<Index>(fo_.size());
    // boundary faces on inlet and outlet domain faces
    fkind_.clear();
    for (Index q = 0; q < m_; ++q) {
      const auto a = grid_.ijk(cells_[static_cast<std::size_t>(q)]);
      for (int k = 0; k < 6; ++k) {
        const int ax = k / 2, up = k % 2;
        const Index i = a[static_cast<std::size_t>(ax)];
        const bool on_domain_face = up ? i == n[static_cast<std::size_t>(ax)] - 1 : i == 0;
        if (!on_domain_face) continue;
        const auto kind = grid_.scene().faces[static_cast<std::size_t>(k)];
        if (kind == geometry::FaceKind::wall) continue;
        const auto f = static_cast<std::int32_t>(fo_.size());
        fo_.push_back(static_cast<std::int32_t>(q));
        fn_.push_back(-1);
        fa_.push_back(static_cast<std::uint8_t>(ax));
        fs_.push_back(static_cast<std::int8_t>(up ? 1 : -1));
        const std::uint8_t t = kind == geometry::FaceKind::inlet ? side_inlet : side_outlet;
        fkind_.push_back(t);
        side_[static_cast<std::size_t>(6 * q + k)] = t;
        sface_[static_cast<std::size_t>(6 * q + k)] = f;
      }
    }
    nf_ = static_cast<Index>(fo_.size());
    const auto sf = static_cast<std::size_t>(nf_);
    phi_.assign(sf, 0.0);
    phi_old_ = phi_;
    phib_ = phi_;
    ddtc_ = phi_;
    epsf_.assign(sf, 1.0);
    epsf_old_ = epsf_;
    ub_.assign(sf - static_cast<std::size_t>(nfi_), 0.0);
    ubv_.assign(sf - static_cast<std::size_t>(nfi_), 0.0);
    u_ = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, m_);
    u_old_ = u_;
    hbya_ = u_;
    b_ = u_;
    gradp_ = u_;
    nbp_ = nb_;
    for (std::size_t k = 0; k < nbp_.size(); ++k)
      if (nbp_[k] < 0) nbp_[k] = static_cast<std::int32_t>(k / 6);
    sf6_.assign(6 * sm, 0);
    sw6_.assign(6 * sm, 0.0);
    std::vector<SideKind> pkind(6 * sm, SideKind::zero_gradient);  // p: zero gradient on walls and inlets
    for (std::size_t k = 0; k < 6 * sm; ++k) {
      if (side_[k] == side_wall) continue;
      sf6_[k] = sface_[k];
      sw6_[k] = side_[k] == side_interior && !(k & 1) ? -1.0 : 1.0;  // interior lower side: q is the neighbour
      if (side_[k] != side_inlet) pkind[k] = side_[k] == side_interior ? SideKind::interior : SideKind::fixed_zero;
    }
    grads_.setup(std::move(pkind), nbp_, grid_.cell_size(), prm_.gradient_limiter, prm_.limiter_coefficient);
    rau_.assign(sm, 0.0);
    wrau_.assign(sm, 0.0);
    erau_.assign(sm, 0.0);
    gp_.assign(sm, 1.0);
    deps_.assign(sm, 0.0);
    dcons_.assign(sm, 0.0);
    p_.assign(sm, 0.0);
    rhs_.assign(sm, 0.0);
    red_.clear();
    black_.clear();
    for (Index q = 0; q < m_; ++q) {
      const auto a = grid_.ijk(cells_[static_cast<std::size_t>(q)]);
      ((a[0] + a[1] + a[2]) % 2 == 0 ? red_ : black_).push_back(static_cast<std::int32_t>(q));
    }
    rb_ = red_;
    rb_.insert(rb_.end(), black_.begin(), black_.end());
    nred_ = static_cast<Index>(red_.size());
    rb_nb_.resize(6 * sm);
    for (std::size_t r = 0; r < sm; ++r)
      for (std::size_t k = 0; k < 6; ++k) rb_nb_[6 * r + k] = nbp_[6 * static_cast<std::size_t>(rb_[r]) + k];
    rb_a_.assign(6 * sm, 0.0);
    rb_rhs_.assign(3 * sm, 0.0);
    rb_ap_.assign(sm, 0.0);
    rbpos_.assign(sm, 0);
    for (std::size_t r = 0; r < sm; ++r) rbpos_[static_cast<std::size_t>(rb_[r])] = static_cast<std::int32_t>(r);
    // boundary faces are numbered by owner: those of cell q are [bfirst_[q], bfirst_[q + 1])
    bfirst_.assign(sm + 1, 0);
    for (Index f = nfi_; f < nf_; ++f) ++bfirst_[static_cast<std::size_t>(fo_[static_cast<std::size_t>(f)]) + 1];
    bfirst_[0] = static_cast<std::int32_t>(nfi_);
    for (std::size_t q = 0; q < sm; ++q) bfirst_[q + 1] += bfirst_[q];
    par_ = m_ >= parallel_min_cells;
  }

  void setup_inlets() {
    const double h = grid_.cell_size();
    std::array<Vec3, 6> lo, hi;
    std::array<bool, 6> any{};
    for (auto& v : lo) v = Vec3::Constant(INFINITY);
    for (auto& v : hi) v = Vec3::Constant(-INFINITY);
    auto side_of = [&](Index f) { return 2 * int(fa_[static_cast<std::size_t>(f)]) + (fs_[static_cast<std::size_t>(f)] > 0 ? 1 : 0); };
    for (Index f = nfi_; f < nf_; ++f) {
      if (fkind_[static_cast<std::size_t>(f - nfi_)] != side_inlet) continue;
      const auto s = static_cast<std::size_t>(side_of(f));
      const Vec3 x = face_centre(f);
      lo[s] = lo[s].cwiseMin(x - Vec3::Constant(0.5 * h));
      hi[s] = hi[s].cwiseMax(x + Vec3::Constant(0.5 * h));
      any[s] = true;
    }
    DuctProfile duct;
    bool first = true;
    for (int s = 0; s < 6; ++s) {
      const auto ss = static_cast<std::size_t>(s);
      if (!any[ss]) continue;
      const int d = s / 2, a1 = (d + 1) % 3, a2 = (d + 2) % 3;
      const double w1 = hi[ss][a1] - lo[ss][a1], w2 = hi[ss][a2] - lo[ss][a2];
      const double across = std::min(w1, w2) / h;
      if (across + 1e-9 < prm_.min_cells_across)
        throw InvalidArgument("CollocatedPiso::Params: cell_size = " + cfddem::detail::format_value(h) + " m gives " +
                              cfddem::detail::format_value(std::round(across)) + " cells across the inlet, fewer than min_cells_across = " +
                              std::to_string(prm_.min_cells_across) + "; use a smaller cell_size");
      if (first) {
        inlet_width_ = std::min(w1, w2);
        first = false;
      }
      double sum = 0.0;
      int cnt = 0;
      for (Index f = nfi_; f < nf_; ++f) {
        if (fkind_[static_cast<std::size_t>(f - nfi_)] != side_inlet || side_of(f) != s) continue;
        const Vec3 x = face_centre(f);
        double v = 0.0;
        switch (inlet_.shape) {
          case InletShape::fully_developed_duct:
            v = inlet_.u_mean * duct((x[a1] - lo[ss][a1]) / w1, (x[a2] - lo[ss][a2]) / w2);
            break;
          case InletShape::uniform: v = inlet_.u_mean; break;
          case InletShape::user: v = inlet_.user_profile(x); break;
        }
        ub_[static_cast<std::size_t>(f - nfi_)] = v;
        sum += v;
        ++cnt;
      }
      if (inlet_.rescale_to_mean && inlet_.shape != InletShape::user && sum > 0.0) {
        const double scale = inlet_.u_mean * double(cnt) / sum;
        for (Index f = nfi_; f < nf_; ++f)
          if (fkind_[static_cast<std::size_t>(f - nfi_)] == side_inlet && side_of(f) == s) ub_[static_cast<std::size_t>(f - nfi_)] *= scale;
      }
    }
    inlet_peak_ = 0.0;
    for (double v : ub_) inlet_peak_ = std::max(inlet_peak_, std::abs(v));
    const double u_ref = inlet_.shape == InletShape::user ? inlet_peak_ : inlet_.u_mean;
    ramp_time_ = inlet_.ramp_time > 0.0 ? inlet_.ramp_time
                                        : (u_ref > 0.0 && inlet_width_ > 0.0 ? 25.0 * inlet_width_ / u_ref : 1.0);
  }

  [[nodiscard]] Vec3 face_centre(Index f) const {
    const auto sf = static_cast<std::size_t>(f);
    Vec3 x = grid_.centre(cells_[static_cast<std::size_t>(fo_[sf])]);
    x[fa_[sf]] += 0.5 * grid_.cell_size() * double(fs_[sf]);
    return x;
  }

  static PcgMultigrid::Params fast_multigrid() {
    PcgMultigrid::Params mp;
    mp.fast = true;  // branch-free kernels; the same preconditioner (multigrid.hpp)
    mp.kcycle = true;        // K-cycle: fewer CG iterations per corrector (docs/fluid.md)
    mp.coarsest_sweeps = 10;  // the K-cycle visits the coarsest level up to 2^(levels-2) times per cycle
    return mp;
  }

  void setup_pressure() {
    pmat_.resize(m_);
    for (Index f = 0; f < nfi_; ++f) {
      const auto sf = static_cast<std::size_t>(f);
      pmat_.upper[static_cast<std::size_t>(3 * fo_[sf] + fa_[sf])] = fn_[sf];
    }
    std::vector<std::array<Index, 3>> ijk(static_cast<std::size_t>(m_));
    for (Index q = 0; q < m_; ++q) ijk[static_cast<std::size_t>(q)] = grid_.ijk(cells_[static_cast<std::size_t>(q)]);
    std::vector<std::uint8_t> fixed(static_cast<std::size_t>(m_), 0);  // outlets fix the pressure level
    for (Index f = nfi_; f < nf_; ++f)
      if (fkind_[static_cast<std::size_t>(f - nfi_)] == side_outlet) fixed[static_cast<std::size_t>(fo_[static_cast<std::size_t>(f)])] = 1;
    psolve_ = PressureSolve(prm_.pressure_solver, fast_multigrid());
    psolve_.setup(ijk, pmat_, fixed);
  }
  void prepare_pressure_solver() { psolve_.prepare(pmat_); }
  int solve_pressure(double abs_tol, double rel_tol) { return psolve_.solve(pmat_, rhs_.data(), p_.data(), abs_tol, rel_tol); }

  /// Throws for eps outside (0, 1] in a fluid cell; returns whether eps equals eps^old everywhere.
  [[nodiscard]] bool check_void_fraction() const {
    // first offending cell (in index order, as a plain loop would find it), then the message
    const Index nc = grid_.size();
    Index bad = nc;
    Index changed = 0;
#ifdef _OPENMP
#pragma omp parallel for reduction(min : bad) reduction(+ : changed) schedule(static) if(par_)
#endif
    for (Index c = 0; c < nc; ++c) {
      const double e = eps_[static_cast<std::size_t>(c)];
      if (!(e > 0.0 && e <= 1.0) && grid_.is_fluid(c)) bad = std::min(bad, c);
      changed += e != eps_old_[static_cast<std::size_t>(c)] ? 1 : 0;
    }
    if (bad < nc)
      throw InvalidArgument("CollocatedPiso::step: void_fraction()[" + std::to_string(bad) + "] = " +
                            cfddem::detail::format_value(eps_[static_cast<std::size_t>(bad)]) +
                            " out of range (0, 1]; the fluid fraction of a fluid cell must be positive and at most 1");
    return changed == 0;
  }

  /// Face fluid fractions: the two-cell mean inside, the cell value on boundary faces.
  void update_face_eps() {
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(par_)
#endif
    for (Index f = 0; f < nf_; ++f) {
      const auto sf = static_cast<std::size_t>(f);
      const double eo = eps_[static_cast<std::size_t>(cells_[static_cast<std::size_t>(fo_[sf])])];
      epsf_[sf] = f < nfi_ ? 0.5 * (eo + eps_[static_cast<std::size_t>(cells_[static_cast<std::size_t>(fn_[sf])])]) : eo;
    }
  }
  /// V d eps/dt per cell (continuity) and the momentum consistency term (see assemble_momentum).
  void void_fraction_rate(double dt) {
    const double vdt = std::pow(grid_.cell_size(), 3) / dt;
    const VoidFractionRate mode = prm_.void_fraction_rate;
    if (mode == VoidFractionRate::particle_flux) particle_flux_rate(cells(), eps_, us_, outlet_faces(grid_.scene()), pflux_);
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(par_)
#endif
    for (Index q = 0; q < m_; ++q) {
      const auto c = static_cast<std::size_t>(cells_[static_cast<std::size_t>(q)]);
      const auto sq = static_cast<std::size_t>(q);
      const double now = eps_[c] - eps_old_[c], before = eps_old_[c] - eps_oo_[c];
      // the matrix convects with phi^old, whose divergence balanced the previous step's rate
      const double balanced = mode == VoidFractionRate::finite_difference ? vdt * before
                              : mode == VoidFractionRate::particle_flux   ? deps_[sq]
                                                                          : 0.0;
      dcons_[sq] = vdt * now - balanced;
      deps_[sq] = mode == VoidFractionRate::finite_difference ? vdt * now
                  : mode == VoidFractionRate::particle_flux   ? pflux_[c]
                                                              : 0.0;
    }
  }
  /// Inlet boundary values (vector U_b per inlet face) and inlet fluxes at time @p t.
  void apply_inlet(double t) {
    rate_valid_ = false;
    const double fct = inlet_.ramp_factor(t, ramp_time_);
    const double h2 = grid_.cell_size() * grid_.cell_size();
    for (Index f = nfi_; f < nf_; ++f) {
      const auto b = static_cast<std::size_t>(f - nfi_);
      if (fkind_[b] != side_inlet) continue;
      ubv_[b] = -double(fs_[static_cast<std::size_t>(f)]) * ub_[b] * fct;  // component along the face axis
      phi_[static_cast<std::size_t>(f)] = -epsf_[static_cast<std::size_t>(f)] * ub_[b] * fct * h2;
    }
  }
  [[nodiscard]] Vec3 inlet_vector(Index f) const noexcept {
    Vec3 v = Vec3::Zero();
    v[fa_[static_cast<std::size_t>(f)]] = ubv_[static_cast<std::size_t>(f - nfi_)];
    return v;
  }

  /// phi = eps_f interpolate(U) . S_f (interior: mean; outlet: U_P); inlet faces keep the inlet flux.
  void flux_from_velocity() {
    rate_valid_ = false;
    const double h2 = grid_.cell_size() * grid_.cell_size();
    for (Index f = 0; f < nf_; ++f) {
      const auto sf = static_cast<std::size_t>(f);
      const int ax = fa_[sf];
      if (f < nfi_) phi_[sf] = epsf_[sf] * (0.5 * (u_(ax, fo_[sf]) + u_(ax, fn_[sf])) * h2);
      else if (fkind_[static_cast<std::size_t>(f - nfi_)] == side_outlet) phi_[sf] = epsf_[sf] * (double(fs_[sf]) * u_(ax, fo_[sf]) * h2);
    }
  }

  /// UEqn of ddt(eps U) + div(phi, U) - laplacian(eps_f nu, U) + Ksl/rho U = b (model B: nu
  /// without eps). The diagonal loses dcons = V/dt ((eps - eps^old) - (eps^old - eps^oldold)): phi^old
  /// satisfied continuity with the previous eps change, so this keeps a uniform U uniform when eps
  /// changes in time (CFDEMcoupling's -Sp(ddt(eps)) - Sp(div(phi)), with the discrete continuity
  /// used for div(phi^old)). With eps = 1 every factor is exactly 1 and dcons = 0: icoFoam's UEqn.
  void assemble_momentum(double dt) {
    const double h = grid_.cell_size(), vol = h * h * h, nu = prm_.nu, rho = prm_.rho;
    const double dnu = nu * h;
    const bool model_a = prm_.model == ModelType::A;
    const double* gx = gradp_.data();
    const double vol_p = std::pow(h, 3);  // the predictor's V (pow may differ from h * h * h in the last bit)
    // a_N, a_P and the predictor's b - V g grad p go straight to the cell's place in the arrays
    // packed in colour order, which the sweeps read (grad p is the present one: step() computes it
    // first)
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(par_)
#endif
    for (Index q = 0; q < m_; ++q) {
      const auto sr = static_cast<std::size_t>(rbpos_[static_cast<std::size_t>(q)]);
      const auto c = static_cast<Index>(cells_[static_cast<std::size_t>(q)]);
      const double k = ksl_[static_cast<std::size_t>(c)] / rho;
      const double e = eps_[static_cast<std::size_t>(c)], eo = eps_old_[static_cast<std::size_t>(c)];
      const double ew = model_a ? e : 1.0;  // eps of the cell's wall and inlet faces in the viscous term
      double ap = e * vol / dt + k * vol - dcons_[static_cast<std::size_t>(q)];
      Vec3 b = eo * vol / dt * u_old_.col(q) + k * vol * us_.col(c) + vol / rho * force_.col(c);
      double* aq = &rb_a_[6 * sr];
      for (int s = 0; s < 6; ++s) {
        aq[s] = 0.0;
        switch (side_[static_cast<std::size_t>(6 * q + s)]) {
          case side_interior: {
            const double F = out_flux(phi_old_, q, s);
            const double ef = model_a ? epsf_[static_cast<std::size_t>(sface_[static_cast<std::size_t>(6 * q + s)])] : 1.0;
            ap += std::max(F, 0.0) + dnu * ef;
            aq[s] = std::max(-F, 0.0) + dnu * ef;
            break;
          }
          case side_wall: ap += 2.0 * dnu * ew; break;
          case side_inlet: {
            const auto f = static_cast<Index>(sface_[static_cast<std::size_t>(6 * q + s)]);
            const double F = phi_old_[static_cast<std::size_t>(f)];
            const Vec3 ub = inlet_vector(f);
            ap += 2.0 * dnu * ew;
            b += (2.0 * dnu * ew - F) * ub;
            break;
          }
          case side_outlet: ap += phi_old_[static_cast<std::size_t>(sface_[static_cast<std::size_t>(6 * q + s)])]; break;
          default: break;
        }
      }
      const auto sq = static_cast<std::size_t>(q);
      rb_ap_[sr] = ap;
      rau_[sq] = vol / ap;
      const double g = model_a ? e : 1.0;
      gp_[sq] = g;
      wrau_[sq] = (model_a ? e * e : e) * rau_[sq];
      erau_[sq] = e * rau_[sq];  // ddt coefficient is eps V/dt
      b_.col(q) = b;
      const double w = vol_p * g;
      for (std::size_t d = 0; d < 3; ++d) rb_rhs_[3 * sr + d] = b[static_cast<Index>(d)] - w * gx[3 * sq + d];
    }
  }

  /// Gauss linear gradient of p into gradp_ (p_f: mean inside, p_P on walls and inlet, 0 on outlets).
  void gauss_gradient() {
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(par_)
#endif
    for (Index q = 0; q < m_; ++q) grads_.gauss(p_.data(), static_cast<std::size_t>(q), gradp_.data());
  }

  /// Momentum predictor a_P U_P - sum a_N U_N = b_P - V grad p: red-black Gauss-Seidel over the
  /// coefficients packed in colour order (red cells, then black; assemble_momentum), so that each
  /// half-sweep reads them contiguously and only U is gathered. Each sweep does the black cells
  /// first, then the red ones: that is what the previous `std::max(colour_sweep(red),
  /// colour_sweep(black))` did when compiled with g++ (which evaluated the second argument first;
  /// the order was unspecified, clang++ did red first), so the g++ results stay bit for bit. The
  /// start value is U^old, which step() has swapped into u_old_: the first black half-sweep reads
  /// it there (and the red cells' values are copied over), so U^old is never copied as a whole.
  /// One parallel region for all sweeps; the largest change is a maximum over the threads'
  /// partial maxima (exact in any order), so the result does not depend on the thread count.
  int solve_momentum() {
    const double tol = prm_.momentum_tol * velocity_scale(u_old_);  // U^old: u_ before the swap
    const Index nrb = static_cast<Index>(rb_.size());
    const int max_sweeps = prm_.momentum_max_sweeps;
    int sweeps = 0;
    // sweep s collects the threads' maxima in chg[s % 3]; after the barrier that completes it the
    // master clears the next sweep's slot, which no thread touches before the next barrier
    double chg[3] = {0.0, 0.0, 0.0};
#ifdef _OPENMP
#pragma omp parallel if(par_)
#endif
    {
      for (int s = 1;; ++s) {
        double loc = 0.0;
        if (s == 1) {
          copy_old(0, nred_);  // no barrier needed: the black half reads u_old_ only
          loc = colour_sweep(nred_, nrb, u_old_.data());
        } else {
          loc = colour_sweep(nred_, nrb, u_.data());
        }
#ifdef _OPENMP
#pragma omp barrier
#endif
        loc = std::max(loc, colour_sweep(0, nred_, u_.data()));
        double& cs = chg[s % 3];
#ifdef _OPENMP
#pragma omp critical(cfddem_collocated_sweep)
#endif
        cs = std::max(cs, loc);
#ifdef _OPENMP
#pragma omp barrier
#endif
        const double change = cs;
#ifdef _OPENMP
#pragma omp master
#endif
        {
          chg[(s + 1) % 3] = 0.0;
          sweeps = s;
        }
        if (change <= tol || s >= max_sweeps) break;
      }
    }
    return sweeps;
  }
  /// U^old into u_ for the packed cells [r0, r1) (a work-shared loop without a barrier).
  void copy_old(Index r0, Index r1) noexcept {
    double* u = u_.data();
    const double* uo = u_old_.data();
#ifdef _OPENMP
#pragma omp for schedule(static) nowait
#endif
    for (Index r = r0; r < r1; ++r) {
      const auto q = 3 * static_cast<std::size_t>(rb_[static_cast<std::size_t>(r)]);
      u[q] = uo[q];
      u[q + 1] = uo[q + 1];
      u[q + 2] = uo[q + 2];
    }
  }
  /// One Gauss-Seidel pass over the packed cells [r0, r1) of one colour, reading the other colour
  /// (and the cell's own old value) from @p uin and writing u_; returns this thread's largest
  /// change. A work-shared loop without a barrier (called inside or outside a parallel region).
  double colour_sweep(Index r0, Index r1, const double* uin) noexcept {
    double change = 0.0;
    double* u = u_.data();
    const std::int32_t* cell = rb_.data();
    const std::int32_t* nb = rb_nb_.data();
    const double* a = rb_a_.data();
    const double* rhs = rb_rhs_.data();
    const double* ap = rb_ap_.data();
#ifdef _OPENMP
#pragma omp for schedule(static) nowait
#endif
    for (Index r = r0; r < r1; ++r) {
      const auto sr = static_cast<std::size_t>(r);
      const std::int32_t* nr = nb + 6 * sr;
      double s0, s1, s2;
      link_sum(a + 6 * sr, nr, uin, rhs + 3 * sr, s0, s1, s2);
      const double d = ap[sr];
      const auto c3 = 3 * static_cast<std::size_t>(cell[sr]);
      const double* uo = uin + c3;
      double* uq = u + c3;
      const double v0 = s0 / d, v1 = s1 / d, v2 = s2 / d;
      change = std::max(change, std::max(std::max(std::abs(v0 - uo[0]), std::abs(v1 - uo[1])), std::abs(v2 - uo[2])));
      uq[0] = v0;
      uq[1] = v1;
      uq[2] = v2;
    }
    return change;
  }

  /// ddtCorr_f without the rAU factor: c_f (phi^old - interpolate(U^old).S_f) / dt.
  void ddt_correction(double dt) {
    const double h2 = grid_.cell_size() * grid_.cell_size();
    if (!prm_.ddt_corr) {
      std::fill(ddtc_.begin(), ddtc_.end(), 0.0);
      return;
    }
    const double* uo = u_old_.data();
    auto coupled = [&](std::size_t sf, double interp) {
      // interstitial flux of the last step; x / 1.0 is x exactly, so eps_f = 1 skips a division
      const double ef = epsf_old_[sf];
      const double phi_int = ef == 1.0 ? phi_old_[sf] : phi_old_[sf] / ef;
      const double corr = phi_int - interp;
      const double c = 1.0 - std::min(std::abs(corr) / (std::abs(phi_int) + 1e-15), 1.0);
      ddtc_[sf] = c * corr / dt;
    };
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(par_)
#endif
    for (Index f = 0; f < nfi_; ++f) {
      const auto sf = static_cast<std::size_t>(f);
      const std::size_t ax = fa_[sf];
      coupled(sf, 0.5 * (uo[3 * static_cast<std::size_t>(fo_[sf]) + ax] + uo[3 * static_cast<std::size_t>(fn_[sf]) + ax]) * h2);
    }
    for (Index f = nfi_; f < nf_; ++f) {
      const auto sf = static_cast<std::size_t>(f);
      if (fkind_[static_cast<std::size_t>(f - nfi_)] == side_outlet) coupled(sf, double(fs_[sf]) * u_old_(fa_[sf], fo_[sf]) * h2);
      else ddtc_[sf] = 0.0;  // fixed-value U: ddtCouplingCoeff = 0
    }
  }

  /// Corrector, before the pressure solve: HbyA, phiHbyA (eps_f phiHbyA into phib_; inlet faces:
  /// the inlet flux) and the pressure right-hand side -(div(phiHbyA) + V d eps/dt), in one
  /// parallel region.
  void pressure_rhs() {
    const double h2 = grid_.cell_size() * grid_.cell_size();
    const double* hb = hbya_.data();
#ifdef _OPENMP
#pragma omp parallel if(par_)
#endif
    {
#ifdef _OPENMP
#pragma omp for schedule(static)
#endif
      for (Index q = 0; q < m_; ++q) compute_hbya(q);
#ifdef _OPENMP
#pragma omp for schedule(static) nowait
#endif
      for (Index f = 0; f < nfi_; ++f) {
        const auto sf = static_cast<std::size_t>(f);
        const std::size_t ax = fa_[sf];
        const auto o = static_cast<std::size_t>(fo_[sf]), n = static_cast<std::size_t>(fn_[sf]);
        phib_[sf] = epsf_[sf] * (0.5 * (hb[3 * o + ax] + hb[3 * n + ax]) * h2 + 0.5 * (erau_[o] + erau_[n]) * ddtc_[sf]);
      }
#ifdef _OPENMP
#pragma omp for schedule(static)
#endif
      for (Index f = nfi_; f < nf_; ++f) {
        const auto sf = static_cast<std::size_t>(f);
        const int ax = fa_[sf];
        const auto o = static_cast<Index>(fo_[sf]);
        if (fkind_[static_cast<std::size_t>(f - nfi_)] == side_outlet) {
          phib_[sf] = epsf_[sf] * (double(fs_[sf]) * hbya_(ax, o) * h2 + erau_[static_cast<std::size_t>(o)] * ddtc_[sf]);
        } else {
          phib_[sf] = phi_[sf];
        }
      }
#ifdef _OPENMP
#pragma omp for schedule(static)
#endif
      for (Index q = 0; q < m_; ++q) rhs_[static_cast<std::size_t>(q)] = -(cell_outflow(phib_, q) + deps_[static_cast<std::size_t>(q)]);
    }
  }

  /// s = b + sum_k a6[k] U[nb6[k]] for the three components, over the six packed links in link
  /// order: the numerator of the predictor's Gauss-Seidel update and of HbyA alike.
  static void link_sum(const double* a6, const std::int32_t* nb6, const double* u, const double* b, double& s0, double& s1,
                       double& s2) noexcept {
    s0 = b[0];
    s1 = b[1];
    s2 = b[2];
    for (int k = 0; k < 6; ++k) {
      const double* un = u + 3 * static_cast<std::size_t>(nb6[k]);
      s0 += a6[k] * un[0];
      s1 += a6[k] * un[1];
      s2 += a6[k] * un[2];
    }
  }

  /// HbyA_q = (b_q + sum_N a_N U_N) / a_P, the sum in side order without branches: the sides
  /// without a neighbour have a_N = 0 and point at q itself (adding 0 * U_q leaves the sum as it
  /// is, so the result is that of skipping them). Reads the coefficients in colour order.
  void compute_hbya(Index q) noexcept {
    const auto sq = static_cast<std::size_t>(q);
    const auto r = static_cast<std::size_t>(rbpos_[sq]);
    const double* aq = &rb_a_[6 * r];
    const std::int32_t* nq = &rb_nb_[6 * r];
    double s0, s1, s2;
    link_sum(aq, nq, u_.data(), b_.data() + 3 * sq, s0, s1, s2);
    const double d = rb_ap_[r];
    double* hq = hbya_.data() + 3 * sq;
    hq[0] = s0 / d;
    hq[1] = s1 / d;
    hq[2] = s2 / d;
  }

  /// Pressure matrix laplacian(mean(g eps rAU), p), row by row: each diagonal sums its face
  /// coefficients in face order (lower neighbours in -z, -y, -x order, then the own faces in
  /// +x, +y, +z order, then the outlet faces), as the face-by-face assembly did.
  void build_pressure_matrix() {
    const double h = grid_.cell_size();
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(par_)
#endif
    for (Index q = 0; q < m_; ++q) {
      const auto sq = static_cast<std::size_t>(q);
      double d = 0.0;
      for (int k : {4, 2, 0}) {
        const auto s = 6 * sq + static_cast<std::size_t>(k);
        if (side_[s] != side_interior) continue;
        const auto o = static_cast<std::size_t>(nb_[s]);
        d += 0.5 * (wrau_[o] + wrau_[sq]) * h;
      }
      for (std::size_t ax = 0; ax < 3; ++ax) {
        const auto s = 6 * sq + 2 * ax + 1;
        if (side_[s] != side_interior) continue;
        const auto n = static_cast<std::size_t>(nb_[s]);
        const double k = 0.5 * (wrau_[sq] + wrau_[n]) * h;
        d += k;
        pmat_.upper_coef[3 * sq + ax] = -k;
      }
      for (auto f = bfirst_[sq]; f < bfirst_[sq + 1]; ++f)
        if (fkind_[static_cast<std::size_t>(f - nfi_)] == side_outlet) d += 2.0 * h * wrau_[sq];
      pmat_.diag[sq] = d;
    }
  }

  /// Corrector, after the pressure solve: phi = phiHbyA - pEqn.flux(), then the Gauss gradient
  /// and U = HbyA - rAU g grad p, in one parallel region (the face loops do not wait: the cell
  /// loop reads p only). Measured: separate face and cell loops beat one cell loop over the faces
  /// each cell owns (347 against 391 us per step, N = 12 cavity, one thread).
  void correct_fields() {
    rate_valid_ = false;
    const double h = grid_.cell_size();
    double* u = u_.data();
    const double* hb = hbya_.data();
    const double* g = gradp_.data();
#ifdef _OPENMP
#pragma omp parallel if(par_)
#endif
    {
#ifdef _OPENMP
#pragma omp for schedule(static) nowait
#endif
    for (Index f = 0; f < nfi_; ++f) {
      const auto sf = static_cast<std::size_t>(f);
      const auto o = static_cast<std::size_t>(fo_[sf]), n = static_cast<std::size_t>(fn_[sf]);
      phi_[sf] = phib_[sf] - 0.5 * (wrau_[o] + wrau_[n]) * h * (p_[n] - p_[o]);
    }
#ifdef _OPENMP
#pragma omp for schedule(static) nowait
#endif
    for (Index f = nfi_; f < nf_; ++f) {
      const auto sf = static_cast<std::size_t>(f);
      const auto o = static_cast<std::size_t>(fo_[sf]);
      if (fkind_[static_cast<std::size_t>(f - nfi_)] == side_outlet) phi_[sf] = phib_[sf] + 2.0 * h * wrau_[o] * p_[o];
    }
#ifdef _OPENMP
#pragma omp for schedule(static)
#endif
    for (Index q = 0; q < m_; ++q) {
      const auto sq = static_cast<std::size_t>(q);
      grads_.gauss(p_.data(), sq, gradp_.data());
      const double c = rau_[sq] * gp_[sq];
      for (std::size_t d = 0; d < 3; ++d) u[3 * sq + d] = hb[3 * sq + d] - c * g[3 * sq + d];
    }
    }
  }

  void scatter_pressure() {
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(par_)
#endif
    for (Index q = 0; q < m_; ++q) p_grid_[static_cast<std::size_t>(cells_[static_cast<std::size_t>(q)])] = p_[static_cast<std::size_t>(q)];
  }

  /// The largest |component| of @p u over all cells, at least the inlet value (1 if all are 0).
  [[nodiscard]] double velocity_scale(const Vec3Field& uf) const noexcept {
    double mx = inlet_peak_ * inlet_.ramp_factor(t_, ramp_time_);
    const double* u = uf.data();
#ifdef _OPENMP
#pragma omp parallel for reduction(max : mx) schedule(static) if(par_)
#endif
    for (Index q = 0; q < m_; ++q) {
      const auto i = 3 * static_cast<std::size_t>(q);
      mx = std::max(mx, std::max(std::max(std::abs(u[i]), std::abs(u[i + 1])), std::abs(u[i + 2])));
    }
    return mx > 0.0 ? mx : 1.0;
  }
  [[nodiscard]] double velocity_scale() const noexcept { return velocity_scale(u_); }
  /// flux_divergence() and compute_cell_rate() of the present phi in one pass: returns the first,
  /// stores the second in @p rate.
  [[nodiscard]] double divergence_and_rate(double& rate) const noexcept {
    double mdiv = 0.0, mrate = 0.0, mu = inlet_peak_ * inlet_.ramp_factor(t_, ramp_time_);
    const double* u = u_.data();
    const double* v = phi_.data();
#ifdef _OPENMP
#pragma omp parallel for reduction(max : mdiv, mrate, mu) schedule(static) if(par_)
#endif
    for (Index q = 0; q < m_; ++q) {
      const auto sq = static_cast<std::size_t>(q);
      const double* w = &sw6_[6 * sq];
      const std::int32_t* f = &sf6_[6 * sq];
      double s = 0.0, a = 0.0;
      for (int k = 0; k < 6; ++k) {
        s += w[k] * v[f[k]];
        a += std::abs(w[k] * v[f[k]]);
      }
      mdiv = std::max(mdiv, std::abs(s + deps_[sq]));
      mrate = std::max(mrate, a);
      mu = std::max(mu, std::max(std::max(std::abs(u[3 * sq]), std::abs(u[3 * sq + 1])), std::abs(u[3 * sq + 2])));
    }
    const double h = grid_.cell_size();
    rate = 0.5 * mrate / std::pow(h, 3);
    return mdiv / ((mu > 0.0 ? mu : 1.0) * h * h);
  }
  /// max over cells of sum_faces |phi_f| / (2 V) [1/s].
  [[nodiscard]] double max_cell_rate() const noexcept { return rate_valid_ ? rate_ : compute_cell_rate(); }
  [[nodiscard]] double compute_cell_rate() const noexcept {
    double mx = 0.0;
    for (Index q = 0; q < m_; ++q) {
      const double* w = &sw6_[static_cast<std::size_t>(6 * q)];
      const std::int32_t* f = &sf6_[static_cast<std::size_t>(6 * q)];
      double s = 0.0;
      for (int k = 0; k < 6; ++k) s += std::abs(w[k] * phi_[static_cast<std::size_t>(f[k])]);
      mx = std::max(mx, s);
    }
    return 0.5 * mx / std::pow(grid_.cell_size(), 3);
  }
  // ---- cell-centred fields with ghosts for the point queries
  /// Marks the query fields stale; they are recomputed from U, U^old and p on the first query
  /// (DU/Dt over @p dt, no time term for dt = 0). The step itself never reads them.
  void update_cell_fields(double dt) {
    query_dt_ = dt;
    query_state_.ready.store(false, std::memory_order_release);
  }
  /// @p fld after the query fields are up to date. Thread-safe (queries run in parallel loops over
  /// particles): the first caller computes them under the lock, the others wait for it.
  [[nodiscard]] const Vec3Field& query(const Vec3Field& fld) const noexcept {
    if (!query_state_.ready.load(std::memory_order_acquire)) {
      std::lock_guard<std::mutex> lock(query_state_.mutex);
      if (!query_state_.ready.load(std::memory_order_relaxed)) {
        compute_cell_fields();
        query_state_.ready.store(true, std::memory_order_release);
      }
    }
    return fld;
  }
  void compute_cell_fields() const {
    const double dt = query_dt_;
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(m_ >= parallel_min_work)
#endif
    for (Index q = 0; q < m_; ++q) {
      const auto a = grid_.ijk(cells_[static_cast<std::size_t>(q)]);
      const Index pc = pad(a[0], a[1], a[2]);
      uc_.col(pc) = u_.col(q);
      gq_.col(pc) = grads_.face_difference(p_.data(), static_cast<std::size_t>(q), static_cast<std::size_t>(q));
    }
    fill_ghosts(uc_, true);
    fill_ghosts(gq_, false);
    if (!derived_.any()) return;  // no query reads them (set_derived_queries)
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(m_ >= parallel_min_work)
#endif
    for (Index q = 0; q < m_; ++q) {
      const auto a = grid_.ijk(cells_[static_cast<std::size_t>(q)]);
      // U^old: the previous step's cell value
      velocity_derivatives_at(grid_, a, pad(a[0], a[1], a[2]), uc_, u_old_.col(q), dt, derived_, prm_.gradient_limiter,
                              prm_.limiter_coefficient, vort_, dudt_, lapu_);
    }
    if (derived_.vorticity) fill_ghosts(vort_, false);
    if (derived_.acceleration) fill_ghosts(dudt_, false);
    if (derived_.laplacian) fill_ghosts(lapu_, false);
  }

  /// The ghost layer of the query fields (padded_field.hpp, as in Piso): the inlet value behind a
  /// fluid cell is that of its inlet boundary face.
  void setup_ghosts() {
    ghosts_.build(grid_, [&](const std::array<Index, 3>& b, int d, int upper) {
      const auto q = cmap_[static_cast<std::size_t>(grid_.index(b[0], b[1], b[2]))];
      return Index(sface_[static_cast<std::size_t>(6 * q + 2 * d + upper)]);
    });
  }

  void fill_ghosts(Vec3Field& fld, bool velocity) const {
    ghosts_.fill(fld, velocity, [&](Index f, int) { return inlet_vector(f); });
  }

  [[nodiscard]] Vec3 trilinear(const Vec3Field& fld, const Vec3& x) const noexcept {
    return trilinear_padded(grid_, fld, x);
  }

  Params prm_;
  Grid grid_;
  Inlet inlet_;
  double t_ = 0.0;
  long steps_ = 0;
  double ramp_time_ = 1.0, inlet_width_ = 0.0, inlet_peak_ = 0.0;
  double last_div_ = 0.0;
  int last_piters_ = 0, last_sweeps_ = 0;

  Index m_ = 0, nfi_ = 0, nf_ = 0;               ///< fluid cells, interior faces, all faces
  std::vector<std::int32_t> cmap_, cells_;        ///< grid -> compact (-1 blocked), compact -> grid
  std::vector<std::int32_t> nb_, sface_;          ///< per cell side: neighbour, face (-1 for walls)
  std::vector<std::int32_t> nbp_;                 ///< per cell side: neighbour, or the cell itself
  std::vector<std::int32_t> sf6_;                 ///< per cell side: face (0 for walls)
  std::vector<double> sw6_;                       ///< per cell side: outward sign of the face flux (0 for walls)
  std::vector<std::uint8_t> side_;                ///< per cell side: interior / wall / inlet / outlet
  std::vector<std::int32_t> fo_, fn_;             ///< face owner (lower or boundary cell), neighbour (-1)
  std::vector<std::uint8_t> fa_, fkind_;          ///< face axis; boundary face kind (inlet / outlet)
  std::vector<std::int8_t> fs_;                   ///< +1 interior; outward sign along the axis for boundary faces
  std::vector<double> ub_, ubv_;                  ///< inlet: full inward speed; current U_b along the axis
  std::vector<double> phi_, phi_old_, phib_, ddtc_;  ///< superficial fluxes eps_f U_f . S_f; ddtCorr
  std::vector<double> epsf_, epsf_old_;              ///< face fluid fraction now and at the last step
  Eigen::Matrix<double, 3, Eigen::Dynamic> u_, u_old_, hbya_, b_, gradp_;
  std::vector<double> rau_, p_, rhs_;
  std::vector<double> wrau_, erau_, gp_;  ///< eps^2 rAU (A) or eps rAU (B); eps rAU (ddtCorr); eps (A) or 1 (B)
  std::vector<double> pflux_;                        ///< particle_flux_rate's per-cell result (scratch)
  std::vector<double> deps_, dcons_;                 ///< V d eps/dt (continuity); momentum consistency term
  std::vector<std::int32_t> red_, black_;
  std::vector<std::int32_t> rb_, rb_nb_;     ///< cells in colour order (red, then black); their padded links
  std::vector<double> rb_a_, rb_rhs_, rb_ap_;  ///< a_N, b - V grad p and a_P packed in colour order
  std::vector<std::int32_t> rbpos_;            ///< compact cell -> its position in colour order
  std::vector<std::int32_t> bfirst_;           ///< per cell: its first boundary face
  Index nred_ = 0;
  bool par_ = false;  ///< m_ >= parallel_min_cells: OpenMP in the loops of step()
  int eps_same_steps_ = 0;  ///< consecutive steps (this one included) that found eps = eps^old

  std::vector<double> eps_, eps_old_, eps_oo_, ksl_, p_grid_;
  Vec3Field us_, force_;

  SevenPointMatrix pmat_;
  PressureSolve psolve_;
  CellGradients grads_;  ///< the Gauss and the queries' gradients of p

  /// The query fields (padded, with ghosts), computed lazily (update_cell_fields, query).
  mutable Vec3Field uc_, gq_, vort_, dudt_, lapu_;
  double query_dt_ = 0.0;
  DerivedQueries derived_{};  ///< the derived query fields kept up to date
  bool gradp_current_ = false;  ///< gradp_ is the Gauss gradient of the present p_
  double rate_ = 0.0;           ///< max_cell_rate() of the present phi_ when rate_valid_
  bool rate_valid_ = false;
  /// Copyable ready flag and lock: a copy of the solver recomputes its query fields on first use.
  struct QueryState {
    mutable std::atomic<bool> ready{false};
    mutable std::mutex mutex;
    QueryState() = default;
    QueryState(const QueryState&) noexcept {}
    QueryState& operator=(const QueryState&) noexcept {
      ready.store(false, std::memory_order_release);
      return *this;
    }
  };
  QueryState query_state_;
  GhostLayer ghosts_;
};

static_assert(FluidSolver<CollocatedPiso> && PressureGradientQuery<CollocatedPiso> && ViscousStressQuery<CollocatedPiso> && PressureMeaning<CollocatedPiso>);

}  // namespace cfddem::fluid
#include <cfddem/fluid/cartesian/collocated_piso_state_io.hpp>  // the definitions of save_state / load_state

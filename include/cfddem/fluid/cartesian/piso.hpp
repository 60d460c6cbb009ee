// SPDX-License-Identifier: MIT
/// @file piso.hpp  The reference fluid solver: volume-averaged incompressible PISO on a staggered
/// (MAC) Cartesian grid of cubic cells with blocked (solid) cells.
///
/// Equations (docs/reference.md 8.3 and 12), interstitial velocity U, kinematic pressure p, fluid fraction eps:
///   continuity   d eps/dt + div(eps U) = 0
///   model A      eps dU/dt + eps (U.grad) U = -eps grad p + div(eps nu grad U) + Ksl/rho (Us - U) + f/rho
///   model B      the same with -grad p and div(nu grad U).
/// With eps = 1, Ksl = 0, f = 0 it is the plain Navier-Stokes solver.
///
/// Discretisation (docs/fluid.md says why):
/// - staggered MAC grid: p at cell centres, each velocity component on the faces normal to it, so
///   the discrete divergence of the corrected velocity is the pressure equation's residual and no
///   Rhie-Chow interpolation (nor its time-step dependence of the steady state) is needed;
/// - implicit Euler in time; convection in the non-conservative form div(phi U) - U div(phi) with
///   upwind (default) or, by deferred correction, a bounded second-order van Leer TVD scheme or the
///   unlimited second-order upwind (convection.hpp); central
///   Laplacian; Ksl implicit on the diagonal;
/// - walls: tangential velocity through a ghost value. The half-cell closure u_g = -u_P is first
///   order in the wall gradient; the default quadratic closure u_g = -2 u_P + u_PP / 3 (through the
///   wall value 0 and the two first nodes) is second order and keeps the matrix an M-matrix;
/// - PISO: momentum predictor (red-black Gauss-Seidel sweeps), then n_correctors pressure
///   corrections, each solving div(eps^2 r_A grad p) = div(eps H) + d eps/dt (model A; eps r_A for B)
///   with conjugate gradients preconditioned by an aggregation-multigrid V-cycle (default) or
///   MIC(0), warm started; the last corrector solves to the divergence tolerance.
/// No allocation inside step(); OpenMP over faces and cells.
#pragma once

#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/fluid/boundary.hpp>
#include <cfddem/fluid/cartesian/cell_gradient.hpp>
#include <cfddem/fluid/cartesian/convection.hpp>
#include <cfddem/fluid/cartesian/padded_field.hpp>
#include <cfddem/fluid/cartesian/velocity_derivatives.hpp>
#include <cfddem/fluid/cartesian/void_fraction_rate.hpp>
#include <cfddem/fluid/cartesian/pressure_solve.hpp>
#include <cfddem/fluid/concepts.hpp>
#include <cfddem/fluid/grid.hpp>
#include <cfddem/fluid/inlet_profile.hpp>
#include <cfddem/geometry/scene.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cfddem::fluid {

/// Where the pressure and the viscous stress act (docs/reference.md 4.5).
enum class ModelType {
  A,  ///< -eps grad p, div(eps nu grad U); pressure equation coefficient eps^2 r_A
  B,  ///< -grad p, div(nu grad U); pressure equation coefficient eps r_A
};
/// Tangential-velocity closure at walls lying half a cell from the velocity node.
enum class WallClosure {
  half_cell,   ///< linear ghost u_g = -u_P (what OpenFOAM's cell-centred wall gradient amounts to)
  quadratic,   ///< quadratic ghost u_g = -2 u_P + u_PP / 3 (second order wall shear)
};

class Piso {
 public:
  static constexpr std::string_view name = "piso";
  static constexpr bool pressure_includes_hydrostatic = false;  ///< p is dynamic: the fluid carries no gravity
  struct Params {
    double cell_size = 0.0;        ///< cubic cell edge h [m]; every domain extent must be a multiple of it
    double nu = 1.002e-6;          ///< kinematic viscosity [m^2/s]
    double rho = 1000.0;           ///< density [kg/m^3]
    ModelType model = ModelType::A;
    Convection convection = Convection::upwind;
    WallClosure wall = WallClosure::quadratic;
    PressureSolver pressure_solver = PressureSolver::multigrid;
    int n_correctors = 2;          ///< PISO pressure corrections per step
    double max_courant = 10.0;     ///< user limit on the cell Courant number; step() refuses larger dt
    int momentum_max_sweeps = 40;  ///< Gauss-Seidel sweeps of the momentum predictor at most
    double momentum_tol = 1e-7;    ///< predictor stops when the largest change per sweep < tol * U_scale
    double pressure_tol = 2e-11;   ///< last corrector: largest cell divergence < tol * U_scale * h^2
    double pressure_rel_tol = 0.05;///< other correctors: residual reduction factor (OpenFOAM relTol)
    /// d eps/dt in continuity (void_fraction_rate.hpp): the particle flux div((1 - eps) U_s)
    /// (default; CFDEMcoupling's "a"), the finite difference ("b"; unstable for light beads at short
    /// coupling intervals, docs/stability.md), or none (CFDEMcoupling's default)
    VoidFractionRate void_fraction_rate = VoidFractionRate::particle_flux;
    int min_cells_across = 4;      ///< refuse inlets narrower than this many cells
    /// the queries' grad p and curl U as they are, or cellLimited (docs/fluid.md, "Cell-limited gradients")
    GradientLimiter gradient_limiter = GradientLimiter::none;
    double limiter_coefficient = 1.0;  ///< cellLimited's k in [0, 1]: 1 strict, 0 no limiting

    void validate() const {
      constexpr std::string_view o = "Piso::Params";
      validate_gradient_limiter(o, gradient_limiter, limiter_coefficient);
      require_positive(o, "cell_size", cell_size, "m");
      require_positive(o, "nu", nu, "m^2/s", "the viscosity must be positive");
      require_positive(o, "rho", rho, "kg/m^3");
      require_in_range(o, "n_correctors", n_correctors, "", 1, Bound::closed, 10, Bound::closed);
      require_positive(o, "max_courant", max_courant, "");
      require_in_range(o, "momentum_max_sweeps", momentum_max_sweeps, "", 1, Bound::closed, 1e4, Bound::closed);
      require_positive(o, "momentum_tol", momentum_tol, "");
      require_in_range(o, "pressure_tol", pressure_tol, "", 0.0, Bound::open, 1e-3, Bound::closed);
      require_in_range(o, "pressure_rel_tol", pressure_rel_tol, "", 0.0, Bound::closed, 1.0, Bound::open);
      require_in_range(o, "min_cells_across", min_cells_across, "", 1, Bound::closed, 1e6, Bound::closed);
    }
  };

  /// Builds the grid over @p scene (throws InvalidArgument for non-cubic cells, inlets narrower
  /// than min_cells_across, bad parameters). Scenes without an inlet (e.g. two outlets and a body
  /// force) are allowed; @p inlet is then ignored.
  Piso(const geometry::Scene& scene, const Inlet& inlet, const Params& p)
      : prm_((p.validate(), p)), grid_(scene, Grid::Params{p.cell_size}), inlet_(inlet) {
    if (std::find(scene.faces.begin(), scene.faces.end(), geometry::FaceKind::inlet) != scene.faces.end()) inlet.validate();
    setup_faces();
    setup_inlets();
    setup_active();
    setup_pressure();
    const Index nc = grid_.size();
    eps_.assign(static_cast<std::size_t>(nc), 1.0);
    eps_old_ = eps_;
    ksl_.assign(static_cast<std::size_t>(nc), 0.0);
    us_ = Vec3Field::Zero(3, nc);
    force_ = Vec3Field::Zero(3, nc);
    ucell_ = Vec3Field::Zero(3, nc);
    ccv_ = Vec3Field::Zero(3, nc);
    p_.assign(static_cast<std::size_t>(nc), 0.0);
    const Index np = (grid_.count(0) + 2) * (grid_.count(1) + 2) * (grid_.count(2) + 2);
    uc_ = Vec3Field::Zero(3, np);
    uc_old_ = uc_;
    gradp_ = uc_;
    vort_ = uc_;
    dudt_ = uc_;
    lapu_ = uc_;
    setup_ghosts();
    update_face_eps();
    apply_inlet(0.0);
    update_cell_fields(0.0);
  }

  // ---------------------------------------------------------------- FluidSolver interface
  [[nodiscard]] CellGridView cells() const noexcept { return grid_.view(); }
  /// The d eps/dt its continuity uses (Params::void_fraction_rate; read by the coupler's advice).
  [[nodiscard]] VoidFractionRate void_fraction_rate() const noexcept { return prm_.void_fraction_rate; }
  [[nodiscard]] const Grid& grid() const noexcept { return grid_; }
  [[nodiscard]] Index locate(const Vec3& x) const noexcept { return grid_.locate(x); }
  [[nodiscard]] Vec3 velocity_at(const Vec3& x) const noexcept { return trilinear(uc_, x); }
  [[nodiscard]] Vec3 pressure_gradient_at(const Vec3& x) const noexcept { return trilinear(gradp_, x); }
  [[nodiscard]] Vec3 vorticity_at(const Vec3& x) const noexcept { return trilinear(vort_, x); }
  [[nodiscard]] Vec3 acceleration_at(const Vec3& x) const noexcept { return trilinear(dudt_, x); }
  /// nu lap U at x [m/s^2] (fluid::ViscousStressQuery): 7-point Laplacian of the cell-centred U with
  /// the ghost values (mirrored at walls, i.e. the half-cell closure there), trilinear.
  [[nodiscard]] Vec3 viscous_stress_divergence_at(const Vec3& x) const noexcept { return prm_.nu * trilinear(lapu_, x); }
  /// Keeps only the derived fields @p q asks for (fluid::DerivedQueries; the coupler calls it with
  /// what its force models read); the others read NaN from now on.
  void set_derived_queries(const DerivedQueries& q) {
    derived_ = q;
    poison_unused(derived_, vort_, dudt_, lapu_);
    update_derived_fields();  // the fields switched on are valid at once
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

  /// Cell Courant number dt / h * max_cell (sum_faces |u_f|) / 2 of the current field.
  [[nodiscard]] double courant_number(double dt) const noexcept { return dt * max_cell_speed() / grid_.cell_size(); }
  /// Largest dt the user's max_courant allows for the current field (and the full inlet value).
  [[nodiscard]] double max_dt() const noexcept {
    const double s = std::max(max_cell_speed(), inlet_peak_);
    return s > 0.0 ? prm_.max_courant * grid_.cell_size() / s : INFINITY;
  }

  /// Advances one step of @p dt [s]. Throws InvalidArgument for dt <= 0 or above the Courant
  /// limit, NumericalError when a solve fails or the field is no longer finite.
  void step(double dt) {
    require_positive("Piso::step", "dt", dt, "s");
    const double co = dt * std::max(max_cell_speed(), inlet_peak_ * inlet_.ramp_factor(t_ + dt, ramp_time_)) /
                      grid_.cell_size();
    if (co > prm_.max_courant)
      throw InvalidArgument("Piso::step: dt = " + cfddem::detail::format_value(dt) + " s gives Courant number " +
                            cfddem::detail::format_value(co) + " above max_courant = " +
                            cfddem::detail::format_value(prm_.max_courant) + "; use dt <= " +
                            cfddem::detail::format_value(dt * prm_.max_courant / co) + " s or raise max_courant");
    const double t_new = t_ + dt;
    for (int d = 0; d < 3; ++d) std::copy(u_[d].begin(), u_[d].end(), uold_[d].begin());
    apply_inlet(t_new);
    update_face_eps();
    assemble_momentum(dt);
    last_sweeps_ = solve_momentum();
    build_pressure_matrix(dt);
    prepare_pressure_solver();
    const double us = velocity_scale();
    last_piters_ = 0;
    update_particle_flux();  // eps and U_s are fixed over the step: once for every corrector
    for (int corr = 0; corr < prm_.n_correctors; ++corr) {
      const bool final_corr = corr + 1 == prm_.n_correctors;
      compute_h();
      pressure_rhs(dt);
      const double abs_tol = prm_.pressure_tol * us * grid_.cell_size() * grid_.cell_size();
      last_piters_ += solve_pressure(abs_tol, final_corr ? 0.0 : prm_.pressure_rel_tol);
      scatter_pressure();
      correct_velocity(dt);
    }
    last_div_ = max_divergence(dt) / (us * grid_.cell_size() * grid_.cell_size());
    if (!std::isfinite(last_div_))
      throw NumericalError("Piso::step: non-finite field at step " + std::to_string(steps_ + 1) +
                           ", t = " + cfddem::detail::format_value(t_new) + " s");
    std::copy(eps_.begin(), eps_.end(), eps_old_.begin());
    t_ = t_new;
    ++steps_;
    update_cell_fields(dt);
  }

  // ---------------------------------------------------------------- state access
  /// Takes the current void fraction as the previous level too (no d eps/dt in the next step):
  /// call after setting the initial eps field.
  void initialize_void_fraction() {
    std::copy(eps_.begin(), eps_.end(), eps_old_.begin());
    update_face_eps();
  }
  /// Sets the velocity on every interior and outlet face from @p f (inlet faces keep the inlet
  /// value, walls 0); the pressure is left as is.
  void set_velocity(const std::function<Vec3(const Vec3&)>& f) {
    for (int d = 0; d < 3; ++d)
      for (Index i = 0; i < nf_[d]; ++i)
        if (kind_[d][static_cast<std::size_t>(i)] == active || kind_[d][static_cast<std::size_t>(i)] == outlet)
          u_[d][static_cast<std::size_t>(i)] = f(face_centre(d, i))[d];
    update_cell_fields(0.0);
  }
  /// Sets the kinematic pressure of every fluid cell from @p f (for tests of the queries).
  void set_pressure(const std::function<double(const Vec3&)>& f) {
    for (Index c = 0; c < grid_.size(); ++c)
      if (grid_.is_fluid(c)) p_[static_cast<std::size_t>(c)] = f(grid_.centre(c));
    for (Index c = 0; c < grid_.size(); ++c)
      if (cmap_[static_cast<std::size_t>(c)] >= 0) pc_[static_cast<std::size_t>(cmap_[static_cast<std::size_t>(c)])] = p_[static_cast<std::size_t>(c)];
    update_cell_fields(0.0);
  }
  /// Face velocities of component @p d (face (i,j,k) at i + (nx+1)(j + ny k) for d = 0, etc.).
  [[nodiscard]] std::span<const double> face_velocity(int d) const noexcept {
    return std::span<const double>(u_[d].data(), static_cast<std::size_t>(nf_[d]));
  }
  [[nodiscard]] std::array<Index, 3> face_counts(int d) const noexcept { return fdim_[d]; }
  /// Centre of face @p i of component @p d.
  [[nodiscard]] Vec3 face_centre(int d, Index i) const {
    const auto& fd = fdim_[d];
    const Index a = i % fd[0], b = (i / fd[0]) % fd[1], c = i / (fd[0] * fd[1]);
    Vec3 x = grid_.origin() + grid_.cell_size() * Vec3(double(a) + 0.5, double(b) + 0.5, double(c) + 0.5);
    x[d] -= 0.5 * grid_.cell_size();
    return x;
  }
  /// Whether face @p i of component @p d is an interior fluid face (solved).
  [[nodiscard]] bool face_is_interior(int d, Index i) const noexcept { return kind_[d][static_cast<std::size_t>(i)] == active; }
  /// Kinematic pressure per cell [m^2/s^2] (0 in blocked cells).
  [[nodiscard]] std::span<const double> pressure() const noexcept { return p_; }
  /// Cell-centred velocity of fluid cell @p c (average of its two faces per component).
  [[nodiscard]] Vec3 cell_velocity(Index c) const {
    const auto a = grid_.ijk(c);
    return uc_.col(pad(a[0], a[1], a[2]));
  }
  /// Largest cell divergence after the last step, relative to U_scale h^2.
  [[nodiscard]] double last_divergence() const noexcept { return last_div_; }
  [[nodiscard]] int last_pressure_iterations() const noexcept { return last_piters_; }
  /// Closed regions (no outlet) and the compatibility defect of the last solve (pressure_level.hpp).
  [[nodiscard]] const PressureLevel& pressure_level() const noexcept { return psolve_.level(); }
  [[nodiscard]] int last_momentum_sweeps() const noexcept { return last_sweeps_; }
  /// Inlet start-up time constant actually used [s] and the side of the (first) inlet rectangle [m].
  [[nodiscard]] double ramp_time() const noexcept { return ramp_time_; }
  [[nodiscard]] double inlet_width() const noexcept { return inlet_width_; }
  [[nodiscard]] const Params& params() const noexcept { return prm_; }
  void save_state(checkpoint::Writer& w) const;  ///< the state to / from section "fluid" (piso_state_io.hpp)
  void load_state(checkpoint::Reader& r);
  [[nodiscard]] std::uint64_t config_hash() const;  ///< what a saved state is valid with (grid, inlet, parameters)
  /// Volumetric flow through the inlet faces at the current time [m^3/s].
  [[nodiscard]] double inlet_flow() const noexcept {
    double q = 0.0;
    for (const auto& b : inlets_) q += u_[b.d][static_cast<std::size_t>(b.f)] * double(b.sign) * eps_[static_cast<std::size_t>(b.cell)];
    return q * grid_.cell_size() * grid_.cell_size();
  }
  /// The pressure system of the last corrector: matrix on the fluid cells (lexicographic order) and
  /// right-hand side (benchmark and solver-comparison hook).
  [[nodiscard]] const SevenPointMatrix& pressure_matrix() const noexcept { return pmat_; }
  [[nodiscard]] std::span<const double> pressure_rhs() const noexcept { return rhs_; }
  /// Flat grid index of each pressure unknown (the row order of pressure_matrix()).
  [[nodiscard]] std::span<const std::int32_t> pressure_cells() const noexcept { return cells_; }
  /// Assembles the pressure system of the current state without solving it (benchmark hook).
  void assemble_pressure_system(double dt) {
    assemble_momentum(dt);
    build_pressure_matrix(dt);
    compute_h();
    update_particle_flux();
    pressure_rhs(dt);
  }
  /// Solves only the pressure equation of the current state once (benchmark hook).
  int benchmark_pressure_solve(double dt) {
    std::fill(pc_.begin(), pc_.end(), 0.0);
    assemble_momentum(dt);
    build_pressure_matrix(dt);
    prepare_pressure_solver();
    compute_h();
    update_particle_flux();
    pressure_rhs(dt);
    const double h = grid_.cell_size();
    return solve_pressure(prm_.pressure_tol * velocity_scale() * h * h, 0.0);
  }

 private:
  enum : std::uint8_t { wall = 0, active = 1, inlet = 2, outlet = 3 };
  enum : std::uint8_t { nb_active = 0, nb_dirichlet = 1, nb_ghost_wall = 2, nb_zero_gradient = 3 };

  struct BoundaryFace {
    int d;
    Index f;      ///< face index in component d
    Index cell;   ///< the fluid cell it bounds
    int sign;     ///< +1 when the cell lies on the face's upper side (the face is a lower domain face)
    double base;  ///< inlet: full normal speed into the domain
    Index up;     ///< outlet: the cell's other face along d (-1 if not interior)
  };

  // ---- indexing helpers
  [[nodiscard]] Index fidx(int d, Index i, Index j, Index k) const noexcept { return i + fdim_[d][0] * (j + fdim_[d][1] * k); }
  [[nodiscard]] Index pad(Index i, Index j, Index k) const noexcept { return padded_index(grid_, i, j, k); }
  /// Face index (component a) of the lower (+0) or upper (+1) face of cell (i,j,k).
  [[nodiscard]] Index cell_face(int a, Index i, Index j, Index k, int upper) const noexcept {
    std::array<Index, 3> c{i, j, k};
    c[static_cast<std::size_t>(a)] += upper;
    return fidx(a, c[0], c[1], c[2]);
  }

  void setup_faces() {
    const auto n = grid_.counts();
    for (int d = 0; d < 3; ++d) {
      fdim_[d] = n;
      fdim_[d][static_cast<std::size_t>(d)] += 1;
      nf_[d] = fdim_[d][0] * fdim_[d][1] * fdim_[d][2];
      fstride_[d] = {1, fdim_[d][0], fdim_[d][0] * fdim_[d][1]};
      u_[d].assign(static_cast<std::size_t>(nf_[d] + 1), 0.0);  // last entry: a permanent 0 for missing neighbours
      uold_[d] = u_[d];
      hf_[d] = u_[d];
      epsf_[d].assign(static_cast<std::size_t>(nf_[d] + 1), 1.0);
      kind_[d].assign(static_cast<std::size_t>(nf_[d]), wall);
      for (Index k = 0; k < fdim_[d][2]; ++k)
        for (Index j = 0; j < fdim_[d][1]; ++j)
          for (Index i = 0; i < fdim_[d][0]; ++i) {
            std::array<Index, 3> hi{i, j, k}, lo{i, j, k};
            lo[static_cast<std::size_t>(d)] -= 1;
            const Index id = hi[static_cast<std::size_t>(d)];
            const bool lo_in = id >= 1, hi_in = id < n[static_cast<std::size_t>(d)];
            const bool lo_f = lo_in && grid_.is_fluid(lo[0], lo[1], lo[2]);
            const bool hi_f = hi_in && grid_.is_fluid(hi[0], hi[1], hi[2]);
            std::uint8_t kd = wall;
            if (lo_in && hi_in) {
              kd = (lo_f && hi_f) ? active : wall;
            } else if (!lo_in && hi_f) {
              kd = face_kind(grid_.scene().faces[static_cast<std::size_t>(2 * d)]);
            } else if (!hi_in && lo_f) {
              kd = face_kind(grid_.scene().faces[static_cast<std::size_t>(2 * d + 1)]);
            }
            const Index f = fidx(d, i, j, k);
            kind_[d][static_cast<std::size_t>(f)] = kd;
            if (kd == inlet || kd == outlet) {
              BoundaryFace b{d, f, lo_in ? grid_.index(lo[0], lo[1], lo[2]) : grid_.index(hi[0], hi[1], hi[2]),
                             lo_in ? -1 : +1, 0.0, -1};
              if (kd == outlet) {
                std::array<Index, 3> c = lo_in ? lo : hi;  // cell ijk; its other face along d
                const Index other = cell_face(d, c[0], c[1], c[2], lo_in ? 0 : 1);
                b.up = kind_face_is_interior(d, c, lo_in) ? other : -1;
                outlets_.push_back(b);
              } else {
                inlets_.push_back(b);
              }
            }
          }
    }
  }
  [[nodiscard]] bool kind_face_is_interior(int d, const std::array<Index, 3>& c, bool outlet_is_upper) const {
    // the cell's other face along d is interior when the neighbour beyond it is fluid
    std::array<Index, 3> nb = c;
    nb[static_cast<std::size_t>(d)] += outlet_is_upper ? -1 : 1;
    return grid_.is_fluid(nb[0], nb[1], nb[2]);
  }
  static std::uint8_t face_kind(geometry::FaceKind k) noexcept {
    switch (k) {
      case geometry::FaceKind::inlet: return inlet;
      case geometry::FaceKind::outlet: return outlet;
      default: return wall;
    }
  }

  void setup_inlets() {
    // open rectangle of each inlet domain face: bounding box of its inlet faces
    const double h = grid_.cell_size();
    std::array<Vec3, 6> lo, hi;
    std::array<bool, 6> any{};
    for (int s = 0; s < 6; ++s) {
      lo[static_cast<std::size_t>(s)] = Vec3::Constant(INFINITY);
      hi[static_cast<std::size_t>(s)] = Vec3::Constant(-INFINITY);
    }
    auto side_of = [](const BoundaryFace& b) { return 2 * b.d + (b.sign > 0 ? 0 : 1); };
    for (const auto& b : inlets_) {
      const auto s = static_cast<std::size_t>(side_of(b));
      const Vec3 x = face_centre(b.d, b.f);
      lo[s] = lo[s].cwiseMin(x - Vec3::Constant(0.5 * h));
      hi[s] = hi[s].cwiseMax(x + Vec3::Constant(0.5 * h));
      any[s] = true;
    }
    DuctProfile duct;
    bool first = true;
    for (int s = 0; s < 6; ++s) {
      const auto ss = static_cast<std::size_t>(s);
      if (!any[ss]) continue;
      const int d = s / 2;
      const int a1 = (d + 1) % 3, a2 = (d + 2) % 3;
      const double w1 = hi[ss][a1] - lo[ss][a1], w2 = hi[ss][a2] - lo[ss][a2];
      const double across = std::min(w1, w2) / h;
      if (across + 1e-9 < prm_.min_cells_across)
        throw InvalidArgument("Piso::Params: cell_size = " + cfddem::detail::format_value(h) + " m gives " +
                              cfddem::detail::format_value(std::round(across)) + " cells across the inlet, fewer than min_cells_across = " +
                              std::to_string(prm_.min_cells_across) + "; use a smaller cell_size");
      if (first) {
        inlet_width_ = std::min(w1, w2);
        first = false;
      }
      double sum = 0.0;
      int cnt = 0;
      for (auto& b : inlets_) {
        if (side_of(b) != s) continue;
        const Vec3 x = face_centre(b.d, b.f);
        double v = 0.0;
        switch (inlet_.shape) {
          case InletShape::fully_developed_duct:
            v = inlet_.u_mean * duct((x[a1] - lo[ss][a1]) / w1, (x[a2] - lo[ss][a2]) / w2);
            break;
          case InletShape::uniform: v = inlet_.u_mean; break;
          case InletShape::user: v = inlet_.user_profile(x); break;
        }
        b.base = v;
        sum += v;
        ++cnt;
      }
      if (inlet_.rescale_to_mean && inlet_.shape != InletShape::user && sum > 0.0) {
        const double scale = inlet_.u_mean * double(cnt) / sum;
        for (auto& b : inlets_)
          if (side_of(b) == s) b.base *= scale;
      }
    }
    inlet_peak_ = 0.0;
    for (const auto& b : inlets_) inlet_peak_ = std::max(inlet_peak_, std::abs(b.base));
    const double u_ref = inlet_.shape == InletShape::user ? inlet_peak_ : inlet_.u_mean;
    ramp_time_ = inlet_.ramp_time > 0.0 ? inlet_.ramp_time
                                        : (u_ref > 0.0 && inlet_width_ > 0.0 ? 25.0 * inlet_width_ / u_ref : 1.0);
  }

  void setup_active() {
    const auto n = grid_.counts();
    for (int d = 0; d < 3; ++d) {
      auto& act = act_[d];
      act.clear();
      std::vector<std::int32_t> black;
      for (Index k = 0; k < fdim_[d][2]; ++k)
        for (Index j = 0; j < fdim_[d][1]; ++j)
          for (Index i = 0; i < fdim_[d][0]; ++i) {
            const Index f = fidx(d, i, j, k);
            if (kind_[d][static_cast<std::size_t>(f)] != active) continue;
            ((i + j + k) % 2 == 0 ? act : black).push_back(static_cast<std::int32_t>(f));
          }
      nred_[d] = static_cast<Index>(act.size());
      act.insert(act.end(), black.begin(), black.end());
      const std::size_t na = act.size();
      cl_[d].resize(na);
      cu_[d].resize(na);
      nbr_[d].resize(6 * na);
      far_[d].resize(6 * na);
      ntype_[d].resize(6 * na);
      flux_[d].resize(12 * na);
      coef_[d].assign(6 * na, 0.0);
      ap_[d].assign(na, 0.0);
      b_[d].assign(na, 0.0);
      g_[d].assign(na, 0.0);
      for (std::size_t q = 0; q < na; ++q) {
        const Index f = act[q];
        const auto& fd = fdim_[d];
        const std::array<Index, 3> ix{f % fd[0], (f / fd[0]) % fd[1], f / (fd[0] * fd[1])};
        std::array<Index, 3> lo = ix;
        lo[static_cast<std::size_t>(d)] -= 1;
        cl_[d][q] = grid_.index(lo[0], lo[1], lo[2]);
        cu_[d][q] = grid_.index(ix[0], ix[1], ix[2]);
        for (int s = 0; s < 6; ++s) {
          const int a = s / 2, up = s % 2;
          const Index step = up ? 1 : -1;
          std::array<Index, 3> nx = ix;
          nx[static_cast<std::size_t>(a)] += step;
          const std::size_t qs = 6 * q + static_cast<std::size_t>(s);
          std::int32_t nbi = static_cast<std::int32_t>(nf_[d]);  // the permanent zero
          std::uint8_t t = nb_zero_gradient;
          const bool in_range = nx[static_cast<std::size_t>(a)] >= 0 && nx[static_cast<std::size_t>(a)] < fd[static_cast<std::size_t>(a)];
          if (a == d) {
            const Index nf = fidx(d, nx[0], nx[1], nx[2]);  // always in range for an interior face
            const auto kn = kind_[d][static_cast<std::size_t>(nf)];
            nbi = static_cast<std::int32_t>(nf);
            t = kn == active ? nb_active : (kn == outlet ? nb_zero_gradient : nb_dirichlet);
          } else if (in_range) {
            const Index nf = fidx(d, nx[0], nx[1], nx[2]);
            if (kind_[d][static_cast<std::size_t>(nf)] == active) {
              nbi = static_cast<std::int32_t>(nf);
              t = nb_active;
            } else {
              std::array<Index, 3> ln = lo, un = ix;
              ln[static_cast<std::size_t>(a)] += step;
              un[static_cast<std::size_t>(a)] += step;
              const int nfl = int(grid_.is_fluid(ln[0], ln[1], ln[2])) + int(grid_.is_fluid(un[0], un[1], un[2]));
              t = nfl == 0 ? nb_ghost_wall : nb_dirichlet;  // one fluid side: the node sits on the solid face (u = 0)
            }
          } else {
            const auto fk = grid_.scene().faces[static_cast<std::size_t>(2 * a + up)];
            t = fk == geometry::FaceKind::outlet ? nb_zero_gradient : nb_ghost_wall;
          }
          nbr_[d][qs] = nbi;
          ntype_[d][qs] = t;
          // the face beyond the neighbour (second-order upwinding when the flow comes from there)
          std::array<Index, 3> fx = nx;
          fx[static_cast<std::size_t>(a)] += step;
          const bool far_in = fx[static_cast<std::size_t>(a)] >= 0 && fx[static_cast<std::size_t>(a)] < fd[static_cast<std::size_t>(a)];
          far_[d][qs] = (t == nb_active && far_in) ? static_cast<std::int32_t>(fidx(d, fx[0], fx[1], fx[2])) : -1;
          // flux through this side of the control volume: two faces of component a
          std::int32_t f1, f2;
          if (a == d) {
            f1 = static_cast<std::int32_t>(f);
            f2 = static_cast<std::int32_t>(fidx(d, nx[0], nx[1], nx[2]));
          } else {
            f1 = static_cast<std::int32_t>(cell_face(a, lo[0], lo[1], lo[2], up));
            f2 = static_cast<std::int32_t>(cell_face(a, ix[0], ix[1], ix[2], up));
          }
          flux_[d][2 * qs] = f1;
          flux_[d][2 * qs + 1] = f2;
        }
      }
    }
    for (int d = 0; d < 3; ++d) {
      apos_[d].assign(static_cast<std::size_t>(nf_[d]), -1);
      for (std::size_t q = 0; q < act_[d].size(); ++q) apos_[d][static_cast<std::size_t>(act_[d][q])] = static_cast<std::int32_t>(q);
    }
    (void)n;
  }

  void setup_pressure() {
    const Index nc = grid_.size();
    cmap_.assign(static_cast<std::size_t>(nc), -1);
    Index m = 0;
    for (Index c = 0; c < nc; ++c)
      if (grid_.is_fluid(c)) cmap_[static_cast<std::size_t>(c)] = static_cast<std::int32_t>(m++);
    cells_.resize(static_cast<std::size_t>(m));
    for (Index c = 0; c < nc; ++c)
      if (cmap_[static_cast<std::size_t>(c)] >= 0) cells_[static_cast<std::size_t>(cmap_[static_cast<std::size_t>(c)])] = static_cast<std::int32_t>(c);
    pmat_.resize(m);
    rhs_.assign(static_cast<std::size_t>(m), 0.0);
    pc_.assign(static_cast<std::size_t>(m), 0.0);
    for (Index q = 0; q < m; ++q) {
      const auto a = grid_.ijk(cells_[static_cast<std::size_t>(q)]);
      for (int ax = 0; ax < 3; ++ax) {
        std::array<Index, 3> b = a;
        b[static_cast<std::size_t>(ax)] += 1;
        if (grid_.is_fluid(b[0], b[1], b[2]))
          pmat_.upper[static_cast<std::size_t>(3 * q + ax)] = cmap_[static_cast<std::size_t>(grid_.index(b[0], b[1], b[2]))];
      }
    }
    std::vector<std::array<Index, 3>> ijk(static_cast<std::size_t>(m));
    for (Index q = 0; q < m; ++q) ijk[static_cast<std::size_t>(q)] = grid_.ijk(cells_[static_cast<std::size_t>(q)]);
    std::vector<std::uint8_t> fixed(static_cast<std::size_t>(m), 0);  // outlets fix the pressure level
    for (const auto& b : outlets_) fixed[static_cast<std::size_t>(cmap_[static_cast<std::size_t>(b.cell)])] = 1;
    psolve_ = PressureSolve(prm_.pressure_solver, PcgMultigrid::Params{});
    psolve_.setup(ijk, pmat_, fixed);
    // the gradients of p (read from p_, indexed by grid cell): zero gradient on walls and inlets
    std::vector<SideKind> kinds(static_cast<std::size_t>(6 * m), SideKind::zero_gradient);
    std::vector<std::int32_t> nb(static_cast<std::size_t>(6 * m));
    for (Index q = 0; q < m; ++q)
      for (int s = 0; s < 6; ++s) {
        const auto a = grid_.ijk(cells_[static_cast<std::size_t>(q)]);
        const auto k = kind_[static_cast<std::size_t>(s / 2)][static_cast<std::size_t>(cell_face(s / 2, a[0], a[1], a[2], s & 1))];
        auto b = a;
        b[static_cast<std::size_t>(s / 2)] += s & 1 ? 1 : -1;
        const auto r = static_cast<std::size_t>(6 * q + s);
        nb[r] = k == active ? static_cast<std::int32_t>(grid_.index(b[0], b[1], b[2])) : cells_[static_cast<std::size_t>(q)];
        if (k == active || k == outlet) kinds[r] = k == active ? SideKind::interior : SideKind::fixed_zero;
      }
    grads_.setup(std::move(kinds), std::move(nb), grid_.cell_size(), prm_.gradient_limiter, prm_.limiter_coefficient);
  }

  void prepare_pressure_solver() { psolve_.prepare(pmat_); }
  int solve_pressure(double abs_tol, double rel_tol) { return psolve_.solve(pmat_, rhs_.data(), pc_.data(), abs_tol, rel_tol); }

  void apply_inlet(double t) {
    const double fct = inlet_.ramp_factor(t, ramp_time_);
    for (const auto& b : inlets_) u_[b.d][static_cast<std::size_t>(b.f)] = double(b.sign) * b.base * fct;
  }

  void update_face_eps() {
    for (int d = 0; d < 3; ++d) {
      const auto na = act_[d].size();
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(static_cast<Index>(na) >= parallel_min_work)
#endif
      for (std::size_t q = 0; q < na; ++q)
        epsf_[d][static_cast<std::size_t>(act_[d][q])] =
            0.5 * (eps_[static_cast<std::size_t>(cl_[d][q])] + eps_[static_cast<std::size_t>(cu_[d][q])]);
    }
    for (const auto& b : inlets_) epsf_[b.d][static_cast<std::size_t>(b.f)] = eps_[static_cast<std::size_t>(b.cell)];
    for (const auto& b : outlets_) epsf_[b.d][static_cast<std::size_t>(b.f)] = eps_[static_cast<std::size_t>(b.cell)];
  }

  void assemble_momentum(double dt) {
    const double h = grid_.cell_size(), vol = h * h * h, nu = prm_.nu, rho = prm_.rho;
    const bool model_a = prm_.model == ModelType::A;
    const bool quad = prm_.wall == WallClosure::quadratic;
    const bool tvd = uses_face_correction(prm_.convection);
    const bool colloc = prm_.convection == Convection::collocated_upwind;
    if (colloc) collocated_convection();
    for (int d = 0; d < 3; ++d) {
      const auto na = act_[d].size();
      const auto& ud = u_[d];
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(static_cast<Index>(na) >= parallel_min_work)
#endif
      for (std::size_t q = 0; q < na; ++q) {
        const auto f = static_cast<std::size_t>(act_[d][q]);
        const auto cl = static_cast<std::size_t>(cl_[d][q]), cu = static_cast<std::size_t>(cu_[d][q]);
        const double ef = epsf_[d][f];
        const double kk = 0.5 * (ksl_[cl] + ksl_[cu]) / rho;
        double ap = ef * vol / dt + kk * vol;
        double b = ef * vol / dt * uold_[d][f] + kk * vol * 0.5 * (us_(d, Index(cl)) + us_(d, Index(cu))) +
                   vol * 0.5 * (force_(d, Index(cl)) + force_(d, Index(cu))) / rho;
        double* cf = &coef_[d][6 * q];
        for (int s = 0; s < 6; ++s) cf[s] = 0.0;
        double cmac = 0.0;  // staggered upwind convection of the current field (collocated option)
        for (int s = 0; s < 6; ++s) {
          const int a = s / 2, up = s % 2;
          const std::size_t qs = 6 * q + static_cast<std::size_t>(s);
          const auto f1 = static_cast<std::size_t>(flux_[d][2 * qs]), f2 = static_cast<std::size_t>(flux_[d][2 * qs + 1]);
          const double sgn = up ? 1.0 : -1.0;
          const double F = sgn * 0.5 * (epsf_[a][f1] * u_[a][f1] + epsf_[a][f2] * u_[a][f2]) * h * h;  // outward
          double e_int = 1.0;
          if (model_a) {
            if (a == d) e_int = up ? eps_[cu] : eps_[cl];
            else e_int = ntype_[d][qs] == nb_active ? 0.5 * (ef + epsf_[d][static_cast<std::size_t>(nbr_[d][qs])]) : ef;
          }
          const double D = nu * e_int * h;
          const double in = std::max(-F, 0.0);
          switch (ntype_[d][qs]) {
            case nb_active: {
              cf[s] += D + in;
              ap += D + in;
              cmac += in * (ud[f] - ud[static_cast<std::size_t>(nbr_[d][qs])]);
              if (tvd) b -= F * (tvd_face(d, q, s, F) - (F >= 0.0 ? ud[f] : ud[static_cast<std::size_t>(nbr_[d][qs])]));
              break;
            }
            case nb_dirichlet:
              ap += D + in;
              b += (D + in) * ud[static_cast<std::size_t>(nbr_[d][qs])];
              cmac += in * (ud[f] - ud[static_cast<std::size_t>(nbr_[d][qs])]);
              break;
            case nb_ghost_wall: {
              ap += in;  // inflow through an inlet plane carries tangential velocity 0
              cmac += in * ud[f];
              const int so = s ^ 1;
              if (quad && ntype_[d][6 * q + static_cast<std::size_t>(so)] == nb_active) {
                ap += 3.0 * D;
                cf[so] += D / 3.0;
              } else {
                ap += 2.0 * D;
              }
              break;
            }
            default: break;
          }
        }
        if (colloc) b -= 0.5 * (ccv_(d, Index(cl)) + ccv_(d, Index(cu))) - cmac;
        ap_[d][q] = ap;
        b_[d][q] = b;
        g_[d][q] = (model_a ? ef : 1.0) * h * h;
      }
    }
  }

  /// Collocated Gauss-upwind convection per fluid cell (Convection::collocated_upwind), in flux
  /// units [m^4/s^2]: C_P = sum over the cell's inflow faces of |F| (U_P - U_nb), with U the
  /// cell-centred velocity (mean of the two faces per component), F = eps_f u_f h^2 the MAC face
  /// flux, U_nb the neighbour cell's U, the inlet face's velocity (normal component; tangential 0)
  /// or U_P across an outlet (zero gradient). Walls carry no flux.
  void collocated_convection() {
    const double h2 = grid_.cell_size() * grid_.cell_size();
    const Index m = static_cast<Index>(cells_.size());
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(static_cast<Index>(m) >= parallel_min_work)
#endif
    for (Index q = 0; q < m; ++q) {
      const auto c = cells_[static_cast<std::size_t>(q)];
      const auto a = grid_.ijk(c);
      for (int d = 0; d < 3; ++d)
        ucell_(d, c) = 0.5 * (u_[d][static_cast<std::size_t>(cell_face(d, a[0], a[1], a[2], 0))] +
                              u_[d][static_cast<std::size_t>(cell_face(d, a[0], a[1], a[2], 1))]);
    }
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(static_cast<Index>(m) >= parallel_min_work)
#endif
    for (Index q = 0; q < m; ++q) {
      const auto c = cells_[static_cast<std::size_t>(q)];
      const auto a = grid_.ijk(c);
      Vec3 acc = Vec3::Zero();
      const Vec3 up = ucell_.col(c);
      for (int d = 0; d < 3; ++d)
        for (int side = 0; side < 2; ++side) {
          const auto f = static_cast<std::size_t>(cell_face(d, a[0], a[1], a[2], side));
          const double fout = (side ? 1.0 : -1.0) * epsf_[d][f] * u_[d][f] * h2;
          if (fout >= 0.0) continue;
          const auto k = kind_[d][f];
          Vec3 un = up;
          if (k == active) {
            std::array<Index, 3> b = a;
            b[static_cast<std::size_t>(d)] += side ? 1 : -1;
            un = ucell_.col(grid_.index(b[0], b[1], b[2]));
          } else if (k == inlet) {
            un = Vec3::Zero();
            un[d] = u_[d][f];
          }
          acc += -fout * (up - un);
        }
      ccv_.col(c) = acc;
    }
  }

  /// Higher-order face value for side s of active face q (deferred-correction target, convection.hpp).
  [[nodiscard]] double tvd_face(int d, std::size_t q, int s, double F) const noexcept {
    const auto& ud = u_[d];
    const std::size_t qs = 6 * q + static_cast<std::size_t>(s);
    const auto P = static_cast<std::size_t>(act_[d][q]);
    const auto N = static_cast<std::size_t>(nbr_[d][qs]);
    double uc, udn, uu;
    if (F >= 0.0) {  // from P towards N; far upwind: P's opposite neighbour, at a wall its half-cell mirror -uc
      uc = ud[P];
      udn = ud[N];
      const std::size_t qo = 6 * q + static_cast<std::size_t>(s ^ 1);
      const auto t = ntype_[d][qo];
      if (t == nb_active || t == nb_dirichlet) uu = ud[static_cast<std::size_t>(nbr_[d][qo])];
      else if (t == nb_ghost_wall) uu = -uc;
      else return uc;
    } else {
      uc = ud[N];
      udn = ud[P];
      const auto fa = far_[d][qs];
      if (fa < 0) return uc;
      uu = ud[static_cast<std::size_t>(fa)];
    }
    return corrected_face_value(prm_.convection, uu, uc, udn);
  }

  [[nodiscard]] double pressure_drop(int d, std::size_t q) const noexcept {
    return p_[static_cast<std::size_t>(cu_[d][q])] - p_[static_cast<std::size_t>(cl_[d][q])];
  }

  int solve_momentum() {
    const double tol = prm_.momentum_tol * velocity_scale();
    int sweep = 0;
    for (; sweep < prm_.momentum_max_sweeps;) {
      ++sweep;
      double change = 0.0;
      for (int d = 0; d < 3; ++d) {
        for (int colour = 0; colour < 2; ++colour) {
          const std::size_t q0 = colour == 0 ? 0 : static_cast<std::size_t>(nred_[d]);
          const std::size_t q1 = colour == 0 ? static_cast<std::size_t>(nred_[d]) : act_[d].size();
          auto& ud = u_[d];
#ifdef _OPENMP
#pragma omp parallel for reduction(max : change) schedule(static) if(static_cast<Index>(q1) >= parallel_min_work)
#endif
          for (std::size_t q = q0; q < q1; ++q) {
            const double* cf = &coef_[d][6 * q];
            const std::int32_t* nb = &nbr_[d][6 * q];
            double s = b_[d][q] - g_[d][q] * pressure_drop(d, q);
            for (int k = 0; k < 6; ++k) s += cf[k] * ud[static_cast<std::size_t>(nb[k])];
            const double v = s / ap_[d][q];
            const auto f = static_cast<std::size_t>(act_[d][q]);
            change = std::max(change, std::abs(v - ud[f]));
            ud[f] = v;
          }
        }
      }
      if (change <= tol) break;
    }
    return sweep;
  }

  void compute_h() {
    for (int d = 0; d < 3; ++d) {
      const auto na = act_[d].size();
      const auto& ud = u_[d];
      auto& hd = hf_[d];
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(static_cast<Index>(na) >= parallel_min_work)
#endif
      for (std::size_t q = 0; q < na; ++q) {
        const double* cf = &coef_[d][6 * q];
        const std::int32_t* nb = &nbr_[d][6 * q];
        double s = b_[d][q];
        for (int k = 0; k < 6; ++k) s += cf[k] * ud[static_cast<std::size_t>(nb[k])];
        hd[static_cast<std::size_t>(act_[d][q])] = s / ap_[d][q];
      }
    }
    for (const auto& b : inlets_) hf_[b.d][static_cast<std::size_t>(b.f)] = u_[b.d][static_cast<std::size_t>(b.f)];
    for (const auto& b : outlets_)
      hf_[b.d][static_cast<std::size_t>(b.f)] = b.up >= 0 ? hf_[b.d][static_cast<std::size_t>(b.up)] : u_[b.d][static_cast<std::size_t>(b.f)];
  }

  /// r_A-type coefficient (velocity change per unit pressure difference) of an outlet face.
  [[nodiscard]] double outlet_coefficient(const BoundaryFace& b, double dt) const noexcept {
    const double h = grid_.cell_size();
    if (b.up >= 0) {
      const auto q = static_cast<std::size_t>(pos_of(b.d, b.up));
      return 2.0 * g_[b.d][q] / ap_[b.d][q];
    }
    return 2.0 * dt / h;
  }
  /// Position of an interior face in the active list (setup-time map).
  [[nodiscard]] std::int32_t pos_of(int d, Index f) const noexcept { return apos_[d][static_cast<std::size_t>(f)]; }

  void build_pressure_matrix(double dt) {
    const double h = grid_.cell_size();
    std::fill(pmat_.diag.begin(), pmat_.diag.end(), 0.0);
    for (int d = 0; d < 3; ++d) {
      const auto na = act_[d].size();
      for (std::size_t q = 0; q < na; ++q) {
        const double k = epsf_[d][static_cast<std::size_t>(act_[d][q])] * h * h * g_[d][q] / ap_[d][q];
        const auto ml = static_cast<std::size_t>(cmap_[static_cast<std::size_t>(cl_[d][q])]);
        const auto mu = static_cast<std::size_t>(cmap_[static_cast<std::size_t>(cu_[d][q])]);
        pmat_.diag[ml] += k;
        pmat_.diag[mu] += k;
        pmat_.upper_coef[3 * ml + static_cast<std::size_t>(d)] = -k;
      }
    }
    for (const auto& b : outlets_) {
      const double k = epsf_[b.d][static_cast<std::size_t>(b.f)] * h * h * outlet_coefficient(b, dt);
      pmat_.diag[static_cast<std::size_t>(cmap_[static_cast<std::size_t>(b.cell)])] += k;
    }
  }

  /// sum over the faces of grid cell c of eps_f v_f, upper minus lower face along each axis: the
  /// cell's net superficial outflow per face area [m/s] for face velocities v.
  [[nodiscard]] double net_outflow(const std::array<std::vector<double>, 3>& v, Index c) const noexcept {
    const auto a = grid_.ijk(c);
    double s = 0.0;
    for (int d = 0; d < 3; ++d) {
      const auto fl = static_cast<std::size_t>(cell_face(d, a[0], a[1], a[2], 0));
      const auto fu = static_cast<std::size_t>(cell_face(d, a[0], a[1], a[2], 1));
      s += epsf_[d][fu] * v[d][fu] - epsf_[d][fl] * v[d][fl];
    }
    return s;
  }

  /// pflux_ = V d eps/dt from the particle flux (void_fraction_rate.hpp), for pressure_rhs and
  /// max_divergence of this step (nothing in the other modes).
  void update_particle_flux() {
    if (prm_.void_fraction_rate == VoidFractionRate::particle_flux)
      particle_flux_rate(cells(), eps_, us_, outlet_faces(grid_.scene()), pflux_);
  }

  void pressure_rhs(double dt) {
    const double h = grid_.cell_size();
    const Index m = static_cast<Index>(cells_.size());
    const VoidFractionRate mode = prm_.void_fraction_rate;
    const double vdt = h / dt;  // (eps - eps_old) h^3 / dt divided by h^2
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(static_cast<Index>(m) >= parallel_min_work)
#endif
    for (Index q = 0; q < m; ++q) {
      const auto c = static_cast<std::size_t>(cells_[static_cast<std::size_t>(q)]);
      double s = net_outflow(hf_, Index(c));
      if (mode == VoidFractionRate::finite_difference) s += (eps_[c] - eps_old_[c]) * vdt;
      else if (mode == VoidFractionRate::particle_flux) s += pflux_[c] / (h * h);
      rhs_[static_cast<std::size_t>(q)] = -s * h * h;
    }
  }

  void scatter_pressure() {
    const Index m = static_cast<Index>(cells_.size());
    for (Index q = 0; q < m; ++q) p_[static_cast<std::size_t>(cells_[static_cast<std::size_t>(q)])] = pc_[static_cast<std::size_t>(q)];
  }

  void correct_velocity(double dt) {
    for (int d = 0; d < 3; ++d) {
      const auto na = act_[d].size();
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(static_cast<Index>(na) >= parallel_min_work)
#endif
      for (std::size_t q = 0; q < na; ++q) {
        const auto f = static_cast<std::size_t>(act_[d][q]);
        u_[d][f] = hf_[d][f] - g_[d][q] / ap_[d][q] * pressure_drop(d, q);
      }
    }
    for (const auto& b : outlets_) {
      // outside value p = 0 half a cell beyond the cell centre
      const double pc = p_[static_cast<std::size_t>(b.cell)];
      u_[b.d][static_cast<std::size_t>(b.f)] = hf_[b.d][static_cast<std::size_t>(b.f)] - outlet_coefficient(b, dt) * double(b.sign) * pc;
    }
  }

  /// Largest |div| over fluid cells in flux units [m^3/s].
  [[nodiscard]] double max_divergence(double dt) const {
    const double h = grid_.cell_size();
    const Index m = static_cast<Index>(cells_.size());
    double mx = 0.0;
#ifdef _OPENMP
#pragma omp parallel for reduction(max : mx) schedule(static) if(static_cast<Index>(m) >= parallel_min_work)
#endif
    for (Index q = 0; q < m; ++q) {
      const auto c = static_cast<std::size_t>(cells_[static_cast<std::size_t>(q)]);
      double s = net_outflow(u_, Index(c));
      s *= h * h;
      if (prm_.void_fraction_rate == VoidFractionRate::finite_difference) s += (eps_[c] - eps_old_[c]) * h * h * h / dt;
      else if (prm_.void_fraction_rate == VoidFractionRate::particle_flux) s += pflux_[c];  // of this step's rhs
      mx = std::max(mx, std::abs(s));
    }
    return mx;
  }

  [[nodiscard]] double velocity_scale() const noexcept {
    double s = inlet_peak_ * inlet_.ramp_factor(t_, ramp_time_);
    for (int d = 0; d < 3; ++d)
      for (std::size_t q = 0; q < act_[d].size(); ++q) s = std::max(s, std::abs(u_[d][static_cast<std::size_t>(act_[d][q])]));
    return s > 0.0 ? s : 1.0;
  }

  [[nodiscard]] double max_cell_speed() const noexcept {
    const Index m = static_cast<Index>(cells_.size());
    double mx = 0.0;
    for (Index q = 0; q < m; ++q) {
      const auto a = grid_.ijk(cells_[static_cast<std::size_t>(q)]);
      double s = 0.0;
      for (int d = 0; d < 3; ++d)
        s += std::abs(u_[d][static_cast<std::size_t>(cell_face(d, a[0], a[1], a[2], 0))]) +
             std::abs(u_[d][static_cast<std::size_t>(cell_face(d, a[0], a[1], a[2], 1))]);
      mx = std::max(mx, 0.5 * s);
    }
    return mx;
  }

  // ---- cell-centred fields for the point queries
  void update_cell_fields(double dt) {
    std::swap(uc_, uc_old_);
    const Index nc = grid_.size();
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(static_cast<Index>(nc) >= parallel_min_work)
#endif
    for (Index c = 0; c < nc; ++c) {
      if (!grid_.is_fluid(c)) continue;
      const auto a = grid_.ijk(c);
      const Index pc = pad(a[0], a[1], a[2]);
      for (int d = 0; d < 3; ++d) {
        const auto fl = static_cast<std::size_t>(cell_face(d, a[0], a[1], a[2], 0));
        const auto fu = static_cast<std::size_t>(cell_face(d, a[0], a[1], a[2], 1));
        uc_(d, pc) = 0.5 * (u_[d][fl] + u_[d][fu]);
      }
      gradp_.col(pc) = grads_.face_difference(p_.data(), static_cast<std::size_t>(cmap_[static_cast<std::size_t>(c)]), static_cast<std::size_t>(c));
    }
    fill_ghosts(uc_, true);
    fill_ghosts(gradp_, false);
    derived_dt_ = dt;
    update_derived_fields();
  }
  /// Vorticity, DU/Dt and nu lap U from uc_ (and uc_old_ over the last step's dt), those that
  /// derived_ asks for (velocity_derivatives.hpp).
  void update_derived_fields() {
    if (!derived_.any()) return;  // no query reads them (set_derived_queries)
    const double dt = derived_dt_;
    const Index nc = grid_.size();
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if(static_cast<Index>(nc) >= parallel_min_work)
#endif
    for (Index c = 0; c < nc; ++c) {
      if (!grid_.is_fluid(c)) continue;
      const auto a = grid_.ijk(c);
      const Index pc = pad(a[0], a[1], a[2]);
      velocity_derivatives_at(grid_, a, pc, uc_, uc_old_.col(pc), dt, derived_, prm_.gradient_limiter, prm_.limiter_coefficient,
                              vort_, dudt_, lapu_);
    }
    if (derived_.vorticity) fill_ghosts(vort_, false);
    if (derived_.acceleration) fill_ghosts(dudt_, false);
    if (derived_.laplacian) fill_ghosts(lapu_, false);
  }

  /// The ghost layer of the query fields (padded_field.hpp): the inlet value behind a fluid cell
  /// is that of its inlet face.
  void setup_ghosts() {
    ghosts_.build(grid_, [&](const std::array<Index, 3>& b, int d, int upper) { return cell_face(d, b[0], b[1], b[2], upper); });
  }

  void fill_ghosts(Vec3Field& fld, bool velocity) const {
    ghosts_.fill(fld, velocity, [&](Index f, int axis) {
      Vec3 ub = Vec3::Zero();
      ub[axis] = u_[static_cast<std::size_t>(axis)][static_cast<std::size_t>(f)];
      return ub;
    });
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

  std::array<std::array<Index, 3>, 3> fdim_{}, fstride_{};
  std::array<Index, 3> nf_{};
  std::array<std::vector<double>, 3> u_, uold_, hf_, epsf_;
  std::array<std::vector<std::uint8_t>, 3> kind_;
  std::vector<BoundaryFace> inlets_, outlets_;

  std::array<std::vector<std::int32_t>, 3> act_, cl_, cu_, nbr_, far_, flux_, apos_;
  std::array<Index, 3> nred_{};
  std::array<std::vector<std::uint8_t>, 3> ntype_;
  std::array<std::vector<double>, 3> coef_, ap_, b_, g_;

  std::vector<double> eps_, eps_old_, ksl_, p_;
  std::vector<double> pflux_;  ///< particle_flux_rate's per-cell result, V d eps/dt [m^3/s] (update_particle_flux)
  Vec3Field us_, force_;
  Vec3Field ucell_, ccv_;  ///< collocated_upwind: cell-centred velocity and convection per cell

  std::vector<std::int32_t> cmap_, cells_;
  SevenPointMatrix pmat_;
  PressureSolve psolve_;
  std::vector<double> rhs_, pc_;

  Vec3Field uc_, uc_old_, gradp_, vort_, dudt_, lapu_;
  CellGradients grads_;  ///< the queries' gradient of p
  DerivedQueries derived_{};  ///< the derived query fields kept up to date
  double derived_dt_ = 0.0;   ///< the dt of the last update_cell_fields (DU/Dt's time term)
  GhostLayer ghosts_;
};

static_assert(FluidSolver<Piso> && PressureGradientQuery<Piso> && ViscousStressQuery<Piso> && PressureMeaning<Piso>);

}  // namespace cfddem::fluid
#include <cfddem/fluid/cartesian/piso_state_io.hpp>  // the definitions of save_state / load_state

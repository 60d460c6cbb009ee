// SPDX-License-Identifier: MIT
/// @file undisturbed_velocity.hpp  Undisturbed-velocity corrections: estimates of the fluid velocity
/// (and pressure gradient) a particle would see without its own disturbance, subtracted from the
/// interpolated fields before the force laws are evaluated (the laws assume the undisturbed flow).
///
/// In two-way coupled unresolved CFD-DEM a particle's reaction force accelerates the fluid of the
/// cells it sits in, so the interpolated fluid velocity contains the particle's own wake; the slip and
/// the drag come out too small and a settling sphere falls too fast, more so the larger d_p / dx.
#pragma once

#include <cfddem/core/constants.hpp>
#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/core/remap_blocks.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <span>
#include <string_view>
#include <vector>

namespace cfddem::correction {

/// What a correction is told once per coupling step (before any particle call).
struct Context {
  double rho_f = 1000.0;  ///< fluid density [kg/m^3]
  double nu = 1e-6;       ///< kinematic viscosity [m^2/s]
  double h = 1e-3;        ///< cell size [m]
  double dt = 1e-4;       ///< coupling step [s]
  double time = 0.0;      ///< fluid time at which the interpolated velocities hold [s]
};

/// What the coupler tells a correction about one particle at the coupling instant.
struct ParticleState {
  Vec3 relative_velocity = Vec3::Zero();  ///< v_p - u_interpolated [m/s]
  double volume = 0.0;                    ///< particle volume [m^3]
  double eps_f = 1.0;                     ///< fluid fraction at the particle [-]
};

/// An undisturbed-velocity correction. The coupler calls, per coupling step: remap(old_index_of_new)
/// if the DEM's particle indices changed since the last step (reordering, removal, insertion: the
/// correction moves its per-particle memory; -1 marks a new particle); begin(ctx, n) once; then per
/// particle p (in any order, possibly from several threads for distinct p): self_velocity(p, state),
/// self_pressure_gradient(p) (the part of the interpolated pressure gradient the particle's own
/// force made, for laws that read the pressure gradient), and after the forces record(p, J) with the
/// impulse J the particle gives the fluid during the coming fluid step.
///
/// Requirements (one per line):
template <class C>
concept UndisturbedVelocityCorrection = requires(C c, const Context& ctx, Index n, Index p, const ParticleState& st,
                                                 const Vec3& v, std::span<const Index> old_index_of_new) {
  { C::name } -> std::convertible_to<std::string_view>;  // for logs and output headers
  { c.remap(old_index_of_new) };                          // particle i was old_index_of_new[i] (-1: new)
  { c.begin(ctx, n) };                                    // new coupling step with n particles (may size storage)
  { c.self_velocity(p, st) } -> std::same_as<Vec3>;       // estimated self-induced velocity at p [m/s]
  { c.self_pressure_gradient(p) } -> std::same_as<Vec3>;  // estimated self-induced grad p at p [Pa/m]
  { c.record(p, v) };                                     // impulse [N s] p gives the fluid in the coming step
};
/// A correction that does nothing declares is_noop; the coupler removes its calls at compile time.
template <class C> inline constexpr bool is_noop_v = requires { requires C::is_noop; };

/// No correction (the default): the interpolated velocity is used as is.
struct None {
  static constexpr std::string_view name = "none";
  static constexpr bool is_noop = true;
  void remap(std::span<const Index>) noexcept {}
  void begin(const Context&, Index) noexcept {}
  [[nodiscard]] Vec3 self_velocity(Index, const ParticleState&) const noexcept { return Vec3::Zero(); }
  [[nodiscard]] Vec3 self_pressure_gradient(Index) const noexcept { return Vec3::Zero(); }
  void record(Index, const Vec3&) noexcept {}
};
static_assert(UndisturbedVelocityCorrection<None>);

/// Velocity [m/s] at offset @p s from the centre of a Gaussian-regularised impulse @p J [N s] of
/// width @p sigma [m] in an incompressible fluid of density @p rho, after the pressure projection
/// (its solenoidal part). With g the Gaussian and psi the potential with lap psi = g,
///   u = (1/rho) [ (g - psi'/r) J - (psi'' - psi'/r) (rhat . J) rhat ],
///   psi'(r)  = erf(a r) / (4 pi r^2) - (2a/sqrt(pi)) exp(-a^2 r^2) / (4 pi r),           a = 1/(sqrt(2) sigma)
///   psi''(r) = (2a/sqrt(pi)) exp(-a^2 r^2) (2/r^2 + 2 a^2) / (4 pi) - 2 erf(a r) / (4 pi r^3).
/// At the centre u = (2/3) g(0) J / rho. Diffusion commutes with the projection, so the unsteady-Stokes
/// field of the impulse after a time tau is this field with sigma^2 -> sigma^2 + 2 nu tau.
[[nodiscard]] inline Vec3 regularised_impulse_velocity(const Vec3& J, const Vec3& s, double sigma, double rho) noexcept {
  const double r = s.norm();
  const double a = 1.0 / (std::sqrt(2.0) * sigma);
  const double g0 = 1.0 / (std::pow(2.0 * pi, 1.5) * sigma * sigma * sigma);
  if (a * r < 1e-3) return (2.0 / 3.0) * g0 / rho * J;
  const double ar = a * r, e = std::exp(-ar * ar), erf_ar = std::erf(ar);
  const double c = 2.0 * a / std::sqrt(pi);
  const double four_pi = 4.0 * pi;
  const double dpsi = erf_ar / (four_pi * r * r) - c * e / (four_pi * r);
  const double d2psi = c * e * (2.0 / (r * r) + 2.0 * a * a) / four_pi - 2.0 * erf_ar / (four_pi * r * r * r);
  const double g = g0 * e;
  const Vec3 rh = s / r;
  return ((g - dpsi / r) * J - (d2psi - dpsi / r) * rh.dot(J) * rh) / rho;
}

/// Self-induced velocity of a regularised point force, following Balachandar, Liu & Lakhote (2019,
/// J. Comput. Phys. 376, 160-185, "Self-induced velocity correction for improved drag estimation in
/// Euler-Lagrange point-particle simulations"): the disturbance a particle creates is the response
/// of the fluid to its own regularised force, so it can be computed from the particle's force history
/// and subtracted. Here each coupling step's reaction impulse J_k is a Gaussian blob of width
/// sigma_0 = sigma_over_h * h (the effective width of the spread-then-interpolate stencil), projected
/// to be divergence free and diffused by unsteady Stokes (sigma_k^2 = sigma_0^2 + 2 nu tau_k); the
/// particle has moved s_k relative to the fluid since it deposited J_k, and
///   u_self = sum_k u_blob(J_k, s_k, sigma_k)        (regularised_impulse_velocity)
/// over the deposits of the last `memory` seconds. For a particle at rest this sums to the steady
/// regularised Stokeslet u = sqrt(2/pi) F / (6 pi mu sigma_0) (the paper's Stokes limit); for a
/// moving particle it gives the swept-volume limit u ~ F / (rho sigma^2 |u_r|) at large cell Reynolds
/// numbers. What it approximates: convection of the wake by the flow is represented only by the
/// particle's motion relative to the local fluid (no Oseen wake asymmetry, no finite-Re fits of the
/// paper), the discrete solver's stencil is modelled by one Gaussian width, and void fraction is taken
/// as 1 in the fluid's inertia. The width: 0.4 h makes the blob's peak equal the mean of a one-cell
/// deposit ((2 pi)^(-3/2) sigma^-3 = h^-3); fluid::Piso's MAC grid averages the cell force onto the
/// two faces and back, which widens it along the force to about 0.76 h (variance h^2/12 + h^2/2). The
/// default 0.7 was set by comparing u_self with the disturbance the solver itself produces in a still
/// column (d/h = 0.5, fluid velocity at the particle, not the fall time); other fluid solvers need
/// their own value (docs/coupling.md). Cost: O(memory / dt) per particle per coupling step.
///
/// Volume displacement (`displacement`, off by default): the moving void fraction drives a
/// regularised potential dipole, -(1/3) V_p g(0) v_rel / eps_f at the particle. Measured against
/// fluid::Piso with the Divided void fraction (particle at the same place in its cell for every
/// d/dx), the solver's own velocity at the particle grows steadily with d/dx and shows no such
/// back-flow: with the term on, u_self at d/dx = 0.9 nearly vanishes while the solver's disturbance
/// is largest, so the term is kept only as an option (docs/coupling.md).
///
/// Self-induced pressure gradient: the pressure answers the force at once (incompressible), with
/// grad p equal to the irrotational part of the force density; for a Gaussian blob of total force F
/// that is g(0) F / 3 at its centre (by isotropy d_i d_j psi = delta_ij g / 3 there), with F the force
/// the particle gave the fluid over the last fluid step, i.e. the one the sampled pressure answers.
/// The width is pressure_sigma_over_h = sqrt(1/12 + 1/2) = 0.76: the MAC face averaging of
/// fluid::Piso along the force, not fitted. What it approximates: eps_f = 1 in the pressure
/// equation, no unsteady pressure of the displacement flow.
class RegularisedStokeslet {
 public:
  static constexpr std::string_view name = "regularised_stokeslet";
  struct Params {
    double sigma_over_h = 0.7;  ///< regularisation width / cell size [-] (fluid::Piso: 0.7)
    double memory = 1.0;        ///< deposits older than this are forgotten [s]
    bool displacement = false;  ///< include the volume-displacement flow (see above: off for Piso)
    bool pressure_gradient = true;         ///< also estimate the self-induced pressure gradient
    double pressure_sigma_over_h = 0.76;   ///< its blob width / cell size [-] (fluid::Piso: sqrt(7/12))
    void validate() const {
      require_in_range("RegularisedStokeslet::Params", "sigma_over_h", sigma_over_h, "", 0.05, Bound::closed, 5.0,
                       Bound::closed, "0.7 for fluid::Piso");
      require_positive("RegularisedStokeslet::Params", "memory", memory, "s",
                       "a few times the time a particle takes to cross a cell");
      require_in_range("RegularisedStokeslet::Params", "pressure_sigma_over_h", pressure_sigma_over_h, "", 0.05,
                       Bound::closed, 5.0, Bound::closed, "0.76 for fluid::Piso");
    }
  };
  RegularisedStokeslet() : RegularisedStokeslet(Params{}) {}
  explicit RegularisedStokeslet(const Params& p) : p_(p) { p_.validate(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }

  /// Moves each particle's memory to its new index (allocates; only when the DEM's indices changed).
  void remap(std::span<const Index> old_index_of_new) {
    if (m_ == 0) return;  // nothing recorded yet: begin() sizes the buffers
    const auto m = static_cast<std::size_t>(m_);
    remap_blocks(j_, 3 * m, old_index_of_new, 0.0);
    remap_blocks(xk_, 3 * m, old_index_of_new, 0.0);
    remap_blocks(tk_, m, old_index_of_new, -static_cast<double>(INFINITY));
    remap_blocks(x_, 3, old_index_of_new, 0.0);
    remap_blocks(f_last_, 3, old_index_of_new, 0.0);
    remap_blocks(head_, 1, old_index_of_new, Index{0});
    n_ = static_cast<Index>(old_index_of_new.size());
  }
  /// Sizes the ring buffers on the first call and when the coupling step changes (allocation only
  /// then). A change of n without a remap() before it resets every particle's memory.
  void begin(const Context& ctx, Index n) {
    ctx_ = ctx;
    const auto m = static_cast<Index>(std::ceil(p_.memory / ctx.dt - 1e-9)) + 1;
    if (n != n_ || m != m_) {
      n_ = n;
      m_ = m;
      const auto sz = static_cast<std::size_t>(n_ * m_);
      j_.assign(3 * sz, 0.0);
      xk_.assign(3 * sz, 0.0);
      tk_.assign(sz, -INFINITY);
      x_.assign(static_cast<std::size_t>(3 * n_), 0.0);
      f_last_.assign(static_cast<std::size_t>(3 * n_), 0.0);
      head_.assign(static_cast<std::size_t>(n_), 0);
    }
  }
  /// Moves particle p by dt * relative_velocity relative to the fluid and returns its self-induced
  /// velocity (wake of the past impulses plus, if on, the displacement flow).
  [[nodiscard]] Vec3 self_velocity(Index p, const ParticleState& st) noexcept {
    double* x = x_.data() + 3 * p;
    for (int a = 0; a < 3; ++a) x[a] += ctx_.dt * st.relative_velocity[a];
    const Vec3 xp(x[0], x[1], x[2]);
    const double s0 = p_.sigma_over_h * ctx_.h;
    Vec3 u = Vec3::Zero();
    if (p_.displacement) {
      const double g0 = 1.0 / (std::pow(2.0 * pi, 1.5) * s0 * s0 * s0);
      u -= (st.volume * g0 / (3.0 * st.eps_f)) * st.relative_velocity;
    }
    for (Index k = 0; k < m_; ++k) {
      const auto q = static_cast<std::size_t>(p * m_ + k);
      const double tau = ctx_.time - tk_[q];
      if (!(tau > 0.0) || tau > p_.memory) continue;  // not yet applied, empty (-inf) or forgotten
      const Vec3 J(j_[3 * q], j_[3 * q + 1], j_[3 * q + 2]);
      const Vec3 s = xp - Vec3(xk_[3 * q], xk_[3 * q + 1], xk_[3 * q + 2]);
      const double sigma = std::sqrt(s0 * s0 + 2.0 * ctx_.nu * tau);
      u += regularised_impulse_velocity(J, s, sigma, ctx_.rho_f);
    }
    return u;
  }
  /// Self-induced pressure gradient at particle p [Pa/m]: g(0) F / 3 of the blob of width
  /// pressure_sigma_over_h h, F the force p gave the fluid over the last fluid step (zero if off).
  [[nodiscard]] Vec3 self_pressure_gradient(Index p) const noexcept {
    if (!p_.pressure_gradient || f_last_.size() < static_cast<std::size_t>(3 * (p + 1))) return Vec3::Zero();
    const double s = p_.pressure_sigma_over_h * ctx_.h;
    const double g0 = 1.0 / (std::pow(2.0 * pi, 1.5) * s * s * s);
    const double* f = f_last_.data() + 3 * p;
    return (g0 / 3.0) * Vec3(f[0], f[1], f[2]);
  }
  /// Stores the impulse @p J [N s] particle p gives the fluid over the coming fluid step (applied at
  /// the step's middle, ctx.time + dt / 2, for the age of the blob).
  void record(Index p, const Vec3& J) noexcept {
    auto& h = head_[static_cast<std::size_t>(p)];
    const auto q = static_cast<std::size_t>(p * m_ + h);
    for (int a = 0; a < 3; ++a) {
      j_[3 * q + static_cast<std::size_t>(a)] = J[a];
      xk_[3 * q + static_cast<std::size_t>(a)] = x_[static_cast<std::size_t>(3 * p + a)];
    }
    for (int a = 0; a < 3; ++a) f_last_[static_cast<std::size_t>(3 * p + a)] = J[a] / ctx_.dt;
    tk_[q] = ctx_.time + 0.5 * ctx_.dt;
    h = (h + 1) % m_;
  }
  /// The per-particle memory to / from checkpoint section "correction" (docs/checkpoint.md).
  void save_state(checkpoint::Writer& w) const {
    w.begin_section("correction", "correction::RegularisedStokeslet", config_hash());
    w.put("sizes", std::vector<std::int64_t>{n_, m_});
    w.put("context", std::vector<double>{ctx_.rho_f, ctx_.nu, ctx_.h, ctx_.dt, ctx_.time});
    w.put("impulses", j_);
    w.put("impulse_positions", xk_);
    w.put("impulse_times", tk_);
    w.put("positions", x_);
    w.put("last_force", f_last_);
    w.put("ring_head", head_);
    w.end_section();
  }
  void load_state(checkpoint::Reader& r) {
    r.open_section("correction", "correction::RegularisedStokeslet", config_hash());
    const std::vector<std::int64_t> sz = r.get_vector<std::int64_t>("sizes");
    std::vector<double> ctx(5);
    r.get_into("context", std::span<double>(ctx));
    RegularisedStokeslet s = *this;
    s.j_ = r.get_vector<double>("impulses");
    s.xk_ = r.get_vector<double>("impulse_positions");
    s.tk_ = r.get_vector<double>("impulse_times");
    s.x_ = r.get_vector<double>("positions");
    s.f_last_ = r.get_vector<double>("last_force");
    s.head_ = r.get_vector<Index>("ring_head");
    r.close_section();
    require(sz.size() == 2, "checkpoint '" + r.source() + "'", "correction sizes must hold 2 values");
    s.n_ = sz[0];
    s.m_ = sz[1];
    const auto n = static_cast<std::size_t>(std::max<Index>(s.n_, 0)), m = static_cast<std::size_t>(s.m_);
    require(s.j_.size() == 3 * n * m && s.xk_.size() == 3 * n * m && s.tk_.size() == n * m && s.x_.size() == 3 * n &&
                s.f_last_.size() == 3 * n && s.head_.size() == n,
            "checkpoint '" + r.source() + "'", "the correction's arrays do not match its sizes");
    s.ctx_ = Context{ctx[0], ctx[1], ctx[2], ctx[3], ctx[4]};
    *this = std::move(s);
  }
  /// The parameters (what a saved memory is valid with).
  [[nodiscard]] std::uint64_t config_hash() const {
    checkpoint::ConfigHash h;
    h.add(p_.sigma_over_h).add(p_.memory).add(p_.displacement).add(p_.pressure_gradient).add(p_.pressure_sigma_over_h);
    return h.value();
  }

 private:
  Params p_;
  Context ctx_;
  Index n_ = -1, m_ = 0;
  std::vector<double> j_, xk_, tk_, x_, f_last_;
  std::vector<Index> head_;
};
static_assert(UndisturbedVelocityCorrection<RegularisedStokeslet>);

}  // namespace cfddem::correction

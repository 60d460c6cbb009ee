// SPDX-License-Identifier: MIT
/// @file observer.hpp  run(coupler, t_end, observer, stop) and the observers: a null observer that
/// costs nothing (odeint's null_observer: run() detects it and drops the call), a progress observer
/// (io::Progress: bar with elapsed time and ETA on a terminal, plain periodic lines otherwise), a CSV
/// time-series writer and a VTK series writer (.vtp particles with the coupling forces, .vtr fluid,
/// .pvd collections).
///
/// An observer is anything callable as obs(const Coupler&) after each coupling step (and once after
/// initialisation); declare `static constexpr bool is_noop = true` to be skipped at compile time.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/io/coupling_output.hpp>
#include <cfddem/io/grid_vtk.hpp>
#include <cfddem/io/particles_csv.hpp>
#include <cfddem/io/particles_vtk.hpp>
#include <cfddem/io/progress.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace cfddem::coupling {

template <class O> inline constexpr bool is_noop_observer_v = requires { requires std::remove_cvref_t<O>::is_noop; };

/// Does nothing; run() removes the call.
struct NullObserver {
  static constexpr bool is_noop = true;
  template <class C>
  void operator()(const C&) const noexcept {}
};
/// Never stops (run() removes the test).
struct NeverStop {
  static constexpr bool is_noop = true;
  template <class C>
  bool operator()(const C&) const noexcept { return false; }
};

/// Several observers called in order.
template <class... Os>
struct Observers {
  std::tuple<Os...> list;
  explicit Observers(Os... os) : list(std::move(os)...) {}
  template <class C>
  void operator()(const C& c) {
    std::apply([&](auto&... o) { (o(c), ...); }, list);
  }
};

/// What run() did.
struct RunResult {
  long steps = 0;         ///< coupling steps taken
  double time = 0.0;      ///< simulated time at the end [s]
  bool stopped = false;   ///< the stop predicate ended the run before t_end
};

/// Initialises @p c if needed and steps it until time() >= t_end (within 1e-9 of a step) or until
/// @p stop(c) returns true after a step; @p obs(c) is called after initialisation and after every
/// step. The user who wants to own the loop calls c.initialize(), c.max_dt(), c.step() instead.
template <class C, class Observer = NullObserver, class Stop = NeverStop>
RunResult run(C& c, double t_end, Observer&& obs = Observer{}, Stop&& stop = Stop{}) {
  RunResult r;
  if (!c.initialized()) {
    c.initialize();
    if constexpr (!is_noop_observer_v<Observer>) obs(std::as_const(c));
  }
  const long n0 = c.steps();
  while (c.time() < t_end - 1e-9 * c.dt()) {
    c.step();
    if constexpr (!is_noop_observer_v<Observer>) obs(std::as_const(c));
    if constexpr (!is_noop_observer_v<Stop>) {
      if (stop(std::as_const(c))) {
        r.stopped = true;
        break;
      }
    }
  }
  r.steps = c.steps() - n0;
  r.time = c.time();
  return r;
}

/// Progress of a run to t_end (bar with elapsed time and ETA on a terminal, lines every
/// line_every_percent otherwise), noting the particle count and the momentum balance.
class ProgressObserver {
 public:
  ProgressObserver(std::string label, double t_end, double line_every_percent = 10.0)
      : progress_(std::move(label), t_end, stderr, line_every_percent) {}
  template <class C>
  void operator()(const C& c) {
    char note[96];
    std::snprintf(note, sizeof note, "t = %.4g s, %lld particles", c.time(),
                  static_cast<long long>(c.dem().particle_count()));
    progress_.update(c.time(), note);
  }

 private:
  io::Progress progress_;
};

/// CSV time series: one row per tracked particle every `every` coupling steps with time, the
/// particle's stable DEM id, position, velocity, interpolated and corrected fluid velocity, drag
/// coefficient, then the coupling balance (particle and fluid forces, momentum error, volumes).
/// Particles are tracked by id (DemEngine::ids()), not by array index: the DEM may reorder its
/// particles (dem::Engine sorts them into cell order), and a row keeps following the same particle.
/// A tracked id that is not (or no longer) in the DEM writes no row.
class CsvTimeSeries {
 public:
  /// @p tracked_ids stable DEM ids (default: the particle with id 0). Throws InvalidArgument when
  /// @p path cannot be opened.
  explicit CsvTimeSeries(const std::string& path, std::vector<std::int64_t> tracked_ids = {0}, int every = 1)
      : f_(std::fopen(path.c_str(), "w")), tracked_(std::move(tracked_ids)), at_(tracked_.size(), -1),
        every_(every < 1 ? 1 : every) {
    if (f_ == nullptr) throw InvalidArgument("CsvTimeSeries: cannot open '" + path + "' for writing");
    std::fprintf(f_,
                 "time_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,ufx_m_s,ufy_m_s,ufz_m_s,uselfx_m_s,uselfy_m_s,"
                 "uselfz_m_s,beta_kg_s,particle_force_x_N,particle_force_y_N,particle_force_z_N,fluid_force_x_N,"
                 "fluid_force_y_N,fluid_force_z_N,momentum_error,particle_volume_m3,deposited_volume_m3\n");
  }
  CsvTimeSeries(const CsvTimeSeries&) = delete;
  CsvTimeSeries& operator=(const CsvTimeSeries&) = delete;
  CsvTimeSeries(CsvTimeSeries&& o) noexcept
      : f_(o.f_), tracked_(std::move(o.tracked_)), at_(std::move(o.at_)), every_(o.every_), calls_(o.calls_) {
    o.f_ = nullptr;
  }
  ~CsvTimeSeries() {
    if (f_) std::fclose(f_);
  }
  template <class C>
  void operator()(const C& c) {
    if (calls_++ % every_ != 0) return;
    const auto& b = c.balance();
    const Index n = static_cast<Index>(c.dem().particle_count());
    if (c.beta().size() != n) return;  // the coupler has not seen this particle set yet
    locate_(c.dem().ids(), n);
    for (std::size_t k = 0; k < tracked_.size(); ++k) {
      const Index p = at_[k];
      if (p < 0) continue;
      const Vec3 x = c.dem().positions().col(p), v = c.dem().velocities().col(p);
      const Vec3 uf = c.fluid_velocity().col(p), us = c.self_velocity().col(p);
      std::fprintf(f_, "%.10g,%lld,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.3g,%.8g,%.8g\n",
                   c.time(), static_cast<long long>(tracked_[k]), x[0], x[1], x[2], v[0], v[1], v[2], uf[0], uf[1],
                   uf[2], us[0], us[1], us[2], c.beta()[p], b.particle_force[0], b.particle_force[1],
                   b.particle_force[2], b.fluid_force[0], b.fluid_force[1], b.fluid_force[2], b.momentum_error(),
                   b.particle_volume, b.deposited_volume);
    }
  }

 private:
  /// at_[k] = the current index of tracked_[k], -1 when absent: the last indices are checked first
  /// (unchanged unless the DEM reordered, removed or inserted), then one scan over the ids.
  template <class Ids>
  void locate_(const Ids& ids_view, Index n) {
    const std::span<const std::int64_t> ids(ids_view);
    bool stale = false;
    for (std::size_t k = 0; k < tracked_.size(); ++k)
      stale = stale || at_[k] < 0 || at_[k] >= n || ids[static_cast<std::size_t>(at_[k])] != tracked_[k];
    if (!stale) return;
    std::fill(at_.begin(), at_.end(), Index{-1});
    for (Index i = 0; i < n; ++i)
      for (std::size_t k = 0; k < tracked_.size(); ++k)
        if (ids[static_cast<std::size_t>(i)] == tracked_[k]) at_[k] = i;
  }

  std::FILE* f_;
  std::vector<std::int64_t> tracked_;
  std::vector<Index> at_;
  int every_;
  long calls_ = 0;
};

/// VTK series for ParaView: every `every` coupling steps, particles as <dir>/<prefix>_particles_<k>.vtp
/// (id: the DEM's stable id, radius, velocity, omega, type when the DEM has them, and the coupling
/// arrays of io::coupled_particle_arrays: the fluid force per model, u_f, eps_f, beta) and, when the
/// fluid can be written by io::write_grid_vtr (grid(), cell_velocity(c), pressure(), ... as
/// fluid::Piso), the fluid as <prefix>_fluid_<k>.vtr with the coupler's U_s and f_particles;
/// <prefix>_particles.pvd and <prefix>_fluid.pvd collect them (rewritten after each write). The
/// files are XML (ParaView's .pvd reader takes no legacy .vtk), in @p encoding (docs/output.md).
class VtkSeries {
 public:
  VtkSeries(std::string dir, std::string prefix = "coupled", int every = 100,
            io::VtkEncoding encoding = io::VtkEncoding::ascii)
      : dir_(std::move(dir)), prefix_(std::move(prefix)), every_(every < 1 ? 1 : every), encoding_(encoding),
        particles_(dir_ + "/" + prefix_ + "_particles.pvd"), fluid_(dir_ + "/" + prefix_ + "_fluid.pvd") {}
  template <class C>
  void operator()(const C& c) {
    if (calls_++ % every_ != 0) return;
    const std::string k = std::to_string(written_);
    const std::string pf = prefix_ + "_particles_" + k + ".vtp";
    io::write_particles_vtp(dir_ + "/" + pf, io::dem_table(c.dem()), io::coupled_particle_arrays(c), encoding_);
    particles_.add(c.time(), pf);
    using F = std::remove_cvref_t<decltype(c.fluid())>;
    if constexpr (requires(const F& f) {
                    f.grid();
                    f.pressure();
                    f.cell_velocity(Index{0});
                  }) {
      const std::string ff = prefix_ + "_fluid_" + k + ".vtr";
      io::write_grid_vtr(dir_ + "/" + ff, c.fluid(), encoding_, io::coupled_cell_arrays(c));
      fluid_.add(c.time(), ff);
    }
    ++written_;
  }
  [[nodiscard]] long written() const noexcept { return written_; }

 private:
  std::string dir_, prefix_;
  int every_;
  io::VtkEncoding encoding_;
  io::PvdSeries particles_, fluid_;
  long calls_ = 0, written_ = 0;
};

}  // namespace cfddem::coupling

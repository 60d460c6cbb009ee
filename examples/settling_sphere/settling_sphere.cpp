// SPDX-License-Identifier: MIT
// settling_sphere: one 1.4 mm glass sphere released from rest in water and timed over 0.4 m
// (scenes/settling-sphere.md), the same scene as several policy sets:
//   ode                  the isolated-particle ODE for the same forces, RK4 at dt = 1e-5 s (the reference)
//   quiescent            Coupler<fluid::Quiescent, dem::Engine, ...>: one-way, no fluid solve
//   two_way_uncorrected  Coupler<fluid::Piso, dem::Engine, ...> in a column, per d/dx
//   two_way_corrected    the same with correction::RegularisedStokeslet
// plus a table of every drag law with and without virtual mass and history force (ODE and quiescent).
// With --dem liggghts the quiescent and two-way runs use dem::Liggghts (LIGGGHTS 3.8, docs/liggghts.md)
// instead of dem::Engine; the drag table (a comparison of force laws) stays on dem::Engine.
//
// Usage: settling_sphere [--out DIR] [--config FILE.json] [--dem engine|liggghts] [--checkpoint-every T]
//                        [--restart FILE] [key=value ...]                 (--help lists the keys)
// Checkpoints (docs/checkpoint.md): with --checkpoint-every T each coupled run writes DIR/<tag>.ckpt
// every T simulated seconds (its coupler state plus the fall record so far, a section of this
// program's own); --restart DIR/<tag>.ckpt continues that one coupled run (same configuration),
// next to the ODE reference, and skips the other coupled runs and the drag table.
// Outputs in DIR: summary.json, drag_table.csv, velocity_<name>.csv (time, distance, speed, 100 ms mean
// speed), fall_time_error.csv (the two-way fall-time error against d/dx, uncorrected and corrected),
// velocity.png, velocity_zoom.png and fall_time_error.png (gnuplot), plot.gp.
#include <cfddem/coupling.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/fluid/quiescent.hpp>
#include <cfddem/io/checkpoint.hpp>
#include <cfddem/io/omp_wait.hpp>
#include <cfddem/models.hpp>
#ifdef CFDDEM_WITH_LIGGGHTS
#include <cfddem/dem/liggghts.hpp>
#endif

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <variant>
#include <vector>

using namespace cfddem;
using json = nlohmann::json;

namespace {

/// Built-in defaults (the scene of settling-sphere.md; numerics chosen here).
json defaults() {
  return json{
      {"d", 1.4e-3},              // sphere diameter [m]
      {"rho_p", 2500.0},          // [kg/m^3]
      {"rho_f", 1000.0},          // [kg/m^3]
      {"nu", 1.002e-6},           // [m^2/s]
      {"g", 9.81},                // [m/s^2]
      {"fall_height", 0.4},       // timed fall [m]
      {"drag_law", "schiller_naumann"},  // for the ode / quiescent / two-way runs
      {"virtual_mass", false},
      {"history", false},
      {"dt_dem", 1e-5},           // [s]
      {"dt_fluid", 1e-3},         // coupling step [s]
      {"column_width", 0.0224},   // target column cross-section edge [m] (rounded to whole cells, >= 4)
      {"dpdx", {0.1, 0.3, 0.5, 0.7, 0.9}},
      {"two_way", true},
      {"corrected", true},
      {"sigma_over_h", 0.7},      // correction width (velocity)
      {"correct_pressure_gradient", true},  // the correction also removes the self-induced grad p
      {"pressure_tol", 1e-9},     // fluid::Piso last-corrector tolerance
      {"momentum_tol", 1e-6},
      {"drag_table", true},       // every drag law x virtual mass x history, ODE
      {"drag_table_quiescent", true},  // ... and the quiescent coupled run next to it
      {"plot", true},
  };
}

struct Setup {
  double d, rho_p, rho_f, nu, g, height, dt_dem, dt_fluid, width, sigma, ptol, mtol;
  bool correct_grad_p;
  Vec3 gravity() const { return Vec3(0.0, -g, 0.0); }
};

using DragChoice = std::variant<drag::Stokes, drag::SchillerNaumann, drag::DiFelice, drag::KochHillLadd, drag::Gidaspow,
                                drag::Beetstra>;

DragChoice drag_by_name(const std::string& n) {
  DragChoice out;
  bool found = false;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((std::variant_alternative_t<I, DragChoice>::name == n ? (out = std::variant_alternative_t<I, DragChoice>{}, found = true)
                                                           : false),
     ...);
  }(std::make_index_sequence<std::variant_size_v<DragChoice>>{});
  if (!found)
    throw InvalidArgument("settling_sphere: drag_law = '" + n +
                          "' is not one of stokes, schiller_naumann, di_felice, koch_hill_ladd, gidaspow, beetstra");
  return out;
}

/// The drag law chosen at run time (drag_law, and each row of the drag table) as ONE drag-law type:
/// every coupler of the program is then instantiated once for all six laws instead of once per law
/// (six times fewer Coupler types, most of the compile time: docs/compile_time.md). beta() and
/// validity() are the chosen law's own; the only run-time cost is one switch per particle evaluation.
struct ChosenDrag {
  static constexpr std::string_view name = "chosen_drag";
  DragChoice law;
  [[nodiscard]] double beta(const drag::DragInput& in) const noexcept {
    return std::visit([&](const auto& l) { return static_cast<double>(l.beta(in)); }, law);
  }
  [[nodiscard]] unsigned validity(const drag::DragInput& in) const noexcept {
    return std::visit(
        [&](const auto& l) -> unsigned {
          if constexpr (models::HasValidity<std::decay_t<decltype(l)>, drag::DragInput>) return l.validity(in);
          else return models::within_range;
        },
        law);
  }
};
static_assert(drag::DragLaw<ChosenDrag>);

std::string_view law_name(const DragChoice& law) {
  return std::visit([](const auto& l) { return std::string_view(std::decay_t<decltype(l)>::name); }, law);
}

/// One configuration's result.
struct Result {
  std::string name, drag_law;
  bool virtual_mass = false, history = false;
  double dpdx = NAN, dx = NAN, width = NAN;
  std::array<Index, 3> cells{0, 0, 0};
  coupling::FallMeasures m;
  double wall = 0.0;
  bool skipped = false;  ///< not run: --restart continues another configuration
};

/// --checkpoint-every and --restart (docs/checkpoint.md).
struct CheckpointControl {
  std::string dir;       ///< where DIR/<tag>.ckpt go
  double every = 0.0;    ///< simulated seconds between checkpoints (0: none)
  std::string restart;   ///< the checkpoint to continue ("" = every run from the start)
  bool restarted = false;  ///< a run matched --restart
};
CheckpointControl g_ckpt;

/// Whether the coupled run @p tag is to run (all of them, or the one --restart continues).
bool selected(const std::string& tag) {
  return g_ckpt.restart.empty() || std::filesystem::path(g_ckpt.restart).stem().string() == tag;
}

Result make_result(std::string name, std::string_view law, bool vm, bool history) {
  Result r;
  r.name = std::move(name);
  r.drag_law = std::string(law);
  r.virtual_mass = vm;
  r.history = history;
  return r;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

coupling::SettlingSetup ode_setup(const Setup& s, bool history) {
  coupling::SettlingSetup o;
  o.d = s.d;
  o.rho_p = s.rho_p;
  o.rho_f = s.rho_f;
  o.nu = s.nu;
  o.gravity = s.gravity();
  o.fall_height = s.height;
  o.history = history;
  return o;
}

geometry::Scene column(double h, int n, double height) {
  geometry::Scene sc;
  const int ny = static_cast<int>(std::ceil((height + 0.03) / h));
  sc.domain = geometry::Box{Vec3::Zero(), Vec3(n * h, ny * h, n * h)};
  sc.faces[3] = geometry::FaceKind::outlet;  // open water surface
  return sc;
}

dem::EngineParams dem_params(const Setup& s) {
  dem::EngineParams ep;
  ep.dt = s.dt_dem;
  ep.gravity = s.gravity();
  ep.skin = 0.25 * s.d;
  return ep;
}
// Soft glass (5 MPa): nothing touches before the sphere has fallen the timed height; the low
// modulus keeps the Rayleigh limit above dt_dem.
dem::MaterialTable dem_materials(const Setup& s) { return dem::MaterialTable({Material{s.rho_p, 5e6, 0.25}}); }

/// Places the sphere near the centre of the middle cell column, at the same place relative to the
/// grid for every d/dx (the disturbance depends on where the sphere sits in its cell; docs/coupling.md).
template <class Dem>
void place_sphere(Dem& e, const Setup& s, const geometry::Scene& sc, double h) {
  const Vec3 hi = sc.domain.hi;
  auto centre = [&](int a, double off) { return (static_cast<double>(std::lround(hi[a] / h) / 2) + 0.5 + off) * h; };
  e.add_particle(0, 0.5 * s.d, Vec3(centre(0, 0.13), hi[1] - 0.01, centre(2, 0.21)));
}

/// Runs a coupler until the sphere has fallen the timed height (from the --restart checkpoint when
/// it is this run's, @p tag), writing DIR/<tag>.ckpt every --checkpoint-every seconds.
template <class C>
coupling::FallMeasures fall(C& c, double height, const std::string& label, const std::string& tag) {
  double y0 = c.dem().positions()(1, 0);
  std::vector<double> t{0.0}, dist{0.0}, speed{0.0};
  // The fall record is this program's own state: a section next to the library's.
  const std::uint64_t record_hash = checkpoint::ConfigHash().add(height).add(tag).value();
  using DemT = std::decay_t<decltype(c.dem())>;
  constexpr bool can_checkpoint = checkpoint::Checkpointable<DemT>;
  if (!can_checkpoint && (!g_ckpt.restart.empty() || g_ckpt.every > 0.0))
    throw InvalidArgument("settling_sphere: --checkpoint-every and --restart need --dem engine (dem::Liggghts saves no state)");
  if (!g_ckpt.restart.empty()) {
    checkpoint::Reader r(g_ckpt.restart);
    if constexpr (can_checkpoint) c.load_state(r);
    r.open_section("fall_record", "settling_sphere::fall", record_hash);
    y0 = r.get<double>("release_height");
    t = r.get_vector<double>("time");
    dist = r.get_vector<double>("distance");
    speed = r.get_vector<double>("speed");
    r.close_section();
    r.finish();
    g_ckpt.restarted = true;
    std::fprintf(stderr, "settling_sphere: %s restarted from %s at t = %.4f s\n", label.c_str(), g_ckpt.restart.c_str(), c.time());
  } else {
    c.initialize();  // prints the time-step advice table
  }
  const std::filesystem::path ckpt = std::filesystem::path(g_ckpt.dir) / (tag + ".ckpt");
  double next = c.time() + g_ckpt.every;
  coupling::ProgressObserver progress(label, 1.1 * std::sqrt(2.0 * height / 9.81) + height / 0.15, 20.0);
  auto obs = [&](const auto& cc) {
    t.push_back(cc.time());
    dist.push_back(y0 - cc.dem().positions()(1, 0));
    speed.push_back(-cc.dem().velocities()(1, 0));
    progress(cc);
    if (g_ckpt.every > 0.0 && cc.time() >= next - 0.5 * cc.dt()) {
      checkpoint::Writer w;
      if constexpr (can_checkpoint) cc.save_state(w);
      w.begin_section("fall_record", "settling_sphere::fall", record_hash);
      w.put("release_height", y0);
      w.put("time", t);
      w.put("distance", dist);
      w.put("speed", speed);
      w.end_section();
      w.write_file(ckpt);
      next += g_ckpt.every;
    }
  };
  auto stop = [&](const auto& cc) { return y0 - cc.dem().positions()(1, 0) > height; };
  coupling::run(c, 100.0, obs, stop);
  return coupling::fall_measures(t, dist, speed, height);
}

std::string tag(const Result& r);  // (below)

template <bool VM>
using QuiescentForces =
    std::conditional_t<VM, coupling::ForceSet<ChosenDrag, force::PressureGradient<true>, force::VirtualMass>,
                       coupling::ForceSet<ChosenDrag, force::PressureGradient<true>>>;
template <bool VM>
using ColumnForces =
    std::conditional_t<VM, coupling::ForceSet<ChosenDrag, force::Buoyancy, force::PressureGradient<false>, force::VirtualMass>,
                       coupling::ForceSet<ChosenDrag, force::Buoyancy, force::PressureGradient<false>>>;

template <bool VM>
Result run_ode(const Setup& s, const DragChoice& law, bool history) {
  Result r = make_result("ode", law_name(law), VM, history);
  const auto t0 = std::chrono::steady_clock::now();
  r.m = coupling::settle_isolated(QuiescentForces<VM>(ChosenDrag{law}), ode_setup(s, history));
  r.wall = seconds_since(t0);
  return r;
}

template <bool VM, class Dem = dem::Engine<>>
Result run_quiescent(const Setup& s, const DragChoice& law, bool history) {
  Result r = make_result("quiescent", law_name(law), VM, history);
  const double h = 4.0 * s.d;
  const std::string tg = tag(r);
  if (!selected(tg)) {
    r.skipped = true;
    return r;
  }
  const auto sc = column(h, 4, s.height);
  const auto t0 = std::chrono::steady_clock::now();
  fluid::Quiescent::Params qp;
  qp.cell_size = h;
  qp.nu = s.nu;
  qp.rho = s.rho_f;
  qp.gravity = s.gravity();
  fluid::Quiescent fl(sc, qp);
  Dem eng(sc, dem_materials(s), dem_params(s));
  place_sphere(eng, s, sc, h);
  coupling::CouplerParams cp;
  cp.dt_fluid = std::min(s.dt_fluid, 5e-4);
  cp.history = history;
  cp.expected_slip = 0.2;
  cp.override_advice = true;
  coupling::Coupler<fluid::Quiescent, Dem, QuiescentForces<VM>> c(fl, eng, cp, QuiescentForces<VM>(ChosenDrag{law}));
  r.m = fall(c, s.height, "quiescent " + r.drag_law, tg);
  r.wall = seconds_since(t0);
  r.dpdx = s.d / h;
  r.dx = h;
  return r;
}

template <bool VM, class Correction, class Dem = dem::Engine<>>
Result run_two_way(const Setup& s, const DragChoice& law, double dpdx, bool history) {
  Result r = make_result(std::is_same_v<Correction, correction::None> ? "two_way_uncorrected" : "two_way_corrected",
                         law_name(law), VM, history);
  r.dpdx = dpdx;
  const std::string tg = tag(r);
  if (!selected(tg)) {
    r.skipped = true;
    return r;
  }
  const double h = s.d / dpdx;
  const int n = std::max(4, static_cast<int>(std::lround(s.width / h)));
  const auto sc = column(h, n, s.height);
  const auto t0 = std::chrono::steady_clock::now();
  fluid::Piso::Params pp;
  pp.cell_size = h;
  pp.nu = s.nu;
  pp.rho = s.rho_f;
  pp.pressure_tol = s.ptol;
  pp.momentum_tol = s.mtol;
  fluid::Piso fl(sc, fluid::Inlet{}, pp);
  Dem eng(sc, dem_materials(s), dem_params(s));
  place_sphere(eng, s, sc, h);
  coupling::CouplerParams cp;
  cp.dt_fluid = s.dt_fluid;
  cp.history = history;
  cp.expected_slip = 0.2;
  cp.override_advice = true;  // V_cell / V_p < 3 at d/dx > 0.8 is only warned by CFDEMcoupling's rule; shown in the table
  force::Buoyancy::Params bp;
  bp.gravity = s.gravity();
  using FS = ColumnForces<VM>;
  FS forces = [&] {
    if constexpr (VM) return FS(ChosenDrag{law}, force::Buoyancy(bp), {}, force::VirtualMass{});
    else return FS(ChosenDrag{law}, force::Buoyancy(bp), {});
  }();
  Correction corr = [&] {
    if constexpr (std::is_same_v<Correction, correction::RegularisedStokeslet>) {
      correction::RegularisedStokeslet::Params p;
      p.sigma_over_h = s.sigma;
      p.pressure_gradient = s.correct_grad_p;
      return correction::RegularisedStokeslet(p);
    } else {
      return Correction{};
    }
  }();
  coupling::Coupler<fluid::Piso, Dem, FS, void_fraction::Divided, smoothing::None, coupling::ImplicitCoupling,
                    Correction>
      c(fl, eng, cp, forces, {}, {}, corr);
  char label[64];
  std::snprintf(label, sizeof label, "%s d/dx %.2f", r.name.c_str(), dpdx);
  r.m = fall(c, s.height, label, tg);
  r.wall = seconds_since(t0);
  r.dpdx = dpdx;
  r.dx = h;
  r.width = n * h;
  r.cells = fl.grid().counts();
  return r;
}

json to_json(const Result& r, double ode_fall) {
  json j{{"name", r.name},
         {"drag_law", r.drag_law},
         {"virtual_mass", r.virtual_mass},
         {"history", r.history},
         {"dp_over_dx", std::isfinite(r.dpdx) ? json(r.dpdx) : json(nullptr)},
         {"fall_time_s", r.m.fall_time},
         {"terminal_velocity_m_s", r.m.terminal_velocity},
         {"time_to_99pct_s", r.m.time_to_99pct},
         {"wall_time_s", r.wall},
         {"fall_time_error_vs_ode_pct", 100.0 * (r.m.fall_time / ode_fall - 1.0)}};
  if (std::isfinite(r.width)) {
    j["column"] = json{{"width_m", r.width}, {"dx_m", r.dx}, {"cells", {r.cells[0], r.cells[1], r.cells[2]}}};
  }
  return j;
}

std::string tag(const Result& r) {
  std::string t = r.name + "_" + r.drag_law + (r.virtual_mass ? "_vm" : "") + (r.history ? "_history" : "");
  if (std::isfinite(r.dpdx) && r.name.rfind("two_way", 0) == 0) {
    char b[32];
    std::snprintf(b, sizeof b, "_dpdx%.2f", r.dpdx);
    t += b;
  }
  return t;
}

/// Mean speed over [t - w/2, t + w/2] from the distance fallen (the coupled speed oscillates as the
/// sphere crosses cells: a period of dx / v, 8 to 70 ms here); NAN where the window leaves the record.
std::vector<double> window_mean_speed(const coupling::FallMeasures& m, double w) {
  std::vector<double> out(m.t.size(), NAN);
  std::size_t lo = 0, hi = 0;
  for (std::size_t k = 0; k < m.t.size(); ++k) {
    while (lo < k && m.t[lo] < m.t[k] - 0.5 * w) ++lo;
    while (hi + 1 < m.t.size() && m.t[hi] < m.t[k] + 0.5 * w) ++hi;
    if (m.t[k] - 0.5 * w >= m.t.front() && m.t[hi] >= m.t[k] + 0.5 * w && hi > lo)
      out[k] = (m.distance[hi] - m.distance[lo]) / (m.t[hi] - m.t[lo]);
  }
  return out;
}

constexpr double mean_window = 0.1;  // [s], longer than the slowest cell crossing (14 mm / 0.2 m/s)

void write_velocity(const std::string& path, const Result& r) {
  std::ofstream o(path);
  o << "time_s,distance_m,speed_m_s,speed_mean_100ms_m_s\n";
  o.precision(10);
  const std::vector<double> mean = window_mean_speed(r.m, mean_window);
  for (std::size_t k = 0; k < r.m.t.size(); ++k) {
    o << r.m.t[k] << ',' << r.m.distance[k] << ',' << r.m.speed[k] << ',';
    if (std::isfinite(mean[k])) o << mean[k];
    o << '\n';
  }
}

/// key=value into the configuration: the value is parsed as JSON when it can be, else taken as a string.
void apply_override(json& cfg, const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InvalidArgument("settling_sphere: override '" + kv + "' is not key=value (see --help)");
  const std::string key = kv.substr(0, eq), val = kv.substr(eq + 1);
  if (!cfg.contains(key)) throw InvalidArgument("settling_sphere: unknown key '" + key + "' (see --help)");
  json v = json::parse(val, nullptr, false);
  cfg[key] = v.is_discarded() ? json(val) : v;
}

}  // namespace

int main(int argc, char** argv) {
  // idle OpenMP threads sleep instead of spinning (with --dem liggghts they spin while LIGGGHTS runs)
  io::prefer_polite_omp_wait(argv);
  CLI::App app{"settling_sphere: a 1.4 mm glass sphere settling 0.4 m in water, as an ODE, a one-way run in still "
               "fluid and two-way coupled runs with and without the undisturbed-velocity correction."};
  std::string out = "settling_sphere_out", config, dem_choice = "engine";
  std::vector<std::string> overrides;
  app.add_option("--out", out, "output folder (created)");
  app.add_option("--config", config, "JSON file with any of the keys below")->check(CLI::ExistingFile);
  app.add_option("--checkpoint-every", g_ckpt.every, "write DIR/<tag>.ckpt every T simulated seconds in each coupled run")
      ->check(CLI::PositiveNumber);
  app.add_option("--restart", g_ckpt.restart, "continue the coupled run of this checkpoint (DIR/<tag>.ckpt)")
      ->check(CLI::ExistingFile);
  app.add_option("--dem", dem_choice, "DEM of the quiescent and two-way runs: engine (dem::Engine) or liggghts "
                                      "(dem::Liggghts, when built with LIGGGHTS)")
      ->check(CLI::IsMember({"engine", "liggghts"}));
  app.add_option("overrides", overrides, "key=value overrides (value as JSON: dpdx=[0.3,0.9] two_way=false)");
  app.footer("Keys and defaults:\n" + defaults().dump(2));
  CLI11_PARSE(app, argc, argv);

  try {
    json cfg = defaults();
    if (!config.empty()) {
      std::ifstream f(config);
      const json file = json::parse(f);
      for (const auto& [k, v] : file.items()) {
        if (!cfg.contains(k)) throw InvalidArgument("settling_sphere: unknown key '" + k + "' in " + config);
        cfg[k] = v;
      }
    }
    for (const auto& o : overrides) apply_override(cfg, o);
    std::filesystem::create_directories(out);
    g_ckpt.dir = out;
    if (!g_ckpt.restart.empty()) cfg["drag_table"] = false;  // only the restarted run (and its ODE reference)
    const Setup s{cfg["d"], cfg["rho_p"], cfg["rho_f"], cfg["nu"], cfg["g"], cfg["fall_height"], cfg["dt_dem"],
                  cfg["dt_fluid"], cfg["column_width"], cfg["sigma_over_h"], cfg["pressure_tol"], cfg["momentum_tol"],
                  cfg["correct_pressure_gradient"]};
    const bool vm = cfg["virtual_mass"], hist = cfg["history"];
    const DragChoice chosen = drag_by_name(cfg["drag_law"]);

    std::vector<Result> results;
    // The main configurations with the chosen law.
    auto coupled = [&]<bool VM, class Dem>() {
      results.push_back(run_quiescent<VM, Dem>(s, chosen, hist));
      if (cfg["two_way"].get<bool>())
        for (double r : cfg["dpdx"].get<std::vector<double>>()) {
          results.push_back(run_two_way<VM, correction::None, Dem>(s, chosen, r, hist));
          if (cfg["corrected"].get<bool>())
            results.push_back(run_two_way<VM, correction::RegularisedStokeslet, Dem>(s, chosen, r, hist));
        }
    };
    auto go = [&]<bool VM>() {
      results.push_back(run_ode<VM>(s, chosen, hist));
      if (dem_choice == "engine") {
        coupled.template operator()<VM, dem::Engine<>>();
      } else {
#ifdef CFDDEM_WITH_LIGGGHTS
        coupled.template operator()<VM, dem::Liggghts<>>();
#else
        throw InvalidArgument("settling_sphere: --dem liggghts, but this build has no LIGGGHTS (install "
                              "libliggghts-dev and libopenmpi-dev, e.g. bash scripts/install-deps.sh, and reconfigure)");
#endif
      }
    };
    if (vm) go.template operator()<true>();
    else go.template operator()<false>();
    if (!g_ckpt.restart.empty() && !g_ckpt.restarted)
      throw InvalidArgument("settling_sphere: --restart " + g_ckpt.restart + " matches no coupled run of this configuration "
                            "(its file name must be the run's tag, e.g. two_way_corrected_schiller_naumann_dpdx0.50.ckpt, and "
                            "the configuration the one that wrote it)");
    std::erase_if(results, [](const Result& r) { return r.skipped; });
    const double ode_fall = results.front().m.fall_time;

    json summary;
    summary["scene"] = "settling-sphere (scenes/settling-sphere.md)";
    summary["config"] = cfg;
    summary["dem"] = dem_choice == "engine" ? "dem::Engine" : "dem::Liggghts (LIGGGHTS 3.8)";
    summary["configurations"] = json::array();
    std::printf("%-22s %-18s %6s %12s %12s %10s %9s %9s  %s\n", "name", "drag_law", "d/dx", "fall_time_s", "terminal_m_s",
                "t99_s", "err_%", "wall_s", "column");
    for (const auto& r : results) {
      summary["configurations"].push_back(to_json(r, ode_fall));
      write_velocity(out + "/velocity_" + tag(r) + ".csv", r);
      char col[96] = "";
      if (std::isfinite(r.width))
        std::snprintf(col, sizeof col, "%.1f mm square, %lldx%lldx%lld cells of %.3g mm", 1e3 * r.width,
                      static_cast<long long>(r.cells[0]), static_cast<long long>(r.cells[1]),
                      static_cast<long long>(r.cells[2]), 1e3 * r.dx);
      std::printf("%-22s %-18s %6.2f %12.5f %12.5f %10.4f %+9.3f %9.2f  %s\n", r.name.c_str(), r.drag_law.c_str(), r.dpdx,
                  r.m.fall_time, r.m.terminal_velocity, r.m.time_to_99pct, 100.0 * (r.m.fall_time / ode_fall - 1.0),
                  r.wall, col);
    }

    // Every drag law with and without virtual mass and history force.
    if (cfg["drag_table"].get<bool>()) {
      const bool with_q = cfg["drag_table_quiescent"];
      std::ofstream dt(out + "/drag_table.csv");
      dt << "drag_law,virtual_mass,history,ode_fall_time_s,ode_terminal_m_s,ode_t99_s,quiescent_fall_time_s,"
            "quiescent_error_pct,quiescent_wall_s\n";
      std::printf("\n%-18s %4s %4s %12s %12s %9s %12s %9s\n", "drag_law", "vm", "hist", "ode_fall_s", "terminal_m_s",
                  "t99_s", "quiescent_s", "err_%");
      summary["drag_table"] = json::array();
      auto row = [&]<bool VM>(const DragChoice& law, bool h) {
        const Result o = run_ode<VM>(s, law, h);
        Result q;
        if (with_q) q = run_quiescent<VM>(s, law, h);
        const double qe = with_q ? 100.0 * (q.m.fall_time / o.m.fall_time - 1.0) : NAN;
        std::printf("%-18s %4s %4s %12.4f %12.4f %9.4f %12.4f %+9.3f\n", o.drag_law.c_str(), VM ? "yes" : "no",
                    h ? "yes" : "no", o.m.fall_time, o.m.terminal_velocity, o.m.time_to_99pct,
                    with_q ? q.m.fall_time : NAN, qe);
        dt << o.drag_law << ',' << VM << ',' << h << ',' << o.m.fall_time << ',' << o.m.terminal_velocity << ','
           << o.m.time_to_99pct << ',' << (with_q ? q.m.fall_time : NAN) << ',' << qe << ',' << (with_q ? q.wall : NAN)
           << '\n';
        json j = to_json(o, o.m.fall_time);
        if (with_q) j["quiescent"] = to_json(q, o.m.fall_time);
        summary["drag_table"].push_back(j);
      };
      [&]<std::size_t... I>(std::index_sequence<I...>) {
        auto law = [&](const DragChoice& d) {
          row.template operator()<false>(d, false);
          row.template operator()<true>(d, false);
          row.template operator()<false>(d, true);
          row.template operator()<true>(d, true);
        };
        (law(DragChoice(std::in_place_index<I>)), ...);
      }(std::make_index_sequence<std::variant_size_v<DragChoice>>{});
    }
    std::ofstream(out + "/summary.json") << summary.dump(2) << '\n';

    // The headline: fall-time error against d/dx, uncorrected and corrected, with the quiescent and
    // ODE lines (fall_time_error.csv holds the data of the plot).
    {
      std::ofstream fe(out + "/fall_time_error.csv");
      fe << "dp_over_dx,uncorrected_error_pct,corrected_error_pct\n";
      std::map<double, std::pair<double, double>> by_dpdx;
      for (const auto& r : results) {
        if (r.name.rfind("two_way", 0) != 0) continue;
        auto& e = by_dpdx.try_emplace(r.dpdx, NAN, NAN).first->second;
        (r.name == "two_way_uncorrected" ? e.first : e.second) = 100.0 * (r.m.fall_time / ode_fall - 1.0);
      }
      for (const auto& [dpdx, e] : by_dpdx) {
        fe << dpdx << ',';
        if (std::isfinite(e.first)) fe << e.first;
        fe << ',';
        if (std::isfinite(e.second)) fe << e.second;
        fe << '\n';
      }
    }
    if (cfg["plot"].get<bool>()) {
      std::ofstream gp(out + "/plot.gp");
      // One visual rule for every plot: the swept value (d/dx) sets the colour, the variant
      // (uncorrected dashed, corrected solid) the line style; the ODE is the thick black reference and
      // the quiescent fluid grey; keys outside the data.
      const std::vector<std::string> palette = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00",
                                                "#56B4E9", "#882255", "#F0E442", "#117733", "#999933"};
      std::map<double, std::string> colour_of;
      for (const auto& r : results)
        if (r.name.rfind("two_way", 0) == 0 && !colour_of.count(r.dpdx))
          colour_of[r.dpdx] = palette[colour_of.size() % palette.size()];
      auto style = [&](const Result& r) {
        if (r.name == "ode") return std::string("lc rgb 'black' lw 3 dt 1");
        if (r.name == "quiescent") return std::string("lc rgb '#777777' lw 2 dt 1");
        return "lc rgb '" + colour_of[r.dpdx] + "' lw 1.5 dt " + (r.name == "two_way_uncorrected" ? "2" : "1");
      };
      auto title = [&](const Result& r) {
        if (r.name == "ode" || r.name == "quiescent") return r.name;
        char b[64];
        std::snprintf(b, sizeof b, "d/dx %.2f %s", r.dpdx, r.name == "two_way_uncorrected" ? "uncorrected" : "corrected");
        return std::string(b);
      };
      std::string curves, means;
      for (std::size_t k = 0; k < results.size(); ++k) {
        const std::string file = "'" + out + "/velocity_" + tag(results[k]) + ".csv' every ::1 ";
        curves += (k ? ", " : "") + file + "using 1:3 with lines " + style(results[k]) + " title '" + title(results[k]) + "'";
        means += (k ? ", " : "") + file + "using 1:4 with lines " + style(results[k]) + " title '" + title(results[k]) + "'";
      }
      const double vt = results.front().m.terminal_velocity;
      double q_err = NAN;
      for (const auto& r : results)
        if (r.name == "quiescent") q_err = 100.0 * (r.m.fall_time / ode_fall - 1.0);
      gp << "set terminal pngcairo size 1100,600 noenhanced font ',11'\nset datafile separator ','\n"
         << "set key outside right top vertical\nset grid\n"
         << "set xlabel 'time [s]'\nset ylabel 'settling speed [m/s]'\n"
         << "set output '" << out << "/velocity.png'\n"
         << "set title 'settling sphere d = " << s.d * 1e3 << " mm: speed against time'\nplot " << curves << '\n'
         << "set output '" << out << "/velocity_zoom.png'\nset yrange [" << 0.98 * vt << ":" << 1.02 * vt << "]\n"
         << "set title 'near the terminal speed, mean over 100 ms (ODE " << vt << " m/s)'\nplot " << means << '\n'
         << "set output '" << out << "/fall_time_error.png'\nset autoscale y\nset xrange [0:1]\n"
         << "set xlabel 'd / dx [-]'\nset ylabel 'fall-time error against the ODE [%]'\n"
         << "set title 'settling sphere d = " << s.d * 1e3 << " mm: fall-time error against the grid'\n"
         << "plot 0 with lines lc rgb 'black' lw 3 title 'ODE (reference)', "
         << (std::isfinite(q_err) ? std::to_string(q_err) : std::string("NaN"))
         << " with lines lc rgb '#777777' lw 2 title 'quiescent fluid (one-way)', '" << out
         << "/fall_time_error.csv' every ::1 using 1:2 with linespoints lc rgb '#D55E00' dt 2 lw 2 pt 7 title "
            "'two-way uncorrected', '' every ::1 using 1:3 with linespoints lc rgb '#0072B2' dt 1 lw 2 pt 5 title "
            "'two-way corrected'\n";
      gp.close();
      if (std::system(("gnuplot '" + out + "/plot.gp' 2>/dev/null").c_str()) != 0)
        std::fprintf(stderr, "settling_sphere: gnuplot not available; %s/plot.gp kept for later\n", out.c_str());
    }
    std::printf("\nwrote %s/summary.json%s, velocity_*.csv, fall_time_error.csv, velocity.png, velocity_zoom.png, "
                "fall_time_error.png\n", out.c_str(),
                cfg["drag_table"].get<bool>() ? ", drag_table.csv" : "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}

// SPDX-License-Identifier: MIT
// duct_cavity: the four-way coupled duct-cavity run (docs/validation.md). Glass beads fill a cavity
// in the floor of a square duct; a block hangs from the ceiling over the cavity's middle; a laminar
// water flow erodes the bed until it is steady. The program fills the cavity (dem::fill_bed, as
// dem_fill) or reads a settled bed, runs the coupled simulation until the bed is steady, and writes
// the analyses, plots and a summary.
//
// Usage: duct_cavity --out DIR [--run validation|parametric|re=R,chi=X] [--config FILE.json]
//                    [--bed FILE.csv] [--threads T] [--checkpoint-every T] [--restart FILE]
//                    [--dem engine|liggghts] [--resume] [key=value ...]    (--help lists every key)
//
// --dem liggghts runs the coupled DEM on dem::Liggghts (LIGGGHTS 3.8, docs/liggghts.md), also as
// `mpirun -np N duct_cavity --dem liggghts ...`: rank 0 runs the program, the other ranks serve
// LIGGGHTS. The fill stays on dem::Engine. Checkpoints, resting beads and a non-uniform added mass
// are dem::Engine's only and refused.
//
// Checkpoints (docs/checkpoint.md): DIR/checkpoint.ckpt is written every T simulated seconds with
// --checkpoint-every T, at the end of the run, and when the run is interrupted (SIGINT, SIGTERM: the
// current coupling step is finished, the checkpoint written, and the program exits with 128 + the
// signal number). --restart FILE continues a run from its checkpoint with the same configuration.
//
// --resume keeps a case whose folder already holds a summary.json of the same configuration (the
// thread count aside) and runs only the others, so an interrupted --run parametric continues.
//
// Model choices are types chosen once here (fluid arrangement x rolling law: four instantiations of
// run_case on dem::Engine; the four on dem::Liggghts are in duct_cavity_liggghts.cpp); every other switch of the scene (start, smoothing, friction, restitution, ...) is a
// value of the configuration.
#include "run_case.hpp"

namespace duct_cavity {

extern "C" void request_stop(int sig) { g_stop_signal = sig; }

#ifndef CFDDEM_WITH_LIGGGHTS
void check_liggghts_case(const Case&) {
  throw InvalidArgument("duct_cavity: --dem liggghts, but this build has no LIGGGHTS (install libliggghts-dev and "
                        "libopenmpi-dev, e.g. bash scripts/install-deps.sh, and reconfigure)");
}
json run_case_liggghts(const Case& cs, const std::optional<BedIn>&, const std::string&) {
  check_liggghts_case(cs);
  return {};
}
#endif

/// Picks the instantiation for the DEM, the configuration's fluid and rolling law (once, at the edge).
json run_case_any(const Case& cs, const std::optional<BedIn>& bed, const std::string& dir) {
  if (cs.dem == "liggghts") return run_case_liggghts(cs, bed, dir);
  using Cdt = dem::Engine<dem::contact::HertzMindlin, dem::rolling::Cdt>;
  using Epsd = dem::Engine<dem::contact::HertzMindlin, dem::rolling::Epsd>;
  const bool collocated = cs.cfg.str("fluid") == "collocated", cdt = cs.cfg.str("rolling") == "cdt";
  if (collocated && cdt) return run_case<fluid::CollocatedPiso, Cdt>(cs, bed, dir);
  if (collocated) return run_case<fluid::CollocatedPiso, Epsd>(cs, bed, dir);
  if (cdt) return run_case<fluid::Piso, Cdt>(cs, bed, dir);
  return run_case<fluid::Piso, Epsd>(cs, bed, dir);
}

/// What a run from before an entry existed did, where that differs from the entry's default today:
/// such a run is the entry at this value (void_fraction_rate: the finite difference was the only
/// rate; runaway_speed_factor: no runaway check; gradient_limiter: the gradients were unlimited).
const json& legacy_values() {
  static const json v = {{"void_fraction_rate", "finite_difference"}, {"runaway_speed_factor", 0.0}, {"gradient_limiter", "none"}};
  return v;
}

/// --resume: the summary of a finished run of @p cs in @p dir, if its configuration.json equals the
/// case's configuration apart from the thread count (which changes only the summation order); an
/// entry added to the program since counts as its legacy value (legacy_values) or else its default.
std::optional<json> finished_case(const Case& cs, const std::string& dir) {
  std::ifstream sf(dir + "/summary.json"), cf(dir + "/configuration.json");
  if (!sf || !cf) return std::nullopt;
  json sum, done;
  try {
    sf >> sum;
    cf >> done;
  } catch (const json::exception&) {
    return std::nullopt;  // a run interrupted while writing: run it again
  }
  json want = cs.cfg.to_json();
  want.erase("threads");
  done.erase("threads");
  const json defaults = schema().to_json();
  for (const auto& [key, value] : want.items())
    if (!done.contains(key)) {
      if (legacy_values().contains(key)) done[key] = legacy_values().at(key);
      else if (defaults.contains(key)) done[key] = defaults.at(key);
    }
  if (done != want || !sum.contains("ended_by")) return std::nullopt;
  return sum;
}

// ---- parametric study outputs ----
void write_parametric(const std::string& out, const std::vector<std::pair<std::string, json>>& rows) {
  const std::vector<std::string> cols = {"configuration", "re", "chi", "H_star_floor", "H_star_cavity_bottom",
                                         "peak_z_over_dh", "incline_deg", "n_res", "n_p0", "n_res_over_n0",
                                         "f_over_f0", "f0_re", "particles_inserted", "particles_left",
                                         "physical_time_s", "wall_time_s", "steady", "ended_by"};
  std::ofstream csv(out + "/parametric_summary.csv"), md(out + "/parametric_summary.md");
  csv << "case";
  md << "| case";
  for (const auto& k : cols) csv << ',' << k, md << " | " << k;
  csv << '\n';
  md << " |\n|---";
  for (std::size_t k = 0; k < cols.size(); ++k) md << "|---";
  md << "|\n";
  for (const auto& [name, j] : rows) {
    csv << name;
    md << "| " << name;
    for (const auto& k : cols) {
      const std::string v = j.at(k).is_string() ? j.at(k).get<std::string>() : j.at(k).dump();
      csv << ',' << v;
      md << " | " << v;
    }
    csv << '\n';
    md << " |\n";
  }
  csv.close();
  std::ofstream gp(out + "/parametric.gp");
  gp << "set terminal pngcairo size 900,560 noenhanced font ',11'\nset datafile separator ','\nset grid\n"
        "set key outside right\nset xlabel 'Re'\nset xrange [550:1050]\n";
  const char* what[3][3] = {{"n_res_over_n0", "n_res / n_p0", "11"},
                            {"incline_deg", "incline [deg]", "8"},
                            {"f_over_f0", "f / f0", "12"}};
  for (const auto& w : what) {
    // Explicit ranges: gnuplot stops the whole script at a plot whose autoscaled range is empty
    // (a quantity that is null in every case, e.g. no rising flank anywhere).
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& row : rows) {
      const json& v = row.second.at(w[0]);
      if (v.is_number()) lo = std::min(lo, v.get<double>()), hi = std::max(hi, v.get<double>());
    }
    if (!(lo <= hi)) lo = 0.0, hi = 1.0;
    const double pad = hi > lo ? 0.05 * (hi - lo) : 0.05 * std::max(1.0, std::abs(hi));
    gp << "set output 'parametric_" << w[0] << ".png'\nset ylabel '" << w[1] << "'\nset yrange [" << lo - pad << ":"
       << hi + pad << "]\nplot ";
    const char* chis[3] = {"1.5", "2", "2.5"};
    for (int k = 0; k < 3; ++k)
      gp << (k ? ", " : "") << "'parametric_summary.csv' using ($4==" << chis[k] << "?$3:1/0):" << w[2]
         << " every ::1 with linespoints pt 7 title 'chi " << chis[k] << "'";
    gp << '\n';
  }
  gp << "set output 'parametric_top_lines_re1000.png'\nset xlabel 'z / Dh'\nset ylabel 'y_max / Dh'\n"
        "set xrange [0:4]\nset yrange [-0.55:1.05]\nplot ";
  bool first = true;
  for (const auto& [name, j] : rows)
    if (j.at("re").get<double>() == 1000.0) {
      gp << (first ? "" : ", ") << "'" << name << "/top_position_line.csv' using 1:2 every ::1 with lines lw 2 title '"
         << name << "'";
      first = false;
    }
  if (first) gp << "0 notitle";
  gp << '\n';
  gp.close();
  if (std::system(("cd '" + out + "' && gnuplot parametric.gp 2>gnuplot.log").c_str()) != 0)
    std::fprintf(stderr, "duct_cavity: gnuplot failed for the parametric plots (see %s/gnuplot.log)\n", out.c_str());
}

void usage(const Configuration& c) {
  std::printf(
      "Usage: duct_cavity --out DIR [--run validation|parametric|re=R,chi=X] [--config FILE.json]\n"
      "                   [--bed FILE.csv] [--threads T] [--dem engine|liggghts] [key=value ...]\n\n"
      "  The four-way coupled duct-cavity run: fill the cavity with glass beads (or read --bed), run the\n"
      "  coupled simulation until the bed is steady (or max_time), write summary.json,\n"
      "  top_position_line.csv, time_series.csv, ParaView series (beads.pvd, fluid.pvd) and PNG plots.\n\n"
      "  --out DIR       output folder (created; one sub-folder per case for --run parametric)\n"
      "  --run R         validation (default): the scene's validation configuration, Re 1241, chi 2.5;\n"
      "                  parametric: Re {600, 800, 1000} x chi {1.5, 2, 2.5} with the parametric contact\n"
      "                  configuration, each from its own filled bed; re=R,chi=X: one parametric case\n"
      "  --config FILE   JSON object of entries (applied after the built-in defaults and the preset)\n"
      "  --bed FILE      start from this settled bed (shared CSV format) instead of filling; its ids,\n"
      "                  types and radii are kept, the beads start at rest\n"
      "  --threads T     OpenMP threads (same as threads=T)\n"
      "  --checkpoint-every T  also write DIR/checkpoint.ckpt every T simulated seconds (it is always\n"
      "                  written at the end and on SIGINT/SIGTERM, after the current coupling step)\n"
      "  --restart FILE  continue from a checkpoint of a run with the same configuration (one case)\n"
      "  --dem D         DEM of the coupled run: engine (dem::Engine, default) or liggghts (dem::Liggghts,\n"
      "                  LIGGGHTS 3.8, when built with it; also under mpirun -np N: rank 0 runs the program,\n"
      "                  the other ranks LIGGGHTS). The fill always runs on dem::Engine. Not with liggghts:\n"
      "                  --checkpoint-every, --restart, sleep_speed > 0, contact_law=calibrated\n"
      "  --resume        keep each case whose folder already holds summary.json and configuration.json\n"
      "                  equal to this case's configuration (threads aside); run only the others\n"
      "  key=value       any entry below (applied last; value as JSON, e.g. start=sudden smoothing=false)\n\n"
      "Entries (the defaults are the validation configuration):\n%s",
      c.help_table().c_str());
}

int main_(int argc, char** argv) {
  std::string out, run = "validation", config, bed, restart, dem_choice = "engine";
  double checkpoint_every = 0.0;
  std::vector<std::string> overrides;
  bool help = false, resume = false;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) throw InvalidArgument("duct_cavity: " + arg + " needs a value (see --help)");
      return argv[++a];
    };
    if (arg == "--help" || arg == "-h") help = true;
    else if (arg == "--out") out = value();
    else if (arg == "--run") run = value();
    else if (arg == "--config") config = value();
    else if (arg == "--bed") bed = value();
    else if (arg == "--threads") overrides.push_back("threads=" + value());
    else if (arg == "--restart") restart = value();
    else if (arg == "--resume") resume = true;
    else if (arg == "--dem") {
      dem_choice = value();
      if (dem_choice != "engine" && dem_choice != "liggghts")
        throw InvalidArgument("duct_cavity: --dem " + dem_choice + " is not engine or liggghts");
    }
    else if (arg == "--checkpoint-every") {
      const std::string v = value();
      char* end = nullptr;
      checkpoint_every = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(checkpoint_every > 0.0) || !std::isfinite(checkpoint_every))
        throw InvalidArgument("duct_cavity: --checkpoint-every = " + v + " s out of range (0, inf); give the simulated "
                              "time between checkpoints in seconds");
    }
    else if (arg.rfind("--", 0) == 0) throw InvalidArgument("duct_cavity: unknown option " + arg + " (see --help)");
    else overrides.push_back(arg);
  }
  if (help) {
    usage(schema());
    return 0;
  }
  if (out.empty()) throw InvalidArgument("duct_cavity: --out DIR is required (see --help)");

  // The cases: built-in defaults, the preset, the file, the command line.
  struct Spec {
    std::string name;
    double re, chi;
  };
  std::vector<Spec> specs;
  std::string preset = "validation";
  if (run == "validation") {
    specs.push_back({"", NAN, NAN});
  } else if (run == "parametric") {
    preset = "parametric";
    for (double re : {600.0, 800.0, 1000.0})
      for (double chi : {1.5, 2.0, 2.5}) {
        char n[64];
        std::snprintf(n, sizeof n, "re%.0f_chi%.1f", re, chi);
        specs.push_back({n, re, chi});
      }
  } else {
    double re = NAN, chi = NAN;
    if (std::sscanf(run.c_str(), "re=%lf,chi=%lf", &re, &chi) != 2)
      throw InvalidArgument("duct_cavity: --run " + run + " is not validation, parametric or re=R,chi=X");
    preset = "parametric";
    specs.push_back({"", re, chi});
  }
  std::vector<Case> cases;
  for (const Spec& sp : specs) {
    Configuration c = schema();
    if (preset == "parametric") {
      apply_parametric_contact(c);
      c.set("re", sp.re, "--run");
      c.set("chi", sp.chi, "--run");
      // The Rayleigh time scales with sqrt(rho_p): keep the study's 0.57 of it (4.3e-6 s at chi 2.5)
      // and the coupling time 4.3e-3 s, so lighter beads get a shorter DEM step and more of them.
      const double dt = 4.3e-6 * std::sqrt(sp.chi / 2.5);
      const long long interval = std::llround(4.3e-3 / dt);
      c.set("coupling_interval", interval, "--run");
      c.set("dt_dem", 4.3e-3 / static_cast<double>(interval), "--run");
    }
    if (!config.empty()) c.merge_file(config);
    for (const auto& o : overrides) c.apply_override(o);
    cases.push_back(Case{sp.name, preset, std::move(c), checkpoint_every, restart, dem_choice});
  }
  if (!restart.empty() && cases.size() != 1)
    throw InvalidArgument("duct_cavity: --restart continues one run; --run parametric has " + std::to_string(cases.size()) +
                          " (restart each case with --run re=R,chi=X and its folder's checkpoint)");
  if (!restart.empty() && !bed.empty()) throw InvalidArgument("duct_cavity: --restart and --bed exclude each other (the checkpoint holds the bed)");
  // Check what the DEM cannot do, the bed and the fill's diameter distribution before anything is written.
  if (dem_choice == "liggghts")
    for (const Case& cs : cases) check_liggghts_case(cs);
  if (bed.empty())
    for (const Case& cs : cases) check_fill_time_step(cs.cfg);
  std::optional<BedIn> bed_table;
  if (!bed.empty()) {
    geometry::DuctCavityParams g;
    g.dh = cases.front().cfg.num("dh");
    bed_table = BedIn{io::read_checked_bed(bed, geometry::duct_cavity(g), bed_check(cases.front().cfg)), bed};
  }
#ifdef _OPENMP
  if (const int t = cases.front().cfg.int_value("threads"); t > 0) omp_set_num_threads(t);
#endif
  std::filesystem::create_directories(out);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::vector<std::pair<std::string, json>> rows;
  bool all_ok = true;
  for (const Case& cs : cases) {
    const std::string dir = cs.name.empty() ? out : out + "/" + cs.name;
    if (resume) {
      if (std::optional<json> done = finished_case(cs, dir)) {
        std::fprintf(stderr, "duct_cavity: %s kept from %s/summary.json (--resume)\n",
                     cs.name.empty() ? "the run" : cs.name.c_str(), dir.c_str());
        rows.emplace_back(cs.name.empty() ? "run" : cs.name, *done);
        continue;
      }
    }
    const json sum = run_case_any(cs, bed_table, dir);
    all_ok = all_ok && sum.at("ended_by") != "breakdown";
    rows.emplace_back(cs.name.empty() ? "run" : cs.name, sum);
    std::printf("%s\n", sum.dump().c_str());
    std::fflush(stdout);
  }
  if (run == "parametric") write_parametric(out, rows);
  return all_ok ? 0 : 3;
}

}  // namespace duct_cavity

namespace duct_cavity {
/// main_ with its errors reported (exit codes: 1 an error, 3 a breakdown, 128 + signal when interrupted).
int run_program(int argc, char** argv) {
  try {
    return main_(argc, argv);
  } catch (const Interrupted& i) {
    return 128 + i.signal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
}  // namespace duct_cavity

int main(int argc, char** argv) {
  cfddem::io::prefer_polite_omp_wait(argv);
#ifdef CFDDEM_WITH_LIGGGHTS
  for (int a = 1; a + 1 < argc; ++a)  // --dem liggghts: MPI, rank 0 runs the program, the others LIGGGHTS
    if (std::string(argv[a]) == "--dem" && std::string(argv[a + 1]) == "liggghts")
      return duct_cavity::run_with_liggghts_ranks(argc, argv);
#endif
  return duct_cavity::run_program(argc, argv);
}


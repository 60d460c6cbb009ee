// SPDX-License-Identifier: MIT
/// @file runtime_error_csv.hpp  The one CSV layout of the run-time-against-error programs (bench/):
///
///   scene,configuration,parameter,value,error,cpu_time_s
///
/// one row per run (no field holds a comma, a quote or a newline): the scene, the configuration (a series: what is held fixed), the swept parameter
/// and its value, the relative error against the scene's reference (a positive fraction: |x/x_ref - 1|)
/// and the CPU time of the run [s] (user + system of the process: the runs are single-threaded, so on a
/// quiet machine it is their wall time, and on a shared machine it is the figure that does not depend on
/// what else runs; cpu_seconds() below). bench/pareto_plots.sh turns any number of these files into one
/// log-log plot (error against run time) per scene; docs/performance.md shows them.
#pragma once

#include <cmath>
#include <ctime>
#include <cstdio>
#include <initializer_list>
#include <stdexcept>
#include <string>

namespace cfddem::bench {

class RuntimeErrorCsv {
 public:
  RuntimeErrorCsv() = default;
  /// Opens @p path for writing ("" = no file: row() does nothing) and writes the header.
  explicit RuntimeErrorCsv(const std::string& path) {
    if (path.empty()) return;
    f_ = std::fopen(path.c_str(), "w");
    if (f_ == nullptr) throw std::runtime_error("cannot write " + path);
    std::fputs("scene,configuration,parameter,value,error,cpu_time_s\n", f_);
  }
  RuntimeErrorCsv(const RuntimeErrorCsv&) = delete;
  RuntimeErrorCsv& operator=(const RuntimeErrorCsv&) = delete;
  ~RuntimeErrorCsv() {
    if (f_ != nullptr) std::fclose(f_);
  }

  /// One run. @p error is written as given (a refused or failed run: NaN, written as "nan", which
  /// the plot script leaves out and names).
  void row(const std::string& scene, const std::string& configuration, const std::string& parameter, double value,
           double error, double cpu_time_s) {
    if (f_ == nullptr) return;
    for (const std::string* t : {&scene, &configuration, &parameter})
      if (t->find_first_of(",\"\n") != std::string::npos)
        throw std::invalid_argument("RuntimeErrorCsv: '" + *t + "' holds a comma, quote or newline");
    std::fprintf(f_, "%s,%s,%s,%.6g,%.6g,%.6g\n", scene.c_str(), configuration.c_str(), parameter.c_str(), value,
                 error, cpu_time_s);
    std::fflush(f_);
  }

 private:
  std::FILE* f_ = nullptr;
};

/// CPU seconds (user + system) of this process so far: difference two calls around a run.
inline double cpu_seconds() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace cfddem::bench

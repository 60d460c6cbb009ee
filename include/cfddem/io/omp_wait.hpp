// SPDX-License-Identifier: MIT
/// @file omp_wait.hpp  For programs: a polite OpenMP wait policy (short spin, then sleep) unless the
/// user chose one.
///
/// Why: the DEM step has two barriers per 0.1-0.3 ms. With libgomp's default (spin about 300,000
/// times, i.e. milliseconds, then sleep) two threads run up to 10x slower than one on a machine
/// shared with other jobs, because a thread spins for a whole time slice while its partner is
/// descheduled. With OMP_WAIT_POLICY=passive (sleep at once) every barrier pays the wake-up of an
/// idle vCPU instead: on this 2-core VM the second thread then gains 1.64x where a few thousand
/// spins give 1.84x (docs/dem_performance.md). So the programs use passive waiting with
/// GOMP_SPINCOUNT = 3000 (tens of microseconds of spinning) unless either variable is set.
#pragma once

#include <cstdlib>
#include <initializer_list>
#include <string>

#if defined(__unix__)
#include <unistd.h>
#endif

namespace cfddem::io {

/// Spin count set by prefer_polite_omp_wait() (libgomp: busy-wait iterations before sleeping).
inline constexpr const char* polite_spin_count = "3000";

/// Call first thing in main(): when none of OMP_WAIT_POLICY, GOMP_SPINCOUNT and the binding
/// variables (OMP_PROC_BIND, OMP_PLACES, GOMP_CPU_AFFINITY) is set, sets
/// OMP_WAIT_POLICY=passive and GOMP_SPINCOUNT=3000 and re-executes the program once (the OpenMP
/// runtime reads them before main). Returns only when nothing needs changing, or when re-execution
/// fails (the program then continues with the runtime's defaults).
inline void prefer_polite_omp_wait(char** argv) {
#if defined(__unix__)
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  // With thread binding the runtime has already pinned this thread to the first place, and the
  // re-executed program would inherit that one-CPU mask: leave a user who binds alone.
  for (const char* v : {"OMP_PROC_BIND", "OMP_PLACES", "GOMP_CPU_AFFINITY"})
    if (std::getenv(v) != nullptr) return;
  ::setenv("OMP_WAIT_POLICY", "passive", 1);
  ::setenv("GOMP_SPINCOUNT", polite_spin_count, 1);
  ::execv("/proc/self/exe", argv);
#else
  (void)argv;
#endif
}

/// "OMP_WAIT_POLICY / GOMP_SPINCOUNT" as set in the environment ("default" for an unset one), for
/// the programs' JSON output.
[[nodiscard]] inline std::string omp_wait_description() {
  const char* p = std::getenv("OMP_WAIT_POLICY");
  const char* s = std::getenv("GOMP_SPINCOUNT");
  return std::string(p != nullptr ? p : "default") + " / " + (s != nullptr ? s : "default");
}

}  // namespace cfddem::io

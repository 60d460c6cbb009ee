#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# compile_time.sh: what a build of cfddem's programs costs, per translation unit.
#
#   bash bench/compile_time.sh [build-dir] [target...]
#
# Configures a FRESH build directory (default build/compile_time; it is deleted first) with the test
# preset's options (Release, CFDDEM_TEST_ASSERTS=ON), builds it at -j${JOBS:-2} through a compiler
# launcher that records each translation unit's user+sys CPU seconds, and prints: the minimal example,
# settling_sphere and duct_cavity, the sum over all TUs (and per tests/ examples/ bench/), the wall time
# of the build, and the ten most expensive TUs. Without targets the whole build (`cmake --build`, what
# `cmake --workflow --preset test` builds) is measured; with targets only those.
#
# CPU seconds (user+sys of the compiler and its children) are the robust figure: on a shared machine
# the wall time depends on what else runs, the CPU time of one compile hardly does.
#
# Internal: `compile_time.sh --record <compiler> <args...>` is the launcher itself.
set -uo pipefail

if [[ ${1-} == --record ]]; then
  shift
  "$@"
  rc=$?
  # `times` prints this shell's, then its children's, user and sys time as XmY.YYYs; the compiler
  # driver waits for cc1plus and as, so their time is in the children's line.
  # (`times` must run in this shell, not in a $(...) subshell, hence the file.)
  tf=$(mktemp)
  times >"$tf"
  read -r _ _ cu cs < <(tr '\n' ' ' <"$tf")
  rm -f "$tf"
  src=
  prev=
  for a in "$@"; do
    [[ $prev == -c ]] && src=$a
    prev=$a
  done
  if [[ -n $src && -n ${CFDDEM_COMPILE_TIME_LOG-} ]]; then
    printf '%s\t%s\t%s\n' "$cu" "$cs" "$src" >>"$CFDDEM_COMPILE_TIME_LOG"
  fi
  exit $rc
fi

set -e
root=$(cd "$(dirname "$0")/.." && pwd)
self="$root/bench/compile_time.sh"
if [[ ${1-} == --report ]]; then
  # `compile_time.sh --report <build-dir>`: the table of an earlier run again, from its log.
  build=$(cd "${2:?usage: compile_time.sh --report <build-dir>}" && pwd)
  wall=$(cat "$build/build_wall_seconds" 2>/dev/null || echo nan)
  jobs=$(cat "$build/build_jobs" 2>/dev/null || echo "?")
else
  build=${1:-$root/build/compile_time}
  shift || true
  jobs=${JOBS:-2}
  rm -rf "$build"
  mkdir -p "$build"
  build=$(cd "$build" && pwd)
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCFDDEM_TEST_ASSERTS=ON \
    "-DCMAKE_CXX_COMPILER_LAUNCHER=bash;$self;--record" >"$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
  : >"$build/compile_times.tsv"
  targets=()
  for t in "$@"; do targets+=(--target "$t"); done
  start=$(date +%s.%N)
  CFDDEM_COMPILE_TIME_LOG=$build/compile_times.tsv cmake --build "$build" -j "$jobs" "${targets[@]}" \
    >"$build/build.log" 2>&1 || { tail -40 "$build/build.log"; exit 1; }
  end=$(date +%s.%N)
  wall=$(echo "$end - $start" | bc)
  echo "$wall" >"$build/build_wall_seconds"
  echo "$jobs" >"$build/build_jobs"
fi
log="$build/compile_times.tsv"
src_root=$(grep -m1 '^CMAKE_HOME_DIRECTORY:' "$build/CMakeCache.txt" | cut -d= -f2)

compiler=$(grep -m1 '^CMAKE_CXX_COMPILER:' "$build/CMakeCache.txt" | cut -d= -f2)
echo "cfddem compile time, $(date -u -r "$log" '+%Y-%m-%d %H:%M UTC'), $("$compiler" --version | head -1)"
echo "Release, CFDDEM_TEST_ASSERTS=ON, -j$jobs, $(nproc) cores; CPU = user+sys seconds of the compiler"
echo "(robust on a shared machine); wall = elapsed time of the whole build (depends on the load)."
awk -F'\t' -v root="$src_root/" -v build="$build/" -v wall="$wall" '
  function secs(v,  m) { sub(/s$/, "", v); m = index(v, "m"); return substr(v, 1, m - 1) * 60 + substr(v, m + 1) }
  {
    cpu = secs($1) + secs($2); src = $3
    # generated sources (the header checks) under <build>/, the others relative to the source tree
    if (index(src, build) == 1) src = "<build>/" substr(src, length(build) + 1)
    else if (index(src, root) == 1) src = substr(src, length(root) + 1)
    t[src] += cpu; total += cpu; n++
    split(src, part, "/"); group[part[1]] += cpu; count[part[1]]++
  }
  END {
    printf "\n%-52s %8s\n", "translation unit", "CPU s"
    split("examples/minimal/minimal.cpp examples/settling_sphere/settling_sphere.cpp examples/duct_cavity/duct_cavity.cpp", key, " ")
    for (i = 1; i <= 3; i++) printf "%-52s %8s\n", key[i], (key[i] in t) ? sprintf("%.1f", t[key[i]]) : "not built"
    printf "\n%-52s %8s %6s\n", "group", "CPU s", "TUs"
    for (g in group) printf "%-52s %8.1f %6d\n", (g == "<build>" ? "<build>/tests/headers (one TU per public header)" : g "/"), group[g], count[g]
    printf "%-52s %8.1f %6d\n", "all TUs", total, n
    printf "%-52s %8.1f\n", "wall time of the build (incl. linking)", wall
    printf "\nten most expensive translation units\n"
    for (k = 1; k <= 10 && k <= n; k++) {
      best = ""; for (s in t) if (best == "" || t[s] > t[best]) best = s
      printf "%-52s %8.1f\n", best, t[best]; delete t[best]
    }
  }' "$log"

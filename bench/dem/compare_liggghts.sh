#!/bin/bash
# SPDX-License-Identifier: MIT
# Paired throughput comparison of cfddem's dem_throughput against LIGGGHTS 3.8 on the anchor's case B
# (the settled 7,000-sphere cavity bed, identical contact settings and walls; docs/dem_performance.md).
#
# Usage: bench/dem/compare_liggghts.sh [SHARED_DIR] [DEM_THROUGHPUT]
#   SHARED_DIR      the read-only shared folder (default: ../shared next to the checkout)
#   DEM_THROUGHPUT  the built program (default: the newest build/*/bin/dem_throughput of the checkout)
# Environment: NRUN (steps per timed run, default 10000), REPS (counted repetitions, default 5),
#   MPIFLAGS (2-rank mpirun flags, default "--bind-to none --mca mpi_yield_when_idle 1", as the anchor),
#   OMP_WAIT_POLICY, GOMP_SPINCOUNT (passed through; unset, dem_throughput waits passively after 3000
#   spins: include/cfddem/io/omp_wait.hpp), SCRATCH (work folder).
# It copies SHARED_DIR to a scratch folder, installs LIGGGHTS if missing (Debian packages), settles the
# bed once with the anchor's in.settle (what run.sh B runs, about 3 min), then runs, REPS + 1 times (the first
# round is a warm-up, not counted), in this order: LIGGGHTS 1 rank, LIGGGHTS 2 ranks, dem_throughput
# 1 thread, dem_throughput 2 threads, all for NRUN steps from the same state, and prints the medians
# and the ratios cfddem / LIGGGHTS (of particle-steps per second; > 1 means cfddem is faster).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
shared="${1:-$root/../shared}"
prog="${2:-}"
NRUN="${NRUN:-10000}"
REPS="${REPS:-5}"
MPIFLAGS="${MPIFLAGS:---bind-to none --mca mpi_yield_when_idle 1}"

[[ -d "$shared/anchors/liggghts" ]] || { echo "no anchors/liggghts under '$shared'" >&2; exit 2; }
if [[ -z "$prog" ]]; then
  prog="$(ls -t "$root"/build/*/bin/dem_throughput 2>/dev/null | head -1 || true)"
fi
[[ -x "$prog" ]] || { echo "dem_throughput not found (build it: cmake --build <build> --target dem_throughput)" >&2; exit 2; }

scratch="${SCRATCH:-$(mktemp -d /tmp/cfddem_compare.XXXXXX)}"
echo "compare_liggghts: scratch $scratch, dem_throughput $prog, $NRUN steps, $REPS repetitions (+1 warm-up)"
cp -r "$shared/." "$scratch/"
chmod -R u+w "$scratch"
lig="$scratch/anchors/liggghts"

# Settle the bed once with LIGGGHTS: the anchor's in.settle (as `run.sh B` does), but with the screen
# output kept: LIGGGHTS 3.8's insert/pack writes to the screen and crashes under run.sh's -screen none
# (segfault in Region::reset_random, seen here). Writes caseB/settled.restart and the CSVs.
if ! command -v liggghts > /dev/null 2>&1; then
  echo "compare_liggghts: installing LIGGGHTS (Debian packages, as the anchor's run.sh)"
  apt-get update > /dev/null && apt-get install -y liggghts libliggghts-dev openmpi-bin > "$scratch/apt.log" 2>&1
fi
if [[ ! -f "$lig/caseB/settled.restart" ]]; then
  echo "compare_liggghts: settling the bed with LIGGGHTS (in.settle, 100,000 steps, about 3 min)"
  (cd "$lig/caseB" && liggghts -in in.settle -var nsettle 100000 -log log.settle > settle.stdout 2>&1 &&
     python3 dump2csv.py settled.dump "$lig/settled_cavity.csv" "$lig/settled_cavity_full.csv") \
    > "$scratch/settle.log" 2>&1 || { tail -20 "$scratch/settle.log" "$lig/caseB/settle.stdout" >&2; exit 1; }
fi
bed="$lig/settled_cavity_full.csv"      # the state the restart holds (positions and velocities)
[[ -f "$bed" ]] || bed="$scratch/data/settled_cavity_full.csv"
echo "compare_liggghts: bed $bed"

times="$scratch/times.txt"
: > "$times"
now() { date +%s.%N; }
run_lig() {  # $1 = ranks
  local t0 t1 out loop
  out="$scratch/lig.out"
  t0=$(now)
  if [[ $1 == 1 ]]; then
    (cd "$lig/caseB" && liggghts -in in.bench -var nrun "$NRUN" -log none) > "$out" 2>&1
  else
    # shellcheck disable=SC2086
    (cd "$lig/caseB" && mpirun --allow-run-as-root -np 2 $MPIFLAGS liggghts -in in.bench -var nrun "$NRUN" -log none) > "$out" 2>&1
  fi
  t1=$(now)
  loop=$(awk '/^Loop time of/ && $9 > 0 {print $4}' "$out" | tail -1)
  echo "$(echo "$t1 - $t0" | bc -l) ${loop:-nan}"
}
run_cfd() {  # $1 = threads
  local t0 t1 json
  t0=$(now)
  json=$("$prog" --bed "$bed" --steps "$NRUN" --threads "$1" 2>/dev/null | tail -1)
  t1=$(now)
  echo "$(echo "$t1 - $t0" | bc -l) $(echo "$json" | python3 -c 'import json,sys; print(json.load(sys.stdin)["wall_time_s"])')"
  echo "$json" > "$scratch/cfd_last_$1.json"
}
# The two vCPUs of a VM need not be equally fast (the host may run other work beside either): a
# second core that gives 25 % less caps any static 2-way split at 1.6x. Measure each CPU alone,
# 1 thread pinned with taskset, before and after the rounds.
cpu_speeds() {
  local c out=""
  for c in $(seq 0 $(($(nproc) - 1))); do
    out="$out cpu$c $(taskset -c "$c" "$prog" --bed "$bed" --steps 2000 --threads 1 2>/dev/null | tail -1 |
      python3 -c 'import json,sys; print("%.3e" % json.load(sys.stdin)["particle_steps_per_second"])')"
  done
  echo "compare_liggghts: dem_throughput 1 thread pinned, particle-steps/s ($1):$out"
}
cpu_speeds before
for rep in $(seq 0 "$REPS"); do
  a=$(run_lig 1); b=$(run_lig 2); c=$(run_cfd 1); d=$(run_cfd 2)
  echo "$rep $a $b $c $d" >> "$times"
  echo "compare_liggghts: round $rep (wall loop): LIGGGHTS np1 $a | np2 $b | cfddem t1 $c | t2 $d$([[ $rep == 0 ]] && echo '  (warm-up)')"
done

cpu_speeds after

python3 - "$times" "$NRUN" "$scratch/cfd_last_1.json" <<'PY'
import json, statistics as st, sys
rows = [list(map(float, l.split())) for l in open(sys.argv[1])][1:]  # drop the warm-up
nrun = int(sys.argv[2]); info = json.load(open(sys.argv[3])); n = info["particles"]
# columns: rep, L1 wall, L1 loop, L2 wall, L2 loop, C1 wall, C1 loop, C2 wall, C2 loop
names = ["LIGGGHTS 1 rank", "LIGGGHTS 2 ranks", "cfddem 1 thread", "cfddem 2 threads"]
med = {}
print(f"\n{n} particles x {nrun} steps, {len(rows)} paired repetitions; pp contacts {info['pp_contacts']} "
      f"({info['contacts_per_particle']:.2f} per particle), wall contacts {info['wall_contacts']}")
print(f"{'run':18s} {'loop median s':>14s} {'(min)':>8s} {'wall median s':>14s} {'particle-steps/s (loop)':>24s}")
for k, name in enumerate(names):
    wall = [r[1 + 2 * k] for r in rows]; loop = [r[2 + 2 * k] for r in rows]
    med[k] = st.median(loop)
    print(f"{name:18s} {st.median(loop):14.3f} {min(loop):8.3f} {st.median(wall):14.3f} {n * nrun / st.median(loop):24.3e}")
def paired(a, b):  # median over repetitions of loop_a / loop_b (throughput ratio b-vs-a inverted)
    return st.median([r[2 + 2 * a] / r[2 + 2 * b] for r in rows])
print("\nthroughput ratios (median of the paired per-repetition ratios of loop times):")
print(f"  cfddem 1 thread  / LIGGGHTS 1 rank : {paired(0, 2):.2f}x")
print(f"  cfddem 2 threads / LIGGGHTS 2 ranks: {paired(1, 3):.2f}x")
print(f"  cfddem 2 threads / LIGGGHTS 1 rank : {paired(0, 3):.2f}x")
print(f"  speed-up from the 2nd core: cfddem {paired(2, 3):.2f}x, LIGGGHTS {paired(0, 1):.2f}x")
print(json.dumps({"particles": n, "steps": nrun, "repetitions": len(rows),
                  "liggghts_np1_loop_s": med[0], "liggghts_np2_loop_s": med[1],
                  "cfddem_t1_loop_s": med[2], "cfddem_t2_loop_s": med[3],
                  "ratio_t1_vs_np1": paired(0, 2), "ratio_t2_vs_np2": paired(1, 3),
                  "speedup_cfddem_2threads": paired(2, 3), "speedup_liggghts_2ranks": paired(0, 1)}))
PY

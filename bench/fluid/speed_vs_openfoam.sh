#!/bin/bash
# speed_vs_openfoam.sh SHARED DUCT_FLOW : issue 3's speed target, side by side in one invocation.
# Per round, one after the other: OpenFOAM icoFoam serial, cfddem's CollocatedPiso on 1 thread and
# on 2 threads, OpenFOAM on 2 MPI ranks (the anchor's decomposeParDict), all on the N = 12 cavity at
# Re 500 and the anchor's dt; prints each run's wall time to t_ss(1e-4) (the anchor's definition
# for OpenFOAM, duct_flow's for cfddem: the same 1516 steps) and the ratios of the round.
#   env: ROUNDS (default 1), SCRATCH (default /tmp/cfddem_speed_vs_openfoam), N (default 12),
#        NP2=0 skips the 2-rank OpenFOAM run. Timed runs take the lock /tmp/cfddem_bench.lock.
set -euo pipefail
SHARED=$(readlink -f "$1"); DF=$(readlink -f "$2")
ROUNDS=${ROUNDS:-1}; SCRATCH=${SCRATCH:-/tmp/cfddem_speed_vs_openfoam}; N=${N:-12}; NP2=${NP2:-1}
command -v icoFoam >/dev/null || { echo "installing OpenFOAM (Debian package openfoam)"; apt-get install -y openfoam >/dev/null; }
mkdir -p "$SCRATCH"
[ -d "$SCRATCH/shared" ] || { cp -r "$SHARED" "$SCRATCH/shared"; chmod -R u+w "$SCRATCH/shared"; }
A=$SCRATCH/shared/anchors/openfoam
CASE=$(printf "cav_N%02d" "$N")
LOCK=/tmp/cfddem_bench.lock
of_wall() {  # run dir -> wall to t_ss(1e-4) and t_ss
  python3 - "$A/tools" "$1" <<'PY'
import contextlib, io, sys
sys.path.insert(0, sys.argv[1])
with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
    import analyse  # the anchor's script, which prints its tables on import
r = analyse.analyse(sys.argv[2]); print("%.3f %.4f" % (r["wall_ss_0.0001"], r["t_ss_0.0001"]))
PY
}
ours() {  # threads -> wall to t_ss(1e-4) and t_ss
  flock $LOCK "$DF" --arrangement collocated --case cavity --cells-per-dh "$N" --re 500 --courant 0.11 \
    --threads "$1" --t-end 30 --steady-tol 1e-15 | tail -1 | python3 -c \
    "import json,sys; d=json.loads(sys.stdin.read()); print('%.3f %.4f %s' % (d['wall_time_to_steady_s'], d['t_ss_1e-4_s'], d['f_over_f0_first_cell']))"
}
echo "round | OpenFOAM 1 rank | cfddem 1 thread | cfddem 2 threads | OpenFOAM 2 ranks | 1v1 | 2v2 | ours 2 threads v OpenFOAM 1 rank   (wall to t_ss(1e-4) [s])"
for r in $(seq "$ROUNDS"); do
  rm -rf "$SCRATCH/of1" "$SCRATCH/of2"
  flock $LOCK "$A/tools/run_case.sh" "$CASE" "$SCRATCH/of1" 1 > "$SCRATCH/of1.log" 2>&1
  o1=$(of_wall "$SCRATCH/of1")
  c1=$(ours 1); c2=$(ours 2)
  o2="nan nan"
  if [ "$NP2" = 1 ]; then flock $LOCK "$A/tools/run_case.sh" "$CASE" "$SCRATCH/of2" 2 > "$SCRATCH/of2.log" 2>&1; o2=$(of_wall "$SCRATCH/of2"); fi
  python3 - "$r" "$o1" "$c1" "$c2" "$o2" "$(uptime | sed 's/.*average: //')" <<'PY'
import sys
r, o1, c1, c2, o2, load = sys.argv[1:]
o1, c1, c2, o2 = (float(x.split()[0]) for x in (o1, c1, c2, o2))
print("%s | %.2f | %.2f | %.2f | %.2f | %.2fx | %.2fx | %.2fx   (load %s; f/f0 first cell %s)" % (
    r, o1, c1, c2, o2, o1 / c1, o2 / c2, o1 / c2, load, sys.argv[3].split()[2]))
PY
done

#!/bin/bash
# speed_vs_openfoam.sh SHARED DUCT_FLOW : issue 3's speed target, side by side in one invocation.
# Per round, one after the other: OpenFOAM icoFoam serial, cfddem's CollocatedPiso on 1 thread and
# on 2 threads, OpenFOAM on 2 MPI ranks (the anchor's decomposeParDict), all on the N = 12 cavity at
# Re 500 and the anchor's dt; prints each run's wall time to t_ss(1e-4) (the anchor's definition
# for OpenFOAM, duct_flow's for cfddem: the same 1516 steps) and the ratios of the round.
# With CONT=1 (default) each round then also runs the steady-state route: cfddem with a
# continuation start (duct_flow --courant-start 1: steps of 1 dx/U until dP holds 1e-4 over 1 Dh/U,
# then the anchor's dt; the same fixed point) and, like for like, OpenFOAM with the same schedule
# (icoFoam at 1 dx/U for cfddem's number of start steps, restarted from that time at the anchor's
# dt); its wall time is both runs' (start-up included) up to t_ss(1e-4), the anchor's definition.
#   env: ROUNDS (default 1), SCRATCH (default /tmp/cfddem_speed_vs_openfoam), N (default 12),
#        NP2=0 skips the 2-rank OpenFOAM run, CONT=0 the continuation pair. Timed runs take the
#        lock /tmp/cfddem_bench.lock.
set -euo pipefail
SHARED=$(readlink -f "$1"); DF=$(readlink -f "$2")
ROUNDS=${ROUNDS:-1}; SCRATCH=${SCRATCH:-/tmp/cfddem_speed_vs_openfoam}; N=${N:-12}; NP2=${NP2:-1}; CONT=${CONT:-1}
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
ours_cont() {  # -> wall to t_ss(1e-4), t_ss, f/f0 (first cell), start steps
  flock $LOCK "$DF" --arrangement collocated --case cavity --cells-per-dh "$N" --re 500 --courant 0.11 \
    --courant-start 1 --threads 1 --t-end 30 --steady-tol 1e-15 | tail -1 | python3 -c \
    "import json,sys; d=json.loads(sys.stdin.read()); print('%.3f %.4f %s %d' % (d['wall_time_to_steady_s'], d['t_ss_1e-4_s'], d['f_over_f0_first_cell'], d['start_steps']))"
}
of_cont() {  # run dir, start steps -> wall to t_ss(1e-4), t_ss, f/f0 of icoFoam with the same schedule
  local run=$1 nstart=$2
  (source "$A/env.sh"; "$A/tools/prep_case.sh" "$A/cases/$CASE" "$run") > "$run.prep.log" 2>&1
  read -r dt uavg < <(awk '$1=="dt"{d=$2} $1=="Uavg"{u=$2} END{print d, u}' "$run/case.info")
  local h_over_u dt1 tsw
  h_over_u=$(python3 -c "print(0.02 / $N / $uavg)")
  dt1=$(python3 -c "print('%.9g' % $h_over_u)")               # 1 dx/U, as duct_flow --courant-start 1
  tsw=$(python3 -c "print('%.9g' % ($nstart * $h_over_u))")
  flock $LOCK bash -c "
    set -e; source '$A/env.sh'; cd '$run'
    sed -i -e 's/^deltaT .*/deltaT          $dt1;/' -e 's/^endTime .*/endTime         $tsw;/' \
           -e 's/^writeInterval .*/writeInterval   $tsw;/' system/controlDict
    stdbuf -oL icoFoam 2>&1 | python3 '$A/tools/tstamp.py' log.start stamps.start
    sed -i -e 's/^startFrom .*/startFrom       latestTime;/' -e 's/^deltaT .*/deltaT          $dt;/' \
           -e 's/^endTime .*/endTime         30;/' -e 's/^writeInterval .*/writeInterval   30;/' system/controlDict
    stdbuf -oL icoFoam 2>&1 | python3 '$A/tools/tstamp.py' log.icoFoam stamps.txt
    grep -q '^End' log.icoFoam"
  python3 - "$run" "$uavg" <<'PY'
import glob, os, statistics, sys
run, U = sys.argv[1], float(sys.argv[2])
t, p = [], []
for f in sorted(glob.glob(os.path.join(run, "postProcessing/pInlet/*/surfaceFieldValue.dat")),
                key=lambda f: float(os.path.basename(os.path.dirname(f)))):
    for line in open(f):
        if line.strip() and not line.startswith("#"):
            a = line.split(); t.append(float(a[0])); p.append(float(a[1]))
def stamps(f):
    ts, w, end = [], [], None
    for line in open(os.path.join(run, f)):
        a = line.split()
        if a[0] == "END": end = float(a[1])
        else: ts.append(float(a[0])); w.append(float(a[1]))
    return ts, w, end
ts1, w1, end1 = stamps("stamps.start")
ts2, w2, _ = stamps("stamps.txt")
dp = statistics.mean([pi for ti, pi in zip(t, p) if ti >= 0.9 * t[-1]])  # the anchor's steady value
last_bad = max(i for i in range(len(t)) if abs(p[i] - dp) / dp > 1e-4)
tk = t[last_bad + 1]
nearest = lambda ts, w: w[min(range(len(ts)), key=lambda i: abs(ts[i] - tk))]
wall = end1 + nearest(ts2, w2) if tk > ts1[-1] else nearest(ts1, w1)  # t_ss in the restart, or already in the start
print("%.3f %.4f %.7f" % (wall, tk, 2.0 * dp / (8.5 * U * U) * 500.0 / 56.9083))
PY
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
  if [ "$CONT" = 1 ]; then
    cc=$(ours_cont); rm -rf "$SCRATCH/ofc"; oc=$(of_cont "$SCRATCH/ofc" "$(echo "$cc" | cut -d' ' -f4)")
    python3 - "$r" "$o1" "$cc" "$oc" <<'PY'
import sys
r, o1, cc, oc = sys.argv[1:]
o1w, ccw, ocw = (float(x.split()[0]) for x in (o1, cc, oc))
print("%s | continuation start, 1 core: cfddem %.2f s (t_ss %s s, f/f0 %s, %s start steps), OpenFOAM same schedule %.2f s "
      "(t_ss %s s, f/f0 %s) | against OpenFOAM's plain run %.2fx, like for like %.2fx" % (
    r, ccw, cc.split()[1], cc.split()[2], cc.split()[3], ocw, oc.split()[1], oc.split()[2], o1w / ccw, ocw / ccw))
PY
  fi
done

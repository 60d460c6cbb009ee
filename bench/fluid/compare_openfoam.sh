#!/bin/bash
# SPDX-License-Identifier: MIT
# Side-by-side comparison of cfddem's duct_flow with the OpenFOAM icoFoam anchor (shared/anchors/openfoam)
# on the straight duct and the duct-cavity scene at Re 500, N = 8, 10, 12 cells per Dh, plus the
# Re 1241 centre-plane comparison against the anchor's CSV. One invocation runs everything, sequentially
# (timings never overlap), and prints one table.
#
# Usage: bench/fluid/compare_openfoam.sh [path/to/duct_flow]
#   env: SCRATCH (default /tmp/cfddem_fluid_compare), REUSE_OPENFOAM=1 reuses finished anchor runs,
#        COURANT (duct_flow dt = COURANT dx / U_avg, default 4), THREADS (duct_flow OpenMP threads, default 1),
#        COLLOCATED=0 skips the collocated (icoFoam-equivalent) runs, which use the anchor's dt
#        (COLLOCATED_COURANT, default 0.11 dx/U_avg at Re 500; 0.5 at Re 50) and run to the anchor's
#        endTime (straight 15 s, cavity 30 s, Re 50 200 s), so that the final values compare directly;
#        the cavity also with a continuation start (--courant-start 1: the same fixed point, sooner).
set -e
HERE=$(dirname "$(readlink -f "$0")")
DUCT_FLOW=${1:-$HERE/../../build/fluid/bin/duct_flow}
DUCT_FLOW=$(readlink -f "$DUCT_FLOW")
[ -x "$DUCT_FLOW" ] || { echo "duct_flow not found at $DUCT_FLOW (build the duct_flow target first)"; exit 2; }
SCRATCH=${SCRATCH:-/tmp/cfddem_fluid_compare}
COURANT=${COURANT:-4}
THREADS=${THREADS:-1}
mkdir -p "$SCRATCH"
if [ ! -d "$SCRATCH/shared" ]; then cp -r /work/shared "$SCRATCH/shared"; chmod -R u+w "$SCRATCH/shared"; fi
ANCHOR=$SCRATCH/shared/anchors/openfoam
RUNROOT=$SCRATCH/ofruns
if ! command -v icoFoam > /dev/null; then
  echo "[$(date +%T)] installing OpenFOAM (Debian package openfoam)"; apt-get install -y openfoam > "$SCRATCH/apt.log" 2>&1
fi
if [ "${REUSE_OPENFOAM:-0}" = 1 ] && [ -f "$RUNROOT/summary.json" ]; then
  echo "[$(date +%T)] reusing OpenFOAM runs in $RUNROOT"
else
  echo "[$(date +%T)] OpenFOAM anchor runs (straight duct and cavity, N = 8 10 12) in $RUNROOT"
  RUNROOT=$RUNROOT "$ANCHOR/run.sh" cases duct cav > "$SCRATCH/openfoam.log" 2>&1
  python3 "$ANCHOR/tools/analyse.py" "$RUNROOT" > "$SCRATCH/openfoam_tables.md"
fi
# Diagnostic: viscous-dominated cavity (Re 50, N = 8), where convection hardly matters, so that the
# wall closures can be compared alone (OpenFOAM's cell-centred wall gradient ~ cfddem --wall half).
if [ ! -f "$SCRATCH/ofruns_extra/cav_Re50_N08/log.icoFoam" ] || [ "${REUSE_OPENFOAM:-0}" != 1 ]; then
  echo "[$(date +%T)] OpenFOAM cavity Re 50 N=8 (wall-closure diagnostic)"
  (cd "$ANCHOR/tools" && python3 -c "
import sys; sys.path.insert(0, '.')
from gen_cases import write_case, DH, NU
U = 50 * NU / DH; dt = 0.5 * (DH / 8) / U
write_case('../cases', 'cav_Re50_N08', 'cavity', 8, 50, float('%.6g' % dt), 200.0, 0.5, 'GAMG', 2, None)")
  "$ANCHOR/tools/run_case.sh" cav_Re50_N08 "$SCRATCH/ofruns_extra/cav_Re50_N08" 1 > "$SCRATCH/openfoam_re50.log" 2>&1
fi
OURS=$SCRATCH/duct_flow; mkdir -p "$OURS"
for w in half quadratic; do
  echo "[$(date +%T)] duct_flow cavity Re 50 N=8 --wall $w"
  "$DUCT_FLOW" --case cavity --cells-per-dh 8 --re 50 --courant 0.5 --threads "$THREADS" --t-end 200 --wall $w > "$OURS/cavity_re50_$w.log"
done
for n in 8 10 12; do
  echo "[$(date +%T)] duct_flow straight N=$n"
  "$DUCT_FLOW" --case straight --cells-per-dh $n --re 500 --courant "$COURANT" --threads "$THREADS" --t-end 15 > "$OURS/straight_$n.log"
  echo "[$(date +%T)] duct_flow cavity N=$n"
  "$DUCT_FLOW" --case cavity --cells-per-dh $n --re 500 --courant "$COURANT" --threads "$THREADS" --t-end 40 \
      --csv "$OURS/cavity_$n.csv" > "$OURS/cavity_$n.log"
done
if [ "${COLLOCATED:-1}" = 1 ]; then
  CC=${COLLOCATED_COURANT:-0.11}
  echo "[$(date +%T)] duct_flow --arrangement collocated cavity Re 50 N=8 (dt = 0.5 dx/U, the anchor's)"
  "$DUCT_FLOW" --arrangement collocated --case cavity --cells-per-dh 8 --re 50 --courant 0.5 --threads "$THREADS" --t-end 200 \
      --steady-tol 1e-15 > "$OURS/collocated_cavity_re50.log"
  for n in 8 10 12; do
    echo "[$(date +%T)] duct_flow --arrangement collocated straight N=$n (dt = $CC dx/U)"
    "$DUCT_FLOW" --arrangement collocated --case straight --cells-per-dh $n --re 500 --courant "$CC" --threads "$THREADS" \
        --t-end 15 > "$OURS/collocated_straight_$n.log"
    echo "[$(date +%T)] duct_flow --arrangement collocated cavity N=$n (dt = $CC dx/U)"
    "$DUCT_FLOW" --arrangement collocated --case cavity --cells-per-dh $n --re 500 --courant "$CC" --threads "$THREADS" \
        --t-end 30 --steady-tol 1e-15 > "$OURS/collocated_cavity_$n.log"
    echo "[$(date +%T)] duct_flow --arrangement collocated cavity N=$n, continuation start (--courant-start 1, then dt = $CC dx/U)"
    "$DUCT_FLOW" --arrangement collocated --case cavity --cells-per-dh $n --re 500 --courant "$CC" --courant-start 1 \
        --threads "$THREADS" --t-end 30 --steady-tol 1e-15 > "$OURS/collocated_cavity_cont_$n.log"
  done
fi
echo "[$(date +%T)] duct_flow cavity Re 1241 N=12 (centre plane vs the anchor's symmetric t = 15 s sample)"
"$DUCT_FLOW" --case cavity --cells-per-dh 12 --re 1241 --courant 1 --threads "$THREADS" --t-end 15 --steady-tol 1e-12 \
    --compare-csv "$ANCHOR/cav_Re1241_N12_t15_symmetric_centreplane.csv" > "$OURS/cavity_re1241.log"
python3 "$HERE/compare_openfoam.py" "$RUNROOT/summary.json" "$OURS" "$SCRATCH/ofruns_extra/cav_Re50_N08"

#!/bin/bash
# SPDX-License-Identifier: MIT
# Grid study of the duct-cavity f/f0 at Re 500 with duct_flow: every scheme of SCHEMES on every grid of
# NS (cells per Dh), serially, one thread, each with its dP history; then grid_study.py prints a table
# per scheme (time means over the last WINDOW seconds of runs that did not settle), the Celik/GCI
# estimate of each consecutive triplet and, with REFERENCE, every run's error and a CSV (CSV).
#
# Usage: bench/fluid/grid_study.sh [path/to/duct_flow]
#   env: NS (default "8 10 12 16 20 24"), SCHEMES (default "upwind:quadratic tvd:quadratic"; entries
#        convection:wall[:courant[:spinup]] for the staggered arrangement, convection
#        upwind|tvd|linear-upwind|collocated-upwind, wall quadratic|half, courant dt in dx/U_avg (default
#        COURANT), spinup: first run to t = spinup s with dt = COURANT dx/U_avg, then from that state with
#        courant's dt to T_END (a time-accurate window for flows that do not settle); or
#        collocated[:courant] for --arrangement collocated, default courant 0.11, the OpenFOAM anchor's),
#        COURANT (default 4), T_END (default 40; collocated runs: T_END_COLLOCATED, default 30),
#        OUT (default /tmp/cfddem_grid_study), REUSE=1 keeps finished runs (and spin-ups), KEEP_STATE=1
#        writes each run's final state next to its log (to continue it with --load-state), WINDOW (default 10 s),
#        SERIES (what grid_study.py tabulates, default SCHEMES; entries may combine runs: A|B takes
#        per grid the first of A, B with a run), REFERENCE (a number or SERIES@N1/N2/N3, see
#        grid_study.py), CSV (file for the error table). NS_TABLE: the grids tabulated (default NS).
#        N = 24 takes a few minutes per scheme on one core; the collocated arrangement ~20x longer.
set -e
HERE=$(dirname "$(readlink -f "$0")")
DUCT_FLOW=$(readlink -f "${1:-$HERE/../../build/fluid/bin/duct_flow}")
[ -x "$DUCT_FLOW" ] || { echo "duct_flow not found at $DUCT_FLOW"; exit 2; }
NS=${NS:-"8 10 12 16 20 24"}
SCHEMES=${SCHEMES:-"upwind:quadratic tvd:quadratic"}
OUT=${OUT:-/tmp/cfddem_grid_study}
mkdir -p "$OUT"
for s in $SCHEMES; do
  IFS=: read -r conv wall courant spinup <<< "$s"
  if [ "$conv" = collocated ]; then
    courant=$wall; name=collocated${courant:+_C$courant}
    args=(--arrangement collocated --courant "${courant:-0.11}" --t-end "${T_END_COLLOCATED:-30}")
  else
    name=${conv}_${wall}${courant:+_C$courant}${spinup:+_spinup$spinup}
    args=(--convection "$conv" --wall "$wall" --courant "${courant:-${COURANT:-4}}" --t-end "${T_END:-40}")
  fi
  for n in $NS; do
    log="$OUT/${name}_$n.log"
    if [ "${REUSE:-0}" = 1 ] && grep -q '^{' "$log" 2>/dev/null; then continue; fi
    start=()
    if [ -n "$spinup" ] && ! { [ "${REUSE:-0}" = 1 ] && [ -f "$OUT/${name}_$n.spinup.ckpt" ] &&
                                 grep -q '^{' "$OUT/${name}_$n.spinup.log" 2>/dev/null; }; then
      echo "[$(date +%T)] duct_flow cavity Re 500 N=$n spin-up to $spinup s, dt = ${COURANT:-4} dx/U"
      "$DUCT_FLOW" --case cavity --cells-per-dh "$n" --re 500 --threads 1 --convection "$conv" --wall "$wall" \
          --courant "${COURANT:-4}" --t-end "$spinup" --history "$OUT/${name}_$n.spinup.hist" \
          --save-state "$OUT/${name}_$n.spinup.ckpt" > "$OUT/${name}_$n.spinup.log"
    fi
    [ -n "$spinup" ] && start=(--load-state "$OUT/${name}_$n.spinup.ckpt")
    [ "${KEEP_STATE:-0}" = 1 ] && start+=(--save-state "$OUT/${name}_$n.ckpt")
    echo "[$(date +%T)] duct_flow cavity Re 500 N=$n ${args[*]} ${start[*]}"
    "$DUCT_FLOW" --case cavity --cells-per-dh "$n" --re 500 --threads 1 "${args[@]}" "${start[@]}" \
        --history "$OUT/${name}_$n.hist" > "$log"
  done
done
HERE=$HERE python3 "$HERE/grid_study.py" "$OUT" "${NS_TABLE:-$NS}" "${SERIES:-$SCHEMES}" --window "${WINDOW:-10}" \
    ${REFERENCE:+--reference "$REFERENCE"} ${CSV:+--csv "$CSV"}

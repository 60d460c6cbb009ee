#!/bin/bash
# SPDX-License-Identifier: MIT
# Grid study of the duct-cavity f/f0 at Re 500 with duct_flow: every scheme of SCHEMES on every grid of
# NS (cells per Dh), serially, then a table and the Celik/GCI estimate of each consecutive triplet.
#
# Usage: bench/fluid/grid_study.sh [path/to/duct_flow]
#   env: NS (default "8 10 12 16 20 24"), SCHEMES (default "upwind:quadratic tvd:quadratic"; entries
#        convection:wall with convection upwind|tvd|collocated-upwind and wall quadratic|half),
#        COURANT (default 4), T_END (default 40), OUT (default /tmp/cfddem_grid_study), REUSE=1 keeps
#        finished runs. N = 24 takes a few minutes per scheme on one core.
set -e
HERE=$(dirname "$(readlink -f "$0")")
DUCT_FLOW=$(readlink -f "${1:-$HERE/../../build/fluid/bin/duct_flow}")
[ -x "$DUCT_FLOW" ] || { echo "duct_flow not found at $DUCT_FLOW"; exit 2; }
NS=${NS:-"8 10 12 16 20 24"}
SCHEMES=${SCHEMES:-"upwind:quadratic tvd:quadratic"}
OUT=${OUT:-/tmp/cfddem_grid_study}
mkdir -p "$OUT"
for s in $SCHEMES; do
  conv=${s%%:*}; wall=${s##*:}
  for n in $NS; do
    log="$OUT/${conv}_${wall}_$n.log"
    if [ "${REUSE:-0}" = 1 ] && grep -q '^{' "$log" 2>/dev/null; then continue; fi
    echo "[$(date +%T)] duct_flow cavity Re 500 N=$n --convection $conv --wall $wall"
    "$DUCT_FLOW" --case cavity --cells-per-dh "$n" --re 500 --threads 1 --courant "${COURANT:-4}" \
        --t-end "${T_END:-40}" --convection "$conv" --wall "$wall" > "$log"
  done
done
HERE=$HERE python3 "$HERE/grid_study.py" "$OUT" "$NS" "$SCHEMES"

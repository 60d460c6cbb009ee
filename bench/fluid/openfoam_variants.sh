#!/bin/bash
# SPDX-License-Identifier: MIT
# OpenFOAM icoFoam variants of the anchor's duct-cavity cases (Re 500), for the cfddem/OpenFOAM
# difference study in docs/fluid.md: the anchor case with only deltaT changed (cav_N08 at 2x and 0.5x,
# cav_N12 at 0.5x) and with div(phi,U) Gauss limitedLinearV 1 (N = 8, 12, 16). Prints f/f0 (analytic f0)
# from the final inlet-patch pressure. Serial; about 10-15 min on the loaded 2-core machine.
#
# Usage: bench/fluid/openfoam_variants.sh   (after bench/fluid/compare_openfoam.sh, whose meshed anchor
#        runs in $SCRATCH/ofruns are copied)
#   env: SCRATCH (default /tmp/cfddem_fluid_compare), OUT (default $SCRATCH/ofvariants)
set -e
SCRATCH=${SCRATCH:-/tmp/cfddem_fluid_compare}
OUT=${OUT:-$SCRATCH/ofvariants}
ANCHOR=$SCRATCH/shared/anchors/openfoam
RUNROOT=$SCRATCH/ofruns
[ -d "$RUNROOT/cav_N08" ] && [ -d "$RUNROOT/cav_N12" ] || { echo "run bench/fluid/compare_openfoam.sh first"; exit 2; }
source "$ANCHOR/env.sh"
mkdir -p "$OUT"
variant() {  # name base-run deltaT-factor|- div-scheme|- [endTime]
  local name=$1 base=$2 fdt=$3 div=$4 tend=$5 d=$OUT/$1
  [ -f "$d/done" ] && return
  rm -rf "$d"; mkdir -p "$d"; cp -r "$RUNROOT/$base/0" "$RUNROOT/$base/constant" "$RUNROOT/$base/system" "$d/"
  if [ "$fdt" != - ]; then
    dt=$(awk '/^deltaT/ {gsub(";", "", $2); print $2}' "$d/system/controlDict")
    sed -i "s/^deltaT .*/deltaT          $(python3 -c "print('%.7g' % ($dt * $fdt))");/" "$d/system/controlDict"
  fi
  [ "$div" != - ] && sed -i "s/div(phi,U) .*/div(phi,U)      Gauss $div;/" "$d/system/fvSchemes"
  [ -n "$tend" ] && sed -i "s/^endTime .*/endTime         $tend;/" "$d/system/controlDict"
  echo "[$(date +%T)] icoFoam $name"
  (cd "$d" && icoFoam > log.icoFoam 2>&1 && touch done)
}
variant cav_N08_dt2 cav_N08 2 -
variant cav_N08_dthalf cav_N08 0.5 -
variant cav_N12_dthalf cav_N12 0.5 - 20
variant cav_N08_llV cav_N08 - "limitedLinearV 1"
variant cav_N12_llV cav_N12 - "limitedLinearV 1"
if [ ! -f "$OUT/cav_N16_llV/log.icoFoam" ]; then  # N = 16 is not among compare_openfoam.sh's runs: mesh it
  rm -rf "$ANCHOR/cases/cav_N16_llV"; cp -r "$ANCHOR/cases/cav_N16" "$ANCHOR/cases/cav_N16_llV"
  sed -i "s/div(phi,U) .*/div(phi,U)      Gauss limitedLinearV 1;/" "$ANCHOR/cases/cav_N16_llV/system/fvSchemes"
  echo "[$(date +%T)] icoFoam cav_N16_llV"
  "$ANCHOR/tools/run_case.sh" cav_N16_llV "$OUT/cav_N16_llV" 1 > "$OUT/cav_N16_llV.log" 2>&1
fi
python3 - "$OUT" <<'PY'
import os, sys
out = sys.argv[1]
u, re_, fre = 500 * 1.0023e-6 / 0.02, 500.0, 56.9083
print("| variant | t_end [s] | dP [m2/s2] | f/f0 (analytic f0) | dP change over the last 20 % |")
print("|---|---|---|---|---|")
for name in sorted(os.listdir(out)):
    f = os.path.join(out, name, "postProcessing", "pInlet", "0", "surfaceFieldValue.dat")
    if not os.path.exists(f):
        continue
    rows = [l.split() for l in open(f) if l.strip() and not l.startswith("#")]
    t, dp = float(rows[-1][0]), float(rows[-1][1])
    dp80 = float(rows[int(0.8 * len(rows))][1])
    print("| %s | %.2f | %.6e | %.4f | %.1e |" % (name, t, dp, 2 * dp / (8.5 * u * u) * re_ / fre, abs(dp / dp80 - 1)))
PY

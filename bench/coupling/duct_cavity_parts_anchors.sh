#!/bin/bash
# SPDX-License-Identifier: MIT
# duct_cavity_parts_anchors.sh SHARED DUCT_CAVITY_PARTS BED [STEPS]
#
# The duct-cavity step's parts beside the anchors, in one invocation (docs/validation.md, "Run time
# and where it goes"): duct_cavity_parts on the bed (coupled step per part, DEM alone and fluid alone,
# 1 and 2 threads; with --liggghts the DEM alone also through dem::Engine with LIGGGHTS' contact
# treatment and through LIGGGHTS 3.8 itself), then OpenFOAM's icoFoam (the Debian package, v1912) on
# the anchor's cav_Re1241_N12 case, the same cavity, grid (12 cells per Dh, 16,416 cells) and Re,
# for the same steps at the coupling time 4.3e-3 s from rest with the full inlet (what
# duct_cavity_parts' fluid alone runs): its ExecutionTime per step after the first, beside cfddem's.
#   SHARED: the anchors' folder (anchors/openfoam/cases, tools); STEPS: coupling steps (default 10).
#   env: SCRATCH (default /tmp/cfddem_parts_anchors). Timed runs take the lock /tmp/cfddem_bench.lock.
set -euo pipefail
SHARED=$(readlink -f "$1"); PARTS=$(readlink -f "$2"); BED=$(readlink -f "$3"); STEPS=${4:-10}
SCRATCH=${SCRATCH:-/tmp/cfddem_parts_anchors}
LOCK=/tmp/cfddem_bench.lock
command -v icoFoam >/dev/null || { echo "installing OpenFOAM (Debian package openfoam)"; apt-get install -y openfoam >/dev/null; }
mkdir -p "$SCRATCH"
A=$SHARED/anchors/openfoam
TC=0.0043  # the coupling step of the validation configuration [s] (1000 x 4.3e-6 s)

echo "== cfddem: duct_cavity_parts --bed $BED --steps $STEPS --threads 1,2 --liggghts"
flock $LOCK "$PARTS" --bed "$BED" --steps "$STEPS" --threads 1,2 --liggghts | tee "$SCRATCH/parts.txt"

echo "== OpenFOAM icoFoam: cav_Re1241_N12 at dt = $TC s, $((STEPS + 1)) steps from rest, serial"
RUN=$SCRATCH/of
(source "$A/env.sh"; "$A/tools/prep_case.sh" "$A/cases/cav_Re1241_N12" "$RUN") > "$SCRATCH/prep.log" 2>&1
END=$(python3 -c "print('%.6g' % (($STEPS + 1) * $TC))")
sed -i -e "s/^deltaT .*/deltaT          $TC;/" -e "s/^endTime .*/endTime         $END;/" \
       -e "s/^writeInterval .*/writeInterval   $END;/" "$RUN/system/controlDict"
flock $LOCK bash -c "source '$A/env.sh'; cd '$RUN'; icoFoam > log.icoFoam 2>&1"
grep -q '^End' "$RUN/log.icoFoam" || { echo "icoFoam did not finish: $RUN/log.icoFoam"; exit 1; }

python3 - "$SCRATCH/parts.txt" "$RUN/log.icoFoam" "$STEPS" <<'PY'
import json, re, sys
parts, log, steps = sys.argv[1], sys.argv[2], int(sys.argv[3])
rows = [json.loads(l) for l in open(parts) if l.startswith("{")]
exe = [float(m.group(1)) for m in re.finditer(r"^ExecutionTime = ([0-9.eE+-]+) s", open(log).read(), re.M)]
of_step = (exe[-1] - exe[0]) / (len(exe) - 1)  # per step after the first (mesh and set-up excluded)
fluid1 = next(r["fluid_alone_s"] for r in rows if r.get("threads") == 1 and "fluid_alone_s" in r)
print(f"\nfluid anchor: icoFoam {of_step:.4f} s per step (serial, {len(exe) - 1} steps), "
      f"cfddem CollocatedPiso alone {fluid1:.4f} s on 1 thread: {of_step / fluid1:.2f}x")
eng = {r["threads"]: r["seconds_per_coupling_step"] for r in rows if r.get("anchor") == "dem::Engine"}
lg = [r["seconds_per_coupling_step"] for r in rows if r.get("anchor") == "dem::Liggghts"]
if lg and 1 in eng:
    print(f"dem anchor: LIGGGHTS {lg[0]:.4f} s per coupling step (1 rank), dem::Engine {eng[1]:.4f} s on 1 thread: "
          f"{lg[0] / eng[1]:.2f}x" + (f"; on 2 threads {eng[2]:.4f} s" if 2 in eng else ""))
coupled = {r["threads"]: r for r in rows if "coupled_step_s" in r}
for t, r in sorted(coupled.items()):
    print(f"coupled step, {t} thread(s): {r['coupled_step_s']:.4f} s = DEM {r['coupled_dem_s']:.4f} + void fraction "
          f"{r['coupled_void_fraction_s']:.4f} + forces {r['coupled_forces_s']:.4f} + fluid {r['coupled_fluid_s']:.4f} "
          f"(+ the rest)")
PY

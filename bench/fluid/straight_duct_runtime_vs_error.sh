#!/bin/bash
# SPDX-License-Identifier: MIT
# Run time against error of the straight square duct: f Re of the fully developed laminar flow against
# the series value 56.9083 (docs/fluid.md; Shah and London 1978), over the grid (cells per Dh), for
# both arrangements (staggered fluid::Piso, collocated fluid::CollocatedPiso), with duct_flow, serially
# on one thread. Prints a table and writes bench/runtime_error_csv.hpp's CSV (scene straight_duct,
# parameter cells_per_dh, run time = duct_flow's CPU time to its steady state, one thread).
#
# Usage: bench/fluid/straight_duct_runtime_vs_error.sh [path/to/duct_flow]
#   env: NS (default "4 6 8 12 16"), RE (default 100), T_END (default 50 Dh/U_avg: the steady test needs
#        dP within 1e-6 over 5 Dh/U), OUT (default /tmp/cfddem_straight_duct), CSV (default
#        $OUT/straight_duct.csv)
set -euo pipefail
HERE=$(dirname "$(readlink -f "$0")")
DUCT_FLOW=$(readlink -f "${1:-$HERE/../../build/release/bin/duct_flow}")
[ -x "$DUCT_FLOW" ] || { echo "duct_flow not found at $DUCT_FLOW (cmake --build --preset release --target duct_flow)"; exit 2; }
NS=${NS:-"4 6 8 12 16"}
RE=${RE:-100}
OUT=${OUT:-/tmp/cfddem_straight_duct}
CSV=${CSV:-$OUT/straight_duct.csv}
# 50 Dh / U_avg with Dh = 0.02 m and nu = 1.0023e-6 m^2/s (duct_flow's scene and default viscosity)
T_END=${T_END:-$(python3 -c "print(50 * 0.02 / ($RE * 1.0023e-6 / 0.02))")}
mkdir -p "$OUT"
for arr in staggered collocated; do
  for n in $NS; do
    log="$OUT/${arr}_$n.log"
    echo "[$(date +%T)] duct_flow straight Re $RE N=$n --arrangement $arr" >&2
    # each arrangement's default step: staggered Courant 4 (its steady state does not depend on dt),
    # collocated 0.11 (the OpenFOAM anchor's; its steady state depends on dt, as icoFoam's does)
    "$DUCT_FLOW" --case straight --cells-per-dh "$n" --re "$RE" --threads 1 --arrangement "$arr" \
      --t-end "$T_END" >"$log"
  done
done
python3 - "$OUT" "$NS" "$CSV" <<'EOF'
import json, sys
out, ns, csv = sys.argv[1], sys.argv[2].split(), sys.argv[3]
F_RE = 56.9083  # fully developed laminar square duct, f = 2 dp Dh / (L rho U^2) (docs/fluid.md)
rows = []
for arr in ("staggered", "collocated"):
    for n in ns:
        with open("%s/%s_%s.log" % (out, arr, n)) as f:
            r = json.loads([l for l in f if l.startswith("{")][-1])
        err = abs(r["f_re"] / F_RE - 1.0)
        cpu = r["cpu_time_to_steady_s"] if r["steady"] else r["cpu_time_s"]
        rows.append((arr, int(n), r["cells"], r["f_re"], err, cpu, r["steady"]))
print("| arrangement | N | cells | f Re | error | CPU [s] | steady |")
print("|---|---|---|---|---|---|---|")
for a, n, c, f, e, w, s in rows:
    print("| %s | %d | %d | %.4f | %.2e | %.2f | %s |" % (a, n, c, f, e, w, s))
with open(csv, "w") as f:
    f.write("scene,configuration,parameter,value,error,cpu_time_s\n")
    for a, n, c, fr, e, w, s in rows:
        f.write("straight_duct,%s%s,cells_per_dh,%d,%.6g,%.6g\n" % (a, "" if s else " (not steady)", n, e, w))
print("CSV: %s" % csv)
EOF

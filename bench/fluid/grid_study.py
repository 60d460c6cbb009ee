#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Table of grid_study.sh runs: f/f0 per scheme and grid, x asymmetry, steadiness, and Celik/GCI
(compare_openfoam.celik, Fs = 1.25) of every consecutive grid triplet.
Usage: grid_study.py OUT_DIR "NS" "SCHEMES" """
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_openfoam import celik, last_json  # noqa: E402

out, ns, schemes = sys.argv[1], [int(n) for n in sys.argv[2].split()], sys.argv[3].split()
for s in schemes:
    conv, wall = s.split(":")
    rows = []
    for n in ns:
        p = os.path.join(out, "%s_%s_%d.log" % (conv, wall, n))
        if os.path.exists(p):
            try:
                rows.append((n, last_json(p)))
            except (IndexError, ValueError):
                pass
    print("\n## --convection %s --wall %s: cavity Re 500, f/f0 (analytic f0)" % (conv, wall))
    print("| N | cells | f/f0 | f/f0 first-cell dP | steady (1e-6) | t_ss 1e-4 [s] | x asymmetry / U_avg | wall [s] |")
    print("|---|---|---|---|---|---|---|---|")
    for n, r in rows:
        print("| %d | %d | %.4f | %.4f | %s | %.1f | %s | %.1f |" % (
            n, r["cells"], r["f_over_f0"], r["f_over_f0_first_cell"], r["steady"], r["t_ss_1e-4_s"],
            "%.1e" % r["x_asymmetry_over_uavg"] if "x_asymmetry_over_uavg" in r else "-", r["wall_time_s"]))
    if len(rows) >= 3:
        print("\n| triplet | p | extrapolated | GCI_fine | asymptotic ratio |")
        print("|---|---|---|---|---|")
        for i in range(len(rows) - 2):
            tr = rows[i:i + 3]
            c = celik([r["f_over_f0"] for _, r in tr], [n for n, _ in tr])
            name = "/".join(str(n) for n, _ in tr)
            if c:
                print("| %s | %.2f | %.4f | %.2f %% | %.2f |" % (name, c["p"], c["ext"], 100 * c["gci"], c["asym"]))

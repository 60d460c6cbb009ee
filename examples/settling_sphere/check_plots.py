#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""ctest example_settling_sphere_plots: a short run's headline data and plots. fall_time_error.csv has
one row per d/dx of the run with finite errors of both variants, the corrected one smaller in size
(the regularised-Stokeslet correction removes most of the self-induced velocity, docs/coupling.md),
and the plots are PNG files (when gnuplot is installed).
Usage: check_plots.py SETTLING_SPHERE OUT_DIR"""
import csv, math, os, shutil, subprocess, sys

exe, out = sys.argv[1], sys.argv[2]
dpdx = [0.3, 0.6]
subprocess.run([exe, "--out", out, "fall_height=0.03", "drag_table=false", "dpdx=[0.3,0.6]"], check=True,
               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
rows = list(csv.DictReader(open(os.path.join(out, "fall_time_error.csv"))))
assert [float(r["dp_over_dx"]) for r in rows] == dpdx, rows
for r in rows:
    u, c = float(r["uncorrected_error_pct"]), float(r["corrected_error_pct"])
    assert math.isfinite(u) and math.isfinite(c), r
    assert abs(c) < abs(u), "the correction did not reduce the error: %s" % r
if shutil.which("gnuplot"):
    for png in ("fall_time_error.png", "velocity.png", "velocity_zoom.png"):
        with open(os.path.join(out, png), "rb") as f:
            assert f.read(4) == b"\x89PNG", png
    gp = open(os.path.join(out, "plot.gp")).read()
    assert "set key outside" in gp and "dt 2" in gp, "plot.gp: key outside and the uncorrected dashed"
else:
    print("gnuplot not found: the PNG checks skipped")
print("example_settling_sphere_plots: ok")

#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Checks a duct_cavity --run parametric folder (ctest example_duct_cavity_parametric): the nine case
folders with their summaries, parametric_summary.csv / .md with one row per case (Re x chi =
{600, 800, 1000} x {1.5, 2, 2.5}) and the four plots. Usage: check_parametric.py DIR
"""
import csv
import json
import os
import sys

d = sys.argv[1]
cases = [(re, chi) for re in (600, 800, 1000) for chi in (1.5, 2.0, 2.5)]
rows = list(csv.DictReader(open(os.path.join(d, "parametric_summary.csv"))))
errors = []
if len(rows) != 9:
    errors.append(f"{len(rows)} rows in parametric_summary.csv, not 9")
for (re, chi), row in zip(cases, rows):
    name = f"re{re}_chi{chi:.1f}"
    s = json.load(open(os.path.join(d, name, "summary.json")))
    if row["case"] != name or float(row["re"]) != re or float(row["chi"]) != chi or s["re"] != re or s["chi"] != chi:
        errors.append(f"row {row['case']} / {name}: re {row['re']} chi {row['chi']}")
    if s["configuration"] != "parametric":
        errors.append(f"{name}: configuration {s['configuration']}")
    cfg = json.load(open(os.path.join(d, name, "configuration.json")))
    if cfg["restitution_pp"] != 0.69 or cfg["friction_pp"] != 0.4 or cfg["youngs_pw"] != 3e6:
        errors.append(f"{name}: not the parametric contact table")
md = open(os.path.join(d, "parametric_summary.md")).read().splitlines()
if len(md) != 11:
    errors.append(f"parametric_summary.md has {len(md)} lines, not 11")
for png in ("parametric_n_res_over_n0.png", "parametric_incline_deg.png", "parametric_f_over_f0.png",
            "parametric_top_lines_re1000.png"):
    if not os.path.isfile(os.path.join(d, png)) or os.path.getsize(os.path.join(d, png)) == 0:
        errors.append(f"{png} missing")
for e in errors:
    print("check_parametric: FAILED: " + e)
print(f"check_parametric: {9 - min(9, len(errors))} of 9 cases checked, {len(errors)} problems")
sys.exit(1 if errors else 0)

#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""duct_cavity --resume (ctest example_duct_cavity_parametric, after check_parametric.py): in a finished
--run parametric folder, one case loses its summary.json and another's configuration.json is changed;
a third's configuration.json lacks an entry at its default (as from an older build), a fourth's
lacks void_fraction_rate (an older build's finite difference, not today's default), a fifth's lacks
gradient_limiter (an older build's unlimited gradients, not today's cell_limited); the same command
with --resume (and another thread count, which --resume ignores) must keep the other five cases
untouched, rerun the four, and write the nine-row table again.
Usage: check_resume.py DUCT_CAVITY DIR ARGS...   (ARGS: the first run's arguments after --out DIR)
"""
import json
import os
import subprocess
import sys

exe, d, args = sys.argv[1], sys.argv[2], sys.argv[3:]
names = [f"re{re}_chi{chi:.1f}" for re in (600, 800, 1000) for chi in (1.5, 2.0, 2.5)]
before = {n: open(os.path.join(d, n, "summary.json")).read() for n in names}
os.remove(os.path.join(d, "re800_chi2.0", "summary.json"))
cfg_path = os.path.join(d, "re1000_chi1.5", "configuration.json")
cfg = json.load(open(cfg_path))
cfg["max_time"] = 2 * cfg["max_time"]  # no longer this case's configuration
json.dump(cfg, open(cfg_path, "w"))
# a run from before an entry existed (its configuration lacks it) ran at the entry's default: kept
old_path = os.path.join(d, "re600_chi1.5", "configuration.json")
old = json.load(open(old_path))
del old["max_dt_fraction"]
json.dump(old, open(old_path, "w"))
# a run from before void_fraction_rate existed used the finite difference, not today's default: rerun
legacy_path = os.path.join(d, "re600_chi2.5", "configuration.json")
legacy = json.load(open(legacy_path))
del legacy["void_fraction_rate"]
json.dump(legacy, open(legacy_path, "w"))
# a run from before gradient_limiter existed had unlimited gradients, not today's default: rerun
unlim_path = os.path.join(d, "re1000_chi2.5", "configuration.json")
unlim = json.load(open(unlim_path))
del unlim["gradient_limiter"]
json.dump(unlim, open(unlim_path, "w"))
args = [a for a in args if not a.startswith("threads=")] + ["threads=1"]
r = subprocess.run([exe, "--out", d, "--run", "parametric", "--resume"] + args, capture_output=True, text=True)
errors = []
if r.returncode != 0:
    errors.append(f"exit code {r.returncode}: {r.stderr[-400:]}")
kept = [line for line in r.stderr.splitlines() if "(--resume)" in line]
rerun = {"re800_chi2.0", "re1000_chi1.5", "re600_chi2.5", "re1000_chi2.5"}
for n in names:
    said = any(f" {n} kept from " in line for line in kept)
    if said == (n in rerun):
        errors.append(f"{n}: {'kept' if said else 'rerun'}, expected {'rerun' if n in rerun else 'kept'}")
    now = open(os.path.join(d, n, "summary.json")).read()
    if n not in rerun and now != before[n]:
        errors.append(f"{n}: summary.json changed although kept")
    if n in rerun and json.loads(now)["dem"]["threads"] != 1:
        errors.append(f"{n}: not rerun on one thread")
rows = open(os.path.join(d, "parametric_summary.csv")).read().splitlines()
if len(rows) != 10:
    errors.append(f"parametric_summary.csv has {len(rows) - 1} rows after --resume, not 9")
for e in errors:
    print("check_resume: FAILED: " + e)
print(f"check_resume: {len(kept)} cases kept, {len(errors)} problems")
sys.exit(1 if errors else 0)

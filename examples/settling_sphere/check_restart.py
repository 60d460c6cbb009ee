#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""--checkpoint-every and --restart of settling_sphere (ctest example_settling_sphere_restart).

  check_restart.py SETTLING_SPHERE WORKDIR

A short fall (1 cm) with the corrected two-way run at d/dx 0.5 and the history force, checkpointed
every 20 ms; then the same configuration restarted from the last checkpoint: the restarted run's
fall time, terminal velocity and time to 99 % must equal the uninterrupted run's exactly (the
coupler state and the fall record come back bitwise), and only it and the ODE reference run. A
checkpoint given to another configuration (d/dx 0.3) matches no run and is refused.
"""
import json
import os
import shutil
import subprocess
import sys

exe, work = sys.argv[1], sys.argv[2]
cfg = ["fall_height=0.01", "dpdx=[0.5]", "history=true", "drag_table=false", "plot=false"]
tag = "two_way_corrected_schiller_naumann_history_dpdx0.50"


def fail(msg):
    print("check_restart: FAILED: " + msg)
    sys.exit(1)


def run(args, expect=0):
    p = subprocess.run([exe] + args, capture_output=True, text=True)
    if p.returncode != expect:
        fail(f"{' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stderr[-3000:]}")
    return p


shutil.rmtree(work, ignore_errors=True)
a, b = os.path.join(work, "a"), os.path.join(work, "b")
run(["--out", a, "--checkpoint-every", "0.02"] + cfg)
ck = os.path.join(a, tag + ".ckpt")
if not os.path.isfile(ck):
    fail(f"no checkpoint {ck}; the folder has {sorted(os.listdir(a))}")
shutil.copy(ck, os.path.join(work, tag + ".ckpt"))  # the restart reads it while b is written
p = run(["--out", b, "--restart", os.path.join(work, tag + ".ckpt")] + cfg)
if "restarted from" not in p.stderr:
    fail("the restarted run did not report its restart")
ra = {c["name"]: c for c in json.load(open(os.path.join(a, "summary.json")))["configurations"]}
rb = json.load(open(os.path.join(b, "summary.json")))["configurations"]
names = sorted(c["name"] for c in rb)
if names != ["ode", "two_way_corrected"]:
    fail(f"the restarted invocation ran {names}, expected the ODE and the restarted run only")
rc = next(c for c in rb if c["name"] == "two_way_corrected")
for k in ("fall_time_s", "terminal_velocity_m_s", "time_to_99pct_s"):
    if rc[k] != ra["two_way_corrected"][k]:
        fail(f"{k}: {rc[k]} restarted, {ra['two_way_corrected'][k]} uninterrupted")
print(f"check_restart: restarted fall time {rc['fall_time_s']} s = the uninterrupted run's")
p = run(["--out", os.path.join(work, "c"), "--restart", os.path.join(work, tag + ".ckpt"),
         "fall_height=0.01", "dpdx=[0.3]", "history=true", "drag_table=false", "plot=false"], expect=1)
if "matches no coupled run" not in p.stderr:
    fail("a checkpoint of another configuration was not refused:\n" + p.stderr[-2000:])
print("check_restart: a checkpoint of another configuration is refused")

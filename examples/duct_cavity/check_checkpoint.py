#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Checkpoint, restart and interruption of duct_cavity (ctest example_duct_cavity_checkpoint).

  check_checkpoint.py DUCT_CAVITY BED.csv WORKDIR [key=value ...]

1. Bitwise restart: a run of 6 coupling steps, and a run of 3 steps continued with --restart from
   its checkpoint for 3 more, end with byte-identical checkpoints (the complete coupled state).
2. A restart with another configuration (cells_per_dh) is refused with an error naming the fluid
   section's configuration hash, and with a damaged checkpoint with an error naming the corruption.
3. SIGTERM: a long run is sent SIGTERM once it is in the coupled loop; it must finish the coupling
   step, write DIR/checkpoint.ckpt, say so, and exit with 128 + 15; the checkpoint must restart.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

exe, bed, work = sys.argv[1], sys.argv[2], sys.argv[3]
common = sys.argv[4:]
TC = 4.3e-3  # the coupling step of the configuration [s] (coupling_interval x dt_dem)


def fail(msg):
    print("check_checkpoint: FAILED: " + msg)
    sys.exit(1)


def run(args, expect=0, after=()):
    p = subprocess.run([exe] + args + common + list(after), capture_output=True, text=True)  # later keys win
    if p.returncode != expect:
        fail(f"{' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stderr[-3000:]}")
    return p


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
d = lambda name: os.path.join(work, name)

# 1. N = 6 coupling steps straight, and 3 + restart + 3. Three beads are added with their centres
# 10 um before the outlet plane (z = 7 Dh, mid-height), so that they leave in the first coupling
# step, before the checkpoint: the restarted run must still count them as inserted and left.
DH = 0.02
bed_out = d("bed_outlet.csv")
with open(bed) as f:
    lines = f.read().splitlines()
last_id = max(int(l.split(",")[0]) for l in lines[1:])
with open(bed_out, "w") as f:
    f.write("\n".join(lines) + "\n")
    for k, x in enumerate((-0.25 * DH, 0.0, 0.25 * DH)):
        f.write(f"{last_id + 1 + k},{x!r},{0.5 * DH!r},{7 * DH - 1e-5!r},0.0007\n")
bed = bed_out
run(["--out", d("full"), "--bed", bed, f"max_time={6 * TC}"])
run(["--out", d("half"), "--bed", bed, f"max_time={3 * TC}", "--checkpoint-every", str(TC)])
p = run(["--out", d("rest"), "--restart", d("half/checkpoint.ckpt"), f"max_time={6 * TC}"])
if "restarted from" not in p.stderr:
    fail("the restarted run did not report its restart")
a = open(d("full/checkpoint.ckpt"), "rb").read()
b = open(d("rest/checkpoint.ckpt"), "rb").read()
if a != b:
    fail(f"full and restarted end states differ ({len(a)} and {len(b)} bytes)")
sf = json.load(open(d("full/summary.json")))
sr = json.load(open(d("rest/summary.json")))
if sf["particles_left"] < 3:
    fail(f"the beads at the outlet did not leave: particles_left {sf['particles_left']}")
for key in ("particles_inserted", "particles_left"):
    if sf[key] != sr[key]:
        fail(f"{key}: {sf[key]} in the straight run, {sr[key]} after the restart")
print(f"check_checkpoint: 6 steps and 3 + restart + 3 end in the same {len(a)}-byte state "
      f"({sr['particles_inserted']} inserted, {sr['particles_left']} left in both)")

# 2. refused restarts
p = run(["--out", d("bad"), "--restart", d("half/checkpoint.ckpt"), f"max_time={6 * TC}"], expect=1, after=["cells_per_dh=4"])
if "section 'fluid' configuration hash" not in p.stderr:
    fail("a restart on another grid was not refused with the configuration hash:\n" + p.stderr[-2000:])
damaged = bytearray(open(d("half/checkpoint.ckpt"), "rb").read())
damaged[len(damaged) // 2] ^= 0x40
open(d("damaged.ckpt"), "wb").write(damaged)
p = run(["--out", d("bad"), "--restart", d("damaged.ckpt"), f"max_time={6 * TC}"], expect=1)
if "corrupted" not in p.stderr:
    fail("a damaged checkpoint was not refused as corrupted:\n" + p.stderr[-2000:])
print("check_checkpoint: another grid and a damaged file are refused with clear errors")

# 3. SIGTERM in the coupled loop
out = d("term")
proc = subprocess.Popen([exe, "--out", out, "--bed", bed, "max_time=100"] + common, stdout=subprocess.PIPE,
                        stderr=subprocess.PIPE, text=True)
ts = os.path.join(out, "time_series.csv")
t0 = time.time()
while time.time() - t0 < 300:
    if proc.poll() is not None:
        fail("the long run ended before it was signalled")
    if os.path.exists(ts) and sum(1 for _ in open(ts)) >= 4:  # header, start and two coupling steps
        break
    time.sleep(0.2)
else:
    fail("the run did not reach the coupled loop within 300 s")
proc.send_signal(signal.SIGTERM)
_, err = proc.communicate(timeout=300)
if proc.returncode != 128 + signal.SIGTERM:
    fail(f"exit {proc.returncode} after SIGTERM, expected {128 + signal.SIGTERM}\n{err[-2000:]}")
if "interrupted by signal 15" not in err or "--restart" not in err:
    fail("no interruption message naming the checkpoint:\n" + err[-2000:])
ck = os.path.join(out, "checkpoint.ckpt")
if not os.path.isfile(ck) or os.path.exists(ck + ".tmp"):
    fail("no complete checkpoint after SIGTERM")
p = run(["--out", d("term_rest"), "--restart", ck, "max_time=0.001"])  # loads, runs no step (t > 0.001 s), writes again
print("check_checkpoint: SIGTERM finished the step, wrote the checkpoint, exited 143; the checkpoint restarts")

#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Bad input to duct_cavity (ctest example_duct_cavity_bad_input): every case must exit non-zero with
a message naming the entry, file line or bead, and write nothing (the output folder is not created).
Usage: check_bad_input.py PATH/TO/duct_cavity SCRATCH_DIR [--with-liggghts]
(--with-liggghts: the program was built with LIGGGHTS; the --dem liggghts refusals are checked, and
otherwise that --dem liggghts says the build has no LIGGGHTS.)
"""
import os
import shutil
import subprocess
import sys

exe, scratch = sys.argv[1], sys.argv[2]
with_liggghts = "--with-liggghts" in sys.argv[3:]
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
r = 0.7e-3


def bed(name, rows, header="id,x,y,z,radius"):
    p = os.path.join(scratch, name)
    with open(p, "w") as f:
        f.write(header + "\n" + "\n".join(rows) + "\n")
    return p


good = [f"{i + 1},{-0.008 + 0.0015 * i},-0.0092,0.01,{r}" for i in range(5)]
cfg_bad = os.path.join(scratch, "bad.json")
with open(cfg_bad, "w") as f:
    f.write('{"re": 1000, "reynolds": 5}\n')
cases = [
    (["bogus=1"], "unknown configuration entry 'bogus'"),
    (["re=-5"], "re (from the command line)"),
    (["cells_per_dh=7.5"], "must be a whole number"),
    (["smoothing=7"], "must be true or false"),
    (["fluid=spectral"], "is not one of: collocated, staggered"),
    (["restitution_pp=1.5"], "restitution_pp"),
    (["dt_dem=nan"], "dt_dem"),
    (["--config", cfg_bad], "unknown configuration entry 'reynolds'"),
    (["--run", "re=1000"], "is not validation, parametric or re=R,chi=X"),
    (["--bed", bed("malformed.csv", good[:2] + ["3,0.0,abc,0.01,0.0007"])], "line 4"),
    (["--bed", bed("outside.csv", good[:2] + [f"3,0.0,-0.0092,0.2,{r}"])], "line 4 (bead id 3): centre outside the domain box"),
    (["--bed", bed("solid.csv", good[:2] + [f"3,0.0,0.005,0.04,{r}"])], "line 4 (bead id 3): centre inside a solid"),
    (["--bed", bed("wall.csv", good[:2] + [f"3,0.0,-0.0098,0.01,{r}"])], "line 4 (bead id 3): penetrates the wall"),
    (["--bed", bed("overlap.csv", good[:2] + [f"3,{-0.008 + 0.0015 + 0.0004},-0.0092,0.01,{r}"])], "line 4 (bead id 3): overlaps line 3 (bead id 2) by"),
    (["--bed", bed("empty.csv", [])], "holds no bead"),
    (["--bed", bed("nan.csv", good[:2] + [f"3,nan,-0.0092,0.01,{r}"])], "line 4 column 'x': 'nan' is not finite"),
    (["--bed", bed("negative.csv", good[:2] + ["3,0.0,-0.0092,0.01,-1"])], "line 4 column 'radius': radius -1 m is not positive"),
    (["--bed", bed("twice.csv", good[:2] + [f"2,0.0,-0.0092,0.01,{r}"])], "line 4 (bead id 2): id also used at"),
    (["--bed", bed("type.csv", [g + ",0" for g in good[:2]] + [f"3,0.0,-0.0092,0.01,{r},7"], "id,x,y,z,radius,type")],
     "line 4 (bead id 3): type 7 is not a material type"),
    (["--bed", bed("bed.txt", good)], "is not a bed file this library reads"),
    (["diameter_distribution=uniform", "diameter_min=0.002", "diameter_max=0.001"], "UniformSize: d_max = 0.001 m"),
    (["diameter_distribution=lognormal"], "is not one of: single, uniform, truncated_normal"),
]
cases.append((["--dem", "liggghts3"], "--dem liggghts3 is not engine or liggghts"))
if with_liggghts:  # what dem::Liggghts cannot do, refused before anything is written
    lg = ["--dem", "liggghts", "--run", "re=1000,chi=2.5"]
    cases += [
        (lg + ["--checkpoint-every", "0.1"], "--checkpoint-every needs --dem engine"),
        (lg + ["--restart", "x.ckpt"], "--restart needs --dem engine"),
        (lg + ["sleep_speed=0.001"], "sleep_speed = 0.001 m/s: resting beads are dem::Engine's"),
        (lg + ["contact_law=calibrated"], "contact_law = calibrated is dem::Engine's default law"),
        (["--dem", "liggghts"], "restitution_pp = 0.05 out of LIGGGHTS 3.8's range (0.05, 1]"),
    ]
else:
    cases.append((["--dem", "liggghts"], "this build has no LIGGGHTS"))
failed = 0
for k, (args, expect) in enumerate(cases):
    out = os.path.join(scratch, f"out_{k}")
    p = subprocess.run([exe, "--out", out] + args, capture_output=True, text=True)
    msg = (p.stdout + p.stderr).strip()
    ok = p.returncode != 0 and expect in msg and not os.path.exists(out)
    print(("ok      " if ok else "FAILED  ") + " ".join(args)[-60:] + f"  -> exit {p.returncode}: {msg[:160]}")
    failed += not ok
print(f"{len(cases) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)

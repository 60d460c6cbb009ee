#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Checks a duct_cavity run folder (ctest example_duct_cavity_*).

  check_run.py DIR [--same-as DIR2] [--momentum-tol TOL] [--allow-null-incline] [--uniform-diameters LO HI]
               [--dem engine|liggghts]

DIR: summary.json has exactly the documented fields, all finite; no bead lost except through the
outlet (beads at the end + left = inserted); no bead centre outside the fluid domain or inside a
solid; the largest momentum error of the coupling bookkeeping (diagnostics.csv) below TOL; the
outputs (CSV, ParaView series, PNG plots) exist. --same-as: the start beds are the same bytes and
the summaries agree in every field but the wall times. --allow-null-incline: a bed without a rising
flank behind the block (a flat partial fill) has no incline; summary.json then holds null for it.
--uniform-diameters LO HI: the start bed's diameters [m] lie in [LO, HI], their mean is within 5
standard errors of (LO + HI) / 2 and their standard deviation within 15 % of (HI - LO) / sqrt(12)
(the uniform distribution's; the sample's sd has a relative standard error of about 1 / sqrt(2.5 n)).
--dem liggghts: the run was on dem::Liggghts (summary "dem"), which writes no checkpoint (the
checkpoint entry is empty, checkpoint.ckpt not required); default engine.
"""
import csv
import json
import math
import os
import sys

FIELDS = ["configuration", "dem", "re", "chi", "H_star_floor", "H_star_cavity_bottom", "peak_z_over_dh", "incline_deg",
          "n_res", "n_p0", "n_res_over_n0", "f_over_f0", "f0_re", "particles_inserted", "particles_left",
          "physical_time_s", "wall_time_s", "wall_time_share", "steady", "ended_by", "model_validity",
          "restarted_from", "checkpoint"]
SHARES = ["dem", "void_fraction", "forces", "fluid", "output"]
OUTPUTS = ["checkpoint.ckpt", "summary.json", "configuration.json", "top_position_line.csv", "time_series.csv", "beads.pvd", "fluid.pvd",
           "top_position_line.png", "centre_plane_velocity.png", "time_series.png", "bed.csv", "bed_end.csv"]


def fail(msg):
    print("check_run: FAILED: " + msg)
    sys.exit(1)


def load(d):
    with open(os.path.join(d, "summary.json")) as f:
        return json.load(f)


def check(d, momentum_tol, allow_null_incline=False, dem="engine"):
    for name in OUTPUTS:
        if name == "checkpoint.ckpt" and dem == "liggghts":
            continue
        if not os.path.isfile(os.path.join(d, name)) or os.path.getsize(os.path.join(d, name)) == 0:
            fail(f"{d}/{name} missing or empty")
    s = load(d)
    if sorted(s.keys()) != sorted(FIELDS):
        fail(f"summary fields {sorted(s.keys())} differ from {sorted(FIELDS)}")
    if sorted(s["wall_time_share"].keys()) != sorted(SHARES):
        fail(f"wall_time_share fields {sorted(s['wall_time_share'].keys())}")
    for k in FIELDS:
        v = s[k]
        if k == "wall_time_share":
            vals = list(v.values())
        elif k == "model_validity":  # per model with a stated range: counts, none above the evaluations
            for m in v:
                if not (0 <= m["clamped"] <= m["evaluations"] and 0 <= m["extrapolated"] <= m["evaluations"]):
                    fail(f"model_validity entry {m} is inconsistent")
            continue
        elif k == "restarted_from":  # null, or the checkpoint the run continued
            continue
        elif k == "checkpoint":  # written at the end of the run at least (dem::Liggghts: never)
            if dem == "liggghts":
                if not (v["bytes"] is None and v["file"] is None and v["writes"] == 0):
                    fail(f"checkpoint entry {v} of a dem::Liggghts run is not empty")
            elif not (isinstance(v["bytes"], int) and v["bytes"] > 0 and v["writes"] >= 1 and v["write_time_s"] >= 0):
                fail(f"checkpoint entry {v} is inconsistent")
            continue
        elif k == "dem":  # which DEM ran, on how many ranks
            want = "dem::Liggghts" if dem == "liggghts" else "dem::Engine"
            if v.get("engine") != want or not (isinstance(v.get("ranks"), int) and v["ranks"] >= 1):
                fail(f"dem entry {v}: expected engine {want} and a rank count")
            if dem == "liggghts" and not (sum(v["particles_per_rank"]) + s["particles_left"] == s["particles_inserted"]
                                          and v["exchange_s"] >= 0 and v["liggghts_run_s"] > 0):
                fail(f"dem entry {v} is inconsistent with the bead counts")
            continue
        elif isinstance(v, (bool, str)):
            continue
        else:
            vals = [v]
        if k == "incline_deg" and v is None and allow_null_incline:
            continue
        for x in vals:
            if x is None or not math.isfinite(x):
                fail(f"summary field {k} = {v} is not finite")
    if s["ended_by"] not in ("steady", "max_time"):
        fail(f"ended_by = {s['ended_by']}")
    cfg = json.load(open(os.path.join(d, "configuration.json")))
    dh = cfg["dh"]
    with open(os.path.join(d, "bed_end.csv")) as f:
        beads = list(csv.DictReader(f))
    if len(beads) + s["particles_left"] != s["particles_inserted"]:
        fail(f"{len(beads)} beads at the end + {s['particles_left']} left != {s['particles_inserted']} inserted")
    # The scene (docs/validation.md): x in [-Dh/2, Dh/2], y in [-Dh/2, Dh] over the cavity z in [0, 4 Dh]
    # and y in [0, Dh] elsewhere, z in [-1.5 Dh, 7 Dh]; the block fills y >= 0 for z in [1.5, 2.5] Dh.
    for b in beads:
        x, y, z = (float(b[k]) / dh for k in ("x", "y", "z"))
        inside = -0.5 <= x <= 0.5 and -1.5 <= z <= 7.0 and -0.5 <= y <= 1.0
        solid = (y < 0 and (z < 0 or z > 4)) or (y > 0 and 1.5 < z < 2.5)
        if not inside or solid:
            fail(f"bead {b['id']} at ({x:.4f}, {y:.4f}, {z:.4f}) Dh is outside the fluid domain or inside a solid")
    with open(os.path.join(d, "diagnostics.csv")) as f:
        worst = max(float(r["momentum_error"]) for r in csv.DictReader(f))
    if not worst <= momentum_tol:
        fail(f"largest momentum error {worst:.3e} above {momentum_tol:.1e}")
    with open(os.path.join(d, "time_series.csv")) as f:
        rows = list(csv.DictReader(f))
    if len(rows) < 2 or any(not math.isfinite(float(r["bed_kinetic_energy"])) for r in rows):
        fail("time_series.csv too short or not finite")
    print(f"check_run: {d}: fields complete and finite, {len(beads)} beads + {s['particles_left']} left = "
          f"{s['particles_inserted']} inserted, none outside, momentum error <= {worst:.2e}, outputs present")
    return s


def main():
    args = sys.argv[1:]
    if not args:
        fail(__doc__)
    d = args[0]
    other = args[args.index("--same-as") + 1] if "--same-as" in args else None
    tol = float(args[args.index("--momentum-tol") + 1]) if "--momentum-tol" in args else 1e-12
    allow = "--allow-null-incline" in args
    dem = args[args.index("--dem") + 1] if "--dem" in args else "engine"
    s = check(d, tol, allow, dem)
    if "--uniform-diameters" in args:
        k = args.index("--uniform-diameters")
        lo, hi = float(args[k + 1]), float(args[k + 2])
        with open(os.path.join(d, "bed.csv")) as f:
            dd = [2.0 * float(b["radius"]) for b in csv.DictReader(f)]
        n = len(dd)
        mean = sum(dd) / n
        sd = math.sqrt(sum((x - mean) ** 2 for x in dd) / (n - 1))
        sd0 = (hi - lo) / math.sqrt(12.0)
        if min(dd) < lo or max(dd) > hi:
            fail(f"bed diameters {min(dd)} to {max(dd)} m outside [{lo}, {hi}]")
        if abs(mean - 0.5 * (lo + hi)) > 5.0 * sd0 / math.sqrt(n) or abs(sd / sd0 - 1.0) > 0.15:
            fail(f"bed diameters: mean {mean} m, sd {sd} m, not those of uniform [{lo}, {hi}]")
        print(f"check_run: {n} bed diameters in [{lo}, {hi}] m, mean {mean:.5g} m, sd {sd:.4g} m (uniform: {sd0:.4g})")
    if other:
        t = check(other, tol, allow, dem)
        if open(os.path.join(d, "bed.csv"), "rb").read() != open(os.path.join(other, "bed.csv"), "rb").read():
            fail("the start beds differ for the same seed")
        if open(os.path.join(d, "bed_end.csv"), "rb").read() != open(os.path.join(other, "bed_end.csv"), "rb").read():
            fail("the end beds differ for the same seed")
        for k in FIELDS:
            if k in ("wall_time_s", "wall_time_share", "checkpoint", "dem"):
                continue
            if s[k] != t[k]:
                fail(f"summary field {k} differs: {s[k]} vs {t[k]}")
        print("check_run: same seed, same beds and the same summary")


if __name__ == "__main__":
    main()

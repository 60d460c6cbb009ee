#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Compares a duct_cavity --dem liggghts run with a --dem engine run of the same case and start bed
(ctest example_duct_cavity_liggghts). Usage: check_dem_compare.py LIGGGHTS_DIR ENGINE_DIR

The engine run uses contact_law=liggghts (HertzMindlin::Params::liggghts(), LIGGGHTS 3.8's exact
law), so the two differ only by round-off in the force sums and by what docs/liggghts.md lists
(outlet deletion once per coupling step; the mesh walls' round-off). The tolerances, against the
differences measured on the reduced test bed (1,554 beads, 0.05 s, parametric case Re 1000, chi 2.5):

- the bed kinetic energy after the first coupling step (4.3 ms: the lattice falls through its gaps,
  the first contacts form): 1e-6 relative (measured: equal to the 10 printed digits; a DEM without
  the added mass X = 0.2 gives 42 % more);
- after the second step, when the lattice collapses: 0.5 % (measured 2.4e-4; cfddem's calibrated
  contact law, the one difference a comparison should show, gives 2.4 %);
- the end state, after round-off has grown through the collapsing lattice: the same bead counts in
  the cavity and through the outlet (none leave within 0.05 s), H* within 0.005 Dh (0.1 mm, 1/14 of
  a bead; measured 9e-5 Dh), f/f0 within 1 % (measured 4e-4), the incline within 0.5 degrees
  (measured 0.002).
"""
import csv
import json
import math
import os
import sys


def fail(msg):
    print("check_dem_compare: FAILED: " + msg)
    sys.exit(1)


def load(d):
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(d, "time_series.csv")) as f:
        ts = list(csv.DictReader(f))
    with open(os.path.join(d, "configuration.json")) as f:
        cfg = json.load(f)
    with open(os.path.join(d, "bed.csv")) as f:
        bed = sorted((float(r["x"]), float(r["y"]), float(r["z"]), float(r["radius"])) for r in csv.DictReader(f))
    return s, ts, cfg, bed


def rel(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-300)


def main():
    if len(sys.argv) != 3:
        fail(__doc__)
    lg, ts_lg, cfg_lg, bed_lg = load(sys.argv[1])
    en, ts_en, cfg_en, bed_en = load(sys.argv[2])
    if lg["dem"]["engine"] != "dem::Liggghts" or en["dem"]["engine"] != "dem::Engine":
        fail(f"expected a dem::Liggghts and a dem::Engine run, got {lg['dem']['engine']} and {en['dem']['engine']}")
    if en["dem"]["contact_law"] != "liggghts":
        fail("the engine run must use contact_law=liggghts (LIGGGHTS' exact law)")
    diff = {k for k in cfg_lg if cfg_lg[k] != cfg_en.get(k) and k not in ("contact_law", "threads")}
    if diff:
        fail(f"the configurations differ in {sorted(diff)}")
    if bed_lg != bed_en:
        fail("the start beds differ (positions and radii; the ids are each DEM's own)")
    if len(ts_lg) < 3 or len(ts_lg) != len(ts_en):
        fail(f"time series of {len(ts_lg)} and {len(ts_en)} rows")
    checks = [
        ("KE after the first coupling step", rel(float(ts_lg[1]["bed_kinetic_energy"]), float(ts_en[1]["bed_kinetic_energy"])), 1e-6),
        ("f/f0 after the first coupling step", rel(float(ts_lg[1]["f_over_f0"]), float(ts_en[1]["f_over_f0"])), 1e-6),
        ("KE after the second coupling step", rel(float(ts_lg[2]["bed_kinetic_energy"]), float(ts_en[2]["bed_kinetic_energy"])), 5e-3),
        ("H_star_floor [Dh]", abs(lg["H_star_floor"] - en["H_star_floor"]), 5e-3),
        ("f_over_f0", rel(lg["f_over_f0"], en["f_over_f0"]), 1e-2),
        ("incline_deg", abs(lg["incline_deg"] - en["incline_deg"]), 0.5),
        ("n_res_over_n0", abs(lg["n_res_over_n0"] - en["n_res_over_n0"]), 0.0),
        ("particles_left", abs(lg["particles_left"] - en["particles_left"]), 0),
    ]
    for name, d, tol in checks:
        if not (math.isfinite(d) and d <= tol):
            fail(f"{name}: difference {d:.3g} above {tol:.3g}")
        print(f"check_dem_compare: {name}: difference {d:.3g} <= {tol:.3g}")
    print(f"check_dem_compare: dem::Liggghts ({lg['dem']['ranks']} ranks) and dem::Engine agree; wall {lg['wall_time_s']:.2f} s "
          f"against {en['wall_time_s']:.2f} s")


if __name__ == "__main__":
    main()

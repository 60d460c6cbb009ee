#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Checks a packed_bed run folder (ctest example_packed_bed_*).

  check_run.py fixed DIR       a --run ergun folder
  check_run.py fluidised DIR   a --run fluidisation folder

fixed: the outputs exist; the summary has the documented fields; Wen & Yu's u_mf is the hand value
(0.013611 m/s for 1.4 mm glass in water); every point reached its steady state; the bed's pressure
drop with the Gidaspow law (Ergun's equation per bead in dense regions) lies between 0.6 and 1.0
of Ergun's value at the bed's measured porosity; every law falls short of its own uniform-bed value
by the same fraction (within 4 points); the momentum bookkeeping closes (drag plus pressure-gradient
force on the beads = pressure drop x column area within 5 %, coupler's momentum error < 1e-9).
fluidised: the outputs exist; no bead lost; the mean pressure drop at the top of the ramp equals
the bed's buoyant weight per area within 10 %, and the share of it the fluid carries (the beads'
drag + pressure-gradient force over their buoyant weight) within 3 %; the bed expanded; u_mf was
measured.
The reasons for the tolerances are in docs/packed_bed.md ("Tests").
"""
import csv
import json
import math
import os
import sys

COMMON = ["run", "fluid", "particles", "bed_porosity", "bed_height_m", "u_mf_measured", "u_mf_wen_yu",
          "u_mf_ergun_at_bed_porosity", "ergun_error_pct", "fill_wall_time_s", "wall_time_s"]
LAWS = ["koch_hill_ladd", "di_felice", "gidaspow", "beetstra"]


def fail(msg):
    print("check_run: FAILED: " + msg)
    sys.exit(1)


def need(d, names):
    for n in names:
        p = os.path.join(d, n)
        if not os.path.isfile(p) or os.path.getsize(p) == 0:
            fail(f"{p} missing or empty")


def finite(v, what):
    if not isinstance(v, (int, float)) or not math.isfinite(v):
        fail(f"{what} = {v!r} is not a finite number")
    return v


def check_fixed(d):
    need(d, ["summary.json", "configuration.json", "bed.csv", "ergun.csv", "ergun_line.csv", "wall_porosity.csv",
             "cell_ring_porosity.csv", "cell_void_fraction.csv", "plot.gp"])
    s = json.load(open(os.path.join(d, "summary.json")))
    for k in COMMON + ["velocities_m_per_s", "uniform_law_error_pct", "pressure_drop_pa", "force_balance_error_pct",
                       "all_steady", "mean_void_fraction_at_beads", "sweep_wall_time_s"]:
        if k not in s:
            fail(f"summary.json has no field {k}")
    if s["run"] != "ergun" or s["u_mf_measured"] is not None:
        fail("a fixed-bed summary must say run = ergun and u_mf_measured = null")
    # Wen & Yu, by hand: Ar = 40377.96, Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7 = 19.0552, u_mf = 0.0136109 m/s
    if abs(s["u_mf_wen_yu"] / 0.0136109 - 1.0) > 1e-4:
        fail(f"u_mf_wen_yu = {s['u_mf_wen_yu']} m/s, hand value 0.0136109 m/s")
    eps = finite(s["bed_porosity"], "bed_porosity")
    if not 0.35 < eps < 0.5:
        fail(f"bed porosity {eps} outside the random packings' 0.35..0.5")
    if s["all_steady"] is not True:
        fail("some fixed-bed point did not reach its steady state")
    n = len(s["velocities_m_per_s"])
    for law in LAWS:
        for key in ["ergun_error_pct", "uniform_law_error_pct", "force_balance_error_pct", "pressure_drop_pa"]:
            vals = s[key].get(law)
            if vals is None or len(vals) != n:
                fail(f"{key} has no {n} values for {law}")
            for v in vals:
                finite(v, f"{key}[{law}]")
    rows = list(csv.DictReader(open(os.path.join(d, "ergun.csv"))))
    if len(rows) != 4 * n:
        fail(f"ergun.csv has {len(rows)} rows, expected {4 * n}")
    for q in range(n):
        gid = s["ergun_error_pct"]["gidaspow"][q]
        if not -40.0 <= gid <= 0.0:
            fail(f"Gidaspow pressure drop at u = {s['velocities_m_per_s'][q]:.4g} m/s is {gid:.1f} % from Ergun, "
                 "outside [-40, 0] %")
        lawerr = [s["uniform_law_error_pct"][law][q] for law in LAWS]
        if max(lawerr) - min(lawerr) > 4.0:
            fail(f"the laws fall short of their uniform-bed values by different fractions at point {q}: {lawerr}")
        for law in LAWS:
            bal = s["force_balance_error_pct"][law][q]
            if abs(bal) > 5.0:
                fail(f"{law}: bed force differs from dp x area by {bal:.2f} % at point {q}")
    for r in rows:
        if float(r["momentum_error"]) > 1e-9:
            fail(f"coupler momentum error {r['momentum_error']} ({r['law']}, u = {r['u_superficial']})")
    print(f"check_run: fixed bed OK: porosity {eps:.4f}, Gidaspow/Ergun "
          f"{[round(v, 1) for v in s['ergun_error_pct']['gidaspow']]} %, force balance within 5 %")


def check_fluidised(d):
    need(d, ["summary.json", "configuration.json", "bed.csv", "fluidisation.csv", "model_lines.csv", "plot.gp"])
    s = json.load(open(os.path.join(d, "summary.json")))
    for k in COMMON + ["plateau_dp_pa", "plateau_error_pct", "buoyant_weight_per_area_pa", "particles_lost",
                       "richardson_zaki_n", "ended_by", "samples", "plateau_fluid_support"]:
        if k not in s:
            fail(f"summary.json has no field {k}")
    if s["run"] != "fluidisation" or s["ended_by"] != "end_of_ramp":
        fail(f"run {s['run']} ended by {s['ended_by']}")
    if s["particles_lost"] != 0:
        fail(f"{s['particles_lost']} beads left the column")
    err = finite(s["plateau_error_pct"], "plateau_error_pct")
    if abs(err) > 10.0:
        fail(f"fluidised pressure drop {s['plateau_dp_pa']:.2f} Pa is {err:.1f} % from the buoyant weight per area "
             f"{s['buoyant_weight_per_area_pa']:.2f} Pa (tolerance 10 %)")
    # momentum bookkeeping of the fluidised bed: the pressure drop carries what the fluid carries, the
    # beads' drag + pressure-gradient force (their fluid force less buoyancy, rho_f/rho_p of m g)
    cfg = json.load(open(os.path.join(d, "configuration.json")))
    b = cfg["rho_f"] / cfg["rho_p"]
    carried = (finite(s["plateau_fluid_support"], "plateau_fluid_support") - b) / (1.0 - b)
    ratio = s["plateau_dp_pa"] / s["buoyant_weight_per_area_pa"]
    if abs(ratio / carried - 1.0) > 0.03:
        fail(f"plateau dp / buoyant weight {ratio:.4f} differs from the fluid-carried share {carried:.4f} by more than 3 %")
    umf = finite(s["u_mf_measured"], "u_mf_measured")
    rows = list(csv.DictReader(open(os.path.join(d, "fluidisation.csv"))))
    if len(rows) != s["samples"] or len(rows) < 10:
        fail(f"fluidisation.csv has {len(rows)} rows for {s['samples']} samples")
    h0 = s["bed_height_m"]
    hmax = max(float(r["bed_height"]) for r in rows)
    if not hmax > 1.05 * h0:
        fail(f"the bed did not expand: largest height {hmax} m, settled {h0} m")
    for r in rows:
        for k in ["u_superficial_mean", "dp_mean", "bed_height", "bed_porosity", "fluid_support"]:
            finite(float(r[k]), f"fluidisation.csv {k}")
    print(f"check_run: fluidised bed OK: plateau {err:+.1f} % of the buoyant weight (fluid-carried share "
          f"{carried:.4f}), u_mf {umf:.4f} m/s, "
          f"expansion {hmax / h0:.2f}")


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("fixed", "fluidised"):
        fail("usage: check_run.py fixed|fluidised DIR")
    (check_fixed if sys.argv[1] == "fixed" else check_fluidised)(sys.argv[2])

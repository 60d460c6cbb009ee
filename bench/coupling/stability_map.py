#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Stress sweeps and the stability map of the four-way coupled duct cavity (docs/stability.md,
"Stress sweeps and the stability map").

  stability_map.py DUCT_CAVITY OUTDIR [--quick] [--only SERIES,...] [--max-time T] [--fluid F]

(--fluid collocated, the default, or staggered: the fluid arrangement of every run.)

Every run is duct_cavity on the reduced scene of the example tests: the 1,554-bead lattice bed of
examples/duct_cavity/make_test_bed.py (flank behind the block), 6 cells per Dh, the sudden start (the
harder one), smoothing on, one thread, override_advice=true (so a setting the coupler's time-step
advice refuses still runs and shows what it does). Each series varies one or two settings from that
base:

  interval_chi  coupling interval 1 .. 5000 x density ratio chi 1.05 .. 10 (DEM step 0.57 of the
                Rayleigh time at every chi: 4.3e-6 sqrt(chi / 2.5) s)
  smoothing_off coupling interval 100 .. 5000 without smoothing
  dem_step      DEM step 0.2 .. 2 of the Rayleigh time (coupling time kept at 4.3e-3 s;
                max_dt_fraction = 1, so above 1 the engine refuses)
  special       sudden start at Re 2000 (smoothing on and off); beads of 1.2 cells (1.5 mm beads,
                16 cells per Dh) and of 0.1 cell (0.5 mm beads, 4 cells per Dh, 34,000 of them, 0.1 s);
                a dense bed at the void-fraction floor (eps_min 0.3, and 0.5 above the lattice bed's
                0.49); the DEM step 0.57 of the Rayleigh time of each bead size

  interval_chi_fd  intervals 1, 3, 10, 30, 1000 x chi 1.05, 2.5, 10 with the finite-difference
                d eps/dt (void_fraction_rate=finite_difference; the default is the particle flux,
                docs/fluid.md)

Each run is classified:
  stable     ended at max_time (or steady), summary finite, check_run.py's invariants hold (bead
             count: inserted = in the domain + left through the outlet; no bead outside the fluid
             domain or inside a solid; momentum bookkeeping to 1e-5: the balanced smoothing conserves to its solver tolerance, 1e-8 of the smoothed field, which the net particle force can be 1e3 times smaller than), the void fraction's volume
             bookkeeping closed to 1e-9, and every bead slower than max(1 m/s, 10 U_avg) throughout
  breakdown  ended by a cfddem::NumericalError (summary ended_by = breakdown, failure.txt)
  refused    refused before it ran (a cfddem::InvalidArgument: the DEM step above the engine's limit)
  garbage    none of these: finite but out of bounds or an invariant broken without an exception,
             or a crash. Never acceptable: the script exits 1.

and set beside the coupler's time-step advice of the same run (time_step_advice.csv: the worst
verdict, ok / warn / refuse). The advice must refuse every setting that broke down or ended in
garbage (exit 1 if not; garbage in a run forced past a refusal is listed, not a failure, since the
library refused it by default); a refusal of a setting that ran stable while the next larger value
of its series also ran stable is listed as "advice too strict". --quick also checks the outcomes
in QUICK_EXPECT.

Writes OUTDIR/stability_map.csv (one row per run), stability_map.md (the table) and, unless --quick,
stability_map.png and stability_map_fd.png (gnuplot: outcome over coupling interval and chi, marker
by advice; particle-flux and finite-difference d eps/dt).
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "..", "examples", "duct_cavity")
NU, DH = 1.0e-6, 0.02  # the scene's water and duct (docs/validation.md)


def series(quick):
    """(series, label, overrides, bed diameter) per run; the base overrides are added in run()."""
    runs = []

    def chi_case(interval, chi):
        dt = 4.3e-6 * math.sqrt(chi / 2.5)
        return [f"chi={chi}", f"dt_dem={dt:.6g}", f"coupling_interval={interval}"]

    intervals = [1, 1000, 5000] if quick else [1, 3, 10, 30, 100, 1000, 5000]
    chis = [1.05, 10.0] if quick else [1.05, 1.5, 2.5, 5.0, 10.0]
    for chi in chis:
        for n in intervals:
            runs.append(("interval_chi", f"interval {n}, chi {chi}", chi_case(n, chi), 1.4e-3))
    # the same with the finite-difference d eps/dt (the rate before the particle flux became the default)
    for chi in ([1.05] if quick else [1.05, 2.5, 10.0]):
        for n in ([1] if quick else [1, 3, 10, 30, 1000]):
            runs.append(("interval_chi_fd", f"interval {n}, chi {chi}, finite-difference rate",
                         chi_case(n, chi) + ["void_fraction_rate=finite_difference"], 1.4e-3))
    for n in ([1000, 5000] if quick else [100, 500, 1000, 2000, 5000]):
        runs.append(("smoothing_off", f"interval {n}, no smoothing", chi_case(n, 2.5) + ["smoothing=false"], 1.4e-3))
    rayleigh = 4.3e-6 / 0.57  # the lattice bed's Rayleigh time at chi 2.5 (1.4 mm glass): 7.55e-6 s
    for frac in ([1.0, 1.2] if quick else [0.2, 0.4, 0.57, 0.8, 1.0, 1.2, 2.0]):
        dt = frac * rayleigh
        n = max(1, round(4.3e-3 / dt))
        runs.append(("dem_step", f"DEM step {frac} Rayleigh", [f"dt_dem={dt:.6g}", f"coupling_interval={n}",
                                                               "max_dt_fraction=1"], 1.4e-3))
    # (the DEM step follows the Rayleigh time, proportional to d: 0.57 of it at every bead size)
    def sized(d):
        dt = 4.3e-6 * d / 1.4e-3
        return [f"particle_diameter={d}", f"dt_dem={dt:.6g}", f"coupling_interval={round(4.3e-3 / dt)}"]

    specials = [("Re 2000 sudden", ["re=2000"], 1.4e-3),
                ("Dp/dx 1.2 (1.5 mm beads, 16 cells/Dh)", ["cells_per_dh=16"] + sized(1.5e-3), 1.5e-3),
                ("eps_min 0.5", ["eps_min=0.5"], 1.4e-3)]
    if not quick:
        specials += [("Re 2000 sudden, no smoothing", ["re=2000", "smoothing=false"], 1.4e-3),
                     ("eps_min 0.3", ["eps_min=0.3"], 1.4e-3),
                     # 34,000 beads: the run is cut to 0.1 s
                     ("Dp/dx 0.1 (0.5 mm beads, 4 cells/Dh)", ["cells_per_dh=4", "max_time=0.1"] + sized(0.5e-3),
                      0.5e-3)]
    for label, o, d in specials:
        runs.append(("special", label, o, d))
    return runs


# --quick (ctest stability_map_quick): outcomes the fixes must keep. The particle-flux d eps/dt runs
# the light bed at one DEM step per fluid step; the finite difference must not end stable there
# unnoticed (it broke down, refused by the advice); the DEM step past the Rayleigh time is refused.
QUICK_EXPECT = {"interval 1, chi 1.05": "stable", "interval 1000, chi 1.05": "stable",
                "interval 1, chi 10.0": "stable", "DEM step 1.2 Rayleigh": "refused"}


def worst_advice(d):
    """(worst verdict, the rows out of bounds, T_c / tau_p) of a run's time_step_advice.csv."""
    p = os.path.join(d, "time_step_advice.csv")
    if not os.path.isfile(p):
        return "none", "", ""
    rank = {"ok": 0, "warn": 1, "refuse": 2}
    rows = list(csv.DictReader(open(p)))
    worst = max(rows, key=lambda r: rank[r["verdict"]])
    bad = "; ".join(f"{r['criterion']} {float(r['value']):.3g}" for r in rows if r["verdict"] != "ok")
    acc = [r["value"] for r in rows if r["criterion"].startswith("acceleration number")]
    return worst["verdict"], bad, (f"{float(acc[0]):.4g}" if acc else "")


def classify(d, rc, stderr):
    """(outcome, detail) of one finished run folder (see the file comment)."""
    sp = os.path.join(d, "summary.json")
    if not os.path.isfile(sp):
        msg = [line for line in stderr.splitlines() if line.strip()]
        if rc == 1 and msg:  # the program's exit code for an error reported before the run (its message last)
            return "refused", msg[-1][:300]
        return "garbage", f"exit code {rc} without a summary: {stderr[-300:]}"
    s = json.load(open(sp))
    if s["ended_by"] == "breakdown":
        f = open(os.path.join(d, "failure.txt")).read().strip()
        return "breakdown", f[:300]
    chk = subprocess.run([sys.executable, os.path.join(EXAMPLE, "check_run.py"), d, "--momentum-tol", "1e-5",
                          "--allow-null-incline"], capture_output=True, text=True)
    if chk.returncode != 0:
        return "garbage", chk.stdout.strip()[-300:]
    u_avg = s["re"] * NU / DH
    bound = max(1.0, 10.0 * u_avg)
    diag = list(csv.DictReader(open(os.path.join(d, "diagnostics.csv"))))
    vmax = max(float(r["max_bead_speed"]) for r in diag)
    verr = max(float(r["volume_error"]) for r in diag)
    floored = max(float(r["floored_share"]) for r in diag)
    if not (vmax <= bound):
        return "garbage", f"a bead at {vmax:.3g} m/s > {bound:.3g} m/s without an error"
    if not (verr <= 1e-9):
        return "garbage", f"void-fraction volume bookkeeping off by {verr:.3g}"
    return "stable", f"max bead speed {vmax:.3g} m/s, momentum ok, floored {100 * floored:.2g} % of the bead volume"


def run(exe, out, idx, spec, max_time, fluid):
    name, label, overrides, diameter = spec
    d = os.path.join(out, f"run{idx:02d}")
    shutil.rmtree(d, ignore_errors=True)
    bed = os.path.join(out, f"bed_{diameter:.2g}.csv")
    if not os.path.isfile(bed):
        subprocess.run([sys.executable, os.path.join(EXAMPLE, "make_test_bed.py"), bed, repr(diameter)], check=True,
                       capture_output=True)
    # A run lasts max_time, but at most 3000 coupling steps (the small intervals: a fluid step per few
    # DEM steps is costly; the instabilities seen there grow within 100 steps)
    kv = dict(o.split("=", 1) for o in overrides)
    t_c = float(kv.get("dt_dem", 4.3e-6)) * int(kv.get("coupling_interval", 1000))
    max_time = min(max_time, 3000 * t_c)
    base = [f"fluid={fluid}", "cells_per_dh=6", "start=sudden", "smoothing=true", "threads=1", "output_interval=0",
            "override_advice=true", f"max_time={max_time:.6g}"]
    if "max_time" in kv:
        max_time = min(max_time, float(kv["max_time"]))
    # later entries win: the series' own settings after the base
    args = [exe, "--out", d, "--bed", bed] + base + overrides
    t0 = time.time()
    r = subprocess.run(args, capture_output=True, text=True)
    wall = time.time() - t0
    outcome, detail = classify(d, r.returncode, r.stderr)
    advice, why, acc = worst_advice(d)
    cfg = {}
    if os.path.isfile(os.path.join(d, "configuration.json")):
        cfg = json.load(open(os.path.join(d, "configuration.json")))
    return {"series": name, "case": label, "coupling_interval": cfg.get("coupling_interval", ""),
            "dt_dem": cfg.get("dt_dem", ""), "chi": cfg.get("chi", ""), "re": cfg.get("re", ""),
            "smoothing": cfg.get("smoothing", ""), "tc_over_tau_p": acc, "physical_time_s": f"{max_time:.6g}",
            "outcome": outcome, "advice": advice, "advice_rows": why,
            "detail": detail, "wall_s": round(wall, 2), "folder": os.path.basename(d),
            "overrides": " ".join(overrides)}


def too_strict(rows):
    """Refused yet stable, with the next larger value of the same series (same chi) stable too."""
    out = []
    for r in rows:
        if r["advice"] != "refuse" or r["outcome"] != "stable" or r["series"] == "special":
            continue
        key = "coupling_interval" if r["series"] != "dem_step" else "dt_dem"
        peers = sorted((p for p in rows if p["series"] == r["series"] and p["chi"] == r["chi"]
                        and p["outcome"] != "refused" and float(p[key]) > float(r[key])),
                       key=lambda p: float(p[key]))
        if peers and peers[0]["outcome"] == "stable":
            out.append(r)
    return out


def plot(out, rows, name, title, series_y):
    """One PNG: outcome (colour) and advice (marker) over coupling interval and chi; series_y maps a
    series to (its y as a function of chi, a tic label or None)."""
    pts = [r for r in rows if r["series"] in series_y]
    with open(os.path.join(out, name + ".dat"), "w") as f:
        for r in pts:
            y = series_y[r["series"]][0](float(r["chi"]))
            f.write(f"{r['coupling_interval']} {y} {['stable', 'breakdown', 'garbage'].index(r['outcome'])} "
                    f"{['ok', 'warn', 'refuse', 'none'].index(r['advice'])}\n")
    tics = sorted({float(r["chi"]) for r in pts if r["series"] == next(iter(series_y))})
    extra = [v[1] for v in series_y.values() if v[1]]
    ytics = ", ".join([f"'{t:g}' {t:g}" for t in tics] + extra)
    marks = [(0, 0, 7, "#1a9850", "stable, advice ok"), (0, 1, 9, "#1a9850", "stable, advice warns"),
             (0, 2, 5, "#1a9850", "stable, advice refuses"), (1, 0, 6, "#d73027", "breakdown, advice ok"),
             (1, 1, 8, "#d73027", "breakdown, advice warns"), (1, 2, 4, "#d73027", "breakdown, advice refuses"),
             (2, 0, 2, "black", "garbage, advice ok"), (2, 2, 3, "black", "garbage, advice refuses (forced)")]
    plots = ", \\\n     ".join(
        f"'{name}.dat' using 1:($3=={o} && $4=={a} ? $2 : 1/0) with points pt {pt} ps 2 lw 2 lc rgb '{col}' "
        f"title '{label}'" for o, a, pt, col, label in marks)
    gp = f"""set terminal pngcairo size 980,520 font ',11'
set output '{name}.png'
set logscale xy
set xlabel 'coupling interval (DEM steps per fluid step; DEM step 0.57 of the Rayleigh time)'
set ylabel 'density ratio chi = rho_p / rho_f'
set xrange [0.5:10000]
set yrange [0.75:14]
set ytics ({ytics})
set key outside right top box
set title '{title}'
plot {plots}
"""
    open(os.path.join(out, name + ".gp"), "w").write(gp)
    subprocess.run(["gnuplot", name + ".gp"], cwd=out, check=True)


def main():
    a = sys.argv[1:]
    if len(a) < 2 or a[0].startswith("-"):
        print(__doc__)
        sys.exit(2)
    exe, out = os.path.abspath(a[0]), os.path.abspath(a[1])
    quick = "--quick" in a
    max_time = float(a[a.index("--max-time") + 1]) if "--max-time" in a else (0.15 if quick else 0.6)
    only = a[a.index("--only") + 1].split(",") if "--only" in a else None
    fluid = a[a.index("--fluid") + 1] if "--fluid" in a else "collocated"
    if fluid not in ("collocated", "staggered"):
        print(f"stability_map: --fluid {fluid}: expected collocated or staggered")
        sys.exit(2)
    os.makedirs(out, exist_ok=True)
    specs = [s for s in series(quick) if only is None or s[0] in only]
    rows = []
    for i, spec in enumerate(specs):
        r = run(exe, out, i, spec, max_time, fluid)
        rows.append(r)
        print(f"stability_map {i + 1:2d}/{len(specs)} {r['case']:<34} {r['outcome']:<9} advice {r['advice']:<6} "
              f"{r['wall_s']:7.1f} s  {r['detail'][:90]}", flush=True)
    cols = ["series", "case", "coupling_interval", "dt_dem", "chi", "re", "smoothing", "tc_over_tau_p",
            "physical_time_s", "outcome", "advice",
            "advice_rows", "detail", "wall_s", "folder", "overrides"]
    with open(os.path.join(out, "stability_map.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)
    strict = too_strict(rows)
    missed = [r for r in rows if r["outcome"] in ("breakdown", "garbage") and r["advice"] != "refuse"]
    # garbage the advice refused (the run was forced with override_advice): reported, not a failure
    forced = [r for r in rows if r["outcome"] == "garbage" and r["advice"] == "refuse"]
    expected = [r for r in rows if quick and r["case"] in QUICK_EXPECT and r["outcome"] != QUICK_EXPECT[r["case"]]]
    with open(os.path.join(out, "stability_map.md"), "w") as f:
        f.write("| case | physical time s | T_c / tau_p | outcome | advice | advice rows out of bounds | detail | wall s |\n"
                "|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write(f"| {r['case']} | {r['physical_time_s']} | {r['tc_over_tau_p']} | {r['outcome']} | {r['advice']} | "
                    f"{r['advice_rows']} | {r['detail']} | {r['wall_s']} |\n")
    if not quick and shutil.which("gnuplot"):
        scene = f"duct cavity, 1,554 beads, 6 cells/Dh, sudden start, {fluid}"
        if any(r["series"] == "interval_chi" for r in rows):
            plot(out, rows, "stability_map", f"Particle-flux d eps/dt (default): {scene}",
                 {"interval_chi": (lambda c: c, None), "smoothing_off": (lambda c: 0.8 * c, "'2.5, no smoothing' 2.0")})
        if any(r["series"] == "interval_chi_fd" for r in rows):
            plot(out, rows, "stability_map_fd", f"Finite-difference d eps/dt: {scene}",
                 {"interval_chi_fd": (lambda c: c, None)})
    for r in strict:
        print(f"stability_map: advice too strict: {r['case']} ran stable and so did the next larger setting")
    for r in missed:
        print(f"stability_map: FAILED: the advice did not refuse {r['case']}, which ended {r['outcome']}: {r['detail']}")
    for r in forced:
        print(f"stability_map: {r['case']}: forced past the advice's refusal, ended in garbage: {r['detail']}")
    for r in expected:
        print(f"stability_map: FAILED: {r['case']} ended {r['outcome']}, expected {QUICK_EXPECT[r['case']]}")
    n = {k: sum(r["outcome"] == k for r in rows) for k in ("stable", "breakdown", "refused", "garbage")}
    print(f"stability_map: {len(rows)} runs: {n['stable']} stable, {n['breakdown']} breakdown, {n['refused']} refused, "
          f"{n['garbage']} garbage ({len(forced)} of them refused by the advice); advice missed {len(missed)}, "
          f"too strict {len(strict)}")
    sys.exit(1 if (missed or expected) else 0)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Prints cfddem duct_flow and the OpenFOAM anchor side by side.
Usage: compare_openfoam.py OPENFOAM_SUMMARY_JSON DUCT_FLOW_LOG_DIR [OPENFOAM_RE50_RUN_DIR]"""
import json
import math
import os
import sys

FRE = 56.9083


def last_json(path):
    with open(path) as f:
        lines = [l for l in f.read().splitlines() if l.startswith("{")]
    return json.loads(lines[-1])


def celik(phi, ns):
    """phi on grids ns (coarse..fine cells per Dh); Celik 2008, Fs = 1.25 (docs/reference.md 12 form)."""
    h = [1.0 / n for n in ns]
    f1, f2, f3 = phi  # coarse, medium, fine
    e21, e32 = f2 - f1, f3 - f2
    if e21 == 0 or e32 == 0:
        return None
    r21, r32 = h[0] / h[1], h[1] / h[2]
    ratio = e21 / e32
    s = 1.0 if ratio > 0 else -1.0
    p = math.log(abs(ratio)) / math.log(r32)
    for _ in range(200):
        try:
            q = math.log((r32 ** p - s) / (r21 ** p - s))
        except ValueError:
            break
        pn = abs(math.log(abs(ratio)) + q) / math.log(r32)
        if abs(pn - p) < 1e-12:
            p = pn
            break
        p = pn
    rp = r32 ** p
    ext = f3 + (f3 - f2) / (rp - 1)
    gci = 1.25 * abs((f3 - f2) / f3) / (rp - 1)
    gci_m = 1.25 * abs((f2 - f1) / f2) / (r21 ** p - 1)
    return {"p": p, "ext": ext, "gci": gci, "asym": gci_m / (rp * gci)}


def main():
    of = json.load(open(sys.argv[1]))["runs"]
    d = sys.argv[2]
    ns = (8, 10, 12)
    us = {n: last_json(os.path.join(d, "straight_%d.log" % n)) for n in ns}
    uc = {n: last_json(os.path.join(d, "cavity_%d.log" % n)) for n in ns}
    print("\n## Straight duct, Re 500: f Re (analytic 56.908)")
    print("| N | cells | cfddem f Re | vs 56.908 | OpenFOAM f Re | vs 56.908 |")
    print("|---|---|---|---|---|---|")
    for n in ns:
        o = of.get("duct_N%02d" % n, {})
        ofre = o.get("fRe", float("nan"))
        print("| %d | %d | %.3f | %+.2f %% | %.3f | %+.2f %% |" % (
            n, us[n]["cells"], us[n]["f_re"], 100 * (us[n]["f_re"] / FRE - 1), ofre, 100 * (ofre / FRE - 1)))
    print("\n## Cavity + block, Re 500: steady f/f0")
    print("| N | cells | cfddem f/f0 (analytic f0) | cfddem f/f0 (grid duct f0) | OpenFOAM f/f0 (analytic) | OpenFOAM (grid duct) | cfddem/OpenFOAM (analytic) |")
    print("|---|---|---|---|---|---|---|")
    ours_a, ours_g, of_a, of_g = [], [], [], []
    for n in ns:
        o = of.get("cav_N%02d" % n, {})
        a = uc[n]["f_over_f0"]
        g = a * FRE / us[n]["f_re"]
        oa, og = o.get("f_over_f0_analytic", float("nan")), o.get("f_over_f0_grid", float("nan"))
        ours_a.append(a); ours_g.append(g); of_a.append(oa); of_g.append(og)
        print("| %d | %d | %.4f | %.4f | %.4f | %.4f | %.4f |" % (n, uc[n]["cells"], a, g, oa, og, a / oa))
    print("\n## Richardson extrapolation and GCI (8/10/12, Celik, Fs = 1.25)")
    print("| series | p | extrapolated | GCI_fine | asymptotic ratio |")
    print("|---|---|---|---|---|")
    for name, phi in (("cfddem f/f0 analytic f0", ours_a), ("cfddem f/f0 grid-duct f0", ours_g),
                      ("OpenFOAM f/f0 analytic f0", of_a), ("OpenFOAM f/f0 grid-duct f0", of_g),
                      ("cfddem straight f Re", [us[n]["f_re"] for n in ns]),
                      ("OpenFOAM straight f Re", [of.get("duct_N%02d" % n, {}).get("fRe", float("nan")) for n in ns])):
        r = celik(phi, ns) if all(x == x for x in phi) else None
        if r:
            print("| %s | %.2f | %.4f | %.2f %% | %.2f |" % (name, r["p"], r["ext"], 100 * r["gci"], r["asym"]))
        else:
            print("| %s | - | - | - | - |" % name)
    print("\n## Time to steady state (t_ss: |dP - dP_end| / dP_end < 1e-4 from then on), cavity Re 500, both serial")
    print("| N | cfddem dt [s] | steps to ss | t_ss [s] | wall to ss [s] | CPU to ss [s] | OpenFOAM dt [s] | steps | t_ss [s] | wall to ss [s] | CPU to ss [s] | wall ratio | CPU ratio |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for n in ns:
        o = of.get("cav_N%02d" % n, {})
        w_of = o.get("wall_ss_0.0001") or float("nan")
        c_of = o.get("cpu_ss_0.0001") or float("nan")
        w, c = uc[n]["wall_time_to_steady_s"], uc[n]["cpu_time_to_steady_s"]
        print("| %d | %.5f | %d | %.2f | %.2f | %.2f | %.5f | %s | %s | %.1f | %.1f | %.1fx | %.1fx |" % (
            n, uc[n]["dt"], uc[n]["steps_to_steady"], uc[n]["t_ss_1e-4_s"], w, c, o.get("dt", float("nan")),
            o.get("steps_ss_0.0001"), "%.2f" % o["t_ss_0.0001"] if o.get("t_ss_0.0001") else "-", w_of, c_of,
            w_of / w, c_of / c))
    colloc = all(os.path.exists(os.path.join(d, "collocated_%s_%d.log" % (k, n))) for n in ns for k in ("straight", "cavity"))
    if colloc:
        cs = {n: last_json(os.path.join(d, "collocated_straight_%d.log" % n)) for n in ns}
        cc = {n: last_json(os.path.join(d, "collocated_cavity_%d.log" % n)) for n in ns}
        print("\n## Collocated arrangement (duct_flow --arrangement collocated, icoFoam's discretisation) against OpenFOAM,"
              " same grid, same dt, same end time, first-cell dP (the anchor's definition), both serial")
        print("f Re and f/f0 of both codes with f0 Re = %.4f (the anchor's own tables use 56.91, 3.0e-5 higher);"
              " OpenFOAM's dP is the mean over the last 10 %% of its run, ours the final value" % FRE)
        print("| case | N | cells | dt [s] | cfddem collocated | OpenFOAM | dP ratio - 1 | steps | t_ss 1e-4 [s] | wall [s] | CPU [s] | wall to ss [s] | OpenFOAM steps | OpenFOAM t_ss [s] | OpenFOAM wall to ss [s] |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        for kind, runs, key, scale in (("straight f Re", cs, "duct_N%02d", 1.0), ("cavity f/f0", cc, "cav_N%02d", 1.0 / FRE)):
            for n in ns:
                o = of.get(key % n, {})
                r = runs[n]
                ours = r["f_re_first_cell"] if "f_re_first_cell" in r else r["f_over_f0_first_cell"] * FRE
                theirs = o.get("fRe", float("nan"))
                dpr = r["dp_first_cell"] / o["dp"] - 1 if "dp_first_cell" in r and o.get("dp") else ours / theirs - 1
                print("| %s | %d | %d | %.6g | %.6f | %.6f | %+.1e | %d | %.2f | %.1f | %.1f | %.2f | %s | %s | %s |" % (
                    kind, n, r["cells"], r["dt"], ours * scale, theirs * scale, dpr, r["steps"], r["t_ss_1e-4_s"],
                    r["wall_time_s"], r["cpu_time_s"], r["wall_time_to_steady_s"], o.get("nsteps"),
                    "%.2f" % o["t_ss_0.0001"] if o.get("t_ss_0.0001") else "-",
                    "%.1f" % o["wall_ss_0.0001"] if o.get("wall_ss_0.0001") else "-"))
        print("(collocated f/f0 with cfddem's inlet-plane dP: %s)" % ", ".join("N %d: %.4f" % (n, cc[n]["f_over_f0"]) for n in ns))
        cont = {n: os.path.join(d, "collocated_cavity_cont_%d.log" % n) for n in ns}
        if all(os.path.exists(f) for f in cont.values()):
            print("\n### Collocated cavity to steady state with a continuation start (duct_flow --courant-start 1:"
                  " steps of 1 dx/U until dP holds 1e-4 over 1 Dh/U, then the anchor's dt; the same fixed point)")
            print("| N | f/f0 (first cell) | plain run's | start steps | steps to ss | wall to ss [s] | plain run's wall to ss [s] |"
                  " OpenFOAM wall to ss [s] | OpenFOAM / cfddem |")
            print("|---|---|---|---|---|---|---|---|---|")
            for n in ns:
                r, pr, o = last_json(cont[n]), cc[n], of.get("cav_N%02d" % n, {})
                w_of = o.get("wall_ss_0.0001") or float("nan")
                print("| %d | %.7f | %.7f | %d | %d | %.2f | %.2f | %.1f | %.1fx |" % (
                    n, r["f_over_f0_first_cell"], pr["f_over_f0_first_cell"], r["start_steps"], r["steps_to_steady"],
                    r["wall_time_to_steady_s"], pr["wall_time_to_steady_s"], w_of, w_of / r["wall_time_to_steady_s"]))
            print("(OpenFOAM runs its transient at its dt; given the same schedule it is faster too:"
                  " bench/fluid/speed_vs_openfoam.sh measures that like for like)")

    p = os.path.join(d, "cavity_re1241.log")
    if os.path.exists(p):
        r = last_json(p)
        if "csv_points" in r:
            print("\n## Re 1241, N 12, centre plane |U|/U_avg vs the anchor's symmetric t = 15 s sample (%d points)" % r["csv_points"])
            print("largest difference %.4f U_avg, mean difference %.4f U_avg; cfddem f/f0 at t = %.1f s: %.3f (OpenFOAM symmetric: 18.52)" % (
                r["csv_max_diff_over_uavg"], r["csv_mean_diff_over_uavg"], r["physical_time_s"], r["f_over_f0"]))

    if len(sys.argv) > 3 and os.path.isdir(sys.argv[3]):
        f = os.path.join(sys.argv[3], "postProcessing", "pInlet", "0", "surfaceFieldValue.dat")
        rows = [l.split() for l in open(f) if l.strip() and not l.startswith("#")]
        dp = float(rows[-1][1])
        u = 50 * 1.0023e-6 / 0.02
        of50 = 2 * dp * 0.02 / (8.5 * 0.02 * u * u) * 50 / FRE
        print("\n## Wall-closure diagnostic: cavity Re 50, N 8 (viscous flow), f/f0 (analytic f0)")
        print("| OpenFOAM | cfddem --wall half | (first-cell dP) | cfddem --wall quadratic |")
        print("|---|---|---|---|")
        h = last_json(os.path.join(d, "cavity_re50_half.log"))
        q = last_json(os.path.join(d, "cavity_re50_quadratic.log"))
        print("| %.4f | %.4f | %.4f | %.4f |" % (of50, h["f_over_f0"], h["f_over_f0_first_cell"], q["f_over_f0"]))
        pc = os.path.join(d, "collocated_cavity_re50.log")
        if os.path.exists(pc):
            c = last_json(pc)
            print("cfddem --arrangement collocated (dt = 0.5 dx/U as the anchor, to t = 200 s, first-cell dP): %.6f against"
                  " OpenFOAM's final %.6f (ratio - 1 = %+.1e), %d steps, %.1f s wall" % (
                c["f_over_f0_first_cell"], of50, c["f_over_f0_first_cell"] / of50 - 1, c["steps"], c["wall_time_s"]))


if __name__ == "__main__":
    main()

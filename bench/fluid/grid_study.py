#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Tables of grid_study.sh runs (duct-cavity f/f0 at Re 500, analytic f0), the Celik/GCI estimate
(compare_openfoam.celik, Fs = 1.25) of every consecutive grid triplet, and, given a reference, each
run's error against it as a table and as CSV for the run-time-against-error (Pareto) study.

Usage: grid_study.py OUT_DIR "NS" "SCHEMES" [--window W] [--reference R] [--csv FILE]
  SCHEMES   series: grid_study.sh's entries (convection:wall[:courant[:spinup]] or collocated[:courant]),
            or alternatives A|B of which each grid takes the first with a run
  --window  averaging window [s] at the end of each run (default 10). A run that did not settle
            (neither steady to 1e-6 nor within 1e-4 of its final dP over its last 5 Dh/U_avg) gives
            its time mean over the window, with the standard error of five batch means (absolute),
            the drift (mean of the window's second half minus its first half, over the mean), the
            range and the mean period between upward crossings of the mean; a settled run gives
            its final value.
  --reference R   the value the errors are measured against: a number, or SCHEME@N1/N2/N3, the
            Richardson value of that triplet of that scheme (e.g. tvd:quadratic@16/20/24)
  --csv FILE      with --reference: write scene,configuration,parameter,value,error,cpu_time_s
            (bench/runtime_error_csv.hpp's layout; error = |f/f0 - R| / R; cpu_time_s = duct_flow's CPU
            time (one thread) until dP stayed within 1e-4 of its final value for settled runs, the whole
            run (spin-up included) for time-averaged ones; wall times are printed in the tables)
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_openfoam import celik, last_json  # noqa: E402


def run_name(scheme, n):
    """Log base name of grid_study.sh for a scheme entry and grid."""
    parts = scheme.split(":")
    if parts[0] == "collocated":
        return "collocated_C%s_%d" % (parts[1], n) if len(parts) > 1 else "collocated_%d" % n
    name = "_".join(parts[:2]) + ("_C" + parts[2] if len(parts) > 2 else "") + ("_spinup" + parts[3] if len(parts) > 3 else "")
    return "%s_%d" % (name, n)


def configuration(scheme):
    """A name without commas: arrangement, convection, wall closure, time step."""
    parts = scheme.split(":")
    if parts[0] == "collocated":
        return "collocated upwind half-cell dt=%s dx/U" % (parts[1] if len(parts) > 1 else "0.11")
    return "staggered %s %s dt=%s dx/U%s" % (parts[0], parts[1], parts[2] if len(parts) > 2 else "4",
                                            " after spin-up to %s s" % parts[3] if len(parts) > 3 else "")


def series_name(scheme):
    """The CSV's configuration, "scheme | arrangement and wall closure" (bench/pareto_plots.sh: colour
    by scheme, line style by arrangement): one Pareto series however the time step of its runs was
    chosen (the tables name the step of each run)."""
    parts = scheme.split(":")
    if parts[0] == "collocated":
        return "upwind | collocated half-cell wall"
    return "%s | staggered %s wall" % (parts[0], parts[1])


def history(path):
    """(t, dP) of a --history file, or None."""
    if not os.path.exists(path):
        return None
    t, dp = [], []
    with open(path) as f:
        for line in f:
            v = line.split()
            if len(v) >= 2:
                t.append(float(v[0]))
                dp.append(float(v[1]))
    return (t, dp) if t else None


def window_statistics(t, y, window):
    """Statistics of y over t > t_end - window: mean, the standard error of 5 batch means, the
    relative drift (second-half mean minus first-half mean, over the mean), min, max, samples, and
    the mean period between upward crossings of the mean (None with fewer than two crossings; two
    time steps for an odd-even oscillation)."""
    t0 = t[-1] - window
    ts = [s for s in t if s > t0]
    w = [v for s, v in zip(t, y) if s > t0]
    n = len(w)
    mean = sum(w) / n
    k = 5 if n >= 10 else 1
    bm = [sum(w[i * n // k:(i + 1) * n // k]) / len(w[i * n // k:(i + 1) * n // k]) for i in range(k)]
    se = math.sqrt(sum((b - mean) ** 2 for b in bm) / (k - 1) / k) if k > 1 else float("nan")
    half = n // 2
    drift = (sum(w[half:]) / (n - half) - sum(w[:half]) / half) / mean if half else float("nan")
    up = [ts[i] for i in range(1, n) if w[i - 1] < mean <= w[i]]
    period = (up[-1] - up[0]) / (len(up) - 1) if len(up) >= 2 else None
    return {"mean": mean, "se": se, "drift": drift, "min": min(w), "max": max(w), "samples": n, "period": period}


def load(out, ns, series, window):
    """The runs of a series: a scheme entry, or alternatives A|B|... of which each grid takes the
    first that has a finished run (e.g. time-accurate runs where they exist, large-step runs else)."""
    rows = []
    for n in ns:
        r = None
        for scheme in series.split("|"):
            base = os.path.join(out, run_name(scheme, n))
            try:
                r = last_json(base + ".log")
                break
            except (OSError, IndexError, ValueError):
                continue
        if r is None:
            continue
        r["scheme"] = scheme
        r["value"] = r["f_over_f0"]
        r["window"] = None
        h = history(base + ".hist")
        # settled: steady (1e-6), or dP within 1e-4 of its final value over the last 5 Dh/U_avg
        # (3.99 s for this Re 500 cavity: Dh = 0.02 m, U_avg = 0.02506 m/s); then the final value
        r["settled"] = r["steady"] or 0.0 <= r["t_ss_1e-4_s"] <= r["physical_time_s"] - 5.0 * 0.02 / 0.0250575
        if h and not r["settled"]:
            # f/f0 is proportional to dP: scale the history by the final ratio
            scale = r["f_over_f0"] / r["dp"]
            r["window"] = window_statistics(h[0], [scale * v for v in h[1]], window)
            r["value"] = r["window"]["mean"]
        r["cost_s"] = r["wall_time_to_steady_s"] if r["settled"] and r["wall_time_to_steady_s"] > 0 else r["wall_time_s"]
        r["cpu_s"] = r["cpu_time_to_steady_s"] if r["settled"] and r["cpu_time_to_steady_s"] > 0 else r["cpu_time_s"]
        if os.path.exists(base + ".spinup.log"):  # the spin-up run is part of the cost
            r["cost_s"] += last_json(base + ".spinup.log")["wall_time_s"]
            r["cpu_s"] += last_json(base + ".spinup.log")["cpu_time_s"]
        rows.append((n, r))
    return rows


def print_series(series, rows, window):
    print("\n## %s: cavity Re 500, f/f0 (analytic f0)" % " | ".join(configuration(s) for s in series.split("|")))
    print("| N | cells | dt [s] | f/f0 final | f/f0 used | window mean +- SE (last %g s) | drift | range | period [s] | settled | x asym / U_avg | wall [s] |" % window)
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for n, r in rows:
        w = r["window"]
        print("| %d | %d | %.3g | %.4f | %.4f | %s | %s | %s | %s | %s | %s | %.1f |" % (
            n, r["cells"], r["dt"], r["f_over_f0"], r["value"],
            "%.4f +- %.1e" % (w["mean"], w["se"]) if w else "-",
            "%+.1e" % w["drift"] if w else "-",
            "%.4f-%.4f" % (w["min"], w["max"]) if w else "-",
            "%.3g" % w["period"] if w and w["period"] else "-", "steady" if r["steady"] else ("1e-4" if r["settled"] else "no"),
            "%.1e" % r["x_asymmetry_over_uavg"] if "x_asymmetry_over_uavg" in r else "-", r["cost_s"]))
    triplets = {}
    if len(rows) >= 3:
        print("\n| triplet | p | extrapolated | GCI_fine | asymptotic ratio (1 = asymptotic) |")
        print("|---|---|---|---|---|")
        for i in range(len(rows) - 2):
            tr = rows[i:i + 3]
            c = celik([r["value"] for _, r in tr], [n for n, _ in tr])
            name = "/".join(str(n) for n, _ in tr)
            if c:
                triplets[name] = c
                print("| %s | %.2f | %.4f | %.2f %% | %.2f |" % (name, c["p"], c["ext"], 100 * c["gci"], c["asym"]))
            else:
                print("| %s | - | - | - | - (two equal values) |" % name)
    return triplets


def main(argv):
    pos, opts, i = [], {}, 0
    while i < len(argv):
        if argv[i].startswith("--"):
            if i + 1 >= len(argv):
                sys.exit("grid_study.py: option %s needs a value" % argv[i])
            opts[argv[i][2:]] = argv[i + 1]
            i += 2
        else:
            pos.append(argv[i])
            i += 1
    unknown = set(opts) - {"window", "reference", "csv"}
    if unknown or len(pos) != 3:
        sys.exit(__doc__)
    out, ns, schemes = pos[0], [int(n) for n in pos[1].split()], pos[2].split()
    window = float(opts.get("window", 10))
    series, triplets = {}, {}
    for s in schemes:
        series[s] = load(out, ns, s, window)
        triplets[s] = print_series(s, series[s], window)
    if "reference" not in opts:
        return
    ref = opts["reference"]
    if "@" in ref:
        s, tr = ref.split("@")
        if s not in triplets or tr not in triplets[s]:
            sys.exit("grid_study.py: --reference %s: no such scheme/triplet among the runs" % ref)
        ref_value, ref_gci = triplets[s][tr]["ext"], triplets[s][tr]["gci"]
        print("\nReference: Richardson value of %s over N = %s: %.4f (GCI_fine %.2f %%)" % (
            " | ".join(configuration(a) for a in s.split("|")), tr, ref_value, 100 * ref_gci))
    else:
        ref_value = float(ref)
        print("\nReference: %.4f (given)" % ref_value)
    print("\n| configuration | N | f/f0 | error vs %.4f | wall [s] |" % ref_value)
    print("|---|---|---|---|---|")
    lines, seen = [], set()
    for s in schemes:
        for n, r in series[s]:
            if (r["scheme"], n) in seen:  # a run shared by two series counts once
                continue
            seen.add((r["scheme"], n))
            err = (r["value"] - ref_value) / ref_value
            print("| %s | %d | %.4f | %+.2f %% | %.1f |" % (configuration(r["scheme"]), n, r["value"], 100 * err, r["cost_s"]))
            lines.append("duct_cavity_fluid,%s,cells_per_dh,%d,%.6g,%.4g" % (series_name(r["scheme"]), n, abs(err), r["cpu_s"]))
    if "csv" in opts:
        with open(opts["csv"], "w") as f:
            f.write("scene,configuration,parameter,value,error,cpu_time_s\n")
            f.write("\n".join(lines) + "\n")
        print("\nwrote %s (%d rows)" % (opts["csv"], len(lines)))


if __name__ == "__main__":
    main(sys.argv[1:])

#!/bin/bash
# SPDX-License-Identifier: MIT
# The run-time-against-error study (docs/performance.md): runs each scene's program, collects their CSVs
# (bench/runtime_error_csv.hpp) and draws the Pareto plots (bench/pareto_plots.sh).
#
# Usage: bench/runtime_vs_error.sh [OUT_DIR] [scene ...]
#   scenes: two_sphere_collision settling_sphere straight_duct (default: these three, about 15 CPU
#   minutes) and duct_cavity_fluid (the cavity without beads against the continuum f/f0 = 10.0,
#   docs/fluid.md: upwind, TVD and linear upwind to N = 32 and the collocated series, several CPU hours;
#   only when named)
#   env: BIN (default build/release/bin; build the targets restitution_vs_dt coupling_runtime_vs_error
#        duct_flow first: cmake --preset release && cmake --build --preset release --target ...),
#        SETTLING_ARGS (coupling_runtime_vs_error's arguments, default "0.1 3 1": fall height [m],
#        repeats, two-way grid runs on)
# Each run is single-threaded and timed in CPU seconds, so the study can run beside other work; it takes
# about 15 CPU minutes.
set -euo pipefail
HERE=$(dirname "$(readlink -f "$0")")
OUT=${1:-/tmp/cfddem_runtime_vs_error}
shift || true
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(two_sphere_collision settling_sphere straight_duct)
BIN=$(readlink -f "${BIN:-$HERE/../build/release/bin}")
mkdir -p "$OUT"
csvs=()
for s in "${scenes[@]}"; do
  echo "[$(date +%T)] $s" >&2
  case $s in
    two_sphere_collision)
      "$BIN/restitution_vs_dt" --csv "$OUT/two_sphere_collision.csv" >"$OUT/two_sphere_collision.md" ;;
    settling_sphere)
      # shellcheck disable=SC2086
      "$BIN/coupling_runtime_vs_error" ${SETTLING_ARGS:-0.1 3 1} --csv "$OUT/settling_sphere.csv" >"$OUT/settling_sphere.txt" ;;
    straight_duct)
      sd_csv="$OUT/straight_duct.csv"
      OUT="$OUT/straight_duct" CSV="$sd_csv" bash "$HERE/fluid/straight_duct_runtime_vs_error.sh" \
        "$BIN/duct_flow" >"$OUT/straight_duct.md" ;;
    duct_cavity_fluid)
      # the series of docs/fluid.md "The continuum value of the cavity's f/f0" (its commands)
      NS="8 10 12 16 20 24 32" SCHEMES="upwind:quadratic tvd:quadratic tvd:quadratic:1:30 linear-upwind:quadratic \
linear-upwind:quadratic:1:30 collocated" \
        SERIES="tvd:quadratic:1:30|tvd:quadratic linear-upwind:quadratic:1:30|linear-upwind:quadratic upwind:quadratic collocated" \
        WINDOW=20 REFERENCE=10.0 CSV="$OUT/duct_cavity_fluid.csv" OUT="$OUT/duct_cavity_fluid" \
        bash "$HERE/fluid/grid_study.sh" "$BIN/duct_flow" >"$OUT/duct_cavity_fluid.md" ;;
    *) echo "unknown scene '$s' (two_sphere_collision, settling_sphere, straight_duct, duct_cavity_fluid)" >&2; exit 2 ;;
  esac
  csvs+=("$OUT/$s.csv")
done
bash "$HERE/pareto_plots.sh" -o "$OUT" "${csvs[@]}"

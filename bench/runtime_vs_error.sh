#!/bin/bash
# SPDX-License-Identifier: MIT
# The run-time-against-error study (docs/performance.md): runs each scene's program, collects their CSVs
# (bench/runtime_error_csv.hpp) and draws the Pareto plots (bench/pareto_plots.sh).
#
# Usage: bench/runtime_vs_error.sh [OUT_DIR] [scene ...]
#   scenes: two_sphere_collision settling_sphere straight_duct (default: all three)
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
    *) echo "unknown scene '$s' (two_sphere_collision, settling_sphere, straight_duct)" >&2; exit 2 ;;
  esac
  csvs+=("$OUT/$s.csv")
done
bash "$HERE/pareto_plots.sh" -o "$OUT" "${csvs[@]}"

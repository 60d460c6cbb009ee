#!/bin/bash
# SPDX-License-Identifier: MIT
# Pareto plots of the run-time-against-error programs: one PNG per scene, relative error against run
# time (CPU seconds of a single-threaded run) on log-log axes, one series per configuration, the points of
# a series joined in the order of the swept parameter and labelled with its value, the key outside the
# data. One visual rule for every scene: a configuration "FAMILY | VARIANT" is drawn in FAMILY's colour
# with VARIANT's line style (solid, dashed, dotted, ... in order of appearance); one without " | " is its
# own family.
#
# Usage: bench/pareto_plots.sh -o OUT_DIR file.csv [file.csv ...]
#   Each CSV has the header scene,configuration,parameter,value,error,cpu_time_s
#   (bench/runtime_error_csv.hpp). Rows whose error is not a positive number (a refused or failed run,
#   or an exact result) cannot be drawn on a log axis: they are left out and listed on stderr.
#   Writes OUT_DIR/pareto_<scene>.png and OUT_DIR/pareto_<scene>.gp (the gnuplot script, to restyle).
set -euo pipefail
out=
files=()
while [ $# -gt 0 ]; do
  case $1 in
    -o) out=$2; shift 2 ;;
    -h|--help) sed -n '3,12p' "$0"; exit 0 ;;
    *) files+=("$1"); shift ;;
  esac
done
[ -n "$out" ] && [ ${#files[@]} -gt 0 ] || { echo "usage: $0 -o OUT_DIR file.csv [...]" >&2; exit 2; }
command -v gnuplot >/dev/null || { echo "gnuplot not found (apt-get install gnuplot-nox)" >&2; exit 2; }
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for f in "${files[@]}"; do
  head -1 "$f" | grep -qx 'scene,configuration,parameter,value,error,cpu_time_s' ||
    { echo "$f: not a run-time-against-error CSV (header scene,configuration,parameter,value,error,cpu_time_s)" >&2; exit 2; }
done
# Split into one data file per (scene, series): value error cpu; series names kept in a list per scene.
awk -F, -v work="$work" '
  FNR == 1 { next }
  NF != 6 { printf "%s:%d: expected 6 fields, got %d\n", FILENAME, FNR, NF > "/dev/stderr"; bad = 1; next }
  {
    scene = $1; conf = $2; err = $5 + 0; cpu = $6 + 0
    if (!(err > 0) || $5 ~ /nan|inf/ || !(cpu > 0)) {
      printf "left out (error %s, CPU time %s): %s / %s / %s = %s\n", $5, $6, scene, conf, $3, $4 > "/dev/stderr"; next
    }
    key = scene SUBSEP conf
    if (!(key in id)) { id[key] = ++n[scene]; print conf > (work "/" scene ".series"); param[scene] = $3 }
    print $4, $5, $6 > (work "/" scene "_" id[key] ".dat")
    if (!(scene in seen)) { seen[scene] = 1; print scene > (work "/scenes") }
  }
  END { exit bad }' "${files[@]}"
[ -s "$work/scenes" ] || { echo "no rows to plot" >&2; exit 1; }
# colours: a qualitative palette (Okabe-Ito plus greys), distinct for up to 10 series; line styles cycle
colours=("#0072B2" "#D55E00" "#009E73" "#CC79A7" "#E69F00" "#56B4E9" "#000000" "#F0E442" "#777777" "#882255")
while read -r scene; do
  gp="$out/pareto_$scene.gp"
  {
    echo "set terminal pngcairo size 1100,560 noenhanced font ',11'"
    echo "set output 'pareto_$scene.png'"
    echo "set title 'Run time against error: $scene (label: the swept value)'"
    echo "set logscale xy; set grid xtics ytics mxtics mytics lc rgb '#dddddd'"
    echo "set format x '%g'; set format y '%g'"
    echo "set xlabel 'run time (CPU, one thread) [s]'; set ylabel 'relative error [-]'"
    echo "set key outside right top vertical"
    # room for the key: the longest series name plus the sample line, in character widths
    echo "set rmargin $(awk '{ if (length($0) > m) m = length($0) } END { print m + 12 }' "$work/$scene.series")"
    printf "plot "
    k=0
    unset fam_of var_of
    declare -A fam_of=() var_of=()
    while IFS= read -r conf; do
      k=$((k + 1))
      fam=${conf%% | *}
      var=_  # (no variant: the first line style)
      [[ $conf == *" | "* ]] && var=${conf#* | }
      [ -n "${fam_of[$fam]+x}" ] || fam_of[$fam]=${#fam_of[@]}
      [ -n "${var_of[$var]+x}" ] || var_of[$var]=${#var_of[@]}
      c=${colours[$((fam_of[$fam] % ${#colours[@]}))]}
      dt=$((var_of[$var] + 1))
      sort -g -k1,1 "$work/${scene}_$k.dat" >"$out/pareto_${scene}_$k.dat"
      [ $k -gt 1 ] && printf ", \\\\\n     "
      printf "'pareto_%s_%d.dat' using 3:2 with linespoints lc rgb '%s' dt %d lw 1.5 pt 7 ps 0.8 title '%s', " \
        "$scene" "$k" "$c" "$dt" "${conf//\'/\'\'}"
      printf "'' using 3:2:(sprintf('%%g', \$1)) with labels offset 0.6,0.6 font ',8' tc rgb '%s' notitle" "$c"
    done <"$work/$scene.series"
    echo
  } >"$gp"
  (cd "$out" && gnuplot "pareto_$scene.gp")
  echo "$out/pareto_$scene.png"
done <"$work/scenes"

#!/bin/bash
# SPDX-License-Identifier: MIT
# ctest bench_pareto_plots: bench/pareto_plots.sh on hand-made CSVs. Two scenes give two PNGs; a row
# with a NaN error is left out and named; a file with another header, or a row with a comma too many,
# is refused with a non-zero exit.
set -u
here=$(dirname "$(readlink -f "$0")")
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cat >"$t/a.csv" <<'CSV'
scene,configuration,parameter,value,error,cpu_time_s
alpha,fine | e=0.1,n,10,0.1,1
alpha,fine | e=0.1,n,20,0.025,2
alpha,fine | e=0.5,n,10,0.2,1.1
alpha,coarse,n,10,nan,0.5
beta,staggered,cells_per_dh,8,0.017,0.04
beta,staggered,cells_per_dh,16,0.003,0.7
CSV
bash "$here/pareto_plots.sh" -o "$t/out" "$t/a.csv" >"$t/log" 2>&1 || { cat "$t/log"; fail "exit $? on a good CSV"; }
for s in alpha beta; do
  [ "$(head -c 4 "$t/out/pareto_$s.png" | od -An -tx1 | tr -d ' ')" = 89504e47 ] || fail "pareto_$s.png is not a PNG"
done
grep -q "left out (error nan" "$t/log" || { cat "$t/log"; fail "the NaN row was not named"; }
# the two e variants of family 'fine' share a colour and differ in line style
grep -q "lc rgb '#0072B2' dt 1" "$t/out/pareto_alpha.gp" && grep -q "lc rgb '#0072B2' dt 2" "$t/out/pareto_alpha.gp" ||
  fail "family colour / variant line style rule not applied"
printf 'scene,config,error\nx,y,1\n' >"$t/bad.csv"
bash "$here/pareto_plots.sh" -o "$t/out2" "$t/bad.csv" >/dev/null 2>&1 && fail "a CSV with another header was accepted"
printf 'scene,configuration,parameter,value,error,cpu_time_s\nx,a,b,n,1,0.1,1\n' >"$t/bad2.csv"
bash "$here/pareto_plots.sh" -o "$t/out3" "$t/bad2.csv" >/dev/null 2>&1 && fail "a row with 7 fields was accepted"
echo "bench_pareto_plots: ok"

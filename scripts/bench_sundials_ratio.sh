#!/bin/sh
# bench_sundials_ratio.sh -- the 600 s IDA run of make bench with the packaged
# and the optimized SUNDIALS, side by side (called by make bench):
#   bench_sundials_ratio.sh PACKAGED_BENCH OPT_BENCH CSV
# runs the ida600 section of both bench binaries alternately, twice each
# (the smaller wall time of each kept, so a passing load spike does not
# decide), prints the ratio and appends the rows to CSV.
set -eu
packaged=$1 opt=$2 csv=$3 root=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for i in 1 2; do
  taskset -c 0 "$packaged" "$root" ida600 "$tmp/p$i.csv" > /dev/null
  taskset -c 0 "$opt" "$root" ida600 "$tmp/o$i.csv" > /dev/null
done
wall() { awk -F, '$1 == "dyn_ida_dae_massless" && $3 == "wall_seconds" { print $4 }' "$@" | sort -g | head -n 1; }
wp=$(wall "$tmp"/p*.csv)
wo=$(wall "$tmp"/o*.csv)
ratio=$(awk -v a="$wp" -v b="$wo" 'BEGIN { printf "%.3f", a / b }')
{
  echo "dyn_ida_dae_massless_sundials_packaged,16,wall_seconds,$wp,s"
  echo "dyn_ida_dae_massless_sundials_opt,16,wall_seconds,$wo,s"
  echo "dyn_ida_sundials_packaged_over_opt,16,wall_time_ratio,$ratio,-"
} >> "$csv"
echo "600 s IDA run (S1, 10 m/s, DAE): packaged SUNDIALS $wp s, optimized (make sundials-opt) $wo s: ratio $ratio"

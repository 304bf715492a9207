#!/bin/sh
# bench_sundials_ratio.sh -- the 600 s IDA run of make bench with the packaged
# and the optimized SUNDIALS, side by side (called by make bench):
#   bench_sundials_ratio.sh PACKAGED_BENCH OPT_BENCH CSV
# runs the ida600 section of both bench binaries alternately, three times
# each (the smallest time of each kept, so a passing load spike does not
# decide), prints the ratios of the CPU and of the wall times (the CPU
# time is what counts on a shared machine) and appends the rows to CSV.
set -eu
packaged=$1 opt=$2 csv=$3 root=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for i in 1 2 3; do
  taskset -c 0 "$packaged" "$root" ida600 "$tmp/p$i.csv" > /dev/null
  taskset -c 0 "$opt" "$root" ida600 "$tmp/o$i.csv" > /dev/null
done
best() {  # metric files...: the smallest value
  m=$1; shift
  awk -F, -v m="$m" '$1 == "dyn_ida_dae_massless" && $3 == m { print $4 }' "$@" | sort -g | head -n 1
}
wp=$(best wall_seconds "$tmp"/p*.csv) wo=$(best wall_seconds "$tmp"/o*.csv)
cp=$(best cpu_seconds "$tmp"/p*.csv) co=$(best cpu_seconds "$tmp"/o*.csv)
rw=$(awk -v a="$wp" -v b="$wo" 'BEGIN { printf "%.3f", a / b }')
rc=$(awk -v a="$cp" -v b="$co" 'BEGIN { printf "%.3f", a / b }')
{
  echo "dyn_ida_dae_massless_sundials_packaged,16,wall_seconds,$wp,s"
  echo "dyn_ida_dae_massless_sundials_opt,16,wall_seconds,$wo,s"
  echo "dyn_ida_dae_massless_sundials_packaged,16,cpu_seconds,$cp,s"
  echo "dyn_ida_dae_massless_sundials_opt,16,cpu_seconds,$co,s"
  echo "dyn_ida_sundials_packaged_over_opt,16,cpu_time_ratio,$rc,-"
  echo "dyn_ida_sundials_packaged_over_opt,16,wall_time_ratio,$rw,-"
} >> "$csv"
echo "600 s IDA run (S1, 10 m/s, DAE), best of 3: packaged SUNDIALS $cp s CPU ($wp s wall),"
echo "  optimized (make sundials-opt) $co s CPU ($wo s wall): packaged/optimized = $rc (CPU), $rw (wall)"

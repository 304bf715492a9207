#!/usr/bin/env bash
# branch.sh -- `make bench` (branch part, issue 11 item 6): the S1 galloping
# branch by continuation against the Figure 4 sweep, in one run.
#   sweep    gallop sweep MODEL --wind-range 0:25:1 --direction both
#            (the Fig. 4 command of scripts/paper.sh)
#   branch   gallop branch MODEL from the onset Hopf point up to 25 m/s with
#            the options of scripts/fig4_branches.sh (it ends earlier at a
#            loss of convergence; the rows say where)
# CPU seconds (user + system, /usr/bin/time) of each, their ratio, the
# branch's own time split (integration, sensitivities, linear algebra: wall
# seconds as `gallop branch` prints them), its points and last W.
# Writes bench/branch_results.csv (metric,value,unit) and prints it.
# MODEL defaults to the recommended mesh (S1_graded24; BENCH_BRANCH_MODEL and
# BENCH_BRANCH_ARGS choose another, docs/performance.md section 10); one core each
# (taskset -c 0), one after the other.  Slow: tens of minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
GALLOP=${GALLOP:-build/gallop}
MODEL=${BENCH_BRANCH_MODEL:-models/benchmark/S1_graded24.cfg}
out=${BENCH_BRANCH_OUT:-bench/branch_results.csv}
read -r -a extra <<< "${BENCH_BRANCH_ARGS:-}"   # e.g. --set cable.elements=8, given to both commands
tmp=$(mktemp -d /tmp/gallop_branch_bench.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
rows=()
row() { rows+=("$1,$2,$3"); printf '%-36s %12s %s\n' "$1" "$2" "$3"; }
cpu() { awk '{ printf "%.1f", $1 + $2 }' "$1"; }
pin=(); command -v taskset > /dev/null && pin=(taskset -c 0)

/usr/bin/time -f '%U %S' -o "$tmp/sweep.time" "${pin[@]}" "$GALLOP" sweep "$MODEL" --wind-range 0:25:1 \
  --direction both "${extra[@]}" --out "$tmp/sweep.csv" > "$tmp/sweep.txt"
/usr/bin/time -f '%U %S' -o "$tmp/branch.time" "${pin[@]}" "$GALLOP" branch "$MODEL" --wind-range 0:25 \
  --step 4 --max-step 32 --bisections 3 --max-points 90 "${extra[@]}" --out "$tmp/branch.csv" > "$tmp/branch.txt" || true  # a loss of convergence still counts
ts=$(cpu "$tmp/sweep.time") tb=$(cpu "$tmp/branch.time")
row model "$MODEL" ""
row sweep_both_0_25_cpu "$ts" s
row sweep_speeds "$(($(wc -l < "$tmp/sweep.csv") - 1))" rows
row branch_cpu "$tb" s
row branch_points "$(($(wc -l < "$tmp/branch.csv") - 1))" rows
row branch_last_wind_speed "$(tail -1 "$tmp/branch.csv" | cut -d, -f1)" m/s
row branch_stopped "$(grep -q '^stopped' "$tmp/branch.txt" && sed -n 's/^stopped = //p' "$tmp/branch.txt" | tr ' ' _ || echo no)" ""
for k in integration sensitivities linear_algebra; do
  row "branch_time_$k" "$(sed -n "s/^time_$k = \([0-9.]*\) s.*/\1/p" "$tmp/branch.txt")" "s wall"
done
row sweep_over_branch "$(echo "$ts / $tb" | bc -l | xargs printf '%.3f')" "(target >= 10)"
{ echo "metric,value,unit"; printf '%s\n' "${rows[@]}"; } > "$out"

#!/usr/bin/env bash
# onset_curve.sh -- `make bench` (curve part): the critical wind speeds of
# S3 (recommended mesh) as curves against the sampled search they replace,
# each measured as the CPU time of one process tree (user + system, GNU
# time), all in one run, on one core (the studies with --jobs 1):
#   map        the onset map, 4 eccentricities x 0-360 deg:
#              models/studies/onset_map_S3.cfg (288 sampled cases) with the
#              dense pencil (issue 24's baseline) against
#              models/studies/onset_map_S3_curves.cfg (4 curve cases), and
#              the sampled study as written, with the Arnoldi eigensolver
#              the curves use (like with like; make paper runs this one)
#   worst      the worst ice angle of S3 (e = 1.68 mm) over -90:90 deg:
#              `gallop onset --worst-ice-angle` (NLopt GN_DIRECT_L, then
#              LN_BOBYQA) against the lowest onset of `gallop onset --curve
#              ice.angle=-90:90:5`, with the default and the Arnoldi
#              eigensolver
# Writes bench/onset_curve_results.csv (metric,value,unit) and prints it.
# ONSET_CURVE_BENCH_SAMPLED=0 skips the two sampled maps (about 20 min of
# CPU); their rows are then absent.
set -euo pipefail
cd "$(dirname "$0")/.."
GALLOP=${GALLOP:-build/gallop}
SAMPLED=${ONSET_CURVE_BENCH_SAMPLED:-1}
tmp=$(mktemp -d /tmp/gallop_curve_bench.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
out=bench/onset_curve_results.csv
rows=()
row() { rows+=("$1,$2,$3"); printf '%-44s %14s %s\n' "$1" "$2" "$3"; }
# cpu NAME CMD...: the command's CPU time (its children included) into $cpu
cpu() {
  local name=$1; shift
  /usr/bin/time -f '%U %S' -o "$tmp/$name.time" "$@" > "$tmp/$name.txt" 2> "$tmp/$name.err" \
    || { echo "bench: $name failed: $(tail -3 "$tmp/$name.err")" >&2; exit 1; }
  cpu=$(awk '{ printf "%.2f", $1 + $2 }' "$tmp/$name.time")
  row "${name}_cpu" "$cpu" s
}
study_abs() {  # a study file with its model path made absolute
  sed -e "s#\"../benchmark/#\"$PWD/models/benchmark/#" "$1" > "$2"
}

study_abs models/studies/onset_map_S3_curves.cfg "$tmp/curves.cfg"
cpu map_curves "$GALLOP" study "$tmp/curves.cfg" --out "$tmp/curves.csv" --jobs 1
c_curves=$cpu
if [ "$SAMPLED" = 1 ]; then
  # the study file takes Arnoldi (as make paper does since stop 30);
  # map_sampled is the same study with the dense pencil, issue 24's baseline
  study_abs models/studies/onset_map_S3.cfg "$tmp/sampled_arnoldi.cfg"
  sed -e 's#eigensolver = "arnoldi";#eigensolver = "dense";#' "$tmp/sampled_arnoldi.cfg" > "$tmp/sampled.cfg"
  grep -q 'eigensolver = "dense"' "$tmp/sampled.cfg" || { echo "bench: could not set the eigensolver" >&2; exit 1; }
  cpu map_sampled "$GALLOP" study "$tmp/sampled.cfg" --out "$tmp/sampled.csv" --jobs 1
  c_sampled=$cpu
  cpu map_sampled_arnoldi "$GALLOP" study "$tmp/sampled_arnoldi.cfg" --out "$tmp/sampled_arnoldi.csv" --jobs 1
  c_sampled_a=$cpu
  row map_speedup "$(echo "$c_sampled / $c_curves" | bc -l | xargs printf '%.1f')" "x (sampled study with the dense pencil / curves)"
  row map_speedup_same_eigensolver "$(echo "$c_sampled_a / $c_curves" | bc -l | xargs printf '%.1f')" "x (both Arnoldi; the sampled study as in make paper)"
  row map_sampled_same_rows "$(cmp -s <(cut -d, -f1-9 "$tmp/sampled.csv" | sort) <(cut -d, -f1-9 "$tmp/sampled_arnoldi.csv" | sort) && echo yes || echo no)" "(dense and Arnoldi: the same rows but the times)"
  row map_sampled_cases "$(grep -c ',ok,' "$tmp/sampled.csv" || true)" cases
fi
row map_curve_rows "$(awk -F, 'NR > 1 { n += $9 } END { print n }' "$tmp/curves.csv")" rows

S3=models/benchmark/S3_graded24.cfg
cpu worst_nlopt "$GALLOP" onset "$S3" --worst-ice-angle --angle-range -90:90 --out "$tmp/w.csv" --angles-out "$tmp/wa.csv"
c_w=$cpu
row worst_nlopt_angle "$(awk '/^worst_ice_angle = / { print $3 }' "$tmp/worst_nlopt.txt")" deg
row worst_nlopt_onset "$(awk '/^worst_onset = / { print $3 }' "$tmp/worst_nlopt.txt")" m/s
for e in auto arnoldi; do
  cpu worst_curve_$e "$GALLOP" onset "$S3" --curve ice.angle=-90:90:5 --scan-wind-step 2 --eigensolver $e \
    --out "$tmp/wc_$e.csv"
  row worst_curve_${e}_angle "$(awk '/^lowest_onset_value = / { print $3 }' "$tmp/worst_curve_$e.txt")" deg
  row worst_curve_${e}_onset "$(awk '/^lowest_onset = / { print $3 }' "$tmp/worst_curve_$e.txt")" m/s
  row worst_speedup_$e "$(echo "$c_w / $cpu" | bc -l | xargs printf '%.1f')" "x (--worst-ice-angle / --curve)"
done

{ echo "metric,value,unit"; printf '%s\n' "${rows[@]}"; } > "$out"
echo "bench: wrote $out (CPU times of one run; the machine's load is in uptime: $(uptime | sed 's/.*load/load/'))"

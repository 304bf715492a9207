#!/usr/bin/env bash
# paper.sh -- regenerate the paper's figures and tables in results/ from
# nothing (called by `make paper`).  Each scenario is run on the paper's mesh
# (16 beam elements) and on a refined one (64) to show what the mesh does.
set -euo pipefail
cd "$(dirname "$0")/.."
GALLOP=${GALLOP:-build/gallop}
out=results
tmp=results/tmp
mkdir -p "$out" "$tmp"
start=$(date +%s)
say() { printf '[paper %4ds] %s\n' $(( $(date +%s) - start )) "$*" >&2; }

# A copy of a scenario on N elements (aero elements N/2), table path absolute.
refine() {  # scenario N -> path
  local s=$1 n=$2 f="$tmp/${1}_$2.cfg"
  sed -e "s/elements           = 16;/elements           = $n;/" \
      -e "s/elements = 8;/elements = $((n / 2));/" \
      -e "s#\"../aero/#\"$PWD/models/aero/#" "models/benchmark/$s.cfg" > "$f"
  echo "$f"
}

for s in S1 S2 S3; do
  for n in 16 64; do
    m=$(refine "$s" "$n")
    say "Figure 2: static continuation of $s on $n elements, W = 0..25 m/s"
    "$GALLOP" static "$m" --wind-range 0:25:0.5 --out "$out/fig2_${s}_n$n.csv" > /dev/null
  done
done
for s in S1 S3; do
  for n in 16 64; do
    m=$(refine "$s" "$n")
    for w in 0 15; do
      say "Figure 3: twist along the span, $s on $n elements, W = $w m/s"
      "$GALLOP" static "$m" --profile "$w" --out "$out/fig3_${s}_W${w}_n$n.csv" > /dev/null
    done
  done
done
for s in S1 S2 S3; do
  say "growth rate along the static branch of $s, W = 0..30 m/s"
  "$GALLOP" stability "models/benchmark/$s.cfg" --wind-range 0:30:0.25 --out "$out/stability_$s.csv" > /dev/null
  say "onset and restabilization speeds of $s (NLopt)"
  "$GALLOP" onset "models/benchmark/$s.cfg" --wind-range 0:30 --out "$out/onset_$s.csv" > "$tmp/onset_$s.txt"
done
{
  echo "scenario,event,wind_speed,mode"
  for s in S1 S2 S3; do
    awk -v s="$s" '/^(onset|restabilization) = [0-9]/ { m = $6; gsub(/[(,]/, "", m); printf "%s,%s,%s,%s\n", s, $1, $3, m }
                   /^onset = none/ { printf "%s,none,,\n", s }' "$tmp/onset_$s.txt"
  done
} > "$out/onset_table.csv"
say "integrators: work-precision comparison on S1 at 10 m/s (60 s, rotary inertia 2e-3)"
"$GALLOP" compare models/benchmark/S1.cfg --wind 10 --duration 60 --rotary-inertia 2e-3 \
  --out "$out/compare_S1_W10.csv" > /dev/null
say "drawing the figures (gnuplot)"
gnuplot scripts/fig2.gp
gnuplot scripts/fig3.gp
gnuplot scripts/fig_growth.gp
rm -rf "$tmp"
say "done in $(( $(date +%s) - start )) s"
echo "make paper took $(( $(date +%s) - start )) s"

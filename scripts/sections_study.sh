#!/usr/bin/env bash
# sections_study.sh OUT -- the line-section study of issue 22 (docs/results.md,
# "A line section against the single span"), called by scripts/paper.sh.
# The three-span benchmark section (models/sections/three_span.cfg) against
# the single span with fixed ends (models/benchmark/S1_graded24.cfg), and the
# section with a pair of detuning pendulums per span:
#   onset       gallop onset (Arnoldi eigensolver for the sections):
#               sections_onset.csv (model,event,wind_speed,mode,frequency_hz)
#   10 m/s      gallop run, 1800 s from the least stable mode's shape at
#               0.5 m, envelope and loads over t >= 1400 s: sections_envelope_
#               {single,three}.csv, sections_run_{single,three}.txt (tower
#               loads, strings' swing), sections_envelope.png
#   orbit       with SECTIONS_ORBIT=1 only: gallop orbit (Newton-Picard) at
#               10 m/s from the section's 600 s state (period, amplitude,
#               Floquet multipliers): sections_orbit_three.txt, sections_
#               multipliers_three.csv.  Off by default: 320 s of CPU
#               (docs/results.md)
#   branch      with SECTIONS_BRANCH=1 only: gallop branch from the
#               section's Hopf point, 60 points (to 7.0 m/s, past four
#               torus points): sections_branch_three.csv and its figure
#               sections_branch_three.png.  Off by default: about 2500 s
#               of CPU (docs/results.md)
# Writes into OUT; scratch in OUT/tmp.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: sections_study.sh OUT}
GALLOP=${GALLOP:-build/gallop}
tmp=$out/tmp
mkdir -p "$out" "$tmp"
single=models/benchmark/S1_graded24.cfg
three=models/sections/three_span.cfg
pend=models/sections/three_span_pendulums.cfg

{
  echo "model,event,wind_speed,mode,frequency_hz"
  for m in single three pend; do
    case $m in single) f=$single; e=dense ;; three) f=$three; e=arnoldi ;; pend) f=$pend; e=arnoldi ;; esac
    "$GALLOP" onset "$f" --eigensolver "$e" --wind-range 0:30 --out "$tmp/sections_onset_$m.csv" > "$tmp/sections_onset_$m.txt"
    awk -v m="$m" '/^(onset|restabilization) = [0-9]/ { md = $6; gsub(/[(,]/, "", md); printf "%s,%s,%s,%s,%s\n", m, $1, $3, md, $7 }
                   /^onset = none/ { printf "%s,none,,,\n", m }' "$tmp/sections_onset_$m.txt"
  done
} > "$out/sections_onset.csv"

# the start: the least stable mode at 10 m/s, 0.5 m (its name from a 0.1 s run)
start_mode() { "$GALLOP" run "$1" --wind 10 --duration 0.1 --out "$tmp/start.csv" | awk '/^perturbation = / { sub(/,$/, "", $3); print $3 }'; }
for m in single three; do
  f=$single; [ $m = three ] && f=$three
  mode=$(start_mode "$f")
  "$GALLOP" run "$f" --wind 10 --duration 1800 --perturb "$mode:0.5" --out "$tmp/sections_run_$m.csv" \
    --envelope "$out/sections_envelope_$m.csv" --settle 1400 > "$out/sections_run_$m.txt"
done
if [ "${SECTIONS_ORBIT:-0}" = 1 ]; then
  mode=$(start_mode "$three")
  "$GALLOP" run "$three" --wind 10 --duration 600 --perturb "$mode:0.5" --out "$tmp/sections_run600.csv" \
    --state-out "$tmp/sections_state_three.txt" > /dev/null
  "$GALLOP" orbit "$three" --from-run "$tmp/sections_state_three.txt" \
    --multipliers "$out/sections_multipliers_three.csv" > "$out/sections_orbit_three.txt" || true
fi
if [ "${SECTIONS_BRANCH:-0}" = 1 ]; then
  "$GALLOP" branch "$three" --wind-range 2:10 --max-points 60 --out "$out/sections_branch_three.csv" \
    > "$tmp/sections_branch_three.txt"
  gabs=$(cd "$(dirname "$GALLOP")" && pwd)/$(basename "$GALLOP")
  (cd "$out" && "$gabs" plot branch sections_branch_three.csv --out sections_branch_three.png \
    --title "three-span section: the branch from its Hopf point (stable solid, unstable dashed)" > /dev/null)
fi
(cd "$out" && gnuplot "$OLDPWD/scripts/fig_sections.gp")

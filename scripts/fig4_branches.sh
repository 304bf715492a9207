#!/usr/bin/env bash
# fig4_branches.sh -- the galloping branches of Figure 4 (issue 11), computed
# with `gallop branch` on the recommended mesh (models/benchmark/*_graded24.cfg):
#   hopf    S1 from its onset Hopf point up to 25 m/s (or loss of convergence)
#   large   S1's large stable branch of the downward sweep, from a converged
#           orbit at $LARGE_W m/s (`gallop orbit --state-out`), continued down
#           to its fold (the lower end of the hysteresis) and up to 25 m/s
#           (needs `gallop branch --from-orbit`; skipped, with a message, by a
#           gallop without it)
#   s3      S3 at its worst ice angle on this mesh, from its onset Hopf point
#   near    S1 from its onset Hopf point to 5.12 m/s: the stretch near
#           onset where a real multiplier leaves the unit circle between two
#           branch points (the defaults shorten the steps there themselves)
# Writes $out/fig4_branch_<case>.csv (the `gallop branch` columns), the
# summary beside it (.txt, with the time split) and the CPU seconds of every
# run in $out/fig4_branches_time.csv (part,cpu_s,wall_s).
# Called by scripts/paper.sh with its output directory; alone:
#   scripts/fig4_branches.sh DIR [PART...]
# (default: all four parts, as two jobs: hopf then s3, and large then near)
# Each point is a Newton-Picard corrector with a block flow of about 50
# sensitivities (24 elements); every run is niced.
set -euo pipefail
cd "$(dirname "$0")/.."
GALLOP=${GALLOP:-build/gallop}
case $GALLOP in /*) ;; *) GALLOP=$PWD/$GALLOP ;; esac
out=${1:-${PAPER_OUT:-out/paper}}   # paper.sh passes its output directory
shift || true
if [ $# -eq 0 ]; then   # all parts, in two jobs for 2 cores
  [ -f "$out/fig4_branches_time.csv" ] || echo "part,cpu_s,wall_s" > "$out/fig4_branches_time.csv"
  "$0" "$out" hopf s3 & j1=$!
  "$0" "$out" large near & j2=$!
  wait $j1; wait $j2
  exit 0
fi
parts=$*
mkdir -p "$out/tmp"
tmp=$(mktemp -d "$out/tmp/branches.XXXXXX")   # one per call: parts may run side by side

S1=models/benchmark/S1_graded24.cfg
S3=models/benchmark/S3_graded24.cfg
# The ice angle minimizing S3's linear onset on THIS mesh: paper.sh's search
# (S3_worst_ice_angle.txt), else 74.49 deg from
#   gallop onset models/benchmark/S3_graded24.cfg --worst-ice-angle --angle-range 60:100 --global-evals 12 --wind-range 0:30
# (docs/results.md, "The branches"; 77.26 deg on the paper's 16 elements).
S3_WORST_ANGLE_G24=${S3_WORST_ANGLE_G24:-$(cat "$out/S3_worst_ice_angle.txt" 2> /dev/null || echo 74.49)}
LARGE_W=${LARGE_W:-10}
# The defaults of `gallop branch` (issue 23: Newton-Picard, scales that
# follow the orbit, the multipliers' step control), as bench/branch.sh
# measures them; with rtol 1e-7 / atol 1e-9 the sensitivities (not in the
# error test) gave a multiplier of 7.98 on the first orbit next to the Hopf
# point, where the default 1e-9 gives 0.99999.
BRANCH_OPTS=()

timed() {  # part command...: run niced, record CPU and wall seconds
  local part=$1; shift
  local t0; t0=$(date +%s.%N)
  local rc=0
  /usr/bin/time -f '%U %S' -o "$tmp/time_$part" nice -n 10 "$@" || rc=$?
  local wall; wall=$(echo "$(date +%s.%N) - $t0" | bc -l)
  # the last line: a killed run has "Command terminated by signal" first
  awk -v p="$part" -v w="$wall" 'END { printf "%s,%.1f,%.1f\n", p, $1 + $2, w }' "$tmp/time_$part" \
    >> "$out/fig4_branches_time.csv"
  return $rc
}
[ -f "$out/fig4_branches_time.csv" ] || echo "part,cpu_s,wall_s" > "$out/fig4_branches_time.csv"

for part in $parts; do
  case $part in
    hopf)
      # A branch that stops at a loss of convergence is still a result (its
      # rows are written as they come): exit status 1 is not fatal here.
      timed S1_graded24_hopf "$GALLOP" branch "$S1" --wind-range 0:25 "${BRANCH_OPTS[@]}" \
        --out "$out/fig4_branch_S1_graded24_hopf.csv" > "$out/fig4_branch_S1_graded24_hopf.txt" || true ;;
    large)
      # grep reads all of --help: a -q that stops early would SIGPIPE gallop under pipefail
      if ! "$GALLOP" branch --help | grep -- '--from-orbit' > "$tmp/branch_help"; then
        echo "fig4_branches.sh: this gallop has no 'branch --from-orbit': the large S1 branch is skipped" >&2
        continue
      fi
      timed S1_graded24_orbit_W$LARGE_W "$GALLOP" orbit "$S1" --wind "$LARGE_W" --state-out "$tmp/orbit_W$LARGE_W.state" \
        > "$out/fig4_orbit_S1_graded24_W$LARGE_W.txt"
      for dir in down up; do   # side by side
        range=$([ $dir = down ] && echo 0:$LARGE_W || echo $LARGE_W:25)
        timed S1_graded24_large_$dir "$GALLOP" branch "$S1" --from-orbit "$tmp/orbit_W$LARGE_W.state" --direction $dir \
          --wind-range "$range" "${BRANCH_OPTS[@]}" \
          --out "$out/fig4_branch_S1_graded24_large_$dir.csv" > "$out/fig4_branch_S1_graded24_large_$dir.txt" || true &
      done
      wait ;;
    s3)
      timed S3_graded24_worst "$GALLOP" branch "$S3" --set ice.angle="$S3_WORST_ANGLE_G24" --wind-range 0:25 \
        "${BRANCH_OPTS[@]}" --out "$out/fig4_branch_S3_graded24_worst.csv" > "$out/fig4_branch_S3_graded24_worst.txt" || true ;;
    near)
      timed S1_graded24_near_onset "$GALLOP" branch "$S1" --wind-range 0:5.12 \
        --out "$out/fig4_branch_S1_graded24_near_onset.csv" > "$out/fig4_branch_S1_graded24_near_onset.txt" || true ;;
    *) echo "fig4_branches.sh: unknown part '$part' (hopf, large, s3, near)" >&2; exit 2 ;;
  esac
done
rm -rf "$tmp"

#!/usr/bin/env bash
# onset_map.sh -- the maps of the galloping onset of the benchmark cable S3
# (called by scripts/paper.sh; runs alone too):
#   OUT/onset_map.csv   onset over ice angle x eccentricity
#                       (models/studies/onset_map_S3.cfg, 288 cases, on the
#                       recommended mesh S3_graded24)
#   OUT/onset_yaw.csv   onset against the yaw of the wind at the worst
#                       ice angle (models/studies/onset_yaw_S3.cfg)
#   OUT/onset_map.png, OUT/onset_yaw.png   their figures
# OUT is the first argument (paper.sh passes its $out), else $PAPER_OUT, else
# out/paper; `make publish` copies it into results/.
# Both studies run on RANKS MPI ranks (default 2) when gallop was built with
# MPI and mpirun exists, else serially with --jobs RANKS.
# ONSET_MAP_STEP=10 runs a coarser angle grid (10 deg instead of 5);
# ONSET_MAP_PLOT_ONLY=1 only redraws the figures from the CSV files.
set -euo pipefail
cd "$(dirname "$0")/.."
GALLOP=${GALLOP:-build/gallop}
RANKS=${RANKS:-2}
STEP=${ONSET_MAP_STEP:-5}
out=${1:-${PAPER_OUT:-out/paper}}
tmp=$out/tmp_onset_map
mkdir -p "$out" "$tmp"
start=$(date +%s)
say() { printf '[onset_map %4ds] %s\n' $(( $(date +%s) - start )) "$*" >&2; }

launch=()
if command -v mpirun > /dev/null && ldd "$GALLOP" 2> /dev/null | grep libmpi > /dev/null; then
  launch=(mpirun -n "$RANKS")
  [ "$(id -u)" -eq 0 ] && launch+=(--allow-run-as-root)
  [ "$(nproc)" -lt "$RANKS" ] && launch+=(--oversubscribe)
  jobs=1
else
  jobs=$RANKS
fi

study() {  # study-file csv
  rm -f "$2" "$2.meta"
  say "gallop study $1 on ${launch[*]:-1 process} (--jobs $jobs) -> $2"
  "${launch[@]}" "$GALLOP" study "$1" --out "$2" --jobs "$jobs" > "$tmp/$(basename "$2" .csv).txt"
  say "$(grep -E '^(cases|ok|failed|wall_time|cases_per_second) =' "$tmp/$(basename "$2" .csv).txt" | tr '\n' ' ')"
}

map=models/studies/onset_map_S3.cfg
if [ "$STEP" != 5 ]; then  # a coarser copy, the model path made absolute
  sed -e "s#range  = \"0:355:5\"#range  = \"0:$((360 - STEP)):$STEP\"#" \
      -e "s#\"../benchmark/#\"$PWD/models/benchmark/#" "$map" > "$tmp/onset_map_S3_$STEP.cfg"
  grep -q "0:$((360 - STEP)):$STEP" "$tmp/onset_map_S3_$STEP.cfg" || { say "error: could not set the angle step"; exit 1; }
  map=$tmp/onset_map_S3_$STEP.cfg
fi
# The yaw study runs at the worst ice angle of S3 (e = 1.68 mm) on the map's
# grid: the angle of the lowest onset, written to OUT/S3_worst_ice_angle_map.txt
# (paper.sh refines it); the study file's own angle if nothing gallops.
yaw=models/studies/onset_yaw_S3.cfg
worst_on_map() {
  awk -F, 'NR > 1 && $2 + 0 == 0.00168 && $9 == "ok" && $4 != "none" && (m == "" || $4 + 0 < m + 0) { m = $4; a = $3 }
           END { if (a != "") print a }' "$out/onset_map.csv"
}
if [ -z "${ONSET_MAP_PLOT_ONLY:-}" ]; then  # ONSET_MAP_PLOT_ONLY=1: redraw the figures only
  study "$map" "$out/onset_map.csv"
  a=$(worst_on_map)
  if [ -n "$a" ]; then
    echo "$a" > "$out/S3_worst_ice_angle_map.txt"
    sed -e "s#values = \[77.26\]#values = [$a]#" -e "s#\"../benchmark/#\"$PWD/models/benchmark/#" "$yaw" > "$tmp/onset_yaw_S3.cfg"
    grep -q "values = \[$a\]" "$tmp/onset_yaw_S3.cfg" || { say "error: could not set the ice angle of the yaw study"; exit 1; }
    yaw=$tmp/onset_yaw_S3.cfg
    say "worst ice angle of S3 on the map: $a deg (the yaw study runs there)"
  else
    say "S3 (e = 1.68 mm) gallops at no ice angle of the map: the yaw study keeps its file's angle"
  fi
  study "$yaw" "$out/onset_yaw.csv"
fi

# Columns: 1 case, 2 ice.eccentricity, 3 ice.angle, 4 onset, 5 onset_mode,
# 6 restabilization, ... 9 status.  "none" (no onset in 0..30 m/s) is drawn
# as a row of marks on the top edge, a failed case as a cross below it.
# the ice angle of the yaw study, for its title
yaw_ice=$(awk -F, 'NR > 1 { print $3; exit }' "$out/onset_yaw.csv")
gnuplot <<GP
set terminal pngcairo size 1100,650 font ",11"
set output "$out/onset_map.png"
set datafile separator ","
set key outside right top title "ice eccentricity"
set xlabel "ice angle from downwind (deg)"
set ylabel "galloping onset speed (m/s)"
set xrange [-5:360]
set xtics 0,45,360
set yrange [0:34.5]
set grid
set title "S3 benchmark cable, recommended mesh (24 graded elements): linear galloping onset (gallop study, wind 0-30 m/s)"
set label 1 "+ : no galloping in 0-30 m/s (one row per eccentricity)      x : solver failed" at 180,33.6 center font ",10"
set arrow 1 from -5,30 to 360,30 nohead dt 2 lc rgb "gray40"
E = "0 0.00084 0.00168 0.00336"
off(i) = 30.6 + 0.45 * (i - 1)
ok(c) = strcol(9) eq "ok"
sorted = "< sort -t, -k1,1n $out/onset_map.csv | grep -v '^case'"
plot for [i=1:4] sorted using 3:(column(2) == real(word(E, i)) && ok(0) && strcol(4) ne "none" ? column(4) : 1/0) \
       with linespoints pt 7 ps 0.7 lc i title sprintf("e = %.2f mm", 1000 * real(word(E, i))), \
     for [i=1:4] sorted using 3:(column(2) == real(word(E, i)) && ok(0) && strcol(4) eq "none" ? off(i) : 1/0) \
       with points pt 1 ps 0.8 lc i notitle, \
     for [i=1:4] sorted using 3:(column(2) == real(word(E, i)) && !ok(0) ? 32.6 : 1/0) \
       with points pt 2 ps 1.2 lc i notitle
set output "$out/onset_yaw.png"
set terminal pngcairo size 800,550 font ",11"
unset label 1
unset arrow 1
set key inside right center title ""
set xlabel "yaw: angle between the wind and the cable (deg; 90 = normal)"
set xrange [43:92]
set xtics 45,5,90
set yrange [0:34]
set title "S3 (recommended mesh) at the ice angle $yaw_ice deg: onset against the wind direction"
set arrow 1 from 43,30 to 92,30 nohead dt 2 lc rgb "gray40"
set label 1 "no galloping in 0-30 m/s" at 44,31.9 left font ",10"
W0 = system("awk -F, '\$2==90 && \$4+0>0 {print \$4}' $out/onset_yaw.csv")
plot "< sort -t, -k1,1n $out/onset_yaw.csv | grep -v '^case'" using 2:(strcol(9) eq "ok" && strcol(4) ne "none" ? column(4) : 1/0) with linespoints pt 7 lw 2 title "onset (gallop study)", \
     "< sort -t, -k1,1n $out/onset_yaw.csv | grep -v '^case'" using 2:(strcol(9) eq "ok" && strcol(4) eq "none" ? 31 : 1/0) with points pt 1 ps 1.5 title "no galloping", \
     (W0 eq "" ? 1/0 : real(W0) / sin(x * pi / 180)) with lines dt 3 lw 2 title "onset at 90 deg / sin(yaw) (normal component)"
GP
rm -rf "$tmp"
say "figures $out/onset_map.png, $out/onset_yaw.png"

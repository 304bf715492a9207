# Figure 4 (issue 6): settled galloping amplitude at l/4 against the wind
# speed, from `gallop sweep` up (filled) and back down (open), and the l/4
# orbits in the y-z plane at a few speeds.  Rows at rest are drawn at their
# (tiny) measured amplitude.  Data: results/fig4_*.csv, *_traj.csv; the
# worst ice angle of S3 (searched by paper.sh) in S3_worst_ice_angle.txt.
# Over the sweeps, the branches of periodic orbits (gallop branch,
# scripts/fig4_branches.sh: fig4_branch_*.csv): stable solid, unstable
# dashed, special points marked; a missing branch file is skipped.
set terminal pngcairo size 1300,560 font ",11"
set output "fig4_galloping_amplitude.png"
set datafile separator ","
WA = system("cat S3_worst_ice_angle.txt 2> /dev/null")
# S3's orbit in panel (b): the highest upward speed where it settled periodic
WS = system("awk -F, 'NR > 1 && $2 == \"up\" && $7 == \"periodic\" { w = $1 } END { print w }' fig4_S3_worst_graded24.csv 2> /dev/null")
set multiplot layout 1,2 title "Figure 4: galloping at l/4 (representative U-ice coefficients, the recommended 24-element graded mesh; S1 also on the paper's 16 elements; IDA)"
set grid
set key top left
set xlabel "wind speed W (m/s)"
set ylabel "amplitude at l/4, half peak-to-peak (m)"
set title "(a) settled amplitude against W"
set xrange [0:25]
set yrange [0:*]
sel(d) = "< awk -F, 'NR > 1 && $2 == \"".d."\"' "
# A branch's stable (s = "yes") or unstable ("no") rows, a blank line (a break
# of the curve) for the others; the special rows belong to both sides.
BRANCHES = "S1_graded24_hopf S1_graded24_large_down S1_graded24_large_up S1_graded24_near_onset"
br(b, s) = "< awk -F, 'FNR > 1 { if ($9 == \"".s."\" || $11 != \"\") print; else print \"\" }' fig4_branch_".b.".csv 2>/dev/null"
special(k) = "< awk -F, 'FNR > 1 && $11 == \"".k."\"' fig4_branch_*.csv 2>/dev/null"
plot sel("up")."fig4_S1_graded24.csv" u 1:3 w lp pt 7 lc rgb "#1f77b4" t "S1 (e = 0) up", \
     sel("down")."fig4_S1_graded24.csv" u 1:3 w lp pt 6 dt 2 lc rgb "#1f77b4" t "S1 down", \
     sel("up")."fig4_S1.csv" u 1:3 w lp pt 7 ps 0.6 lc rgb "#9467bd" t "S1, paper's 16 elements, up", \
     sel("down")."fig4_S1.csv" u 1:3 w lp pt 6 ps 0.6 dt 2 lc rgb "#9467bd" t "S1, 16 elements, down", \
     sel("up")."fig4_S2_graded24.csv" u 1:3 w lp pt 5 lc rgb "#2ca02c" t "S2 (e = 1.68 mm, C_M)", \
     sel("up")."fig4_S3_graded24.csv" u 1:3 w lp pt 9 lc rgb "#d62728" t "S3 (e = 1.68 mm, no C_M)", \
     sel("up")."fig4_S3_worst_graded24.csv" u 1:3 w lp pt 7 lc rgb "#ff7f0e" t "S3, ice at ".WA." deg, up", \
     sel("down")."fig4_S3_worst_graded24.csv" u 1:3 w lp pt 6 dt 2 lc rgb "#ff7f0e" t "S3, ice at ".WA." deg, down", \
     for [b in BRANCHES] br(b, "yes") u 1:3 w l lw 3 lc rgb "#0b3c68" t (b eq "S1_graded24_hopf" ? "S1 branch (gallop branch): stable" : ""), \
     for [b in BRANCHES] br(b, "no") u 1:3 w l lw 2 dt 2 lc rgb "#0b3c68" t (b eq "S1_graded24_hopf" ? "S1 branch: unstable" : ""), \
     br("S3_graded24_worst", "yes") u 1:3 w l lw 3 lc rgb "#8b4513" t "S3 branch at its worst angle: stable", \
     br("S3_graded24_worst", "no") u 1:3 w l lw 2 dt 2 lc rgb "#8b4513" t "S3 branch: unstable", \
     for [k in "hopf fold branch-point torus period-doubling"] special(k) u 1:3 w p pt (k eq "hopf" ? 4 : k eq "fold" ? 8 : k eq "torus" ? 12 : k eq "branch-point" ? 2 : 10) \
       ps 1.8 lw 2 lc rgb "black" t k
set title "(b) orbits at l/4 (last two cycles), from the static equilibrium (axes not to scale)"
set xlabel "y, out of plane (m)"
set ylabel "z, in plane (m)"
set xrange [*:*]
set yrange [*:*]
set xtics 0.05
set key bottom right font ",9"
orb(w, d) = sprintf("< awk -F, 'NR > 1 && $1 == %s && $2 == \"%s\"' ", w, d)
plot orb("6", "up")."fig4_S1_graded24_traj.csv" u 4:5 w l lw 2 t "S1, 6 m/s", \
     orb("10", "down")."fig4_S1_graded24_traj.csv" u 4:5 w l lw 2 t "S1, 10 m/s (down)", \
     orb("15", "up")."fig4_S1_graded24_traj.csv" u 4:5 w l lw 2 t "S1, 15 m/s", \
     orb("19", "down")."fig4_S1_graded24_traj.csv" u 4:5 w l lw 2 t "S1, 19 m/s (down)", \
     orb(WS eq "" ? "-1" : WS, "up")."fig4_S3_worst_graded24_traj.csv" u 4:5 w l lw 2 t "S3 at ".WA." deg, ".WS." m/s"
unset multiplot

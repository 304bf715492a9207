# Figure 4 (issue 6): settled galloping amplitude at l/4 against the wind
# speed, from `gallop sweep` up (filled) and back down (open), and the l/4
# orbits in the y-z plane at a few speeds.  Rows at rest are drawn at their
# (tiny) measured amplitude.  Data: results/fig4_*.csv, *_traj.csv; the
# worst ice angle of S3 (searched by paper.sh) in S3_worst_ice_angle.txt.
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
plot sel("up")."fig4_S1_graded24.csv" u 1:3 w lp pt 7 lc rgb "#1f77b4" t "S1 (e = 0) up", \
     sel("down")."fig4_S1_graded24.csv" u 1:3 w lp pt 6 dt 2 lc rgb "#1f77b4" t "S1 down", \
     sel("up")."fig4_S1.csv" u 1:3 w lp pt 7 ps 0.6 lc rgb "#9467bd" t "S1, paper's 16 elements, up", \
     sel("down")."fig4_S1.csv" u 1:3 w lp pt 6 ps 0.6 dt 2 lc rgb "#9467bd" t "S1, 16 elements, down", \
     sel("up")."fig4_S2_graded24.csv" u 1:3 w lp pt 5 lc rgb "#2ca02c" t "S2 (e = 1.68 mm, C_M)", \
     sel("up")."fig4_S3_graded24.csv" u 1:3 w lp pt 9 lc rgb "#d62728" t "S3 (e = 1.68 mm, no C_M)", \
     sel("up")."fig4_S3_worst_graded24.csv" u 1:3 w lp pt 7 lc rgb "#ff7f0e" t "S3, ice at ".WA." deg, up", \
     sel("down")."fig4_S3_worst_graded24.csv" u 1:3 w lp pt 6 dt 2 lc rgb "#ff7f0e" t "S3, ice at ".WA." deg, down"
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

# Figure 3 of the paper: aerodynamic twist along the span at W = 0 and 15
# m/s for e = 0 (S1) and e = 1.68 mm (S3), C_M = 0; solid: 16 elements,
# dashed: 64 elements, dotted: the recommended 24 graded elements.
set terminal pngcairo size 1200,500 font ",11"
set output "fig3_twist_profiles.png"
set datafile separator ","
set grid
set xlabel "x (m)"
set ylabel "aerodynamic twist psi (deg)"
set multiplot layout 1,2 title "Twist along the span (C_M = 0)"
set title "(a) W = 0 (self-weight only)"
set key bottom center
plot "fig3_S1_W0_n16.csv" u 1:3 w lp lw 2 pt 7 lc 1 t "e = 0", \
     "fig3_S3_W0_n16.csv" u 1:3 w lp lw 2 pt 7 lc 3 t "e = 1.68 mm", \
     "fig3_S1_W0_n64.csv" u 1:3 w l dt 2 lc 1 t "64 elements", \
     "fig3_S3_W0_n64.csv" u 1:3 w l dt 2 lc 3 notitle, \
     "fig3_S1_W0_ng24.csv" u 1:3 w lp dt 3 pt 6 lc 1 t "24 graded (recommended)", \
     "fig3_S3_W0_ng24.csv" u 1:3 w lp dt 3 pt 6 lc 3 notitle
set title "(b) W = 15 m/s"
plot "fig3_S1_W15_n16.csv" u 1:3 w lp lw 2 pt 7 lc 1 t "e = 0", \
     "fig3_S3_W15_n16.csv" u 1:3 w lp lw 2 pt 7 lc 3 t "e = 1.68 mm", \
     "fig3_S1_W15_n64.csv" u 1:3 w l dt 2 lc 1 t "64 elements", \
     "fig3_S3_W15_n64.csv" u 1:3 w l dt 2 lc 3 notitle, \
     "fig3_S1_W15_ng24.csv" u 1:3 w lp dt 3 pt 6 lc 1 t "24 graded (recommended)", \
     "fig3_S3_W15_ng24.csv" u 1:3 w lp dt 3 pt 6 lc 3 notitle
unset multiplot

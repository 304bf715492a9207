# Figure 2 of the paper: midspan swing and aerodynamic twist against W for
# S1 (e = 0, no C_M), S2 (e = 1.68 mm, C_M), S3 (e = 1.68 mm, no C_M);
# solid: the paper's 16 elements, dashed: 64 elements, dotted: the
# recommended 24 graded elements (models/benchmark/S*_graded24.cfg).
set terminal pngcairo size 1200,500 font ",11"
set output "fig2_static_response.png"
set datafile separator ","
set key top left
set grid
set multiplot layout 1,2 title "Static response in wind (representative U-ice coefficients)"
set xlabel "wind speed W (m/s)"
set ylabel "midspan swing angle phi (deg)"
set title "(a) swing"
plot "fig2_S1_n16.csv" u 1:2 w l lw 2 lc 1 t "S1 e=0, no C_M", \
     "fig2_S2_n16.csv" u 1:2 w l lw 2 lc 2 t "S2 e=1.68 mm, C_M", \
     "fig2_S3_n16.csv" u 1:2 w l lw 2 lc 3 t "S3 e=1.68 mm, no C_M", \
     "fig2_S1_n64.csv" u 1:2 w l dt 2 lc 1 t "64 elements", \
     "fig2_S2_n64.csv" u 1:2 w l dt 2 lc 2 notitle, \
     "fig2_S3_n64.csv" u 1:2 w l dt 2 lc 3 notitle, \
     "fig2_S1_ng24.csv" u 1:2 w l dt 3 lw 2 lc 1 t "24 graded (recommended)", \
     "fig2_S2_ng24.csv" u 1:2 w l dt 3 lw 2 lc 2 notitle, \
     "fig2_S3_ng24.csv" u 1:2 w l dt 3 lw 2 lc 3 notitle
set ylabel "midspan aerodynamic twist psi (deg)"
set title "(b) twist"
set key bottom left
plot "fig2_S1_n16.csv" u 1:3 w l lw 2 lc 1 t "S1", \
     "fig2_S2_n16.csv" u 1:3 w l lw 2 lc 2 t "S2", \
     "fig2_S3_n16.csv" u 1:3 w l lw 2 lc 3 t "S3", \
     "fig2_S1_n64.csv" u 1:3 w l dt 2 lc 1 t "64 elements", \
     "fig2_S2_n64.csv" u 1:3 w l dt 2 lc 2 notitle, \
     "fig2_S3_n64.csv" u 1:3 w l dt 2 lc 3 notitle, \
     "fig2_S1_ng24.csv" u 1:3 w l dt 3 lw 2 lc 1 t "24 graded (recommended)", \
     "fig2_S2_ng24.csv" u 1:3 w l dt 3 lw 2 lc 2 notitle, \
     "fig2_S3_ng24.csv" u 1:3 w l dt 3 lw 2 lc 3 notitle
unset multiplot

# Growth rate of the least stable oscillatory mode along the static branch,
# S1-S3 (issue 4); a positive value is galloping (linear).
set terminal pngcairo size 900,560 font ",11"
set output "stability_growth_rate.png"
set datafile separator ","
set grid
set key top right
set xlabel "wind speed W (m/s)"
set ylabel "largest growth rate of the oscillatory modes (1/s)"
set title "Linear stability (representative U-ice coefficients; solid: the paper's 16 elements, dashed: the recommended 24 graded)"
plot for [i=1:3] "stability_S".i.".csv" u 1:2 w l lw 2 lc i t "S".i, \
     for [i=1:3] "stability_S".i."_graded24.csv" u 1:2 w l lw 2 dt 2 lc i t "S".i.", 24 graded", \
     0 w l lc "black" notitle

# work-precision figure of gallop compare (gnuplot results/compare_S1_W10.csv.gp)
set terminal pngcairo size 900,650 font 'Sans,12'
set output 'results/compare_S1_W10.png'
set datafile separator ','
set logscale xy
set format y '10^{%L}'
set xlabel 'wall time (s)'
set ylabel 'max error of the quarter-span history (m)'
set key top right
set grid
plot for [I in 'ida cvode arkode'] 'results/compare_S1_W10.csv' using (strcol(1) eq I && strcol(4) eq 'yes' ? $13 : 1/0):6 with linespoints lw 2 title I

# scaling.gp -- the scaling figure of docs/performance.md from bench/results.csv:
# assembly (residual + K + C) and KLU refactor + solve time against the number
# of elements N, log-log, with a line of slope 1 through N = 256.
#   gnuplot bench/scaling.gp      (from the repository root; writes bench/scaling.png)
set terminal pngcairo size 800,560 font ",11"
set output "bench/scaling.png"
set datafile separator ","
set logscale xy
set format y "10^{%L}"
set xlabel "elements N (single span)"
set ylabel "time per call (s)"
set key top left
set grid
set title "gallop: cost per Newton iteration against mesh size (one core)"
# reference slope 1 through the N = 256 assembly point
a256 = system("awk -F, '$1==\"assembly\" && $2==256 && $3==\"seconds_per_call\" {print $4}' bench/results.csv") + 0
k256 = system("awk -F, '$1==\"klu_refactor_solve\" && $2==256 {print $4}' bench/results.csv") + 0
plot "< awk -F, '$1==\"assembly\" && $3==\"seconds_per_call\" && $2>0' bench/results.csv" \
       using 2:4 with linespoints pt 7 lw 2 title "assembly: residual + K + C", \
     "< awk -F, '$1==\"klu_refactor_solve\" && $3==\"seconds_per_iteration\" && $2>0' bench/results.csv" \
       using 2:4 with linespoints pt 5 lw 2 title "KLU refactor + solve", \
     [16:4096] a256 * x / 256 with lines dt 2 lc rgb "gray40" title "slope 1", \
     [16:4096] k256 * x / 256 with lines dt 2 lc rgb "gray40" notitle

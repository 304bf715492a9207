# Mesh convergence of S1 (scripts/mesh_convergence.sh): errors against the
# converged uniform curved mesh, per family, against the element count.
# Call with -e "dir='results'".
if (!exists("dir")) dir = "results"
f = dir."/mesh_convergence_errors.csv"
set terminal pngcairo size 1200,900 font ",11"
set output dir."/mesh_convergence.png"
set datafile separator ","
set grid
set key top right
set logscale x 2
set xrange [12:160]
set xlabel "beam elements"
fam(s, c) = (strcol(1) eq s) ? abs(column(c)) : 1/0
set multiplot layout 2,2 title "S1: error against the converged clamped mesh (uniform curved, 512 elements)"
set logscale y
set ylabel "|error| (%)"
set title "(a) midspan swing, 10 m/s"
plot f u 2:(fam("uniform-curved", 6)) w lp pt 7 t "uniform curved", \
     f u 2:(fam("graded-curved", 6)) w p pt 5 ps 1.3 t "graded curved", \
     f u 2:(fam("uniform-straight", 6)) w lp pt 9 t "uniform straight (paper)"
set title "(b) midspan swing, 25 m/s"
plot f u 2:(fam("uniform-curved", 8)) w lp pt 7 t "uniform curved", \
     f u 2:(fam("graded-curved", 8)) w p pt 5 ps 1.3 t "graded curved", \
     f u 2:(fam("uniform-straight", 8)) w lp pt 9 t "uniform straight (paper)"
set ylabel "|error| (deg)"
set title "(c) midspan twist, 25 m/s"
plot f u 2:(fam("uniform-curved", 9)) w lp pt 7 t "uniform curved", \
     f u 2:(fam("graded-curved", 9)) w p pt 5 ps 1.3 t "graded curved", \
     f u 2:(fam("uniform-straight", 9)) w lp pt 9 t "uniform straight (paper)"
set ylabel "|error| (%)"
set title "(d) worst of the six lowest frequencies"
plot f u 2:(fam("uniform-curved", 10)) w lp pt 7 t "uniform curved", \
     f u 2:(fam("graded-curved", 10)) w p pt 5 ps 1.3 t "graded curved", \
     f u 2:(fam("uniform-straight", 10)) w lp pt 9 t "uniform straight (paper)"
unset multiplot

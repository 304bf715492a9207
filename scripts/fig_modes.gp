# The first still-air modes of S1 by family (issue 17): the real part of the
# shape along the span, the out-of-plane modes by uy, the in-plane ones by uz.
# Data: modes_S1_shapes.csv (gallop modes --shapes, undamped).
set terminal pngcairo size 1400,460 font ",11"
set output "modes_S1.png"
set datafile separator ","
set multiplot layout 1,3 title "S1 in still air: the first mode shapes of each family (largest translation = 1)"
set grid
set xlabel "x along the span (m)"
set key bottom center font ",10"
sel(t) = sprintf("< awk -F, '$2 == \"%s\"' modes_S1_shapes.csv", t)
hz(t) = system(sprintf("awk -F, '$2 == \"%s\" { printf \"%%.3f\", $3; exit }' modes_S1_shapes.csv", t))
set title "out-of-plane (u_y)"
plot for [n=1:3] sel("out-of-plane-".n) u 5:8 w lp pt 7 t "out-of-plane-".n." (".hz("out-of-plane-".n)." Hz)"
set title "in-plane symmetric (u_z)"
plot for [n=1:2] sel("in-plane-symmetric-".n) u 5:10 w lp pt 7 t "in-plane-symmetric-".n." (".hz("in-plane-symmetric-".n)." Hz)"
set title "in-plane antisymmetric (u_z)"
plot for [n=1:2] sel("in-plane-antisymmetric-".n) u 5:10 w lp pt 7 t "in-plane-antisymmetric-".n." (".hz("in-plane-antisymmetric-".n)." Hz)"
unset multiplot

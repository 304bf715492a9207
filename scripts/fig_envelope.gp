# Galloping envelope of S1 at 10 m/s along the span (issue 17): peak-to-peak
# motion and the best-fit ellipse of each node's y-z orbit over the settled
# window.  Data: envelope_S1_W10.csv (gallop run --envelope).
set terminal pngcairo size 1300,520 font ",11"
set output "envelope_S1_W10.png"
set datafile separator ","
set multiplot layout 1,2 title "S1 at 10 m/s: galloping envelope along the span (settled, t = 1000-1200 s)"
set grid
set xlabel "x along the span (m)"
set key top right
set title "(a) peak-to-peak motion and ellipse semi-axes"
set ylabel "m"
plot "envelope_S1_W10.csv" u 2:4 w lp pt 7 t "peak-to-peak vertical (z)", \
     "" u 2:3 w lp pt 5 t "peak-to-peak horizontal (y)", \
     "" u 2:7 w l dt 2 lw 2 t "ellipse semi-major", \
     "" u 2:8 w l dt 3 lw 2 t "ellipse semi-minor"
set title "(b) tilt of the ellipse's major axis (from +y towards +z)"
set ylabel "tilt (deg)"
set yrange [-90:90]
set ytics 30
set key off
plot "envelope_S1_W10.csv" u 2:($7 > 0 ? $9 : 1/0) w lp pt 7
unset multiplot

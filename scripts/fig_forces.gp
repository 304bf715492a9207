# Dynamic tension and support loads of S1 galloping at 10 m/s (issue 17),
# the last 20 s of the settled run, against the static values at 10 m/s.
# Data: forces_S1_W10.csv (gallop run --forces), static from
# static_S1_W10.txt.
set terminal pngcairo size 1300,520 font ",11"
set output "forces_S1_W10.png"
set datafile separator ","
st(key) = real(system(sprintf("awk '$1 == \"%s\" { print $3 }' static_S1_W10.txt", key)))
stv(key, k) = real(system(sprintf("awk '$1 == \"%s\" { print $%d }' static_S1_W10.txt", key, k + 2)))
set multiplot layout 1,2 title "S1 galloping at 10 m/s: tension and support reactions (settled), dashed: static at 10 m/s"
set grid
set xlabel "t (s)"
set key bottom right font ",10"
set title "(a) axial force, end and middle elements"
set ylabel "N"
plot "forces_S1_W10.csv" u 1:2 w l t "element 0 (at support 1)", \
     "" u 1:9 w l t "element 7 (midspan)", \
     st("max_tension") w l dt 2 lc rgb "black" t "static max"
set title "(b) reaction of support 1 on the cable"
plot "forces_S1_W10.csv" u 1:(-column(18)) w l t "horizontal along the span, -f_x", \
     "" u 1:20 w l t "vertical f_z", \
     "" u 1:19 w l t "across the wind, f_y", \
     -stv("support1_force", 1) w l dt 2 lc rgb "black" t "static", \
     stv("support1_force", 3) w l dt 2 lc rgb "black" notitle, \
     stv("support1_force", 2) w l dt 2 lc rgb "black" notitle
unset multiplot

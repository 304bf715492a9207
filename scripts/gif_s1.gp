# gif_s1.gp -- the frames of results/galloping_S1_W10.gif (scripts/gif_s1.sh
# prepares dir/side.dat, dir/static.dat, dir/section.dat).
set terminal gif animate delay 5 loop 0 size 1100,420 font ",10"
set output out."/galloping_S1_W10.gif"   # out: the output directory (gif_s1.sh)
r = 0.06      # conductor drawn with this radius (m): about 4x the real 0.014 m
stats dir."/section.dat" u 2:3 nooutput
ymin = STATS_min_x; ymax = STATS_max_x; zmin = STATS_min_y; zmax = STATS_max_y
half = 0.5 * (zmax - zmin) + 3 * r
do for [k = 0:frames - 1] {
  set multiplot layout 1,2 title sprintf("S1 galloping at 10 m/s (settled), t = %.2f s", \
      real(system(sprintf("awk 'NR == %d { print $1 }' %s/section.dat", k + 1, dir))))
  set size 0.62, 0.92
  set origin 0, 0
  set title "(a) the span from the side (vertical not to scale)"
  set xlabel "x (m)"
  set ylabel "z (m)"
  set xrange [0:267]
  set yrange [-7.5:1.5]
  set grid
  set key top center horizontal font ",9"
  plot dir."/static.dat" u 1:2 w l dt 2 lc rgb "gray40" t "static equilibrium at 10 m/s", \
       dir."/side.dat" index k u 1:2 w lp pt 7 ps 0.8 lw 2 lc rgb "#1f77b4" t "galloping", \
       "+" u (xs):(0.3) every ::0::0 w p pt 11 ps 1.5 lc rgb "#d62728" t sprintf("section (b), x = %g m", xs)
  set size 0.38, 0.92
  set origin 0.62, 0
  set title "(b) section at l/4, from its static position"
  set xlabel "y, downwind (m)"
  set ylabel "z (m)"
  set size ratio -1
  set xrange [-half:half]
  set yrange [0.5 * (zmin + zmax) - half:0.5 * (zmin + zmax) + half]
  set key top left vertical font ",9"
  set parametric
  set trange [0:2 * pi]
  yk = real(system(sprintf("awk 'NR == %d { print $2 }' %s/section.dat", k + 1, dir)))
  zk = real(system(sprintf("awk 'NR == %d { print $3 }' %s/section.dat", k + 1, dir)))
  ak = real(system(sprintf("awk 'NR == %d { print $4 }' %s/section.dat", k + 1, dir))) * pi / 180
  plot dir."/section.dat" u 2:3 w l lc rgb "gray70" t "orbit", \
       yk + r * cos(t), zk + r * sin(t) w l lw 2 lc rgb "#1f77b4" t "conductor (enlarged)", \
       "+" u (yk + r * cos(ak)):(zk + r * sin(ak)) every ::0::0 w p pt 7 ps 2 lc rgb "#d62728" t "ice"
  unset parametric
  set size noratio
  unset multiplot
}
unset output

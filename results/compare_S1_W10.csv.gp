# work-precision figure of gallop compare (gnuplot out/paper/compare_S1_W10.csv.gp)
set terminal pngcairo size 900,650 font 'Sans,12'
set output 'out/paper/compare_S1_W10.png'
set datafile separator ','
set logscale xy
set format y '10^{%L}'
set title "S1.cfg, W = 10 m/s, J = 0.002 kg m^2/m (ODE form, every integrator), 60 s simulated\nonly IDA integrates the paper's DAE (J = 0); here all integrate the rotary-inertia ODE" noenhanced
set xlabel 'wall time (s)'
set ylabel 'max error of the quarter-span history (m)'
set key top right
set grid
sel(i) = (strcol(1) eq i && strcol(4) eq 'yes')
plot for [I in 'ida cvode arkode'] 'out/paper/compare_S1_W10.csv' using (sel(I) ? $13 : 1/0):6 with linespoints lw 2 title I, \
     for [I in 'ida cvode arkode'] 'out/paper/compare_S1_W10.csv' using (sel(I) ? $13 : 1/0):6:(sprintf('rtol %.0e', $2)) with labels offset char 1,0.6 left font 'Sans,9' notitle

# log F(m) against linear m (the paper's Fig. 9b): an exponential is a straight line here
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series1_mass_histogram_semilog.gp` to draw series1_mass_histogram_semilog.png again.
set terminal pngcairo size 900,760 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series1_mass_histogram_semilog.png'
set datafile separator ','
set samples 400
set logscale y
set format y '10^{%L}'
set grid
set xlabel 'fragment mass m (g)'
set ylabel 'F(m) (1/g), fragments of 2+ polygons'
set xrange [0:*]
set title 'explosion, all: F(m) on semi-log axes (paper Fig. 9b)' noenhanced
set key below left Left reverse horizontal maxcols 2 font ',10' spacing 1.1
plot 'pooled/s1_v0_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#0072B2' pt 7 ps 0.8 title 'breaking.t_eps = 0.03' noenhanced, \
  (x >= 12.8921648 && x <= 888.000733 ? 2.61947273 * x**(-2.13455938) : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.13 ± 0.03 (MLE, x_min 12.9 g)' noenhanced, \
  (x >= 28.0963528 && x <= 888.000733 ? 0.750049347 * x**(-1.92410925) : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.92 ± 0.15 (broken power law, above 28.1 g)' noenhanced, \
  (x >= 12.8921648 && x <= 888.000733 ? 0.00347880119 * exp(-0.0274014516 * (x - 12.8921648)) : 1/0) with lines lc rgb '#0072B2' dt 3 lw 2 title 'exponential, lambda = 0.0274 ± 0.00058 /g (MLE, m >= 12.9 g)' noenhanced

# log F(m) against linear m (the paper's Fig. 9b): an exponential is a straight line here
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series2_mass_histogram_semilog.gp` to draw series2_mass_histogram_semilog.png again.
set terminal pngcairo size 900,760 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series2_mass_histogram_semilog.png'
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
plot 'pooled/s2_v0_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#0072B2' pt 7 ps 0.8 title 'breaking.t_eps = 0.03' noenhanced, \
  (x >= 7.76860286 && x <= 3291.1786 ? 0.501003748 * x**(-1.66734647) : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.67 ± 0.51 (MLE, x_min 7.77 g)' noenhanced, \
  (x >= 9.38353646 && x <= 3291.1786 ? 0.334920168 * x**(-1.65190478) : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.65 ± 0.36 (broken power law, above 9.38 g)' noenhanced, \
  (x >= 7.76860286 && x <= 3291.1786 ? 0.00184405115 * exp(-0.0096482946 * (x - 7.76860286)) : 1/0) with lines lc rgb '#0072B2' dt 3 lw 2 title 'exponential, lambda = 0.00965 ± 0.00025 /g (MLE, m >= 7.77 g)' noenhanced

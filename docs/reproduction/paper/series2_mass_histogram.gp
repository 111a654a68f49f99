# F(m) of fragments of 2+ polygons (log-log, columns 3 and 7 of the histogram CSV) with the fitted power laws over their ranges
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series2_mass_histogram.gp` to draw series2_mass_histogram.png again.
set terminal pngcairo size 900,760 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series2_mass_histogram.png'
set datafile separator ','
set samples 400
set logscale xy
set format y '10^{%L}'
set grid
set xlabel 'fragment mass m (g)'
set ylabel 'F(m) (1/g), fragments of 2+ polygons'
set title 'impact' noenhanced
set key below left Left reverse horizontal maxcols 2 font ',10' spacing 1.1
plot 'pooled/s2_v0_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#0072B2' pt 7 ps 0.8 title 'breaking.t_eps = 0.03' noenhanced, \
  (x >= 14.2347305 && x <= 1928.23607 ? 3.65746723 * x**(-2.1087192) : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.11 ± 0.03 (MLE, x_min 14.2 g)' noenhanced, \
  (x >= 27.5656828 && x <= 1928.23607 ? 1.76690827 * x**(-2.02955025) : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 2.03 ± 0.12 (broken power law, above 27.6 g)' noenhanced

# F(m) of fragments of 2+ polygons (log-log, columns 3 and 7 of the histogram CSV) with the fitted power laws over their ranges
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series3_mass_histogram.gp` to draw series3_mass_histogram.png again.
set terminal pngcairo size 900,760 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series3_mass_histogram.png'
set datafile separator ','
set samples 400
set logscale xy
set format y '10^{%L}'
set grid
set xlabel 'fragment mass m (g)'
set ylabel 'F(m) (1/g), fragments of 2+ polygons'
set title 'impact' noenhanced
set key below left Left reverse horizontal maxcols 2 font ',10' spacing 1.1
plot 'pooled/s3_v0_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#0072B2' pt 7 ps 0.8 title 'breaking.t_eps = 0.03' noenhanced, \
  (x >= 8.69425563 && x <= 2197.71462 ? 1.31090313 * x**(-1.77383638) : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.77 ± 0.02 (MLE, x_min 8.69 g)' noenhanced, \
  (x >= 70.7145981 && x <= 2197.71462 ? 0.234235897 * x**(-1.44535721) : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.45 ± 0.16 (broken power law, above 70.7 g)' noenhanced

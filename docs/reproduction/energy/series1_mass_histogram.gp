# F(m) of fragments of 2+ polygons (log-log, columns 3 and 7 of the histogram CSV) with the fitted power laws over their ranges
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series1_mass_histogram.gp` to draw series1_mass_histogram.png again.
set terminal pngcairo size 900,760 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series1_mass_histogram.png'
set datafile separator ','
set samples 400
set logscale xy
set format y '10^{%L}'
set grid
set xlabel 'fragment mass m (g)'
set ylabel 'F(m) (1/g), fragments of 2+ polygons'
set title 'potential contact law' noenhanced
set key below left Left reverse horizontal maxcols 2 font ',10' spacing 1.1
plot 'pooled/s1_v0_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#0072B2' pt 7 ps 0.8 title 'explosion.energy = 5000000000' noenhanced, \
  (x >= 8.91387718 && x <= 1584.61814 ? 1.4558012 * x**(-1.80232236) : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.80 ± 0.01 (MLE, x_min 8.91 g)' noenhanced, \
  (x >= 55.3340243 && x <= 1584.61814 ? 0.524598996 * x**(-1.59790524) : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.60 ± 0.09 (broken power law, above 55.3 g)' noenhanced, \
  'pooled/s1_v1_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#D55E00' pt 7 ps 0.8 title 'explosion.energy = 6200000000' noenhanced, \
  (x >= 9.56695803 && x <= 1482.63738 ? 2.163022 * x**(-1.89544689) : 1/0) with lines lc rgb '#D55E00' dt 2 lw 2 title 'beta_mle = 1.90 ± 0.01 (MLE, x_min 9.57 g)' noenhanced, \
  (x >= 10.9859446 && x <= 1482.63738 ? 1.55733221 * x**(-1.85702285) : 1/0) with lines lc rgb '#D55E00' dt 4 lw 2 title 'beta_large = 1.86 ± 0.09 (broken power law, above 11 g)' noenhanced, \
  'pooled/s1_v2_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#009E73' pt 7 ps 0.8 title 'explosion.energy = 8700000000' noenhanced, \
  (x >= 9.58370581 && x <= 1058.98144 ? 3.83289066 * x**(-2.05993472) : 1/0) with lines lc rgb '#009E73' dt 2 lw 2 title 'beta_mle = 2.06 ± 0.01 (MLE, x_min 9.58 g)' noenhanced, \
  (x >= 10.6864133 && x <= 1058.98144 ? 3.01183826 * x**(-2.035502) : 1/0) with lines lc rgb '#009E73' dt 4 lw 2 title 'beta_large = 2.04 ± 0.05 (broken power law, above 10.7 g)' noenhanced

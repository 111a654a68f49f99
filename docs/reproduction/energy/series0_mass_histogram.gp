# F(m) of fragments of 2+ polygons (log-log, columns 3 and 7 of the histogram CSV) with the fitted power laws over their ranges
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series0_mass_histogram.gp` to draw series0_mass_histogram.png again.
set terminal pngcairo size 900,760 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series0_mass_histogram.png'
set datafile separator ','
set samples 400
set logscale xy
set format y '10^{%L}'
set grid
set xlabel 'fragment mass m (g)'
set ylabel 'F(m) (1/g), fragments of 2+ polygons'
set title 'paper''s contact law' noenhanced
set key below left Left reverse horizontal maxcols 2 font ',10' spacing 1.1
plot 'pooled/s0_v0_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#0072B2' pt 7 ps 0.8 title 'explosion.energy = 5000000000' noenhanced, \
  (x >= 13.1582214 && x <= 618.654422 ? 7.97234241 * x**(-2.3548114) : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.35 ± 0.03 (MLE, x_min 13.2 g)' noenhanced, \
  (x >= 40.6987117 && x <= 618.654422 ? 3.39337336 * x**(-2.17234566) : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 2.17 ± 0.06 (broken power law, above 40.7 g)' noenhanced, \
  'pooled/s0_v1_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#D55E00' pt 7 ps 0.8 title 'explosion.energy = 6200000000' noenhanced, \
  (x >= 13.2439039 && x <= 428.85688 ? 11.9719492 * x**(-2.48096399) : 1/0) with lines lc rgb '#D55E00' dt 2 lw 2 title 'beta_mle = 2.48 ± 0.04 (MLE, x_min 13.2 g)' noenhanced, \
  (x >= 38.4422259 && x <= 428.85688 ? 3.98023047 * x**(-2.22966399) : 1/0) with lines lc rgb '#D55E00' dt 4 lw 2 title 'beta_large = 2.23 ± 0.10 (broken power law, above 38.4 g)' noenhanced, \
  'pooled/s0_v2_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#009E73' pt 7 ps 0.8 title 'explosion.energy = 8700000000' noenhanced, \
  (x >= 14.8093657 && x <= 293.024765 ? 17.3298135 * x**(-2.61434821) : 1/0) with lines lc rgb '#009E73' dt 2 lw 2 title 'beta_mle = 2.61 ± 0.03 (MLE, x_min 14.8 g)' noenhanced, \
  (x >= 15.1467922 && x <= 293.024765 ? 14.7825829 * x**(-2.55251993) : 1/0) with lines lc rgb '#009E73' dt 4 lw 2 title 'beta_large = 2.55 ± 0.09 (broken power law, above 15.1 g)' noenhanced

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
plot 'pooled/s0_v0_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#0072B2' pt 7 ps 0.8 title 'run.t_max = 0.005' noenhanced, \
  (x >= 9.2270524 && x <= 1062.20278 ? 2.77739606 * x**(-1.99318104) : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.99 ± 0.02 (MLE, x_min 9.23 g)' noenhanced, \
  (x >= 50.79838 && x <= 1062.20278 ? 0.806609539 * x**(-1.73748494) : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.74 ± 0.05 (broken power law, above 50.8 g)' noenhanced, \
  'pooled/s0_v1_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#D55E00' pt 7 ps 0.8 title 'run.t_max = 0.01' noenhanced, \
  (x >= 9.43039089 && x <= 779.938288 ? 4.58895433 * x**(-2.15254888) : 1/0) with lines lc rgb '#D55E00' dt 2 lw 2 title 'beta_mle = 2.15 ± 0.03 (MLE, x_min 9.43 g)' noenhanced, \
  (x >= 59.7999717 && x <= 779.938288 ? 0.951995968 * x**(-1.80551855) : 1/0) with lines lc rgb '#D55E00' dt 4 lw 2 title 'beta_large = 1.81 ± 0.06 (broken power law, above 59.8 g)' noenhanced, \
  'pooled/s0_v2_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#009E73' pt 7 ps 0.8 title 'run.t_max = 0.02' noenhanced, \
  (x >= 13.1582214 && x <= 618.654422 ? 7.97234241 * x**(-2.3548114) : 1/0) with lines lc rgb '#009E73' dt 2 lw 2 title 'beta_mle = 2.35 ± 0.03 (MLE, x_min 13.2 g)' noenhanced, \
  (x >= 40.6987117 && x <= 618.654422 ? 3.39337336 * x**(-2.17234566) : 1/0) with lines lc rgb '#009E73' dt 4 lw 2 title 'beta_large = 2.17 ± 0.06 (broken power law, above 40.7 g)' noenhanced, \
  'pooled/s0_v3_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#CC79A7' pt 7 ps 0.8 title 'run.t_max = 0.04' noenhanced, \
  (x >= 13.1582214 && x <= 589.440139 ? 13.6639973 * x**(-2.5326095) : 1/0) with lines lc rgb '#CC79A7' dt 2 lw 2 title 'beta_mle = 2.53 ± 0.04 (MLE, x_min 13.2 g)' noenhanced, \
  (x >= 14.9298837 && x <= 589.440139 ? 9.97141736 * x**(-2.48519308) : 1/0) with lines lc rgb '#CC79A7' dt 4 lw 2 title 'beta_large = 2.49 ± 0.07 (broken power law, above 14.9 g)' noenhanced

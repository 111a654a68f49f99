# F(m) of fragments of 2+ polygons (log-log, columns 3 and 7 of the histogram CSV) with the fitted power laws over their ranges
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series0_mass_histogram.gp` to draw series0_mass_histogram.png again.
set terminal pngcairo size 1410,840 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series0_mass_histogram.png'
set datafile separator ','
set samples 400
# One panel per point (more than 4 would overlap), on shared axes.
set logscale xy
set format y '10^{%L}'
set grid
set xlabel 'fragment mass m (g)'
set ylabel 'F(m) (1/g), fragments of 2+ polygons'
x_lo = 1e300
x_hi = -1e300
STATS_records = 0
stats 'pooled/s0_v0_histogram.csv' every ::1 using ($7 > 0 ? $3 : 1/0) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s0_v1_histogram.csv' every ::1 using ($7 > 0 ? $3 : 1/0) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s0_v2_histogram.csv' every ::1 using ($7 > 0 ? $3 : 1/0) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s0_v3_histogram.csv' every ::1 using ($7 > 0 ? $3 : 1/0) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s0_v4_histogram.csv' every ::1 using ($7 > 0 ? $3 : 1/0) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s0_v5_histogram.csv' every ::1 using ($7 > 0 ? $3 : 1/0) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
y_lo = 1e300
y_hi = -1e300
STATS_records = 0
stats 'pooled/s0_v0_histogram.csv' every ::1 using ($7 > 0 ? $7 : 1/0) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v1_histogram.csv' every ::1 using ($7 > 0 ? $7 : 1/0) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v2_histogram.csv' every ::1 using ($7 > 0 ? $7 : 1/0) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v3_histogram.csv' every ::1 using ($7 > 0 ? $7 : 1/0) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v4_histogram.csv' every ::1 using ($7 > 0 ? $7 : 1/0) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v5_histogram.csv' every ::1 using ($7 > 0 ? $7 : 1/0) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
set xrange [x_lo / 1.5 : x_hi * 1.5]
set yrange [y_lo / 3 : y_hi * 3]
set key inside top right Left reverse opaque box lc rgb '#bbbbbb' font ',9' samplen 2
set multiplot layout 2,3 title 't_theta = 4 deg' noenhanced font ',13'
set title 'breaking.t_eps = 0.01' noenhanced
plot 'pooled/s0_v0_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#0072B2' pt 7 ps 0.8 title 'F(m)' noenhanced, \
  (x >= 11.5432863 && x <= 106.966667 ? 1527.91695 * x**(-4.39056321) : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 4.39 ± 0.12 (MLE, x_min 11.5 g)' noenhanced
set title 'breaking.t_eps = 0.02' noenhanced
plot 'pooled/s0_v1_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#0072B2' pt 7 ps 0.8 title 'F(m)' noenhanced, \
  (x >= 16.3815392 && x <= 324.890053 ? 23.4368056 * x**(-2.69363618) : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.69 ± 0.04 (MLE, x_min 16.4 g)' noenhanced, \
  (x >= 32.4873153 && x <= 324.890053 ? 12.8980018 * x**(-2.57263812) : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 2.57 ± 0.07 (broken power law, above 32.5 g)' noenhanced
set title 'breaking.t_eps = 0.03' noenhanced
plot 'pooled/s0_v2_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#0072B2' pt 7 ps 0.8 title 'F(m)' noenhanced, \
  (x >= 13.1582214 && x <= 618.654422 ? 7.97234241 * x**(-2.3548114) : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.35 ± 0.03 (MLE, x_min 13.2 g)' noenhanced, \
  (x >= 40.6987117 && x <= 618.654422 ? 3.39337336 * x**(-2.17234566) : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 2.17 ± 0.06 (broken power law, above 40.7 g)' noenhanced
set title 'breaking.t_eps = 0.04' noenhanced
plot 'pooled/s0_v3_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#0072B2' pt 7 ps 0.8 title 'F(m)' noenhanced, \
  (x >= 19.3601842 && x <= 900.653304 ? 2.30733959 * x**(-2.06150003) : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.06 ± 0.03 (MLE, x_min 19.4 g)' noenhanced, \
  (x >= 86.3048181 && x <= 900.653304 ? 0.358168436 * x**(-1.69783245) : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.70 ± 0.09 (broken power law, above 86.3 g)' noenhanced
set title 'breaking.t_eps = 0.05' noenhanced
plot 'pooled/s0_v4_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#0072B2' pt 7 ps 0.8 title 'F(m)' noenhanced, \
  (x >= 21.5522132 && x <= 1150.96689 ? 0.907346543 * x**(-1.8962201) : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.90 ± 0.04 (MLE, x_min 21.6 g)' noenhanced, \
  (x >= 32.6193823 && x <= 1150.96689 ? 0.235149993 * x**(-1.60038396) : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.60 ± 0.12 (broken power law, above 32.6 g)' noenhanced
set title 'breaking.t_eps = 0.06' noenhanced
plot 'pooled/s0_v5_histogram.csv' every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints lc rgb '#0072B2' pt 7 ps 0.8 title 'F(m)' noenhanced, \
  (x >= 465.219241 && x <= 1114.72447 ? 33294922.7 * x**(-4.50739081) : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 4.51 ± 1.13 (MLE, x_min 465 g)' noenhanced
unset multiplot

# Local slope -d ln F / d ln m of F(m) (fragments of 2+ polygons) between consecutive non-empty log bins, at the geometric mean of their centres, with Poisson errors sqrt(1/N_i + 1/N_j) / ln(c_j / c_i) (columns 3, 4, 5 of local_slope.csv); its plateau at large m is the paper's beta
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series0_local_slope.gp` to draw series0_local_slope.png again.
set terminal pngcairo size 1410,840 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series0_local_slope.png'
set datafile separator ','
set samples 400
# One panel per point (more than 4 would overlap), on shared axes.
set logscale x
set grid
set xlabel 'fragment mass m (g)'
set ylabel 'local slope -d ln F / d ln m'
set yrange [-2<*:*<8]
x_lo = 1e300
x_hi = -1e300
STATS_records = 0
stats 'pooled/s0_v0_local_slope.csv' every ::1 using ($3) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s0_v1_local_slope.csv' every ::1 using ($3) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s0_v2_local_slope.csv' every ::1 using ($3) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s0_v3_local_slope.csv' every ::1 using ($3) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s0_v4_local_slope.csv' every ::1 using ($3) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s0_v5_local_slope.csv' every ::1 using ($3) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
y_lo = 1e300
y_hi = -1e300
STATS_records = 0
stats 'pooled/s0_v0_local_slope.csv' every ::1 using ($4) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v1_local_slope.csv' every ::1 using ($4) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v2_local_slope.csv' every ::1 using ($4) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v3_local_slope.csv' every ::1 using ($4) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v4_local_slope.csv' every ::1 using ($4) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v5_local_slope.csv' every ::1 using ($4) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
set xrange [x_lo / 1.5 : x_hi * 1.5]
set yrange [(y_lo > -2 ? y_lo : -2) - 0.5 : (y_hi < 8 ? y_hi : 8) + 0.5]
set key inside top left Left reverse opaque box lc rgb '#bbbbbb' font ',9' samplen 2
set multiplot layout 2,3 title 'stretch, t_theta = 4 deg: local slope of F(m)' noenhanced font ',13'
set title 'breaking.t_eps = 0.01' noenhanced
plot 'pooled/s0_v0_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 10.8944363 && x <= 171.097235 ? 3.22908086 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 3.23 ± 0.16 (MLE, x_min 10.9 g)' noenhanced, \
  (x >= 12.1729333 && x <= 171.097235 ? 3.25335983 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 3.25 ± 0.05 (broken power law, above 12.2 g)' noenhanced, \
  4.34 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 4.34' noenhanced
set title 'breaking.t_eps = 0.02' noenhanced
plot 'pooled/s0_v1_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 10.4709382 && x <= 778.568267 ? 2.08540296 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.09 ± 0.02 (MLE, x_min 10.5 g)' noenhanced, \
  (x >= 77.6049608 && x <= 778.568267 ? 1.91414255 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.91 ± 0.07 (broken power law, above 77.6 g)' noenhanced, \
  2.39 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 2.39' noenhanced
set title 'breaking.t_eps = 0.03' noenhanced
plot 'pooled/s0_v2_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 8.91387718 && x <= 1584.61814 ? 1.80232236 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.80 ± 0.01 (MLE, x_min 8.91 g)' noenhanced, \
  (x >= 55.3340243 && x <= 1584.61814 ? 1.59790524 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.60 ± 0.09 (broken power law, above 55.3 g)' noenhanced, \
  2.01 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 2.01' noenhanced
set title 'breaking.t_eps = 0.04' noenhanced
plot 'pooled/s0_v3_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 7.41373543 && x <= 1669.76509 ? 1.74297885 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.74 ± 0.34 (MLE, x_min 7.41 g)' noenhanced, \
  (x >= 125.428852 && x <= 1669.76509 ? 0.954960873 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 0.95 ± 0.10 (broken power law, above 125 g)' noenhanced, \
  1.97 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 1.97' noenhanced
set title 'breaking.t_eps = 0.05' noenhanced
plot 'pooled/s0_v4_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 1306.0043 && x <= 2558.99097 ? 6.21293686 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 6.21 ± 1.34 (MLE, x_min 1.31e+03 g)' noenhanced, \
  1.95 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 1.95' noenhanced
set title 'breaking.t_eps = 0.06' noenhanced
plot 'pooled/s0_v5_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 1513.32796 && x <= 3145.80866 ? 6.50990775 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 6.51 ± 1.23 (MLE, x_min 1.51e+03 g)' noenhanced, \
  1.96 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 1.96' noenhanced
unset multiplot

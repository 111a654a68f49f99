# Local slope -d ln F / d ln m of F(m) (fragments of 2+ polygons) between consecutive non-empty log bins, at the geometric mean of their centres, with Poisson errors sqrt(1/N_i + 1/N_j) / ln(c_j / c_i) (columns 3, 4, 5 of local_slope.csv); its plateau at large m is the paper's beta
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series1_local_slope.gp` to draw series1_local_slope.png again.
set terminal pngcairo size 1410,1240 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series1_local_slope.png'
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
stats 'pooled/s1_v0_local_slope.csv' every ::1 using ($3) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s1_v1_local_slope.csv' every ::1 using ($3) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s1_v2_local_slope.csv' every ::1 using ($3) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s1_v3_local_slope.csv' every ::1 using ($3) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s1_v4_local_slope.csv' every ::1 using ($3) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s1_v5_local_slope.csv' every ::1 using ($3) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
STATS_records = 0
stats 'pooled/s1_v6_local_slope.csv' every ::1 using ($3) nooutput
if (STATS_records > 0) { x_lo = (STATS_min < x_lo ? STATS_min : x_lo); x_hi = (STATS_max > x_hi ? STATS_max : x_hi) }
y_lo = 1e300
y_hi = -1e300
STATS_records = 0
stats 'pooled/s1_v0_local_slope.csv' every ::1 using ($4) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s1_v1_local_slope.csv' every ::1 using ($4) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s1_v2_local_slope.csv' every ::1 using ($4) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s1_v3_local_slope.csv' every ::1 using ($4) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s1_v4_local_slope.csv' every ::1 using ($4) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s1_v5_local_slope.csv' every ::1 using ($4) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s1_v6_local_slope.csv' every ::1 using ($4) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
set xrange [x_lo / 1.5 : x_hi * 1.5]
set yrange [(y_lo > -2 ? y_lo : -2) - 0.5 : (y_hi < 8 ? y_hi : 8) + 0.5]
set key inside top left Left reverse opaque box lc rgb '#bbbbbb' font ',9' samplen 2
set multiplot layout 3,3 title 'stretch, t_eps = 3 %: local slope of F(m)' noenhanced font ',13'
set title 'breaking.t_theta_deg = 1' noenhanced
plot 'pooled/s1_v0_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 11.5109457 && x <= 140.090294 ? 4.68610531 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 4.69 ± 0.14 (MLE, x_min 11.5 g)' noenhanced, \
  (x >= 12.4188448 && x <= 140.090294 ? 4.76813488 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 4.77 ± 0.11 (broken power law, above 12.4 g)' noenhanced, \
  4.42 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 4.42' noenhanced
set title 'breaking.t_theta_deg = 2' noenhanced
plot 'pooled/s1_v1_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 9.82130989 && x <= 606.290658 ? 2.43943773 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.44 ± 0.05 (MLE, x_min 9.82 g)' noenhanced, \
  (x >= 40.526997 && x <= 606.290658 ? 2.150134 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 2.15 ± 0.13 (broken power law, above 40.5 g)' noenhanced, \
  2.5 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 2.50' noenhanced
set title 'breaking.t_theta_deg = 3' noenhanced
plot 'pooled/s1_v2_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 8.87966071 && x <= 1115.55099 ? 1.97432364 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.97 ± 0.02 (MLE, x_min 8.88 g)' noenhanced, \
  (x >= 55.3804717 && x <= 1115.55099 ? 1.66433807 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.66 ± 0.15 (broken power law, above 55.4 g)' noenhanced, \
  1.98 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 1.98' noenhanced
set title 'breaking.t_theta_deg = 4' noenhanced
plot 'pooled/s1_v3_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 8.91387718 && x <= 1584.61814 ? 1.80232236 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.80 ± 0.01 (MLE, x_min 8.91 g)' noenhanced, \
  (x >= 55.3340243 && x <= 1584.61814 ? 1.59790524 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.60 ± 0.09 (broken power law, above 55.3 g)' noenhanced, \
  2.01 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 2.01' noenhanced
set title 'breaking.t_theta_deg = 5' noenhanced
plot 'pooled/s1_v4_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 8.39222406 && x <= 1818.49854 ? 1.73373154 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.73 ± 0.01 (MLE, x_min 8.39 g)' noenhanced, \
  (x >= 44.3705329 && x <= 1818.49854 ? 1.49971972 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.50 ± 0.10 (broken power law, above 44.4 g)' noenhanced, \
  1.96 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 1.96' noenhanced
set title 'breaking.t_theta_deg = 6' noenhanced
plot 'pooled/s1_v5_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 8.58043187 && x <= 1955.15375 ? 1.7162514 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.72 ± 0.01 (MLE, x_min 8.58 g)' noenhanced, \
  (x >= 104.63777 && x <= 1955.15375 ? 1.39937898 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.40 ± 0.09 (broken power law, above 105 g)' noenhanced, \
  1.95 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 1.95' noenhanced
set title 'breaking.t_theta_deg = 7' noenhanced
plot 'pooled/s1_v6_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 8.58329872 && x <= 1828.48495 ? 1.70415485 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.70 ± 0.01 (MLE, x_min 8.58 g)' noenhanced, \
  (x >= 116.367547 && x <= 1828.48495 ? 1.3035957 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.30 ± 0.08 (broken power law, above 116 g)' noenhanced, \
  1.97 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 1.97' noenhanced
unset multiplot

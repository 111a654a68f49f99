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
set multiplot layout 3,3 title 't_eps = 3 %: local slope of F(m)' noenhanced font ',13'
set title 'breaking.t_theta_deg = 1' noenhanced
plot 'pooled/s1_v0_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 11.8127759 && x <= 82.1347884 ? 5.76309661 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 5.76 ± 0.32 (MLE, x_min 11.8 g)' noenhanced, \
  4.42 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 4.42' noenhanced
set title 'breaking.t_theta_deg = 2' noenhanced
plot 'pooled/s1_v1_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 10.0042945 && x <= 340.784602 ? 3.06567043 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 3.07 ± 0.11 (MLE, x_min 10 g)' noenhanced, \
  (x >= 10.9632472 && x <= 340.784602 ? 3.14320547 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 3.14 ± 0.26 (broken power law, above 11 g)' noenhanced, \
  2.5 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 2.50' noenhanced
set title 'breaking.t_theta_deg = 3' noenhanced
plot 'pooled/s1_v2_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 13.6523299 && x <= 621.948333 ? 2.52811254 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.53 ± 0.03 (MLE, x_min 13.7 g)' noenhanced, \
  (x >= 28.2732426 && x <= 621.948333 ? 2.42321332 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 2.42 ± 0.08 (broken power law, above 28.3 g)' noenhanced, \
  1.98 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 1.98' noenhanced
set title 'breaking.t_theta_deg = 4' noenhanced
plot 'pooled/s1_v3_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 13.1582214 && x <= 618.654422 ? 2.3548114 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.35 ± 0.03 (MLE, x_min 13.2 g)' noenhanced, \
  (x >= 40.6987117 && x <= 618.654422 ? 2.17234566 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 2.17 ± 0.06 (broken power law, above 40.7 g)' noenhanced, \
  2.01 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 2.01' noenhanced
set title 'breaking.t_theta_deg = 5' noenhanced
plot 'pooled/s1_v4_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 13.3791269 && x <= 832.37331 ? 2.27127242 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.27 ± 0.02 (MLE, x_min 13.4 g)' noenhanced, \
  (x >= 30.7380201 && x <= 832.37331 ? 2.17181864 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 2.17 ± 0.05 (broken power law, above 30.7 g)' noenhanced, \
  1.96 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 1.96' noenhanced
set title 'breaking.t_theta_deg = 6' noenhanced
plot 'pooled/s1_v5_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 13.1407011 && x <= 753.682603 ? 2.22897833 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.23 ± 0.02 (MLE, x_min 13.1 g)' noenhanced, \
  (x >= 14.931717 && x <= 753.682603 ? 2.1618646 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 2.16 ± 0.03 (broken power law, above 14.9 g)' noenhanced, \
  1.95 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 1.95' noenhanced
set title 'breaking.t_theta_deg = 7' noenhanced
plot 'pooled/s1_v6_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'local slope ± Poisson error' noenhanced, \
  (x >= 12.3026617 && x <= 861.94036 ? 2.20927684 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.21 ± 0.02 (MLE, x_min 12.3 g)' noenhanced, \
  (x >= 14.2719876 && x <= 861.94036 ? 2.1272243 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 2.13 ± 0.05 (broken power law, above 14.3 g)' noenhanced, \
  1.97 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 1.97' noenhanced
unset multiplot

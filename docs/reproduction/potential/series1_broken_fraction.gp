# p(s/l), normalised so that it integrates to the broken fraction p0, with binomial standard errors (columns 3, 7, 8 of the broken-fraction CSV)
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series1_broken_fraction.gp` to draw series1_broken_fraction.png again.
set terminal pngcairo size 1410,1240 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series1_broken_fraction.png'
set datafile separator ','
set samples 400
# One panel per point (more than 4 would overlap), on shared axes.
set grid
set xlabel 's/l (beam section / length)'
set ylabel 'p(s/l), integral = p_0'
set yrange [0:*]
y_lo = 1e300
y_hi = -1e300
STATS_records = 0
stats 'pooled/s1_v0_broken_fraction.csv' every ::1 using ($7 + $8) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s1_v1_broken_fraction.csv' every ::1 using ($7 + $8) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s1_v2_broken_fraction.csv' every ::1 using ($7 + $8) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s1_v3_broken_fraction.csv' every ::1 using ($7 + $8) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s1_v4_broken_fraction.csv' every ::1 using ($7 + $8) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s1_v5_broken_fraction.csv' every ::1 using ($7 + $8) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s1_v6_broken_fraction.csv' every ::1 using ($7 + $8) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
set xrange [0:*]
set yrange [0 : y_hi * 1.1]
set key inside top right Left reverse opaque box lc rgb '#bbbbbb' font ',9' samplen 2
set multiplot layout 3,3 title 'stretch, t_eps = 3 %' noenhanced font ',13'
set title 'breaking.t_theta_deg = 1' noenhanced
plot 'pooled/s1_v0_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'p(s/l) ± binomial error' noenhanced
set title 'breaking.t_theta_deg = 2' noenhanced
plot 'pooled/s1_v1_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'p(s/l) ± binomial error' noenhanced
set title 'breaking.t_theta_deg = 3' noenhanced
plot 'pooled/s1_v2_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'p(s/l) ± binomial error' noenhanced
set title 'breaking.t_theta_deg = 4' noenhanced
plot 'pooled/s1_v3_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'p(s/l) ± binomial error' noenhanced
set title 'breaking.t_theta_deg = 5' noenhanced
plot 'pooled/s1_v4_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'p(s/l) ± binomial error' noenhanced
set title 'breaking.t_theta_deg = 6' noenhanced
plot 'pooled/s1_v5_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'p(s/l) ± binomial error' noenhanced
set title 'breaking.t_theta_deg = 7' noenhanced
plot 'pooled/s1_v6_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'p(s/l) ± binomial error' noenhanced
unset multiplot

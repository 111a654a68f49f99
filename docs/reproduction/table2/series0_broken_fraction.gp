# p(s/l), normalised so that it integrates to the broken fraction p0, with binomial standard errors (columns 3, 7, 8 of the broken-fraction CSV)
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series0_broken_fraction.gp` to draw series0_broken_fraction.png again.
set terminal pngcairo size 1410,840 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series0_broken_fraction.png'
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
stats 'pooled/s0_v0_broken_fraction.csv' every ::1 using ($7 + $8) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v1_broken_fraction.csv' every ::1 using ($7 + $8) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v2_broken_fraction.csv' every ::1 using ($7 + $8) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v3_broken_fraction.csv' every ::1 using ($7 + $8) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v4_broken_fraction.csv' every ::1 using ($7 + $8) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
STATS_records = 0
stats 'pooled/s0_v5_broken_fraction.csv' every ::1 using ($7 + $8) nooutput
if (STATS_records > 0) { y_lo = (STATS_min < y_lo ? STATS_min : y_lo); y_hi = (STATS_max > y_hi ? STATS_max : y_hi) }
set xrange [0:*]
set yrange [0 : y_hi * 1.1]
set key inside top right Left reverse opaque box lc rgb '#bbbbbb' font ',9' samplen 2
set multiplot layout 2,3 title 't_theta = 4 deg' noenhanced font ',13'
set title 'breaking.t_eps = 0.01' noenhanced
plot 'pooled/s0_v0_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'p(s/l) ± binomial error' noenhanced
set title 'breaking.t_eps = 0.02' noenhanced
plot 'pooled/s0_v1_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'p(s/l) ± binomial error' noenhanced
set title 'breaking.t_eps = 0.03' noenhanced
plot 'pooled/s0_v2_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'p(s/l) ± binomial error' noenhanced
set title 'breaking.t_eps = 0.04' noenhanced
plot 'pooled/s0_v3_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'p(s/l) ± binomial error' noenhanced
set title 'breaking.t_eps = 0.05' noenhanced
plot 'pooled/s0_v4_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'p(s/l) ± binomial error' noenhanced
set title 'breaking.t_eps = 0.06' noenhanced
plot 'pooled/s0_v5_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'p(s/l) ± binomial error' noenhanced
unset multiplot

# p(s/l), normalised so that it integrates to the broken fraction p0, with binomial standard errors (columns 3, 7, 8 of the broken-fraction CSV)
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series2_broken_fraction.gp` to draw series2_broken_fraction.png again.
set terminal pngcairo size 900,760 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series2_broken_fraction.png'
set datafile separator ','
set samples 400
set grid
set xlabel 's/l (beam section / length)'
set ylabel 'p(s/l), integral = p_0'
set yrange [0:*]
set title 'impact' noenhanced
set key below left Left reverse horizontal maxcols 2 font ',10' spacing 1.1
plot 'pooled/s2_v0_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'breaking.t_eps = 0.03' noenhanced

# p(s/l), normalised so that it integrates to the broken fraction p0, with binomial standard errors (columns 3, 7, 8 of the broken-fraction CSV)
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series0_broken_fraction.gp` to draw series0_broken_fraction.png again.
set terminal pngcairo size 900,760 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series0_broken_fraction.png'
set datafile separator ','
set samples 400
set grid
set xlabel 's/l (beam section / length)'
set ylabel 'p(s/l), integral = p_0'
set yrange [0:*]
set title 'paper''s contact law' noenhanced
set key below left Left reverse horizontal maxcols 2 font ',10' spacing 1.1
plot 'pooled/s0_v0_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'explosion.energy = 5000000000' noenhanced, \
  'pooled/s0_v1_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#D55E00' pt 7 ps 0.8 title 'explosion.energy = 6200000000' noenhanced, \
  'pooled/s0_v2_broken_fraction.csv' every ::1 using 3:7:8 with yerrorlines lc rgb '#009E73' pt 7 ps 0.8 title 'explosion.energy = 8700000000' noenhanced

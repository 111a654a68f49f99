# Local slope -d ln F / d ln m of F(m) (fragments of 2+ polygons) between consecutive non-empty log bins, at the geometric mean of their centres, with Poisson errors sqrt(1/N_i + 1/N_j) / ln(c_j / c_i) (columns 3, 4, 5 of local_slope.csv); its plateau at large m is the paper's beta
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series1_local_slope.gp` to draw series1_local_slope.png again.
set terminal pngcairo size 900,760 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series1_local_slope.png'
set datafile separator ','
set samples 400
set logscale x
set grid
set xlabel 'fragment mass m (g)'
set ylabel 'local slope -d ln F / d ln m'
set yrange [-2<*:*<8]
set title 'explosion, all: local slope of F(m)' noenhanced
set key below left Left reverse horizontal maxcols 2 font ',10' spacing 1.1
plot 'pooled/s1_v0_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'breaking.t_eps = 0.03' noenhanced, \
  (x >= 12.8921648 && x <= 888.000733 ? 2.13455938 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.13 ± 0.03 (MLE, x_min 12.9 g)' noenhanced, \
  (x >= 28.0963528 && x <= 888.000733 ? 1.92410925 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.92 ± 0.15 (broken power law, above 28.1 g)' noenhanced

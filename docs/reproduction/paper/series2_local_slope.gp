# Local slope -d ln F / d ln m of F(m) (fragments of 2+ polygons) between consecutive non-empty log bins, at the geometric mean of their centres, with Poisson errors sqrt(1/N_i + 1/N_j) / ln(c_j / c_i) (columns 3, 4, 5 of local_slope.csv); its plateau at large m is the paper's beta
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series2_local_slope.gp` to draw series2_local_slope.png again.
set terminal pngcairo size 900,760 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series2_local_slope.png'
set datafile separator ','
set samples 400
set logscale x
set grid
set xlabel 'fragment mass m (g)'
set ylabel 'local slope -d ln F / d ln m'
set yrange [-2<*:*<8]
set title 'impact: local slope of F(m)' noenhanced
set key below left Left reverse horizontal maxcols 2 font ',10' spacing 1.1
plot 'pooled/s2_v0_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'breaking.t_eps = 0.03' noenhanced, \
  (x >= 14.2347305 && x <= 1928.23607 ? 2.1087192 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.11 ± 0.03 (MLE, x_min 14.2 g)' noenhanced, \
  (x >= 27.5656828 && x <= 1928.23607 ? 2.02955025 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 2.03 ± 0.12 (broken power law, above 27.6 g)' noenhanced, \
  1.98 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 1.98' noenhanced

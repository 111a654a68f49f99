# Local slope -d ln F / d ln m of F(m) (fragments of 2+ polygons) between consecutive non-empty log bins, at the geometric mean of their centres, with Poisson errors sqrt(1/N_i + 1/N_j) / ln(c_j / c_i) (columns 3, 4, 5 of local_slope.csv); its plateau at large m is the paper's beta
# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot series0_local_slope.gp` to draw series0_local_slope.png again.
set terminal pngcairo size 900,760 enhanced font 'DejaVu Sans,11'
set encoding utf8
set output 'series0_local_slope.png'
set datafile separator ','
set samples 400
set logscale x
set grid
set xlabel 'fragment mass m (g)'
set ylabel 'local slope -d ln F / d ln m'
set yrange [-2<*:*<8]
set title 'paper''s contact law: local slope of F(m)' noenhanced
set key below left Left reverse horizontal maxcols 2 font ',10' spacing 1.1
plot 'pooled/s0_v0_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'explosion.energy = 5000000000' noenhanced, \
  (x >= 13.1582214 && x <= 618.654422 ? 2.3548114 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 2.35 ± 0.03 (MLE, x_min 13.2 g)' noenhanced, \
  (x >= 40.6987117 && x <= 618.654422 ? 2.17234566 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 2.17 ± 0.06 (broken power law, above 40.7 g)' noenhanced, \
  2.01 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 2.01' noenhanced, \
  'pooled/s0_v1_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#D55E00' pt 7 ps 0.8 title 'explosion.energy = 6200000000' noenhanced, \
  (x >= 13.2439039 && x <= 428.85688 ? 2.48096399 : 1/0) with lines lc rgb '#D55E00' dt 2 lw 2 title 'beta_mle = 2.48 ± 0.04 (MLE, x_min 13.2 g)' noenhanced, \
  (x >= 38.4422259 && x <= 428.85688 ? 2.22966399 : 1/0) with lines lc rgb '#D55E00' dt 4 lw 2 title 'beta_large = 2.23 ± 0.10 (broken power law, above 38.4 g)' noenhanced, \
  2.01 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 2.01' noenhanced, \
  'pooled/s0_v2_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#009E73' pt 7 ps 0.8 title 'explosion.energy = 8700000000' noenhanced, \
  (x >= 14.8093657 && x <= 293.024765 ? 2.61434821 : 1/0) with lines lc rgb '#009E73' dt 2 lw 2 title 'beta_mle = 2.61 ± 0.03 (MLE, x_min 14.8 g)' noenhanced, \
  (x >= 15.1467922 && x <= 293.024765 ? 2.55251993 : 1/0) with lines lc rgb '#009E73' dt 4 lw 2 title 'beta_large = 2.55 ± 0.09 (broken power law, above 15.1 g)' noenhanced, \
  2.01 with lines lc rgb '#555555' dt 3 lw 1.5 title 'paper: beta = 2.01' noenhanced

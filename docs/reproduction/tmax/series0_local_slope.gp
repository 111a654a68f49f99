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
plot 'pooled/s0_v0_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'run.t_max = 0.005' noenhanced, \
  (x >= 9.2270524 && x <= 1062.20278 ? 1.99318104 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.99 ± 0.02 (MLE, x_min 9.23 g)' noenhanced, \
  (x >= 50.79838 && x <= 1062.20278 ? 1.73748494 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.74 ± 0.05 (broken power law, above 50.8 g)' noenhanced, \
  'pooled/s0_v1_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#D55E00' pt 7 ps 0.8 title 'run.t_max = 0.01' noenhanced, \
  (x >= 9.43039089 && x <= 779.938288 ? 2.15254888 : 1/0) with lines lc rgb '#D55E00' dt 2 lw 2 title 'beta_mle = 2.15 ± 0.03 (MLE, x_min 9.43 g)' noenhanced, \
  (x >= 59.7999717 && x <= 779.938288 ? 1.80551855 : 1/0) with lines lc rgb '#D55E00' dt 4 lw 2 title 'beta_large = 1.81 ± 0.06 (broken power law, above 59.8 g)' noenhanced, \
  'pooled/s0_v2_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#009E73' pt 7 ps 0.8 title 'run.t_max = 0.02' noenhanced, \
  (x >= 13.1582214 && x <= 618.654422 ? 2.3548114 : 1/0) with lines lc rgb '#009E73' dt 2 lw 2 title 'beta_mle = 2.35 ± 0.03 (MLE, x_min 13.2 g)' noenhanced, \
  (x >= 40.6987117 && x <= 618.654422 ? 2.17234566 : 1/0) with lines lc rgb '#009E73' dt 4 lw 2 title 'beta_large = 2.17 ± 0.06 (broken power law, above 40.7 g)' noenhanced, \
  'pooled/s0_v3_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#CC79A7' pt 7 ps 0.8 title 'run.t_max = 0.04' noenhanced, \
  (x >= 13.1582214 && x <= 589.440139 ? 2.5326095 : 1/0) with lines lc rgb '#CC79A7' dt 2 lw 2 title 'beta_mle = 2.53 ± 0.04 (MLE, x_min 13.2 g)' noenhanced, \
  (x >= 14.9298837 && x <= 589.440139 ? 2.48519308 : 1/0) with lines lc rgb '#CC79A7' dt 4 lw 2 title 'beta_large = 2.49 ± 0.07 (broken power law, above 14.9 g)' noenhanced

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
set title 'potential contact law: local slope of F(m)' noenhanced
set key below left Left reverse horizontal maxcols 2 font ',10' spacing 1.1
plot 'pooled/s1_v0_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#0072B2' pt 7 ps 0.8 title 'run.t_max = 0.005' noenhanced, \
  (x >= 8.91387718 && x <= 1590.59885 ? 1.77680176 : 1/0) with lines lc rgb '#0072B2' dt 2 lw 2 title 'beta_mle = 1.78 ± 0.01 (MLE, x_min 8.91 g)' noenhanced, \
  (x >= 55.9017016 && x <= 1590.59885 ? 1.56163695 : 1/0) with lines lc rgb '#0072B2' dt 4 lw 2 title 'beta_large = 1.56 ± 0.08 (broken power law, above 55.9 g)' noenhanced, \
  'pooled/s1_v1_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#D55E00' pt 7 ps 0.8 title 'run.t_max = 0.01' noenhanced, \
  (x >= 8.91387718 && x <= 1584.61814 ? 1.80158761 : 1/0) with lines lc rgb '#D55E00' dt 2 lw 2 title 'beta_mle = 1.80 ± 0.02 (MLE, x_min 8.91 g)' noenhanced, \
  (x >= 55.3340243 && x <= 1584.61814 ? 1.59770977 : 1/0) with lines lc rgb '#D55E00' dt 4 lw 2 title 'beta_large = 1.60 ± 0.09 (broken power law, above 55.3 g)' noenhanced, \
  'pooled/s1_v2_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#009E73' pt 7 ps 0.8 title 'run.t_max = 0.02' noenhanced, \
  (x >= 8.91387718 && x <= 1584.61814 ? 1.80232236 : 1/0) with lines lc rgb '#009E73' dt 2 lw 2 title 'beta_mle = 1.80 ± 0.01 (MLE, x_min 8.91 g)' noenhanced, \
  (x >= 55.3340243 && x <= 1584.61814 ? 1.59790524 : 1/0) with lines lc rgb '#009E73' dt 4 lw 2 title 'beta_large = 1.60 ± 0.09 (broken power law, above 55.3 g)' noenhanced, \
  'pooled/s1_v3_local_slope.csv' every ::1 using 3:4:5 with yerrorlines lc rgb '#CC79A7' pt 7 ps 0.8 title 'run.t_max = 0.04' noenhanced, \
  (x >= 8.91387718 && x <= 1584.61814 ? 1.80232236 : 1/0) with lines lc rgb '#CC79A7' dt 2 lw 2 title 'beta_mle = 1.80 ± 0.01 (MLE, x_min 8.91 g)' noenhanced, \
  (x >= 55.3340243 && x <= 1584.61814 ? 1.59790524 : 1/0) with lines lc rgb '#CC79A7' dt 4 lw 2 title 'beta_large = 1.60 ± 0.09 (broken power law, above 55.3 g)' noenhanced

# figQ(b): rescaled saturated flux q_sat/(Theta sqrt((s-1) g d^3)) against sqrt(Theta), air (s = 2000); line: qsatsaltation with Theta_d = 0.0051 +- 0.00012 (q linear in Theta, slope 46.7 +- 0.29), c_f = 1.23, a_u u_d = 28.9 fitted
# run in this folder: gnuplot figQ_air.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figQ_air.png'
set key box opaque
set grid
set xlabel '{/Symbol Q}^{1/2}'
set ylabel 'q_{sat} / ({/Symbol Q} ((s-1)gd^3)^{1/2})'
set key bottom right
set xrange [0:0.25]
set yrange [0:*]
plot 'sweep.dat' u 2:6:7 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'sedrans', \
  'model.dat' u 2:($3 > 0 ? $3 : 1/0) w l lw 2 lc rgb 'red' t 'qsatsaltation, fitted'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figQ_air.svg'
replot
unset output

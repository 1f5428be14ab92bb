# figQ(a): rescaled saturated flux q_sat/(Theta sqrt((s-1) g d^3)) against sqrt(Theta), water (s = 2); line: qsatbedload with Theta_d = 0.125 +- 0.0021, mu_d = 0.85 +- 0.032, mu_s = 1.59 +- 0.05 fitted to the runs; dashed: paper parameters
# run in this folder: gnuplot figQ_water.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figQ_water.png'
set key box opaque
set grid
set xlabel '{/Symbol Q}^{1/2}'
set ylabel 'q_{sat} / ({/Symbol Q} ((s-1)gd^3)^{1/2})'
set key top left
set xrange [0.3:0.75]
set yrange [0:*]
plot 'sweep.dat' u 2:6:7 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'sedrans, {/Symbol Q}_d = 0.125 +- 0.0021', \
  'model.dat' u 2:($3 > 0 ? $3 : 1/0) w l lw 2 lc rgb 'red' t 'qsatbedload, fitted', \
  'model.dat' u 2:($4 > 0 ? $4 : 1/0) w l lw 2 dt 2 lc rgb 'blue' t 'qsatbedload, paper parameters'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figQ_water.svg'
replot
unset output

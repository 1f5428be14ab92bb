# figUU (water): mean grain velocity u-bar/sqrt((s-1) g d) against sqrt(Theta/Theta_d); line: upbedload with mu_s = 1.59, mu_d = 0.85 (fitted); dashed: paper parameters
# run in this folder: gnuplot figUU_water.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUU_water.png'
set key box opaque
set grid
set xlabel '({/Symbol Q}/{/Symbol Q}_d)^{1/2}'
set ylabel 'u^p/((s-1)gd)^{1/2}'
set key top left
set xrange [1:*]
plot 'sweep.dat' u 3:12:($11/1.0) w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'sedrans', \
  'model.dat' u 5:($6 > 0 ? $6 : 1/0) w l lw 2 lc rgb 'red' t 'upbedload, fitted', \
  'model.dat' u 7:($8 > 0 ? $8 : 1/0) w l lw 2 dt 2 lc rgb 'blue' t 'upbedload, paper'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUU_water.svg'
replot
unset output

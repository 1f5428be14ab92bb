# figNU (water): transported grains per unit area n d^2 against Theta - Theta_d; line: nbedload with mu_d = 0.85 +- 0.032 (fitted); dashed: paper mu_d = 1, Theta_d = 0.12
# run in this folder: gnuplot figNU_water.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figNU_water.png'
set key box opaque
set grid
set xlabel '{/Symbol Q} - {/Symbol Q}_d'
set ylabel 'n d^2'
set key top left
set xrange [0:*]
set yrange [0:*]
plot 'sweep.dat' u 22:8:9 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'sedrans', \
  'model.dat' u 9:($9 > 0 ? $10 : 1/0) w l lw 2 lc rgb 'red' t 'nbedload, fitted', \
  'model.dat' u 12:($12 > 0 ? $11 : 1/0) w l lw 2 dt 2 lc rgb 'blue' t 'nbedload, paper'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figNU_water.svg'
replot
unset output

# figNU: transported grains per unit area n d^2 against Theta - Theta_d; air with nsaltation (mu_d = 1.23 +- 0.017)
# run in this folder: gnuplot figNU_air.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figNU_air.png'
set key box opaque
set grid
set xlabel '{/Symbol Q} - {/Symbol Q}_d'
set ylabel 'n d^2'
set key top left
set logscale xy
plot 'sweep.dat' u 19:8:9 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'air (s = 2000)', \
  'model.dat' u 4:($4 > 0 ? $5 : 1/0) w l lw 2 lc rgb 'red' t 'nsaltation, fitted', \
  x*6/pi w l dt 2 lc rgb 'gray' t '{/Symbol m}_d = 1'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figNU_air.svg'
replot
unset output

# figZ0: roughness z0/d against u*/sqrt(g d); air runs with the focal-point fit z0focalpoint (H_f = 12.4 d, U_f = 33.4 sqrt(g d))
# run in this folder: gnuplot figZ0.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figZ0.png'
set key box opaque
set grid
set xlabel 'u_*/(gd)^{1/2}'
set ylabel 'z_0/d'
set logscale xy
set key top left
plot 'sweep.dat' u 16:17:18 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'air (s = 2000)', \
  'model.dat' u 8:($9 > 0 ? $9 : 1/0) w l lw 2 lc rgb 'red' t 'z0focalpoint, fitted'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figZ0.svg'
replot
unset output

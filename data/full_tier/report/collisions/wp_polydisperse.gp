# contact law in a 20 % polydisperse bed: relative error of e and t_c against the closed form of each pair (0.8-0.8, 0.8-1.2, 1-1, 1.2-1.2, 0.8 on a fixed 1.2, 0.8 and 1 on the floor; 16 contact onset phases each), mean (lines) and maximum (points) over pairs and phases, at dt = t_c(mean pair)/N; dashed: 0.5 %
# run in this folder: gnuplot wp_polydisperse.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'wp_polydisperse.png'
set key box opaque
set grid
set logscale xy
set format y '10^{%L}'
set xlabel 'N = t_c(mean pair)/dt'
set ylabel 'relative error'
set key top right
plot 'wp_polydisperse.dat' u 1:2 w lp pt 7 lc rgb 'red' t 'e, mean', '' u 1:3 w p pt 6 lc rgb 'red' t 'e, max', \
  '' u 1:4 w lp pt 5 lc rgb 'blue' t 't_c, mean', '' u 1:5 w p pt 4 lc rgb 'blue' t 't_c, max', \
  0.005 w l dt 3 lc rgb 'black' t '0.5 %'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'wp_polydisperse.svg'
replot
unset output

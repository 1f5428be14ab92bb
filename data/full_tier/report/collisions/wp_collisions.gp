# work-precision of the contact law: relative error of the restitution e and the contact duration t_c of a head-on collision against the closed form, versus CPU time per collision, for dt = t_c/N (N labelled); the dashed line is 0.5 %
# run in this folder: gnuplot wp_collisions.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'wp_collisions.png'
set key box opaque
set grid
set logscale xy
set format y '10^{%L}'
set format x '10^{%L}'
set xlabel 'CPU time per collision [s]'
set ylabel 'relative error'
set key bottom left
plot 'wp_grain-grain.dat' u 4:2 w lp pt 7 lc rgb 'red' t 'e, grain-grain', \
  '' u 4:2:(sprintf('%d', $1)) w labels offset 1.5,0.6 font ',9' notitle, \
  '' u 4:3 w lp pt 5 lc rgb 'blue' t 't_c, grain-grain', \
  'wp_grain-floor.dat' u 4:2 w lp pt 6 dt 2 lc rgb 'red' t 'e, grain-floor', \
  '' u 4:3 w lp pt 4 dt 2 lc rgb 'blue' t 't_c, grain-floor', \
  0.005 w l dt 3 lc rgb 'black' t '0.5 %'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'wp_collisions.svg'
replot
unset output

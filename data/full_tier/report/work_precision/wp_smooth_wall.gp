# work-precision: smooth wall, differential eq:l, z+ up to 1e4 (error of u against a tight rk8pd reference vs CPU time; points along a line are tolerances 0.001 to 1e-12)
# run in this folder: gnuplot wp_smooth_wall.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'wp_smooth_wall.png'
set key box opaque
set grid
set logscale xy
set xlabel 'wall time per solve [s]'
set ylabel 'max relative error of u'
set key outside right
set format y '10^{%L}'
plot 'wp_smooth_wall.dat' u ($1==0 && $3==1 ? $5 : 1/0):($4 > 0 ? $4 : 1e-16) w lp pt 4 t 'rkf45', \
  'wp_smooth_wall.dat' u ($1==1 && $3==1 ? $5 : 1/0):($4 > 0 ? $4 : 1e-16) w lp pt 5 t 'rkck', \
  'wp_smooth_wall.dat' u ($1==2 && $3==1 ? $5 : 1/0):($4 > 0 ? $4 : 1e-16) w lp pt 6 t 'rk8pd', \
  'wp_smooth_wall.dat' u ($1==3 && $3==1 ? $5 : 1/0):($4 > 0 ? $4 : 1e-16) w lp pt 7 t 'rk2imp', \
  'wp_smooth_wall.dat' u ($1==4 && $3==1 ? $5 : 1/0):($4 > 0 ? $4 : 1e-16) w lp pt 8 t 'rk4imp', \
  'wp_smooth_wall.dat' u ($1==5 && $3==1 ? $5 : 1/0):($4 > 0 ? $4 : 1e-16) w lp pt 9 t 'bsimp', \
  'wp_smooth_wall.dat' u ($1==6 && $3==1 ? $5 : 1/0):($4 > 0 ? $4 : 1e-16) w lp pt 10 t 'msbdf'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'wp_smooth_wall.svg'
replot
unset output

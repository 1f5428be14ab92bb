# work-precision of q_sat (water, s = 2, Theta = 0.3): batch-means relative error (filled, along each line T = 100 to 800 sqrt(d/g)) and deviation from the L = 800 d, T = 800 run (open) against CPU time; dashed: 2 % tolerance
# run in this folder: gnuplot wp_transport_q.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'wp_transport_q.png'
set key box opaque
set grid
set logscale xy
set xlabel 'CPU time [s]'
set ylabel 'relative error of q_{sat}'
set key outside right
set format y '10^{%L}'
plot 'wp_transport.dat' u ($1==50 ? $4 : 1/0):7 w lp pt 7 lc rgb '#1b9e77' t 'L = 50 d, batch-means error', \
  'wp_transport.dat' u ($1==50 ? $4 : 1/0):($8 > 0 ? $8 : 1/0) w p pt 6 ps 1.5 lc rgb '#1b9e77' t 'L = 50 d, |dev. from reference|', \
  'wp_transport.dat' u ($1==100 ? $4 : 1/0):7 w lp pt 7 lc rgb '#d95f02' t 'L = 100 d, batch-means error', \
  'wp_transport.dat' u ($1==100 ? $4 : 1/0):($8 > 0 ? $8 : 1/0) w p pt 6 ps 1.5 lc rgb '#d95f02' t 'L = 100 d, |dev. from reference|', \
  'wp_transport.dat' u ($1==200 ? $4 : 1/0):7 w lp pt 7 lc rgb '#7570b3' t 'L = 200 d, batch-means error', \
  'wp_transport.dat' u ($1==200 ? $4 : 1/0):($8 > 0 ? $8 : 1/0) w p pt 6 ps 1.5 lc rgb '#7570b3' t 'L = 200 d, |dev. from reference|', \
  'wp_transport.dat' u ($1==400 ? $4 : 1/0):7 w lp pt 7 lc rgb '#e7298a' t 'L = 400 d, batch-means error', \
  'wp_transport.dat' u ($1==400 ? $4 : 1/0):($8 > 0 ? $8 : 1/0) w p pt 6 ps 1.5 lc rgb '#e7298a' t 'L = 400 d, |dev. from reference|', \
  'wp_transport.dat' u ($1==800 ? $4 : 1/0):7 w lp pt 7 lc rgb '#66a61e' t 'L = 800 d, batch-means error', \
  'wp_transport.dat' u ($1==800 ? $4 : 1/0):($8 > 0 ? $8 : 1/0) w p pt 6 ps 1.5 lc rgb '#66a61e' t 'L = 800 d, |dev. from reference|', \
  0.02 w l dt 2 lc rgb 'black' t 'tolerance 2 %'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'wp_transport_q.svg'
replot
unset output

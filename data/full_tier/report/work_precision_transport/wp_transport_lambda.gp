# work-precision of lambda (water, s = 2, Theta = 0.3): block relative error (filled) and deviation from the reference run (open) against CPU time; dashed: 5 % tolerance
# run in this folder: gnuplot wp_transport_lambda.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'wp_transport_lambda.png'
set key box opaque
set grid
set logscale xy
set xlabel 'CPU time [s]'
set ylabel 'relative error of {/Symbol l}'
set key outside right
set format y '10^{%L}'
plot 'wp_transport.dat' u ($1==50 ? $4 : 1/0):11 w lp pt 7 lc rgb '#1b9e77' t 'L = 50 d, batch-means error', \
  'wp_transport.dat' u ($1==50 ? $4 : 1/0):($12 > 0 ? $12 : 1/0) w p pt 6 ps 1.5 lc rgb '#1b9e77' t 'L = 50 d, |dev. from reference|', \
  'wp_transport.dat' u ($1==100 ? $4 : 1/0):11 w lp pt 7 lc rgb '#d95f02' t 'L = 100 d, batch-means error', \
  'wp_transport.dat' u ($1==100 ? $4 : 1/0):($12 > 0 ? $12 : 1/0) w p pt 6 ps 1.5 lc rgb '#d95f02' t 'L = 100 d, |dev. from reference|', \
  'wp_transport.dat' u ($1==200 ? $4 : 1/0):11 w lp pt 7 lc rgb '#7570b3' t 'L = 200 d, batch-means error', \
  'wp_transport.dat' u ($1==200 ? $4 : 1/0):($12 > 0 ? $12 : 1/0) w p pt 6 ps 1.5 lc rgb '#7570b3' t 'L = 200 d, |dev. from reference|', \
  'wp_transport.dat' u ($1==400 ? $4 : 1/0):11 w lp pt 7 lc rgb '#e7298a' t 'L = 400 d, batch-means error', \
  'wp_transport.dat' u ($1==400 ? $4 : 1/0):($12 > 0 ? $12 : 1/0) w p pt 6 ps 1.5 lc rgb '#e7298a' t 'L = 400 d, |dev. from reference|', \
  'wp_transport.dat' u ($1==800 ? $4 : 1/0):11 w lp pt 7 lc rgb '#66a61e' t 'L = 800 d, batch-means error', \
  'wp_transport.dat' u ($1==800 ? $4 : 1/0):($12 > 0 ? $12 : 1/0) w p pt 6 ps 1.5 lc rgb '#66a61e' t 'L = 800 d, |dev. from reference|', \
  0.05 w l dt 2 lc rgb 'black' t 'tolerance 5 %'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'wp_transport_lambda.svg'
replot
unset output

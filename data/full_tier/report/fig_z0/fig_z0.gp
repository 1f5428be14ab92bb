# hydrodynamic roughness z0/d of a static bed against Re* = d u*/nu; smooth-wall line 0.1 nu/u*
# run in this folder: gnuplot fig_z0.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'fig_z0.png'
set key box opaque
set grid
set logscale xy
set format y '10^{%L}'
set xlabel 'Re_* = d u_*/{/Symbol n}'
set ylabel 'z_0/d'
set key bottom left
set xrange [0.05:2e4]
plot 0.1/x w l lw 2 lc rgb 'black' t 'smooth wall z_0 = 0.1 {/Symbol n}/u_*', \
  'z0_erfc.dat' u 1:2 w lp pt 7 lc rgb 'red' t 'erfc bed', \
  'z0_dem.dat' u 1:2 w lp pt 7 lc rgb 'blue' t 'dem bed', \
  0.2 w l dt 2 lc rgb 'gray' t 'd/5 (paper)'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'fig_z0.svg'
replot
unset output

# fig1: flux density theta(z) (thick) and volume fraction phi(z) (thin), air at Theta = 0.02 (dashed)
# run in this folder: gnuplot fig1_air.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'fig1_air.png'
set key box opaque
set grid
set ylabel 'z/d'
set logscale x
set yrange [-2:150]
set key top right
set xlabel '{/Symbol J}(z) [(gd)^{1/2}], {/Symbol f}(z)'
set xrange [1e-6:2]
set format x '10^{%L}'
plot 'runs/theta_0.02/transport_profile.dat' u ($4 > 0 ? $4 : 1/0):1 w l lw 3 dt 2 lc rgb 'red' t '{/Symbol J}, air', \
  '' u ($2 > 0 ? $2 : 1/0):1 w l lw 1 dt 2 lc rgb 'red' t '{/Symbol f}, air'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'fig1_air.svg'
replot
unset output

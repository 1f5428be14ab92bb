# fig1 (water curve): flux density theta(z) and volume fraction phi(z) at Theta = 0.3 (the air curve is in transport_air/fig1_air)
# run in this folder: gnuplot fig1_water.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'fig1_water.png'
set key box opaque
set grid
set xlabel 'profile'
set ylabel 'z/d'
set yrange [-3:6]
set key top right
plot 'runs/theta_0.3/transport_profile.dat' u 4:1 w l lw 2 lc rgb 'black' t '{/Symbol J}(z) [(gd)^{1/2}]', \
  '' u 2:1 w l lw 2 dt 2 lc rgb 'blue' t '{/Symbol f}(z)'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'fig1_water.svg'
replot
unset output

# static bed at Re* = 10: phi/phi_b, u/u*, l/d, total, viscous and turbulent fluid stress (z = 0 where phi = phi_b/2)
# run in this folder: gnuplot fig_static_bed_profiles.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'fig_static_bed_profiles.png'
set key box opaque
set grid
set xlabel 'profile'
set ylabel 'z/d'
set yrange [-3:5]
set xrange [0:3]
set key bottom right
plot 'static_bed_re10.dat' u 7:1 w l lw 2 lc rgb 'black' t '{/Symbol f}/{/Symbol f}_b', \
  '' u ($2/5):1 w l lw 2 lc rgb 'red' t 'u/(5u_*)', '' u 3:1 w l lw 2 lc rgb 'blue' t 'l/d', \
  '' u 4:1 w l lw 2 lc rgb 'dark-green' t '{/Symbol t}^f', '' u 5:1 w l dt 2 lc rgb 'dark-green' t '{/Symbol t}^f_{/Symbol n}', \
  '' u 6:1 w l dt 3 lc rgb 'dark-green' t '{/Symbol t}^f_t'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'fig_static_bed_profiles.svg'
replot
unset output

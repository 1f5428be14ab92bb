# fig_hydro: steady transport at s = 2, Theta = 0.3: phi/phi_b, u+ = u/u*, l/d, tau_f+, viscous and turbulent shear stress (z = 0 where phi = phi_b/2)
# run in this folder: gnuplot fig_hydro.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'fig_hydro.png'
set key box opaque
set grid
set xlabel 'profile'
set ylabel 'z/d'
set yrange [-3:5]
set xrange [0:2]
set key bottom right
plot 'runs/theta_0.3/transport_profile.dat' u 3:1 w l lw 2 lc rgb 'black' t '{/Symbol f}/{/Symbol f}_b', \
  'runs/theta_0.3/fluid_profile.dat' u ($2/10):1 w l lw 2 lc rgb 'red' t 'u^+/10', \
  '' u 4:1 w l lw 2 lc rgb 'blue' t 'l/d', '' u 5:1 w l lw 2 lc rgb 'dark-green' t '{/Symbol t}^{f+}', \
  '' u 6:1 w l dt 2 lw 2 lc rgb 'dark-green' t '{/Symbol t}^{f+}_{/Symbol n}', '' u 7:1 w l dt 3 lw 2 lc rgb 'dark-green' t '{/Symbol t}^{f+}_t', \
  '' u 9:1 w l dt 4 lc rgb 'gray40' t '{/Symbol t}^{f+} + {/Symbol t}^{p+}'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'fig_hydro.svg'
replot
unset output

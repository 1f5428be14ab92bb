# figQZ(a): flux density theta(z) for several sqrt(Theta/Theta_d), water (z = 0 where phi = phi_b/2)
# run in this folder: gnuplot figQZ_water.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figQZ_water.png'
set key box opaque
set grid
set xlabel 'z/d'
set ylabel '{/Symbol J}(z) [(gd)^{1/2}]'
set xrange [-3:5]
set key top right
plot 'runs/theta_0.14/transport_profile.dat' u 1:4 w l lw 2 lc rgb '#1b9e77' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.06', \
  'runs/theta_0.17/transport_profile.dat' u 1:4 w l lw 2 lc rgb '#d95f02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.17', \
  'runs/theta_0.2/transport_profile.dat' u 1:4 w l lw 2 lc rgb '#7570b3' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.27', \
  'runs/theta_0.25/transport_profile.dat' u 1:4 w l lw 2 lc rgb '#e7298a' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.42', \
  'runs/theta_0.3/transport_profile.dat' u 1:4 w l lw 2 lc rgb '#66a61e' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.55', \
  'runs/theta_0.35/transport_profile.dat' u 1:4 w l lw 2 lc rgb '#e6ab02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.68', \
  'runs/theta_0.4/transport_profile.dat' u 1:4 w l lw 2 lc rgb '#a6761d' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.79', \
  'runs/theta_0.5/transport_profile.dat' u 1:4 w l lw 2 lc rgb '#666666' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 2'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figQZ_water.svg'
replot
unset output

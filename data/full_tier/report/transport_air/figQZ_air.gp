# figQZ(b): flux density theta(z) for several sqrt(Theta/Theta_d), air (z = 0 where phi = phi_b/2)
# run in this folder: gnuplot figQZ_air.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figQZ_air.png'
set key box opaque
set grid
set xlabel 'z/d'
set ylabel '{/Symbol J}(z) [(gd)^{1/2}]'
set logscale y
set format y '10^{%L}'
set xrange [0:200]
set key top right
plot 'runs/theta_0.006/transport_profile.dat' u 1:($4 > 0 ? $4 : 1/0) w l lw 2 lc rgb '#1b9e77' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.08', \
  'runs/theta_0.008/transport_profile.dat' u 1:($4 > 0 ? $4 : 1/0) w l lw 2 lc rgb '#d95f02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.25', \
  'runs/theta_0.01/transport_profile.dat' u 1:($4 > 0 ? $4 : 1/0) w l lw 2 lc rgb '#7570b3' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.4', \
  'runs/theta_0.015/transport_profile.dat' u 1:($4 > 0 ? $4 : 1/0) w l lw 2 lc rgb '#e7298a' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.71', \
  'runs/theta_0.02/transport_profile.dat' u 1:($4 > 0 ? $4 : 1/0) w l lw 2 lc rgb '#66a61e' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.98', \
  'runs/theta_0.03/transport_profile.dat' u 1:($4 > 0 ? $4 : 1/0) w l lw 2 lc rgb '#e6ab02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 2.42', \
  'runs/theta_0.04/transport_profile.dat' u 1:($4 > 0 ? $4 : 1/0) w l lw 2 lc rgb '#a6761d' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 2.8', \
  'runs/theta_0.05/transport_profile.dat' u 1:($4 > 0 ? $4 : 1/0) w l lw 2 lc rgb '#666666' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 3.13'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figQZ_air.svg'
replot
unset output

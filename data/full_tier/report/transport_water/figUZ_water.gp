# figUZ(a): flow velocity u(z) for several sqrt(Theta/Theta_d), water
# run in this folder: gnuplot figUZ_water.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUZ_water.png'
set key box opaque
set grid
set xlabel 'u/(gd)^{1/2}'
set ylabel 'z/d'
set logscale y
set yrange [0.05:30]
set key top left
plot 'runs/theta_0.14/fluid_profile.dat' u 3:1 w l lw 2 lc rgb '#1b9e77' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.06', \
  'runs/theta_0.17/fluid_profile.dat' u 3:1 w l lw 2 lc rgb '#d95f02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.17', \
  'runs/theta_0.2/fluid_profile.dat' u 3:1 w l lw 2 lc rgb '#7570b3' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.27', \
  'runs/theta_0.25/fluid_profile.dat' u 3:1 w l lw 2 lc rgb '#e7298a' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.42', \
  'runs/theta_0.3/fluid_profile.dat' u 3:1 w l lw 2 lc rgb '#66a61e' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.55', \
  'runs/theta_0.35/fluid_profile.dat' u 3:1 w l lw 2 lc rgb '#e6ab02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.68', \
  'runs/theta_0.4/fluid_profile.dat' u 3:1 w l lw 2 lc rgb '#a6761d' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.79', \
  'runs/theta_0.5/fluid_profile.dat' u 3:1 w l lw 2 lc rgb '#666666' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 2'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUZ_water.svg'
replot
unset output

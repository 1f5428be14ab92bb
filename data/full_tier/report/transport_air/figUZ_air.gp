# figUZ(b): flow velocity u(z) for several sqrt(Theta/Theta_d), air; the profiles meet near a focal point (focal-point fit of z0: H_f = 12.4 d, U_f = 33.4 sqrt(g d))
# run in this folder: gnuplot figUZ_air.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUZ_air.png'
set key box opaque
set grid
set xlabel 'u/(gd)^{1/2}'
set ylabel 'z/d'
set logscale y
set yrange [0.1:1000]
set xrange [0:200]
set key top left
plot 'runs/theta_0.006/fluid_profile.dat' u 3:($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#1b9e77' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.08', \
  'runs/theta_0.008/fluid_profile.dat' u 3:($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#d95f02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.25', \
  'runs/theta_0.01/fluid_profile.dat' u 3:($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#7570b3' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.4', \
  'runs/theta_0.015/fluid_profile.dat' u 3:($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#e7298a' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.71', \
  'runs/theta_0.02/fluid_profile.dat' u 3:($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#66a61e' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.98', \
  'runs/theta_0.03/fluid_profile.dat' u 3:($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#e6ab02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 2.42', \
  'runs/theta_0.04/fluid_profile.dat' u 3:($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#a6761d' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 2.8', \
  'runs/theta_0.05/fluid_profile.dat' u 3:($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#666666' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 3.13', \
  '+' u (33.40889777760967):(12.434122059157412) w p pt 3 ps 3 lc rgb 'black' t 'focal point (z0 fit)'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUZ_air.svg'
replot
unset output

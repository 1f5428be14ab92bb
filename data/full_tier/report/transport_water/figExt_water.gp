# figExt(a): n_t of the grains faster than sqrt(g d)/2 at t_E = 200 sqrt(d/g), against t - t_E, water; dashed: ExpoDecaynt fits (models::fit_expo_decay_nt)
# run in this folder: gnuplot figExt_water.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figExt_water.png'
set key box opaque
set grid
set xlabel '(t - t_E)/(d/g)^{1/2}'
set ylabel 'n_t d^2'
set key top right
plot 'runs/theta_0.14/exchange.dat' u 1:2 w l lw 1 lc rgb '#1b9e77' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.06', 'runs/theta_0.14/exchange.dat' u 1:($3 > 0 ? $3 : 1/0) w l lw 2 dt 2 lc rgb '#1b9e77' notitle, \
  'runs/theta_0.17/exchange.dat' u 1:2 w l lw 1 lc rgb '#d95f02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.17', 'runs/theta_0.17/exchange.dat' u 1:($3 > 0 ? $3 : 1/0) w l lw 2 dt 2 lc rgb '#d95f02' notitle, \
  'runs/theta_0.2/exchange.dat' u 1:2 w l lw 1 lc rgb '#7570b3' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.27', 'runs/theta_0.2/exchange.dat' u 1:($3 > 0 ? $3 : 1/0) w l lw 2 dt 2 lc rgb '#7570b3' notitle, \
  'runs/theta_0.25/exchange.dat' u 1:2 w l lw 1 lc rgb '#e7298a' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.42', 'runs/theta_0.25/exchange.dat' u 1:($3 > 0 ? $3 : 1/0) w l lw 2 dt 2 lc rgb '#e7298a' notitle, \
  'runs/theta_0.3/exchange.dat' u 1:2 w l lw 1 lc rgb '#66a61e' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.55', 'runs/theta_0.3/exchange.dat' u 1:($3 > 0 ? $3 : 1/0) w l lw 2 dt 2 lc rgb '#66a61e' notitle, \
  'runs/theta_0.35/exchange.dat' u 1:2 w l lw 1 lc rgb '#e6ab02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.68', 'runs/theta_0.35/exchange.dat' u 1:($3 > 0 ? $3 : 1/0) w l lw 2 dt 2 lc rgb '#e6ab02' notitle, \
  'runs/theta_0.4/exchange.dat' u 1:2 w l lw 1 lc rgb '#a6761d' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.79', 'runs/theta_0.4/exchange.dat' u 1:($3 > 0 ? $3 : 1/0) w l lw 2 dt 2 lc rgb '#a6761d' notitle, \
  'runs/theta_0.5/exchange.dat' u 1:2 w l lw 1 lc rgb '#666666' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 2', 'runs/theta_0.5/exchange.dat' u 1:($3 > 0 ? $3 : 1/0) w l lw 2 dt 2 lc rgb '#666666' notitle
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figExt_water.svg'
replot
unset output

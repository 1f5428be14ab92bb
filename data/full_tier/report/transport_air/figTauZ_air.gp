# figTauZ(b): fluid shear stress tau_f/tau_d against z, air, tau_d = Theta_d (s-1) g d with Theta_d of this sweep
# run in this folder: gnuplot figTauZ_air.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figTauZ_air.png'
set key box opaque
set grid
set ylabel 'z/d'
set xlabel '{/Symbol t}^f/{/Symbol t}_d'
set logscale y
set yrange [0.1:1000]
set xrange [0:*]
set key top left
plot 'runs/theta_0.006/fluid_profile.dat' u ($5*1.175432412912591):($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#1b9e77' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.08', \
  'runs/theta_0.008/fluid_profile.dat' u ($5*1.5672432172167878):($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#d95f02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.25', \
  'runs/theta_0.01/fluid_profile.dat' u ($5*1.9590540215209848):($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#7570b3' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.4', \
  'runs/theta_0.015/fluid_profile.dat' u ($5*2.938581032281477):($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#e7298a' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.71', \
  'runs/theta_0.02/fluid_profile.dat' u ($5*3.9181080430419697):($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#66a61e' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.98', \
  'runs/theta_0.03/fluid_profile.dat' u ($5*5.877162064562954):($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#e6ab02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 2.42', \
  'runs/theta_0.04/fluid_profile.dat' u ($5*7.836216086083939):($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#a6761d' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 2.8', \
  'runs/theta_0.05/fluid_profile.dat' u ($5*9.795270107604924):($1 > 0 ? $1 : 1/0) w l lw 2 lc rgb '#666666' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 3.13'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figTauZ_air.svg'
replot
unset output

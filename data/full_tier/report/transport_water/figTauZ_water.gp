# figTauZ(a): fluid shear stress tau_f/tau_d against z, water, tau_d = Theta_d (s-1) g d with Theta_d of this sweep
# run in this folder: gnuplot figTauZ_water.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figTauZ_water.png'
set key box opaque
set grid
set ylabel 'z/d'
set xlabel '{/Symbol t}^f/{/Symbol t}_d'
set yrange [-3:6]
set xrange [0:*]
set key bottom right
plot 'runs/theta_0.14/fluid_profile.dat' u ($5*1.1222898991417405):1 w l lw 2 lc rgb '#1b9e77' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.06', \
  'runs/theta_0.17/fluid_profile.dat' u ($5*1.3627805918149705):1 w l lw 2 lc rgb '#d95f02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.17', \
  'runs/theta_0.2/fluid_profile.dat' u ($5*1.6032712844882004):1 w l lw 2 lc rgb '#7570b3' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.27', \
  'runs/theta_0.25/fluid_profile.dat' u ($5*2.0040891056102503):1 w l lw 2 lc rgb '#e7298a' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.42', \
  'runs/theta_0.3/fluid_profile.dat' u ($5*2.4049069267323007):1 w l lw 2 lc rgb '#66a61e' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.55', \
  'runs/theta_0.35/fluid_profile.dat' u ($5*2.8057247478543506):1 w l lw 2 lc rgb '#e6ab02' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.68', \
  'runs/theta_0.4/fluid_profile.dat' u ($5*3.206542568976401):1 w l lw 2 lc rgb '#a6761d' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 1.79', \
  'runs/theta_0.5/fluid_profile.dat' u ($5*4.008178211220501):1 w l lw 2 lc rgb '#666666' t '({/Symbol Q}/{/Symbol Q}_d)^{1/2} = 2'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figTauZ_water.svg'
replot
unset output

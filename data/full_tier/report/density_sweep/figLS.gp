# figLS: transport-layer thickness lambda (filled) and vertical energy <w^2>/g (open) at Theta = 2 Theta_d against s; dashed: lambda = d; solid: lambda = 0.025 s d (the paper's lambda ~ 50 d at s = 2000)
# run in this folder: gnuplot figLS.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figLS.png'
set key box opaque
set grid
set logscale xy
set xlabel 's = {/Symbol r}_p/{/Symbol r}_f'
set ylabel '{/Symbol l}/d,  <w^2>/(gd)'
set xrange [1:3000]
set key top left
plot 'density_sweep.dat' u 1:($4 > 0 ? $4 : 1/0):5 w yerr pt 7 ps 1 lc rgb 'black' t '{/Symbol l}', \
  '' u 1:($6 > 0 ? $6 : 1/0):7 w yerr pt 6 ps 1.2 lc rgb 'blue' t '<w^2>/g', \
  1 w l dt 2 lc rgb 'gray40' t '{/Symbol l} = d', 0.025*x w l lc rgb 'gray20' t '{/Symbol l} = 0.025 s d'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figLS.svg'
replot
unset output

# mixing length l+(z+) of both closures and the stress split (viscous vs turbulent) of eq:l
# run in this folder: gnuplot figUwall_mixing_length.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUwall_mixing_length.png'
set key box opaque
set grid
set logscale xy
set xrange [0.1:1e5]
set yrange [1e-6:1e5]
set xlabel 'z^+'
set ylabel 'l^+'
set key top left
plot 'van_driest.dat' u 1:3 w l lw 2 lc rgb 'black' t 'van Driest', \
  'differential.dat' u 1:3 w l lw 2 dt 2 lc rgb 'red' t 'differential eq:l', \
  0.4*x w l dt 3 lc rgb 'blue' t '{/Symbol k} z^+', \
  0.16*x**3/63 w l dt 4 lc rgb 'dark-green' t '{/Symbol k}^2 z^{+3}/(9 R_c)'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUwall_mixing_length.svg'
replot
unset output

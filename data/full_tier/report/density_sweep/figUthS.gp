# figUthS: dynamic threshold Shields number Theta_d against the density ratio s (sedrans runs, threshold fit with its standard error; paper values at s = 2 and 2000)
# run in this folder: gnuplot figUthS.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUthS.png'
set key box opaque
set grid
set logscale xy
set xlabel 's = {/Symbol r}_p/{/Symbol r}_f'
set ylabel '{/Symbol Q}_d'
set xrange [1:3000]
plot 'density_sweep.dat' u 1:($2 > 0 ? $2 : 1/0):3 w yerr pt 7 ps 1 lc rgb 'black' t 'sedrans', \
  'paper_threshold.dat' u 1:2 w p pt 6 ps 2 lc rgb 'red' t 'paper (text)'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUthS.svg'
replot
unset output
